"""``tcar-asp kb ...`` on real files: query (JSON results), update, show, observe, facts, from-huric."""

import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import rdflib
from rdflib.compare import isomorphic

from tcar_asp import cli, config
from tcar_asp.kb.semantic_map import find_command, world_from_command
from tcar_asp.kb.world import load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "kb"
H = "https://w3id.org/tcar-asp/world/house#"
AT_QUERY = "SELECT ?o ?p WHERE { ?o tcar:at ?p }"


@pytest.fixture
def world_file(tmp_path):
    path = tmp_path / "world.ttl"
    shutil.copy(DATA / "example-world.ttl", path)
    return path


def run(capsys, *args):
    code = cli.main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_query_json_is_the_w3c_results_format_with_seven_rows_as_a_real_process(world_file):
    p = subprocess.run([sys.executable, "-m", "tcar_asp.cli", "kb", "query", "--world", str(world_file),
                        AT_QUERY, "--json"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    assert data["head"]["vars"] == ["o", "p"]
    rows = data["results"]["bindings"]
    assert len(rows) == 7
    assert {"type": "uri", "value": H + "sofa"} in [r["p"] for r in rows]


def test_malformed_world_exits_2_with_one_line_naming_file_and_line(tmp_path):
    bad = tmp_path / "bad.ttl"
    bad.write_text("@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .\n<a:b> tcar:at <c:d> .\n<a:b> tcar:at \n")
    p = subprocess.run([sys.executable, "-m", "tcar_asp.cli", "kb", "show", "--world", str(bad)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in p.stderr
    assert f"{bad}:3" in lines[0]


def test_query_table_with_default_and_world_prefixes(capsys):
    code, out, _ = run(capsys, "kb", "query", "SELECT ?p WHERE { w:mug tcar:at ?p }")
    assert code == 0 and out.splitlines() == ["?p", "w:kitchen_table"]


def test_query_from_file_and_stdin(capsys, tmp_path, monkeypatch, world_file):
    rq = tmp_path / "q.rq"
    rq.write_text("ASK { ?x a tcar:Speaker }")
    assert run(capsys, "kb", "query", "--world", str(world_file), f"@{rq}")[1].strip() == "true"
    monkeypatch.setattr(sys, "stdin", io.StringIO(AT_QUERY))
    code, out, _ = run(capsys, "kb", "query", "--world", str(world_file), "-", "--json")
    assert code == 0 and len(json.loads(out)["results"]["bindings"]) == 7


def test_query_refuses_an_update_and_points_to_kb_update(capsys, world_file):
    code, _, err = run(capsys, "kb", "query", "--world", str(world_file), f"INSERT DATA {{ <{H}a> <{H}b> <{H}c> }}")
    assert code == 2 and "kb update" in err and len(err.strip().splitlines()) == 1


def test_bad_query_is_one_line(capsys):
    code, _, err = run(capsys, "kb", "query", "SELEC ?x WHERE {}")
    assert code == 2 and err.startswith("tcar-asp: bad SPARQL") and len(err.strip().splitlines()) == 1


def test_a_bad_update_is_told_where_it_stops_parsing_not_that_a_query_was_expected(capsys, world_file):
    before = world_file.read_bytes()
    good = f"INSERT DATA {{ <{H}a> <{H}b> <{H}c> }}; "
    code, _, err = run(capsys, "kb", "update", "--world", str(world_file), good + "DELETE WHERE { ?x ?y }")
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "SPARQL Update" in err and f"column {len(good) + 1} " in err and "'DELETE WHERE" in err
    assert "Select" not in err
    assert world_file.read_bytes() == before


def test_writes_without_a_world_are_refused(capsys, tmp_path):
    bundled = config.default_world().read_bytes()
    facts = tmp_path / "seen.ttl"
    facts.write_text(f"<{H}keys> <https://w3id.org/tcar-asp/vocab#at> <{H}sofa> .\n")
    for args in (["kb", "update", f"INSERT DATA {{ <{H}keys> tcar:at <{H}sofa> }}"], ["kb", "observe", str(facts)]):
        code, _, err = run(capsys, *args)
        assert code == 2 and "bundled default world" in err and len(err.strip().splitlines()) == 1
    assert config.default_world().read_bytes() == bundled


def test_update_writes_the_file_under_the_laws(capsys, world_file):
    code, out, _ = run(capsys, "kb", "update", "--world", str(world_file), f"INSERT DATA {{ <{H}keys> tcar:at <{H}sofa> }}")
    assert code == 0 and "1 facts added, 1 removed" in out
    assert load_world(world_file).query(f"SELECT ?p WHERE {{ <{H}keys> tcar:at ?p }}").bindings == [
        {rdflib.Variable("p"): rdflib.URIRef(H + "sofa")}]


def test_update_refuses_a_query(capsys, world_file):
    code, _, err = run(capsys, "kb", "update", "--world", str(world_file), AT_QUERY)
    assert code == 2 and "kb query" in err


def test_observe_wins_and_bad_facts_file_is_one_line(capsys, world_file, tmp_path):
    seen = tmp_path / "seen.ttl"
    seen.write_text(f"@prefix tcar: <https://w3id.org/tcar-asp/vocab#> .\n<{H}robot> tcar:at <{H}fridge> .\n")
    code, out, _ = run(capsys, "kb", "observe", "--world", str(world_file), str(seen))
    assert code == 0
    world = load_world(world_file)
    assert world.query(f"ASK {{ <{H}robot> tcar:at <{H}fridge> ; tcar:inRoom <{H}kitchen> }}").askAnswer
    seen.write_text("this is not turtle\n")
    code, _, err = run(capsys, "kb", "observe", "--world", str(world_file), str(seen))
    assert code == 2 and str(seen) in err and len(err.strip().splitlines()) == 1


def test_show_summarises_rooms_places_and_states(capsys):
    code, out, _ = run(capsys, "kb", "show")
    assert code == 0
    assert "Rooms: bathroom, bedroom, dining room, hallway, kitchen, living room" in out
    assert "  fridge [closed]: coke, juice, milk, yogurt" in out
    assert "Robot: at hallway, holding nothing" in out
    assert "Bob at dining table in dining room, holding newspaper" in out


def test_facts_prints_asp_facts(capsys, world_file):
    code, out, _ = run(capsys, "kb", "facts", "--world", str(world_file))
    assert code == 0 and f'isa("{H}user",person).' in out.splitlines()


def test_from_huric_writes_the_converted_world(capsys, tmp_path):
    command = find_command("3483")
    target = tmp_path / "3483.ttl"
    code, _, _ = run(capsys, "kb", "from-huric", "3483", "-o", str(target))
    assert code == 0
    assert isomorphic(rdflib.Graph().parse(target), world_from_command(command).graph)
    code, _, err = run(capsys, "kb", "from-huric", "no-such-id")
    assert code == 2 and "no-such-id" in err
