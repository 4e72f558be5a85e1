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
        assert r["tcar_questions"] == sum(row["tcar_questions"] for row in rows)
        # every instruction costs at least the verification, and every one reaches its intended task
        assert all(row["tcar_questions"] >= 1 and row["tcar_resolved"] for row in rows)
        assert r["resolved"] == len(rows)
        if wordnet_baseline.available():
            assert r["wordnet_questions"] == sum(row["wordnet_questions"] for row in rows)
        else:
            assert r["wordnet_questions"] is None and "skipped" in results["note"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
