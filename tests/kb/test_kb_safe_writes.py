"""Atomic world writes: a writer killed at any moment leaves the old world or the new one, never a torn file."""

import os
import random
import select
import shutil
import signal
import stat
import time
from pathlib import Path

import pytest
import rdflib
from rdflib import Literal, URIRef
from rdflib.compare import isomorphic

from tcar_asp.atomic import write_atomic
from tcar_asp.kb.world import TCAR, load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "kb"
H = "https://w3id.org/tcar-asp/world/house#"
KILLS = 16


def bigger(world, n: int):
    """``world`` with ``n`` more objects, so one save takes long enough to be interrupted mid-write."""
    other = world.copy()
    other.path = world.path
    for i in range(n):
        thing = URIRef(f"{H}thing{i}")
        other.graph.add((thing, rdflib.RDF.type, TCAR.Object))
        other.graph.add((thing, rdflib.RDFS.label, Literal(f"thing number {i}")))
        other.graph.add((thing, TCAR.at, URIRef(H + "counter")))
    return other


@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs fork")
def test_a_writer_killed_at_random_moments_leaves_the_old_or_the_new_world(tmp_path):
    path = tmp_path / "world.ttl"
    shutil.copy(DATA / "example-world.ttl", path)
    old = load_world(path)
    new = bigger(old, 40)
    rng = random.Random(20240613)
    seen = {"old": 0, "new": 0}
    for _ in range(KILLS):
        ready, told = os.pipe()
        pid = os.fork()
        if pid == 0:  # the writer: save the two worlds in turn until killed
            try:
                os.close(ready)
                new.save()
                os.write(told, b"!")  # one whole save done: from here on every moment is mid-cycle
                while True:
                    old.save()
                    new.save()
            finally:
                os._exit(0)
        os.close(told)
        assert select.select([ready], [], [], 30)[0], "the writer did not start"
        os.close(ready)
        time.sleep(rng.uniform(0.0, 0.08))  # a few save cycles
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        on_disk = rdflib.Graph().parse(path, format="turtle")  # always parses
        if isomorphic(on_disk, old.graph):
            seen["old"] += 1
        else:
            assert isomorphic(on_disk, new.graph), "the file holds neither the old nor the new world"
            seen["new"] += 1
    assert seen["new"] > 0, seen  # the writer really was writing when it died


def test_save_keeps_the_file_mode_and_every_prefix(tmp_path):
    path = tmp_path / "world.ttl"
    path.write_text("@prefix ex: <http://example.org/unused#> .\n" + (DATA / "example-world.ttl").read_text())
    os.chmod(path, 0o640)
    world = load_world(path)
    world.add_facts([(URIRef(H + "keys"), TCAR.at, URIRef(H + "sofa"))])
    world.save()
    assert stat.S_IMODE(path.stat().st_mode) == 0o640
    text = path.read_text()
    for prefix in ("ex", "w", "tcar", "rdfs", "skos"):
        assert f"@prefix {prefix}: " in text, prefix
    assert "w:keys" in text  # the world's own prefix is used, not a made-up one
    assert sorted(p.name for p in tmp_path.iterdir()) == ["world.ttl", "world.ttl.bak"]  # no temporary file


def test_the_file_a_save_replaces_is_kept_with_its_comments(tmp_path):
    path = tmp_path / "world.ttl"
    mine = "# my house, drawn by hand\n" + (DATA / "example-world.ttl").read_text()
    path.write_text(mine)
    world = load_world(path)
    world.add_facts([(URIRef(H + "keys"), TCAR.at, URIRef(H + "sofa"))])
    world.save()
    assert "# my house" not in path.read_text()  # the graph has no comments ...
    assert (tmp_path / "world.ttl.bak").read_text() == mine  # ... the file they were in is kept
    world.add_facts([(URIRef(H + "keys"), TCAR.at, URIRef(H + "nightstand"))])
    committed = path.read_text()
    world.save()
    assert (tmp_path / "world.ttl.bak").read_text() == committed  # one generation
    backup = (tmp_path / "world.ttl.bak").stat().st_mtime_ns
    world.save()  # the same bytes again: the backup is left as it was
    assert (tmp_path / "world.ttl.bak").stat().st_mtime_ns == backup


def test_write_atomic_creates_a_file_and_reports_errors(tmp_path):
    target = tmp_path / "new.ttl"
    write_atomic(target, b"<a:b> <a:c> <a:d> .\n")
    assert target.read_bytes() == b"<a:b> <a:c> <a:d> .\n"
    from tcar_asp.errors import InputError
    with pytest.raises(InputError, match="cannot write"):
        write_atomic(tmp_path / "no" / "such" / "dir.ttl", b"x")


def test_saving_never_writes_the_vocabulary_into_the_world(tmp_path):
    path = tmp_path / "world.ttl"
    shutil.copy(DATA / "example-world.ttl", path)
    world = load_world(path)
    world.facts()
    world.apply_state((world.fluents() - {("hasobject", (H + "nightstand", H + "keys"))}) | {("holds", (H + "keys",))})
    world.save()
    saved = rdflib.Graph().parse(path)
    assert (None, rdflib.RDFS.subClassOf, None) not in saved
    assert (TCAR.Robot, None, None) not in saved
