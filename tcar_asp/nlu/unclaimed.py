"""Words after a task's verb that no argument took, given the role the argument-type predictor reads in them.

The argument extractor tags each frame instance's elements; now and then it
tags none of the words that follow the verb although they are plainly one
("move [to bedroom]", with no article; "please find me [the black cushion]
which is on the bed"), and the robot then asks for what it was told.  The
argument-type predictor, which tags frame elements with no task given, often
still reads those words, with a role.  Its span becomes the task's argument
when it takes only words no argument and no verb holds, lies after the task's
verb and before the next task's, and its role is one the task's frame takes
that the task does not have yet.  (No part of speech is required of it:
spaCy's small model tags "bedroom" in "move to bedroom" a verb.)

The predictor costs about as much again as the rest of the parse, so it runs
only when some task leaves a content word after its verb unclaimed.
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Mapping, Sequence

from ..tasks import Argument, ParsedInstruction, Task
from . import features as F

#: (start, end, role, probability) of an argument-type span.
TypeSpan = tuple[int, int, str, float]


def claim_unclaimed(parsed: ParsedInstruction, doc, roles: Mapping[str, frozenset[str]],
                    types: Callable[[], Sequence[TypeSpan]],
                    argument: Callable[[int, int, str, float], Argument]) -> ParsedInstruction:
    """The instruction with each task given the argument-type spans of its frame's roles in its unclaimed words.

    ``roles``: the roles each frame takes; ``types``: the predictor's spans (called at most once);
    ``argument``: an Argument of a span (its words, head and confidence).
    """
    taken = _taken(parsed)
    regions = [_region(parsed.tasks, k, len(doc)) for k in range(len(parsed.tasks))]
    if not any(_loose_content(doc, region, taken) for region in regions):  # the common case: nothing to claim
        return parsed
    spans = types()
    tasks: list[Task] = []
    for task, (first, last) in zip(parsed.tasks, regions):
        have = {a.role for a in task.arguments}
        added = [argument(s, e, role, p) for s, e, role, p in spans
                 if first <= s and e <= last and role in roles.get(task.frame, ()) and role not in have
                 and not any(s < e2 and s2 < e for s2, e2 in taken)]
        tasks.append(dataclasses.replace(task, arguments=[*task.arguments, *added]) if added else task)
    return dataclasses.replace(parsed, tasks=tasks)


def _taken(parsed: ParsedInstruction) -> list[tuple[int, int]]:
    """The words some argument or some task's verb holds."""
    spans = [(a.start, a.end) for t in parsed.tasks for a in t.arguments if 0 <= a.start < a.end]
    return spans + [(t.lu_start, t.lu_end) for t in parsed.tasks if 0 <= t.lu_start < t.lu_end]


def _region(tasks: Sequence[Task], k: int, length: int) -> tuple[int, int]:
    """From the end of task k's verb to the start of the next verb after it (or the end)."""
    start = tasks[k].lu_end if tasks[k].lu_end >= 0 else length
    after = [t.lu_start for t in tasks if t.lu_start >= start]
    return start, min(after, default=length)


#: Universal POS tags of words an argument may be made of (not "please", "thanks", punctuation)
_CONTENT = F.NOMINAL | {"VERB", "ADJ", "ADV"}


def _loose_content(doc, region: tuple[int, int], taken: list[tuple[int, int]]) -> bool:
    return any(doc[i].pos_ in _CONTENT and not any(s <= i < e for s, e in taken) for i in range(*region))
