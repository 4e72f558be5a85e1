"""A solve that also says what each task had to make true and what held when its plan ended.

The logic program states each task's goal (``goal/2`` from the templates)
and the fluents at every step, markers such as "found" included, in its PDDL
view (``rules/pddl.lp``), the part the PDDL exporter grounds after planning.
The evaluation reads the same view, so a gold goal and a predicted state are
compared in one vocabulary without knowing any fluent's name.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import clingo

from ..kb.world import World
from ..logic.solver import SolveOptions, solve_run
from ..outcome import Hints, Outcome
from ..tasks import ParsedInstruction

Atom = str  # a PDDL-view atom as text: name(args)


@dataclass
class SolvedRun:
    outcome: Outcome
    #: Task index -> the atoms its goal asks for (tasks the program plans for only).
    goals: dict[int, frozenset[Atom]] = field(default_factory=dict)
    #: Task index -> the atoms true when the plan of that task ended.
    states: dict[int, frozenset[Atom]] = field(default_factory=dict)
    #: The atoms true at the end of the whole plan.
    final: frozenset[Atom] = frozenset()
    #: The instruction and hints as solved (a task meant for each of several individuals copied per
    #: individual: solver.one_task_each), which a next turn's hints are about.
    parsed: ParsedInstruction | None = None
    hints: Hints | None = None

    def state_after(self, task: int | None) -> frozenset[Atom]:
        """What held when ``task``'s plan ended; the final state for a task without a plan of its own."""
        return self.states.get(task, self.final) if task is not None else self.final


def _atom(name: clingo.Symbol, args: clingo.Symbol) -> Atom:
    return f"{name}({', '.join(str(a) for a in args.arguments)})"


def solve_goals(parsed: ParsedInstruction, world: World, hints: Hints | None,
                options: SolveOptions) -> SolvedRun:
    """:func:`tcar_asp.logic.solver.solve`, plus goals and states when the run is planned."""
    outcome, run = solve_run(parsed, world, hints, options)
    if outcome.status != "planned":
        return SolvedRun(outcome, parsed=run.parsed, hints=run.hints)
    run.ground_later("pddl")
    syms = run.solve(run.settled) or []
    goals: dict[int, set[Atom]] = {}
    facts: dict[int, set[Atom]] = {}
    for s in syms:
        if s.match("pddl_goal", 3):
            goals.setdefault(s.arguments[0].number, set()).add(_atom(s.arguments[1], s.arguments[2]))
        elif s.match("pddl_fact", 3):
            facts.setdefault(s.arguments[0].number, set()).add(_atom(s.arguments[1], s.arguments[2]))
    last = max((end for _k, _s, end in run.segments), default=0)
    states = {k: frozenset(facts.get(end, ())) for k, _start, end in run.segments}
    return SolvedRun(outcome, {k: frozenset(v) for k, v in goals.items()}, states,
                     frozenset(facts.get(last, ())), run.parsed, run.hints)
