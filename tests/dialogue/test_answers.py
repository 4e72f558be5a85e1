"""Replies as people give them, classified with the words of frames/questions.toml."""

import pytest

from tcar_asp.dialogue.answers import _courtesy_words, answer_word, classify, courtesy, is_quit, means_every, ordinal
from tcar_asp.errors import ConfigError


@pytest.mark.parametrize("text, kind, phrase", [
    ("Yes", "yes", ""),
    ("yeah.", "yes", ""),
    ("No", "no", ""),
    ("nope", "no", ""),
    ("No, on the shelf", "no", "on the shelf"),
    ("yes, the red one", "yes", "the red one"),
    ("the kitchen table", "phrase", "the kitchen table"),
    ("the shelf, please", "phrase", "the shelf"),
    ("Well, no.", "no", ""),
    ("I didn't understand", "not_understood", ""),
    ("I didn’t understand.", "not_understood", ""),
    ("what?", "not_understood", ""),
    ("I don't know", "dont_know", ""),
    ("let me teach you", "teach", ""),
    ("never mind", "cancel", ""),
    ("Forget it.", "cancel", ""),
    ("forget it on the shelf", "phrase", "forget it on the shelf"),  # a withdrawal only as the whole reply
    ("", "empty", ""),
])
def test_classify(text, kind, phrase):
    reply = classify(text)
    assert (reply.kind, reply.phrase) == (kind, phrase)


def test_single_words_do_not_swallow_sentences():
    # "what" alone asks for an explanation; a question starting with it is words to parse
    assert classify("what is in the fridge").kind == "phrase"
    # "right" alone is a yes; "right of the sofa" is a place
    assert classify("right").kind == "yes"
    assert classify("right of the sofa").phrase == "right of the sofa"


def test_ordinals_and_quit():
    assert ordinal("the second one", 3) == 1
    assert ordinal("the last", 3) == 2
    assert ordinal("the red one", 3) is None
    assert ordinal("the fifth", 2) is None
    assert is_quit("Quit") and not is_quit("quit smoking")


def test_plain_words_are_the_first_entries():
    assert classify(answer_word("yes")).is_yes
    assert classify(answer_word("no")).is_no


def test_replies_that_mean_every_candidate():
    assert means_every("both") and means_every("All of them, please.") and means_every("each of them")
    assert not means_every("the red one") and not means_every("all the way") and not means_every("")


def test_a_courtesy_said_as_a_reply_list_needs_that_list():
    """[courtesies.withdrawal] is said as the [replies] cancel words; a list that does not exist is a config error."""
    assert courtesy("forget it") == courtesy("never mind") == "All right, I will not do anything."
    with pytest.raises(ConfigError, match="names no \\[replies\\] list 'nope'"):
        _courtesy_words("odd", {"replies": "nope", "reply": "?"})
