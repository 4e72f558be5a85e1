"""Tasks said as statements are told apart from those asked (tcar_asp/nlu/stated.py): the subject before the verb,
and nothing that asks. spaCy is the real one; the tasks are built by hand at their verbs."""

from __future__ import annotations

import pytest

from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.stated import mark_statements
from tcar_asp.tasks import ParsedInstruction, Task


def _stated(text: str, verb: str) -> bool:
    doc, words = doc_from_text(text)
    i = len(words) - 1 - [w.lower() for w in words][::-1].index(verb)  # the verb's last occurrence
    parsed = mark_statements(ParsedInstruction(text, list(words), [Task("Being_located", verb, 0.9, [], i, i + 1)]), doc)
    return parsed.statements == [i]


@pytest.mark.parametrize("text, verb", [
    ("bring me my aspirin it is in one of the drawers of the bathroom", "is"),
    ("find the black pen it should be on the nightstand", "be"),
    ("the tv is on", "is"),
    ("there is a mug in the kitchen", "is"),
])
def test_a_clause_with_its_subject_first_and_nothing_asking_is_a_statement(text, verb):
    assert _stated(text, verb)


@pytest.mark.parametrize("text, verb", [
    ("is the tv on", "is"),  # the verb before its subject
    ("is there a mug in the kitchen", "is"),
    ("what is on the table", "is"),  # a wh-word opens the clause
    ("tell me where the book is", "is"),
    ("tell me if the fridge is open", "is"),  # a mark
    ("if you have the mug , put it on the table", "have"),
    ("do you have the mug", "have"),  # an auxiliary before the subject
    ("the fridge is open ?", "is"),  # a question mark
])
def test_a_clause_that_asks_is_no_statement(text, verb):
    assert not _stated(text, verb)
