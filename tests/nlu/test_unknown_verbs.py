"""A word spaCy reads as a verb that English has none for is a name or a noun, where the misreading hides a list."""

from __future__ import annotations

import pytest

from tcar_asp.nlu.pipeline import doc_from_text, docs_from_words


def _tree(text: str) -> list[tuple[str, str, str, str]]:
    doc, _ = doc_from_text(text)
    return [(t.text, t.pos_, t.dep_, t.head.text) for t in doc]


def test_a_name_after_to_with_a_list_after_it_is_the_object_of_to():
    """spaCy: "to" the particle of a verb "alice", the rest of the sentence hanging on it."""
    tree = _tree("give the newspaper to alice and the remote to bob")
    assert ("to", "ADP", "prep", "give") in tree
    assert ("alice", "PROPN", "pobj", "to") in tree
    assert ("remote", "NOUN", "conj", "alice") in tree


def test_a_name_coordinated_with_a_verb_of_two_objects_is_the_second_clause_s_first_object():
    """spaCy: "alice" a verb conjoined to "give", "the remote" its object."""
    tree = _tree("give bob the newspaper and alice the remote")
    assert ("alice", "PROPN", "conj", "give") in tree


@pytest.mark.parametrize("text, verb", [
    ("go to the kitchen to clean the table", "clean"),  # a verb the index knows
    ("give bob the newspaper and wipe the table", "wipe"),
    ("give the newspaper to alice", "alice"),             # a single name: left to the taggers and the rules
])
def test_other_words_keep_spacys_reading(text, verb):
    doc, _ = doc_from_text(text)
    assert [t.pos_ for t in doc if t.text == verb] == ["VERB"]


def test_huric_commands_are_analysed_as_the_taggers_learnt_them():
    [doc] = docs_from_words([["give", "the", "newspaper", "to", "alice", "and", "the", "remote", "to", "bob"]])
    assert doc[4].pos_ == "VERB"


def test_the_parser_gives_each_clause_its_task(parser):
    """The remote had been left out; the second clause of "give bob the newspaper and alice the remote" had been a
    command the robot did not know ("I do not know how to alice the remote")."""
    tasks = parser.parse("give the newspaper to alice and the remote to bob").tasks
    assert [sorted(a.text for a in t.arguments) for t in tasks] == [["the newspaper", "to alice"], ["the remote", "to bob"]]
    tasks = parser.parse("give bob the newspaper and alice the remote").tasks
    assert [(t.argument("Recipient").text, t.argument("Theme").text) for t in tasks] == [
        ("bob", "the newspaper"), ("alice", "the remote")]
