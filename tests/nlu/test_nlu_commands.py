"""``tcar-asp parse`` and ``tcar-asp eval nlu`` through the command line."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tcar_asp import cli


def test_parse_json_prints_the_contract_tasks(parser, capsys):
    assert cli.main(["parse", "--json", "take the book from the table"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["instruction"] == "take the book from the table"
    (task,) = out["tasks"]
    assert set(task) >= {"frame", "lexical_unit", "confidence", "arguments"}
    assert task["frame"] == "Taking" and task["arguments"] == {"Theme": "the book", "Source": "from the table"}


def test_parse_human_readable(parser, capsys):
    assert cli.main(["parse", "go", "to", "the", "kitchen"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Motion \"go\"") and "Goal: to the kitchen" in out


def test_parse_empty_input_exits_2_with_one_line():
    proc = subprocess.run([sys.executable, "-m", "tcar_asp", "parse", "  "], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "empty" in lines[0] and "Traceback" not in proc.stderr


def test_parse_too_long_input_exits_2_with_one_line(parser, capsys, monkeypatch):
    long = " and ".join(["go to the kitchen"] * 30)
    words = len(long.split())
    monkeypatch.delenv("TCAR_ASP_MAX_WORDS", raising=False)
    assert cli.main(["parse", long]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1 and f"too long: {words} words, at most 100" in captured.err
    monkeypatch.setenv("TCAR_ASP_MAX_WORDS", "0")  # no limit
    assert cli.main(["parse", "--json", long]) == 0
    assert len(json.loads(capsys.readouterr().out)["tasks"]) == 30
    monkeypatch.setenv("TCAR_ASP_MAX_WORDS", "many")
    assert cli.main(["parse", "go"]) == 2
    assert "TCAR_ASP_MAX_WORDS" in capsys.readouterr().err


def test_parse_unreadable_stdin_exits_2(capsys, monkeypatch):
    import io

    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(b"\xff\xfe\xfa")))
    assert cli.main(["parse", "-"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1


def test_eval_nlu_small_run_reports_every_key(capsys, tmp_path):
    png = tmp_path / "figures" / "nlu.png"
    assert cli.main(["eval", "nlu", "--folds", "2", "--limit", "60", "--json", "--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"split", "cv"}
    for protocol in ("split", "cv"):
        for key in ("task_type", "argument_gold_frames", "argument_predicted_frames",
                    "argument_head_predicted_frames", "argument_type"):
            s = out[protocol][key]
            assert {"precision", "recall", "f1"} <= set(s)
            assert all(0.0 <= s[m] <= 1.0 for m in ("precision", "recall", "f1"))
        assert 0.0 <= out[protocol]["sentence_frames_exact"] <= 1.0
    assert "f1_std" in out["cv"]["task_type"] and out["cv"]["folds"] == 2
    folds_f1 = out["cv"]["task_type"]["f1_folds"]  # the figure's dots: one F1 per fold, their mean the mean
    assert len(folds_f1) == 2 and abs(sum(folds_f1) / 2 - out["cv"]["task_type"]["f1"]) < 1e-9
    assert out["cv"]["task_type"]["f1"] > 0.5  # even 30 training commands find most verbs
    assert set(out["cv"]["groups"]) <= {c for c in ("Release1", "Release2", "Robocup", "Rockin1", "Rockin2",
                                                    "S4R", "Simpleset")}


def test_eval_rejects_bad_folds(capsys):
    assert cli.main(["eval", "nlu", "--folds", "1"]) == 2
    assert "folds" in capsys.readouterr().err


def test_eval_refuses_more_folds_than_commands_before_training(capsys, monkeypatch):
    import tcar_asp.nlu.evaluate as evaluation

    monkeypatch.setattr(evaluation, "split_protocol", lambda *a, **k: pytest.fail("the evaluation started"))
    n = len(evaluation.load_corpus())
    assert cli.main(["eval", "nlu", "--folds", str(n + 1)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and f"at most the number of commands ({n})" in err


def test_eval_refuses_a_plot_it_could_not_write_before_training(capsys, tmp_path, monkeypatch):
    import tcar_asp.nlu.evaluate as evaluation

    monkeypatch.setattr(evaluation, "load_corpus", lambda: pytest.fail("the evaluation started"))
    assert cli.main(["eval", "nlu", "--plot", str(tmp_path / "nlu.svg")]) == 2
    assert "name it FILE.png" in capsys.readouterr().err
    (tmp_path / "a-file").write_text("")
    assert cli.main(["eval", "nlu", "--plot", str(tmp_path / "a-file" / "nlu.png")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "not a writable folder" in err


def test_argument_errors_sort_each_miss_and_addition_into_one_class():
    from collections import Counter

    from tcar_asp.nlu.evaluate import Result, argument_errors

    r = Result("Robocup")
    r.gold["task_type"] = Counter({(0, 1, "Bringing"): 1, (5, 6, "Motion"): 1, (8, 9, "Closure"): 1})
    r.pred["task_type"] = Counter({(0, 1, "Bringing"): 1, (5, 6, "Arriving"): 1})
    r.gold["argument_predicted_frames"] = Counter({
        (0, 1, "Bringing", "Theme", 1, 3): 1,  # the role differs
        (0, 1, "Bringing", "Goal", 3, 5): 1,  # predicted one word shorter
        (5, 6, "Motion", "Goal", 6, 8): 1,  # its frame was read as another
        (8, 9, "Closure", "Container_portal", 9, 11): 1})  # its frame was not found
    r.pred["argument_predicted_frames"] = Counter({
        (0, 1, "Bringing", "Beneficiary", 1, 3): 1, (0, 1, "Bringing", "Goal", 3, 4): 1,
        (0, 1, "Bringing", "Agent", 11, 12): 1,  # nothing there in the gold
        (5, 6, "Arriving", "Goal", 6, 8): 1})
    errors = argument_errors([r])
    assert errors["missed"] == {"frame unmatched": 1, "wrong frame": 1, "role": 1, "boundary": 1}
    assert errors["spurious"] == {"wrong frame": 1, "role": 1, "boundary": 1, "no overlap": 1}
