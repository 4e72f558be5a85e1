"""A spaCy component after the parser: a word read as a verb that English has no verb for is a name or a noun.

The words reach spaCy lower-cased (HuRIC is lower-case, and so is what speech
recognition gives), and the small pipeline then reads a name after "to" as an
infinitive: in "give the newspaper to alice and the remote to bob" the verb
"alice" heads the rest of the sentence, the argument extractor finds no
Recipient, and the remote was left out; in "give bob the newspaper and alice
the remote" the name after the conjunction is a second verb, with "the remote"
its object ("I do not know how to alice the remote").  Whether a word can be a
verb at all is something the pipeline itself knows: its rule lemmatizer carries
the WordNet index of English verb and noun lemmas.  A word tagged as a verb
that the index has no verb for (neither its form nor its lemma) is made a name,
or a common noun where the index knows it as one, where its misreading hides a
list or a second clause said without its verb:

- after the particle "to" it governs, a list or clause coordinated with it and
  nothing a verb would govern (an object, a clause, a phrase): it becomes the
  object of "to", and "to" a preposition on the verb before;
- coordinated with a verb of two objects, an object of its own after it: it
  keeps its place, the first object of the second clause.

A single name after "to" ("give the newspaper to alice") is left to the
taggers and the rules (world.lp ``marked/4``), which already read it: the
taggers learnt HuRIC's "to daniele" analysed so.  HuRIC's commands themselves
are analysed without this component (pipeline.docs_from_words).  A pipeline
with no such index (another lemmatizer) is left as it is.
"""

from __future__ import annotations

from spacy.language import Language
from spacy.tokens import Doc, Token

NAME = "tcar_asp_unknown_verbs"
#: what a word an infinitive's particle precedes may govern and still be a noun ("to alice and the remote to bob")
_NOMINAL_CHILDREN = frozenset({"aux", "cc", "conj", "punct"})


@Language.factory(NAME)
def make_unknown_verbs(nlp: Language, name: str):
    verbs, nouns = lemma_index(nlp, "verb"), lemma_index(nlp, "noun")
    return (lambda doc: _renamed(doc, verbs, nouns)) if verbs else (lambda doc: doc)


def lemma_index(nlp: Language, part: str) -> frozenset[str]:
    """The lemmas of one part of speech in the lemmatizer's index; empty where it has none."""
    if "lemmatizer" not in nlp.pipe_names:
        return frozenset()
    lookups = getattr(nlp.get_pipe("lemmatizer"), "lookups", None)
    if lookups is None or not lookups.has_table("lemma_index"):
        return frozenset()
    return frozenset(lookups.get_table("lemma_index").get(part, ()))


def _renamed(doc: Doc, verbs: frozenset[str], nouns: frozenset[str]) -> Doc:
    for token in doc:
        if token.pos_ != "VERB" or token.lower_ in verbs or token.lemma_.lower() in verbs:
            continue
        particle = _particle(token)
        if particle is not None:
            particle.head, particle.dep_ = token.head, "prep"
            particle.tag_, particle.pos_ = "IN", "ADP"
            token.head, token.dep_ = particle, "pobj"
        if particle is not None or _second_recipient(token):
            token.tag_, token.pos_ = ("NN", "NOUN") if token.lower_ in nouns else ("NNP", "PROPN")
    return doc


def _second_recipient(token: Token) -> bool:
    """Whether the word, with an object of its own, is coordinated with a verb that has two objects: the first
    object of a second clause said without the verb ("give bob the newspaper and alice the remote")."""
    return (token.dep_ == "conj" and any(c.dep_ == "dobj" for c in token.children)
            and any(c.dep_ == "dative" and c.i < token.i for c in token.head.children))


def _particle(token: Token) -> Token | None:
    """The particle "to" right before a word and governed by it, where the word governs nothing a verb would, and
    a list or a second clause after it ("to alice and the remote to bob")."""
    before = token.doc[token.i - 1] if token.i else None
    if before is None or before.tag_ != "TO" or before.head != token or token.head == token:
        return None
    children = [c.dep_ for c in token.children]
    return before if "conj" in children and all(d in _NOMINAL_CHILDREN for d in children) else None
