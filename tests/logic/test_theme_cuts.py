"""Where a theme's words end, decided by the world (world.lp cut_at/3).

"take the pen near the bottle" is a taking when the pen is near the bottle and a
bringing there when it is not.  The parses are built by hand so that each case
starts from the reading the world must overrule; the phrases come from the real
spaCy pipeline, as the parser gives them.
"""

from __future__ import annotations

import dataclasses

import pytest

from build import W, instruction as I
from checking import solve_checked
from tcar_asp import config
from tcar_asp.kb.world import load_world
from tcar_asp.nlu import features
from tcar_asp.nlu.pipeline import docs_from_words


@pytest.fixture
def world():
    """The bundled house: the pen and the keyboard on the desk, the bottle on the kitchen table."""
    return load_world(config.kb_dir() / "worlds" / "house.ttl")


def with_phrases(parsed):
    doc = docs_from_words([parsed.tokens])[0]
    return dataclasses.replace(parsed, phrases=features.phrases(doc))


def args(out, k: int = 0) -> list[tuple[str, str]]:
    return [(a.role, a.text) for a in out.tasks[k].arguments]


def test_a_phrase_false_of_the_theme_says_where_it_goes(world):
    # the pen is on the desk, the bottle on the kitchen table: read as a taking, the world brings it
    parsed = with_phrases(I("take the pen near the bottle", ("Taking", "take", {
        "Theme": ("the pen near the bottle", "pen")}, [("Taking", 0.9), ("Bringing", 0.1)])))
    out = solve_checked(parsed, world)
    assert out.status == "planned", out.explanation
    assert out.tasks[0].frame == "Bringing"
    assert args(out) == [("Theme", "the pen"), ("Goal", "near the bottle")]
    assert ("hasobject", (W + "kitchen_table", W + "pen")) in out.final_state


def test_a_phrase_false_of_a_theme_the_next_task_takes_on_only_describes_it(world):
    # "take the pen near the bottle and bring it to me": "it" is the pen, and the next task says where it
    # goes, so the pen is taken from where it is (the desk), not brought to the bottle first
    parsed = with_phrases(I("take the pen near the bottle and bring it to me",
                            ("Taking", "take", {"Theme": ("the pen near the bottle", "pen")},
                             [("Taking", 0.9), ("Bringing", 0.1)]),
                            ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("me", "me")})))
    out = solve_checked(parsed, world)
    assert out.status == "planned", out.explanation
    assert [t.frame for t in out.tasks] == ["Taking", "Bringing"]
    assert args(out) == [("Theme", "the pen near the bottle")]
    assert [s.action for s in out.plan].count("put") == 0  # never put down near the bottle on the way
    # a goal marker still says where it goes first
    parsed = with_phrases(I("take the pen to the kitchen and bring it to me",
                            ("Taking", "take", {"Theme": ("the pen to the kitchen", "pen")}),
                            ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("me", "me")})))
    out = solve_checked(parsed, world)
    assert out.tasks[0].frame == "Bringing" and args(out) == [("Theme", "the pen"), ("Goal", "to the kitchen")]


def test_a_goal_marker_is_never_where_the_theme_is(world):
    # no Bringing among the parser's readings: the Taking reading implies it (templates.lp cut_reading/2)
    parsed = with_phrases(I("take the pen to the kitchen", ("Taking", "take", {
        "Theme": ("the pen to the kitchen", "pen")})))
    out = solve_checked(parsed, world)
    assert out.tasks[0].frame == "Bringing" and args(out) == [("Theme", "the pen"), ("Goal", "to the kitchen")]
    assert ("at_robot", (W + "kitchen",)) in out.final_state and ("holds", (W + "pen",)) in out.final_state


def test_the_theme_keeps_the_phrases_true_of_it(world):
    parsed = with_phrases(I("take the pen on the desk near the bottle", ("Taking", "take", {
        "Theme": ("the pen on the desk near the bottle", "pen")}, [("Taking", 0.9), ("Bringing", 0.1)])))
    out = solve_checked(parsed, world)
    assert out.tasks[0].frame == "Bringing"
    assert args(out) == [("Theme", "the pen on the desk"), ("Goal", "near the bottle")]


def test_a_goal_where_the_theme_already_is_describes_it(world):
    # the pen is beside the keyboard (both on the desk): "near the keyboard" says which pen, so it is taken
    parsed = with_phrases(I("take the pen near the keyboard", ("Bringing", "take", {
        "Theme": ("the pen", "pen"), "Goal": ("near the keyboard", "keyboard")},
        [("Bringing", 0.9), ("Taking", 0.1)])))
    out = solve_checked(parsed, world)
    assert out.tasks[0].frame == "Taking"
    assert args(out) == [("Theme", "the pen near the keyboard")]
    assert ("holds", (W + "pen",)) in out.final_state


def test_without_a_reading_that_has_no_goal_the_parsers_goal_stays(world):
    # "bring" has no Taking reading: its goal is not taken into the theme, whatever the world says
    parsed = with_phrases(I("bring the pen near the keyboard", ("Bringing", "bring", {
        "Theme": ("the pen", "pen"), "Goal": ("near the keyboard", "keyboard")})))
    out = solve_checked(parsed, world)
    assert out.tasks[0].frame == "Bringing"
    assert args(out) == [("Theme", "the pen"), ("Goal", "near the keyboard")]


def test_without_world_context_nothing_is_cut(world):
    from tcar_asp.logic.solver import SolveOptions, solve

    parsed = with_phrases(I("take the pen near the bottle", ("Taking", "take", {
        "Theme": ("the pen near the bottle", "pen")}, [("Taking", 0.9), ("Bringing", 0.1)])))
    out = solve(parsed, world, options=SolveOptions(use_world_context=False))
    assert out.tasks[0].frame == "Taking" and args(out) == [("Theme", "the pen near the bottle")]


def test_a_phrase_followed_by_one_true_of_the_theme_is_no_goal(world):
    # what follows a goal never says where the thing is: the pen on the desk, whatever "near the bottle" says
    parsed = with_phrases(I("take the pen near the bottle on the desk", ("Taking", "take", {
        "Theme": ("the pen near the bottle on the desk", "pen")}, [("Taking", 0.9), ("Bringing", 0.1)])))
    out = solve_checked(parsed, world)
    assert out.tasks[0].frame == "Taking" and args(out) == [("Theme", "the pen near the bottle on the desk")]


def test_only_the_parsers_own_frame_is_cut_and_only_at_places(world):
    # a release is no reading whose theme the world cuts, though a Taking was among the alternatives
    parsed = with_phrases(I("drop the pen on the desk", ("Releasing", "drop", {
        "Theme": ("the pen", "pen"), "Goal": ("on the desk", "desk")}, [("Releasing", 0.9), ("Taking", 0.05)])))
    assert args(solve_checked(parsed, world)) == [("Theme", "the pen"), ("Goal", "on the desk")]
    # "for me" says for whom, not where: never tested, never a cut
    parsed = with_phrases(I("take a pen for me", ("Taking", "take", {"Theme": ("a pen for me", "pen")})))
    assert args(solve_checked(parsed, world)) == [("Theme", "a pen for me")]


def test_the_members_of_a_list_go_where_the_last_one_goes(world):
    # "take the mug and the book on the coffee table on the sofa", the list split into one taking per member
    # and spaCy hanging "on the sofa" on the table: the book is on the coffee table, so the sofa is where it
    # goes (the phrase that ends another is tested too), and the mug, listed with it, goes there as well
    parsed = with_phrases(I("take the mug and the book on the coffee table on the sofa",
                            ("Taking", "take", {"Theme": ("the mug", "mug")}, [("Taking", 0.6), ("Bringing", 0.4)]),
                            ("Taking", "take", {"Theme": ("the book on the coffee table on the sofa", "book")},
                             [("Taking", 0.6), ("Bringing", 0.4)])))
    parsed.tasks[1] = dataclasses.replace(parsed.tasks[1], lu_start=parsed.tasks[0].lu_start,
                                          lu_end=parsed.tasks[0].lu_end)
    out = solve_checked(parsed, world)
    assert out.status == "planned", out.explanation
    assert [t.frame for t in out.tasks] == ["Bringing", "Bringing"]
    assert args(out, 1) == [("Theme", "the book on the coffee table"), ("Goal", "on the sofa")]
    assert {("hasobject", (W + "sofa", W + o)) for o in ("mug", "book")} <= set(out.final_state)
    # not a list: each taking stays a taking
    alone = with_phrases(I("take the mug and take the book", ("Taking", "take", {"Theme": ("the mug", "mug")}),
                           ("Taking", "take", {"Theme": ("the book", "book")})))
    assert [t.frame for t in solve_checked(alone, world).tasks] == ["Taking", "Taking"]


def test_what_is_sought_starts_at_for_inside_the_place_s_words(world):
    # the parser gave one Ground "in the kitchen for the mug": "for" leads what is sought (templates.lp
    # lead_role/3), so the place's words end before it
    parsed = with_phrases(I("look in the kitchen for the mug", ("Locating", "look", {
        "Ground": ("in the kitchen for the mug", "kitchen")})))
    out = solve_checked(parsed, world)
    assert out.status == "planned", (out.explanation, out.question)
    assert args(out) == [("Ground", "in the kitchen"), ("Sought_entity", "for the mug")]
    assert out.tasks[0].entities["Sought_entity"] == W + "mug"
