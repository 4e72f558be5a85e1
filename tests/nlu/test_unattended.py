"""Command verbs said alongside the tasks that evoke none of them are kept by position (tcar_asp/nlu/unattended.py),
for the rules to say what the robot leaves out; the tasks are built by hand at their verbs, spaCy is the real one."""

from __future__ import annotations

from tcar_asp.nlu.pipeline import doc_from_text
from tcar_asp.nlu.unattended import mark_unattended
from tcar_asp.tasks import Argument, ParsedInstruction, Task


def _unattended(text: str, verb: str, *args: str) -> list[str]:
    doc, words = doc_from_text(text)
    low = [w.lower() for w in words]

    def at(phrase: str) -> tuple[int, int]:
        w = phrase.split()
        i = next(i for i in range(len(low)) if low[i:i + len(w)] == w)
        return i, i + len(w)

    arguments = [Argument("Goal", a, *at(a), a.split()[-1]) for a in args]
    task = Task("Motion", verb, 0.9, arguments, *at(verb))
    parsed = mark_unattended(ParsedInstruction(text, list(words), [task]), doc)
    return [" ".join(words[s:e]) for s, e in parsed.unattended]


def test_a_command_verb_conjoined_to_a_task_verb_with_no_task_is_kept_with_its_words():
    assert _unattended("go to the bathroom and wash the towel", "go", "to the bathroom") == ["wash the towel"]
    # up to the next verb joined to it, each on its own
    assert _unattended("go to the kitchen and make coffee and wash the cups", "go", "to the kitchen") == [
        "make coffee", "wash the cups"]


def test_no_other_verb_is_kept():
    # a verb in a task's own words, one that is no command ("thank you", spaCy's present tense), one not joined
    assert _unattended("go to the bathroom and wash the towel", "go", "to the bathroom and wash the towel") == []
    assert _unattended("go to the bathroom please thank you", "go", "to the bathroom") == []
    assert _unattended("go to the kitchen because i want to eat", "go", "to the kitchen") == []


def test_a_verb_whose_words_say_a_task_is_not_left_out():
    """"go to the kitchen and tell me what is on the table": the question "tell" reports is a task (nlu/reported.py);
    the robot had answered it and said "I do not know how to tell me what is on the table, so I have left that
    out."."""
    doc, words = doc_from_text("go to the kitchen and tell me what is on the table")
    tasks = [Task("Motion", "go", 0.9, [Argument("Goal", "to the kitchen", 1, 4, "kitchen")], 0, 1),
             Task("Being_located", "is", 0.9, [Argument("Theme", "what", 7, 8, "what")], 8, 9)]
    assert mark_unattended(ParsedInstruction("", list(words), tasks), doc).unattended == []
