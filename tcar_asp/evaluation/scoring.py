"""Scoring one run against its gold: identified, planned, correct, and why not.

Counts are per gold task (frame instance), as in the paper's tables.  A task
is identified when a task the run acts on has its frame and shares a token of
its lexical unit: the parser's reading, or the one the world chose instead of
it (a system with world context may re-read "take the salt box" as taking);
``parser_identified`` is the parser's own reading alone, the paper's measure,
the same in every system.  It has a plan when the run ends planned (answered or planned
for an informational frame, which may be a question or a descriptive clause;
refused with the catalogue's reason for an unsupported one) and the task was
identified; it is correct when, in addition, the gold task's goal atoms hold
when the plan of the matching predicted task ends (for an informational
frame: the predicted task denotes the gold individuals).
A task that is not correct gets one reason class, so errors can be worked
down class by class.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass

from .. import catalogue
from ..corpus.model import Command
from ..outcome import Outcome
from ..tasks import ParsedInstruction, Task
from .gold import GoldRun
from .goals import SolvedRun

# Reason classes, in the order they are tested.
MISPARSE = "misparse"
UNSUPPORTED = "unsupported frame"
UNANSWERED = "question unanswered"
MISSING_GROUNDING = "missing grounding"
NO_PLAN = "no plan"
WRONG_PLAN = "wrong plan"
NO_GOLD = "no gold plan"
CLASSES = (MISPARSE, UNSUPPORTED, UNANSWERED, MISSING_GROUNDING, NO_PLAN, WRONG_PLAN, NO_GOLD)

REFUSED = ("infeasible", "not_understood")


@dataclass
class TaskResult:
    command: str
    group: str
    task: int  # index of the gold task in spoken order
    frame: str
    kind: str  # the catalogue's kind of the gold frame
    identified: bool
    planned: bool
    correct: bool
    status: str
    failure: str | None = None
    detail: str = ""
    parser_identified: bool = False

    def to_json(self) -> dict:
        return asdict(self)


def overlaps(a: Task, b: Task) -> bool:
    return a.lu_start < b.lu_end and b.lu_start < a.lu_end


def match(gold: Task, predicted: list[Task]) -> int | None:
    """Index of the predicted task with the gold frame and an overlapping lexical unit."""
    return next((i for i, p in enumerate(predicted) if p.frame == gold.frame and overlaps(gold, p)), None)


def last_member(gold: Task, predicted: list[Task], first: int | None) -> int | None:
    """The last of the tasks a list in one argument became that the gold task covers (nlu/coordination.py).

    "go to the kitchen and then in the bathroom" is two tasks of one lexical unit; a gold task
    with both goals is done when the second is, one with only the first when the first is.
    Those are the tasks of the gold frame and lexical unit with an argument of the gold task's
    (same role, overlapping words); with none of them, ``first`` (the plain match).
    """
    if first is None:
        return None
    covered = [i for i, p in enumerate(predicted)
               if p.frame == gold.frame and overlaps(gold, p) and _shares_argument(gold, p)]
    return covered[-1] if covered else first


def _shares_argument(gold: Task, predicted: Task) -> bool:
    return any(a.role == b.role and a.start < b.end and b.start < a.end
               for a in gold.arguments for b in predicted.arguments if a.start >= 0 and b.start >= 0)


def frame_kind(frame: str) -> str:
    info = catalogue.frames().get(frame)
    return info.kind if info else "unknown"


def refused_as_unsupported(outcome: Outcome, frame: str) -> bool:
    """The run refused the instruction and told the catalogue's reason for ``frame``."""
    info = catalogue.frames().get(frame)
    return bool(info and info.reason and outcome.status in REFUSED
                and info.reason.lower() in (outcome.explanation or "").lower())


def refused_for_unsupported(outcome: Outcome) -> str | None:
    """The unsupported frame the run was refused for, if any."""
    for name, info in catalogue.frames().items():
        if info.kind == "unsupported" and refused_as_unsupported(outcome, name):
            return name
    return None


def argument_differences(gold: Task, predicted: Task | None) -> list[str]:
    """Roles whose words the parser got differently from the annotation (empty: the same)."""
    if predicted is None:
        return []
    diffs = []
    pred = {a.role: a for a in predicted.arguments}
    for a in gold.arguments:
        p = pred.pop(a.role, None)
        if p is None:
            diffs.append(f"{a.role} '{a.text}' not found")
        elif (p.start, p.end) != (a.start, a.end) and p.start >= 0:
            diffs.append(f"{a.role} '{p.text}' instead of '{a.text}'")
    diffs += [f"{r} '{p.text}' not annotated" for r, p in pred.items() if p.source == "instruction"]
    return diffs


def _entities_right(ti: int, gold_run: GoldRun, task: Task | None) -> tuple[bool, str]:
    """For an informational task: does the predicted task denote the gold individuals?"""
    expected = {role: iri for (t, role), iri in gold_run.referents.items() if t == ti}
    if gold_run.outcome is not None and ti < len(gold_run.outcome.tasks):
        expected = {**gold_run.outcome.tasks[ti].entities, **expected}
    got = task.entities if task else {}
    wrong = [f"{r}: {got.get(r)} instead of {iri}" for r, iri in expected.items() if got.get(r) != iri]
    return not wrong, "; ".join(wrong)


def score_command(command: Command, gold_run: GoldRun, parsed: ParsedInstruction,
                  run: SolvedRun, unanswered: str | None = None) -> list[TaskResult]:
    """One TaskResult per gold task of the command.

    ``unanswered`` says why the dialogue ended with a question pending (None:
    it did not, or the system has no dialogue).
    """
    results = []
    outcome = run.outcome
    gold = gold_run.instruction
    blocker = refused_for_unsupported(outcome)
    for ti, g in enumerate(gold.tasks):
        kind = frame_kind(g.frame)
        pi = match(g, parsed.tasks)
        oi = last_member(g, outcome.tasks, match(g, outcome.tasks))
        # the reading acted on; with no task in the outcome (not understood) the parse is all there is
        identified = oi is not None if outcome.tasks else pi is not None
        # the outcome's version of the task (the run may add entities and dialogue arguments)
        task = outcome.tasks[oi] if oi is not None else None
        detail = ""
        if kind == "unsupported":
            planned = correct = identified and refused_as_unsupported(outcome, g.frame)
        elif kind == "informational":
            # answered, or (a descriptive clause: "take the coke that is in the kitchen") part of a plan
            planned = identified and outcome.status in ("answered", "planned")
            correct, detail = _entities_right(ti, gold_run, task) if planned else (False, "")
        else:
            planned = identified and outcome.status == "planned"
            goal = gold_run.goal(ti)
            correct = planned and goal is not None and goal <= run.state_after(oi if oi is not None else pi)
        failure = None
        if not correct:
            failure, why = classify(command, ti, g, kind, identified, planned, task, run,
                                    gold_run, blocker, unanswered)
            detail = "; ".join(x for x in (why, detail) if x)
        results.append(TaskResult(command.id, command.group, ti, g.frame, kind, identified, planned,
                                  correct, outcome.status, failure, detail, parser_identified=pi is not None))
    return results


def classify(command: Command, ti: int, g: Task, kind: str, identified: bool, planned: bool,
             task: Task | None, run: SolvedRun, gold_run: GoldRun, blocker: str | None,
             unanswered: str | None) -> tuple[str, str]:
    """The reason class of a task that is not correct, and a line saying what happened."""
    outcome = run.outcome
    if not identified:
        found = ", ".join(f"{p.frame} '{p.lexical_unit}'" for p in outcome.tasks) or "no task"
        return MISPARSE, f"frame {g.frame} '{g.lexical_unit}' not identified (read as: {found})"
    if kind == "unsupported":
        return UNSUPPORTED, f"not refused with the catalogue's reason (status {outcome.status})"
    if blocker and blocker != g.frame:
        return UNSUPPORTED, f"instruction refused for the unsupported frame {blocker}"
    diffs = argument_differences(g, task)
    if outcome.status == "needs_input":
        q = outcome.question
        asked = f"{q.kind} {q.role or ''} of task {q.task}: {q.text}" if q else "a question"
        why = unanswered or "no dialogue in this system"
        return UNANSWERED, f"pending {asked} ({why})" + (f"; parser: {', '.join(diffs)}" if diffs else "")
    gold_missing = [r for (t, r) in _unreferenced(gold_run, ti)]
    if not gold_run.solved:
        reason = (gold_run.error or (gold_run.outcome.explanation if gold_run.outcome else "") or "").strip()
        if gold_missing:
            return MISSING_GROUNDING, (f"gold run {_status(gold_run)} and no individual in the semantic map for "
                                       f"{', '.join(gold_missing)}: {reason}")
        return NO_GOLD, f"the annotation itself gets no plan ({_status(gold_run)}: {reason})"
    if outcome.status in REFUSED:
        why = f"{outcome.status}: {outcome.explanation or ''}".strip()
        if diffs:
            return MISPARSE, f"arguments: {', '.join(diffs)} -> {why}"
        ungrounded = _ungrounded_roles(task, ti, gold_run)
        if ungrounded:
            return MISSING_GROUNDING, f"no individual for {', '.join(ungrounded)} -> {why}"
        return NO_PLAN, why
    if diffs:
        return MISPARSE, f"arguments: {', '.join(diffs)} -> {outcome.status} but wrong"
    if not planned:
        return NO_PLAN, f"status {outcome.status}"
    if kind == "informational":
        return WRONG_PLAN, f"{outcome.status} about other individuals than the annotation's"
    return WRONG_PLAN, _goal_difference(ti, g, run, gold_run)


def _status(gold_run: GoldRun) -> str:
    return gold_run.outcome.status if gold_run.outcome else "failed"


def _unreferenced(gold_run: GoldRun, ti: int) -> list[tuple[int, str]]:
    """Gold elements of task ``ti`` grounded to an atom the map does not hold, and not resolved otherwise."""
    solved = gold_run.outcome.tasks[ti].entities if gold_run.outcome and ti < len(gold_run.outcome.tasks) else {}
    return [(t, role) for (t, role) in gold_run.unmapped if t == ti and role not in solved]


def _ungrounded_roles(task: Task | None, ti: int, gold_run: GoldRun) -> list[str]:
    """Roles the gold grounds to an individual but the run left without one."""
    got = task.entities if task else {}
    return [role for (t, role) in gold_run.referents if t == ti and role not in got]


def _goal_difference(ti: int, g: Task, run: SolvedRun, gold_run: GoldRun) -> str:
    goal = gold_run.goal(ti)
    if goal is None:
        return "no gold goal for this task"
    j = match(g, run.outcome.tasks)
    missing = sorted(goal - run.state_after(j))
    return "goal not reached: " + ", ".join(_short(a) for a in missing[:4])


def _short(atom: str) -> str:
    """An atom with its IRIs cut to their local names, for people reading the list."""
    return re.sub(r'"[^"]*#([^"#]*)"', r"\1", atom)
