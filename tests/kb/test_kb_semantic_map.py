"""HuRIC semantic maps as worlds: every corpus map converts into a lawful world the planner can ground words in."""

from collections import Counter

import pytest
from rdflib import RDF, RDFS, SKOS, Literal, URIRef

from tcar_asp.corpus import Command, Entity, load_corpus
from tcar_asp.kb.fluents import world_facts
from tcar_asp.kb.semantic_map import HURIC_WORLDS, type_map, world_from_command
from tcar_asp.kb.world import TCAR


@pytest.fixture(scope="module")
def corpus():
    return load_corpus()


@pytest.fixture(scope="module")
def worlds(corpus):
    return [(c, world_from_command(c)) for c in corpus]


def command(entities, cid="t1"):
    return Command(id=cid, group="test", sentence="", tokens=[], dependencies=[], frames=[], entities=entities)


def entity(atom, type_, x, y, words=None, support=False, contain=False):
    return Entity(atom, type_, words or [type_.lower()], contain, support, x, y)


def test_every_map_becomes_a_lawful_world(worlds):
    for cmd, world in worlds:
        g = world.graph
        objects = set(g.subjects(RDF.type, TCAR.Object))
        for o in objects:
            places = list(g.objects(o, TCAR.at))
            assert len(places) == 1, (cmd.id, o)
            kinds = set(g.objects(places[0], RDF.type))
            if (o, RDF.type, TCAR.Furniture) in g:  # furniture one can carry stands in its room
                assert kinds == {TCAR.Room} and (o, TCAR.inRoom, places[0]) in g, (cmd.id, o)
            else:
                assert kinds & {TCAR.Furniture, TCAR.Container}, (cmd.id, o, places[0])
        for s in set(g.subjects(TCAR.inRoom, None)):
            rooms = list(g.objects(s, TCAR.inRoom))
            assert len(rooms) == 1 and (rooms[0], RDF.type, TCAR.Room) in g, (cmd.id, s)
        for s in set(g.subjects(TCAR.state, None)):
            assert len(list(g.objects(s, TCAR.state))) == 1
        assert len(set(g.subjects(RDF.type, TCAR.Robot))) == 1, cmd.id
        assert len(set(g.subjects(RDF.type, TCAR.Speaker))) == 1, cmd.id
        assert set(g.subjects(RDF.type, TCAR.Room)), cmd.id


def test_iris_are_deterministic_and_words_become_lower_case_labels(worlds):
    for cmd, world in worlds:
        g = world.graph
        for e in cmd.entities:
            iri = URIRef(f"{HURIC_WORLDS}{cmd.id}#{e.atom}")
            assert (iri, None, None) in g, (cmd.id, e.atom)
            labels = {str(v) for p in (RDFS.label, SKOS.altLabel) for v in g.objects(iri, p)}
            assert {w.replace("_", " ").lower() for w in e.lexical_references} <= labels, (cmd.id, e.atom)
            assert all(label == label.lower() for label in labels)


def test_converting_twice_gives_the_same_turtle(corpus):
    first = world_from_command(corpus[0]).graph.serialize(format="turtle")
    assert world_from_command(corpus[0]).graph.serialize(format="turtle") == first


def test_types_map_to_classes_from_the_file(worlds):
    classes = Counter()
    for _, world in worlds:
        for _, _, cls in world.graph.triples((None, RDF.type, None)):
            classes[str(cls).split("#")[1]] += 1
    for cls in ("Room", "Furniture", "Container", "Openable", "Device", "Object", "Person", "Robot", "Speaker"):
        assert classes[cls] > 0, cls
    mapping = type_map()
    assert mapping.classes_of(entity("x", "Fridge", 0, 0)) == ("Container",)
    assert mapping.classes_of(entity("x", "living_room", 0, 0)) == ("Room",)  # case, '_' ignored
    assert set(mapping.classes_of(entity("x", "Kettle", 0, 0))) == {"Device", "Object"}
    assert mapping.classes_of(entity("x", "Spaceship", 0, 0, support=True)) == ("Furniture",)


def test_objects_go_to_the_nearest_furniture_and_things_to_the_nearest_room():
    world = world_from_command(command([
        entity("kitchen_1", "Kitchen", 0, 0), entity("bedroom_1", "Bedroom", 20, 0),
        entity("table_1", "Table", 1, 1, support=True), entity("desk_1", "Desk", 19, 1, support=True),
        entity("fridge_1", "Fridge", 3, 0), entity("cup_1", "Cup", 18, 2, ["cup", "mug"], contain=True),
        entity("milk_1", "Milk", 3, 1), entity("tv_1", "Television", 21, 0, ["television", "tv"]),
        entity("robot_1", "Robot", 1, 0, ["robot", "you"]),
    ]))
    g, w = world.graph, world.prefixes["w"]

    def n(atom):
        return URIRef(w + atom)
    assert w == HURIC_WORLDS + "t1#"
    assert set(g.objects(n("cup_1"), TCAR.at)) == {n("desk_1")}
    assert set(g.objects(n("milk_1"), TCAR.at)) == {n("fridge_1")}
    assert set(g.objects(n("tv_1"), TCAR.inRoom)) == {n("bedroom_1")}
    assert set(g.objects(n("tv_1"), TCAR.state)) == {Literal("off")}
    assert set(g.objects(n("fridge_1"), TCAR.state)) == {Literal("closed")}
    assert set(g.objects(n("robot_1"), TCAR.at)) == {n("kitchen_1")}
    assert (n("speaker"), RDF.type, TCAR.Speaker) in g and (n("speaker"), RDFS.label, Literal("me")) in g
    assert (n("robot"), None, None) not in g  # the map's own robot is the robot


def test_a_map_without_rooms_furniture_or_robot_gets_them_added():
    world = world_from_command(command([entity("book_1", "Book", 0, 0), entity("room", "Lamp", 1, 1)], "t2"))
    g, w = world.graph, world.prefixes["w"]
    added_room = URIRef(w + "room_added")  # "room" is taken by the map
    assert (added_room, RDF.type, TCAR.Room) in g
    assert (URIRef(w + "robot"), TCAR.inRoom, added_room) in g
    assert set(g.objects(URIRef(w + "book_1"), TCAR.at)) == {URIRef(w + "floor")}


def test_converted_worlds_translate_into_facts(corpus):
    for cmd in corpus[::60]:
        world = world_from_command(cmd)
        assert world.violations() == [], cmd.id
        facts = {str(f) for f in world_facts(world)}
        ns = f"{HURIC_WORLDS}{cmd.id}#"
        assert any(f.startswith(f'isa("{ns}') and f.endswith(",robot)") for f in facts), cmd.id
        assert any(f.startswith("init(at_robot(") for f in facts), cmd.id
        for e in cmd.entities:
            assert f'label("{ns}{e.atom}","{e.lexical_references[0].replace("_", " ").lower()}")' in facts


def test_flagged_holders_hold_and_the_maps_me_is_the_speaker():
    mapping = type_map()
    # a device HuRIC flags as containing things can also hold them; an object never becomes a holder
    assert set(mapping.classes_of(entity("x", "Boiler", 0, 0, contain=True))) == {"Device", "Furniture"}
    assert mapping.classes_of(entity("x", "Radio", 0, 0)) == ("Device",)
    assert "Furniture" not in mapping.classes_of(entity("x", "Cup", 0, 0, contain=True))
    world = world_from_command(command([
        entity("kitchen_1", "Kitchen", 0, 0), entity("table_1", "Table", 1, 1, support=True),
        entity("anna_1", "Person", 5, 5, ["person", "anna"]), entity("me_1", "Person", 2, 2, ["person", "me"]),
    ], "t3"))
    g, w = world.graph, world.prefixes["w"]
    assert set(g.subjects(RDF.type, TCAR.Speaker)) == {URIRef(w + "me_1")}
    assert (URIRef(w + "speaker"), None, None) not in g  # no second speaker added
