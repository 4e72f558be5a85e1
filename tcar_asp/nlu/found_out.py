"""What a task is to find out, said as a clause, is asked once: by the task, or by the clause's own task.

HuRIC's "check if the oven is off" is one Inspecting, the clause its
Desired_state ("check whether the tv is on the table" is an Inspecting and a
Being_located: a place is asked by a task of its own).  The task tagger now and
then reads a task in the clause's verb where HuRIC has none ("go to the tv and
check if it is on": a Being_located on "is", the Desired_state "is on" holding
it), and the argument extractor may leave the finding-out task with no argument
at all: the robot had asked "What should I check?" of "go and see if alice is in
the kitchen" and of "switch on the tv and check if it is on", though the clause
says it.  So where a task of a frame of the catalogue's ``finding_out`` has a
task in the clause a mark of a yes-or-no question leads after it (the
catalogue's ``[reported]`` marks, "if", "whether"; spaCy's clause on its verb,
or said right after it: :func:`finds_out`), the clause's task goes where an
argument of the finding-out task holds its verb, and the finding-out task goes
where it has no argument: the clause's task asks its question (and, after a task
the robot acts for, asks it of the world the plan leaves).  This runs last, after
the conditions are read (nlu/conditional.py), which a finding-out clause is not,
and the verbs no task stands for (nlu/unattended.py), which the finding-out
verb is not: its question is asked.
"""

from __future__ import annotations

import dataclasses
from typing import Sequence

from ..tasks import ParsedInstruction
from .conditional import marked_by
from .features import CLAUSAL


def ask_once(parsed: ParsedInstruction, doc, marks: frozenset[str], finding_out: frozenset[str]) -> ParsedInstruction:
    """The instruction without the one of a finding-out task and its clause's task that asks nothing more."""
    if len(doc) != len(parsed.tokens) or not any(t.frame in finding_out for t in parsed.tasks):
        return parsed
    spans = [(t.lu_start, t.lu_end) for t in parsed.tasks if 0 <= t.lu_start < t.lu_end]
    finding = frozenset(t.lu_start for t in parsed.tasks if t.frame in finding_out and t.lu_start >= 0)
    dropped: set[int] = set()
    for k, task in enumerate(parsed.tasks):
        verb = doc[task.lu_start] if 0 <= task.lu_start < len(doc) else None
        if verb is None or verb.dep_ not in CLAUSAL or not marked_by(verb, marks):
            continue
        at = _finding_verb(verb, spans, finding)  # (None: no task's verb starts there)
        finder = next((j for j, t in enumerate(parsed.tasks) if t.lu_start == at), None)
        if finder is None:
            continue
        if not parsed.tasks[finder].arguments:
            dropped.add(finder)
        elif any(a.start <= task.lu_start < a.end for a in parsed.tasks[finder].arguments):
            dropped.add(k)
    if not dropped:
        return parsed
    return dataclasses.replace(parsed, tasks=[t for k, t in enumerate(parsed.tasks) if k not in dropped])


def finds_out(t, spans: Sequence[tuple[int, int]], finding: frozenset[int]) -> bool:
    """Whether the clause ``t`` heads says what a task finds out (:func:`_finding_verb`)."""
    return _finding_verb(t, spans, finding) is not None


def _finding_verb(t, spans: Sequence[tuple[int, int]], finding: frozenset[int]) -> int | None:
    """Where the verb of the task of ``finding`` whose finding the clause ``t`` heads says starts: the verb it hangs
    on, or the last task verb said before it ("go to the kitchen and check if the oven is off", spaCy's clause on
    "go"); None where neither finds something out."""
    if t.head.i in finding:
        return t.head.i
    before = [s for s, e in spans if e <= t.left_edge.i]
    return max(before) if before and max(before) in finding else None
