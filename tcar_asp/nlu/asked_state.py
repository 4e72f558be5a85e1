"""A spaCy component after the parser: a question about a state reads as the copula's question.

spaCy parses "is the fridge closed" with "is" heading the sentence and
"closed" its complement, which the taggers read as asking (Being_in_category,
"the fridge closed"), but "is the door closed", "is the tv turned on" with
the participle heading it and "is" its auxiliary, or "is" heading it and
the participle a clause of its own ("is the fridge door closed"), which they
read as a command to close the door or switch the tv on; so also "which doors
are closed" against "which door is open", and an adjective made the root ("are
the doors open": "What should I open?").  Which of the two analyses
spaCy picks depends on the noun, not on what is asked.  This component gives
the second shape the first one's tree: the auxiliary that opens the clause,
its subject after it, becomes the head, and the participle (with its own
dependents, "turned [on]") its complement; two things asked in one state,
parsed as two clauses ("are the fridge and the door closed"), get the tree
of a list of the copula's subject.  HuRIC has no command of these shapes, so
the taggers' training data is analysed as before.  The participle
is marked (:func:`asks_state`): the task tagger may still read "switched" in
"is the kitchen light switched on" as a command, and the parser drops it.
"""

from __future__ import annotations

from spacy.language import Language
from spacy.tokens import Doc, Token

NAME = "tcar_asp_asked_state"
#: the token extension marking a participle that names the state asked about (no task of its own)
ASKED = "asked_state"
Token.set_extension(ASKED, default=False, force=True)

_AUXILIARIES = ("aux", "auxpass")
_SUBJECTS = ("nsubj", "nsubjpass")
_PARTICIPLES = ("VBN", "VBD")
#: ... and an adjective, which spaCy makes the root the same way ("are the doors open": "open" the root)
_STATES = (*_PARTICIPLES, "JJ")
#: ... and a noun, of a quality spaCy reads as one when another comes before the thing ("is the blue mug red": "red"
#: the root, "is" its auxiliary; no task had been found)
_ROOT_STATES = (*_STATES, "NN")


@Language.component(NAME)
def asked_state(doc: Doc) -> Doc:
    for token in doc:
        found = _asked(token)
        if found is not None:
            _as_complement(*found)
            continue
        listed = _asked_of_a_list(token)
        if listed is not None:
            _as_list_complement(*listed)
    return doc


def _asked(token: Token) -> tuple[Token, Token, Token] | None:
    """(copula, subject, participle) of a clause with "be" that asks for the participle's (or adjective's) state.

    Either the participle heads the clause and "be" is its auxiliary ("is the door closed"), or
    "be" heads it and the participle, its subject with it, is its clausal complement ("is the
    fridge door closed").  The subject lies between the two, and no wh-word comes before them
    ("where is the book kept" asks a place, which the taggers know); or the subject is the
    wh-phrase before them ("which doors are closed", "what is switched on").  The subject may hang on
    either ("which doors are closed": on "are").
    """
    if token.dep_ != "ROOT":
        return None
    if token.tag_ in _ROOT_STATES:
        participle = token
        copula = next((c for c in token.children if c.dep_ in _AUXILIARIES and c.lemma_ == "be"), None)
    elif token.lemma_ == "be":
        copula = token
        participle = next((c for c in token.children if c.dep_ == "ccomp" and c.tag_ in _PARTICIPLES), None)
    else:
        return None
    if copula is None or participle is None or not copula.i < participle.i:
        return None
    subject = next((c for t in (participle, copula) for c in t.children if c.dep_ in _SUBJECTS), None)
    if subject is None:
        return None
    asked_after = copula.i < subject.i < participle.i and not any(t.tag_.startswith("W") for t in copula.doc[:copula.i])
    asked_before = subject.i < copula.i and subject.left_edge.tag_.startswith("W")
    return (copula, subject, participle) if asked_after or asked_before else None


def _asked_of_a_list(token: Token) -> tuple[Token, Token, Token, Token, Token] | None:
    """(copula, first subject, conjunction, second subject, participle) of "are the fridge and the door closed",
    which spaCy parses as two clauses, the second subject that of the participle conjoined to "be": the state
    is asked of both things (the taggers had read a closing in the participle, "Is this task similar to opening
    or closing?", and left the door out)."""
    if token.dep_ != "ROOT" or token.lemma_ != "be" or any(t.tag_.startswith("W") for t in token.doc[:token.i]):
        return None
    first = next((c for c in token.children if c.dep_ in _SUBJECTS and c.i > token.i), None)
    if first is None:
        return None
    cc = next((c for c in token.children if c.dep_ == "cc" and c.i > first.i), None)
    if cc is None:
        return None
    state = next((c for c in token.children if c.dep_ == "conj" and c.tag_ in _STATES and c.i > cc.i), None)
    if state is None or any(c.dep_ in ("dobj", "dative") for c in state.children):  # a command: "and bring me ..."
        return None
    second = next((c for c in state.children if c.dep_ in _SUBJECTS and cc.i < c.i < state.i), None)
    return None if second is None else (token, first, cc, second, state)


def _as_list_complement(copula: Token, first: Token, cc: Token, second: Token, state: Token) -> None:
    cc.head = first
    second.head, second.dep_ = first, "conj"
    _as_complement(copula, first, state)


def _as_complement(copula: Token, subject: Token, participle: Token) -> None:
    copula.head, copula.dep_ = copula, "ROOT"
    subject.head, subject.dep_ = copula, "nsubj"
    participle.head, participle.dep_ = copula, "acomp"
    if participle.tag_ in _PARTICIPLES:
        participle.tag_ = "VBN"
    participle._.set(ASKED, True)


def asks_state(doc, start: int, end: int) -> bool:
    """Whether the words are the participle of a state asked about, which evokes no task ("switched")."""
    return all(t._.get(ASKED) for t in doc[start:end])
