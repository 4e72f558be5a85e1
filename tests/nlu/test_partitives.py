"""A phrase the extractor cut off a noun-less theme is the theme's (tcar_asp/nlu/partitives.py), with the real parser."""

from __future__ import annotations

import pytest


@pytest.mark.parametrize("text, theme, goal", [
    ("put two of the mugs in the sink", "two of the mugs", "in the sink"),
    ("put all of the mugs in the sink", "all of the mugs", "in the sink"),
    ("put one of the mugs on the coffee table", "one of the mugs", "on the coffee table"),
    ("put everything from the coffee table in the sink", "everything from the coffee table", "in the sink"),
])
def test_what_a_count_or_everything_is_of_belongs_to_the_theme(parser, text, theme, goal):
    task, = parser.parse(text).tasks
    assert (task.argument("Theme").text, task.argument("Goal").text) == (theme, goal)


def test_a_theme_that_names_its_thing_keeps_the_goal_after_it(parser):
    """A personal pronoun names a thing: "on the table in the kitchen" is where it goes, all of it."""
    task, = parser.parse("put it on the table in the kitchen").tasks
    assert (task.argument("Theme").text, task.argument("Goal").text) == ("it", "on the table in the kitchen")


def test_the_extractors_cut_is_mended_whatever_the_taggers_learned():
    """The misread itself, given: Theme "two", Goal "of the mugs in the sink"."""
    from tcar_asp.nlu.partitives import join_partitives
    from tcar_asp.nlu.pipeline import doc_from_text
    from tcar_asp.tasks import Argument, ParsedInstruction, Task

    text = "put two of the mugs in the sink"
    doc, words = doc_from_text(text)
    task = Task("Placing", "put", 1.0, [Argument("Theme", "two", 1, 2, head="two"),
                                        Argument("Goal", "of the mugs in the sink", 2, 8, head="mugs")], 0, 1)
    mended, = join_partitives(ParsedInstruction(text, list(words), [task]), doc).tasks
    assert [(a.role, a.text, a.head) for a in mended.arguments] == [("Theme", "two of the mugs", "two"),
                                                                     ("Goal", "in the sink", "sink")]
    one = Task("Placing", "put", 1.0, [Argument("Theme", "two", 1, 2, head="two"),
                                       Argument("Goal", "of the mugs", 2, 5, head="mugs")], 0, 1)
    doc, words = doc_from_text("put two of the mugs")
    mended, = join_partitives(ParsedInstruction("put two of the mugs", list(words), [one]), doc).tasks
    assert [(a.role, a.text) for a in mended.arguments] == [("Theme", "two of the mugs")]
