"""The task-type strategy on hand-built parser output (the real parser is in test_conversation)."""

import dataclasses

import pytest

from tcar_asp import catalogue
from tcar_asp.dialogue.answers import classify
from tcar_asp.dialogue.conversation import phrase_function
from tcar_asp.dialogue.strategy import default_ranker
from tcar_asp.dialogue.understanding import ASK, BEYOND, SETTLED, TEACH_STEPS, TaskUnderstanding, listed_unit
from tcar_asp.errors import TcarError
from tcar_asp.tasks import Argument, ParsedInstruction, Task

TEXT = "add some water to the bowl"
TOKENS = TEXT.split()
AT_P = [Argument("Theme", "some water", 1, 3), Argument("Goal", "to the bowl", 3, 6)]


def _parsed(frame="Bringing", confidence=0.48, tasks=True):
    task = Task(frame, "add", confidence, list(AT_P), 0, 1, alternatives=[("Placing", 0.06)])
    return ParsedInstruction(TEXT, TOKENS, [task] if tasks else [], lemmas=TOKENS)


def _dialogue(parsed, threshold=0.6, **kw):
    return TaskUnderstanding(parsed, AT_P, default_ranker(), threshold, phrase=phrase_function(parsed), **kw)


def test_the_papers_example_dialogue():
    u = _dialogue(_parsed("Placing"))
    move = u.start()
    assert (move.event, move.question.kind, move.question.text) == (ASK, "confirm", "Is this task similar to placing?")
    move = u.answer(classify("I didn't understand"))
    assert (move.question.kind, move.question.text) == ("clarify", "Do you want me to put some water in the bowl?")
    move = u.answer(classify("Yes"))
    assert move.event == SETTLED and u.settled == {0: "Placing"}


def test_a_confident_task_needs_no_question():
    assert _dialogue(_parsed(confidence=0.95)).start().event == SETTLED


def test_an_unsure_reading_that_only_tells_something_is_not_verified():
    # "where is my phone?": answering from the world acts on nothing, so a wrong guess is cheap
    words = "where is my phone".split()
    theme = [Argument("Theme", "my phone", 2, 4)]

    def parsed(alternatives):
        task = Task("Being_located", "is", 0.39, theme, 1, 2, alternatives=alternatives)
        return ParsedInstruction("where is my phone", words, [task], lemmas=words)

    def start(p):
        return TaskUnderstanding(p, theme, default_ranker(), 0.4, phrase=phrase_function(p)).start()

    assert start(parsed([("Being_in_category", 0.24), ("Cotheme", 0.03)])).event == SETTLED
    # an action reading with the threshold's share of the frames' probability is still verified
    assert start(parsed([("Being_in_category", 0.1), ("Bringing", 0.35)])).event == ASK
    # the share is of the frames' probability, not of the word's: telling 0.39 + 0.04 of the frames' 0.47 (the
    # rest: the word evokes no task; "where is alice" is so), and the action readings' 0.04 is no reason to ask
    assert start(parsed([("Being_in_category", 0.04), ("Motion", 0.02), ("Cotheme", 0.02)])).event == SETTLED


def test_refusals_walk_down_t_prime_without_repeating():
    u = _dialogue(_parsed(), offer_teaching=False)
    move, asked = u.start(), []
    while move.event == ASK:
        asked.append(move.question.frame)
        move = u.answer(classify("no"))
    assert move.event == BEYOND
    assert asked[0] == "Bringing" and len(asked) == len(set(asked))
    assert asked[1:] == [r.frame for r in u.suggestions(0, exclude=["Bringing"])]


def test_no_task_found_starts_with_suggestions():
    move = _dialogue(_parsed(tasks=False)).start()
    assert move.question.kind == "suggest"


def test_after_the_last_suggestion_the_robot_asks_to_be_taught():
    u = _dialogue(_parsed(), offer_teaching=True)
    move = u.start()
    while move.event == ASK and move.question.kind != "teach":
        move = u.answer(classify("no"))
    assert move.question.kind == "teach"
    assert u.answer(classify("take the bowl. put it on the table")).event == TEACH_STEPS
    u2 = _dialogue(_parsed())
    u2.start()
    move = u2.answer(classify("let me teach you"))
    assert move.question.kind == "teach"
    assert u2.answer(classify("no")).event == BEYOND


def test_an_unclear_reply_repeats_the_question():
    u = _dialogue(_parsed())
    first = u.start().question
    again = u.answer(classify("the bowl")).question
    assert again.kind == first.kind and again.text.endswith(first.text) and again.text != first.text


def _at_verb(verb: str, frame: str) -> ParsedInstruction:
    """A confident task evoked by ``verb`` (one word)."""
    task = Task(frame, verb, 0.95, list(AT_P), 0, 1)
    return ParsedInstruction(f"{verb} some water to the bowl", [verb] + TOKENS[1:], [task], lemmas=[verb] + TOKENS[1:])


def test_new_verb_policies_verify_a_confident_prediction_at_a_verb_the_corpus_lacks():
    ranker = default_ranker()
    new = "zzz-new-verb"
    assert ranker.is_new_verb([new])
    # one of placing's own words in frames/catalogue.toml
    listed = next(u for u in catalogue.frames()["Placing"].lexical_units if " " not in u)
    for policy, expected in (("off", SETTLED), ("all", ASK), ("unlisted", ASK)):
        assert _dialogue(_at_verb(new, "Placing"), verify_new_verbs=policy).start().event == expected, policy
    assert _dialogue(_at_verb(new, "Placing"), verify_new_verbs=True).start().event == ASK
    # that word, new to a corpus that lacks it, is not verified under "unlisted", since the catalogue vouches
    unlisted_ranker = dataclasses.replace(ranker, units=frozenset({"zzz-other"}))
    u = TaskUnderstanding(_at_verb(listed, "Placing"), AT_P, unlisted_ranker, 0.6, verify_new_verbs="unlisted")
    assert u.start().event == SETTLED
    u = TaskUnderstanding(_at_verb(listed, "Placing"), AT_P, unlisted_ranker, 0.6, verify_new_verbs="all")
    assert u.start().event == ASK
    assert listed_unit("Placing", [listed]) and not listed_unit("Placing", [new])


def test_an_unknown_new_verb_policy_is_an_error():
    with pytest.raises(TcarError):
        _dialogue(_parsed(), verify_new_verbs="sometimes")


def test_the_new_verb_setting_takes_a_policy_or_the_old_flag(monkeypatch):
    from tcar_asp.dialogue.conversation import DEFAULT_VERIFY_NEW_VERBS, verify_new_verbs_setting

    for raw, policy in (("0", "off"), ("1", "all"), ("unlisted", "unlisted"), ("ALL", "all")):
        monkeypatch.setenv("TCAR_ASP_VERIFY_NEW_VERBS", raw)
        assert verify_new_verbs_setting() == policy
    for raw in ("sometimes", "nan"):
        monkeypatch.setenv("TCAR_ASP_VERIFY_NEW_VERBS", raw)
        with pytest.raises(TcarError):
            verify_new_verbs_setting()
    monkeypatch.delenv("TCAR_ASP_VERIFY_NEW_VERBS")
    assert verify_new_verbs_setting() == DEFAULT_VERIFY_NEW_VERBS


def test_a_confidence_bound_must_be_a_number_and_nan_is_none(monkeypatch):
    from tcar_asp.dialogue.conversation import confidence_threshold, new_instruction_confidence

    monkeypatch.setenv("TCAR_ASP_CONFIDENCE_THRESHOLD", "1.01")  # verify every prediction
    assert confidence_threshold() == 1.01
    for raw in ("abc", "nan", "NaN"):
        monkeypatch.setenv("TCAR_ASP_CONFIDENCE_THRESHOLD", raw)
        with pytest.raises(TcarError, match="not a number"):
            confidence_threshold()
    monkeypatch.setenv("TCAR_ASP_NEW_INSTRUCTION_CONFIDENCE", "nan")
    with pytest.raises(TcarError, match="TCAR_ASP_NEW_INSTRUCTION_CONFIDENCE"):
        new_instruction_confidence()
