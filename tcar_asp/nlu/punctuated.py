"""A leading clause said with no comma after it is read as if one stood there: "if the fridge is open close it".

Speech recognition gives no punctuation, and without the comma spaCy's small
pipeline runs the clause into the command: "if the fridge is open close it"
has "is" heading the sentence and "close" an adverb, so no task is found at all
("Is this task similar to bringing?"); "if the door is closed open it" reads a
closing whose Container_portal is "open it".  With the comma typed ("if the
fridge is open, close it") the same pipeline parses the command's verb as the
imperative the clause hangs on, which nlu/conditional.py and nlu/ordered.py
read.  So where a clause led by a word of the catalogue's ``[condition]`` or
``[ordering]`` (earlier, later), opening the sentence or said after a
conjunction or comma, has no imperative after it to hang on, the
instruction is analysed again with a comma after each word of the clause in
turn, and the first analysis that makes the next word an imperative the clause
hangs on, the clause complete before it, is kept, the comma among its words.
HuRIC's commands are read from their own tokens and never pass through here.
"""

from __future__ import annotations

from .features import IMPERATIVE
from .pipeline import doc_from_spaced

#: a command's verb: the imperative, or, after a comma, the present form spaCy may tag it ("if the door is closed, open it")
_COMMANDS = frozenset({IMPERATIVE, "VBP"})
#: the copula, whose clause is not complete without a complement ("if the fridge is [open]")
_COPULA = "be"


def comma_after_clause(doc, words: list[str], leads: frozenset[str]):
    """(doc, words) with a comma after a leading clause that hangs on no command; as given where none does."""
    if "," in words or not any(w.lower() in leads for w in words):
        return doc, words
    spaces = [bool(t.whitespace_) for t in doc]
    for mark in (t for t in doc if t.dep_ == "mark" and t.lower_ in leads and t.i < t.head.i):
        if not _leading(mark) or _hangs_on_a_command(mark.head):
            continue
        for k in range(mark.head.i + 1, len(words)):
            said = [*words[:k], ",", *words[k:]]
            for before in (False, True):  # "open, close it" as typed; "open , close it" as HuRIC's tokens are spaced
                again = doc_from_spaced(said, [*spaces[:k - 1], before, True, *spaces[k:]])
                clause = again[mark.i].head
                if clause.i < k and _complete_before(clause, k) and _hangs_on_a_command(clause, k + 1):
                    return again, said
    return doc, words


def _leading(mark) -> bool:
    """Whether the mark opens the sentence or a clause after a conjunction or comma ("take the mug and if ..."), not
    a clause after its command ("switch off the lamp if it is on")."""
    return mark.i == 0 or mark.doc[mark.i - 1].pos_ in ("CCONJ", "PUNCT")


def _hangs_on_a_command(verb, at: int | None = None) -> bool:
    """Whether the clause's verb hangs on an imperative after it (at ``at``, where given)."""
    head = verb.head
    return (verb.dep_ == "advcl" and head.i > verb.i and head.tag_ in _COMMANDS
            and (at is None or head.i == at))


def _complete_before(verb, k: int) -> bool:
    """Whether the clause's verb is no copula, or has its complement before position k."""
    return verb.lemma_ != _COPULA or any(verb.i < c.i < k for c in verb.children)
