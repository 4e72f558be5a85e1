"""A question of what someone has is the catalogue's frame, the thing and its holder its roles
(tcar_asp/nlu/possessed.py); a command with the same verbs keeps its task."""

from __future__ import annotations

import pytest

from tcar_asp import catalogue
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.possessed import read_possession
from tcar_asp.tasks import Argument, ParsedInstruction, Task


def _read(text: str, *tasks: tuple[str, str]):
    doc, words = doc_from_text(text)
    given = [Task(frame, verb, 0.4, [], words.index(verb), words.index(verb) + 1) for frame, verb in tasks]

    def make(s: int, e: int, role: str, p: float) -> Argument:
        return Argument(role, " ".join(words[s:e]), s, e, confidence=p)

    parsed = read_possession(ParsedInstruction(text, list(words), given), doc, catalogue.possession(), make)
    return [(t.frame, t.lexical_unit, t.confidence, sorted((a.role, a.text) for a in t.arguments))
            for t in parsed.tasks]


def test_the_catalogue_names_the_verbs_frame_and_roles():
    found = catalogue.possession()
    assert found is not None and {"have", "hold"} <= found.verbs
    assert (found.frame, found.thing, found.holder) == ("Being_located", "Theme", "Location")


@pytest.mark.parametrize("text, thing, holder", [
    ("what are you holding", "what", "you"),
    ("do you have the mug", "the mug", "you"),
    ("are you carrying anything", "anything", "you"),
    ("does bob have the newspaper", "the newspaper", "bob"),
    # spaCy hangs the wh-word on the subject or on "is", or makes the copula the root and the participle a
    # modifier of its subject: no question was read
    ("what does bob have", "what", "bob"),
    ("what is the robot holding", "what", "the robot"),
    # spaCy makes a lower-case name the participle's compound, or the participle a noun ("bob holding" the subject
    # of "is"): no task had been found at all, or "bob holding" a Being_in_category's Item
    ("what is alice holding", "what", "alice"),
    ("what is bob holding", "what", "bob"),
    ("is the robot holding the mug", "the mug", "the robot"),
])
def test_a_question_of_what_someone_has_asks_where_the_thing_is(text, thing, holder):
    [(frame, _, confidence, args)] = _read(text)
    assert frame == "Being_located" and confidence == 1.0
    assert args == [("Location", holder), ("Theme", thing)]


@pytest.mark.parametrize("text", ["if you have the mug put it on the table", "if you have the mug , put it on the table"])
def test_a_condition_of_what_someone_has_asks_it_too(text):
    """With no comma spaCy makes "the mug" the subject of "put" (possessed._object_of_the_next): the condition was lost,
    and the robot put down whatever it held."""
    doc, words = doc_from_text(text)
    parsed = read_possession(ParsedInstruction(text, list(words), []), doc, catalogue.possession(),
                             lambda s, e, role, p: Argument(role, " ".join(words[s:e]), s, e, confidence=p),
                             catalogue.condition_words())
    assert [(t.frame, t.lexical_unit, sorted((a.role, a.text) for a in t.arguments)) for t in parsed.tasks] == [
        ("Being_located", "have", [("Location", "you"), ("Theme", "the mug")])]


def test_the_copula_a_participle_read_as_a_noun_is_the_subject_of_is_no_task_of_its_own():
    assert [t[:2] for t in _read("what is bob holding", ("Being_in_category", "is"))] == [("Being_located", "holding")]


def test_a_wh_holder_is_left_for_the_world_to_answer():
    assert _read("who has the newspaper") == [("Being_located", "has", 1.0, [("Theme", "the newspaper")])]


def test_it_takes_the_place_of_the_command_a_tagger_read_in_its_verb():
    assert [t[0] for t in _read("are you holding the mug", ("Manipulation", "holding"))] == ["Being_located"]
    # ... and of the copula's task, where the participle hangs on the copula's subject
    assert [t[0] for t in _read("is the robot holding the mug", ("Being_located", "is"))] == ["Being_located"]
    assert [t[1] for t in _read("is the robot holding the mug", ("Being_located", "is"))] == ["holding"]


@pytest.mark.parametrize("text, verb", [
    ("hold the mug", "hold"), ("can you hold the mug", "hold"), ("i have the mug", "have"),
    ("bring me the person holding the newspaper", "bring"),
])
def test_a_command_or_a_statement_keeps_its_task(text, verb):
    assert [t[0] for t in _read(text, ("Manipulation", verb))] == ["Manipulation"]
