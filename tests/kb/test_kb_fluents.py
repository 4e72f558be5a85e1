"""The declared RDF -> fluent translation (kb/fluents/*.rq) on real graphs, with both query engines."""

import shutil
from pathlib import Path

import clingo
import pytest
import rdflib

from tcar_asp import config
from tcar_asp.kb import view as view_module
from tcar_asp.kb.fluents import mappings, world_facts, world_fluents
from tcar_asp.kb.world import TCAR, World, load_world, new_graph

DATA = Path(__file__).resolve().parents[1] / "data" / "kb"
H = "https://w3id.org/tcar-asp/world/house#"


def facts_of(world, directory=None) -> set[str]:
    return {str(f) for f in world_facts(world, directory)}


@pytest.fixture
def example():
    return load_world(DATA / "example-world.ttl")


@pytest.fixture(params=["pyoxigraph", "rdflib"])
def engine(request, monkeypatch):
    """Run a test with the fast engine and with rdflib alone: the same files must give the same facts."""
    if request.param == "pyoxigraph":
        pytest.importorskip("pyoxigraph")
    else:
        monkeypatch.setattr(view_module, "ox", None)
    return request.param


def test_isa_is_closed_under_the_vocabulary_without_it_in_the_world(example, engine):
    facts = facts_of(example)
    assert f'isa("{H}user",speaker)' in facts and f'isa("{H}user",person)' in facts
    for cls in ("container", "furniture", "openable"):
        assert f'isa("{H}fridge",{cls})' in facts
    assert not any("rdf-schema" in f or "subClassOf" in f for f in facts)
    assert (None, rdflib.RDFS.subClassOf, None) not in example.graph  # the vocabulary stayed out of the world


def test_a_worlds_own_named_classes_are_classes_with_their_words(engine):
    """A world's subclass of the vocabulary's (house:Drink of tcar:Object) with a name: isa/2 of it and class_word/2
    of its names, which the rules read as words for every one of it ("bring me a drink"); the vocabulary's
    classes keep their words in rules/language.lp, and an unnamed class of a world's own stays out."""
    world = load_world(config.kb_dir() / "worlds" / "house.ttl")
    world.graph.add((rdflib.URIRef(H + "Unnamed"), rdflib.RDF.type, rdflib.RDFS.Class))
    world.graph.add((rdflib.URIRef(H + "Unnamed"), rdflib.RDFS.subClassOf, TCAR.Object))
    world.graph.add((rdflib.URIRef(H + "milk"), rdflib.RDF.type, rdflib.URIRef(H + "Unnamed")))
    facts = facts_of(world)
    assert {f'isa("{H}milk",drink)', f'isa("{H}milk",object)', 'class_word("drink",drink)',
            'class_word("beverage",drink)', 'class_word("food",food)'} <= facts
    assert f'isa("{H}milk",unnamed)' not in facts
    assert not any(f.startswith("class_word(") and f.endswith(",object)") for f in facts)


def test_example_world_fluents(example, engine):
    facts = facts_of(example)
    expected = {
        f'init(at_robot("{H}hallway"))',
        f'init(hasobject("{H}kitchen_table","{H}mug"))',
        f'init(hasobject("{H}fridge","{H}coke"))',
        f'init(current_state("{H}tv","off"))',
        f'init(current_state("{H}bedroom_door","open"))',
        f'person_at("{H}user","{H}sofa")',
        f'in_room("{H}fridge","{H}kitchen")',
        f'connected("{H}kitchen","{H}hallway")',
        f'connected("{H}hallway","{H}kitchen")',
        f'label("{H}alice","alice")',
        f'label("{H}living_room","lounge")',
    }
    assert expected <= facts
    assert sum(f.startswith("init(hasobject(") for f in facts) == 5  # five objects, nobody holds one
    assert not any(f.startswith("init(holds(") for f in facts)


def test_no_vocabulary_labels_leak_into_the_facts(example, engine):
    assert not any("vocab#" in f for f in facts_of(example) if f.startswith("label("))


def test_a_person_holding_something_gives_hasobject_person(example, engine):
    example.graph.add((rdflib.URIRef(H + "user"), TCAR.holds, rdflib.URIRef(H + "keys")))
    example.graph.remove((rdflib.URIRef(H + "keys"), TCAR.at, None))
    assert f'init(hasobject("{H}user","{H}keys"))' in facts_of(example)


def test_both_engines_give_the_same_facts_on_the_house(monkeypatch):
    pytest.importorskip("pyoxigraph")
    fast = facts_of(load_world())
    monkeypatch.setattr(view_module, "ox", None)
    assert facts_of(load_world()) == fast


def test_facts_are_clingo_symbols_the_program_can_ground(example):
    ctl = clingo.Control(["--warn=none"])
    with ctl.backend() as backend:
        for fact in world_facts(example):
            backend.add_rule([backend.add_atom(fact)])
    ctl.add("base", [], "speaker(E) :- isa(E, speaker). #show speaker/1.")
    ctl.ground([("base", [])])
    shown = []
    ctl.solve(on_model=lambda m: shown.extend(map(str, m.symbols(shown=True))))
    assert shown == [f'speaker("{H}user")']


CHARGE = """#@ kind: fluent
#@ literal: ?level
#@ add:
#@    CONSTRUCT { ?r ex:charge ?level } WHERE { ?c rdfs:subClassOf* tcar:Robot . ?r a ?c }
#@ remove:
#@    CONSTRUCT { ?r ex:charge ?level } WHERE { ?c rdfs:subClassOf* tcar:Robot . ?r a ?c }
PREFIX ex: <https://example.org/>
SELECT ?level WHERE { ?c rdfs:subClassOf* tcar:Robot . ?r a ?c ; ex:charge ?level }
"""


def test_a_new_fluent_is_one_file_and_no_python(tmp_path, example, monkeypatch):
    """The user guide's example: a new property read into a fluent and written back."""
    folder = tmp_path / "fluents"
    shutil.copytree(config.kb_dir() / "fluents", folder)
    (folder / "charge.rq").write_text(CHARGE)
    charge = rdflib.URIRef("https://example.org/charge")
    example.graph.add((rdflib.URIRef(H + "robot"), charge, rdflib.Literal("80")))
    assert 'init(charge("80"))' in facts_of(example, folder)
    from tcar_asp.kb import fluents as fluents_module
    real = fluents_module.mappings
    monkeypatch.setattr(fluents_module, "mappings", lambda directory=None: real(directory or folder))
    state = (world_fluents(example) - {("charge", ("80",))}) | {("charge", ("35",))}
    example.apply_state(state)
    assert set(example.graph.objects(rdflib.URIRef(H + "robot"), charge)) == {rdflib.Literal("35")}


def test_world_fluents_are_what_apply_state_takes(example):
    fluents = world_fluents(example)
    assert ("at_robot", (H + "hallway",)) in fluents
    assert ("current_state", (H + "lamp", "on")) in fluents
    assert all(isinstance(a, str) for _, args in fluents for a in args)


def test_facts_follow_changes_of_the_graph(example):
    before = facts_of(example)
    example.graph.set((rdflib.URIRef(H + "tv"), TCAR.state, rdflib.Literal("on")))
    after = facts_of(example)
    assert f'init(current_state("{H}tv","on"))' in after - before


def test_plain_rdflib_graphs_work_too():
    graph = rdflib.Graph()  # not the counting store: no caching, same answers
    graph.parse(DATA / "example-world.ttl")
    world = World(graph)
    assert f'isa("{H}user",person)' in facts_of(world)


def test_every_mapping_declares_its_kind_and_fluents_can_be_written_back():
    kinds = {m.name: m.kind for m in mappings()}
    assert {"isa", "label", "in_room", "connected", "person_at"} <= {n for n, k in kinds.items() if k == "static"}
    for mp in mappings():
        if mp.kind == "fluent":
            assert mp.add and mp.remove, mp.path


def test_empty_world_gives_no_facts():
    assert world_facts(World(new_graph())) == []


@pytest.mark.parametrize("text", ['a "quoted" word', "back\\slash", "two\nlines", "période ☕", "", "x. :- #show p."])
def test_the_fast_symbol_builder_makes_what_clingo_makes(text):
    from tcar_asp.kb.fluents import _Builder

    build = _Builder()
    arg = build.string(text)
    assert arg == clingo.String(text) and arg.string == text
    made = build.function("label", [build.function("mug", ()), arg, clingo.Number(-3)])
    assert made == clingo.Function("label", [clingo.Function("mug"), clingo.String(text), clingo.Number(-3)])
    assert build.function("f", [arg] * 20) == clingo.Function("f", [clingo.String(text)] * 20)  # beyond its buffer


def test_a_world_label_full_of_asp_syntax_is_a_string_fact(engine):
    g = new_graph()
    thing = rdflib.URIRef(H + "odd")
    g.add((thing, rdflib.RDF.type, TCAR.Object))
    g.add((thing, rdflib.RDFS.label, rdflib.Literal('a "b". :- c\\')))
    facts = set(world_facts(World(g, None, {})))
    assert clingo.Function("name", [clingo.String(H + "odd"), clingo.String('a "b". :- c\\')]) in facts


def test_labels_with_escapes_reach_the_facts_unchanged(engine):
    """The fast engine gets plain literals as N-Triples text written by the project: escapes must hold."""
    odd = ['say "hi"', "back\\slash", "two\nlines", "cr\rhere", "tab\there", "período ☕ 𝄞"]
    g = new_graph()
    for n, text in enumerate(odd):
        g.add((rdflib.URIRef(f"{H}o{n}"), rdflib.RDF.type, TCAR.Object))
        g.add((rdflib.URIRef(f"{H}o{n}"), rdflib.RDFS.label, rdflib.Literal(text)))
    facts = set(world_facts(World(g, None, {})))
    for n, text in enumerate(odd):
        assert clingo.Function("name", [clingo.String(f"{H}o{n}"), clingo.String(text.lower())]) in facts
