"""A leading clause said with no comma after it is read as if one stood there (tcar_asp/nlu/punctuated.py)."""

from __future__ import annotations

import pytest

from tcar_asp import catalogue
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.punctuated import comma_after_clause

LEADS = catalogue.condition_words() | frozenset().union(*catalogue.ordering())


@pytest.mark.parametrize("text, said", [
    ("if the fridge is open close it", "if the fridge is open , close it"),  # spaCy: "close" an adverb, no task
    ("if the door is closed open it", "if the door is closed , open it"),    # spaCy: "open it" closed's complement
])
def test_a_comma_goes_after_the_clause_where_the_command_then_takes_it(text, said):
    doc, words = comma_after_clause(*doc_from_text(text), LEADS)
    assert " ".join(words) == said
    command = doc[words.index(",") + 1]
    assert [t.head for t in doc if t.dep_ == "advcl"] == [command]  # the clause hangs on the command's verb


@pytest.mark.parametrize("text", [
    "if the fridge is open, close it",               # a comma said
    "switch off the lamp if it is on",               # the clause after its command
    "take the mug and if it is dirty put it in the sink",  # spaCy already hangs the clause on "put"
    "bring me the mug",
])
def test_other_instructions_are_read_as_said(text):
    doc, words = doc_from_text(text)
    assert comma_after_clause(doc, words, LEADS) == (doc, words)


def test_the_parser_reads_the_condition_and_the_command(parser):
    parsed = parser.parse("if the fridge is open close it")
    assert [(t.frame, t.lexical_unit) for t in parsed.tasks] == [("Being_located", "is"), ("Closure", "close")]
    assert parsed.conditions == [(3, 6)]
