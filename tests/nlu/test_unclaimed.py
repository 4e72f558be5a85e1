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
