"""Gold spans from the corpus and the features read off spaCy: what the taggers learn from."""

from __future__ import annotations

from collections import Counter

import pytest

from tcar_asp import catalogue
from tcar_asp.corpus import load_corpus
from tcar_asp.nlu import features as F
from tcar_asp.nlu.gold import gold_frames, sentence_elements
from tcar_asp.nlu.pipeline import doc_from_text, docs_from_words, load_spacy
from tcar_asp.nlu.tagging import folds, from_iob, to_iob


@pytest.fixture(scope="module")
def corpus():
    return load_corpus()


def test_gold_frames_keep_every_annotation_in_spoken_order(corpus):
    frames = [gold_frames(c) for c in corpus]
    assert len(corpus) == 656
    assert sum(map(len, frames)) == 763
    assert len({(c.id, f.lu) for c, fs in zip(corpus, frames) for f in fs}) == 762
    assert all([f.start for f in fs] == sorted(f.start for f in fs) for fs in frames)
    (cmd,) = [c for c in corpus if c.id == "3516"]
    twice = gold_frames(cmd)
    assert [f.name for f in twice] == ["Motion", "Motion"] and twice[0].lu == twice[1].lu
    assert cmd.words[twice[0].start] == "go"
    assert {" ".join(cmd.words[e.start:e.end]) for f in twice for e in f.elements} == {"to the kitchen", "in the bathroom"}


def test_gold_spans_and_heads_match_the_annotation(corpus):
    cmd = corpus[0]  # "bring the book on the table in the kitchen"
    (frame,) = gold_frames(cmd)
    assert (frame.name, cmd.words[frame.start]) == ("Bringing", "bring")
    spans = {e.role: (" ".join(cmd.words[e.start:e.end]), cmd.words[e.head]) for e in frame.elements}
    assert spans == {"Theme": ("the book", "book"), "Goal": ("on the table in the kitchen", "table")}


def test_sentence_elements_drop_overlaps_across_frames(corpus):
    for c in corpus:
        kept = sentence_elements(gold_frames(c))
        assert all(a.end <= b.start for a, b in zip(kept, kept[1:]))
    both = Counter(len(sentence_elements(gold_frames(c))) for c in corpus)
    assert sum(k * n for k, n in both.items()) < 1330  # some elements are shared by two frames


def test_iob_round_trip_and_grouped_folds():
    spans = [(0, 1, "Theme"), (2, 5, "Goal")]
    tags = to_iob(6, spans)
    assert tags == ["B-Theme", "O", "B-Goal", "I-Goal", "I-Goal", "O"]
    assert from_iob(tags) == spans
    assert from_iob(["I-Goal", "B-Theme", "I-Goal"]) == [(0, 1, "Goal"), (1, 2, "Theme"), (2, 3, "Goal")]
    parts = folds(10, 3, 0, groups=[0, 0, 1, 1, 2, 2, 3, 3, 4, 4])
    assert sorted(i for p in parts for i in p) == list(range(10))
    assert all(i % 2 == 0 and i + 1 in p for p in parts for i in p if i % 2 == 0)


def test_lexicon_comes_from_the_catalogue():
    units = F.lexicon()
    for name, info in catalogue.frames().items():
        for unit in info.lexical_units:
            assert name in units[tuple(unit.split())]
    lemmas = ["please", "pick", "up", "the", "phone"]
    marks = F.lexicon_matches(lemmas)
    frames_of_pick_up = units[("pick", "up")]
    assert {f for b, f in marks[2] if b == "I"} >= frames_of_pick_up
    frame = sorted(frames_of_pick_up)[0]
    assert F.unit_extent(lemmas, 1, 2, frame) == (1, 3)


def test_token_features_cover_paper_and_syntactic_features():
    (doc,) = docs_from_words([["take", "the", "book", "from", "the", "table"]])
    feats = F.token_features(doc)
    table = feats[5]
    assert table["w"] == "table" and table["lemma"] == "table" and table["-1:w"] == "the"
    assert table["pos"] == "NOUN" and table["dep"] == "pobj" and table["head.lemma"] == "from"
    assert table["gov.lemma"] == "take" and table["gov.path"] == "pobj/prep"
    assert any(k.startswith("gov.lex:") for k in table)
    assert any(k.startswith("lex.B:") for k in feats[0])
    assert feats[0]["BOS"] == 1.0 and feats[5]["EOS"] == 1.0


def test_predicate_features_mark_the_target_and_the_path_to_it():
    (doc,) = docs_from_words([["take", "the", "mug", "and", "bring", "it", "to", "me"]])
    base = F.token_features(doc)
    lus = [(0, 1), (4, 5)]
    it_for_take = F.predicate_features(doc, base, (0, 1), "A", lus)[5]
    it_for_bring = F.predicate_features(doc, base, (4, 5), "B", lus)[5]
    assert it_for_bring["gov.is_target"] == 1.0 and it_for_take["gov.is_target"] == 0.0
    assert it_for_bring["rel"] == "after" and it_for_bring["frame"] == "B"
    assert it_for_bring["path"] != it_for_take["path"]
    assert it_for_take["preds_between"] == "1" and it_for_bring["preds_between"] == "0"


def test_semantic_head_goes_past_function_words():
    (doc,) = docs_from_words([["bring", "the", "book", "to", "the", "kitchen"]])
    assert doc[F.semantic_head(doc, 3, 6)].text == "kitchen"
    assert doc[F.semantic_head(doc, 1, 3)].text == "book"


def test_semantic_head_of_a_span_split_into_subtrees_is_the_first_thing():
    """spaCy attaches "in the living room" to the verb; the span's meaning is still the tv."""
    doc = doc_from_text("turn on the tv in the living room")[0]
    words = [t.text for t in doc]
    start, end = words.index("the"), len(words)
    roots = [t for t in doc[start:end] if not start <= t.head.i < end]
    assert len(roots) > 1  # the case under test: the span is not one subtree
    assert doc[F.semantic_head(doc, start, end)].text == "tv"


def test_semantic_head_is_the_object_spacy_tags_an_adjective():
    """"take [the remote off the sofa]": spaCy tags "remote" an adjective, the verb's object; the thing is the
    remote, not the sofa of the phrase after it (the robot had been asked to grasp the sofa)."""
    doc = doc_from_text("take the remote off the sofa")[0]
    assert (doc[2].pos_, doc[2].dep_) == ("ADJ", "dobj")  # the case under test
    assert doc[F.semantic_head(doc, 1, 6)].text == "remote"
    doc = doc_from_text("turn on the red lamp in the living room")[0]
    assert doc[F.semantic_head(doc, 2, 9)].text == "lamp"  # an adjective before the noun stays no head


def test_raw_text_keeps_its_case_but_is_analysed_lower_case():
    doc, words = doc_from_text("Bring me the Book.")
    assert words == ["Bring", "me", "the", "Book", "."]
    assert [t.text for t in doc] == ["bring", "me", "the", "book", "."]
    assert load_spacy() is load_spacy()


def test_phrase_junctions_name_the_two_phrases_that_meet():
    doc = docs_from_words([["bring", "the", "book", "on", "the", "table", "in", "the", "kitchen"]])[0]
    base = F.token_features(doc)
    x = F.predicate_features(doc, base, (0, 1), "Bringing", [(0, 1)])
    at = {i: {k: v for k, v in x[i].items() if k.startswith("const.") and ("join" in k or "firsts" in k
                                                                           or "nth" in k)}
          for i in range(1, len(doc))}
    # only the first word of each phrase of the verb is a junction, and it says which phrase precedes it
    assert [i for i, f in at.items() if f] == [1, 3, 6]
    assert at[1]["const.join"] == "anchor>dobj"
    assert at[3]["const.firsts"] == "dobj|the>on"
    assert at[6]["const.join"] == "prep>prep" and at[6]["const.firsts"] == "prep|on>in"
    assert (at[3]["const.nth"], at[6]["const.nth"]) == ("0", "1")  # the second prepositional phrase of the verb
    assert at[6]["const.frame|join|first"] == "Bringing|prep>prep|in"


def test_phrases_include_a_lone_word_spacy_reads_as_an_infinitive():
    # spaCy's small model reads "to daniele" as an infinitive: still a phrase for the rules to test
    doc = docs_from_words([["take", "the", "screwdriver", "to", "daniele"]])[0]
    assert (doc[3].pos_, doc[4].dep_) == ("PART", "acl")  # the case under test
    assert F.phrases(doc) == [(3, 5, 4, "to")]
    # a real infinitive with its own object is none ("use it to water the plant")
    doc = docs_from_words([["use", "it", "to", "water", "the", "plant"]])[0]
    assert all(p[3] != "to" for p in F.phrases(doc))
