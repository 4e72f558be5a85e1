"""Words after a task's verb that no argument took get the argument-type predictor's role (tcar_asp/nlu/unclaimed.py)."""

from __future__ import annotations

from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.unclaimed import claim_unclaimed
from tcar_asp.tasks import Argument, ParsedInstruction, Task

ROLES = {"Motion": frozenset({"Goal", "Source", "Manner"}), "Taking": frozenset({"Theme", "Source"})}


def _claimed(text: str, tasks: list[Task], spans: list[tuple[int, int, str, float]]):
    doc, words = doc_from_text(text)
    calls = []

    def types():
        calls.append(1)
        return spans

    def argument(s, e, role, p):
        return Argument(role, " ".join(words[s:e]), s, e, head=words[e - 1], confidence=p)

    parsed = claim_unclaimed(ParsedInstruction(text, list(words), tasks), doc, ROLES, types, argument)
    return parsed, len(calls)


def test_words_the_extractor_left_get_the_predicted_role_of_the_frame():
    # "move to bedroom": spaCy's small model tags "bedroom" a verb, and the extractor tags nothing
    parsed, calls = _claimed("move to bedroom", [Task("Motion", "move", 0.95, [], 0, 1)], [(1, 3, "Goal", 0.66)])
    assert calls == 1 and [(a.role, a.text) for a in parsed.tasks[0].arguments] == [("Goal", "to bedroom")]


def test_only_unclaimed_words_after_the_verb_and_roles_the_frame_takes():
    text = "go to the kitchen and take the mug slowly"
    tasks = [Task("Motion", "go", 0.99, [Argument("Goal", "to the kitchen", 1, 4, head="kitchen")], 0, 1),
             Task("Taking", "take", 0.99, [Argument("Theme", "the mug", 6, 8, head="mug")], 5, 6)]
    spans = [(1, 4, "Source", 0.9),  # overlaps an argument
             (6, 8, "Source", 0.9),  # overlaps an argument
             (8, 9, "Manner", 0.8)]  # after "take": Taking has no Manner; Motion's region ends at "take"
    parsed, calls = _claimed(text, tasks, spans)
    assert calls == 1 and parsed.tasks == tasks


def test_the_predictor_is_not_run_when_every_content_word_is_claimed():
    tasks = [Task("Motion", "go", 0.99, [Argument("Goal", "to the kitchen", 1, 4, head="kitchen")], 0, 1)]
    parsed, calls = _claimed("go to the kitchen please", tasks, [(4, 5, "Manner", 0.9)])
    assert calls == 0 and parsed.tasks == tasks


def _clauses(text: str, tasks: list[Task], role: str = "Recipient"):
    from tcar_asp.nlu.unclaimed import claim_clauses

    doc, words = doc_from_text(text)
    asked = []

    def role_of(s, e, task):
        asked.append((s, e, task.frame))
        return role, 0.8

    def argument(s, e, r, p):
        return Argument(r, " ".join(words[s:e]), s, e, head=words[e - 1], confidence=p)

    return claim_clauses(ParsedInstruction(text, list(words), tasks), doc, role_of, argument), asked


def test_a_clause_a_preposition_of_the_verb_takes_is_the_task_s_argument():
    """"give the remote to whoever is in the kitchen": the extractor gave the giving no argument of those words."""
    giving = Task("Giving", "give", 0.7, [Argument("Theme", "the remote", 1, 3, "remote")], 0, 1)
    clause = Task("Being_located", "is", 0.99, [Argument("Theme", "whoever", 4, 5, "whoever")], 5, 6)
    parsed, asked = _clauses("give the remote to whoever is in the kitchen", [giving, clause])
    assert asked == [(3, 9, "Giving")]
    assert [(a.role, a.text) for a in parsed.tasks[0].arguments] == [
        ("Theme", "the remote"), ("Recipient", "to whoever is in the kitchen")]
    assert parsed.tasks[1] == clause


def test_no_clause_is_claimed_that_an_argument_holds_or_whose_role_the_task_has():
    held = Task("Bringing", "bring", 0.9, [Argument("Theme", "the book", 1, 3, "book"),
                                            Argument("Goal", "to whoever is in the kitchen", 3, 9, "whoever")], 0, 1)
    clause = Task("Being_located", "is", 0.99, [], 5, 6)
    parsed, asked = _clauses("bring the book to whoever is in the kitchen", [held, clause], role="Goal")
    assert asked == [] and parsed.tasks[0] == held
    taken = Task("Giving", "give", 0.7, [Argument("Recipient", "alice", 1, 2, "alice")], 0, 1)
    parsed, _ = _clauses("give alice to whoever is in the kitchen", [taken, clause])
    assert parsed.tasks[0] == taken


def test_a_clause_of_no_wh_word_or_of_no_task_is_not_claimed():
    motion = Task("Motion", "go", 0.9, [], 0, 1)
    # "where" is no wh-word standing for a person or thing ("go to where the book is"), and a clause no task heads
    for text, clause in [("go to where the book is", Task("Being_located", "is", 0.9, [], 5, 6)),
                         ("go to whoever is in the kitchen", None)]:
        parsed, asked = _clauses(text, [motion] + ([clause] if clause else []), role="Goal")
        assert asked == [] and parsed.tasks[0] == motion, text


def test_no_huric_command_has_such_a_clause():
    """So HuRIC's parses are as before (eval nlu's JSON is unchanged)."""
    from tcar_asp.corpus import load_corpus
    from tcar_asp.nlu.gold import gold_frames
    from tcar_asp.nlu.pipeline import docs_from_words
    from tcar_asp.nlu.unclaimed import _clause_objects

    corpus = load_corpus()
    found = []
    for command, doc in zip(corpus, docs_from_words([c.words for c in corpus])):
        frames = gold_frames(command)
        verbs = {i for f in frames for i in range(f.start, f.end)}
        tasks = [Task(f.name, "", 1.0, [], f.start, f.end) for f in frames]
        found += [command.id for t in tasks for _ in _clause_objects(doc, t, verbs)]
    assert found == []
