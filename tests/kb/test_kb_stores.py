"""Worlds in stores: an on-disk Oxigraph store, and a real Oxigraph SPARQL server on loopback shared by two robots."""

import json
import shutil
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest
from rdflib import Literal, URIRef
from rdflib.compare import isomorphic

from tcar_asp.errors import InputError
from tcar_asp.kb.stores import import_world, open_store
from tcar_asp.kb.world import TCAR, load_world

pytest.importorskip("pyoxigraph")
pytest.importorskip("oxrdflib")

DATA = Path(__file__).resolve().parents[1] / "data" / "kb"
H = "https://w3id.org/tcar-asp/world/house#"


def h(name):
    return URIRef(H + name)


def test_oxigraph_store_keeps_the_world_across_openings(tmp_path):
    spec = f"oxigraph:{tmp_path / 'store'}"
    example = load_world(DATA / "example-world.ttl")
    world = import_world(example, spec)
    assert isomorphic(world.local_graph(), example.graph)
    assert world.prefixes["w"] == H
    assert f'isa("{H}user",person)' in {str(f) for f in world.facts()}
    world.apply_state((world.fluents() - {("current_state", (H + "tv", "off"))}) | {("current_state", (H + "tv", "on"))})
    world.save()
    world.close()
    again = load_world(store=spec)
    assert again.query(f"ASK {{ <{H}tv> tcar:state 'on' }}").askAnswer
    assert not again.query(f"ASK {{ <{H}tv> tcar:state 'off' }}").askAnswer
    assert again.query("SELECT ?p WHERE { w:mug tcar:at ?p }").bindings  # the prefixes came back too
    again.close()


def test_unknown_store_kind_is_an_input_error():
    with pytest.raises(InputError, match="oxigraph:DIR or sparql:URL"):
        load_world(store="mysql:localhost")
    with pytest.raises(InputError, match="not both"):
        load_world(DATA / "example-world.ttl", store="oxigraph:/tmp/x")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def endpoint(tmp_path):
    """A real Oxigraph server on a free loopback port, stopped at the end."""
    exe = shutil.which("oxigraph")
    if not exe:
        pytest.skip("the oxigraph server command is not installed")
    port = _free_port()
    server = subprocess.Popen([exe, "serve", "--location", str(tmp_path / "server"), "--bind", f"127.0.0.1:{port}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/query"
    try:
        for _ in range(100):
            try:
                urllib.request.urlopen(url + "?query=ASK%7B%7D", timeout=1).read()
                break
            except OSError:
                if server.poll() is not None:
                    pytest.skip("the oxigraph server did not start")
                time.sleep(0.05)
        yield url
    finally:
        server.terminate()
        server.wait(timeout=10)


def _remote_ask(url: str, ask: str) -> bool:
    data = ("PREFIX tcar: <https://w3id.org/tcar-asp/vocab#> " + ask).encode()
    req = urllib.request.Request(url, data=data, headers={"Content-Type": "application/sparql-query",
                                                          "Accept": "application/sparql-results+json"})
    return json.loads(urllib.request.urlopen(req, timeout=10).read())["boolean"]


def test_two_robots_share_one_world_on_a_sparql_endpoint(endpoint):
    spec = f"sparql:{endpoint}"
    import_world(load_world(DATA / "example-world.ttl"), spec)
    robot_a, robot_b = load_world(store=spec), load_world(store=spec)
    robot_a.observe([(h("keys"), TCAR.at, h("bookshelf"))])
    assert _remote_ask(endpoint, f"ASK {{ <{H}keys> tcar:at <{H}bookshelf> }}")
    assert not _remote_ask(endpoint, f"ASK {{ <{H}keys> tcar:at <{H}nightstand> }}")  # newer wins, on the server
    assert ("hasobject", (H + "bookshelf", H + "keys")) in robot_b.fluents()
    robot_b.apply_state((robot_b.fluents() - {("at_robot", (H + "hallway",))}) | {("at_robot", (H + "fridge",))})
    assert robot_a.query(f"ASK {{ <{H}robot> tcar:at <{H}fridge> ; tcar:inRoom <{H}kitchen> }}").askAnswer
    change = robot_a.update("DELETE { ?d tcar:state ?s } INSERT { ?d tcar:state 'on' } WHERE { ?d a tcar:Device ; tcar:state ?s }")
    assert change and _remote_ask(endpoint, f"ASK {{ <{H}lamp> tcar:state 'on' . <{H}tv> tcar:state 'on' }}")
    assert [row[0] for row in robot_b.query(f"SELECT ?s WHERE {{ <{H}tv> tcar:state ?s }}")] == [Literal("on")]


def test_unreachable_endpoint_is_one_line(tmp_path):
    with pytest.raises(InputError, match="cannot reach the SPARQL endpoint"):
        load_world(store=f"sparql:http://127.0.0.1:{_free_port()}/query")
