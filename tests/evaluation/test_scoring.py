"""Which task of a run a gold task is scored against when a list became several tasks of one verb."""

from __future__ import annotations

from tcar_asp.evaluation.scoring import last_member, match
from tcar_asp.tasks import Argument, Task


def _motion(*goals: tuple[str, int, int]) -> Task:
    return Task("Motion", "go", 1.0, [Argument("Goal", text, start, end) for text, start, end in goals],
                lu_start=0, lu_end=1)


KITCHEN, BATHROOM = ("to the kitchen", 1, 4), ("in the bathroom", 6, 9)
MEMBERS = [_motion(KITCHEN), _motion(BATHROOM)]  # "go to the kitchen and then in the bathroom", split


def test_a_gold_task_with_both_goals_is_done_when_the_last_member_is():
    gold = _motion(KITCHEN, BATHROOM)
    assert last_member(gold, MEMBERS, match(gold, MEMBERS)) == 1


def test_gold_tasks_of_one_member_each_are_scored_against_their_own():
    assert last_member(_motion(KITCHEN), MEMBERS, match(_motion(KITCHEN), MEMBERS)) == 0
    assert last_member(_motion(BATHROOM), MEMBERS, match(_motion(BATHROOM), MEMBERS)) == 1


def test_with_no_shared_argument_the_plain_match_stands():
    gold = _motion(("to the garden", 10, 13))
    assert last_member(gold, MEMBERS, match(gold, MEMBERS)) == 0
    assert last_member(gold, [], None) is None
