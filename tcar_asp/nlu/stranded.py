"""A preposition left at the end of a question, its object moved to the front: no word of an argument.

"what room is the tv in", "which room am i in", "what is the mug on": the
object of "in" or "on" is the wh-phrase the question starts with, and spaCy
leaves the preposition with no object at all.  The extractor, which never
saw such a question in HuRIC, makes the bare "in" an argument of its own
(Location "in", which the world then looks for: "There is no in in this
world.") or the last word of one (Theme "the mug on").  A preposition with
no object after a wh-word of its sentence says nothing by itself; what it
asks is said by the wh-phrase, which the rules read (language.lp
which_phrase/1).  Cut off, an argument of nothing else is no argument.
"""

from __future__ import annotations

import dataclasses
from typing import Callable

from ..tasks import Argument, ParsedInstruction, Task
from . import features as F

#: spaCy's fine-grained tags of the wh-words that move a preposition's object to the front.
WH_TAGS = frozenset({"WDT", "WP", "WRB"})
#: The parts of speech of the phrase a question is about.
ABOUT = F.NOMINAL | {"ADJ"}


def drop_stranded(parsed: ParsedInstruction, doc,
                  make: Callable[[int, int, str, float], Argument]) -> ParsedInstruction:
    """The instruction without the stranded prepositions its arguments end in (unchanged if none)."""
    if len(doc) != len(parsed.tokens):
        return parsed
    stranded = _stranded(doc)
    if not stranded:
        return parsed
    tasks = [_without(task, stranded, make) for task in parsed.tasks]
    return dataclasses.replace(parsed, tasks=tasks) if tasks != parsed.tasks else parsed


def _stranded(doc) -> frozenset[int]:
    """Positions of prepositions with nothing hung on them after a wh-phrase and a phrase of the sentence.

    The phrase between is what the question is about ("the mug" of "what is the mug on", "bob" of "what
    room is bob in", which spaCy calls an adjective); with none, the word is no preposition left behind
    but a state ("what is on", "which light is on").
    """
    out = set()
    for t in doc:
        if t.pos_ != "ADP" or t.dep_ != "prep" or any(True for _ in t.children):
            continue
        wh = next((w for w in t.sent if w.i < t.i and w.tag_ in WH_TAGS), None)
        if wh is None:
            continue
        after = (wh.head if wh.dep_ == "det" else wh).right_edge.i + 1
        if any(w.pos_ in ABOUT for w in doc[after:t.i]):
            out.add(t.i)
    return frozenset(out)


def _without(task: Task, stranded: frozenset[int], make) -> Task:
    return task.with_ends([_before_stranded(arg, stranded) for arg in task.arguments], make)


def _before_stranded(arg: Argument, stranded: frozenset[int]) -> int | None:
    """Where the argument's words end before the stranded prepositions they end in (None: they end in none)."""
    if arg.source != "instruction" or not 0 <= arg.start < arg.end:
        return None
    end = arg.end
    while end > arg.start and end - 1 in stranded:
        end -= 1
    return end
