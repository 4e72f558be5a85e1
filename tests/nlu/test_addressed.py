"""The robot's name said to it, set off by a comma, is no argument (tcar_asp/nlu/addressed.py)."""

from __future__ import annotations

import pytest


@pytest.mark.parametrize("text, arguments", [
    # the extractor's second Theme "robot", which the list splitter made a second bringing of
    ("bring me the mug, robot", [{"Beneficiary": "me", "Theme": "the mug"}]),
    # the Category "the door closed , robot"
    ("is the door closed, robot", [{"Category": "the door closed"}]),
    ("take the book, robot, and put it on the table", [{"Theme": "the book"}, {"Theme": "it", "Goal": "on the table"}]),
])
def test_the_robots_name_set_off_by_a_comma_is_no_argument(parser, text, arguments):
    assert [{a.role: a.text for a in t.arguments} for t in parser.parse(text).tasks] == arguments


@pytest.mark.parametrize("text, words", [
    ("bring the robot the mug", "the robot"),    # not set off: a thing named so
    ("bring me the mug, the book", "the book"),  # not a name of the robot
])
def test_other_words_stay(parser, text, words):
    assert words in [a.text for t in parser.parse(text).tasks for a in t.arguments]
