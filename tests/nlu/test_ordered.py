"""Tasks said in another order than they are to be done are put in that order (tcar_asp/nlu/ordered.py)."""

from __future__ import annotations

import pytest

from tcar_asp.dialogue.conversation import Conversation
from tcar_asp.kb.world import load_world
from tcar_asp.logic.solver import solve
from tcar_asp.nlu.ordered import order_tasks
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.tasks import Argument, ParsedInstruction, Task


@pytest.mark.parametrize("text, frames", [
    # a clause led by "after" is done first: "it" then takes up the mug ("What should I bring to you?" before)
    ("bring it to me after you take the mug", ["Taking", "Bringing"]),
    # ... one led by "before" after the task it hangs on
    ("before you close the fridge take the juice", ["Taking", "Closure"]),
    # ... and one said in the order it is done stays
    ("go to the kitchen before you bring me the mug", ["Motion", "Bringing"]),
    ("take the mug and bring it to me", ["Taking", "Bringing"]),
])
def test_tasks_are_in_the_order_they_are_done(parser, text, frames):
    assert [t.frame for t in parser.parse(text).tasks] == frames


def test_the_members_of_a_list_move_together(parser):
    tasks = parser.parse("bring me the mug and the book after you close the fridge").tasks
    assert [(t.frame, t.argument("Theme").text if t.argument("Theme") else None) for t in tasks] == [
        ("Closure", None), ("Bringing", "the mug"), ("Bringing", "the book")]


def test_a_clause_after_a_preposition_is_ordered_too():
    """"after taking the juice": the verb is the preposition's pcomp (spaCy), not marked."""
    doc, words = doc_from_text("close the fridge after taking the juice")
    close = Task("Closure", "close", 0.9, [Argument("Container_portal", "the fridge", 1, 3, "fridge", 1.0)],
                 lu_start=0, lu_end=1)
    take = Task("Taking", "taking", 0.9, [Argument("Theme", "the juice", 5, 7, "juice", 1.0)], lu_start=4, lu_end=5)
    parsed = ParsedInstruction(" ".join(words), list(words), [close, take])
    out = order_tasks(parsed, doc, frozenset({"after"}), frozenset({"before"}))
    assert [t.frame for t in out.tasks] == ["Taking", "Closure"]
    assert order_tasks(parsed, doc, frozenset(), frozenset()) is parsed  # no marker: unchanged


def test_the_plan_follows_the_order(parser):
    out = solve(parser.parse("bring it to me after you take the mug"), load_world(None))
    assert out.status == "planned" and out.plan[-1].action == "hand"
    assert out.plan[-1].args[0].endswith("#mug")


@pytest.mark.parametrize("text, tasks", [
    # the tagger finds no task in "taking", and the closing's Container_portal ran over the clause
    ("close the fridge after taking the juice", [("Taking", "Theme", "the juice"),
                                                 ("Closure", "Container_portal", "the fridge")]),
    # ... nor in "come" after "then" (spaCy's dep of "go"): the robot went to the kitchen and said nothing more
    ("go to the kitchen then come back", [("Motion", "Goal", "to the kitchen"), ("Motion", "Direction", "back")]),
])
def test_a_verb_leading_a_clause_of_a_task_is_a_task(parser, text, tasks):
    """parser._conjoined_units: a catalogue verb after a word of the catalogue's [ordering], as one conjoined."""
    found = [(t.frame, t.arguments[0].role, t.arguments[0].text) for t in parser.parse(text).tasks]
    assert found == tasks


@pytest.mark.parametrize("text, actions", [
    ("close the fridge after taking the juice", ["move", "open", "pick", "close"]),
    ("go to the kitchen then come back", ["move", "move", "move"]),
])
def test_a_task_found_so_is_done_in_order_unasked(parser, text, actions):
    """The task is the grammar's finding, so its confidence is its frame's share, not the tagger's (which missed
    it): both had asked "Is this task similar to taking?" (or "to moving?") first."""
    out = Conversation(load_world(None), parser).start(text)
    assert out.status == "planned" and out.question is None
    assert [s.action for s in out.plan] == actions


def test_a_task_the_grammar_finds_is_as_sure_as_its_frame(parser):
    """parser.frames: the tagger's detection is not what vouches for such a span (it had given 0.36)."""
    tasks = {t.lexical_unit: t for t in parser.parse("close the fridge after taking the juice").tasks}
    assert tasks["taking"].frame == "Taking" and tasks["taking"].confidence > 0.7


def test_a_conjoined_verb_the_tagger_found_is_vouched_for_too(parser):
    """The giving had 0.38 and asked "Is this task similar to giving?"."""
    text = "take the newspaper from bob and give it to alice"
    give = parser.parse(text).tasks[1]
    assert give.frame == "Giving" and give.confidence > 0.5
    out = Conversation(load_world(None), parser).start(text)
    assert out.status == "planned" and [(s.action, *s.args) for s in out.plan][-1][0] == "hand"
