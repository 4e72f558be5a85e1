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

from ..tasks import ParsedInstruction, Task
from .conditional import marked_by

#: spaCy's labels of the clause a mark leads: on a verb ("check if ...") or its complement ("see if ...")
_CLAUSES = ("advcl", "ccomp")


def ask_once(parsed: ParsedInstruction, doc, marks: frozenset[str], finding_out: frozenset[str]) -> ParsedInstruction:
    """The instruction without the one of a finding-out task and its clause's task that asks nothing more."""
    if len(doc) != len(parsed.tokens) or not any(t.frame in finding_out for t in parsed.tasks):
        return parsed
    spans = [(t.lu_start, t.lu_end) for t in parsed.tasks if 0 <= t.lu_start < t.lu_end]
    finding = frozenset(t.lu_start for t in parsed.tasks if t.frame in finding_out and t.lu_start >= 0)
    dropped: set[int] = set()
    for k, task in enumerate(parsed.tasks):
        if not 0 <= task.lu_start < len(doc) or not in_clause_of_finding(doc[task.lu_start], spans, marks, finding):
            continue
        finder = _finder(parsed.tasks, doc[task.lu_start], finding)
        if finder is None:
            continue
        if not parsed.tasks[finder].arguments:
            dropped.add(finder)
        elif any(a.start <= task.lu_start < a.end for a in parsed.tasks[finder].arguments):
            dropped.add(k)
    if not dropped:
        return parsed
    return dataclasses.replace(parsed, tasks=[t for k, t in enumerate(parsed.tasks) if k not in dropped])


def in_clause_of_finding(verb, spans: Sequence[tuple[int, int]], marks: frozenset[str],
                         finding: frozenset[int]) -> bool:
    """Whether the verb's clause, led by one of ``marks``, says what a task of ``finding`` finds out."""
    return verb.dep_ in _CLAUSES and marked_by(verb, marks) and finds_out(verb, spans, finding)


def finds_out(t, spans: Sequence[tuple[int, int]], finding: frozenset[int]) -> bool:
    """Whether the clause ``t`` heads says what a task finds out: it hangs on a verb of ``finding``, or the last task
    verb said before it is one ("go to the kitchen and check if the oven is off", spaCy's clause on "go")."""
    before = [s for s, e in spans if e <= t.left_edge.i]
    return t.head.i in finding or (bool(before) and max(before) in finding)


def _finder(tasks: Sequence[Task], verb, finding: frozenset[int]) -> int | None:
    """The index of the finding-out task the clause of ``verb`` belongs to."""
    start = verb.head.i if verb.head.i in finding else max(s for s in finding if s < verb.left_edge.i)
    return next((k for k, t in enumerate(tasks) if t.lu_start == start), None)
