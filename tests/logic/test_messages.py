"""Message templates: the words of frames/questions.toml filled in, agreeing with what they are said of."""

from __future__ import annotations

import clingo
import pytest

from build import W
from tcar_asp import config
from tcar_asp.errors import ConfigError
from tcar_asp.kb.world import load_world
from tcar_asp.logic.messages import Speaker, fill, listed, plural


@pytest.mark.parametrize("phrase, many", [
    ("the keys", True), ("the glasses", True), ("the mug and the plate", True), ("you", True),
    ("the mug", False), ("the kitchen table", False), ("alice", False), ("the glass", False), ("", False),
])
def test_plural_reads_the_phrase_head(phrase, many):
    assert plural(phrase) is many


def test_an_agreeing_placeholder_takes_the_plural_form_only_for_a_plural_argument():
    tpl = "I did not know where {0} {0:is|are}; I take it that {0:it|they} {0:is|are} {1} {2}."
    assert fill(tpl, {}, ["the keys", "on", "the bed"]) == \
        "I did not know where the keys are; I take it that they are on the bed."
    assert fill(tpl, {}, ["the mug", "on", "the bed"]) == \
        "I did not know where the mug is; I take it that it is on the bed."
    assert fill("whether {Item} {Item:is|are} red", {"Item": "the shoes"}) == "whether the shoes are red"
    assert fill("I'll take {0:it|them}", {}, ["the slippers"]) == "I'll take them"


def test_an_article_placeholder_agrees_with_the_word_it_is_said_of():
    """"a kitchen", "an oven" ([articles]), and no article for a plural: "people cannot be grasped"."""
    tpl = "{1:a} cannot be grasped."
    assert [fill(tpl, {}, ["x", w]) for w in ("kitchen", "oven", "people")] == [
        "a kitchen cannot be grasped.", "an oven cannot be grasped.", "people cannot be grasped."]


def test_a_template_that_cannot_be_filled_gives_way_to_the_next_and_a_bad_spec_is_a_config_error():
    assert fill(["{Goal} first", "{0} then"], {}, ["this"]) == "this then"
    with pytest.raises(ConfigError, match="singular.plural"):
        fill("{0:frobnicate}", {}, ["the mug"])


def _e(local: str) -> clingo.Symbol:
    return clingo.Function("e", [clingo.String(W + local)])


def test_what_one_message_says_of_several_individuals_is_said_once_of_all_of_them():
    speaker = Speaker(load_world(config.kb_dir() / "worlds" / "house.ttl"))
    here = (clingo.Function("w", [clingo.String("in")]), _e("fridge"))
    said = speaker.sentences("answers", [(0, "located_at", (_e(x), *here)) for x in ("milk", "juice", "coke", "yogurt")]
                             + [(0, "located_at", (_e("mug"), clingo.Function("w", [clingo.String("on")]),
                                                   _e("kitchen_table")))]
                             + [(1, "located_at", (_e("coke"), *here))])
    # four names make a list spaCy does not read as plural: the list itself says it is
    assert said == ["The milk, the juice, the coke and the yogurt are in the fridge.", "The mug is on the kitchen table.",
                    "The coke is in the fridge."]


def test_a_note_several_tasks_give_of_different_individuals_is_said_once_of_all_of_them():
    """"turn everything off" said "Nothing to do for the oven: that is already the case." once per device; an answer
    stays each question's own (above)."""
    speaker = Speaker(load_world(config.kb_dir() / "worlds" / "house.ttl"))
    notes = [(0, "already_one", (_e("oven"),)), (1, "found_at", (_e("milk"), clingo.Function("w", [clingo.String("in")]),
                                                                 _e("fridge"))),
             (2, "already_one", (_e("tv"),)), (3, "already_one", (_e("tv"),)), (4, "already", ())]
    assert speaker.sentences("notes", notes, across=True) == [
        "Nothing to do for the oven and the tv: that is already the case.", "The milk is in the fridge.",
        "That is already the case."]
    assert len(speaker.sentences("notes", notes)) == 4  # one task's messages only


def test_names_are_listed_with_the_tables_separators():
    assert listed(["a", "b", "c"], {"separator": ", ", "last_separator": " or "}) == "a, b or c"
    assert listed(["a", "b"], {}, " and ") == "a and b"
    assert listed(["a"], {}) == "a"
