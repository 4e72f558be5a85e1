"""Every plan a logic test sees is replayed on rules/domain.pddl by unified-planning's simulator."""

from __future__ import annotations

from tcar_asp.logic import pddl, plans
from tcar_asp.logic.solver import SolveOptions
from tcar_asp.outcome import Hints, Outcome

#: The world fluents both sides keep (the PDDL helpers and markers aside).
WORLD_FLUENTS = ("at_robot", "holds", "hasobject", "current_state")
PDDL_VALUE = {"on": "s_on", "off": "s_off", "open": "s_open", "closed": "s_closed"}


def solve_checked(parsed, world, hints: Hints | None = None, options: SolveOptions | None = None) -> Outcome:
    """solve(), and for a plan: replay it task by task and compare the final state with clingo's."""
    export = pddl.build(parsed, world, hints, options) if _planned(parsed, world, hints, options) else None
    if export is None:
        from tcar_asp.logic.solver import solve
        return solve(parsed, world, hints, options)
    domain = pddl.domain_file().read_text()
    atoms: set[str] = set()
    for problem in export.problems:
        atoms = plans.replay_pddl(domain, problem.text, problem.plan, export.names.to_pddl, WORLD_FLUENTS)
    if export.problems:
        assert atoms == relevant_state(export), "clingo's final state differs from the replayed one"
    return export.outcome


def _planned(parsed, world, hints, options) -> bool:
    from tcar_asp.logic.solver import solve
    out = solve(parsed, world, hints, options)
    return out.status == "planned" and bool(out.plan)


def relevant_state(export: pddl.Export) -> set[str]:
    """clingo's final state over the objects the PDDL problems name, in PDDL syntax."""
    names = export.names.to_pddl
    out = set()
    for name, args in export.outcome.final_state:
        if all(a in names or a in PDDL_VALUE for a in args):
            out.add("(" + " ".join([name, *(PDDL_VALUE.get(a) or names[a] for a in args)]) + ")")
    return out
