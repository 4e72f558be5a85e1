"""IOB sequence tagging with linear-chain CRFs (crfsuite), and the choice of their regularization.

The regularization weights c1 (L1) and c2 (L2) are picked by cross-validation
over the training sentences handed in, so an evaluation that trains on its
training folds never sees its test fold while tuning.
"""

from __future__ import annotations

import random
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence


Span = tuple[int, int, str]  # start, end (exclusive), label
OUTSIDE = "O"
#: (c1, c2) pairs tried when tuning; crfsuite's lbfgs with elastic-net regularization.
GRID = ((0.01, 0.005), (0.02, 0.02), (0.1, 0.05))
DEFAULT_C = (0.02, 0.02)
MAX_ITERATIONS = 120
#: Iterations of the fits inside tuning: enough to rank settings, half the cost of a full fit.
TUNING_ITERATIONS = 60


def to_iob(length: int, spans: Sequence[Span]) -> list[str]:
    """IOB tags for non-overlapping spans; a span overlapping an earlier one is dropped."""
    tags = [OUTSIDE] * length
    for start, end, label in spans:
        if start < 0 or end > length or start >= end or any(t != OUTSIDE for t in tags[start:end]):
            continue
        tags[start] = f"B-{label}"
        for k in range(start + 1, end):
            tags[k] = f"I-{label}"
    return tags


def from_iob(tags: Sequence[str]) -> list[Span]:
    """Spans of an IOB sequence; an I- without a matching open span starts one."""
    spans: list[Span] = []
    start, label = -1, ""
    for i, tag in enumerate(list(tags) + [OUTSIDE]):
        kind, _, lab = tag.partition("-")
        if start >= 0 and (kind != "I" or lab != label):
            spans.append((start, i, label))
            start = -1
        if kind == "B" or (kind == "I" and start < 0):
            start, label = i, lab
    return spans


def span_probability(marginals: Sequence[dict[str, float]], start: int, end: int, label: str) -> float:
    """Mean marginal probability of the tags that make up the span (B- then I-)."""
    probs = [marginals[start].get(f"B-{label}", 0.0)]
    probs += [marginals[k].get(f"I-{label}", 0.0) for k in range(start + 1, end)]
    return sum(probs) / len(probs)


def prf(gold: int, predicted: int, correct: int) -> dict[str, float]:
    p = correct / predicted if predicted else 0.0
    r = correct / gold if gold else 0.0
    return {"precision": p, "recall": r, "f1": 2 * p * r / (p + r) if p + r else 0.0}


def span_f1(gold: Sequence[Sequence[str]], predicted: Sequence[Sequence[str]]) -> float:
    g = [set(from_iob(t)) for t in gold]
    p = [set(from_iob(t)) for t in predicted]
    return prf(sum(map(len, g)), sum(map(len, p)), sum(len(a & b) for a, b in zip(g, p)))["f1"]


@dataclass
class Tagger:
    """A trained CRF (crfsuite's model bytes) and the regularization it was trained with.

    Prediction goes straight to crfsuite's tagger, so loading a model does not
    import scikit-learn (about 1.5 s of every cold start); sklearn-crfsuite is
    needed only to train.
    """

    model: bytes
    labels: tuple[str, ...]
    c1: float
    c2: float
    _tagger: Any = field(default=None, init=False, repr=False, compare=False)
    #: the sequence :meth:`read` read last, with its labelling and marginals
    _last: Any = field(default=None, init=False, repr=False, compare=False)

    def __getstate__(self) -> dict:
        return {"model": self.model, "labels": self.labels, "c1": self.c1, "c2": self.c2}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state, _tagger=None, _last=None)

    def _open(self):
        if self._tagger is None:
            import pycrfsuite

            self._tagger = pycrfsuite.Tagger()
            self._tagger.open_inmemory(self.model)
        return self._tagger

    def tags(self, x: list[dict]) -> list[str]:
        return list(self._open().tag(x)) if x else []

    def best(self, x: list[dict]) -> tuple[list[str], float]:
        """The Viterbi labelling and its probability under the model, P(y|x)."""
        if not x:
            return [], 1.0
        tagger = self._open()
        tagger.set(x)
        tags = list(tagger.tag())
        return tags, tagger.probability(tags)

    def read(self, x: list[dict]) -> tuple[list[str], list[dict[str, float]]]:
        """The Viterbi labelling and the marginals of ``x``, with crfsuite reading the features once for both.

        Handing the features to crfsuite costs more than either answer.  The last sequence
        read is remembered by identity: a Doc's token features are one list kept with the
        Doc, and the frame detector and the argument-type predictor both read the task tags
        of the same sentence.  The answers are shared, not copied: callers only read them.
        """
        last = self._last
        if last is not None and last[0] is x:
            return last[1], last[2]
        if not x:
            return [], []
        tagger = self._open()
        tagger.set(x)
        tags = list(tagger.tag())
        marginals = self._marginals(tagger, len(x))
        self._last = (x, tags, marginals)
        return tags, marginals

    def marginals(self, x: list[dict]) -> list[dict[str, float]]:
        if not x:
            return []
        tagger = self._open()
        tagger.set(x)
        return self._marginals(tagger, len(x))

    def _marginals(self, tagger, n: int) -> list[dict[str, float]]:
        """Per position of the sequence crfsuite holds (``set``), each label's marginal."""
        return [{y: tagger.marginal(y, i) for y in self.labels} for i in range(n)]


def fit_crf(xs: list[list[dict]], ys: list[list[str]], c1: float, c2: float,
            iterations: int = MAX_ITERATIONS) -> Tagger:
    import sklearn_crfsuite

    crf = sklearn_crfsuite.CRF(algorithm="lbfgs", c1=c1, c2=c2, max_iterations=iterations,
                               all_possible_transitions=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        crf.fit(xs, ys)
    with open(crf.modelfile.name, "rb") as fh:
        model = fh.read()
    return Tagger(model, tuple(crf.classes_), c1, c2)


def folds(n: int, k: int, seed: int, groups: Sequence[Any] | None = None) -> list[list[int]]:
    """k disjoint index lists; items sharing a group (one command's frames) stay together."""
    keys = list(dict.fromkeys(groups)) if groups is not None else list(range(n))
    random.Random(seed).shuffle(keys)
    slot = {key: i % k for i, key in enumerate(keys)}
    out: list[list[int]] = [[] for _ in range(k)]
    for i in range(n):
        out[slot[groups[i] if groups is not None else i]].append(i)
    return out


def cross_fit(xs: list[list[dict]], ys: list[list[str]], parts: Sequence[Sequence[int]], c1: float, c2: float,
              iterations: int = TUNING_ITERATIONS) -> list[Tagger]:
    """One tagger per part, trained on the other parts: its predictions on that part are honest (out of fold)."""
    out = []
    for held in parts:
        held_set = set(held)
        train = [i for i in range(len(xs)) if i not in held_set]
        out.append(fit_crf([xs[i] for i in train], [ys[i] for i in train], c1, c2, iterations))
    return out


@dataclass
class Tuned:
    """A tagger fitted on all the data, and the out-of-fold taggers of the setting chosen for it."""

    tagger: Tagger
    parts: list[list[int]]
    fold_taggers: list[Tagger]

    def held_out(self, i: int) -> Tagger:
        """The tagger that did not see item ``i`` (for stacking a second model on honest predictions)."""
        return next(t for part, t in zip(self.parts, self.fold_taggers) if i in part)


def tune_crf_folds(xs: list[list[dict]], ys: list[list[str]], groups: Sequence[Any] | None = None,
                   k: int = 2, seed: int = 0, grid: Sequence[tuple[float, float]] = GRID,
                   score: Callable[[list, list], float] = span_f1, tick: Callable[[], None] | None = None) -> Tuned:
    """Pick (c1, c2) by k-fold cross-validation on the given data, fit on all of it, keep the fold taggers."""
    parts = folds(len(xs), k, seed, groups)
    best, best_score, best_taggers = DEFAULT_C, -1.0, []
    for c1, c2 in grid:
        taggers = cross_fit(xs, ys, parts, c1, c2)
        gold = [ys[i] for held in parts for i in held]
        pred = [t.tags(xs[i]) for held, t in zip(parts, taggers) for i in held]
        s = score(gold, pred)
        if s > best_score + 1e-9:
            best, best_score, best_taggers = (c1, c2), s, taggers
        if tick:
            tick()
    return Tuned(fit_crf(xs, ys, *best), parts, best_taggers)


def untuned_folds(xs: list[list[dict]], ys: list[list[str]], groups: Sequence[Any] | None = None,
                  k: int = 2, seed: int = 0) -> Tuned:
    """The default setting fitted on all the data, with its out-of-fold taggers."""
    parts = folds(len(xs), k, seed, groups)
    return Tuned(fit_crf(xs, ys, *DEFAULT_C), parts, cross_fit(xs, ys, parts, *DEFAULT_C))


def tune_crf(xs: list[list[dict]], ys: list[list[str]], groups: Sequence[Any] | None = None,
             k: int = 2, seed: int = 0, grid: Sequence[tuple[float, float]] = GRID,
             score: Callable[[list, list], float] = span_f1, tick: Callable[[], None] | None = None) -> Tagger:
    """Pick (c1, c2) by k-fold cross-validation on the given data, then fit on all of it."""
    return tune_crf_folds(xs, ys, groups, k, seed, grid, score, tick).tagger
