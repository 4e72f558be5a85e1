"""A question a verb reports is read as the question said directly (tcar_asp/nlu/reported.py), its tasks put back
on the clause's own words."""

from __future__ import annotations

import pytest

from tcar_asp import catalogue
from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.reported import _direct, _reporter, read_reported
from tcar_asp.tasks import Argument, ParsedInstruction, Task


def _clause(text: str):
    doc, _words = doc_from_text(text)
    reported = catalogue.reported()
    clauses = [t for t in doc if _reporter(t, reported.verbs) is not None]
    assert len(clauses) == 1, [(t.text, t.dep_, t.head.text) for t in doc]
    return clauses[0]


def test_the_catalogue_names_the_verbs_and_marks():
    found = catalogue.reported()
    assert found is not None and {"tell", "know"} <= found.verbs and "whether" in found.marks
    assert found.do["VBZ"] == "does"


@pytest.mark.parametrize("text, words, origin", [
    # the auxiliary (here the copula heading the clause) before the subject, the mark left out
    ("tell me if the fridge is open", ["is", "the", "fridge", "open"], [5, 3, 4, 6]),
    ("can you tell me whether the door is closed", ["is", "the", "door", "closed"], [7, 5, 6, 8]),
    # ... after the wh-phrase that opens the clause
    ("tell me what you are holding", ["what", "are", "you", "holding"], [2, 4, 3, 5]),
    # a verb with no auxiliary takes the catalogue's "do", by its tag, and its own base form
    ("tell me whether alice has the book", ["does", "alice", "have", "the", "book"], [4, 3, 4, 5, 6]),
    # a wh-word that is the subject keeps the clause's order
    ("tell me who has the newspaper", ["who", "has", "the", "newspaper"], [2, 3, 4, 5]),
    # spaCy hangs the clause on "let", whose complement is the reporting verb
    ("let me know if the door is closed", ["is", "the", "door", "closed"], [6, 4, 5, 7]),
])
def test_the_clause_is_said_as_the_direct_question(text, words, origin):
    assert _direct(_clause(text), catalogue.reported()) == (words, origin)


def test_a_clause_that_asks_nothing_is_not_read():
    """"tell me that the fridge is open" reports a statement: no question to ask."""
    assert _direct(_clause("tell me that the fridge is open"), catalogue.reported()) is None


def test_the_direct_questions_tasks_are_put_back_on_the_clauses_words():
    """Each span of the direct question becomes the clause's words from its first to its last word; a task read in
    the reporting verb or in the clause is replaced."""
    text = "tell me if the fridge is open"
    doc, words = doc_from_text(text)
    asked_with = []

    def parse_words(direct: list[str]) -> ParsedInstruction:
        asked_with.append(direct)
        item = Argument("Item", "the fridge open", 1, 4, "fridge")
        return ParsedInstruction(" ".join(direct), direct, [Task("Being_in_category", "is", 0.4, [item], 0, 1)])

    given = [Task("Telling", "tell", 0.3, [], 0, 1), Task("Closure", "open", 0.01, [], 6, 7)]
    parsed = read_reported(ParsedInstruction(text, list(words), given), doc, catalogue.reported(), parse_words)
    assert asked_with == [["is", "the", "fridge", "open"]]
    assert [(t.frame, t.lexical_unit, t.lu_start, t.lu_end) for t in parsed.tasks] == [("Being_in_category", "is", 5, 6)]
    assert [(a.role, a.text, a.start, a.end, a.head) for a in parsed.tasks[0].arguments] == [
        ("Item", "the fridge is open", 3, 7, "fridge")]


@pytest.fixture(scope="module")
def parser():
    from tcar_asp.nlu.parser import Parser

    return Parser.load(progress=False)


@pytest.mark.parametrize("text, frame, lu, arguments", [
    ("tell me if the fridge is open", "Being_in_category", "is", [("Item", "the fridge is open")]),
    ("tell me what you are holding", "Being_located", "holding", [("Location", "you"), ("Theme", "what")]),
    ("can you tell me whether alice has the book", "Being_located", "has",
     [("Location", "alice"), ("Theme", "the book")]),
])
def test_the_parser_reads_a_reported_question(parser, text, frame, lu, arguments):
    """The tagger had found no task in these ("Is this task similar to bringing?")."""
    tasks = parser.parse(text).tasks
    assert [(t.frame, t.lexical_unit, sorted((a.role, a.text) for a in t.arguments)) for t in tasks] == [
        (frame, lu, arguments)]


def test_a_reported_question_after_a_task_is_a_task_of_its_own_and_nothing_is_left_out(parser):
    """"bring me the coke and tell me if the fridge is open" had dropped the question and said "I do not know how
    to tell me if the fridge is open, so I have left that out."."""
    parsed = parser.parse("bring me the coke and tell me if the fridge is open")
    assert [(t.frame, t.lexical_unit) for t in parsed.tasks] == [("Bringing", "bring"), ("Being_in_category", "is")]
    assert parsed.unattended == []
