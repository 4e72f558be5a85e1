"""Candidates of a "which" question described by where they are, and replies that pick one."""

from pathlib import Path

import pytest

from tcar_asp.dialogue.referents import choose, which_question
from tcar_asp.kb.world import load_world

W = "https://w3id.org/tcar-asp/world/house#"
MUGS = """
@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .
@prefix w: <https://w3id.org/tcar-asp/world/house#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
w:robot a tcar:Robot ; rdfs:label "robot" ; tcar:inRoom w:kitchen ; tcar:at w:kitchen .
w:kitchen a tcar:Room ; rdfs:label "kitchen" .
w:dining a tcar:Room ; rdfs:label "dining room" .
w:kitchen_table a tcar:Furniture ; rdfs:label "kitchen table" ; tcar:inRoom w:kitchen .
w:dinner_table a tcar:Furniture ; rdfs:label "dinner table" ; tcar:inRoom w:dining .
w:red_mug a tcar:Object ; rdfs:label "red mug" ; tcar:at w:kitchen_table .
w:blue_mug a tcar:Object ; rdfs:label "blue mug" ; tcar:at w:dinner_table .
"""


@pytest.fixture
def world(tmp_path: Path):
    path = tmp_path / "mugs.ttl"
    path.write_text(MUGS)
    return load_world(path)


def test_the_question_names_each_candidate_and_its_place(world):
    text = which_question(world, "mug", [W + "red_mug", W + "blue_mug"])
    assert text.startswith("Which mug")
    assert "the red mug on the kitchen table" in text and "the blue mug on the dinner table" in text


@pytest.mark.parametrize("reply, chosen", [
    ("the red one", "red_mug"), ("the one on the dinner table", "blue_mug"), ("the second", "blue_mug"),
    ("the one in the dining room", "blue_mug"), (W + "red_mug", "red_mug"), ("the mug", None), ("a green one", None),
])
def test_replies_pick_a_candidate_only_when_they_tell_them_apart(world, reply, chosen):
    got = choose(world, [W + "red_mug", W + "blue_mug"], reply)
    assert got == (W + chosen if chosen else None)
