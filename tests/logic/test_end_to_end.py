"""From text to plan: the real parser (CRFs trained on HuRIC) and the logic program.

The acceptance cases of the issue on the bundled world kb/worlds/house.ttl, and
the conformance scenarios on the example world.  Skipped while the parser
cannot be loaded; the hand-built parses of test_solve.py cover the logic
program itself.  Assertions are on frames, individuals, plans and final states,
not on the parser's confidences.
"""

from __future__ import annotations

import pytest

from build import W, instruction as I
from checking import solve_checked
from tcar_asp import config
from tcar_asp.kb.world import load_world
from tcar_asp.logic.solver import solve
from tcar_asp.outcome import Hints


@pytest.fixture(scope="module")
def parser():
    try:
        from tcar_asp.nlu.parser import Parser
        return Parser.load(progress=False)
    except (ImportError, FileNotFoundError) as err:
        pytest.skip(f"the parser is not available: {err}")


@pytest.fixture
def house():
    return load_world(config.kb_dir() / "worlds" / "house.ttl")


def _answered(parser, house, text: str) -> str | None:
    """The answer to a question, which must be answered (the question or explanation otherwise)."""
    out = solve(parser.parse(text), house)
    assert out.status == "answered", (out.question, out.explanation)
    return out.answer


def acts(out) -> list[tuple[str, ...]]:
    return [(s.action, *(a.split("#")[-1] for a in s.args)) for s in out.plan]


def fl(name: str, *local: str) -> tuple[str, tuple[str, ...]]:
    return name, tuple(a if a in ("on", "off", "open", "closed", "left") else W + a for a in local)


def parsed_frames(out) -> list[str]:
    return [t.frame for t in out.tasks]


# ---- one task of each supported frame, on the bundled house ----

SINGLE = [  # instruction, frame, plan (or the equally short plans), a fluent true afterwards (None: a marker action only)
    ("Take the red mug.", "Taking", [[("move", room), ("move", "dining_table"), ("pick", "red_mug", "dining_table")]
                                     for room in ("kitchen", "living_room")],  # the dining room is next to both
     fl("holds", "red_mug")),
    ("Bring me the book.", "Bringing", [("move", "coffee_table"), ("pick", "book", "coffee_table"), ("move", "user"),
                                        ("hand", "book", "user")], fl("hasobject", "user", "book")),
    ("Go to the kitchen.", "Motion", [("move", "kitchen")], fl("at_robot", "kitchen")),
    ("Enter the bathroom.", "Arriving", [("move", "bathroom")], fl("at_robot", "bathroom")),
    ("Turn on the tv.", "Change_operational_state", [("move", "tv"), ("switch_on", "tv")], fl("current_state", "tv", "on")),
    ("Open the fridge.", "Closure", [("move", "fridge"), ("open", "fridge")], fl("current_state", "fridge", "open")),
    ("Close the bedroom door.", "Closure", [("move", "bedroom_door"), ("close", "bedroom_door")],
     fl("current_state", "bedroom_door", "closed")),
    # the living room and the kitchen are linked both through the dining room and through the
    # hallway: either shortest route
    ("Give the remote to Alice.", "Giving", [[("move", "sofa"), ("pick", "remote", "sofa"), ("move", room),
                                              ("move", "alice"), ("hand", "remote", "alice")]
                                             for room in ("dining_room", "hallway")],
     fl("hasobject", "alice", "remote")),
    ("Grasp the apple.", "Manipulation", [("move", "counter"), ("pick", "apple", "counter")], fl("holds", "apple")),
    ("Find the keys.", "Locating", [("move", "nightstand"), ("find", "keys")], fl("at_robot", "nightstand")),
    ("Look at the tv.", "Perception_active", [("move", "tv"), ("look_at", "tv")], fl("at_robot", "tv")),
    ("Check the bedroom.", "Inspecting", [("move", "bedroom"), ("inspect", "bedroom")], fl("at_robot", "bedroom")),
    ("Follow me.", "Cotheme", [("move", "user"), ("follow", "user")], fl("at_robot", "user")),
    ("Turn left.", "Change_direction", [("turn", "left")], None),
]


@pytest.mark.parametrize("text,frame,plan,fluent", SINGLE, ids=[c[1] + ": " + c[0] for c in SINGLE])
def test_single_task_of_each_frame(parser, house, text, frame, plan, fluent):
    out = solve(parser.parse(text), house)
    assert parsed_frames(out) == [frame]
    assert out.status == "planned", (out.explanation, out.question)
    assert acts(out) in plan if isinstance(plan[0], list) else acts(out) == plan
    if fluent:
        assert fluent in out.final_state


def test_placing_and_releasing(parser, house):
    out = solve(parser.parse("Take the apple and drop it."), house)
    assert parsed_frames(out) == ["Taking", "Releasing"]
    assert out.status == "planned" and acts(out)[-1] == ("put", "apple", "counter")
    out = solve(parser.parse("Put the book on the counter."), house)
    assert parsed_frames(out) == ["Placing"]
    assert out.status == "planned" and acts(out)[-1] == ("put", "book", "counter")
    assert fl("hasobject", "counter", "book") in out.final_state


# ---- the issue's other acceptance cases ----

def test_take_the_mug_and_bring_it_to_me(parser, house):
    # the house has three mugs, but only one is named "mug" (the red and blue ones are only also
    # called so): the one named is meant, with no question
    parsed = parser.parse("take the mug and bring it to me")
    out = solve_checked(parsed, house)
    assert parsed_frames(out) == ["Taking", "Bringing"]
    assert out.status == "planned" and out.question is None
    assert out.tasks[0].entities["Theme"] == W + "mug" and out.tasks[1].entities["Theme"] == W + "mug"
    assert acts(out)[:2] == [("move", "kitchen_table"), ("pick", "mug", "kitchen_table")]
    assert acts(out)[-1] == ("hand", "mug", "user")
    assert fl("hasobject", "user", "mug") in out.final_state


def test_a_phrase_naming_no_one_in_particular_asks_which(parser, house):
    # "cup" is only an alternative label, of all three mugs: asked, then planned
    parsed = parser.parse("take the cup and bring it to me")
    out = solve(parsed, house)
    assert out.status == "needs_input" and out.question.kind == "which"
    assert {W + "mug", W + "red_mug", W + "blue_mug"} <= set(out.question.candidates)
    out = solve_checked(parsed, house, Hints(referents={(out.question.task, out.question.role): W + "red_mug"}))
    assert out.status == "planned" and out.tasks[1].entities["Theme"] == W + "red_mug"
    assert acts(out)[-1] == ("hand", "red_mug", "user")


def test_bring_me_the_coke_opens_the_closed_fridge(parser, house):
    out = solve_checked(parser.parse("bring me the coke"), house)
    assert parsed_frames(out) == ["Bringing"] and out.status == "planned"
    steps = acts(out)
    assert steps[:3] == [("move", "fridge"), ("open", "fridge"), ("pick", "coke", "fridge")]
    assert fl("hasobject", "user", "coke") in out.final_state
    assert fl("current_state", "fridge", "open") in out.final_state


def test_a_wrong_source_is_corrected_by_the_world(parser, house):
    out = solve(parser.parse("Take the book from the counter."), house)
    assert parsed_frames(out) == ["Taking"] and out.status == "planned"
    assert acts(out) == [("move", "coffee_table"), ("pick", "book", "coffee_table")]
    assert any("coffee table" in n and "counter" in n for n in out.notes), out.notes


def test_an_absent_object_is_infeasible(parser, house):
    out = solve(parser.parse("Bring me the umbrella."), house)
    assert parsed_frames(out) == ["Bringing"]
    assert out.status == "infeasible" and out.plan == []
    assert "umbrella" in out.explanation


def test_where_is_the_remote_is_answered(parser, house):
    out = solve(parser.parse("where is the remote?"), house)
    assert out.status == "answered" and out.plan == []
    assert "sofa" in out.answer and "living room" in out.answer


def test_what_the_robot_says_agrees_in_number_with_what_it_is_said_of(parser, house):
    out = solve(parser.parse("what is on the nightstand?"), house)
    assert out.answer == "The glasses, the keys and the phone are on the nightstand.", out.answer
    assert solve(parser.parse("where are the keys?"), house).answer == "The keys are on the nightstand in the bedroom."
    note = solve(parser.parse("bring the keys to alice"), house).notes
    assert "The keys are on the nightstand." in note, note
    note = solve(parser.parse("take the slippers from the bed"), house).notes
    assert note == ["The slippers are on the shoe rack, not on the bed; I'll take them from there."], note


def test_where_a_person_is_is_said_by_the_place_they_are_at(parser, house):
    out = solve(parser.parse("where is bob?"), house)
    assert out.status == "answered" and out.answer == "Bob is at the dining table in the dining room."
    assert solve(parser.parse("where am i?"), house).answer == "You are at the sofa in the living room."


def test_a_room_an_earlier_task_goes_to_tells_which_of_several_is_meant(parser, house):
    for room in ("bathroom", "kitchen"):
        out = solve(parser.parse(f"go to the {room} and open the cabinet"), house)
        assert out.status == "planned", out.question
        assert out.tasks[1].entities["Containing_object"] == W + f"{room}_cabinet"
    assert solve(parser.parse("open the cabinet"), house).status == "needs_input"
    # ... also one that takes a thing there (templates.lp destination/2), which had asked "Which cabinet do you mean"
    out = solve(parser.parse("bring the book to the kitchen and put it in the cabinet"), house)
    assert out.status == "planned", out.question
    assert acts(out)[-1] == ("put", "book", "kitchen_cabinet")


def test_away_said_alone_where_one_goes_from_is_away_from_the_speaker(parser, house):
    """"go away", the parser's Source "away", said "There is no away in this world." (language.lp thence_word/1)."""
    world = house.copy()
    world.apply_state(solve(parser.parse("come here"), world).final_state)
    out = solve(parser.parse("go away"), world)
    assert out.status == "planned", out.explanation
    assert acts(out) and acts(out)[-1][0] == "move" and acts(out)[-1][1] != "user"


def test_where_the_words_place_a_thing_wins_over_its_plainest_name(parser, house):
    """Three mugs, one called just "mug" (kitchen table), the blue one on the living room's coffee table:
    a room or a holder the instruction names decides before the name does."""
    for text in ("take the mug from the living room", "take the mug from the coffee table",
                 "go to the living room and take the mug"):
        out = solve(parser.parse(text), house)
        assert out.status == "planned", (text, out.question)
        assert out.tasks[-1].entities["Theme"] == W + "blue_mug", text
        assert ("pick", "blue_mug", "coffee_table") in acts(out), text
    for text in ("take the mug", "go to the living room and take the mug from the kitchen table"):
        assert solve(parser.parse(text), house).tasks[-1].entities["Theme"] == W + "mug", text


def test_a_thing_the_world_lacks_is_named_as_it_was_said(parser, house):
    assert solve(parser.parse("bring me the scissors"), house).explanation == "There are no scissors in this world."
    assert solve(parser.parse("bring me the umbrella"), house).explanation == "There is no umbrella in this world."


def test_a_taking_with_a_person_after_to_that_no_argument_took_is_a_bringing_to_them(parser, house):
    """"take the mug to alice": the parser's Taking had no role for "to alice" and only picked the mug up
    (world.lp unclaimed_mark/2, error unmarked); a person the parser gave a role keeps the parser's reading."""
    out = solve(parser.parse("take the mug to alice"), house)
    assert (out.tasks[0].frame, acts(out)[-1]) == ("Bringing", ("hand", "mug", "alice")), out.question
    out = solve(parser.parse("Give the remote to Alice."), house)
    assert (out.tasks[0].frame, acts(out)[-1]) == ("Giving", ("hand", "remote", "alice"))


def test_two_things_each_to_a_person_are_two_tasks(parser, house):
    """"bring the mug to alice and the book to bob" had brought the mug to Alice only, its Goal "to alice and the book
    to bob" (spaCy tags "alice" a verb: coordination._repeated_marker)."""
    out = solve(parser.parse("bring the mug to alice and the book to bob"), house)
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "mug", "alice"), ("hand", "book", "bob")]
    # ... and the giving the extractor gave only "the mug", which asked "Which alice do you mean: Alice in the
    # kitchen or Bob at the dining table?" (coordination._loose_gapped)
    out = solve(parser.parse("give the mug to alice and the book to bob"), house)
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "mug", "alice"), ("hand", "book", "bob")]
    # ... and two Takings the splitter gives a Goal each are Bringings (world.lp goes_nowhere), where they were two
    # things to hold at once
    out = solve(parser.parse("take the mug to alice and the book to bob"), house)
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "mug", "alice"), ("hand", "book", "bob")]
    # ... and the two objects of each said first, the second clause's person in no argument (the extractor's
    # Recipient, Theme, Theme: coordination._loose_first_object), which asked "Which alice do you mean"
    for verb in ("give", "bring"):
        out = solve(parser.parse(f"{verb} alice the mug and bob the book"), house)
        assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "mug", "alice"), ("hand", "book", "bob")], verb


def test_a_name_said_as_it_is_wins_over_one_its_lemma_gives(parser, house):
    """"glasses" has the lemma "glass", which names the glass too; the words as said name the glasses."""
    out = solve(parser.parse("put the glasses on the desk"), house)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == W + "glasses", out.question
    assert solve(parser.parse("bring me the glass"), house).tasks[0].entities["Theme"] == W + "glass"


def test_where_the_robot_is_is_answered_when_asked_of_you(parser, house):
    out = solve(parser.parse("where are you?"), house)
    assert (out.status, out.answer) == ("answered", "I am in the hallway."), out.explanation
    assert out.tasks[0].entities.get("Theme", "").endswith("#robot")
    house.update("DELETE { w:robot tcar:at ?p } INSERT { w:robot tcar:at w:alice } WHERE { w:robot tcar:at ?p }")
    assert solve(parser.parse("where are you?"), house).answer == "I am with Alice."


def test_what_is_on_a_table_lists_what_the_world_has_there(parser, house):
    out = solve(parser.parse("what is on the kitchen table?"), house)
    assert out.status == "answered" and out.plan == []
    assert "mug" in out.answer and "bottle" in out.answer and "coke" not in out.answer, out.answer
    fridge = solve(parser.parse("what is in the fridge?"), house)
    assert "milk" in fridge.answer and "mug" not in fridge.answer, fridge.answer
    assert fridge.answer.count(".") == 1 and fridge.answer.endswith(" and the yogurt are in the fridge."), fridge.answer


def test_a_state_read_into_the_theme_is_answered_from_the_world(parser, house):
    """The parser reads "is the tv on?" with the state in the thing asked about ("the tv on", a Being_located
    Theme or a Being_in_category Item): the answer is the tv's state, not its place or a question."""
    from rdflib import Literal, Namespace, URIRef

    parsed = parser.parse("is the tv on?")
    assert [a.text for a in parsed.tasks[0].arguments] == ["the tv on"]  # the reading under test
    assert solve(parsed, house).answer == "No, the tv is not on."
    world = house.copy()
    state = Namespace("https://w3id.org/tcar-asp/vocab#").state
    world.graph.set((URIRef(W + "tv"), state, Literal("on")))
    assert solve(parsed, world).answer == "Yes, the tv is on."


def test_what_is_on_an_empty_place_is_nothing(parser, house):
    from rdflib import Namespace, URIRef

    world = house.copy()
    at = Namespace("https://w3id.org/tcar-asp/vocab#").at
    for triple in list(world.graph.triples((None, at, URIRef(W + "kitchen_table")))):
        world.graph.remove(triple)
    out = solve(parser.parse("what is on the kitchen table?"), world)
    assert out.status == "answered" and out.answer == "There is nothing on the kitchen table."


# ---- the conformance scenarios, on the example world ----

CASES = [  # instruction, answer, status, a fluent true afterwards
    ("Turn on the tv.", None, "planned", ("current_state", (W + "tv", "on"))),
    ("Bring me the book.", None, "planned", ("hasobject", (W + "user", W + "book"))),
    ("Take the mug and bring it to me.", None, "planned", ("hasobject", (W + "user", W + "mug"))),
    ("Where is the remote?", None, "answered", None),
    ("Bring me the umbrella.", None, "infeasible", None),
    ("Put it on the bookshelf.", None, "needs_input", None),
    ("Put it on the bookshelf.", "the keys", "planned", ("hasobject", (W + "bookshelf", W + "keys"))),
]


@pytest.mark.parametrize("text,answer,status,fluent", CASES, ids=[f"{c[0]}{' +answer' if c[1] else ''}" for c in CASES])
def test_conformance_instructions(parser, world, text, answer, status, fluent):
    parsed = parser.parse(text)
    hints = None
    if answer:
        first = solve(parsed, world)
        assert first.question is not None
        hints = Hints(arguments={(first.question.task, first.question.role): answer})
    out = solve(parsed, world, hints)
    assert out.status == status, (out.explanation, out.question, [t.to_json() for t in out.tasks])
    if fluent:
        assert fluent in out.final_state


def test_words_for_every_one_of_a_kind_make_a_task_of_each(parser, house):
    """"all the doors" fits two doors: one Closure of each, not a which-question; the one already closed
    needs nothing, and is said to; a room said with them narrows them ("all the mugs in the living room")."""
    out = solve(parser.parse("close all the doors"), house)
    assert out.status == "planned", out.question
    assert [t.entities["Container_portal"] for t in out.tasks] == [W + "bathroom_door", W + "bedroom_door"]
    assert acts(out) == [("move", "bedroom_door"), ("close", "bedroom_door")]
    assert out.notes == ["Nothing to do for the bathroom door: that is already the case."]
    # one door said: the one still to close (world.lp one_to_do/3), where it asked which; of two still to open, which
    out = solve(parser.parse("close the door"), house)
    assert (acts(out), out.notes) == ([("move", "bedroom_door"), ("close", "bedroom_door")],
                                      ["I take it you mean the bedroom door: for the bathroom door that is already "
                                       "the case."])
    assert solve(parser.parse("open the cabinet"), house).question.kind == "which"
    # ... not of what an earlier task changes: the bathroom door, opened first, is to close too (HuRIC 3503 lost its
    # plan), and is the one said again (world.lp said_before/2: it had asked which door)
    assert acts(solve(parser.parse("open the bathroom door and then close the door"), house))[-1] == \
        ("close", "bathroom_door")
    # all three mugs, though only one is called just "mug"; each handed over
    out = solve(parser.parse("bring me all the mugs"), house)
    assert sorted(t.entities["Theme"] for t in out.tasks) == [W + "blue_mug", W + "mug", W + "red_mug"]
    assert sorted(a for a in acts(out) if a[0] == "hand") == [("hand", m, "user") for m in
                                                               ("blue_mug", "mug", "red_mug")]
    out = solve(parser.parse("bring all the mugs in the living room to the kitchen"), house)
    assert [t.entities["Theme"] for t in out.tasks] == [W + "blue_mug"]


def test_a_number_says_how_many_of_those_the_words_fit(parser, house, tmp_path):
    """"two mugs" of three is two of them, one task each, and the robot says which it chose: those in its
    room first; "both" is two; of more than there are, all there are, and it says there are fewer."""
    out = solve(parser.parse("bring me two mugs"), house)
    assert out.status == "planned", out.explanation
    mugs = [t.entities["Theme"] for t in out.tasks]
    assert len(set(mugs)) == 2 and set(mugs) < {W + "blue_mug", W + "mug", W + "red_mug"}
    assert sorted(a for a in acts(out) if a[0] == "hand") == sorted(("hand", m[len(W):], "user") for m in mugs)
    assert out.notes[0].startswith("There are three mugs; I chose the ")
    assert len(solve(parser.parse("put both mugs in the sink"), house).tasks) == 2
    out = solve(parser.parse("bring me four mugs"), house)
    assert len(out.tasks) == 3 and out.notes[0].startswith("There are only three mugs: ")
    out = solve(parser.parse("bring me two books"), house)
    assert [t.entities["Theme"] for t in out.tasks] == [W + "book"]
    assert out.notes[0] == "There is only one book: the book."
    # a numeral is a count whatever its size; so is a number as the head, of the words after it
    out = solve(parser.parse("bring me 12 mugs"), house)
    assert len(out.tasks) == 3 and out.notes[0].startswith("There are only three mugs: ")
    out = solve(parser.parse("bring me two of the mugs"), house)
    assert len(out.tasks) == 2 and out.notes[0].startswith("There are three mugs; I chose the ")
    # ... also where the extractor ended the theme at the number (tcar_asp/nlu/partitives.py), and of one
    out = solve(parser.parse("put two of the mugs in the sink"), house)
    assert len(out.tasks) == 2 and {t.entities["Goal"] for t in out.tasks} == {W + "sink"}, out.explanation
    assert out.notes[0].startswith("There are three mugs; I chose the ")
    out = solve(parser.parse("put one of the mugs in the sink"), house)
    assert len(out.tasks) == 1 and out.status == "planned" and acts(out)[-1][::2] == ("put", "sink"), out.explanation
    assert out.notes[0].startswith("There are three mugs; I chose the ")
    out = solve(parser.parse("take one of the mugs from the coffee table"), house)
    assert out.notes[0] == "There is only one mug: the blue mug.", out.notes
    # ... also where spaCy hangs the count on the person (parser.py _verb_phrases)
    out = solve(parser.parse("bring me both of the mugs"), house)
    assert len(out.tasks) == 2 and {t.entities["Beneficiary"] for t in out.tasks} == {W + "user"}, out.explanation
    assert len([a for a in acts(out) if a[0] == "hand"]) == 2
    # a count chooses first those the task is still to be done for: the blue mug is on the coffee table
    out = solve(parser.parse("put one of the mugs on the coffee table"), house)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] != W + "blue_mug", out.notes
    assert acts(out)[-1][0::2] == ("put", "coffee_table") and "That is already the case." not in out.notes
    out = solve(parser.parse("put two of the mugs on the coffee table"), house)
    assert sorted(a[1] for a in acts(out) if a[0] == "put") == ["mug", "red_mug"], out.notes
    out = solve(parser.parse("put everything from the coffee table in the sink"), house)
    assert sorted(t.entities["Theme"] for t in out.tasks) == [W + "blue_mug", W + "book"], out.explanation
    out = solve(parser.parse("close both of the doors"), house)
    assert sorted(t.entities["Container_portal"] for t in out.tasks) == [W + "bathroom_door", W + "bedroom_door"]
    # "both" of a list is no count
    out = solve(parser.parse("bring me both the red mug and the blue mug"), house)
    assert [t.entities["Theme"] for t in out.tasks] == [W + "red_mug", W + "blue_mug"]
    assert not any(n.startswith("There") for n in out.notes), out.notes
    # the robot in the dining room: the red mug there is one of the two
    text = (config.kb_dir() / "worlds" / "house.ttl").read_text(encoding="utf-8")
    moved = tmp_path / "house.ttl"
    moved.write_text(text.replace("tcar:inRoom w:hallway ; tcar:at w:hallway", "tcar:inRoom w:dining_room ; "
                                  "tcar:at w:dining_room", 1), encoding="utf-8")
    out = solve(parser.parse("bring me two mugs"), load_world(moved))
    assert W + "red_mug" in [t.entities["Theme"] for t in out.tasks], out.notes


def test_a_place_said_after_the_theme_of_a_task_with_a_beneficiary_says_which_thing(parser, house):
    """"bring me the mug on the coffee table": "me" is where it goes, so the place the parser gave as a Goal
    says which mug (the blue one there, not the one called just "mug"); so too of "the mugs", of
    "everything", and with "all"."""
    out = solve(parser.parse("bring me the mug on the coffee table"), house)
    assert [t.entities["Theme"] for t in out.tasks] == [W + "blue_mug"]
    assert ("hand", "blue_mug", "user") in acts(out)
    for text in ("bring me the mugs on the coffee table", "bring me all the mugs on the coffee table"):
        assert [t.entities["Theme"] for t in solve(parser.parse(text), house).tasks] == [W + "blue_mug"], text
    out = solve(parser.parse("bring me everything on the coffee table"), house)
    assert out.status == "planned", out.explanation
    assert sorted(t.entities["Theme"] for t in out.tasks) == [W + "blue_mug", W + "book"]


def test_a_motion_to_where_something_is_goes_there(parser, house):
    """"go where alice is": the motion, with no goal of its own, goes where the next task asks about; not
    when the where-clause does not follow the verb ("go and tell me where alice is")."""
    out = solve(parser.parse("go where alice is"), house)
    assert (out.status, acts(out), out.answer) == ("planned", [("move", "alice")], "Alice is in the kitchen.")
    assert out.tasks[0].entities["Goal"] == W + "alice"
    assert acts(solve(parser.parse("go and tell me where alice is"), house)) == []
    # ... also with no task after it, the clause's words naming one thing by its longest name (world.lp loose_name/2:
    # "red mug", not also "mug", which all three mugs are called)
    out = solve(parser.parse("go where the red mug is"), house)
    assert (out.status, acts(out)[-1], out.tasks[0].entities["Goal"]) == ("planned", ("move", "dining_table"),
                                                                         W + "red_mug"), out.question
    # "mug" is the primary name of the mug alone, as in "take the mug" (world.lp loose_named/3; it asked "Where
    # should I go?"); "cup", a name of all three, asks which (loose_several/3), and the answer is where it goes
    out = solve(parser.parse("go where the mug is"), house)
    assert (out.status, acts(out)) == ("planned", [("move", "kitchen_table")]), out.question
    out = solve(parser.parse("go where the cup is"), house)
    assert out.status == "needs_input" and out.question.text.startswith("Which cup do you mean:"), out.question
    assert set(out.question.candidates) == {W + "mug", W + "red_mug", W + "blue_mug"}
    q = out.question
    out = solve_checked(parser.parse("go where the cup is"), house, Hints(referents={(q.task, q.role): W + "red_mug"}))
    assert (out.status, acts(out)[-1]) == ("planned", ("move", "dining_table"))


def test_one_after_a_noun_of_the_same_role_is_that_noun(parser, house):
    """"the blue one" after "the red mug" is the blue mug, not the red mug again; "except the red one" leaves
    the red mug out; with no noun before it, the thing whose name the words before it start (world.lp
    one_described/4), and where they name nothing, "one" stays a pronoun."""
    out = solve(parser.parse("bring me the red mug and the blue one"), house)
    assert [t.entities["Theme"] for t in out.tasks] == [W + "red_mug", W + "blue_mug"]
    out = solve(parser.parse("bring me all the mugs except the red one"), house)
    assert sorted(t.entities["Theme"] for t in out.tasks) == [W + "blue_mug", W + "mug"]
    assert acts(solve(parser.parse("take the blue one"), house))[-1] == ("pick", "blue_mug", "coffee_table")
    assert solve(parser.parse("take the green one"), house).status == "needs_input"


def test_what_cannot_take_part_is_said_in_good_english(parser, house):
    """"An oven cannot be grasped", not "A oven"; a person is no kind of thing ("Bob is a person")."""
    assert solve(parser.parse("pick up the oven"), house).explanation.startswith("An oven cannot be grasped")
    assert solve(parser.parse("pick up bob"), house).explanation.startswith("Bob is a person;")


def test_a_state_asked_as_a_category_needs_no_category(parser, house):
    """"is the bedroom door open?" read as Being_in_category, the state in its Item, of a thing that has one: answered, and
    "What kind of thing do you mean?" not asked as well; of two doors, each is answered (world.lp universal/3 of
    a state said last), where it asked which door."""
    out = solve(parser.parse("is the bedroom door open"), house)
    assert (out.status, out.answer, out.question) == ("answered", "Yes, the bedroom door is open.", None)
    out = solve(parser.parse("is the door open"), house)
    assert (out.status, out.answer) == (
        "answered", "No, the bathroom door is not open. Yes, the bedroom door is open."), out.question


@pytest.mark.parametrize("text, answer", [
    ("is the door closed", "Yes, the bathroom door is closed. No, the bedroom door is not closed."),
    ("is the bedroom door closed", "No, the bedroom door is not closed."),
    ("is the tv turned on", "No, the tv is not on."),
    ("is the kitchen light switched on", "Yes, the lamp is on."),
    ("are the doors open", "No, the bathroom door is not open. Yes, the bedroom door is open."),
])
def test_a_state_asked_with_a_participle_is_answered(parser, house, text, answer):
    """spaCy makes the participle of some of these the root ("is the door closed"), and the taggers read that as a
    command: "Is this task similar to opening or closing?", "What should I switch on?" (nlu/asked_state.py)."""
    out = solve(parser.parse(text), house)
    assert (out.status, out.answer, out.plan) == ("answered", answer, [])


@pytest.mark.parametrize("text, answer", [
    ("which door is open", "The bedroom door is open."),
    ("which doors are closed", "The bathroom door is closed."),
    ("what is open", "The bedroom door is open."),
    ("what is switched on", "The lamp is on."),
])
def test_which_things_are_in_a_state_is_answered_with_those_that_are(parser, house, text, answer):
    """Not "Which door do you mean?" nor a yes or no for each door (world.lp asks_which/4), and for "what" every
    thing that can be in that state (report.lp every_state/2), where "what is open" had answered nothing at all."""
    out = solve(parser.parse(text), house)
    assert (out.status, out.answer, out.question) == ("answered", answer, None)


@pytest.mark.parametrize("text, answer", [
    ("how many devices are off", "Six devices are off. The coffee machine, the computer, the oven, the radio, the tv and "
                                 "the washing machine are off."),
    ("how many doors are open", "The bedroom door is open."),
])
def test_how_many_are_in_a_state_is_counted_among_those_the_words_fit(parser, house, text, answer):
    """It had said "There are two doors. No, the bathroom door is not an open. ..." (report.lp count_in_state/2)."""
    assert solve(parser.parse(text), house).answer == answer


def test_whether_a_place_is_empty_is_answered_by_what_is_there(parser, house):
    """"is the fridge empty" had said where the fridge is, "is the kitchen table empty" asked "What kind of thing do
    you mean?" (report.lp empty_asked/2, world.lp ends_empty/3)."""
    from rdflib import URIRef

    assert solve(parser.parse("is the fridge empty"), house).answer == (
        "The coke, the juice, the milk and the yogurt are in the fridge.")
    assert solve(parser.parse("is the kitchen table empty"), house).answer == "The bottle and the mug are on the kitchen table."
    world = house.copy()
    for thing in ("coke", "juice", "milk", "yogurt"):
        world.graph.remove((URIRef(W + thing), None, None))
        world.graph.remove((None, None, URIRef(W + thing)))
    assert solve(parser.parse("is the fridge empty"), world).answer == "There is nothing in the fridge."


def test_a_class_of_the_worlds_own_names_every_one_of_it(parser, house):
    """kb/worlds/house.ttl's house:Drink (kb/fluents/class_word.rq): "bring me a drink" had said "There is no drink in
    this world."."""
    out = solve(parser.parse("bring me a drink"), house)
    assert out.status == "needs_input"
    assert out.question.text == "Which drink do you mean: the coke, the juice or the milk?"
    out = solve(parser.parse("bring me all the drinks"), house)
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", t, "user") for t in ("coke", "juice", "milk")]


def test_which_of_a_kind_there_are_is_each_of_them(parser, house):
    """"which rooms are there?" read "which room" by its lemmas as asking where something is, and answered nothing
    (world.lp which_said/2 as said); the copies of the one question answer together (solver: across the each_of
    copies); what the rules find no answer to is said so, not left empty."""
    out = solve(parser.parse("which rooms are there"), house)
    assert (out.status, out.answer) == ("answered", "The bathroom, the bedroom, the dining room, the hallway, the "
                                                    "kitchen and the living room are rooms.")
    assert solve(parser.parse("which room is the sofa in"), house).answer == "The sofa is in the living room."
    out = solve(parser.parse("who is there"), house)
    assert (out.status, out.answer) == ("answered", "I cannot tell.")


def test_that_none_is_in_the_state_asked_is_said(parser, house):
    from rdflib import Literal, Namespace, URIRef

    world = house.copy()
    world.graph.set((URIRef(W + "bedroom_door"), Namespace("https://w3id.org/tcar-asp/vocab#").state, Literal("closed")))
    assert solve(parser.parse("which door is open"), world).answer == "No door is open."
    assert solve(parser.parse("which doors are open"), world).answer == "No door is open."
    assert solve(parser.parse("what is open"), world).answer == "Nothing is open."


@pytest.mark.parametrize("text, answer", [
    ("is the kitchen a room", "Yes, the kitchen is a room."),
    ("is the mug a cup", "Yes, the mug is a cup."),
    ("is the red mug a mug", "Yes, the red mug is a mug."),
    ("is the sofa a device", "No, the sofa is not a device."),
    # the parser's Being_located, Location "alice", Theme "a person": no person is called so, and the category
    # reading takes the phrase said with "a" for its category (templates.lp lead_role/3), the other for the item
    ("is alice a person", "Yes, Alice is a person."),
    # Being_located again, Location "a mug": a place is not said with "a", so the reading is whether it is of a kind
    # (templates.lp kind_reading/3)
    ("is the book a mug", "No, the book is not a mug."),
])
def test_whether_a_thing_is_of_a_kind_is_answered(parser, house, text, answer):
    """"is the kitchen a room": the extractor's one argument over the item and the category is two (parser.py
    _verb_phrases), and "a cup" is a kind though the mug is called "cup" too (world.lp kind_said/3), not a
    question which cup is meant."""
    assert _answered(parser, house, text) == answer


def test_this_said_to_be_of_a_kind_names_the_individual(parser, house):
    """HuRIC's "this is a bedroom" tells the robot where it is: the category is the room, not the word."""
    out = solve(parser.parse("this is a kitchen"), house)
    assert out.tasks[0].entities["Category"] == W + "kitchen"


@pytest.mark.parametrize("text, person, room", [("take me to the kitchen", "user", "kitchen"),
                                                ("take alice to the bedroom", "alice", "bedroom")])
def test_a_person_taken_somewhere_is_gone_along_with(parser, house, text, person, room):
    """The parser's Bringing of Theme "me": the robot cannot carry a person ("You are a person; I can only pick
    up objects."), so it goes there with them (templates.lp escorted_reading/4)."""
    out = solve(parser.parse(text), house)
    assert out.status == "planned", out.explanation
    assert out.tasks[0].frame == "Cotheme" and out.tasks[0].entities["Cotheme"] == W + person
    assert ("follow", person) in acts(out) and acts(out)[-1] == ("move", room)
    assert not any(a[0] == "pick" for a in acts(out))
    assert sorted(a.role for a in out.tasks[0].arguments) == ["Cotheme", "Goal"]  # the person not also the Theme


@pytest.mark.parametrize("text, person, room", [("walk with me to the bedroom", "user", "bedroom"),
                                                ("move with me to the kitchen", "user", "kitchen")])
def test_a_companion_said_before_any_argument_is_gone_along_with(parser, house, text, person, room):
    """"walk with me to the bedroom" went to the bedroom alone: no argument starts before "with", so the companion
    was nobody's (world.lp arg_start/2 also at a task's own words)."""
    out = solve(parser.parse(text), house)
    assert out.tasks[0].frame == "Cotheme" and out.tasks[0].entities["Cotheme"] == W + person
    assert ("follow", person) in acts(out) and acts(out)[-1] == ("move", room)
    # ... and said after a later task's verb, it is that task's companion, not the earlier one's
    out = solve(parser.parse("go to the kitchen and come with me"), house)
    assert [t.frame for t in out.tasks] == ["Motion", "Cotheme"] and acts(out)[-1] == ("follow", "user")


@pytest.mark.parametrize("text, person, room", [("go with bob to the bedroom", "bob", "bedroom"),
                                                ("go with alice to the kitchen", "alice", "kitchen")])
def test_a_companion_starting_the_parsers_argument_is_gone_along_with(parser, house, text, person, room):
    """The parser's one Goal "with bob to the bedroom": the robot went to Bob and stopped there. The words after the
    person's phrase are the Goal (world.lp companion_led/3), and the arguments say so (report.lp starts_at/3)."""
    out = solve(parser.parse(text), house)
    assert out.tasks[0].frame == "Cotheme" and out.tasks[0].entities == {"Cotheme": W + person, "Goal": W + room}
    assert {a.role: a.text for a in out.tasks[0].arguments} == {"Cotheme": f"with {person}", "Goal": f"to the {room}"}
    assert ("follow", person) in acts(out) and acts(out)[-1] == ("move", room)


def test_the_robot_spoken_to_by_name_is_not_what_the_task_is_about(parser, house):
    """"bring me the mug, robot" had been "A robot cannot be grasped; I can only pick up objects.", and "is the door
    closed, robot" "I am in the hallway." (nlu/addressed.py, the catalogue's [addressee])."""
    out = solve(parser.parse("bring me the mug, robot"), house)
    assert out.status == "planned" and acts(out)[-1] == ("hand", "mug", "user")
    assert solve(parser.parse("is the door closed, robot"), house).answer == (
        "Yes, the bathroom door is closed. No, the bedroom door is not closed.")


@pytest.mark.parametrize("text", ["bring me", "bring me both of the mugs"])
def test_a_person_with_nowhere_to_go_or_with_a_thing_is_not_gone_along_with(parser, house, text):
    """No place said, or a thing among the words ("both of the mugs"): no following."""
    out = solve(parser.parse(text), house)
    assert all(t.frame != "Cotheme" for t in out.tasks) and ("follow", "user") not in acts(out)


def test_what_an_exclusion_the_parser_cut_off_excludes_is_not_done(parser, house):
    """"put all the mugs except the red mug in the sink", the exclusion read by the extractor as the Goal: the
    two other mugs go in the sink, nothing is put on the red mug."""
    out = solve(parser.parse("put all the mugs except the red mug in the sink"), house)
    assert out.status == "planned", out.question
    assert sorted(a for a in acts(out) if a[0] == "put") == [("put", "blue_mug", "sink"), ("put", "mug", "sink")]


def test_a_task_said_not_to_be_done_is_not_done(parser, house):
    """"do not open the fridge" must not open it: the task has no goal and no plan, and the robot says it
    will not; with another task, only that one is planned; nor is a thing not to be brought looked for."""
    out = solve(parser.parse("do not open the fridge"), house)
    assert (out.status, out.plan) == ("planned", []), out.explanation
    assert out.notes == ['As you asked, I will not do that ("open the fridge").']
    assert fl("current_state", "fridge", "closed") in out.final_state
    out = solve(parser.parse("go to the kitchen but do not open the fridge"), house)
    assert acts(out) == [("move", "kitchen")], out.explanation
    for text in ("don't bring me the umbrella", "never close the door"):  # no umbrella; which door is moot
        assert solve(parser.parse(text), house).status == "planned", text
    assert acts(solve(parser.parse("open the fridge"), house)) == [("move", "fridge"), ("open", "fridge")]
    # one note, though "the doors" is a task per door
    assert solve(parser.parse("do not open the doors"), house).notes == [
        'As you asked, I will not do that ("open the doors").']
    # nor said where what it will not take is (the notes of a task not done are not shown)
    assert solve(parser.parse("do not take the coke"), house).notes == [
        'As you asked, I will not do that ("take the coke").']
    assert solve(parser.parse("do not bring the mugs to the kitchen"), house).notes == [
        'As you asked, I will not do that ("bring the mugs to the kitchen").']


@pytest.mark.parametrize("text, answer, not_done", [
    # the task had been done whatever the world said, the condition answered besides (report.lp unmet/1)
    ("if the tv is on, turn on the radio", "No, the tv is not on.", "turn on the radio"),
    ("if bob is in the kitchen, bring him the mug", "No, Bob is at the dining table in the dining room.",
     "bring him the mug"),
    ("bring me the book if it is in the bedroom", "No, the book is on the coffee table in the living room.",
     "bring me the book"),
    # ... said with no comma, spaCy making "the book" the subject of "bring": the condition had been lost
    ("if alice has the book bring it to me", "No, the book is on the coffee table in the living room.",
     "bring it to me"),
])
def test_a_task_whose_condition_the_world_does_not_meet_is_not_done(parser, house, text, answer, not_done):
    out = solve(parser.parse(text), house)
    assert (out.status, out.plan, out.answer) == ("planned", [], answer), out.question
    assert out.notes == [f'So I will not do that ("{not_done}").']  # and not where its thing is


@pytest.mark.parametrize("text, last", [
    ("if the tv is off, turn on the radio", ("switch_on", "radio")),
    ("if alice is in the kitchen, bring her the mug", ("hand", "mug", "alice")),
    ("switch off the lamp if it is on", ("switch_off", "lamp")),
    ("if the fridge is closed, open it", ("open", "fridge")),
])
def test_a_task_whose_condition_is_met_is_done_and_the_condition_not_answered(parser, house, text, last):
    out = solve(parser.parse(text), house)
    assert (out.status, acts(out)[-1], out.answer) == ("planned", last, None), (out.question, out.explanation)


@pytest.mark.parametrize("text, answer", [
    ("check if the fridge is open", "No, the fridge is not open."),
    # spaCy hangs the clause on "go"; the last task said before it finds out (parser._finding_out)
    ("can you please go to the kitchen and check if the oven is off", "Yes, the oven is off."),
])
def test_what_a_task_finds_out_is_no_condition_of_it(parser, house, text, answer):
    out = solve(parser.parse(text), house)
    assert (out.status, acts(out)[-1][0], out.answer) == ("planned", "inspect", answer), out.question


@pytest.mark.parametrize("reported, direct", [
    ("tell me if the fridge is open", "is the fridge open"),
    ("tell me what you are holding", "what are you holding"),
    ("can you tell me whether alice has the book", "does alice have the book"),
    ("tell me who has the newspaper", "who has the newspaper"),
    ("let me know if the door is closed", "is the door closed"),
    # (the direct question analysed as said, no space after its last word: spaCy parses it otherwise)
    ("tell me if the fridge and the door are closed", "are the fridge and the door closed"),
])
def test_a_question_a_verb_reports_is_answered_as_said_directly(parser, house, reported, direct):
    """nlu/reported.py: these had asked "Is this task similar to bringing?" (or opening or closing)."""
    assert _answered(parser, house, reported) == _answered(parser, house, direct)


def _after(parser, house, first: str):
    """The house as the plan for ``first`` leaves it."""
    out = solve(parser.parse(first), house)
    assert out.status == "planned", (out.question, out.explanation)
    later = house.copy()
    later.apply_state(out.final_state)
    return later


@pytest.mark.parametrize("text, first, question", [
    # the answer had been of the world as the instruction found it: "The mug is on the kitchen table in the kitchen."
    ("take the mug and tell me where it is", "take the mug", "where is the mug"),
    ("bring me the mug and tell me where it is", "bring me the mug", "where is the mug"),
    ("take the mug, then tell me what you are holding", "take the mug", "what are you holding"),
    # the fridge opened for the coke is left open: "No, the fridge is not open." had been its state before
    ("bring me the coke and tell me if the fridge is open", "bring me the coke", "is the fridge open"),
    # ... and a place asked with "where" is no place said before it (world.lp where_queried/3): it had asked whether
    # the book is on the kitchen table, where the mug was
    ("take the mug and tell me where the book is", "take the mug", "where is the book"),
    # a task that finds out answers so too: it had said "No, the tv is off."
    ("switch on the tv and check if the tv is on", "switch on the tv", "is the tv on"),
    # ... the check with no argument of its own, its question the clause's task (nlu/found_out.py): it had asked
    # "What should I check?"
    ("switch on the tv and check if it is on", "switch on the tv", "is the tv on"),
    # ... and the thing a pronoun before the state's words, which the parser left out (world.lp state_subject/5)
    ("open the fridge and check if it is open", "open the fridge", "is the fridge open"),
    ("switch off the tv and check if it is off", "switch off the tv", "is the tv off"),
])
def test_a_question_after_a_task_is_asked_of_the_world_the_task_leaves(parser, house, text, first, question):
    """report.lp asked_later/1 and solver._staged: the answer is the one the question gets alone, asked once the
    earlier tasks are done; the plan is the earlier tasks' plan."""
    out = solve(parser.parse(text), house)
    alone = solve(parser.parse(question), _after(parser, house, first))
    assert alone.status == "answered" and out.status == "planned", (out.question, out.explanation)
    assert out.answer == alone.answer
    before = acts(solve(parser.parse(first), house))
    assert acts(out)[:len(before)] == before


def test_a_condition_after_a_task_is_asked_of_the_world_the_task_leaves(parser, house):
    """"open the fridge and if it is open take the coke" had answered "No, the fridge is not open." of the fridge
    before it was opened, and not taken the coke; "take the mug and if you have it, bring it to me" had not brought
    it. A condition met is not answered."""
    out = solve(parser.parse("open the fridge and if it is open take the coke"), house)
    assert acts(out) == [("move", "fridge"), ("open", "fridge"), ("pick", "coke", "fridge")], out.notes
    assert out.answer is None and fl("holds", "coke") in out.final_state
    out = solve(parser.parse("take the mug and if you have it, bring it to me"), house)
    assert acts(out)[-1] == ("hand", "mug", "user") and out.answer is None, out.notes
    out = solve(parser.parse("take the mug and if you have it put it on the dining table"), house)  # (no comma)
    assert acts(out)[-1] == ("put", "mug", "dining_table") and out.answer is None, out.notes
    # a condition said after the task it is of is asked before that task: the lamp is on, so it is switched off
    out = solve(parser.parse("switch off the lamp if it is on"), house)
    assert (acts(out)[-1], out.answer) == (("switch_off", "lamp"), None)


def test_a_statement_after_a_task_is_of_the_world_the_instruction_finds(parser, house):
    """nlu/stated.py: "bring me the book it is on the coffee table" says where the book is before the bringing; asked
    after it, it had been answered "No, the book is with you."."""
    out = solve(parser.parse("bring me the book it is on the coffee table"), house)
    assert out.status == "planned" and acts(out)[-1] == ("hand", "book", "user")
    assert out.answer == _answered(parser, house, "is the book on the coffee table")


def test_a_question_after_a_task_still_to_settle_is_not_answered_yet(parser, house):
    """"take all the mugs and tell me what you are holding" asks which mug first; it had answered "I am not holding
    anything." of the robot before it took any."""
    out = solve(parser.parse("take all the mugs and tell me what you are holding"), house)
    assert (out.status, out.answer) == ("needs_input", None)


def test_no_plan_does_what_the_person_said_not_to_do(parser, house):
    """What a task said not to be done brings about, no other task's plan brings about (planner.lp
    forbidden/2): "don't open the fridge, just bring me the milk" had opened the fridge for the milk while
    saying it would not; now it is infeasible, and says why. Only the whole of that task is kept off: the mug
    may be taken where it is, and a fridge left open is not "closing" it."""
    out = solve(parser.parse("don't open the fridge, just bring me the milk"), house)
    assert (out.status, out.plan) == ("infeasible", []), out.notes
    assert out.explanation == ('I cannot do the bringing without doing what you asked me not to '
                               '("open the fridge").')
    out = solve(parser.parse("take the mug but don't bring it to the kitchen"), house)
    assert acts(out) == [("move", "kitchen_table"), ("pick", "mug", "kitchen_table")], out.explanation
    out = solve(parser.parse("bring me the milk and don't close the fridge"), house)
    assert out.status == "planned" and ("close", "fridge") not in acts(out), out.explanation
    assert fl("current_state", "fridge", "open") in out.final_state


def test_a_verb_said_alone_before_and_shares_the_next_tasks_words(parser, house):
    """"open and close the fridge": "open" has no words of its own; its slot is what the next task's holds
    (world.lp raised/1). It had asked "What should I open?". A lead-in stays one: "go and bring me the mug" goes
    for the mug, not to the speaker first."""
    out = solve(parser.parse("open and close the fridge"), house)
    assert acts(out) == [("move", "fridge"), ("open", "fridge"), ("close", "fridge")], out.question
    out = solve(parser.parse("pick up and bring me the mug"), house)
    assert [a for a in acts(out) if a[0] != "move"] == [("pick", "mug", "kitchen_table"), ("hand", "mug", "user")]
    out = solve(parser.parse("go and bring me the mug"), house)
    assert acts(out)[0] == ("move", "kitchen_table"), out.plan


def test_a_door_said_after_a_things_name_is_that_things(parser, house):
    """"open the fridge door": the fridge (world.lp portal_of/4), where it opened the bathroom door, the doors
    being what "door" alone names; "the bathroom door" is still that door; a thing that does not open is told
    so by its own name."""
    out = solve(parser.parse("open the fridge door"), house)
    assert acts(out) == [("move", "fridge"), ("open", "fridge")], out.notes
    out = solve(parser.parse("close the bedroom door"), house)
    assert acts(out) == [("move", "bedroom_door"), ("close", "bedroom_door")]
    out = solve(parser.parse("open the oven door"), house)
    assert (out.status, out.explanation) == ("infeasible", "An oven cannot be opened or closed.")


def test_a_thing_said_off_a_place_is_taken_from_it(parser, house):
    """"take the remote off the sofa": the remote, which spaCy tags an adjective (features.semantic_head)."""
    out = solve(parser.parse("take the remote off the sofa"), house)
    assert acts(out) == [("move", "sofa"), ("pick", "remote", "sofa")], out.explanation


def test_every_one_of_a_class_named_is_each_individual_of_it(parser, house):
    """A class word said with "all"/"every" (language.lp class_word/2) is every individual of that class,
    though no word names them and relevance loads none of them at first (report.lp expand/1 of a class)."""
    out = solve(parser.parse("switch on all the devices in the living room"), house)
    assert sorted(t.entities["Device"] for t in out.tasks) == [W + "radio", W + "tv"], out.explanation
    assert sorted(a for a in acts(out) if a[0] == "switch_on") == [("switch_on", "radio"), ("switch_on", "tv")]
    out = solve(parser.parse("find all the people"), house)
    assert [t.entities["Sought_entity"] for t in out.tasks] == [W + "alice", W + "bob"]  # not the speaker
    assert len(solve(parser.parse("go to every room"), house).tasks) == 6
    # "everything" is every object, of those the other words place
    out = solve(parser.parse("bring me everything from the kitchen table"), house)
    assert sorted(t.entities["Theme"] for t in out.tasks) == [W + "bottle", W + "mug"]


@pytest.mark.parametrize("text, candidates", [
    # each taken in turn, the one before put down somewhere (the blue mug in the hallway) to take the next
    ("take the mugs", ["blue_mug", "mug", "red_mug"]),
    ("take everything from the kitchen table", ["bottle", "mug"]),
    # ... and "There are three mugs; I chose ..." of two
    ("take two of the mugs", ["blue_mug", "mug", "red_mug"]),
])
def test_more_things_to_hold_than_the_robot_can_ask_which_one(parser, house, text, candidates):
    """The robot has one hand (domain.lp holds/1): of several things a task ends holding (templates.lp held_goal/2),
    it asks which one (report.lp one_to_hold/3)."""
    out = solve(parser.parse(text), house)
    assert out.status == "needs_input" and out.question.text.startswith("Which one do you mean: ")
    assert [c.split("#")[-1] for c in out.question.candidates] == candidates
    assert out.notes == ["I can hold one thing at a time."]
    # ... not where a later task takes each up, nor of a count of one
    out = solve(parser.parse("take all the mugs and put them in the sink"), house)
    assert out.status == "planned" and [a[0] for a in acts(out)].count("pick") == 3
    assert solve(parser.parse("take one of the mugs"), house).status == "planned"


@pytest.mark.parametrize("text, explanation", [
    # "pick(apple) put(apple, counter) pick(bread)": the first taken and put down again (report.lp held_pair/3)
    ("take the apple and the bread", "I can hold one thing at a time, so I cannot take both the apple and the bread."),
    ("take the mug and grab the book", "I can hold one thing at a time, so I cannot take both the mug and the book."),
    # ... nor one taken right before another is carried: it took the mug and put it back to bring the book
    # (report.lp carried_value/2)
    ("take the mug and bring me the book", "I can hold one thing at a time, so I cannot take both the mug and the book."),
])
def test_two_things_to_take_one_after_the_other_are_more_than_one_hand_holds(parser, house, text, explanation):
    out = solve(parser.parse(text), house)
    assert (out.status, out.explanation) == ("infeasible", explanation)
    # ... not where something is done with the first in between, nor of things brought, nor of the thing taken
    assert solve(parser.parse("take the mug and put it in the sink"), house).status == "planned"
    assert solve(parser.parse("take the mug and bring it to me"), house).status == "planned"
    assert solve(parser.parse("bring me the apple and the bread"), house).status == "planned"


def test_a_place_said_after_every_one_narrows_it(parser, house):
    """"turn everything off in the kitchen": the parser's Agent "in the kitchen" narrows "everything" as the same
    words inside the slot do (world.lp stray_place/4); it had switched off the bedroom lamp and named every device
    of the house."""
    out = solve(parser.parse("turn everything off in the kitchen"), house)
    assert (out.status, acts(out)) == ("planned", []), out.notes
    assert out.notes == ["Nothing to do for the coffee machine and the oven: that is already the case."]


def test_what_words_for_every_one_leave_out_is_not_meant(parser, house):
    """"except"/"but" (language.lp exclusion_word/1) after words for every one of a kind: the individuals
    named after it are left out, by their longest names ("the bathroom door" is not also the bedroom door,
    called "door" too); a list there is all left out, not a task of its own."""
    out = solve(parser.parse("close all the doors except the bathroom door"), house)
    assert [t.entities["Container_portal"] for t in out.tasks] == [W + "bedroom_door"]
    assert acts(out) == [("move", "bedroom_door"), ("close", "bedroom_door")]
    out = solve(parser.parse("switch on all the devices except the tv and the radio"), house)
    devices = [t.entities["Device"] for t in out.tasks]
    assert W + "tv" not in devices and W + "radio" not in devices and W + "oven" in devices, devices
    out = solve(parser.parse("put all the mugs in the dishwasher"), house)  # no dishwasher: said once
    assert (out.status, out.explanation) == ("infeasible", "There is no dishwasher in this world.")


def test_what_any_words_leave_out_is_not_meant(parser, house):
    """An exclusion word ("except", "but", "not": language.lp exclusion_word/1) in any slot, not only after
    words for every one: the names said after it are no match and name no candidate. "a mug except the red
    one" had brought the red mug (the longest name in the words), "take the mug and not the book" had taken
    the book too, as a task of its own."""
    def themes(text):
        out = solve(parser.parse(text), house)
        assert out.status == "planned", (text, out.question, out.explanation)
        return [t.entities["Theme"].split("#")[1] for t in out.tasks]
    assert themes("bring me a mug except the red one") == ["mug"]
    assert themes("bring me the book, not the remote") == ["book"]
    assert themes("take the mug and not the book") == ["mug"]
    assert themes("bring me one of the mugs except the red one") == ["blue_mug"]
    # a counted slot whose head names nothing ("two of"), its words cut by a goal the world finds
    assert sorted(themes("take two of the mugs but not the blue one to the kitchen")) == ["mug", "red_mug"]
    assert themes("bring me one of the mugs except the blue one") in (["mug"], ["red_mug"])
    # the other words narrow what is left, as they narrow every one: not everything of the house
    assert themes("bring me everything except the mug from the kitchen table") == ["bottle"]
    # nor is a word said after it evidence for a name it starts ("red" of the red mug)
    assert themes("bring me the mug that is not red") == ["mug"]


def test_a_plural_pronoun_takes_every_one_up_again_one_by_one(parser, house):
    """"them" after "all the mugs" is each mug too, and the robot, with one hand, takes one and puts it in
    the sink before it takes the next (solver.one_task_each's ``together``)."""
    out = solve(parser.parse("take all the mugs and put them in the sink"), house)
    assert [(t.frame, t.entities["Theme"].split("#")[1]) for t in out.tasks] == [
        ("Taking", "blue_mug"), ("Placing", "blue_mug"), ("Taking", "mug"), ("Placing", "mug"),
        ("Taking", "red_mug"), ("Placing", "red_mug")]
    assert [a for a in acts(out) if a[0] in ("pick", "put")] == [
        ("pick", "blue_mug", "coffee_table"), ("put", "blue_mug", "sink"), ("pick", "mug", "kitchen_table"),
        ("put", "mug", "sink"), ("pick", "red_mug", "dining_table"), ("put", "red_mug", "sink")]
    # "all of them" refers as "them" does, and alone is a question, not "There is no all in this world."
    out = solve(parser.parse("take all the mugs and put all of them in the sink"), house)
    assert [t.frame for t in out.tasks].count("Placing") == 3
    out = solve(parser.parse("open all of them"), house)
    assert (out.status, out.question.kind) == ("needs_input", "missing"), out.explanation
    # "it" is one thing: the last mug, as before
    out = solve(parser.parse("take all the mugs and put it in the sink"), house)
    assert [t.frame for t in out.tasks].count("Placing") == 1


def test_a_head_said_in_the_plural_means_every_one_the_words_fit(parser, house):
    """"the mugs" is the three mugs, "the doors" both doors; not where the words as said name one individual the words as said name one individual ("the glasses" are the glasses, not also the glass)."""
    assert len(solve(parser.parse("bring me the mugs"), house).tasks) == 3
    assert [t.entities["Container_portal"] for t in solve(parser.parse("close the doors"), house).tasks] == [
        W + "bathroom_door", W + "bedroom_door"]
    out = solve(parser.parse("put the glasses on the desk"), house)
    assert [t.entities["Theme"] for t in out.tasks] == [W + "glasses"]


def test_a_thing_put_by_a_device_standing_on_nothing_goes_in_its_room(parser, house):
    """"put the book next to the tv" said "I cannot put things on the tv." (templates.lp near_ok/3, language.lp
    nearness_marker/1); "on the tv" still does."""
    out = solve(parser.parse("put the book next to the tv"), house)
    assert out.status == "planned", out.explanation
    assert acts(out)[-1] == ("put", "book", "living_room")
    assert out.notes == ["I will put the book down in the living room, where the tv is."]
    assert solve(parser.parse("put the book on the tv"), house).explanation == "I cannot put things on the tv."


@pytest.mark.parametrize("text, put, note", [
    ("put the apple on the plate", ("put", "apple", "kitchen_cabinet"),
     "I will put the apple in the kitchen cabinet, where the plate is."),
    ("put the book on the remote", ("put", "book", "sofa"), "I will put the book on the sofa, where the remote is."),
])
def test_a_thing_put_on_another_thing_goes_where_that_one_is_and_the_robot_says_so(parser, house, text, put, note):
    """Put where the other thing is (templates.lp), which was done unsaid (report.lp put_with note)."""
    out = solve(parser.parse(text), house)
    assert (out.status, acts(out)[-1], out.notes) == ("planned", put, [note]), out.explanation


def test_several_tasks_whose_goals_all_hold_say_so(parser, house):
    """"bring the plate to the kitchen and put it in the cabinet", the plate in the kitchen cabinet: an empty plan
    and no word at all, each task's goal changed by the other (report.lp all_held/0)."""
    out = solve(parser.parse("bring the plate to the kitchen and put it in the cabinet"), house)
    assert (out.status, out.plan, out.notes) == ("planned", [], ["That is already the case."])
    out = solve(parser.parse("close the fridge and close the bathroom door"), house)
    assert out.notes == ["Nothing to do for the fridge and the bathroom door: that is already the case."]


def test_a_noun_compound_the_parser_cut_in_two_is_one_name(parser, house):
    """"close the bathroom door": spaCy hangs "door" apart, the extractor makes "the bathroom" the
    Containing_object and "door" the Container_portal; together they name the bathroom door, which is
    closed already (world.lp compound_cut/3), not a bathroom that cannot be closed."""
    out = solve(parser.parse("close the bathroom door"), house)
    assert [t.entities for t in out.tasks] == [{"Containing_object": W + "bathroom_door"}], out.explanation
    assert (out.status, out.plan, out.notes) == ("planned", [], ["That is already the case."])
    out = solve(parser.parse("open the bathroom door"), house)
    assert acts(out) == [("move", "bathroom_door"), ("open", "bathroom_door")]
    # words naming no one thing together stay the parser's: "tomorrow" is no part of the book
    out = solve(parser.parse("bring me the book tomorrow"), house)
    assert out.tasks[0].argument("Theme").text == "the book"


def test_a_relative_clause_says_which_thing_and_asks_nothing(parser, house):
    """HuRIC's Being_located of "the mug [that is on the table]" describes the thing; answered, it said
    "Yes, the blue mug is on the coffee table in the living room." after the plan (report.lp
    relative_clause/1); a clause the world contradicts is corrected as a wrong place is."""
    out = solve(parser.parse("bring me the cup that is on the coffee table"), house)
    assert (out.status, out.answer) == ("planned", None)
    assert out.tasks[0].entities["Theme"] == W + "blue_mug"
    out = solve(parser.parse("bring me the mug that is on the sofa"), house)
    assert out.answer is None
    assert out.notes == ["The mug is on the kitchen table, not on the sofa; I'll take it from there."]
    # a finding takes nothing: where the thing is, only
    out = solve(parser.parse("look for the keys which are on the sofa"), house)
    assert out.answer is None and out.notes == ["The keys are on the nightstand, not on the sofa."]
    out = solve(parser.parse("find the keys on the sofa"), house)
    assert out.notes == ["The keys are on the nightstand, not on the sofa."]
    # a clause the parser left out of the theme still says which thing (world.lp clause_modifier/5: it was the mug,
    # "not on the coffee table"); its Location ran over where the mug goes, which goes there (world.lp clause_goal/4)
    out = solve(parser.parse("put the mug which is on the coffee table in the sink"), house)
    assert out.tasks[0].entities["Theme"] == W + "blue_mug" and out.notes == []
    assert out.status == "planned" and out.tasks[0].entities["Goal"] == W + "sink"
    # a question is still answered
    out = solve(parser.parse("is the book on the sofa"), house)
    assert out.answer == "No, the book is on the coffee table in the living room."


def test_a_place_said_in_the_words_the_world_contradicts_is_corrected(parser, house):
    """"switch off the light in the kitchen": the only light is in the bedroom; the robot switched it off
    and said nothing of the kitchen (report.lp wrong_said/5). Now the speaker is told, as of a clause."""
    out = solve(parser.parse("switch off the light in the kitchen"), house)
    assert acts(out) == [("move", "lamp"), ("switch_off", "lamp")]
    assert out.notes == ["The lamp is in the bedroom, not in the kitchen."]
    out = solve(parser.parse("go to the sofa in the kitchen"), house)
    assert (acts(out), out.notes) == ([("move", "sofa")], ["The sofa is in the living room, not in the kitchen."])
    # what a task takes is taken from where it is; of a person, where they are
    out = solve(parser.parse("take the remote in the kitchen and bring it to me"), house)
    assert out.notes == ["The remote is on the sofa, not in the kitchen; I'll take it from there."]
    out = solve(parser.parse("find alice in the bedroom"), house)
    assert out.notes == ["Alice is in the kitchen, not in the bedroom."]
    # a place the words say rightly, or one naming several, is no correction
    for text in ("turn on the computer in the bedroom", "go to the table in the kitchen",
                 "put the mug on the table in the living room"):
        assert not any("not" in n for n in solve(parser.parse(text), house).notes), text


def test_is_a_person_somewhere_is_answered_whatever_spacy_tags_the_name(parser, house):
    """spaCy tags "bob" an adjective, so the parser reads "is bob in the dining room" as a category question with
    no item, which the robot's place filled: "No, the hallway is not a bob." (world.lp named_elsewhere/4)."""
    for text in ("is bob in the dining room", "is Bob in the kitchen?"):
        out = solve(parser.parse(text), house)
        assert out.status == "answered", out.question
        assert out.answer.endswith("Bob is at the dining table in the dining room."), out.answer
    assert solve(parser.parse("is bob in the dining room"), house).answer.startswith("Yes")
    assert solve(parser.parse("is bob in the kitchen"), house).answer.startswith("No")
    # a name the world lacks is said to be missing, not taken for a far-fetched motion to verify (far_fetched/2)
    out = solve(parser.parse("is john in the kitchen"), house)
    assert (out.status, out.explanation) == ("infeasible", "There is no john in this world.")
    # ... nor left out by a reading with no place for those words ("to the garage": a taking picked the mug up)
    out = solve(parser.parse("take the mug to the garage"), house)
    assert (out.status, out.explanation) == ("infeasible", "There is no garage in this world.")
    # ... or a reading the parser rates close, which gave the book to the speaker; and the place said after the head
    # is where the man would be, not the man (world.lp placing_gram/4: "The kitchen is not a person.")
    out = solve(parser.parse("give the book to the man in the kitchen"), house)
    assert (out.status, out.explanation) == ("infeasible", "There is no man in this world.")


def test_a_giving_theme_that_runs_over_to_whom_is_cut_there(parser, house):
    """The parser gives "give the book to the person in the kitchen" a Theme "the book to the person" and a Reason
    "in the kitchen"; the robot handed the book to the speaker ("I take it the book is for you.").  Now "to ..."
    starts the Recipient, the Reason's words with it (templates.lp recut/3 of Giving, world.lp cut_ok/3)."""
    out = solve(parser.parse("give the book to the person in the kitchen"), house)
    assert out.status == "planned", out.explanation
    assert acts(out)[-1] == ("hand", "book", "alice")
    assert out.tasks[0].entities["Recipient"] == W + "alice"


def test_which_room_something_is_in_is_where_it_is(parser, house):
    """"which room is the sofa in", the parser's Being_in_category with the Item "which room", asked which room was
    meant (templates.lp which_reading/3, world.lp which_asked/3)."""
    out = solve(parser.parse("which room is the sofa in"), house)
    assert (out.status, out.answer) == ("answered", "The sofa is in the living room."), out.question
    assert solve(parser.parse("which room is the book in"), house).answer.endswith("in the living room.")


@pytest.mark.parametrize("text, answer", [
    # the parser's Being_located with Theme "what room", Place "the tv" and Location "in": "What kind of thing do
    # you mean?" (stranded.py cuts "in"; templates.lp Place a theme's role)
    ("what room is the tv in", "The tv is in the living room."),
    # ... Theme "which room", Place "i", Location "in": "There is no in in this world."
    ("which room am i in", "You are at the sofa in the living room."),
    # ... Theme "which room", Location "the tv": "There is nothing at the tv." (templates.lp lead_swap/2)
    ("in which room is the tv", "The tv is in the living room."),
    # ... Location "in what room": "Yes, the milk is in the fridge in the kitchen." (world.lp which_said/2)
    ("in what room is the milk", "The milk is in the fridge in the kitchen."),
    # ... Theme "the mug on": where the mug is
    ("what is the mug on", "The mug is on the kitchen table in the kitchen."),
    # ... Location "in which", Theme "room", Place "the mugs": "Which room do you mean: ..." (world.lp which_rest/2),
    # and each mug's copy had taken the mug before as where it is ("No, the mug is ...": which_slot_said/3)
    ("in which room are the mugs", "The blue mug is on the coffee table in the living room. The mug is on the kitchen "
                                   "table in the kitchen. The red mug is on the dining table in the dining room."),
])
def test_a_question_of_which_room_with_its_preposition_left_at_the_end_is_where(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, explanation", [
    # the parser's Item "the milk cold": where the milk is had been the answer
    ("is the milk cold", "I do not know whether the milk is cold."),
    # ... its Category "the door locked": "No, the hallway is not a bathroom door. No, ..."
    ("is the door locked", "I do not know whether the door is locked."),
    ("are the mugs clean", "I do not know whether the mugs are clean."),
])
def test_a_quality_the_world_keeps_no_word_for_is_one_the_robot_does_not_know(parser, house, text, explanation):
    out = solve(parser.parse(text), house)
    assert (out.status, out.explanation, out.answer) == ("infeasible", explanation, None)


@pytest.mark.parametrize("text, answer", [
    # spaCy's "red" a noun, the parser's Item "the mug red": "What kind of thing do you mean?"
    ("is the mug red", "No, the blue mug is blue. I do not know whether the mug is red. Yes, the red mug is red."),
    # the parser's Theme "the mugs" and Location "red": where each mug is
    ("are the mugs red", "No, the blue mug is blue. I do not know whether the mug is red. Yes, the red mug is red."),
    ("is the red mug red", "Yes, the red mug is red."),
    # the parser's Category "red" alone: "No, the hallway is not a red." (world.lp which_found/4)
    ("which mug is red", "The red mug is red."),
    # ... "Which cup do you mean: ...?" with the answer
    ("which cup is red", "The red mug is red."),
    ("which mug is green", "No mug is green."),
    # the parser's Item "what": "I cannot tell."
    ("what is blue", "The blue mug is blue."),
    ("what is green", "Nothing is green."),
    # "I do not know the colour of the red mug."
    ("what colour is the red mug", "The red mug is red."),
])
def test_a_quality_a_name_says_is_answered_from_the_names(parser, house, text, answer):
    """The world keeps colours in names only ("red mug"): language.lp quality_word/2, world.lp quality_said/4, report.lp
    quality_asked/3."""
    assert _answered(parser, house, text) == answer


def test_a_quality_no_name_says_is_not_known(parser, house, tmp_path):
    """"is the book red" said "No, the book is not a red." (its Category "red" a kind); a thing named with a colour
    has none of the others, whatever the world calls it."""
    out = solve(parser.parse("is the book red"), house)
    assert (out.status, out.explanation) == ("infeasible", "I do not know whether the book is red.")
    text = (config.kb_dir() / "worlds" / "house.ttl").read_text(encoding="utf-8")
    recoloured = tmp_path / "house.ttl"
    recoloured.write_text(text.replace('rdfs:label "book"', 'rdfs:label "green book" ; skos:altLabel "book"', 1),
                          encoding="utf-8")
    out = solve(parser.parse("is the book red"), load_world(recoloured))
    assert (out.status, out.answer) == ("answered", "No, the green book is green.")


def test_words_of_the_goal_led_by_to_stay_the_goals(parser, house):
    """"bring the newspaper to alice in the kitchen": spaCy makes no phrase of "to alice", and the world's cut gave
    the theme "the newspaper to alice" and the goal "in the kitchen": the robot carried it to the kitchen and kept
    it (world.lp goal_led/3)."""
    out = solve(parser.parse("bring the newspaper to alice in the kitchen"), house)
    assert out.status == "planned", out.question
    assert acts(out)[-1] == ("hand", "newspaper", "alice")


def test_a_state_to_check_said_after_the_ground_is_reported(parser, house):
    """"check whether the fridge is closed", the parser's Ground "the fridge" alone: inspected and nothing said
    (report.lp state_asked/3 of Inspecting)."""
    out = solve(parser.parse("check whether the fridge is closed"), house)
    assert (acts(out)[-1], out.answer) == (("inspect", "fridge"), "Yes, the fridge is closed.")
    assert solve(parser.parse("check the fridge"), house).answer is None


@pytest.mark.parametrize("text, answer", [
    # "There is no everybody in this world." (language.lp universal_word/1 and class_word/2 of everybody)
    ("where is everybody", "Alice is in the kitchen. Bob is at the dining table in the dining room."),
    # "There are two people. ..." and "There is no house in this world." (language.lp everywhere_word/1)
    ("how many people are in the house",
     "There are two people. Alice is in the kitchen. Bob is at the dining table in the dining room."),
])
def test_everybody_is_every_person_and_the_house_is_anywhere(parser, house, text, answer):
    out = solve(parser.parse(text), house)
    assert (out.status, out.answer, out.explanation) == ("answered", answer, None)


def test_two_things_each_asked_with_its_state_are_two_questions(parser, house):
    """"is the fridge open and the tv off": the parser's one Category "the fridge open and the tv off", asked of the
    tv alone ("No, the tv is not open. Yes, the tv is off."); coordination.py splits it."""
    out = solve(parser.parse("is the fridge open and the tv off"), house)
    assert out.answer == "No, the fridge is not open. Yes, the tv is off."
    # ... the extractor's Theme "the radio" alone: where the radio is, the tv not asked about
    # (coordination._copular_pair)
    out = solve(parser.parse("is the radio on and the tv off"), house)
    assert out.answer == "No, the radio is not on. Yes, the tv is off."
    # ... the conjunction on the copula ("No, the tv is not on. Yes, the tv is off.")
    out = solve(parser.parse("is the tv on and the lamp off"), house)
    assert out.answer == "No, the tv is not on. No, the lamp is not off."
    # ... one state said after both ("Is this task similar to opening or closing?": asked_state.py, world.lp
    # list_state/2), or as the last word of the second
    out = solve(parser.parse("are the fridge and the door closed"), house)
    assert out.answer == "Yes, the fridge and the bathroom door are closed. No, the bedroom door is not closed."
    out = solve(parser.parse("is the tv and the radio off"), house)
    assert out.answer == "Yes, the tv is off. Yes, the radio is off."
    # ... and the last said without one takes the one before's ("The tv is in the living room.")
    out = solve(parser.parse("is the radio on and the tv"), house)
    assert out.answer == "No, the radio is not on. No, the tv is not on."


@pytest.mark.parametrize("text, answer", [
    # said as a statement, each part checked against the world: "No, the tv is not on." alone (coordination.py
    # _copular_statement)
    ("the tv is on and the radio off", "No, the tv is not on. Yes, the radio is off."),
    # ... the second copula, conjoined (spaCy's AUX), no task's (parser.py _conjoined_units)
    ("the tv is on and the radio is off", "No, the tv is not on. Yes, the radio is off."),
    # ... "Yes, the mug is ... No, the mug is ...": the book took the mug's place (coordination.py _gapped)
    ("the mug is in the kitchen and the book on the table",
     "Yes, the mug is on the kitchen table in the kitchen. Yes, the book is on the coffee table in the living room."),
])
def test_two_things_said_each_in_its_state_or_place_are_each_checked(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, explanation", [
    # spaCy's head "hot": "There is no hot in this world." (facts.py: the noun before a quality said last)
    ("is the dishwasher hot", "There is no dishwasher in this world."),
    # "I cannot put things on the oven." (report.lp inside_goal/3, language.lp inside_marker/1)
    ("put the book in the oven", "I cannot put things in the oven."),
    ("put the book on the oven", "I cannot put things on the oven."),
])
def test_what_is_wrong_is_said_of_the_thing_as_said(parser, house, text, explanation):
    out = solve(parser.parse(text), house)
    assert (out.status, out.explanation) == ("infeasible", explanation)


@pytest.mark.parametrize("text, answer", [
    # "Yes, Alice is in the kitchen.": the place asked about had narrowed everybody to those there (world.lp
    # asked_of_every/3)
    ("is everybody in the kitchen", "Yes, Alice is in the kitchen. No, Bob is at the dining table in the dining room."),
    ("are all the mugs on the coffee table",
     "Yes, the blue mug is on the coffee table in the living room. No, the mug is on the kitchen table in the kitchen. "
     "No, the red mug is on the dining table in the dining room."),
    # ... but how many there are is still counted there, and whether there are any asked of those there
    ("how many mugs are in the kitchen", "There is one mug. The mug is on the kitchen table in the kitchen."),
    ("are there any mugs in the kitchen", "Yes, the mug is on the kitchen table in the kitchen."),
    # the parser's Theme "the doors" and Location "all", "closed" in no argument: "The bathroom door is in the
    # bathroom. ..." (report.lp state_after/4)
    ("are all the doors open", "No, the bathroom door is not open. Yes, the bedroom door is open."),
])
def test_whether_every_one_is_somewhere_or_in_a_state_is_asked_of_each(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, answer", [
    # every room's contents, the robot among them as "Me" (world.lp deictic/3: the speaker's room)
    ("what is in this room", "The bookshelf, the coffee table, the radio, the sofa and the tv are in the living room."),
    ("what is on this table", "The blue mug and the book are on the coffee table."),
    # ... and the robot is no content of its room ("Me and the shoe rack are in the hallway.")
    ("what is in the hallway", "The shoe rack is in the hallway."),
])
def test_this_is_where_the_speaker_is(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, answer", [
    # "There is nothing at the tv." (report.lp near_asked/2: near is its room, as for a thing put by it)
    ("what is next to the tv", "The bookshelf, the coffee table, the radio and the sofa are in the living room, "
                               "where the tv is."),
    ("what is near the sofa", "The remote is on the sofa."),  # ... but what it holds where it holds something
    # ... not what a container holds, which is in it ("The coke, the juice, the milk and the yogurt are in the
    # fridge.")
    ("what is next to the fridge", "The coffee machine, the counter, the kitchen cabinet, the kitchen table, the "
                                   "kitchen window and the oven are in the kitchen, where the fridge is."),
    ("what is in the fridge", "The coke, the juice, the milk and the yogurt are in the fridge."),
])
def test_what_is_next_to_a_place_that_holds_nothing_is_what_else_is_in_its_room(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, answer", [
    # "Yes, the coke is in the fridge in the kitchen. Yes, the juice ..." (report.lp which_theme/1)
    ("what drinks are in the fridge", "The coke, the juice and the milk are in the fridge in the kitchen."),
    # ... the parser's Theme "mug", "which" before it: "Yes, the blue mug is ..."
    ("which mug is on the coffee table", "The blue mug is on the coffee table in the living room."),
    # ... "No food is on." had read "on" as a state (world.lp place_led/2)
    ("what food is on the counter", "The apple and the bread are on the counter in the kitchen."),
    # ... none of them there, once: "No, the blue mug is ... No, the mug is ..."; the parser's Place "which"
    ("which mugs are in the bathroom", "No mug is in the bathroom."),
    ("which food is in the bathroom", "No food is in the bathroom."),
    ("which doors are open", "The bedroom door is open."),
    # ... spaCy's head "which" of "which people" ("What are you looking for?": facts.py _noun_after)
    ("which people are in the kitchen", "Alice is in the kitchen."),
    # ... and the speaker there, who is not asked about
    ("what people are in the living room", "Nobody but you is in the living room."),
])
def test_which_of_them_are_at_a_place_is_those_there(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, answer", [
    # "Yes, the fridge is closed. No, the fridge is not open." (report.lp state_which/1 of a choice_word/1)
    ("is the fridge open or closed", "The fridge is closed."),
    ("is the tv on or off", "The tv is off."),
    ("is the door open or closed", "The bathroom door is closed. The bedroom door is open."),
    # the choice as the parser's Location "on or off" had said "Yes, the radio is off."
    ("is the radio on or off", "The radio is off."),
    ("is the lamp on or off", "The lamp is on."),
])
def test_a_choice_of_states_is_answered_with_the_one_that_holds(parser, house, text, answer):
    assert solve(parser.parse(text), house).answer == answer


@pytest.mark.parametrize("text", ["is the door open", "is the fridge empty", "is the milk in the fridge"])
def test_a_state_the_world_keeps_is_answered_as_before(parser, house, text):
    assert solve(parser.parse(text), house).status == "answered"


def test_which_of_a_kind_there_are_is_no_place_to_trade_with(parser, house):
    """"which rooms are there" (the parser's Theme "which rooms", Location "there") asks for the rooms, not where
    "there" is: lead_swap/2 takes only a phrase that names something."""
    assert solve(parser.parse("which rooms are there"), house).answer.endswith("are rooms.")


def test_out_of_a_place_is_where_from_and_a_length_names_no_place(parser, house, tmp_path):
    """"go out of the bathroom" went into the bathroom (templates.lp lead_role/3 "out of": the Source; the robot is
    in the hallway already), and "go forward two meters" said "There are no meters in this world." (language.lp
    measure_word/1)."""
    out = solve(parser.parse("go out of the bathroom"), house)
    assert (out.status, acts(out)) == ("planned", []), out.explanation
    assert out.tasks[0].argument("Source") is not None
    # ... and from a place in that room, out of the room, not only away from the room's own place (templates.lp
    # goal_not/3 of a Source room: by none of its places)
    text = (config.kb_dir() / "worlds" / "house.ttl").read_text()
    at_sink = text.replace("tcar:inRoom w:hallway ; tcar:at w:hallway .", "tcar:inRoom w:bathroom ; tcar:at w:sink .", 1)
    assert at_sink != text
    world = tmp_path / "at-sink.ttl"
    world.write_text(at_sink)
    assert acts(solve(parser.parse("go out of the bathroom"), load_world(world))) == [("move", "hallway")]
    assert acts(solve(parser.parse("go forward two meters"), house)) == [("go", "forward")]


def test_a_room_left_is_gone_out_of_and_a_thing_left_is_let_go(parser, house):
    """"leave the kitchen", the parser's Releasing of the Theme "the kitchen", said "A kitchen cannot be grasped"
    (templates.lp left_reading/4, world.lp left_room/3: a Motion out of the room)."""
    out = solve(parser.parse("go to the kitchen and then leave the kitchen"), house)
    assert out.status == "planned", out.explanation
    assert [t.frame for t in out.tasks] == ["Motion", "Motion"]
    assert out.tasks[1].argument("Source") is not None and out.tasks[1].argument("Theme") is None
    steps = acts(out)
    assert steps[0] == ("move", "kitchen") and len(steps) == 2 and steps[1][1] not in ("kitchen", "kitchen_table",
                                                                                         "counter", "fridge")
    # the robot is in the hallway: out of the kitchen already
    assert (solve(parser.parse("leave the kitchen"), house).notes) == ["That is already the case."]
    assert [t.frame for t in solve(parser.parse("leave the mug in the kitchen"), house).tasks] == ["Releasing"]


def test_get_out_of_a_room_is_to_go_out_of_it(parser, house):
    """"get out of the kitchen", the parser's Taking with only the Source, asked "What should I take out of the
    kitchen?" (templates.lp themeless_reading/3, world.lp themeless/3)."""
    out = solve(parser.parse("go to the kitchen and get out of the kitchen"), house)
    assert out.status == "planned", out.question
    assert [t.frame for t in out.tasks] == ["Motion", "Motion"]
    assert acts(out)[0] == ("move", "kitchen") and len(acts(out)) == 2
    out = solve(parser.parse("get the milk"), house)
    assert [t.frame for t in out.tasks] == ["Taking"] and ("pick", "milk", "fridge") in acts(out)


def test_a_thing_put_back_goes_where_it_was(parser, house):
    """"put the milk back" said "There is no back in this world." (language.lp return_word/1, world.lp
    returned/3): back is where the thing was when the instruction was given, else it is asked."""
    out = solve(parser.parse("take the mug and put it back"), house)
    assert (out.status, acts(out)) == ("planned", [("move", "kitchen_table"), ("pick", "mug", "kitchen_table"),
                                                   ("put", "mug", "kitchen_table")]), out.question
    assert solve(parser.parse("put the milk back"), house).notes == ["That is already the case."]
    # ... "bring the book back" is still to the speaker, "go back" still a turn
    assert acts(solve(parser.parse("bring the book back"), house))[-1] == ("hand", "book", "user")
    assert acts(solve(parser.parse("go back"), house)) == [("go", "around")]


def test_a_thing_put_where_another_is_goes_there(parser, house):
    """"put the book where the mug is" (the copula a task of its own: no Goal) asked "Where should I put the book?"
    (world.lp where_is/5), and "put the book where it was" too (returned/3): the place the clause says."""
    out = solve(parser.parse("put the book where the mug is"), house)
    assert acts(out)[-1] == ("put", "book", "kitchen_table"), out.question
    assert out.notes == ["I will put the book on the kitchen table, where the mug is."]
    assert solve(parser.parse("put the book where it was"), house).notes == [
        "Nothing to do for the book: that is already the case."]


def test_a_property_the_world_has_no_word_for_is_not_a_missing_thing(parser, house):
    """"what color is the mug" said "There is no color in this world." (report.lp property_asked/4)."""
    out = solve(parser.parse("what color is the mug"), house)
    assert (out.status, out.explanation) == ("infeasible", "I do not know the color of the mug.")
    assert solve(parser.parse("what is in the garage"), house).explanation == "There is no garage in this world."


@pytest.mark.parametrize("text, answer", [
    ("is there anything in the fridge", "The coke, the juice, the milk and the yogurt are in the fridge."),
    ("is there anything on the nightstand", "The glasses, the keys and the phone are on the nightstand."),
    ("is there someone in the kitchen", "Alice is in the kitchen."),
    ("is there anybody in the bathroom", "Nobody is in the bathroom."),
    # the place by its longest words naming one: not also the kitchen and every table (world.lp inner_gram/5)
    ("is there anything on the kitchen table", "The bottle and the mug are on the kitchen table."),
    # ... and each place they name, several (report.lp each_of/3), where it asked "What are you looking for?"
    ("is there something on the table", "The blue mug and the book are on the coffee table. The fork and the red "
     "mug are on the dining table. The bottle and the mug are on the kitchen table."),
])
def test_whether_anything_is_at_a_place_is_what_is_there(parser, house, text, answer):
    """The parser's Theme (or Category) "anything in the fridge" asked "What are you looking for?" (world.lp
    asked_inside/5, templates.lp indefinite_reading/4, language.lp query_kind/2 of "someone", ...)."""
    out = solve(parser.parse(text), house)
    assert (out.status, out.answer) == ("answered", answer), out.question


def test_a_task_already_done_among_several_is_named_by_its_thing_unless_a_later_one_changes_it(parser, house):
    """A list's two bringings differ in thing and room: the note named the room ("Nothing to do for the kitchen"),
    and a later task that moves the thing made the note wrong (report.lp named_of/3, changed_later/1)."""
    out = solve(parser.parse("bring the mug to the kitchen and the book to the bedroom"), house)
    assert out.notes[0] == "Nothing to do for the mug: that is already the case.", out.notes
    out = solve(parser.parse("bring the mug to the kitchen and put it on the dining table"), house)
    assert acts(out)[-1] == ("put", "mug", "dining_table") and out.notes == []


def test_what_is_on_a_place_the_words_fit_several_of_is_said_of_each(parser, house):
    """"what is on the table", three tables, asked "Which table do you mean: ..." (world.lp universal/3)."""
    out = solve(parser.parse("what is on the table"), house)
    assert (out.status, out.question) == ("answered", None)
    assert out.answer.startswith("The blue mug and the book are on the coffee table. "), out.answer
    assert "on the dining table" in out.answer and "on the kitchen table" in out.answer


def test_stop_doing_something_is_not_to_do_it(parser, house):
    """"stop following me": the parser's switching of nothing before the Cotheme asked "What should I switch on or
    off?" (language.lp cessation_word/1, world.lp ceasing/1)."""
    out = solve(parser.parse("stop following me"), house)
    assert (out.status, acts(out), out.question) == ("planned", [], None)
    assert out.notes == ['As you asked, I will not do that ("following me").']
    # ... and "stop" alone is to stop, not a switching of something to ask for (world.lp halting/1)
    for text in ("stop", "please stop"):
        out = solve(parser.parse(text), house)
        assert (out.status, acts(out), out.question, out.notes) == ("planned", [], None, ["Stopping."]), text
    out = solve(parser.parse("stop and come here"), house)
    assert (out.status, acts(out), out.notes) == ("planned", [("move", "user")], ["Stopping."])
    assert solve(parser.parse("stop the tv"), house).notes == ["That is already the case."]  # a switching


def test_where_did_someone_put_a_thing_asks_where_it_is(parser, house):
    """"where did i put the book" asked "Where should I put the book?" of the parser's Placing (templates.lp
    where_reading/2, world.lp where_asked/3)."""
    out = solve(parser.parse("where did i put the book"), house)
    assert (out.status, out.answer) == ("answered", "The book is on the coffee table in the living room.")
    assert solve(parser.parse("where have you put the remote"), house).answer.startswith("The remote is on the sofa")
    assert solve(parser.parse("put the book on the sofa"), house).status == "planned"


def test_a_verb_no_task_evokes_is_said_to_be_left_out(parser, house):
    """"go to the bathroom and wash the towel" went to the bathroom and said nothing of the towel."""
    out = solve(parser.parse("go to the bathroom and wash the towel"), house)
    assert (out.status, acts(out)) == ("planned", [("move", "bathroom")])
    assert out.notes == ["I do not know how to wash the towel, so I have left that out."]


def test_everything_is_whatever_suits_the_slot(parser, house):
    """"everything" named every object (language.lp class_word/2), so "switch off everything in the living room"
    said "An everything cannot be switched on or off."; now every device there (any_word/1)."""
    out = solve(parser.parse("turn on everything in the living room"), house)
    assert sorted(a for a in acts(out) if a[0] == "switch_on") == [("switch_on", "radio"), ("switch_on", "tv")]
    out = solve(parser.parse("bring me everything on the coffee table"), house)
    assert sorted(a for a in acts(out) if a[0] == "hand") == [("hand", "blue_mug", "user"), ("hand", "book", "user")]


@pytest.mark.parametrize("text, answer", [
    # "The kitchen is a room." (report.lp next_rooms/1: the rooms tcar:connectedTo it)
    ("where is the kitchen", "The kitchen is next to the dining room and the hallway."),
    ("where is the bathroom", "The bathroom is next to the hallway."),
    # ... not of each room a count asks of
    ("how many rooms are there", "There are six rooms. The bathroom, the bedroom, the dining room, the hallway, the "
                                 "kitchen and the living room are rooms."),
])
def test_where_a_room_is_is_the_rooms_next_to_it(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


def test_where_a_room_is_without_connections_is_that_it_is_a_room(parser, tmp_path):
    path = tmp_path / "open-plan.ttl"
    path.write_text("@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .\n"
                    "@prefix w: <https://w3id.org/tcar-asp/world/x#> .\n"
                    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                    'w:kitchen a tcar:Room ; rdfs:label "kitchen" .\n'
                    'w:hall a tcar:Room ; rdfs:label "hall" .\n'
                    'w:robot a tcar:Robot ; rdfs:label "robot" ; tcar:inRoom w:hall ; tcar:at w:hall .\n')
    assert solve(parser.parse("where is the kitchen"), load_world(path)).answer == "The kitchen is a room."


@pytest.mark.parametrize("text, answer", [
    # "There are three things. Yes, the apple is on the counter in the kitchen. Yes, the bread ..." (report.lp
    # which_theme/1)
    ("how many things are on the counter",
     "There are three things. The apple, the bread and the knife are on the counter in the kitchen."),
    # "There are three mugs. No, the blue mug is on the coffee table ... No, ..." (report.lp none_at_place/3)
    ("how many mugs are in the bathroom", "No mug is in the bathroom."),
])
def test_how_many_are_at_a_place_is_said_with_those_there(parser, house, text, answer):
    assert _answered(parser, house, text) == answer


@pytest.mark.parametrize("text, last", [
    # "Which room do you mean: the bathroom, ...?" with "Alice is in the kitchen." (world.lp where_clause/4)
    ("go to the room where alice is", ("move", "kitchen")),
    # ... the clause in the Goal's words: the robot went to the dining room, where Bob is, and kept the mug
    ("take the book to the room where alice is", ("move", "kitchen")),
    # ... and a table said with what is on it: the tagger found no task in the clause, and it asked which table
    # (parser._relative_copulas)
    ("go to the table where the book is", ("move", "coffee_table")),
])
def test_a_place_said_with_where_someone_or_something_is_is_that_place(parser, house, text, last):
    out = solve(parser.parse(text), house)
    assert (out.status, acts(out)[-1], out.answer) == ("planned", last, None), out.question


def test_the_nearest_is_in_the_room_the_fewest_rooms_away(parser, house):
    """"bring me the nearest mug" had asked which of the three mugs; from the hallway the living room and the kitchen
    are one room away, the dining room (the red mug) two (world.lp nearest_said/3)."""
    out = solve(parser.parse("bring me the nearest mug"), house)
    assert out.status == "needs_input"
    assert [c.split("#")[1] for c in out.question.candidates] == ["blue_mug", "mug"]
    assert acts(solve(parser.parse("open the nearest door"), house)) == [("move", "bathroom_door"),
                                                                         ("open", "bathroom_door")]


def test_a_task_already_done_is_not_also_told_where_its_thing_is(parser, house):
    out = solve(parser.parse("bring the notebook and the pen to the desk"), house)
    assert (out.plan, out.notes) == ([], ["Nothing to do for the notebook and the pen: that is already the case."])


def test_how_many_is_answered_with_the_count(parser, house):
    """"how many mugs are there" said where each mug is, and not how many (report.lp count_answer/3)."""
    out = solve(parser.parse("how many mugs are there"), house)
    assert out.answer.startswith("There are three mugs. The blue mug is on the coffee table"), out.answer
    assert solve(parser.parse("how many books are there"), house).answer.startswith("There is one book. ")
    # ... also of a plural whose lemma is itself (language.lp plural_word/1, singular_of/2): it asked "Which people
    # do you mean", and "how many people are in the kitchen" said only "Yes, Alice is in the kitchen."
    assert solve(parser.parse("how many people are there"), house).answer.startswith("There are two people. ")
    assert solve(parser.parse("how many people are in the kitchen"), house).answer.startswith("There is one person. ")
    # a state word as the words' head ("the kitchen window open") is the state asked (report.lp state_asked/3)
    assert solve(parser.parse("is the kitchen window open"), house).answer == "No, the kitchen window is not open."


def test_a_container_an_earlier_task_opens_is_still_to_close(parser, house):
    """"bring me the coke and close the fridge" closed the fridge it had opened, and said "Nothing to do for the
    fridge: that is already the case." (world.lp touched/2 of what is taken out of an openable)."""
    out = solve(parser.parse("bring me the coke and close the fridge"), house)
    assert acts(out)[-1] == ("close", "fridge") and not any("already" in n for n in out.notes), out.notes


def test_a_check_of_a_state_goes_to_look_and_says_what_the_world_has(parser, house):
    """"check if the fridge is open" went to inspect the fridge and said nothing (templates.lp Desired_state)."""
    out = solve(parser.parse("check if the fridge is open"), house)
    assert (out.status, acts(out), out.answer) == ("planned", [("move", "fridge"), ("inspect", "fridge")],
                                                   "No, the fridge is not open.")
    assert solve(parser.parse("can you check if the oven is off"), house).answer == "Yes, the oven is off."


def test_come_back_to_someone_goes_there(parser, house):
    """The parser reads "back to me" as one Direction, "back" a turn: "come back to me" turned around
    (templates.lp lead_role/3 "back to", "back here": the Goal)."""
    for text, place in (("come back to me", "user"), ("go back to the kitchen", "kitchen"), ("come back here", "user"),
                        ("come back", "user"), ("go to the kitchen, take the mug and come back", "user")):
        assert acts(solve(parser.parse(text), house))[-1] == ("move", place), text
    # "come" is towards the speaker, and so is "back" said with "bring" (templates.lp verb_lead_role/4,
    # language.lp hither_with/2), but not with "go", even where the parser gives it as the Goal (HuRIC 3513)
    assert acts(solve(parser.parse("bring the book back"), house))[-1] == ("hand", "book", "user")
    assert acts(solve(I("please go back", ("Motion", "go", {"Goal": ("back", "back")})), house)) == [("go", "around")]
    assert acts(solve(parser.parse("go back"), house)) == [("go", "around")]


def test_a_word_of_a_name_said_with_another_says_which_one(parser, house):
    """"the red cup": three individuals are called "cup", one of them "red mug" (kb/fluents/label_word.rq)."""
    out = solve(parser.parse("bring me the red cup"), house)
    assert out.tasks[0].entities["Theme"] == W + "red_mug", out.question
    assert solve(parser.parse("bring me the cup"), house).question.kind == "which"


def test_a_word_no_name_has_does_not_let_the_primary_name_decide(parser, house):
    """"bring me the green mug": the mug (so named), the red mug and the blue mug (also "mug"), none green; the
    plain mug was brought as if "green" were not said (world.lp unknown_attribute/3, facts.py attribute/4)."""
    out = solve(parser.parse("bring me the green mug"), house)
    assert out.question is not None and out.question.kind == "which", out.explanation
    assert "red mug" in out.question.text and "blue mug" in out.question.text
    assert solve(parser.parse("bring me the mug"), house).tasks[0].entities["Theme"] == W + "mug"
    # ... other words still say which
    out = solve(parser.parse("bring me the green mug from the coffee table"), house)
    assert out.tasks[0].entities["Theme"] == W + "blue_mug"


def test_taking_out_a_thing_inside_something_takes_it_out(parser, house):
    """"take out the milk": the parser's Bringing to a Goal "out" said "There is no out in this world."; the milk is
    in the fridge, so it is taken out of it (templates.lp particle_reading/3, world.lp taken_out/3)."""
    out = solve(parser.parse("open the fridge and take out the milk"), house)
    assert out.status == "planned", out.explanation
    assert [t.frame for t in out.tasks] == ["Closure", "Taking"]
    assert acts(out)[-1] == ("pick", "milk", "fridge")


def test_a_clause_inside_the_words_names_no_other_thing(parser, house):
    """"find the black cushion which is on the bed": no label holds "cushion", and the other words'
    longest name was the bed, inside the clause that says where the cushion is: the robot went to find the
    bed (world.lp clause_gram/4)."""
    out = solve(parser.parse("please find me the black cushion which is on the bed"), house)
    assert (out.status, out.explanation) == ("infeasible", "There is no cushion in this world.")
    assert "Sought_entity" not in out.tasks[0].entities


def test_a_which_question_names_the_words_that_named_the_candidates(parser, house):
    """No label holds the head "left": the question is which table (report.lp which_word/3), not "Which left"."""
    out = solve(parser.parse("go to the left of the table"), house)
    assert out.question.text.startswith("Which table do you mean:"), out.question.text
    # ... and where none of those words names one that suits the slot, the one they name is ruled out by its kind
    # (world.lp side_unfit/4), not the head said to name nothing ("next to the tv" is by it: near_ok/3)
    out = solve(parser.parse("put the remote on top of the tv"), house)
    assert (out.status, out.explanation) == ("infeasible", "I cannot put things on the tv.")


def test_a_class_word_said_of_one_is_one_of_that_class(parser, house):
    """"the person" is no label: "There is no person in this world." (world.lp class_said/4 was for "all the
    devices" only); now one of the class, the other words and the world choosing as among a label's."""
    out = solve(parser.parse("bring the book to the person who is in the kitchen"), house)
    assert out.status == "planned", out.explanation
    assert (out.answer, acts(out)[-1]) == (None, ("hand", "book", "alice"))
    # (the lamp is on already: the computer, the one still to switch on)
    out = solve(parser.parse("turn on the device in the bedroom"), house)
    assert acts(out) == [("move", "computer"), ("switch_on", "computer")], out.question
    out = solve(parser.parse("turn off the device in the bedroom"), house)
    assert acts(out) == [("move", "lamp"), ("switch_off", "lamp")], out.question


@pytest.mark.parametrize("text, theme", [
    # said first, "one" stands for no noun: "What are you looking for?" (world.lp one_described/4)
    ("where is the red one", "red_mug"),
    ("bring me the blue one", "blue_mug"),
    # ... and after a noun, the noun's ("the red mug", as before)
    ("bring me the mug and the red one", "red_mug"),
])
def test_one_said_with_a_word_of_a_name_is_the_thing_so_named(parser, house, text, theme):
    out = solve(parser.parse(text), house)
    assert out.status in ("planned", "answered"), out.question
    assert out.tasks[-1].entities["Theme"] == W + theme


def test_what_the_robot_sees_is_what_is_in_its_room(parser, house):
    """"what do you see": the parser's Inspecting with its Inspector "you" alone had asked "What should I check?"
    (world.lp seen_asked/1)."""
    out = solve(parser.parse("what do you see"), house)
    assert (out.status, acts(out), out.answer) == ("planned", [("inspect", "hallway")], "The shoe rack is in the hallway.")
    # ... and a check of a thing named is as before
    assert acts(solve(parser.parse("check the oven"), house)) == [("move", "oven"), ("inspect", "oven")]


def test_a_relative_word_refers_to_the_argument_it_follows(parser, house):
    """"take the mug that is on the coffee table and the book": two Takings (the parser's Source "the book"
    is the list's next member, coordination.py _trailing_joined), and "that" is the mug, not the book whose
    task comes after it (world.lp rel_ante/4); the mug there is the blue mug, and the robot cannot hold both."""
    out = solve(parser.parse("take the mug that is on the coffee table and the book"), house)
    assert [(t.frame, t.entities.get("Theme", "").split("#")[-1]) for t in out.tasks] == [
        ("Taking", "blue_mug"), ("Taking", "book"), ("Being_located", "blue_mug")], out.explanation
    assert out.explanation == "I can hold one thing at a time, so I cannot take both the blue mug and the book."


def test_words_of_an_argument_the_world_cut_are_no_loose_words(parser, house, tmp_path, monkeypatch):
    """An argument whose words the world cut ("take the glass | near the book", "close [the bathroom door]")
    has its words from a cut, and they counted as said outside every argument (world.lp arg_span/3 read
    only the uncut ones): loose words that fill an empty slot of another reading (world.lp loose_name/2)."""
    from tcar_asp.logic import solver
    shown = tmp_path / "rules"
    shown.mkdir()
    (shown / "show.lp").write_text("#show loose_name/2.\n")
    monkeypatch.setenv("TCAR_ASP_USER_RULES", str(shown))

    def loose(text):
        _, base = solver._grounded(parser.parse(text), house, None, solver.SolveOptions())
        return sorted(s.arguments[1].string for s in base.atoms("loose_name", 2))
    assert loose("take the glass near the book") == []
    assert loose("close the bathroom door") == []
    assert loose("go where the red mug is") == [W + "red_mug"]


def test_a_list_s_members_go_where_the_last_one_goes_without_a_note_for_the_speaker(parser, house):
    """The extractor's one Theme over "the apple, the bread, and the knife to the dining table": the world cuts
    the Goal off the last member and the others go there too (world.lp goes_with/2), which the robot said as
    "I take it the apple is for you." (report.lp's for_speaker note, for any value inferred in the slot)."""
    out = solve(parser.parse("take the apple, the bread, and the knife to the dining table"), house)
    assert [a for a in acts(out) if a[0] == "put"] == [("put", x, "dining_table") for x in ("apple", "bread", "knife")]
    assert not any("for you" in n for n in out.notes), out.notes
    assert "I take it the apple is for you." in solve(parser.parse("bring the apple"), house).notes


def test_a_world_with_no_robot_says_so(parser, tmp_path):
    """No tcar:Robot: "go to the kitchen" said "I found no plan within the horizon of 25 steps for moving."
    (report.lp no_robot); a question about the world is still answered."""
    path = tmp_path / "no-robot.ttl"
    path.write_text("@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .\n"
                    "@prefix w: <https://w3id.org/tcar-asp/world/x#> .\n"
                    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                    'w:kitchen a tcar:Room ; rdfs:label "kitchen" .\n'
                    'w:hall a tcar:Room ; rdfs:label "hall" .\n'
                    'w:mug a tcar:Object ; rdfs:label "mug" ; tcar:inRoom w:kitchen .\n')
    world = load_world(path)
    out = solve(parser.parse("go to the kitchen"), world)
    assert (out.status, out.explanation) == ("infeasible", "This world has no robot (tcar:Robot) to do that.")
    assert solve(parser.parse("where is the mug"), world).answer == "The mug is in the kitchen."


def test_a_relative_word_after_a_place_refers_to_the_place(parser, house):
    """"what is on the table that is in the kitchen": "that", a pronoun for things, found no antecedent in the
    Location and the clause asked "What are you looking for?"; a relative word refers to the argument it
    follows, whatever its kind (world.lp ante/5), so only the question is answered."""
    out = solve(parser.parse("what is on the table that is in the kitchen"), house)
    assert (out.status, out.question) == ("answered", None)
    assert out.answer == "The bottle and the mug are on the kitchen table."


def test_a_condition_said_with_no_comma_is_still_a_condition(parser, house):
    """nlu/punctuated.py: "if the fridge is open close it" had asked "Is this task similar to bringing?" (spaCy made
    "close" an adverb), "if the fridge is closed open it" read a closing of "open it"."""
    out = solve(parser.parse("if the fridge is open close it"), house)
    assert (out.status, out.answer, acts(out)) == ("planned", "No, the fridge is not open.", [])
    out = solve(parser.parse("if the fridge is closed open it"), house)
    assert acts(out) == [("move", "fridge"), ("open", "fridge")] and out.answer is None, out.notes


def test_a_state_said_as_the_whole_category_is_asked_of_the_item(parser, house):
    """report.lp state_asked/3: the parser's Item "the bedroom door" and Category "closed" had answered "No, the
    bedroom door is not a close."."""
    out = solve(parser.parse("if the bedroom door is closed, open it"), house)
    assert out.answer == "No, the bedroom door is not closed." and acts(out) == []


def test_seeing_whether_someone_is_somewhere_answers_it(parser, house):
    """nlu/found_out.py: the seeing, with no argument, had asked "What should I check?"."""
    out = solve(parser.parse("go and see if alice is in the kitchen"), house)
    assert out.status == "planned" and out.answer == "Yes, Alice is in the kitchen."


def test_a_second_clause_a_misread_name_hid_is_a_task_of_its_own(parser, house):
    """nlu/unknown_verbs.py: spaCy read "alice" as a verb; the remote had been left out, or "alice the remote" was a
    command the robot did not know."""
    out = solve(parser.parse("give the newspaper to alice and the remote to bob"), house)
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "newspaper", "alice"), ("hand", "remote", "bob")]
    out = solve(parser.parse("give bob the newspaper and alice the remote"), house)  # Bob has the newspaper
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "remote", "alice")]
    assert not any("do not know how" in n for n in out.notes)


def test_what_someone_named_in_lower_case_is_holding_is_answered(parser, house):
    """possessed._nominal_participle, _compound_before: "what is bob holding" had answered where Bob is, "what is alice
    holding" had found no task ("Is this task similar to bringing?")."""
    assert _answered(parser, house, "what is bob holding") == "The newspaper is with Bob."
    assert _answered(parser, house, "what is alice holding") == "There is nothing with Alice."


def test_a_thing_brought_where_another_is_goes_there(parser, house):
    """parser._relative_copulas (spaCy makes the clause the verb's complement) and world.lp where_is/5: "bring the mug
    where the book is" had dropped the clause and brought the mug to the speaker."""
    out = solve(parser.parse("bring the mug where the book is"), house)
    assert acts(out)[-1] == ("put", "mug", "coffee_table"), out.explanation
    assert "I will put the mug on the coffee table, where the book is." in out.notes


def test_a_where_clause_of_the_place_a_thing_is_taken_from_places_the_thing(parser, house):
    """world.lp where_placed/6: "the table where the book is" is the coffee table, so the mug taken from it is the blue
    mug there; the mug called just "mug", on the kitchen table, had outweighed the clause."""
    out = solve(parser.parse("bring me the mug from the table where the book is"), house)
    assert acts(out)[:2] == [("move", "coffee_table"), ("pick", "blue_mug", "coffee_table")]
    assert acts(solve(parser.parse("bring me the mug from the table"), house))[1] == ("pick", "mug", "kitchen_table")


@pytest.mark.parametrize("text, done, spared", [
    # the bedroom door is open, the bathroom door closed
    ("if the door is closed, open it", ("open", "bathroom_door"), "bedroom door"),
    # (the parser's Location "open": which door had been asked, and the closing said not to be done)
    ("if the door is open, close it", ("close", "bedroom_door"), "bathroom door"),
    ("if the doors are open, close them", ("close", "bedroom_door"), "bathroom door"),
])
def test_a_condition_asked_of_several_things_is_met_by_each_on_its_own(parser, house, text, done, spared):
    """world.lp every_ante/6 (a pronoun after a condition of several), report.lp copied_apart/2 (each copy of the
    condition conditions its own copy of the task only): the robot had done nothing, one door not being so."""
    out = solve(parser.parse(text), house)
    assert out.status == "planned" and [a for a in acts(out) if a[0] != "move"] == [done]
    assert f"So I will not do that for the {spared}" in " ".join(out.notes)


def test_a_quality_asked_of_several_things_is_met_by_the_one_that_has_it(parser, house):
    """Three mugs: the condition had been answered of each and the bringing not done, "the mug" (called just so)
    not known to be red."""
    out = solve(parser.parse("if the mug is red, bring it to me"), house)
    assert acts(out)[-2:] == [("move", "user"), ("hand", "red_mug", "user")]
    assert out.answer == "No, the blue mug is blue. I do not know whether the mug is red."
    assert out.notes[-2:] == ['So I will not do that for the blue mug ("bring it to me").',
                              'So I will not do that for the mug ("bring it to me").']


def test_a_condition_of_one_thing_not_met_is_said_as_before(parser, house):
    out = solve(parser.parse("if the fridge is open close it"), house)
    assert acts(out) == [] and out.notes[-1] == 'So I will not do that ("close it").'


def test_words_the_rules_read_under_another_role_are_listed_once(parser, house):
    """solver.Report.tasks: the list splitter's Goal "to bob" (the argument-type predictor's role, which no Giving
    has) is the Giving's Recipient to the rules; the task had listed both."""
    out = solve(parser.parse("give the mug to bob and the book to alice"), house)
    assert [[(a.role, a.text) for a in t.arguments] for t in out.tasks] == [
        [("Theme", "the mug"), ("Recipient", "to bob")], [("Theme", "the book"), ("Recipient", "to alice")]]
    assert [a for a in acts(out) if a[0] == "hand"] == [("hand", "mug", "bob"), ("hand", "book", "alice")]


@pytest.mark.parametrize("text, thing, person", [
    # spaCy makes the clause a relative of "the book", inside the parser's Theme
    ("bring the book where alice is", "book", "alice"),
    ("bring the mug where bob is", "mug", "bob"),
])
def test_a_thing_brought_where_a_person_is_goes_to_the_person(parser, house, text, thing, person):
    """world.lp where_is/5 of a person: the book had been brought to the speaker."""
    out = solve(parser.parse(text), house)
    assert acts(out)[-1] == ("hand", thing, person), out.explanation
    assert f"I will take the {thing} to {person.title()}." in out.notes


def test_a_thing_brought_to_the_speaker_from_where_a_person_is_still_comes_to_the_speaker(parser, house):
    assert acts(solve(parser.parse("bring me the book where alice is"), house))[-1] == ("hand", "book", "user")


@pytest.mark.parametrize("text, question", [
    # (the parser's Goal "away": "There is no away in this world.")
    ("put the mug away", "Where should I put the mug?"),
    ("go out", "Where should I go?"),
])
def test_words_saying_only_that_something_goes_off_ask_where(parser, house, text, question):
    """language.lp off_word/1 (as if unsaid, world.lp vague/3); "go away" is away from the speaker (below)."""
    out = solve(parser.parse(text), house)
    assert (out.status, out.question.text if out.question else None) == ("needs_input", question), out.explanation


@pytest.mark.parametrize("text, closed", [
    # the definite description of what the first task was about ("Which door do you mean" before)
    ("open the bathroom door and then close the door", "bathroom_door"),
    # ... and "other": the rest
    ("open the bathroom door and close the other door", "bedroom_door"),
])
def test_a_thing_said_again_by_its_words_is_the_one_said_before(parser, house, text, closed):
    """world.lp said_before/2 (language.lp definite_article/1, other_word/1)."""
    out = solve(parser.parse(text), house)
    assert out.status == "planned" and acts(out)[-1] == ("close", closed), out.question


def test_a_mug_said_again_is_the_mug_taken(parser, house):
    out = solve(parser.parse("take the red mug and put the mug in the sink"), house)
    assert acts(out)[-1] == ("put", "red_mug", "sink")


@pytest.mark.parametrize("text, last", [
    # spaCy hangs "in the sink" in the relative clause: "Where should I put the mug?" had been asked
    ("put the mug which is on the coffee table in the sink", ("put", "blue_mug", "sink")),
    ("put the mug that is on the coffee table on the kitchen table", ("put", "blue_mug", "kitchen_table")),
])
def test_a_relative_clause_ending_where_the_thing_goes_says_where_it_goes(parser, house, text, last):
    """world.lp clause_goal/4: the clause's last phrase is a place the place before it is not in or on."""
    out = solve(parser.parse(text), house)
    assert out.status == "planned" and acts(out)[-1] == last, out.question
    assert acts(out)[1][:2] == ("pick", "blue_mug")  # the clause's first place still says which mug


def test_a_relative_clause_of_a_place_and_its_room_stays_where_the_thing_is(parser, house):
    out = solve(parser.parse("bring me the book which is on the table in the living room"), house)
    assert acts(out)[-1] == ("hand", "book", "user")


@pytest.mark.parametrize("text, question", [
    # the parser's Theme "me": "You are a person; I can only pick up objects."
    ("bring me", "What should I bring you?"),
    # (it had asked "Is this task similar to following?")
    ("give me", "What should I give you?"),
])
def test_the_speaker_said_alone_as_the_thing_brought_is_who_it_is_for(parser, house, text, question):
    """templates.lp speaker_theme_reading/3, world.lp led/4."""
    out = solve(parser.parse(text), house)
    assert (out.status, out.question.text if out.question else out.explanation) == ("needs_input", question)


def test_the_speaker_taken_somewhere_is_still_escorted(parser, house):
    out = solve(parser.parse("take me to the kitchen"), house)
    assert ("follow", "user") in acts(out) and acts(out)[-1] == ("move", "kitchen")


@pytest.mark.parametrize("text, last", [
    # three mugs: the one called just "mug" is on the kitchen table ("Which table do you mean" before)
    ("go to the table where the mug is", ("move", "kitchen_table")),
    ("put the book on the table where the mug is", ("put", "book", "kitchen_table")),
    ("go to the table where the red mug is", ("move", "dining_table")),
])
def test_a_where_clause_places_by_the_thing_its_words_ground_to(parser, house, text, last):
    """world.lp where_modifier/5 of the clause task's own value."""
    out = solve(parser.parse(text), house)
    assert out.status == "planned" and acts(out)[-1] == last, out.question


@pytest.mark.parametrize("text, thing", [
    # (an empty glass from the kitchen cabinet had been brought)
    ("bring me a glass of milk", "milk"),
    ("bring me a bottle of coke", "coke"),
    # no wine: the glass the word names
    ("bring me a glass of wine", "glass"),
])
def test_a_portion_of_a_thing_is_the_thing(parser, house, text, thing):
    """world.lp portion_of/4, language.lp portion_word/1."""
    out = solve(parser.parse(text), house)
    assert acts(out)[-1] == ("hand", thing, "user"), out.explanation


def test_a_portion_word_naming_a_thing_beside_it_is_that_thing(parser, tmp_path):
    """world.lp portion_held/4: a bottle and water side by side, as HuRIC's maps have them, is the bottle."""
    path = tmp_path / "bottle.ttl"
    path.write_text(config.default_world().read_text() + 'w:bottle a tcar:Object ; rdfs:label "bottle" ; tcar:at w:counter .\n'
                    'w:water a tcar:Object ; rdfs:label "water" ; tcar:at w:counter .\n')
    world = load_world(path)
    assert acts(solve(parser.parse("bring me a bottle of water"), world))[-1] == ("hand", "bottle", "user")
    assert acts(solve(parser.parse("bring me a glass of water"), world))[-1] == ("hand", "water", "user")


def test_a_quality_asked_of_a_thing_named_by_another_is_answered(parser, house):
    """nlu/asked_state.py: spaCy made "red" the root noun of "is the blue mug red", and no task was found."""
    assert _answered(parser, house, "is the blue mug red") == "No, the blue mug is blue."


@pytest.mark.parametrize("text, question", [
    # the thing first, where the roles' names in order had asked "Who should I take it to?"
    ("take out", "What should I take out?"),
    ("take it out", "What should I take out?"),
])
def test_of_several_questions_the_thing_s_is_asked_first(parser, house, text, question):
    """report.lp ask_rank/3."""
    out = solve(parser.parse(text), house)
    assert out.question is not None and out.question.text == question


@pytest.mark.parametrize("text, person", [
    ("bring the mug to anyone in the kitchen", "alice"),
    ("give the remote to someone in the dining room", "bob"),
    ("bring the mug to somebody at the dining table", "bob"),
    # "whoever" starts a clause saying who, and is its own antecedent
    ("bring the book to whoever is in the kitchen", "alice"),
    ("follow whoever is in the kitchen", "alice"),
    # ... also where the extractor gave the task none of the clause's words (nlu/unclaimed.py claim_clauses)
    ("give the remote to whoever is in the kitchen", "alice"),
    ("go to whoever is in the dining room", "bob"),
])
def test_an_indefinite_person_said_with_a_place_is_a_person_there(parser, house, text, person):
    """world.lp person_somewhere/3: each had asked who ("Who should I bring the mug to?"), the words naming nobody,
    or said "There is no whoever in this world."; the clause of "whoever" gets no answer (report.lp
    relative_clause/1)."""
    out = solve(parser.parse(text), house)
    assert out.status == "planned", (out.question, out.explanation)
    assert acts(out)[-1][-1] == person and out.answer is None


def test_any_one_of_the_people_there_will_do(parser, tmp_path):
    """Of two people in the kitchen, "anyone in the kitchen" is one of them, where it asked "Which anyone do you mean:
    Alice in the kitchen or Bob in the kitchen?"; "a person in the kitchen" still asks which."""
    path = tmp_path / "two.ttl"
    path.write_text(config.default_world().read_text() + "w:bob tcar:inRoom w:kitchen .\n")
    world = load_world(path)
    out = solve(parser.parse("bring the mug to anyone in the kitchen"), world)
    assert out.status == "planned" and acts(out)[-1] == ("hand", "mug", "alice")
    out = solve(parser.parse("bring the mug to a person in the kitchen"), world)
    assert out.status == "needs_input" and out.question.text.startswith("Which person do you mean")


def test_an_indefinite_person_with_no_place_is_still_asked_about(parser, house):
    out = solve(parser.parse("take the mug to someone"), house)
    assert out.status == "needs_input" and out.question.text == "Who should I take the mug to?"
