"""What a task is to find out, said as a clause, is asked once (tcar_asp/nlu/found_out.py)."""

from __future__ import annotations

from tcar_asp import catalogue
from tcar_asp.nlu.found_out import ask_once
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.tasks import Argument, ParsedInstruction, Task

MARKS = frozenset({"if", "whether"})


def _tasks(text: str, *tasks: tuple[str, str, list[tuple[str, int, int]]]) -> list[str]:
    """The frames left of ``tasks`` (frame, verb, arguments as (role, start, end)) of the text."""
    doc, words = doc_from_text(text)
    made = [Task(frame, verb, 1.0, [Argument(r, " ".join(words[s:e]), s, e) for r, s, e in args],
                 lu_start=words.index(verb), lu_end=words.index(verb) + 1) for frame, verb, args in tasks]
    parsed = ask_once(ParsedInstruction(text, list(words), made), doc, MARKS, catalogue.finding_out())
    return [t.frame for t in parsed.tasks]


def test_a_finding_out_task_with_no_argument_leaves_its_question_to_the_clause_s_task():
    assert _tasks("switch on the tv and check if it is on", ("Change_operational_state", "switch", [("Device", 2, 4)]),
                  ("Inspecting", "check", []), ("Being_located", "is", [("Theme", 7, 8), ("Location", 9, 10)])) == [
        "Change_operational_state", "Being_located"]
    # spaCy makes the clause the complement of "see"
    assert _tasks("go and see if alice is in the kitchen", ("Motion", "go", []), ("Inspecting", "see", []),
                  ("Being_located", "is", [("Theme", 4, 5)])) == ["Motion", "Being_located"]


def test_a_clause_s_task_inside_the_finding_out_task_s_argument_goes():
    assert _tasks("go to the tv and check if it is on", ("Motion", "go", [("Goal", 1, 4)]),
                  ("Inspecting", "check", [("Ground", 7, 8), ("Desired_state", 8, 10)]),
                  ("Being_located", "is", [("Theme", 7, 8)])) == ["Motion", "Inspecting"]


def test_a_place_asked_by_a_task_of_its_own_keeps_both():
    """HuRIC's "robot please check whether the tv is on the table" is an Inspecting and a Being_located."""
    assert _tasks("check whether the tv is on the table", ("Inspecting", "check", [("Ground", 2, 4)]),
                  ("Being_located", "is", [("Theme", 2, 4), ("Location", 5, 8)])) == ["Inspecting", "Being_located"]


def test_a_condition_is_not_what_a_task_finds_out():
    assert _tasks("switch off the lamp if it is on", ("Change_operational_state", "switch", []),
                  ("Being_located", "is", [("Theme", 5, 6)])) == ["Change_operational_state", "Being_located"]


def test_the_parser_leaves_no_check_without_what_it_checks(parser):
    for text in ("switch on the tv and check if it is on", "go and see if alice is in the kitchen"):
        tasks = parser.parse(text).tasks
        assert [t.frame for t in tasks if t.frame in catalogue.finding_out()] == [], text
        assert tasks[-1].frame == "Being_located", text
        assert parser.parse(text).conditions == [], text
