"""The conversation with the real parser, the real logic program and real worlds."""

from __future__ import annotations

import io

import pytest

from tcar_asp import config
from tcar_asp.dialogue.answers import classify
from tcar_asp.dialogue.conversation import Conversation, understanding_for
from tcar_asp.dialogue.taught import TaughtTasks
from tcar_asp.dialogue.terminal import chat
from tcar_asp.dialogue.understanding import ASK
from tcar_asp.kb.world import load_world

from helpers import DATA, W, solve, world_copy


def _house(tmp_path):
    """A copy of the bundled house the conversation may change."""
    house = tmp_path / "house.ttl"
    house.write_bytes((config.kb_dir() / "worlds" / "house.ttl").read_bytes())
    return load_world(house)


def _replies_until(parser, text: str, frame: str) -> list[str]:
    """"no" to every task type the robot suggests before ``frame`` (which depends on the trained parser)."""
    u = understanding_for(parser, parser.parse(text))
    move, replies = u.start(), []
    while move.event == ASK and move.question.frame != frame:
        replies.append("no")
        move = u.answer(classify("no"))
    assert move.event == ASK, f"{frame} is never suggested for {text!r}"
    return replies


def test_the_papers_example_conversation_through_answers(parser, capsys, tmp_path, monkeypatch):
    # the paper's scenario is a low-confidence prediction: every prediction is verified here
    monkeypatch.setenv("TCAR_ASP_CONFIDENCE_THRESHOLD", "1.01")
    text = "add some water to the bowl"
    answers = _replies_until(parser, text, "Placing") + ["I didn't understand", "Yes"]
    code, out = solve(capsys, tmp_path, text, answers, world=world_copy(tmp_path))
    turns = [(t["robot"], t["human"]) for t in out["dialogue"]]
    assert turns[-2:] == [("Is this task similar to placing?", "I didn't understand"),
                          ("Do you want me to put some water in the bowl?", "Yes")]
    assert "Got it." in out["notes"]
    assert out["tasks"][0]["frame"] == "Placing"
    assert out["tasks"][0]["entities"].get("Theme") == W + "water"
    assert (out["status"], code) == ("planned", 0)
    assert out["plan"][-1]["args"][:2] == [W + "water", W + "bowl"]


def test_a_missing_element_is_asked_and_the_answer_used(parser, capsys, tmp_path):
    world = tmp_path / "example.ttl"
    world.write_bytes((DATA.parent.parent / "data" / "logic-example-world.ttl").read_bytes())
    code, out = solve(capsys, tmp_path, "Put it on the bookshelf.", world=world)
    assert (out["status"], code) == ("needs_input", 3) and out["question"]
    code, out = solve(capsys, tmp_path, "Put it on the bookshelf.", ["the keys"], world=world, extra=("--commit",))
    assert (out["status"], code) == ("planned", 0)
    assert out["dialogue"][0]["human"] == "the keys"
    assert load_world(world).query("ASK { <%skeys> tcar:at <%sbookshelf> }" % (W, W)).askAnswer


def test_several_referents_are_told_apart_by_where_they_are(parser, tmp_path):
    conv = Conversation(load_world(world_copy(tmp_path)), parser)
    out = conv.start("bring me the mug")
    assert out.status == "needs_input" and out.question.kind == "which"
    assert "the red mug on the kitchen table" in out.question.text
    assert "the blue mug on the dinner table" in out.question.text
    out = conv.reply("the one on the dinner table")
    assert out.status == "planned"
    assert out.tasks[0].entities["Theme"] == W + "blue_mug"
    # the plan was carried out: the world changed in place for the next instruction
    assert not conv.world.query("ASK { <%sblue_mug> tcar:at <%sdinner_table> }" % (W, W)).askAnswer


def test_never_mind_withdraws_the_request(parser, tmp_path):
    """"never mind" to a question ends the request with nothing done (it had been "Sorry, I did not get that."
    and the question again): not_understood, exit status 5, the world untouched."""
    conv = Conversation(load_world(world_copy(tmp_path)), parser)
    assert conv.start("bring me the mug").status == "needs_input"
    out = conv.reply("never mind")
    assert (out.status, out.exit_code, out.plan) == ("not_understood", 5, [])
    assert out.explanation == 'All right, I will not do "bring me the mug".'
    assert conv.world.query("ASK { <%sblue_mug> tcar:at <%sdinner_table> }" % (W, W)).askAnswer


def test_a_conjunction_and_words_repeat_the_last_task_with_them(parser, tmp_path):
    """"and the book" after "take the mug" is "take the book" (Conversation._elided), where it asked "Is this task
    similar to bringing?"; the other words of the last task stay, a preposition with them ("and the bedroom"
    after "go to the kitchen"); a conjunction before a task of its own changes nothing."""
    conv = Conversation(_house(tmp_path), parser)
    assert conv.start("take the mug").status == "planned"
    out = conv.start("and the book")
    assert (out.instruction, out.status) == ("take the book", "planned"), out.question
    assert out.notes[0] == 'I take that as "take the book".'
    assert out.tasks[0].entities["Theme"] == "https://w3id.org/tcar-asp/world/house#book"
    conv.start("go to the kitchen")
    assert conv.start("and the bedroom").instruction == "go to the bedroom"
    assert conv.start("and open the fridge").instruction == "and open the fridge"


def test_a_correction_repeats_the_last_task_with_its_words(parser, tmp_path):
    """"the red one" after "bring me the mug", "no, the bedroom" after "go to the kitchen": the last task again
    with those words (Conversation._elided, _continuation), where each asked "Is this task similar to moving?";
    the word standing for a noun is the replaced argument's ("the red mug"); a courtesy is no correction."""
    conv = Conversation(_house(tmp_path), parser)
    conv.start("bring me the mug")
    out = conv.start("the red one")
    assert (out.instruction, out.status) == ("bring me the red mug", "planned"), out.question
    assert out.tasks[0].entities["Theme"] == W + "red_mug"
    conv.start("go to the kitchen")
    out = conv.start("no, the bedroom")
    assert (out.instruction, out.plan[-1].args) == ("go to the bedroom", [W + "bedroom"])
    conv.start("go to the kitchen")
    assert conv.start("the kitchen table").instruction == "the kitchen table"  # said alone: not a correction


def test_a_courtesy_is_answered_and_what_came_before_still_referred_to(parser, tmp_path):
    """"thanks" had asked "Is this task similar to bringing?" (frames/questions.toml [courtesies])."""
    conv = Conversation(_house(tmp_path), parser)
    conv.start("take the mug")
    out = conv.start("thank you, robot")
    assert (out.status, out.answer, out.tasks, out.plan) == ("answered", "You are welcome.", [], [])
    out = conv.start("put it on the dining table")
    assert out.status == "planned" and out.plan[-1].args[:2] == [W + "mug", W + "dining_table"]
    assert conv.start("thanks for nothing").status != "answered"  # not the whole instruction
    assert conv.start("okay").answer == "All right."  # an acknowledgement, not "Is this task similar to bringing?"
    # ... and "how are you", which had said where the robot is ("I am in the hallway.")
    assert conv.start("how are you").answer == "I am fine, thank you. What can I do for you?"
    # ... and what the robot can do, named from the catalogue's task types (one added there is named too)
    answer = conv.start("what can you do").answer
    assert answer.startswith("I can help with bringing, taking, placing, moving,") and "grasping, and" in answer
    # ... and a withdrawal with nothing asked is one, said as [replies] cancel says it ("never mind" had asked "Is this
    # task similar to searching?"); with a question pending it still withdraws the request
    assert conv.start("never mind").answer == "All right, I will not do anything."
    assert conv.start("bring me a drink").status == "needs_input"
    out = conv.reply("never mind")
    assert (out.status, out.explanation) == ("not_understood", 'All right, I will not do "bring me a drink".')


def test_the_one_thing_a_which_question_finds_is_what_it_was_about(parser, tmp_path):
    """"which doors are open?" then "close it": the bedroom door, the one open (report.lp entity/3 of a which slot),
    where it asked "What should I close?"."""
    conv = Conversation(_house(tmp_path), parser)
    assert conv.start("which doors are open").answer == "The bedroom door is open."
    out = conv.start("close it")
    assert out.status == "planned" and out.plan[-1].action == "close"
    assert out.plan[-1].args == ["https://w3id.org/tcar-asp/world/house#bedroom_door"]


def test_a_state_asked_of_it_is_answered_of_what_it_stands_for(parser, tmp_path):
    """"go to the fridge", then "is it open?": answered, where it also asked "What kind of thing do you mean?" and
    waited (world.lp stated_thing/3 of a pronoun)."""
    conv = Conversation(_house(tmp_path), parser)
    conv.start("go to the fridge")
    out = conv.start("is it open")
    assert (out.status, out.answer, out.question) == ("answered", "No, the fridge is not open.", None)
    # ... and a quality the world keeps no word for, of what it stands for ("The coke is with you." had answered
    # where the coke is: report.lp untold_of/3)
    conv.start("bring me the coke")
    out = conv.start("is it cold")
    assert (out.status, out.explanation, out.answer) == ("infeasible", "I do not know whether the coke is cold.", None)


def test_a_reply_that_is_an_instruction_starts_over(parser, tmp_path):
    conv = Conversation(load_world(world_copy(tmp_path)), parser)
    out = conv.start("put it on the shelf")
    assert out.status == "needs_input"
    out = conv.reply("bring me the book")
    assert out.instruction == "bring me the book"
    assert out.status == "planned" and out.tasks[0].frame == "Bringing"
    assert out.dialogue[-1]["human"] == "bring me the book"


def test_teaching_a_composite_task_then_using_it_without_questions(parser, tmp_path):
    conv = Conversation(load_world(world_copy(tmp_path)), parser)
    out = conv.start("set the table")
    # a question about the task type, or a refusal ("a table cannot be grasped"), as the parser reads it
    assert out.status in ("needs_input", "infeasible", "not_understood"), out.status
    out = conv.reply("let me teach you") if out.status == "needs_input" else conv.start("let me teach you")
    assert out.question.kind == "teach" and "set the table" in out.question.text
    out = conv.reply("take the book. put it on the kitchen table")
    assert out.status == "planned"
    assert any("set the table" in n for n in out.notes)
    taught = TaughtTasks().load()["set the table"]
    assert taught.steps == ("take the book.", "put it on the kitchen table")
    fresh = Conversation(load_world(world_copy(tmp_path)), parser)
    again = fresh.start("please set the table")
    assert again.status == "planned" and again.dialogue == []
    assert [s.to_json() for s in again.plan] == [s.to_json() for s in out.plan]


def test_refusing_every_suggestion_ends_beyond_the_robot(parser, tmp_path, monkeypatch):
    monkeypatch.setenv("TCAR_ASP_CONFIDENCE_THRESHOLD", "1.01")
    conv = Conversation(load_world(world_copy(tmp_path)), parser)
    out = conv.run("grasp the book", lambda q, o: "no")
    assert out.status == "not_understood" and "expert" in out.explanation
    kinds = [t["robot"] for t in out.dialogue]
    assert len(kinds) == len(set(kinds)), "a task type was suggested twice"


def test_one_answer_serves_every_task_made_from_the_same_words(parser, tmp_path):
    """"put all the mugs on the table" is a Placing per mug, each with the same ambiguous table: the person
    is asked which table once, and the answer is where every mug goes."""
    conv = Conversation(_house(tmp_path), parser)
    out = conv.start("put all the mugs on the table")
    assert out.status == "needs_input" and out.question.kind == "which", out.question
    assert len(out.tasks) == 3
    out = conv.reply("the dining table")
    assert out.status == "planned", out.question
    assert len(out.dialogue) == 1
    assert {t.entities["Goal"] for t in out.tasks} == {W + "dining_table"}
    assert sorted(t.entities["Theme"] for t in out.tasks) == [W + "blue_mug", W + "mug", W + "red_mug"]
    # the members of a list, made from the same words, are one question too
    conv = Conversation(_house(tmp_path), parser)
    assert len(conv.start("bring the book and the mug to the table").tasks) == 2
    out = conv.reply("the dining table")
    assert out.status == "planned" and len(out.dialogue) == 1, out.question
    assert {t.entities["Goal"] for t in out.tasks} == {W + "dining_table"}


def test_where_a_person_is_is_answered_without_a_verification(parser, tmp_path):
    """"where is alice" without a question mark: the parser gives its frames half the word's probability, and
    of that, telling readings nearly all: the robot answers instead of asking whether it should tell where."""
    for text in ("where is alice", "where is alice?"):
        out = Conversation(_house(tmp_path), parser).start(text)
        assert (out.status, out.answer) == ("answered", "Alice is in the kitchen."), (text, out.question)


def test_both_as_an_answer_to_which_means_each_candidate(parser, tmp_path):
    """"open the cabinet" asks which (both are closed); "both" opens each of them."""
    conv = Conversation(_house(tmp_path), parser)
    assert conv.start("open the cabinet").question.kind == "which"
    out = conv.reply("both")
    assert out.status == "planned", out.question
    assert sorted(t.entities["Containing_object"] for t in out.tasks) == [W + "bathroom_cabinet", W + "kitchen_cabinet"]
    assert sorted(s.args[0] for s in out.plan if s.action == "open") == [W + "bathroom_cabinet", W + "kitchen_cabinet"]


def test_a_pronoun_with_no_antecedent_takes_up_the_instruction_before(parser, tmp_path):
    """"bring me a mug", then "put it on the coffee table": the mug brought, taken back from the person;
    alone, "it" is asked about, and the person and the robot are never what "it" takes up."""
    conv = Conversation(_house(tmp_path), parser)
    mug = conv.start("bring me a mug").tasks[0].entities["Theme"]
    out = conv.start("put it on the coffee table")
    assert out.status == "planned", out.question
    assert out.tasks[0].entities["Theme"] == mug
    assert [(s.action, s.args) for s in out.plan][0] == ("pick", [mug, W + "user"])
    out = Conversation(_house(tmp_path), parser).start("put it on the coffee table")
    assert out.status == "needs_input" and out.question.kind == "missing"


def test_starting_over_twice_is_said_once_and_drops_the_first_instructions_remarks(parser, tmp_path):
    conv = Conversation(_house(tmp_path), parser)
    assert conv.start("put the mug on the table").question.kind == "which"
    assert conv.reply("put the book on the table").question.kind == "which"
    out = conv.reply("bring me the book")
    assert out.status == "planned" and out.instruction == "bring me the book"
    assert out.notes.count("I take that as a new instruction.") == 1, out.notes
    assert [t["human"] for t in out.dialogue] == ["put the book on the table", "bring me the book"]


class _Lines:
    def __init__(self, *lines: str):
        self.lines = list(lines)

    def read(self, _prompt: str):
        return self.lines.pop(0) if self.lines else None


def test_in_a_chat_the_robot_says_it_starts_over_before_it_asks_again(parser, tmp_path):
    out = io.StringIO()
    chat(Conversation(_house(tmp_path), parser), _Lines("put the mug on the table", "put the book on the table"),
         out=out)
    lines = [line for line in out.getvalue().splitlines() if line.strip()]
    restart = next(i for i, line in enumerate(lines) if "I take that as a new instruction." in line)
    assert "Which table" in lines[restart + 1], lines


def test_what_is_in_the_robots_hand_is_what_it_holds(parser, tmp_path):
    """"your hand" is the robot holding things, not a hand the world lacks ("There is no hand in this world")."""
    conv = Conversation(_house(tmp_path), parser)
    assert conv.start("what is in your hand").answer == "I am not holding anything."
    conv.start("take the book")
    assert conv.start("what is in your hand").answer == "I have the book."
    assert conv.start("is the book in your gripper").answer == "Yes, I have the book."


def test_what_the_robot_or_a_person_has_is_asked_of_the_world(parser, tmp_path):
    """"what are you holding", "who has the newspaper": HuRIC has no such question, and the robot had asked
    "Is this task similar to bringing?" (nlu/possessed.py reads them as asking where the thing is)."""
    conv = Conversation(_house(tmp_path), parser)
    assert conv.start("what are you holding").answer == "I am not holding anything."
    assert conv.start("are you carrying anything").answer == "I am not holding anything."
    assert conv.start("who has the newspaper").answer == "The newspaper is with Bob."
    assert conv.start("does bob have the newspaper").answer == "Yes, the newspaper is with Bob."
    conv.start("take the book")
    assert conv.start("do you have the book").answer == "Yes, I have the book."
    assert conv.start("what do you have").answer == "I have the book."
    assert conv.start("are you holding the mug").answer.startswith("No, the mug is on the kitchen table")
    # ... and asked as a condition, not verified as a new verb ("Is this task similar to telling where something
    # is?": dialogue/understanding.py possessive_reading)
    out = conv.start("if you have the book, put it on the dining table")
    assert out.status == "planned" and out.plan[-1].args[:2] == [W + "book", W + "dining_table"], out.question
    out = conv.start("if you have the mug, put it on the dining table")
    assert (out.status, out.plan, out.notes) == ("planned", [], ['So I will not do that ("put it on the dining table").'])


def test_the_people_in_the_whole_home_are_everyone_where_they_are(parser, tmp_path):
    """The world names nothing "house": "who is in the house" had said "I cannot tell.", "is there anyone in the
    house" asked "What are you looking for?" (report.lp home_people_asked/1)."""
    conv = Conversation(_house(tmp_path), parser)
    everyone = "Alice is in the kitchen. Bob is at the dining table in the dining room."
    assert conv.start("who is in the house").answer == everyone
    assert conv.start("is there anyone in the house").answer == everyone
    assert conv.start("who is in the kitchen").answer == "Alice is in the kitchen."


@pytest.mark.parametrize("text, answer", [
    # "where did i leave my keys": the parser's releasing at 0.38 had been verified ("Is this task similar to
    # releasing?"), though the rules read a where-question whatever the verb (world.lp where_asked/3)
    ("where did i leave my keys", "The keys are on the nightstand in the bedroom."),
    ("where did i put my keys", "The keys are on the nightstand in the bedroom."),
])
def test_a_doubtful_task_the_world_answers_as_a_question_is_answered_unverified(parser, monkeypatch, text, answer):
    monkeypatch.setenv("TCAR_ASP_CONFIDENCE_THRESHOLD", "1.01")  # every prediction doubtful
    out = Conversation(load_world(None), parser).start(text)
    assert (out.status, out.answer, out.dialogue) == ("answered", answer, [])


def test_a_doubtful_task_the_world_would_act_on_is_still_verified(parser, monkeypatch):
    monkeypatch.setenv("TCAR_ASP_CONFIDENCE_THRESHOLD", "1.01")
    out = Conversation(load_world(None), parser).start("take the book")
    assert (out.status, out.question.kind) == ("needs_input", "confirm")


class _Doubting:
    """The real parser, but the tasks of one instruction given the confidences and alternatives the test
    says: which frames a verification would choose among must not depend on the trained models."""

    def __init__(self, parser, text: str, task: int, frame: str, confidence: float,
                 alternatives: list[tuple[str, float]]):
        self._parser, self._text = parser, text
        self._doubt = (task, frame, confidence, alternatives)

    def __getattr__(self, name):
        return getattr(self._parser, name)

    def parse(self, text: str):
        import dataclasses

        parsed = self._parser.parse(text)
        if text != self._text:
            return parsed
        k, frame, confidence, alternatives = self._doubt
        tasks = list(parsed.tasks)
        assert tasks[k].frame == frame, (text, tasks[k].frame)
        tasks[k] = dataclasses.replace(tasks[k], confidence=confidence, alternatives=alternatives)
        return dataclasses.replace(parsed, tasks=tasks)


def test_a_doubt_between_readings_that_act_alike_is_not_asked(parser, tmp_path):
    # giving it to Alice or bringing it to her: either hands her the remote, so no answer could change the plan
    text = "take the remote and give it to alice"
    doubting = _Doubting(parser, text, 1, "Giving", 0.35, [("Bringing", 0.30), ("Placing", 0.02)])
    out = Conversation(_house(tmp_path), doubting).start(text)
    assert out.status == "planned" and out.dialogue == [] and "Got it." not in out.notes
    assert [(s.action, *(a.rsplit("#", 1)[-1] for a in s.args)) for s in out.plan][-1] == ("hand", "remote", "alice")


def test_a_doubt_between_readings_that_act_otherwise_is_asked(parser, tmp_path):
    # taking the mug to the kitchen leaves it there, taking it picks it up: the answer decides the plan
    text = "take the mug to the kitchen"
    doubting = _Doubting(parser, text, 0, "Bringing", 0.35, [("Taking", 0.30)])
    out = Conversation(_house(tmp_path), doubting).start(text)
    assert (out.status, out.question.text) == ("needs_input", "Is this task similar to bringing?")


def test_a_doubt_with_a_single_reading_is_still_asked(parser, tmp_path):
    # the doubt is then whether the words are that task at all
    text = "take the remote and give it to alice"
    doubting = _Doubting(parser, text, 1, "Giving", 0.35, [("Bringing", 0.01)])
    out = Conversation(_house(tmp_path), doubting).start(text)
    assert (out.status, out.question.text) == ("needs_input", "Is this task similar to giving?")


@pytest.mark.parametrize("first, put", [
    ("take the book", ("put", "book", "coffee_table")),  # it had asked "Where should I put it?"
    ("bring me the mug", ("put", "mug", "kitchen_table")),  # ... and the mug is not put back with the person
])
def test_put_back_is_where_the_last_plan_took_the_thing_from(parser, tmp_path, first, put):
    for again in ("put it back", "put it where it was"):  # (world.lp returned/3 of a clause where it was)
        conv = Conversation(_house(tmp_path), parser)
        assert conv.start(first).status == "planned"
        out = conv.start(again)
        assert out.status == "planned", (again, out.question)
        assert [(s.action, *(a.rsplit("#", 1)[-1] for a in s.args)) for s in out.plan][-1] == put, again
