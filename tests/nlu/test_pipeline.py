"""The spaCy pipeline is loaded without re-reading a saved tokenizer only when that tokenizer is the default."""

from __future__ import annotations

import spacy

from tcar_asp import config
from tcar_asp.nlu import pipeline


def test_the_bundled_pipeline_tokenizes_as_when_loaded_whole():
    nlp = pipeline.load_spacy()
    whole = spacy.load(nlp.path, exclude=["ner"])
    # the tokenizers' rules and special cases (the vocabulary grows with every text the session reads)
    assert nlp.tokenizer.to_bytes(exclude=["vocab"]) == whole.tokenizer.to_bytes(exclude=["vocab"])
    text = "Don't put Mr. Smith's mug (the U.K. one) on the table, it's 3.5kg :-)"
    assert [t.text for t in nlp.tokenizer(text)] == [t.text for t in whole.tokenizer(text)]


def test_a_custom_saved_tokenizer_is_read(tmp_path, monkeypatch):
    monkeypatch.setenv("TCAR_ASP_CACHE", str(tmp_path / "cache"))
    custom = spacy.blank("en")
    custom.tokenizer.add_special_case("gimme", [{"ORTH": "gim"}, {"ORTH": "me"}])
    custom.to_disk(tmp_path / "custom")
    nlp = pipeline._load(spacy, str(tmp_path / "custom"))
    assert [t.text for t in nlp.tokenizer("gimme the mug")] == ["gim", "me", "the", "mug"]
    assert not list((config.cache_dir() / "spacy").glob("*.default"))  # never taken for the default


def test_a_default_saved_tokenizer_is_checked_once(tmp_path, monkeypatch):
    monkeypatch.setenv("TCAR_ASP_CACHE", str(tmp_path / "cache"))
    spacy.blank("en").to_disk(tmp_path / "plain")
    first = pipeline._load(spacy, str(tmp_path / "plain"))
    assert len(list((config.cache_dir() / "spacy").glob("*.default"))) == 1
    again = pipeline._load(spacy, str(tmp_path / "plain"))
    assert again.tokenizer.to_bytes(exclude=["vocab"]) == first.tokenizer.to_bytes(exclude=["vocab"])
