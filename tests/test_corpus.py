"""The importer and the bundled corpus copy: counts, spans, heads, maps, round trip."""

import gzip
import json
import subprocess
import sys
from pathlib import Path

import pytest

from tcar_asp.corpus import load_corpus
from tcar_asp.corpus.commands import corpus_stats
from tcar_asp.corpus.huric import read_hrc
from tcar_asp.corpus.store import write_corpus

HRC = """<?xml version="1.0" encoding="UTF-8"?>
<huricExample id="9001"><commands><command>
  <sentence>take the book from the table</sentence>
  <tokens>
    <token id="1" lemma="take" pos="VB" surface="take"/><token id="2" lemma="the" pos="DT" surface="the"/>
    <token id="3" lemma="book" pos="NN" surface="book"/><token id="4" lemma="from" pos="IN" surface="from"/>
    <token id="5" lemma="the" pos="DT" surface="the"/><token id="6" lemma="table" pos="NN" surface="table"/>
  </tokens>
  <dependencies><dep from="0" to="1" type="root"/><dep from="1" to="3" type="dobj"/></dependencies>
  <semantics><frames><frame name="Taking"><lexicalUnit><token id="1"/></lexicalUnit><frameElements>
    <frameElement type="Theme" semanticHead="3"><token id="2"/><token id="3"/></frameElement>
    <frameElement type="Source" semanticHead="6"><token id="4"/><token id="5"/><token id="6"/></frameElement>
  </frameElements></frame></frames></semantics>
</command></commands>
<semanticMap><entities><entity atom="book_1" type="Book"><attributes>
  <attribute name="contain_ability"><value>false</value></attribute>
  <attribute name="support_ability"><value>false</value></attribute>
  <attribute name="lexical_references"><value>book</value><value>novel</value></attribute>
</attributes><coordinate angle="0.0" x="1.0" y="2.0" z="0.0"/></entity></entities></semanticMap>
<lexicalGroundings><lexicalGrounding atom="book_1" tokenId="3"/></lexicalGroundings>
</huricExample>"""


@pytest.fixture(scope="module")
def corpus():
    return load_corpus()


def test_bundled_corpus_has_every_command_and_frame(corpus):
    stats = corpus_stats(corpus)
    assert stats["commands"] == 656
    assert stats["predicates"] == 762  # HuRIC's count of predicates (lexical units)
    assert stats["frames"] == 763  # command 3516: two Motion frames share one "go"
    assert stats["groups"]["Robocup"]["commands"] == 167
    assert stats["groups"]["Rockin1"]["commands"] == 116
    assert stats["groups"]["Rockin2"]["commands"] == 120
    assert len(stats["per_frame"]) == 18


def test_every_element_has_tokens_and_most_have_heads(corpus):
    elements = [e for c in corpus for f in c.frames for e in f.elements]
    assert len(elements) == 1330
    assert all(e.tokens for e in elements)
    # HuRIC 2.1 marks a semantic head on all but 11 elements; a few heads lie outside their span.
    assert sum(e.head is not None for e in elements) == 1319
    assert sum(e.head in e.tokens for e in elements if e.head is not None) > 0.98 * 1319


def test_semantic_maps_and_groundings_point_at_entities(corpus):
    groundings = [(c, g) for c in corpus for g in c.groundings]
    assert len(groundings) == 1528
    assert all(g.token in {t.id for t in c.tokens} for c, g in groundings)
    # Most point at a map entity; HuRIC also grounds some pronouns to atoms absent from the map.
    on_map = sum(g.atom in {e.atom for e in c.entities} for c, g in groundings)
    assert on_map == 1528 - 105


def test_read_hrc_reads_all_layers(tmp_path):
    path = tmp_path / "Mini" / "9001.hrc"
    path.parent.mkdir()
    path.write_text(HRC)
    (cmd,) = read_hrc(path)
    assert cmd.group == "Mini" and cmd.id == "9001"
    assert cmd.words == ["take", "the", "book", "from", "the", "table"]
    (frame,) = cmd.frames
    assert frame.name == "Taking" and frame.lexical_unit == [1]
    theme, source = frame.elements
    assert (theme.role, cmd.span_text(theme.tokens), theme.head) == ("Theme", "the book", 3)
    assert (source.role, cmd.span_text(source.tokens), source.head) == ("Source", "from the table", 6)
    (ent,) = cmd.entities
    assert ent.lexical_references == ["book", "novel"] and not ent.contain and (ent.x, ent.y) == (1.0, 2.0)
    assert [(g.atom, g.token) for g in cmd.groundings] == [("book_1", 3)]


def test_store_round_trip_is_lossless(tmp_path, corpus):
    out = tmp_path / "c.jsonl.gz"
    assert write_corpus(corpus[:20], out) == 20
    again = load_corpus(out)
    assert [c.to_record() for c in again] == [c.to_record() for c in corpus[:20]]
    with gzip.open(out, "rt") as fh:
        assert json.loads(fh.readline())["id"] == corpus[0].id


def test_import_command_recreates_the_corpus(tmp_path):
    src = tmp_path / "en" / "Mini"
    src.mkdir(parents=True)
    (src / "9001.hrc").write_text(HRC)
    out = tmp_path / "out.jsonl.gz"
    p = subprocess.run([sys.executable, "-m", "tcar_asp", "corpus", "import", str(tmp_path / "en"), "-o", str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "imported 1 commands" in p.stdout
    assert load_corpus(out)[0].sentence == "take the book from the table"


def test_import_of_a_missing_folder_is_one_line_exit_2(tmp_path):
    p = subprocess.run([sys.executable, "-m", "tcar_asp", "corpus", "import", str(tmp_path / "nope")],
                       capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr


def test_stats_command_prints_groups():
    p = subprocess.run([sys.executable, "-m", "tcar_asp", "corpus", "stats", "--json"], capture_output=True, text=True)
    assert p.returncode == 0
    assert json.loads(p.stdout)["groups"]["S4R"]["commands"] == 87
