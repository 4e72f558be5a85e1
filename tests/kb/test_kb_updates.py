"""World laws (kb/laws), updates where the newer fact wins, observations, and the planner's write-back."""

import shutil
from pathlib import Path

import pytest
import rdflib
from rdflib import Literal, URIRef
from rdflib.compare import isomorphic

from tcar_asp import config
from tcar_asp.errors import InputError
from tcar_asp.kb import view as view_module
from tcar_asp.kb.laws import laws, settle
from tcar_asp.kb.world import TCAR, load_world, read_graph

DATA = Path(__file__).resolve().parents[1] / "data" / "kb"
H = "https://w3id.org/tcar-asp/world/house#"


def h(name: str) -> URIRef:
    return URIRef(H + name)


@pytest.fixture(params=["pyoxigraph", "rdflib"])
def world(request, monkeypatch, tmp_path):
    """A writable copy of the example world, with either query engine."""
    if request.param == "pyoxigraph":
        pytest.importorskip("pyoxigraph")
    else:
        monkeypatch.setattr(view_module, "ox", None)
    path = tmp_path / "world.ttl"
    shutil.copy(DATA / "example-world.ttl", path)
    return load_world(path)


def objects(world, s, p):
    return set(world.graph.objects(s, p))


def test_a_newer_place_replaces_the_old_one(world):
    change = world.add_facts([(h("keys"), TCAR.at, h("bookshelf"))])
    assert objects(world, h("keys"), TCAR.at) == {h("bookshelf")}
    assert change.removed == {(h("keys"), TCAR.at, h("nightstand"))}


def test_robot_at_furniture_moves_its_room_along(world):
    world.add_facts([(h("robot"), TCAR.at, h("fridge"))])
    assert objects(world, h("robot"), TCAR.at) == {h("fridge")}
    assert objects(world, h("robot"), TCAR.inRoom) == {h("kitchen")}


def test_robot_seen_in_another_room_is_next_to_that_room(world):
    world.add_facts([(h("robot"), TCAR.inRoom, h("bedroom"))])
    assert objects(world, h("robot"), TCAR.inRoom) == {h("bedroom")}
    assert objects(world, h("robot"), TCAR.at) == {h("bedroom")}


def test_an_object_in_a_hand_leaves_its_place_and_other_hands(world):
    world.add_facts([(h("robot"), TCAR.holds, h("mug"))])
    assert objects(world, h("mug"), TCAR.at) == set()
    world.add_facts([(h("alice"), TCAR.holds, h("mug"))])
    assert (h("robot"), TCAR.holds, h("mug")) not in world.graph
    assert (h("alice"), TCAR.holds, h("mug")) in world.graph
    world.add_facts([(h("mug"), TCAR.at, h("counter"))])
    assert (h("alice"), TCAR.holds, h("mug")) not in world.graph


def test_one_state_each(world):
    world.add_facts([(h("tv"), TCAR.state, Literal("on"))])
    assert objects(world, h("tv"), TCAR.state) == {Literal("on")}


def test_contradicting_new_facts_are_refused_and_nothing_changes(world):
    before = set(world.graph)
    with pytest.raises(InputError, match="contradict each other"):
        world.add_facts([(h("mug"), TCAR.at, h("sofa")), (h("mug"), TCAR.at, h("counter"))])
    with pytest.raises(InputError, match="contradict each other"):  # sofa is in the living room
        world.add_facts([(h("robot"), TCAR.at, h("sofa")), (h("robot"), TCAR.inRoom, h("bedroom"))])
    assert set(world.graph) == before
    world.add_facts([(h("mug"), TCAR.at, h("sofa"))])  # the world still works afterwards
    assert objects(world, h("mug"), TCAR.at) == {h("sofa")}


def test_unrelated_facts_are_just_added(world):
    change = world.add_facts([(h("umbrella"), rdflib.RDF.type, TCAR.Object), (h("umbrella"), TCAR.at, h("counter"))])
    assert len(change.added) == 2 and not change.removed


def test_observation_wins_over_what_the_planner_predicted(world, tmp_path):
    predicted = {f for f in world.fluents() if f != ("hasobject", (H + "coffee_table", H + "book"))}
    predicted.add(("holds", (H + "book",)))
    world.apply_state(predicted)
    seen = tmp_path / "seen.ttl"
    seen.write_text(f"@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .\n<{H}book> tcar:at <{H}sofa> .\n")
    facts, _ = read_graph(seen)
    world.observe(facts)
    assert (h("robot"), TCAR.holds, h("book")) not in world.graph
    assert objects(world, h("book"), TCAR.at) == {h("sofa")}


def test_sparql_update_goes_through_the_laws(world):
    change = world.update(f"INSERT DATA {{ <{H}coke> tcar:at <{H}counter> }}")
    assert objects(world, h("coke"), TCAR.at) == {h("counter")}
    assert (h("coke"), TCAR.at, h("fridge")) in change.removed
    world.update("DELETE { ?d tcar:state ?s } INSERT { ?d tcar:state 'open' } WHERE { ?d a tcar:Container ; tcar:state ?s }")
    assert objects(world, h("fridge"), TCAR.state) == {Literal("open")}
    world.update("INSERT DATA { w:mug tcar:at w:sofa }")  # the world's own prefixes are known
    assert objects(world, h("mug"), TCAR.at) == {h("sofa")}


def test_bad_update_is_an_input_error(world):
    with pytest.raises(InputError, match="bad SPARQL"):
        world.update("INSERT NONSENSE")


# --- the planner's write-back ---------------------------------------------------------------

def planned(world, drop=(), add=()):
    state = set(world.fluents()) - set(drop)
    return state | set(add)


def test_apply_state_writes_only_the_differences(world):
    final = planned(world,
                    drop=[("at_robot", (H + "hallway",)), ("hasobject", (H + "kitchen_table", H + "mug")),
                          ("current_state", (H + "tv", "off"))],
                    add=[("at_robot", (H + "sofa",)), ("hasobject", (H + "user", H + "mug")),
                         ("current_state", (H + "tv", "on"))])
    change = world.apply_state(final)
    assert world.fluents() == final and world.violations() == []
    assert change.added == {(h("robot"), TCAR.at, h("sofa")), (h("robot"), TCAR.inRoom, h("living_room")),
                            (h("user"), TCAR.holds, h("mug")), (h("tv"), TCAR.state, Literal("on"))}
    assert change.removed == {(h("robot"), TCAR.at, h("hallway")), (h("robot"), TCAR.inRoom, h("hallway")),
                              (h("mug"), TCAR.at, h("kitchen_table")), (h("tv"), TCAR.state, Literal("off"))}


def test_apply_state_of_the_same_state_changes_nothing(world):
    assert not world.apply_state(world.fluents())


def test_robot_holding_then_putting_down(world):
    world.apply_state(planned(world, drop=[("hasobject", (H + "kitchen_table", H + "mug"))],
                              add=[("holds", (H + "mug",))]))
    assert (h("robot"), TCAR.holds, h("mug")) in world.graph and objects(world, h("mug"), TCAR.at) == set()
    world.apply_state(planned(world, drop=[("holds", (H + "mug",))],
                              add=[("hasobject", (H + "bookshelf", H + "mug"))]))
    assert objects(world, h("mug"), TCAR.at) == {h("bookshelf")}
    assert (h("robot"), TCAR.holds, None) not in world.graph


def test_apply_state_ignores_fluents_the_world_does_not_record(world):
    final = planned(world, add=[("near_device", (H + "tv",))])
    assert not world.apply_state(final)


def test_apply_state_accepts_clingo_symbols(world):
    import clingo
    final = {clingo.Function("init", [clingo.Function(n, [clingo.String(a) for a in args])])
             for n, args in world.fluents()}
    assert not world.apply_state(final)


def test_apply_state_refuses_a_non_iri_and_contradictions(world):
    with pytest.raises(InputError, match="must be an IRI"):
        world.apply_state(planned(world, add=[("at_robot", ("the sofa",))]))
    before = set(world.graph)
    with pytest.raises(InputError, match="breaks the world laws.*hasobject"):  # the mug at two places
        world.apply_state(planned(world, add=[("hasobject", (H + "sofa", H + "mug"))]))
    assert set(world.graph) == before


def test_commit_round_trip_through_the_file(world):
    world.apply_state(planned(world, drop=[("hasobject", (H + "fridge", H + "coke"))],
                              add=[("hasobject", (H + "user", H + "coke"))]))
    world.save()
    again = load_world(world.path)
    assert isomorphic(again.graph, world.graph)
    assert again.query(f"ASK {{ <{H}user> tcar:holds <{H}coke> }}").askAnswer
    assert "\n@prefix w: <https://w3id.org/tcar-asp/world/house#>" in "\n" + world.path.read_text()


def test_copy_is_independent_and_has_no_file(world):
    what_if = world.copy()
    what_if.add_facts([(h("keys"), TCAR.at, h("sofa"))])
    assert objects(world, h("keys"), TCAR.at) == {h("nightstand")}
    assert what_if.path is None
    with pytest.raises(InputError, match="no file"):
        what_if.save()


def test_laws_are_files(tmp_path, world):
    folder = tmp_path / "laws"
    shutil.copytree(config.kb_dir() / "laws", folder)
    (folder / "one_state.rq").unlink()  # without this law, states pile up
    view = world.view()
    settle(view, [], [(h("tv"), TCAR.state, Literal("on"))], laws(folder))
    assert len(view.select(f"SELECT ?s WHERE {{ <{H}tv> tcar:state ?s }}")[1]) == 2
    assert {law.name for law in laws()} >= {"one_place", "one_hand", "one_state", "one_room", "room_of_place"}
