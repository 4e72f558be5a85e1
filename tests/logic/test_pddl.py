"""The PDDL twin of the domain: exported problems solve to plans as long as clingo's.

rules/domain.pddl is kept beside rules/domain.lp; a real PDDL planner
(pyperplan's optimal search, through unified-planning) on the exported,
pruned problems must find plans of the same length as clingo's, task by task.
"""

from __future__ import annotations

import pytest

from build import instruction as I
from tcar_asp.logic import pddl, plans

up = pytest.importorskip("unified_planning")
pytest.importorskip("up_pyperplan")

from unified_planning.io import PDDLReader  # noqa: E402
from unified_planning.shortcuts import OneshotPlanner, get_environment  # noqa: E402

get_environment().credits_stream = None

SAMPLES = [
    I("Bring me the coke.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the coke", "coke")})),
    I("Take the mug and bring it to me.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
      ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")})),
    I("Put the keys in the fridge and close it.", ("Placing", "Put", {"Theme": ("the keys", "keys"), "Goal": ("in the fridge", "fridge")}),
      ("Closure", "close", {"Containing_object": ("it", "it")})),
    I("Turn on the tv and look at the remote.", ("Change_operational_state", "Turn", {"Operational_state": ("on", "on"), "Device": ("the tv", "tv")}),
      ("Perception_active", "look", {"Phenomenon": ("at the remote", "remote")})),
    I("Follow Alice and turn around.", ("Cotheme", "Follow", {"Cotheme": ("Alice", "alice")}),
      ("Change_direction", "turn", {"Direction": ("around", "around")})),
    I("Find the book and drop it.", ("Locating", "Find", {"Sought_entity": ("the book", "book")}),
      ("Taking", "take", {"Theme": ("it", "it")}), ("Releasing", "drop", {"Theme": ("it", "it")})),
    I("Bring the remote to the kitchen and the book to the bedroom.",  # the remote stays in the kitchen
      ("Bringing", "Bring", {"Theme": ("the remote", "remote"), "Goal": ("to the kitchen", "kitchen")}),
      ("Bringing", "Bring", {"Theme": ("the book", "book"), "Goal": ("to the bedroom", "bedroom")})),
    I("Close the fridge and bring me the coke.",  # the fridge closed again after the coke is out
      ("Closure", "Close", {"Container_portal": ("the fridge", "fridge")}),
      ("Bringing", "bring", {"Beneficiary": ("me", "me"), "Theme": ("the coke", "coke")})),
]


@pytest.mark.parametrize("parsed", SAMPLES, ids=[s.text for s in SAMPLES])
def test_pyperplan_finds_plans_as_long_as_clingos(world, parsed):
    export = pddl.build(parsed, world)
    domain = pddl.domain_file().read_text()
    assert export.problems
    for problem in export.problems:
        prob = PDDLReader().parse_problem_string(domain, problem.text)
        with OneshotPlanner(name="pyperplan-opt") as planner:
            result = planner.solve(prob)
        assert result.plan is not None
        assert len(result.plan.actions) == len(problem.plan), problem.text
        plans.replay_pddl(domain, problem.text, problem.plan, export.names.to_pddl, ())


def test_export_writes_domain_and_problems(world, tmp_path):
    domain, problem = pddl.export(SAMPLES[1], world, tmp_path)
    assert domain.read_text() == pddl.domain_file().read_text()
    assert problem.name == "problem.pddl" and (tmp_path / "problem-2.pddl").exists()
    prob = PDDLReader().parse_problem(str(domain), str(problem))
    names = {o.name for o in prob.all_objects}
    assert {"mug", "kitchen_table", "user"} <= names
    assert "remote" not in names and "tv" not in names  # pruned to what the tasks touch


def test_a_wrong_plan_does_not_replay(world):
    export = pddl.build(SAMPLES[0], world)
    problem = export.problems[0]
    broken = [s for s in problem.plan if s.action != "open"]  # picking from a closed fridge
    with pytest.raises(plans.PlanError):
        plans.replay_pddl(pddl.domain_file().read_text(), problem.text, broken, export.names.to_pddl, ())
