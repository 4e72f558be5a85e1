"""The name of the robot a person says to it, set off by a comma: no argument.

"bring me the mug, robot": the extractor, which never saw a comma in HuRIC,
takes "robot" for a second Theme, the list splitter makes a second bringing of
it, and the robot answers "A robot cannot be grasped"; "is the door closed,
robot" asks about "the door closed , robot" and is answered with where the
robot is.  A person names the one spoken to at the edge of a clause, after a
comma or before one, and HuRIC's own "robot take the box" or "please robot ..."
the taggers leave out already.  The names are the catalogue's (``[addressee]``):
a robot called otherwise is one word more there.
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Collection

from ..tasks import Argument, ParsedInstruction, Task


def drop_addressee(parsed: ParsedInstruction, doc, names: Collection[str],
                   make: Callable[[int, int, str, float], Argument]) -> ParsedInstruction:
    """The instruction without the robot's name set off by commas in its tasks' arguments (unchanged if none)."""
    if not names or len(doc) != len(parsed.tokens) or not any(t.lower_ in names for t in doc):
        return parsed
    tasks = [_without(task, doc, names, make) for task in parsed.tasks]
    return dataclasses.replace(parsed, tasks=tasks) if tasks != parsed.tasks else parsed


def _without(task: Task, doc, names: Collection[str], make) -> Task:
    ends = [_before_name(arg, doc, names) for arg in task.arguments]
    gone = {arg.start for arg, end in zip(task.arguments, ends) if end == arg.start}
    # the words right before a name dropped lose its comma too
    ends = [_unpunctuated(doc, arg.start, arg.end) if end is None and arg.end in gone else end
            for arg, end in zip(task.arguments, ends)]
    return task.with_ends(ends, make)


def _before_name(arg: Argument, doc, names: Collection[str]) -> int | None:
    """Where the argument's words end before a name of the robot they end in, said after a comma and last in
    its clause (None: no such name)."""
    if arg.source != "instruction" or not 0 <= arg.start < arg.end <= len(doc):
        return None
    end = _unpunctuated(doc, arg.start, arg.end)
    start = end
    while start > arg.start and doc[start - 1].lower_ in names:
        start -= 1
    last = end == len(doc) or doc[end].is_punct
    if start == end or not last or start == 0 or not doc[start - 1].is_punct:
        return None
    return _unpunctuated(doc, arg.start, start)


def _unpunctuated(doc, start: int, end: int) -> int:
    while end > start and doc[end - 1].is_punct:
        end -= 1
    return end
