"""A task said in a clause a condition word leads is the condition of the task the clause hangs on
(tcar_asp/nlu/conditional.py), unless that task finds out what the clause says ("check if ...")."""

from __future__ import annotations

import pytest

from tcar_asp import catalogue
from tcar_asp.nlu.conditional import mark_conditions
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.tasks import ParsedInstruction, Task


def _conditions(text: str, *verbs: str, frame: str = "F") -> list[tuple[int, int]]:
    doc, words = doc_from_text(text)
    tasks = [Task(frame, verb, 0.9, [], words.index(verb), words.index(verb) + 1) for verb in verbs]
    parsed = ParsedInstruction(text, list(words), tasks)
    return mark_conditions(parsed, doc, catalogue.condition_words(), catalogue.finding_out()).conditions


def test_the_catalogue_names_the_condition_words_and_the_frames_that_find_out():
    assert "if" in catalogue.condition_words()
    assert "Inspecting" in catalogue.finding_out()


@pytest.mark.parametrize("text, verbs, found", [
    ("switch off the lamp if it is on", ("switch", "is"), [(6, 0)]),
    ("if bob is in the kitchen , bring him the mug", ("is", "bring"), [(2, 7)]),
    # no condition word, or none leading the clause
    ("switch off the lamp and turn on the tv", ("switch", "turn"), []),
    ("switch off the lamp because it is on", ("switch", "is"), []),
    # said with no comma, spaCy makes the command the clausal complement of the condition's verb (conditional._hosts),
    # also where that verb is conjoined to a task before it
    ("if you have the mug put it on the table", ("have", "put"), [(2, 5)]),
    ("take the mug and if you have it put it on the table", ("take", "have", "put"), [(6, 8)]),
])
def test_a_clause_a_condition_word_leads_is_the_condition_of_its_host(text, verbs, found):
    assert _conditions(text, *verbs) == found


def test_the_clause_of_a_task_that_finds_something_out_is_no_condition():
    """"go and see if alice is in the kitchen": had the seeing waited for Alice to be in the kitchen, it would
    never be done where she is not (HuRIC's "check if" commands annotate the clause as the Inspecting's own)."""
    assert _conditions("check if the fridge is open", "check", "is", frame="Inspecting") == []


def test_the_parser_gives_the_conditions(parser):
    parsed = parser.parse("switch off the lamp if it is on")
    assert [(t.frame, t.lu_start) for t in parsed.tasks] == [("Change_operational_state", 0), ("Being_located", 6)]
    assert parsed.conditions == [(6, 0)]
    assert parser.parse("go and see if alice is in the kitchen").conditions == []


def test_no_argument_of_a_task_lies_inside_its_condition_s_clause(parser):
    """parser._outside_clauses: the closing's Agent had been "is open", the condition's own words."""
    tasks = parser.parse("if the bedroom door is open, close it").tasks
    assert [(t.frame, [(a.role, a.text) for a in t.arguments]) for t in tasks] == [
        ("Being_located", [("Theme", "the bedroom door"), ("Location", "open")]), ("Closure", [("Container_portal", "it")])]
