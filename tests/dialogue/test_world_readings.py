"""Readings the world implies (caused motion, company) and the verification of a reading the world fell
back to.  The parser's output is built by hand so that the test does not depend on a trained model;
the logic program, the world and the conversation are the real ones.
"""

from __future__ import annotations

import re

from tcar_asp.dialogue.answers import classify
from tcar_asp.dialogue.conversation import Conversation
from tcar_asp.kb.world import load_world
from tcar_asp.logic.solver import solve
from tcar_asp.tasks import Argument, ParsedInstruction, Task

from helpers import W


def _parse(text: str, frame: str, lu: str, args: dict[str, str], confidence: float = 0.95,
           alternatives: list[tuple[str, float]] | None = None) -> ParsedInstruction:
    """One task; ``args`` role -> words (the head is the last word)."""
    tokens = re.findall(r"\w+|[^\w\s]", text)
    low = [t.lower() for t in tokens]

    def at(words: list[str]) -> int:
        return next(i for i in range(len(low)) if low[i:i + len(words)] == words)

    arguments = []
    for role, words in args.items():
        wt = words.lower().split()
        start = at(wt)
        arguments.append(Argument(role, words, start, start + len(wt), wt[-1]))
    start = at([lu])
    task = Task(frame, lu, confidence, arguments, start, start + 1, alternatives=list(alternatives or []))
    return ParsedInstruction(text, tokens, [task], lemmas=low)


def _house():
    return load_world(None)


def test_a_carryable_theme_of_a_motion_is_carried_there():
    parsed = _parse("move the book to the bedroom", "Motion", "move",
                    {"Theme": "the book", "Goal": "to the bedroom"}, alternatives=[("Taking", 0.02)])
    out = solve(parsed, _house())
    assert out.tasks[0].frame == "Bringing"
    assert ("pick", W + "book") in {(s.action, s.args[0]) for s in out.plan}


def test_a_theme_of_a_motion_the_robot_cannot_carry_is_refused_not_dropped():
    """"move the sofa to the kitchen" moved the robot alone, the sofa unsaid (world.lp carried/3 only for
    objects); now the moving reading says why it cannot be done, and so does a thing the world lacks."""
    parsed = _parse("move the sofa to the kitchen", "Motion", "move", {"Theme": "the sofa", "Goal": "to the kitchen"},
                    alternatives=[("Bringing", 0.3)])
    out = solve(parsed, _house())
    assert (out.status, out.explanation) == ("infeasible", "A sofa cannot be grasped; I can only pick up objects.")
    parsed = _parse("move the chair to the kitchen", "Motion", "move", {"Theme": "the chair", "Goal": "to the kitchen"})
    out = solve(parsed, _house())
    assert (out.status, out.explanation) == ("infeasible", "There is no chair in this world.")


def test_shutting_what_cannot_be_switched_closes_it():
    """"shut" evokes switching off and closing; the parser's switching of the fridge is ruled out, and the
    closing took no Device, and then, already the case, lost to a far-fetched complete reading (the releasing,
    0.017). Now the closing takes the Device (templates.lp slot_role/4), and no alternative with under a quarter
    of the likeliest one's weight is chosen (world.lp far_fetched/2)."""
    def parsed():
        return _parse("shut the fridge", "Change_operational_state", "shut", {"Device": "the fridge"},
                      confidence=0.64, alternatives=[("Closure", 0.21), ("Releasing", 0.017), ("Arriving", 0.016)])
    out = solve(parsed(), _house())  # the fridge is closed
    assert (out.status, out.tasks[0].frame, out.plan, out.notes) == ("planned", "Closure", [],
                                                                     ["That is already the case."])
    world = _house()
    world.update('PREFIX tcar: <https://w3id.org/tcar-asp/vocab#> PREFIX w: <%s> '
                 'DELETE { w:fridge tcar:state ?s } INSERT { w:fridge tcar:state "open" } '
                 'WHERE { w:fridge tcar:state ?s }' % W)
    out = solve(parsed(), world)
    assert [(s.action, *s.args) for s in out.plan] == [("move", W + "fridge"), ("close", W + "fridge")]


def test_the_robot_as_the_theme_of_a_motion_stays_a_motion():
    parsed = _parse("you move to the bedroom", "Motion", "move", {"Theme": "you", "Goal": "to the bedroom"})
    out = solve(parsed, _house())
    assert out.tasks[0].frame == "Motion" and out.status == "planned"


def test_a_person_after_with_makes_a_motion_a_following():
    parsed = _parse("go to the kitchen with alice", "Motion", "go", {"Goal": "to the kitchen"})
    out = solve(parsed, _house())
    assert out.tasks[0].frame == "Cotheme" and out.tasks[0].entities["Cotheme"] == W + "alice"
    assert any(s.action == "follow" and s.args[-1] == W + "alice" for s in out.plan)


def test_a_thing_after_with_or_with_inside_an_argument_is_no_company():
    parsed = _parse("go to the kitchen with the mug", "Motion", "go", {"Goal": "to the kitchen"})
    assert solve(parsed, _house()).tasks[0].frame == "Motion"
    parsed = _parse("go to the sofa with alice", "Motion", "go", {"Goal": "to the sofa with alice"})
    assert solve(parsed, _house()).tasks[0].frame == "Motion"


class _Stub:
    """A parser that always gives the same parse, and the given type-free arguments."""

    def __init__(self, parsed: ParsedInstruction, argument_types: list[Argument]):
        self.parsed, self.types = parsed, argument_types

    def parse(self, text: str) -> ParsedInstruction:
        return self.parsed

    def argument_types(self, text: str) -> list[Argument]:
        return list(self.types)


def _sideways(confidence: float) -> tuple[_Stub, ParsedInstruction]:
    # the parser's switching reading names no device; the world falls back to a turn it cannot complete
    parsed = _parse("switch to the left", "Change_operational_state", "switch", {"Device": "the left"},
                    confidence=0.6, alternatives=[("Change_direction", confidence), ("Motion", 0.05)])
    return _Stub(parsed, [Argument("Direction", "to the left", 1, 4, "left")]), parsed


def test_a_low_confidence_reading_the_world_fell_back_to_is_verified_first():
    parser, _ = _sideways(0.3)
    conv = Conversation(_house(), parser, threshold=0.4, execute=False)
    out = conv.start("switch to the left")
    assert out.question.kind == "confirm" and out.question.frame == "Change_direction"
    suggested = []
    while out.question is not None and out.question.kind in ("confirm", "suggest"):
        out = conv.reply("no")
        if out.question is not None and out.question.kind == "suggest":
            suggested.append(out.question.frame)
    # every other known type is suggested, but never the one the world ruled out
    assert "Motion" in suggested and "Change_operational_state" not in suggested


def test_the_verified_fallback_is_planned_with_its_own_arguments():
    parser, _ = _sideways(0.3)
    conv = Conversation(_house(), parser, threshold=0.4, execute=False)
    out = conv.start("switch to the left")
    while out.question is not None and out.question.frame != "Motion":
        out = conv.reply("no")
    out = conv.reply("yes")
    assert out.status == "planned" and out.tasks[0].frame == "Motion"


def test_a_sure_enough_fallback_asks_the_logic_programs_question():
    parser, _ = _sideways(0.5)
    out = Conversation(_house(), parser, threshold=0.4, execute=False).start("switch to the left")
    assert out.question is not None and out.question.kind not in ("confirm", "suggest")


def test_a_reply_yes_to_the_verification_keeps_the_fallback():
    parser, _ = _sideways(0.3)
    conv = Conversation(_house(), parser, threshold=0.4, execute=False)
    conv.start("switch to the left")
    out = conv.reply("yes")
    assert out.tasks[0].frame == "Change_direction" and out.status == "planned"
    assert classify("yes").is_yes


def test_company_belongs_to_the_task_said_just_before_it():
    text = "go to the kitchen with alice and go to the bedroom"
    parsed = _parse(text, "Motion", "go", {"Goal": "to the kitchen"})
    second = _parse(text, "Motion", "go", {"Goal": "to the bedroom"}).tasks[0]
    second = Task("Motion", "go", 0.95, second.arguments, 7, 8)
    parsed = ParsedInstruction(text, parsed.tokens, [parsed.tasks[0], second], lemmas=parsed.lemmas)
    out = solve(parsed, _house())
    assert [t.frame for t in out.tasks] == ["Cotheme", "Motion"]


def test_a_literal_of_another_kind_rules_the_reading_out():
    """world.lp other_literal: the switching's Operational_state "around" is a direction, so the turn the parser
    offered (0.04) is verified, where it asked "What should I switch around?"."""
    text = "follow alice and turn around"
    parsed = _parse(text, "Change_operational_state", "turn", {"Operational_state": "around"},
                    confidence=0.88, alternatives=[("Change_direction", 0.04)])
    task = parsed.tasks[0]
    parsed = ParsedInstruction(text, parsed.tokens, [Task(task.frame, "turn", 0.88, task.arguments, 3, 4,
                                                          alternatives=task.alternatives)], lemmas=parsed.lemmas)
    conv = Conversation(_house(), _Stub(parsed, []), threshold=0.4, execute=False)
    out = conv.start(text)
    assert (out.question.kind, out.question.frame) == ("confirm", "Change_direction")
    out = conv.reply("yes")
    assert out.status == "planned" and [(s.action, *s.args) for s in out.plan] == [("turn", "around")]
