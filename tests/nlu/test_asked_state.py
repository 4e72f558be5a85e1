"""A question about a state is analysed as the copula's question whichever tree spaCy gave it."""

from __future__ import annotations

import pytest

from tcar_asp.nlu.asked_state import asks_state
from tcar_asp.nlu.pipeline import doc_from_text


def _tree(text: str) -> list[tuple[str, str, str]]:
    doc, _ = doc_from_text(text)
    return [(t.text, t.dep_, t.head.text) for t in doc]


@pytest.mark.parametrize("text, participle", [
    ("is the door closed", "closed"),             # spaCy: "closed" the root, "is" its auxiliary
    ("is the tv turned on", "turned"),
    ("is the fridge door closed", "closed"),      # spaCy: "is" the root, "closed" a clause of its own
    ("robot, are the lights switched off", "switched"),
    ("which doors are closed", "closed"),          # spaCy: "closed" the root, "doors" the subject of "are"
    ("what is switched on", "switched"),
    ("are the doors open", "open"),                # spaCy: the adjective the root
    ("is the blue mug red", "red"),                # ... or a noun ("no task found")
    # spaCy: "closed" a conjunct of "are", "door" its subject (the two things as two clauses)
    ("are the fridge and the door closed", "closed"),
])
def test_the_copula_heads_the_question_and_the_participle_is_its_complement(text, participle):
    tree = _tree(text)
    roots = [w for w, dep, _ in tree if dep == "ROOT"]
    assert roots in (["is"], ["are"])
    assert (participle, "acomp", roots[0]) in tree
    doc, _ = doc_from_text(text)
    marked = [t.text for t in doc if asks_state(doc, t.i, t.i + 1)]
    assert marked == [participle]


@pytest.mark.parametrize("text", [
    "the door is closed",                          # said, not asked
    "close the door",
    "where is the book kept",                      # a wh-word before the copula, its subject after: a place
    "take the mug that is placed on the table",    # a relative clause
    "is the fridge open",                          # already the copula's tree
    "is the fridge open and bring me the milk",    # a command conjoined, not a state
])
def test_other_sentences_keep_spacys_tree(text):
    import spacy

    from tcar_asp.nlu.pipeline import load_spacy

    doc, _ = doc_from_text(text)
    plain = spacy.load(load_spacy().path, exclude=["ner"])(text.lower())
    assert [(t.dep_, t.head.i) for t in doc] == [(t.dep_, t.head.i) for t in plain]
    assert not any(asks_state(doc, t.i, t.i + 1) for t in doc)


@pytest.mark.parametrize("text", ["is the tv turned on", "is the kitchen light switched on", "is the door closed"])
def test_the_participle_evokes_no_task(parser, text):
    """The task tagger reads "switched on" as a command wherever it stands; asked, it is the state asked about."""
    tasks = parser.parse(text).tasks
    assert len(tasks) == 1
    assert tasks[0].lu_start == 0 and tasks[0].lexical_unit == text.split()[0]
    assert [a.text for a in tasks[0].arguments] == [" ".join(text.split()[1:])]


def test_two_things_asked_in_one_state_are_a_list_of_the_copula_s_subject():
    """(list_complement) "door", the participle's subject, is a conjunct of "fridge", the copula's: the list
    splitter then makes two questions of it, each asked the state (rules/world.lp list_state/2)."""
    tree = _tree("are the fridge and the door closed")
    assert ("door", "conj", "fridge") in tree and ("and", "cc", "fridge") in tree
