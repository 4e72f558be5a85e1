"""``tcar-asp eval dialogue``: the paper's two instruction sets, tcar's strategy against WordNet."""

from __future__ import annotations

import json

from tcar_asp import cli
from tcar_asp.dialogue import wordnet_baseline
from tcar_asp.dialogue.evaluate import load_sets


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
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
