"""A phrase the extractor cut off a theme that has no noun of its own is the theme's ("put [two] [of the mugs
in the sink]").

A number, "all", "both" or "everything" names no thing by itself: what it counts or
gathers follows it, as "of the mugs" or as a place ("everything from the coffee
table").  The argument extractor, which learned from HuRIC where such themes are
all but absent, often ends the theme at that word and starts the next argument
(a Goal) with the phrase, so the robot is asked to put "two" somewhere "of the
mugs in the sink".  Here the phrase is given back to the theme, and the last
prepositional phrase of the cut-off argument keeps the role the extractor gave
it ("in the sink": the Goal).  Nothing lexical is tested: a word without a noun
is told by its part of speech (no noun, no name, no personal pronoun: "put it on
the table in the kitchen" keeps its Goal), the phrases by spaCy's parse.
"""

from __future__ import annotations

import dataclasses
from typing import Sequence

from ..tasks import Argument, ParsedInstruction, Task
from .coordination import rejoined, right_before

#: Penn tags of personal and possessive pronouns: "it", "them" name a thing by themselves.
_PERSONAL = frozenset({"PRP", "PRP$"})


def join_partitives(parsed: ParsedInstruction, doc) -> ParsedInstruction:
    """The instruction with each noun-less argument given the phrase the extractor cut off after it."""
    tasks = [_joined(task, doc, parsed.tokens) for task in parsed.tasks]
    return dataclasses.replace(parsed, tasks=tasks) if tasks != parsed.tasks else parsed


def _joined(task: Task, doc, words: Sequence[str]) -> Task:
    args = list(task.arguments)
    for a in sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start):
        prev = right_before(args, a)
        if prev is None or not _nounless(doc, prev) or doc[a.start].pos_ != "ADP" or a.end - a.start < 2:
            continue
        cut = _last_phrase(doc, a)
        if cut is None and not prev.start <= doc[a.start].head.i < prev.end:
            continue  # one phrase, hung elsewhere by spaCy: it may well be where the thing goes
        args = rejoined(args, prev, a, a.end if cut is None else cut, doc, words)
    return dataclasses.replace(task, arguments=args) if args != task.arguments else task


def _nounless(doc, arg: Argument) -> bool:
    """Words that count or gather without naming what: no noun, no name, no personal pronoun."""
    return not any(doc[i].pos_ in ("NOUN", "PROPN") or doc[i].tag_ in _PERSONAL for i in range(arg.start, arg.end))


def _last_phrase(doc, arg: Argument) -> int | None:
    """Where the argument's last prepositional phrase starts, when it is not the argument's first."""
    for t in doc[arg.start + 2:arg.end]:
        if t.pos_ == "ADP" and t.left_edge.i == t.i and t.right_edge.i == arg.end - 1:
            return t.i
    return None

