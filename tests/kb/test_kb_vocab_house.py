"""The vocabulary (kb/vocab.ttl) and the bundled house (kb/worlds/house.ttl): the contract's terms, the example kept."""

from pathlib import Path

import pytest
import rdflib
from rdflib import OWL, RDF, RDFS
from rdflib.compare import to_isomorphic

from tcar_asp import config
from tcar_asp.errors import InputError
from tcar_asp.kb.world import TCAR, load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "kb"
CLASSES = ["Robot", "Person", "Speaker", "Room", "Furniture", "Openable", "Container", "Device", "Object"]
PROPERTIES = ["inRoom", "at", "holds", "state", "connectedTo"]
ASK = "PREFIX tcar: <https://w3id.org/tcar-asp/vocab#> "


@pytest.fixture(scope="module")
def vocab():
    g = rdflib.Graph()
    g.parse(config.kb_dir() / "vocab.ttl")
    return g


@pytest.fixture(scope="module")
def house():
    return load_world()


def test_vocabulary_declares_every_contract_term_with_label_and_comment(vocab):
    for name in CLASSES:
        assert (TCAR[name], RDF.type, RDFS.Class) in vocab, name
    for name in PROPERTIES:
        assert (TCAR[name], RDF.type, RDF.Property) in vocab, name
    for name in CLASSES + PROPERTIES:
        assert vocab.value(TCAR[name], RDFS.label), name
        assert vocab.value(TCAR[name], RDFS.comment), name


def test_vocabulary_subclass_axioms_and_symmetry(vocab):
    assert (TCAR.Speaker, RDFS.subClassOf, TCAR.Person) in vocab
    assert (TCAR.Container, RDFS.subClassOf, TCAR.Furniture) in vocab
    assert (TCAR.Container, RDFS.subClassOf, TCAR.Openable) in vocab
    assert (TCAR.connectedTo, RDF.type, OWL.SymmetricProperty) in vocab


def test_house_keeps_every_fact_of_the_example_world(house):
    example = rdflib.Graph().parse(DATA / "example-world.ttl")
    missing = set(example) - set(house.graph)
    assert not missing, sorted(missing)[:3]


def test_house_is_big_enough(house):
    def count(cls):
        return len(house.query(f"SELECT DISTINCT ?e WHERE {{ ?e a tcar:{cls} }}"))
    assert count("Room") >= 5
    assert count("Object") >= 30
    assert count("Container") >= 3
    assert count("Device") >= 3
    assert count("Person") + count("Speaker") >= 3
    assert count("Robot") == 1 and count("Speaker") == 1


def test_house_has_a_which_mug_case(house):
    rows = house.query("""SELECT DISTINCT ?m ?place WHERE {
        ?m a tcar:Object ; tcar:at ?place . { ?m rdfs:label "mug" } UNION { ?m skos:altLabel "mug" } }""")
    places = {str(p) for _, p in rows}
    assert len(rows) >= 3 and len(places) >= 3


def test_every_room_of_the_house_is_reachable_from_the_hallway(house):
    reach = house.query("""SELECT DISTINCT ?r WHERE { ?r a tcar:Room .
        <https://w3id.org/tcar-asp/world/house#hallway> (tcar:connectedTo|^tcar:connectedTo)* ?r }""")
    rooms = house.query("SELECT ?r WHERE { ?r a tcar:Room }")
    assert len(reach) == len(rooms)


LAWS = {  # name: a SPARQL ASK that is true when the law is broken
    "object at two places": "ASK { ?o tcar:at ?a, ?b FILTER(?a != ?b) }",
    "object placed and held": "ASK { ?o tcar:at ?a . ?h tcar:holds ?o }",
    "object in two hands": "ASK { ?h tcar:holds ?o . ?k tcar:holds ?o FILTER(?h != ?k) }",
    "two states": "ASK { ?d tcar:state ?a, ?b FILTER(?a != ?b) }",
    "two rooms": "ASK { ?d tcar:inRoom ?a, ?b FILTER(?a != ?b) }",
    "robot's room is not its place's room": "ASK { ?r a tcar:Robot ; tcar:at ?p ; tcar:inRoom ?room . "
                                            "?p tcar:inRoom ?other FILTER(?other != ?room) }",
}


def broken_laws(graph: rdflib.Graph) -> list[str]:
    return [name for name, ask in LAWS.items() if graph.query(ASK + ask).askAnswer]


def test_house_keeps_the_laws(house):
    assert broken_laws(house.graph) == []
    assert house.violations() == []  # the same, by the declared laws (kb/laws)


def test_declared_laws_find_a_broken_world(tmp_path):
    path = tmp_path / "broken.ttl"
    path.write_text((DATA / "example-world.ttl").read_text() + "\nw:mug tcar:at w:sofa .\nw:robot tcar:inRoom w:kitchen .\n")
    found = load_world(path).violations()
    assert "contradicted: 'mug at sofa' (law one_place)" in found
    assert any("robot inRoom" in f for f in found)


def test_every_furniture_device_and_openable_is_in_a_room(house):
    rows = house.query("""SELECT ?e WHERE { VALUES ?c { tcar:Furniture tcar:Container tcar:Device tcar:Openable }
        ?e a ?c FILTER NOT EXISTS { ?e tcar:inRoom ?r } }""")
    assert len(rows) == 0


def test_bundled_world_is_read_only(house, tmp_path):
    assert house.read_only and not house.writable
    with pytest.raises(InputError, match="never modified"):
        house.save()
    house.save(tmp_path / "mine.ttl")  # a copy elsewhere is fine
    assert to_isomorphic(load_world(tmp_path / "mine.ttl").graph) == to_isomorphic(house.graph)


def test_malformed_world_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.ttl"
    bad.write_text("@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .\n\n<a:b> tcar:at <c:d> ;\n  tcar:at \"x\" \"y\" .\n")
    with pytest.raises(InputError) as err:
        load_world(bad)
    message = str(err.value)
    assert message.startswith(f"{bad}:4:") and "\n" not in message


def test_missing_world_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="no such world file"):
        load_world(tmp_path / "nowhere.ttl")
