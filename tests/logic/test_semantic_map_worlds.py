"""Planning in worlds converted from HuRIC semantic maps (tcar_asp.kb.semantic_map).

A small map is built here the way HuRIC writes them (atoms, types, words,
coordinates, no relations); the parses are hand-built.  Each test is one class
of corpus command that used to get no plan: holders that are not typed as
furniture, rooms as goals, any individual as a thing to find or a location,
the map's own "me", moves in a direction, laptops and bottles, rooms the map
forgot but the groundings name, and referents named after a relational word.
Every plan is replayed on rules/domain.pddl (checking.solve_checked).
"""

from __future__ import annotations

import pytest
from rdflib import RDF, RDFS, Literal, URIRef

from build import instruction as I
from checking import solve_checked
from tcar_asp.corpus import Command, Entity, Grounding, Token
from tcar_asp.kb.semantic_map import HURIC_WORLDS, find_command, world_from_command
from tcar_asp.kb.world import TCAR
from tcar_asp.logic.solver import solve

NS = HURIC_WORLDS + "m1#"


def entity(atom, type_, x, y, words=None, support=False, contain=False):
    return Entity(atom, type_, words or [type_.lower()], contain, support, x, y)


def huric_map(sentence: str = "", groundings: tuple[tuple[str, str], ...] = ()) -> Command:
    """A kitchen map; ``groundings`` (atom, word of the sentence) may name atoms the map lacks."""
    words = sentence.split()
    tokens = [Token(i + 1, w, w.lower(), "NN") for i, w in enumerate(words)]
    grounded = [Grounding(atom, words.index(word) + 1) for atom, word in groundings]
    return Command(id="m1", group="test", sentence=sentence, tokens=tokens, dependencies=[], frames=[],
                   groundings=grounded, entities=[
                       entity("kitchen_1", "Kitchen", 0, 0),
                       entity("table_1", "Table", 2, 2, support=True),
                       entity("stove_1", "Stove", 8, 0),
                       entity("pan_1", "Pan", 2, 3),
                       entity("bottle_1", "Bottle", 2, 1, ["bottle"], contain=True),
                       entity("computer_1", "Computer", 3, 2, ["computer", "laptop"]),
                       entity("pen_1", "Pen", 7, 1),
                       entity("radio_1", "Radio", 5, 5),
                       entity("robot_1", "Robot", 0, 1, ["robot", "you"]),
                       entity("me_1", "Person", 1, 0, ["person", "user", "me"]),
                   ])


@pytest.fixture(scope="module")
def world():
    return world_from_command(huric_map())


def acts(out) -> list[tuple[str, ...]]:
    return [(s.action, *(a.split("#")[-1] for a in s.args)) for s in out.plan]


def state(out) -> set[tuple[str, tuple[str, ...]]]:
    return {(n, tuple(a.split("#")[-1] for a in args)) for n, args in out.final_state}


def test_the_maps_me_is_the_speaker(world):
    speakers = set(world.graph.subjects(RDF.type, TCAR.Speaker))
    assert {str(s) for s in speakers} == {NS + "me_1"}
    out = solve_checked(I("bring me the bottle", ("Bringing", "bring", {"Beneficiary": ("me", "me"),
                                                                        "Theme": ("the bottle", "bottle")})), world)
    assert out.status == "planned" and out.tasks[0].entities["Beneficiary"] == NS + "me_1"
    assert ("hasobject", ("me_1", "bottle_1")) in state(out)


def test_the_robot_can_be_the_giver(world):
    out = solve_checked(I("can you pass me the pan", ("Giving", "pass", {
        "Donor": ("you", "you"), "Recipient": ("me", "me"), "Theme": ("the pan", "pan")})), world)
    assert out.status == "planned", out.explanation
    assert acts(out)[-1] == ("hand", "pan_1", "me_1")


def test_things_go_on_a_stove_and_down_in_a_room(world):
    out = solve_checked(I("put the pan on the stove", ("Placing", "put", {
        "Theme": ("the pan", "pan"), "Goal": ("on the stove", "stove")})), world)
    assert out.status == "planned", out.explanation
    assert acts(out)[-1] == ("put", "pan_1", "stove_1")
    out = solve_checked(I("put the pen in the kitchen", ("Placing", "put", {
        "Theme": ("the pen", "pen"), "Goal": ("in the kitchen", "kitchen")})), world)
    assert out.status == "planned", out.explanation
    assert ("hasobject", ("kitchen_1", "pen_1")) in state(out)


def test_bringing_next_to_an_object_or_a_device(world):
    out = solve_checked(I("bring the pen near the bottle", ("Bringing", "bring", {
        "Theme": ("the pen", "pen"), "Goal": ("near the bottle", "bottle")})), world)
    assert out.status == "planned", out.explanation
    assert ("hasobject", ("table_1", "pen_1")) in state(out)  # where the bottle is
    out = solve_checked(I("bring the pen near the radio", ("Bringing", "bring", {
        "Theme": ("the pen", "pen"), "Goal": ("near the radio", "radio")})), world)
    assert out.status == "planned", out.explanation
    assert {("holds", ("pen_1",)), ("at_robot", ("radio_1",))} <= state(out)


def test_any_individual_can_be_sought_or_be_a_location(world):
    out = solve_checked(I("find the table", ("Locating", "find", {"Sought_entity": ("the table", "table")})), world)
    assert out.status == "planned" and acts(out) == [("move", "table_1"), ("find", "table_1")]
    out = solve(I("the bottle is on the table", ("Being_located", "is", {
        "Theme": ("the bottle", "bottle"), "Location": ("on the table", "table")})), world)
    assert out.status == "answered" and out.tasks[0].entities["Location"] == NS + "table_1"


def test_a_motion_with_only_a_direction_is_a_move_that_way(world):
    out = solve_checked(I("go forward", ("Motion", "go", {"Direction": ("forward", "forward")})), world)
    assert out.status == "planned", (out.explanation, out.question)
    assert [(s.action, s.args) for s in out.plan] == [("go", ["forward"])]
    out = solve(I("go", ("Motion", "go", {})), world)
    assert out.status == "needs_input" and out.question.role == "Goal"


def test_a_laptop_is_carried_and_switched_on_where_it_lies(world):
    out = solve_checked(I("take the laptop", ("Taking", "take", {"Theme": ("the laptop", "laptop")})), world)
    assert out.status == "planned" and acts(out)[-1] == ("pick", "computer_1", "table_1")
    out = solve_checked(I("turn on the laptop", ("Change_operational_state", "turn", {
        "Operational_state": ("on", "on"), "Device": ("the laptop", "laptop")})), world)
    assert out.status == "planned", out.explanation
    assert acts(out) == [("move", "table_1"), ("switch_on", "computer_1")]


def test_a_bottle_opens(world):
    out = solve_checked(I("open the bottle", ("Closure", "open", {"Containing_object": ("the bottle", "bottle")})),
                        world)
    assert out.status == "planned", out.explanation
    assert acts(out)[-1] == ("open", "bottle_1")
    assert ("current_state", ("bottle_1", "open")) in state(out)


def test_a_relational_head_grounds_to_the_individual_named_after_it(world):
    # the head "left" names nothing; "the table" in the same words names what suits the slot
    out = solve_checked(I("go to the left of the table", ("Motion", "go", {
        "Goal": ("to the left of the table", "left")})), world)
    assert out.status == "planned", out.explanation
    assert out.tasks[0].entities["Goal"] == NS + "table_1"
    # a compound said in two words names the individual labelled in one ("lap top" -> "laptop")
    out = solve(I("take the lap top", ("Taking", "take", {"Theme": ("the lap top", "top")})), world)
    assert out.status == "planned" and out.tasks[0].entities["Theme"] == NS + "computer_1"


def test_a_room_the_groundings_name_but_the_map_lacks_is_added():
    cmd = huric_map("go to the living room", (("livingroom_9", "living"), ("livingroom_9", "room"), ("it_3", "go")))
    world = world_from_command(cmd)
    room = URIRef(NS + "livingroom_9")
    assert (room, RDF.type, TCAR.Room) in world.graph and (room, RDFS.label, Literal("living room")) in world.graph
    assert str(NS + "it_3") not in {str(s) for s in world.graph.subjects()}  # a pronoun's atom has no type
    out = solve_checked(I("go to the living room", ("Motion", "go", {"Goal": ("to the living room", "room")})),
                        world)
    assert out.status == "planned", out.explanation
    assert acts(out) == [("move", "livingroom_9")]


def test_this_is_where_the_robot_is(world):
    out = solve(I("this is a kitchen", ("Being_in_category", "is", {
        "Item": ("this", "this"), "Category": ("a kitchen", "kitchen")})), world)
    assert out.status == "answered", (out.explanation, out.question)
    assert out.tasks[0].entities == {"Item": NS + "kitchen_1", "Category": NS + "kitchen_1"}


def test_a_corpus_command_with_the_maps_me_and_a_robot_giver():
    cmd = find_command("3280")  # "robot can you pass me the television remote"
    world = world_from_command(cmd)
    out = solve_checked(I("robot can you pass me the television remote", ("Giving", "pass", {
        "Donor": ("you", "you"), "Recipient": ("me", "me"), "Theme": ("the television remote", "remote")})), world)
    assert out.status == "planned", out.explanation
    me = [e.atom for e in cmd.entities if "me" in e.lexical_references]
    assert out.plan[-1].action == "hand" and out.plan[-1].args[-1].endswith("#" + me[0])


def test_a_chair_is_furniture_one_can_carry():
    cmd = huric_map()
    cmd.entities.append(entity("chair_1", "Chair", 9, 9, support=True))
    world = world_from_command(cmd)
    out = solve_checked(I("bring me a chair", ("Bringing", "bring", {"Beneficiary": ("me", "me"),
                                                                     "Theme": ("a chair", "chair")})), world)
    assert out.status == "planned", out.explanation
    assert out.tasks[0].entities["Source"] == NS + "kitchen_1"  # it stands in its room
    assert ("hasobject", ("me_1", "chair_1")) in state(out)
    out = solve_checked(I("put the pen on the chair", ("Placing", "put", {
        "Theme": ("the pen", "pen"), "Goal": ("on the chair", "chair")})), world)
    assert out.status == "planned" and acts(out)[-1] == ("put", "pen_1", "chair_1")


def test_a_room_said_before_a_place_in_it_means_the_place(world):
    # a parser's head "kitchen" in "on the kitchen table": the table, for a place to put things
    out = solve_checked(I("put the pen on the kitchen table", ("Placing", "put", {
        "Theme": ("the pen", "pen"), "Goal": ("on the kitchen table", "kitchen")})), world)
    assert out.status == "planned" and acts(out)[-1] == ("put", "pen_1", "table_1")
    # where a room is as good a reading, the room said stays the room
    out = solve_checked(I("go to the kitchen table", ("Motion", "go", {"Goal": ("to the kitchen table", "kitchen")})),
                        world)
    assert out.status == "planned" and out.tasks[0].entities["Goal"] == NS + "kitchen_1"
