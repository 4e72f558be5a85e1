"""``tcar-asp eval dialogue``: the paper's two instruction sets, tcar's strategy against WordNet."""

from __future__ import annotations

import json

from tcar_asp import cli
from tcar_asp.dialogue import wordnet_baseline
from tcar_asp.corpus import load_corpus
from tcar_asp.dialogue.evaluate import evoked_by, load_sets


def test_eval_dialogue_json_and_plot(parser, capsys, tmp_path):
    png = tmp_path / "dialogue.png"
    capsys.readouterr()
    assert cli.main(["eval", "dialogue", "--json", "--plot", str(png)]) == 0
    results = json.loads(capsys.readouterr().out)
    sets = load_sets()
    for name in ("novel", "ambiguous"):
        r = results[name]
        rows = r["per_instruction"]
        assert [row["instruction"] for row in rows] == [i.instruction for i in sets[name]]
        for suffix in ("", "_always_verify"):
            assert r[f"tcar_questions{suffix}"] == sum(row[f"tcar_questions{suffix}"] for row in rows)
            resolved = "resolved" + suffix
            assert r[resolved] == sum(row[f"tcar_resolved{suffix}"] for row in rows)
        # the paper's protocol: every instruction costs at least the verification (unless nothing was
        # predicted), and every one reaches its intended task
        assert all(row["tcar_questions_always_verify"] >= (1 if row["tasks_found"] else 0) for row in rows)
        assert r["resolved_always_verify"] == len(rows)
        # the real policy: a row is resolved exactly when the frame acted on is the intended one
        assert all(row["tcar_resolved"] == (row["tcar_settled"] == row["intended"]) for row in rows)
        # it never asks more task-type questions than verifying everything would
        assert all(row["tcar_questions"] <= row["tcar_questions_always_verify"] for row in rows)
        if wordnet_baseline.available():
            assert r["wordnet_questions"] == sum(row["wordnet_questions"] for row in rows)
            assert r["wordnet_questions_always_verify"] == sum(row["wordnet_questions_always_verify"]
                                                               for row in rows)
        else:
            assert r["wordnet_questions"] is None and "skipped" in results["note"]
    assert "acceptance" in results["protocol"]
    # the novel set ran with a parser that never saw its verbs; the same set with the full parser beside it
    verbs = sorted({i.verb for i in sets["novel"]})
    assert results["protocol"]["novel_parser_info"]["held_out_verbs"] == verbs
    assert results["protocol"]["novel_parser_info"]["commands"] == results["protocol"]["parser"]["commands"] - 11
    assert [r["instruction"] for r in results["novel_verbs_seen"]["per_instruction"]] == \
        [i.instruction for i in sets["novel"]]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_novel_verbs_of_the_paper_that_huric_has_are_found_as_lexical_units():
    sets = load_sets()
    verbs = {i.verb for i in sets["novel"]}
    assert len(verbs) == len(sets["novel"]) == 10
    held = [c for c in load_corpus() if evoked_by(c, verbs)]
    lemmas = {t.lemma.lower() for c in held for f in c.frames for t in c.tokens if t.id in f.lexical_unit}
    assert len(held) == 11 and {"drop", "release", "grasp"} <= lemmas
    assert not evoked_by(held[0], {"frobnicate"})
