"""A preposition left at the end of a question is no word of an argument (tcar_asp/nlu/stranded.py)."""

from __future__ import annotations

import pytest


def _words(parser, text):
    return [a.text for t in parser.parse(text).tasks for a in t.arguments]


@pytest.mark.parametrize("text, gone, kept", [
    # the extractor's Location "in", which the world looked for ("There is no in in this world.")
    ("which room am i in", "in", "i"),
    ("what room is the tv in", "in", "the tv"),
    # ... and its Theme "the mug on"
    ("what is the mug on", "the mug on", "the mug"),
])
def test_a_preposition_whose_object_opens_the_question_is_cut_off(parser, text, gone, kept):
    words = _words(parser, text)
    assert gone not in words and kept in words, words


@pytest.mark.parametrize("text, word", [
    ("what is on", "on"),               # a state, with nothing between the wh-word and it
    ("which light is on", "on"),        # ... nor after the wh-phrase
    ("put the mug on the table", "on the table"),  # an object of its own
])
def test_a_preposition_that_is_not_left_behind_stays(parser, text, word):
    assert any(word in w for w in _words(parser, text)), _words(parser, text)
