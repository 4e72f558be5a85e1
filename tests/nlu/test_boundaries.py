"""Cutting and joining the taggers' spans where two dependents of the predicate meet."""

from __future__ import annotations

from tcar_asp.nlu import features as F
from tcar_asp.nlu.parser import _resegmented
from tcar_asp.nlu.pipeline import docs_from_words


class _Says:
    """A boundary classifier that always gives the same probability of a cut."""

    def __init__(self, split: float):
        self.split = split

    def distribution(self, x, allowed=None):
        assert x["frame"] == "F" and "deps" in x
        return {"split": self.split, "join": 1.0 - self.split}


def _doc(text: str):
    return docs_from_words([text.split()])[0]


def _marginals(n: int, begin: float):
    """Every token inside an argument; each may begin one with probability ``begin``."""
    return [{"O": 0.0, "B-ARG": begin, "I-ARG": 1.0 - begin} for _ in range(n)]


def test_phrase_boundaries_are_where_another_dependent_of_the_predicate_starts():
    doc = _doc("follow me very fast")  # "me" and "very fast" both depend on "follow"
    assert F.phrase_boundaries(doc, (0, 1), 1, 4) == [2]
    assert F.phrase_boundaries(doc, (0, 1), 2, 4) == []  # inside "very fast" only
    base = F.token_features(doc)
    f = F.boundary_features(doc, base, 2, (0, 1), "F")
    assert f["r.first"] == "very" and f["l.head"] == base[1]["lemma"] and f["r.head"] == "fast"
    assert f["frame|deps"] == f"F|{doc[1].dep_}>{doc[3].dep_}"


def test_a_merged_span_is_cut_only_where_the_classifier_and_the_tagger_agree_on_a_cut():
    doc = _doc("follow me very fast")
    base = F.token_features(doc)
    merged = [(1, 4, "ARG")]
    cut = _resegmented(doc, base, merged, _marginals(4, 0.3), _Says(0.9), lambda s, e: (0, 1), "F")
    assert [(s, e) for s, e, _ in cut] == [(1, 2), (2, 4)]
    assert all(0.0 < p <= 1.0 for _, _, p in cut)
    kept = _resegmented(doc, base, merged, _marginals(4, 0.3), _Says(0.1), lambda s, e: (0, 1), "F")
    assert [(s, e) for s, e, _ in kept] == [(1, 4)]


def test_adjacent_spans_are_joined_when_the_classifier_says_one_argument():
    doc = _doc("follow me very fast")
    base = F.token_features(doc)
    split = [(1, 2, "ARG"), (2, 4, "ARG")]
    joined = _resegmented(doc, base, split, _marginals(4, 0.3), _Says(0.05), lambda s, e: (0, 1), "F")
    assert [(s, e) for s, e, _ in joined] == [(1, 4)]
    untouched = _resegmented(doc, base, split, _marginals(4, 0.3), None, lambda s, e: (0, 1), "F")
    assert [(s, e) for s, e, _ in untouched] == [(1, 2), (2, 4)]


def test_the_trained_parser_cuts_argument_types_with_its_boundary_classifier(parser):
    doc = _doc("follow the woman slowly")
    base = F.token_features(doc)
    dist = parser.type_boundary_classifier.distribution(F.boundary_features(doc, base, 3, (0, 1), ""))
    assert set(dist) == {"split", "join"} and abs(sum(dist.values()) - 1.0) < 1e-6
