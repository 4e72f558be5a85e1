"""Plans and states out of the program's models, as the Outcome carries them.

The actions and fluents are whatever the rules show (``occurs/2``,
``state/2``, ``static_state/1``); nothing here knows their names.
"""

from __future__ import annotations

import heapq
from typing import Iterable, Sequence

import clingo

from ..outcome import Step
from .messages import text_of

Fluent = tuple[str, tuple[str, ...]]


def as_fluent(sym: clingo.Symbol) -> Fluent:
    return sym.name, tuple(text_of(a) for a in sym.arguments)


def as_step(sym: clingo.Symbol) -> Step:
    return Step(sym.name, [text_of(a) for a in sym.arguments])


def occurrences(symbols: Iterable[clingo.Symbol]) -> dict[int, clingo.Symbol]:
    """Step number -> action term, from ``occurs(A, T)`` atoms."""
    return {s.arguments[1].number: s.arguments[0] for s in symbols
            if s.match("occurs", 2)}


def steps(actions: dict[int, clingo.Symbol], first: int, last: int) -> list[Step]:
    return [as_step(actions[t]) for t in range(first, last + 1) if t in actions]


def state_at(symbols: Iterable[clingo.Symbol], t: int, untouched: Sequence[Fluent] = ()) -> list[Fluent]:
    """The fluents at step ``t`` the rules show, plus the ``untouched`` ones planning never carried, sorted.

    ``untouched`` comes sorted (the world's fluents are sorted once per world): merged with
    the few shown ones instead of sorting a big world's every fluent at each solve.
    """
    shown = sorted({as_fluent(s.arguments[0]) for s in symbols
                    if s.match("state", 2) and s.arguments[1].number == t})
    out: list[Fluent] = []
    for fl in heapq.merge(shown, untouched):
        if not out or out[-1] != fl:
            out.append(fl)
    return out


def fluent_strings(fluents: Sequence[Fluent]) -> set[str]:
    """Fluents as ``name(arg, ...)`` strings, handy for comparing states in tests and logs."""
    return {f"{name}({', '.join(args)})" for name, args in fluents}


class PlanError(Exception):
    """A plan that does not replay: an action not applicable, or the goal not reached."""


def replay_pddl(domain: str, problem: str, plan: Sequence[Step], to_pddl: dict[str, str],
                fluents: Sequence[str] | None = None) -> set[str]:
    """Replay ``plan`` on a PDDL problem with unified-planning's simulator; the final true atoms.

    Independent of clingo: the effects are rules/domain.pddl's, read by
    unified-planning.  A clingo action matches a PDDL action of the same name
    (or NAME__VARIANT) whose parameters contain its arguments in order.
    """
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import SequentialSimulator

    prob = PDDLReader().parse_problem_string(domain, problem)
    objects = {o.name: o for o in prob.all_objects}
    with SequentialSimulator(problem=prob) as sim:
        state = sim.get_initial_state()
        for i, step in enumerate(plan):
            state = _apply(sim, state, prob, objects, step, to_pddl, i)
        if not sim.is_goal(state):
            raise PlanError("the plan does not reach the goal")
        return _true_atoms(prob, state, fluents)


def _apply(sim, state, prob, objects, step: Step, to_pddl: dict[str, str], i: int):
    import itertools

    wanted = [objects[to_pddl.get(a, a)] for a in step.args]
    for action in prob.actions:
        if action.name != step.action and not action.name.startswith(step.action + "__"):
            continue
        n = len(action.parameters)
        for slots in itertools.combinations(range(n), len(wanted)):
            free = [j for j in range(n) if j not in slots]
            for extra in itertools.product(list(objects.values()), repeat=len(free)):
                params = [None] * n
                for j, o in zip(slots, wanted):
                    params[j] = o
                for j, o in zip(free, extra):
                    params[j] = o
                if sim.is_applicable(state, action, params):
                    return sim.apply(state, action, params)
    raise PlanError(f"step {i + 1} {step.action}{tuple(step.args)} is not applicable")


def _true_atoms(prob, state, names: Sequence[str] | None) -> set[str]:
    """The true atoms of the fluents ``names`` (all fluents if None)."""
    import itertools

    out = set()
    objs = list(prob.all_objects)
    for fl in prob.fluents:
        if names is not None and fl.name not in names:
            continue
        for args in itertools.product(objs, repeat=fl.arity):
            expr = prob.environment.expression_manager.FluentExp(fl, args)
            if state.get_value(expr).bool_constant_value():
                out.add(f"({' '.join([fl.name, *(a.name for a in args)])})")
    return out
