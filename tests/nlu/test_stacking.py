"""Out-of-fold taggers, and the task CRF's belief used by the argument-type predictor."""

from __future__ import annotations

from tcar_asp.nlu import features as F
from tcar_asp.nlu.parser import _frame_labels, _verb_frames
from tcar_asp.nlu.pipeline import docs_from_words
from tcar_asp.nlu.tagging import untuned_folds


def test_a_held_out_tagger_never_saw_the_item_it_predicts():
    # each item's label can only be learnt from its own, unique feature
    xs = [[{"bias": 1.0, "id": str(i)}] for i in range(24)]
    ys = [["B-X"] if i % 4 == 0 else ["O"] for i in range(24)]
    tuned = untuned_folds(xs, ys, k=2, seed=0)
    assert sorted(i for part in tuned.parts for i in part) == list(range(24))
    assert tuned.tagger.tags(xs[0]) == ["B-X"]  # seen: memorized
    for i in (0, 4, 8):
        assert tuned.held_out(i).tags(xs[i]) == ["O"]  # unseen: the majority label
        part = next(p for p, t in zip(tuned.parts, tuned.fold_taggers) if t is tuned.held_out(i))
        assert i in part  # the tagger of item i's part, trained on the other parts


def test_argument_roles_without_frames_read_the_task_crf_at_the_verb(parser):
    doc = docs_from_words([["bring", "the", "book", "to", "the", "kitchen"]])[0]
    base = F.token_features(doc)
    marginals = parser.task_tagger.marginals(base)
    role = F.role_features(doc, base, 3, 6, (0, 1))
    f = _verb_frames(marginals, (0, 1), _frame_labels(parser.task_tagger.labels), role)
    beliefs = {k: v for k, v in f.items() if k.startswith("tt:")}
    assert beliefs and all(0.0 < v <= 1.0 for v in beliefs.values()) and sum(beliefs.values()) <= 1.0 + 1e-6
    assert f["tt.top"] == max(beliefs, key=beliefs.get)[3:]
    assert f["tt.top|first"] == f"{f['tt.top']}|to"
    assert parser.type_stacker is not None
    roles = {r for _, _, r, _ in parser.element_spans(doc)}
    assert "Goal" in roles


def test_argument_types_below_the_confidence_floor_are_not_reported(parser, monkeypatch):
    from tcar_asp.nlu import parser as P

    docs = docs_from_words([c.split() for c in ("take the book from the table and put it on the shelf",
                                                "robot can you turn the electric oven on",
                                                "the trash needs to go out could you take it out please")])

    def spans(floor):
        monkeypatch.setattr(P, "MIN_ARGUMENT_TYPE", floor)
        return [parser.element_spans(d) for d in docs]

    floor = P.MIN_ARGUMENT_TYPE
    assert 0.0 < floor < 1.0
    everything, kept, nothing = spans(0.0), spans(floor), spans(1.01)
    assert any(kept) and not any(nothing)
    for k, a in zip(kept, everything):
        assert all(conf >= floor for *_, conf in k)
        assert [x for x in a if x[3] >= floor] == k
