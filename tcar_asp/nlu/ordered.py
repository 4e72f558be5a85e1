"""Tasks said in another order than they are to be done: "close the fridge after you take the juice".

The rules plan an instruction's tasks in the order they come, and a pronoun takes up what an earlier
task was about.  A clause led by one of the catalogue's ``[ordering] earlier`` words ("after") says
what is done first, one led by a ``later`` word ("before") what is done after the task it hangs on;
said the other way round, the robot closed the fridge (already closed) and then opened it to take the
juice, and "bring it to me after you take the mug" had no mug for "it".  The parse therefore puts the
tasks in the order they are to be done.

The clause is found by spaCy's parse only: its marker is the ``mark`` of the task's verb ("after you
take the juice") or the preposition whose ``pcomp`` the verb is ("after taking the juice"), and the
task it is ordered against is the one whose verb the clause hangs on.  The tasks of one verb (a list's
members, nlu/coordination.py) move together.  HuRIC has no command with such a clause.
"""

from __future__ import annotations

import dataclasses
from typing import Sequence

from ..tasks import ParsedInstruction, Task


def order_tasks(parsed: ParsedInstruction, doc, earlier: frozenset[str],
                later: frozenset[str]) -> ParsedInstruction:
    """The instruction with its tasks in the order they are to be done (unchanged if no clause orders them)."""
    markers = earlier | later
    if len(doc) != len(parsed.tokens) or not any(w.lower() in markers for w in parsed.tokens):
        return parsed
    units = _units(parsed.tasks)
    for unit in list(units):
        clause = _clause(doc, parsed.tasks[unit[0]], markers)
        if clause is None:
            continue
        marker, host = clause
        other = next((u for u in units if u is not unit and _evokes(parsed.tasks[u[0]], host)), None)
        if other is None:
            continue
        i, j = units.index(unit), units.index(other)
        if (marker in earlier and i > j) or (marker in later and i < j):
            units.remove(unit)
            j = units.index(other)
            units.insert(j if marker in earlier else j + 1, unit)
    tasks = [parsed.tasks[k] for unit in units for k in unit]
    return dataclasses.replace(parsed, tasks=tasks) if tasks != parsed.tasks else parsed


def _units(tasks: Sequence[Task]) -> list[list[int]]:
    """The tasks' indices, those of one verb said together in one unit."""
    units: list[list[int]] = []
    for k, task in enumerate(tasks):
        if units and task.lu_start >= 0 and tasks[units[-1][0]].lu_start == task.lu_start:
            units[-1].append(k)
        else:
            units.append([k])
    return units


def _clause(doc, task: Task, markers: frozenset[str]) -> tuple[str, int] | None:
    """(marker, position of the word the clause hangs on) of a task whose verb leads a clause one of ``markers``
    introduces; None otherwise."""
    if not 0 <= task.lu_start < task.lu_end <= len(doc):
        return None
    for tok in doc[task.lu_start:task.lu_end]:
        mark = next((c for c in tok.children if c.dep_ == "mark" and c.lower_ in markers), None)
        if mark is not None and tok.head.i != tok.i:
            return mark.lower_, tok.head.i
        if tok.dep_ == "pcomp" and tok.head.lower_ in markers and tok.head.head.i != tok.head.i:
            return tok.head.lower_, tok.head.head.i
    return None


def _evokes(task: Task, position: int) -> bool:
    """Whether the task's verb is said at ``position``."""
    return task.lu_start <= position < task.lu_end
