"""The model cache: keyed by what the model is derived from, written atomically, read back whole."""

from __future__ import annotations

import shutil

from tcar_asp import config
from tcar_asp.nlu import cache


def test_key_changes_with_the_catalogue(tmp_path, monkeypatch):
    before = cache.model_key()
    frames = tmp_path / "frames"
    shutil.copytree(config.frames_dir(), frames)
    monkeypatch.setattr(cache.config, "frames_dir", lambda: frames)
    monkeypatch.setattr(cache.config, "corpus_file", lambda: frames / "corpus" / "huric-en.jsonl.gz")
    assert cache.model_key() == before
    with open(frames / "catalogue.toml", "a") as fh:
        fh.write("\n# a comment is a change too\n")
    assert cache.model_key() != before


def test_save_is_atomic_and_round_trips(parser, tmp_path):
    path = tmp_path / "models" / "parser-test.pkl"
    cache.save(parser, path)
    assert [p.name for p in path.parent.iterdir()] == ["parser-test.pkl"]  # no temp file left behind
    again = cache._read(path)
    text = "go to the kitchen"
    assert again.parse(text).to_json() == parser.parse(text).to_json()
    path.write_bytes(b"not a pickle")
    assert cache._read(path) is None  # a damaged file means: train again
