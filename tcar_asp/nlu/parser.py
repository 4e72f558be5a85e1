"""The frame-semantic parser: task types, their arguments, and argument types without tasks.

Three CRFs as in the paper, each helped by a classifier where the CRF alone
was weakest on HuRIC:

1. the task-type predictor tags the frame-evoking tokens (IOB over frame
   names); each span's frame is then chosen by combining the CRF's marginals
   with a classifier over the whole sentence, because the verb alone does not
   tell "take it to me" (Bringing) from "take it from the table" (Taking);
2. the argument extractor runs once per frame instance with features marking
   that target (the SRL setup), so each frame element belongs to one frame
   even when a sentence has several; it finds the spans, and a classifier
   given the frame names their roles;
3. the argument-type predictor does the same with no frame given (the
   governing verb stands in for it), for the dialogue strategy; where its
   spans run over a point at which two dependents of the verb meet (spaCy's
   subtrees), a boundary classifier mixed with the CRF decides whether the
   point cuts two arguments or lies inside one, since the CRF alone tends to
   merge a second phrase into the object ("follow [me very fast]").

The classifiers are crfsuite models on one-item sequences (maximum entropy).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Sequence

from .. import catalogue, config
from ..corpus.model import Command
from ..errors import InputError
from ..tasks import Argument, ParsedInstruction, Task
from . import features as F
from .addressed import drop_addressee
from .asked_state import asks_state
from .conditional import mark_conditions, marked_by
from .coordination import split_lists
from .found_out import ask_once, finds_out
from .gold import gold_frames, sentence_elements
from .partitives import join_partitives
from .ordered import order_tasks
from .pipeline import doc_from_said, doc_from_text, docs_from_words, load_spacy
from .possessed import read_possession
from .punctuated import comma_after_clause
from .reported import read_reported
from .stated import mark_statements
from .stranded import drop_stranded
from .tagging import (DEFAULT_C, GRID, OUTSIDE, Tagger, fit_crf, from_iob, span_probability, to_iob, tune_crf,
                      tune_crf_folds, untuned_folds)
from .unasked import drop_unasked
from .unattended import mark_unattended
from .unclaimed import claim_clauses, claim_unclaimed
from .unknown_verbs import lemma_index

#: Alternatives below this probability are not worth offering to the logic program.
MIN_ALTERNATIVE = 0.01
#: Weight of the sentence classifier against the CRF marginals when choosing a span's frame.
CLASSIFIER_WEIGHT = 0.5
#: Confidence (role probability times span probability) below which an argument type is not reported: such
#: spans were mostly wrong (a stray "'s", "[the trash needs] to go out"); 5-fold CV F1 0.887 -> 0.897.
MIN_ARGUMENT_TYPE = 0.4
#: Weights of the argument evidence against the frame distribution when choosing a span's frame among its
#: alternatives: the argument extractor's probability of its best labelling under each frame, and the role
#: classifier's probability that each found argument has a role of that frame.  Fixed constants chosen on a
#: 5-fold screen of the whole corpus (untuned c1/c2; flat for 0.75-1.25 and 0.5-0.75): arguments with
#: predicted frames F1 0.868 -> 0.876, task type 0.943 -> 0.948; 10-fold CV (tuned c) 0.884 -> 0.889, 0.951 -> 0.955.
LABELLING_WEIGHT = 1.0
ROLE_FIT_WEIGHT = 0.5


@dataclass
class Predicted:
    """One predicted frame instance before it becomes a :class:`Task`."""

    name: str
    start: int
    end: int
    confidence: float
    alternatives: list[tuple[str, float]] = field(default_factory=list)

    @property
    def lu(self) -> tuple[int, int]:
        return self.start, self.end


@dataclass
class Classifier:
    """A maximum-entropy classifier over a feature dict (a span's frame, an argument's role).

    It is crfsuite on one-item sequences, which is multinomial logistic
    regression trained in C on sparse features - much faster here than a
    dense solver over thousands of feature columns.
    """

    tagger: Tagger

    @classmethod
    def fit(cls, xs: list[dict], ys: list[str], c1: float = 0.0, c2: float = 0.1) -> "Classifier":
        return cls(fit_crf([[x] for x in xs], [[y] for y in ys], c1, c2))

    def distribution(self, x: dict, allowed: frozenset[str] | set[str] | None = None) -> dict[str, float]:
        """Label probabilities, renormalized over ``allowed`` labels when given (and any is known)."""
        dist = self.tagger.marginals([x])[0]
        if allowed:
            kept = {k: v for k, v in dist.items() if k in allowed}
            if kept:
                dist = _normalize(kept)
        return dist

    def best(self, x: dict, allowed=None) -> tuple[str, float]:
        dist = self.distribution(x, allowed)
        return max(dist.items(), key=lambda kv: kv[1])


#: The argument extractor tags a span with its role when the role is this frequent in training, else with
#: SEGMENT; the role itself is chosen afterwards.  Frequent roles keep their label because whether a phrase
#: continues an argument depends on its role ("take [the box on the table]" vs "bring [it] [on the table]");
#: rare ones share one so that "to alice" after "give the remote" still opens an argument.
MIN_SEGMENT_ROLE = 40
SEGMENT = "ARG"


def _segment_labels(roles: list[str]) -> frozenset[str]:
    counts: dict[str, int] = {}
    for r in roles:
        counts[r] = counts.get(r, 0) + 1
    return frozenset(r for r, n in counts.items() if n >= MIN_SEGMENT_ROLE)


def _segments(length: int, spans, kept: frozenset[str]) -> list[str]:
    return to_iob(length, [(s, e, role if role in kept else SEGMENT) for s, e, role in spans])


def _anchor(doc, start: int, end: int) -> tuple[int, int]:
    """The governing verb of a span, standing in for its predicate when no frame is known."""
    verb, _ = F.governing_verb(F.span_root(doc, start, end))
    return verb.i, verb.i + 1


@dataclass
class Parser:
    task_tagger: Tagger
    frame_classifier: Classifier
    argument_tagger: Tagger  # segments the arguments of one frame instance
    role_classifier: Classifier  # their roles, given the frame
    type_tagger: Tagger  # segments the arguments of a sentence, no frame given
    type_classifier: Classifier  # their roles, given the governing verb
    roles: dict[str, frozenset[str]]  # the roles each frame takes in the training data
    classifier_weight: float = CLASSIFIER_WEIGHT
    info: dict = field(default_factory=dict)
    type_boundary_classifier: Classifier | None = None  # one argument type or two, where a verb's phrases meet
    type_stacker: Classifier | None = None  # an argument's role with no frame, also from the task CRF's belief
    #: the lemmas of the lexical units the task tagger learned from (a verb it never saw evoke a frame is
    #: the dialogue's to ask about, not the fallback's to guess: see _lexicon_span)
    units: frozenset[tuple[str, ...]] = frozenset()
    #: (lemmas of a lexical unit, its frame) as the training data has them (_unit_reading keeps those readings)
    unit_frames: frozenset[tuple[tuple[str, ...], str]] = frozenset()

    # --- training -----------------------------------------------------------------------------

    @classmethod
    def train(cls, commands: Sequence[Command], progress: bool = False, tune: bool = True,
              seed: int = 0) -> "Parser":
        """Train on the given commands in memory (no cache); c1/c2 tuned on these commands only."""
        commands = list(commands)
        if not commands:
            raise InputError("no training commands")
        steps = 3 * (len(GRID) if tune else 0) + 5
        bar = _progress(steps, progress, "training the parser")
        docs = docs_from_words([c.words for c in commands])
        bar.update(1)
        golds = [gold_frames(c) for c in commands]
        bases = [F.token_features(d) for d in docs]

        def fit(xs, ys, groups):
            if tune:
                return tune_crf(xs, ys, groups, seed=seed, tick=lambda: bar.update(1))
            return fit_crf(xs, ys, *DEFAULT_C)

        task_y = [to_iob(len(d), [(f.start, f.end, f.name) for f in g]) for d, g in zip(docs, golds)]
        tuned = (tune_crf_folds(bases, task_y, seed=seed, tick=lambda: bar.update(1)) if tune
                 else untuned_folds(bases, task_y, seed=seed))
        task_tagger = tuned.tagger
        bar.update(1)

        sx, sy, ax, ay, rx, ry, groups = [], [], [], [], [], [], []
        roles: dict[str, set[str]] = {}
        for n, (doc, base, gold) in enumerate(zip(docs, bases, golds)):
            lus = [f.lu for f in gold]
            for frame in gold:
                sx.append(F.sentence_features(doc, base, frame.lu, lus))
                sy.append(frame.name)
                ax.append(F.predicate_features(doc, base, frame.lu, frame.name, lus))
                ay.append([(e.start, e.end, e.role) for e in frame.elements])
                groups.append(n)
                for e in frame.elements:
                    rx.append(F.role_features(doc, base, e.start, e.end, frame.lu, frame.name))
                    ry.append(e.role)
                    roles.setdefault(frame.name, set()).add(e.role)
        frame_classifier = Classifier.fit(sx, sy)
        held_out = [tuned.held_out(n).marginals(b) for n, b in enumerate(bases)]
        role_classifier = Classifier.fit(rx, ry)
        bar.update(1)
        kept = _segment_labels(ry)
        argument_tagger = fit(ax, [_segments(len(x), y, kept) for x, y in zip(ax, ay)], groups)
        bar.update(1)
        tx, ty, ttx = [], [], []
        labels = _frame_labels(task_tagger.labels)
        for doc, gold, verbs in zip(docs, golds, held_out):
            base = F.token_features(doc)
            elements = sentence_elements(gold)
            # every role its own label here, rare ones too (lumped, the type predictor merged "follow [me]
            # [very fast]"); the stacker then chooses the role
            ty.append(to_iob(len(doc), [(e.start, e.end, e.role) for e in elements]))
            for e in elements:
                tx.append(F.role_features(doc, base, e.start, e.end, _anchor(doc, e.start, e.end)))
                ttx.append(tx[-1] | _verb_frames(verbs, _anchor(doc, e.start, e.end), labels, tx[-1]))
        type_boundaries = _fit_boundaries(docs, bases, [[(_anchor(doc, el.start, el.end), "", [el, *_next(el, g)])
                                                          for el in sentence_elements(g)]
                                                         for doc, g in zip(docs, golds)])
        type_classifier = Classifier.fit(tx, [e.role for g in golds for e in sentence_elements(g)])
        type_stacker = Classifier.fit(ttx, [e.role for g in golds for e in sentence_elements(g)])
        type_tagger = fit([F.argument_type_features(d, b) for d, b in zip(docs, bases)], ty, None)
        bar.update(1)
        bar.close()
        info = {"commands": len(commands), "c": {"task_type": [task_tagger.c1, task_tagger.c2],
                                                 "argument": [argument_tagger.c1, argument_tagger.c2],
                                                 "argument_type": [type_tagger.c1, type_tagger.c2]}}
        unit_frames = frozenset((tuple(b["lemma"] for b in base[f.start:f.end]), f.name)
                                for base, g in zip(bases, golds) for f in g)
        return cls(task_tagger, frame_classifier, argument_tagger, role_classifier, type_tagger,
                   type_classifier, {k: frozenset(v) for k, v in roles.items()}, info=info,
                   type_boundary_classifier=type_boundaries, type_stacker=type_stacker,
                   units=frozenset(u for u, _ in unit_frames), unit_frames=unit_frames)

    @classmethod
    def load(cls, progress: bool = True) -> "Parser":
        """The cached parser for the bundled corpus and this code, trained and cached on first use."""
        from .cache import load_or_train

        return load_or_train(progress=progress)

    # --- prediction on analysed sentences (also used by the evaluation) ------------------------

    def frames(self, doc) -> list[Predicted]:
        """Frame instances of a sentence in spoken order, with confidence and alternative frames."""
        if not len(doc):
            return []
        base = F.token_features(doc)
        tags, marginals = self.task_tagger.read(base)
        spans = [sp for sp in _unlabelled_spans(tags) if not asks_state(doc, *sp)]
        labels = _frame_labels(self.task_tagger.labels)
        lemmas = [b["lemma"] for b in base]
        if not spans:
            spans = _lexicon_span(base, marginals, self.units, _question_copulas(doc),
                                  frozenset(t.i for t in doc if asks_state(doc, t.i, t.i + 1)))
        finding_out = catalogue.finding_out()
        finding = frozenset(i for i, tag in enumerate(tags) if tag[2:] in finding_out)
        leads, conditions = catalogue.clause_leads(), catalogue.condition_words()
        # the grammar's spans are tasks by the grammar's evidence (a conjoined catalogue verb evokes one in 79 of
        # HuRIC's 79 cases), not by the tagger's, which missed them: only their frame is uncertain ...
        conjoined = _conjoined_verbs(doc, lemmas, spans, self.units, leads, conditions, finding)
        added = _untagged(conjoined, spans) + _relative_copulas(doc, lemmas, spans, self.units)
        # ... and so are the tagger's own that the grammar would have added ("take the newspaper from bob and give it
        # to alice": the giving 0.38, asked "Is this task similar to giving?")
        vouched = {s for s, _ in added} | ({s for s, _ in conjoined} & {s for s, _ in spans})
        spans = sorted(spans + added)
        out = []
        for start, end in spans:
            detected = 1.0 if start in vouched else _detected(marginals, start, end)
            crf = _crf_frames(marginals, start, end, labels)
            clf = self.frame_classifier.distribution(F.sentence_features(doc, base, (start, end), spans))
            dist = self._with_argument_evidence(doc, base, (start, end), spans, _mix(crf, clf, self.classifier_weight))
            dist = _unit_reading(doc, lemmas, start, end, dist, self.units, self.unit_frames)
            ranked = sorted(dist.items(), key=lambda kv: -kv[1])
            name, p = ranked[0]
            alts = [(lab, round(detected * q, 4)) for lab, q in ranked[1:] if q >= MIN_ALTERNATIVE]
            s, e = F.unit_extent(lemmas, start, end, name)
            if any(s < o[1] and o[0] < e for o in spans if o != (start, end)):
                s, e = start, end
            out.append(Predicted(name, s, e, max(min(detected * p, 1.0), 1e-6), alts))
        return out

    def _with_argument_evidence(self, doc, base, span: tuple[int, int], spans: Sequence[tuple[int, int]],
                                dist: dict[str, float]) -> dict[str, float]:
        """A span's frame distribution reweighted by how well each candidate frame's arguments fit it.

        The verb and the sentence leave "take the mug to the table" between
        carrying and picking up; the arguments the extractor finds under each
        reading decide it ("to the table" is a role only one of them has).
        Only the candidates worth offering as alternatives are rescored; the
        mass they share stays theirs, so the alternatives remain comparable.
        """
        if not (LABELLING_WEIGHT or ROLE_FIT_WEIGHT):
            return dist
        candidates = [f for f, q in dist.items() if q >= MIN_ALTERNATIVE]
        if len(candidates) < 2:
            return dist
        lemmas = [b["lemma"] for b in base]
        scores = {}
        for f in candidates:
            lu = F.unit_extent(lemmas, *span, f)
            if any(lu[0] < o[1] and o[0] < lu[1] for o in spans if o != span):
                lu = span
            labelling, role_fit = self._argument_fit(doc, base, lu, f, spans)
            scores[f] = math.log(dist[f]) + LABELLING_WEIGHT * labelling + ROLE_FIT_WEIGHT * role_fit
        top = max(scores.values())
        mass = sum(dist[f] for f in candidates)
        rescored = _normalize({f: math.exp(v - top) for f, v in scores.items()})
        return {**dist, **{f: mass * q for f, q in rescored.items()}}

    def _role_of(self, doc, s: int, e: int, task: Task) -> tuple[str, float] | None:
        """The role classifier's best role of the span ``s:e`` for the task's frame (None where it allows none)."""
        allowed = self.roles.get(task.frame)
        if not allowed:
            return None
        return self.role_classifier.best(F.role_features(doc, F.token_features(doc), s, e,
                                                         (task.lu_start, task.lu_end), task.frame), allowed)

    def _argument_fit(self, doc, base, lu: tuple[int, int], name: str,
                      predicates: Sequence[tuple[int, int]]) -> tuple[float, float]:
        """Log-probability of the extractor's best labelling under frame ``name``, and of its spans having its roles."""
        x = F.predicate_features(doc, base, lu, name, predicates)
        tags, p = self.argument_tagger.best(x)
        allowed = self.roles.get(name, frozenset())
        fit = 0.0
        for s, e, _ in _trimmed(doc, from_iob(tags)):
            if e <= lu[0] or s >= lu[1]:
                dist = self.role_classifier.distribution(F.role_features(doc, base, s, e, lu, name))
                fit += math.log(max(sum(q for r, q in dist.items() if r in allowed), 1e-6))
        return math.log(max(p, 1e-12)), fit

    def arguments(self, doc, frame: tuple[int, int], name: str,
                  predicates: Sequence[tuple[int, int]]) -> list[tuple[int, int, str, float]]:
        """Frame elements of one frame instance: (start, end, role, probability)."""
        base = F.token_features(doc)
        x = F.predicate_features(doc, base, frame, name, predicates)
        tags, marginals = self.argument_tagger.read(x)
        spans = [sp for sp in _trimmed(doc, from_iob(tags)) if sp[1] <= frame[0] or sp[0] >= frame[1]]
        if not spans:
            return []
        target = F.span_root(doc, *frame)
        spans = [part for sp in spans for part in _verb_phrases(doc, sp, target)]
        conditions = frozenset() if name in catalogue.finding_out() else catalogue.condition_words()
        spans = _before_clauses(doc, spans, predicates, catalogue.clause_leads(), conditions)
        spans = _outside_clauses(doc, spans, [p for p in predicates if p != frame], catalogue.clause_leads(), conditions)
        spans = _before_clauses(doc, spans, _reason_verbs(doc, catalogue.reason_words()), frozenset(),
                                catalogue.reason_words())
        dists = [self.role_classifier.distribution(F.role_features(doc, base, s, e, frame, name), self.roles.get(name))
                 for s, e, _ in spans]
        roles = _distinct_roles(doc, [(s, e) for s, e, _ in spans], dists, catalogue.conjunctions())
        return [(s, e, role, p * span_probability(marginals, s, e, label))
                for (s, e, label), (role, p) in zip(spans, roles)]

    def element_spans(self, doc) -> list[tuple[int, int, str, float]]:
        """Frame elements of a sentence with no frame given (the argument-type predictor)."""
        if not len(doc):
            return []
        base = F.token_features(doc)
        x = F.argument_type_features(doc, base)
        tags, marginals = self.type_tagger.read(x)
        spans = _trimmed(doc, from_iob(tags))
        if not spans:
            return []
        verbs = self.task_tagger.read(base)[1] if self.type_stacker is not None else []
        labels = _frame_labels(self.task_tagger.labels)
        out = []
        for s, e, p_span in _resegmented(doc, base, spans, marginals, self.type_boundary_classifier,
                                         lambda s, e: _anchor(doc, s, e), ""):
            x_role = F.role_features(doc, base, s, e, _anchor(doc, s, e))
            if self.type_stacker is not None:
                role, p = self.type_stacker.best(x_role | _verb_frames(verbs, _anchor(doc, s, e), labels, x_role))
            else:
                role, p = self.type_classifier.best(x_role)
            if p * p_span >= MIN_ARGUMENT_TYPE:
                out.append((s, e, role, p * p_span))
        return out

    # --- public parsing -------------------------------------------------------------------------

    def parse(self, text: str) -> ParsedInstruction:
        """The tasks of a raw instruction, tokenized by spaCy."""
        doc, words = self._text(text)
        return self._instruction(text, doc, words)

    def parse_tokens(self, words: list[str]) -> ParsedInstruction:
        """The tasks of a pre-tokenized instruction (a HuRIC command)."""
        words = [w for w in words if w and not w.isspace()]
        if not words:
            raise InputError("empty instruction")
        _check_length(len(words))
        doc = docs_from_words([words])[0]
        return self._instruction(" ".join(words), doc, list(words))

    def argument_types(self, text: str) -> list[Argument]:
        """Frame elements of an instruction without their tasks (roles only), for the dialogue."""
        doc, words = self._text(text)
        return [self._argument(doc, words, s, e, role, p) for s, e, role, p in self.element_spans(doc)]

    # --- helpers ----------------------------------------------------------------------------------

    @staticmethod
    def _text(text: str):
        if not isinstance(text, str) or not text.strip():
            raise InputError("empty instruction")
        _check_length(len(text.split()))
        doc, words = doc_from_text(text.strip())
        if doc is None:
            raise InputError("empty instruction")
        return comma_after_clause(doc, words, catalogue.condition_words() | frozenset().union(*catalogue.ordering()))

    @staticmethod
    def _argument(doc, words, start, end, role, p) -> Argument:
        head = F.semantic_head(doc, start, end)
        return Argument(role=role, text=" ".join(words[start:end]), start=start, end=end,
                        head=words[head].lower(), confidence=round(p, 4))

    def _instruction(self, text: str, doc, words: list[str], reported: bool = True) -> ParsedInstruction:
        predicted = self.frames(doc)
        lus = [p.lu for p in predicted]
        tasks = []
        for p in predicted:
            args = [self._argument(doc, words, s, e, role, q) for s, e, role, q in
                    self.arguments(doc, p.lu, p.name, lus)]
            tasks.append(Task(frame=p.name, lexical_unit=" ".join(words[p.start:p.end]),
                              confidence=round(p.confidence, 4), arguments=args,
                              lu_start=p.start, lu_end=p.end, alternatives=p.alternatives))
        parsed = ParsedInstruction(text=text, tokens=list(words), tasks=tasks,
                                   lemmas=[t.lemma_.lower() for t in doc], tags=[t.pos_ for t in doc],
                                   phrases=F.phrases(doc))

        def make(s: int, e: int, role: str, p: float) -> Argument:
            return self._argument(doc, words, s, e, role, p)

        parsed = drop_unasked(parsed, doc, catalogue.speaker_subjects(), catalogue.reason_words())
        parsed = read_possession(parsed, doc, catalogue.possession(), make, catalogue.condition_words())
        types = functools.cache(lambda: self.element_spans(doc))  # the argument-type predictor, run at most once
        parsed = claim_unclaimed(parsed, doc, self.roles, types, make)
        parsed = claim_clauses(parsed, doc, functools.partial(self._role_of, doc), make)
        parsed = join_partitives(parsed, doc)
        parsed = drop_stranded(parsed, doc, make)
        parsed = drop_addressee(parsed, doc, catalogue.addressees(), make)
        parsed = split_lists(parsed, doc, catalogue.conjunctions(),
                             lambda: [(s, e, role) for s, e, role, _ in types()], catalogue.exclusions())
        parsed = order_tasks(parsed, doc, *catalogue.ordering())
        if reported:
            parsed = read_reported(parsed, doc, catalogue.reported(), self._asked_directly)
        parsed = mark_conditions(parsed, doc, catalogue.condition_words(), catalogue.finding_out())
        parsed = mark_statements(parsed, doc)
        parsed = mark_unattended(parsed, doc)
        return ask_once(parsed, doc, _question_marks(), catalogue.finding_out())

    def _asked_directly(self, words: list[str]) -> ParsedInstruction:
        """The tasks of a question a reporting verb's clause asks, said directly (nlu/reported.py); not read for
        reported questions again."""
        return self._instruction(" ".join(words), doc_from_said(words), list(words), reported=False)


def _check_length(words: int) -> None:
    """Refuse a text longer than the setting allows before spaCy and the taggers spend minutes on it."""
    limit = config.max_words()
    if limit and words > limit:
        raise InputError(f"instruction too long: {words} words, at most {limit} (TCAR_ASP_MAX_WORDS sets the limit)")


#: Weight of the boundary classifier against the argument-type tagger when deciding a cut between two phrases.
BOUNDARY_WEIGHT = 0.5


def _frame_labels(tags: Sequence[str]) -> list[str]:
    return sorted({t[2:] for t in tags if t != OUTSIDE})


def _verb_frames(marginals, anchor: tuple[int, int], labels: Sequence[str], role: dict) -> dict:
    """What the task CRF believes the governing verb evokes, as features for an argument's role with no frame given.

    The verb's lexicon frames alone leave "take" between bringing and taking;
    the CRF has read the rest of the sentence.
    """
    crf = _crf_frames(marginals, *anchor, labels)
    f = {f"tt:{lab}": p for lab, p in crf.items() if p >= MIN_ALTERNATIVE}
    if _detected(marginals, *anchor) >= 0.5 and crf:
        top = max(crf.items(), key=lambda kv: kv[1])[0]
        f["tt.top"] = top
        for key in ("first", "head", "rel", "const.dep|first", "root.dep", "path"):
            f[f"tt.top|{key}"] = f"{top}|{role[key]}"
    return f


def _distinct_roles(doc, spans: Sequence[tuple[int, int]], dists: Sequence[dict[str, float]],
                    conjunctions: frozenset[str]) -> list[tuple[str, float]]:
    """Each span's role, no role twice in one frame instance unless the spans are members of one list.

    The role of each span is chosen on its own, so two spans may get the same role ("search
    [the living room] for [my mobile phone]", both Sought_entity; "bring [slowly] the box [near
    the counter]", both Goal), which HuRIC's annotation almost never has (2 of 763 frames, both
    lists: "go to the kitchen and then in the bathroom").  The most probable (span, role) pairs are
    taken first; a role taken by a span not joined to this one by a conjunction is not offered
    again, so the span gets its next role.  A span left with no role keeps its best one.
    """
    def joined(i: int, j: int) -> bool:
        (a, b), (c, d) = sorted((spans[i], spans[j]))
        return any(t.lower_ in conjunctions for t in doc[b:c + 1])

    chosen: dict[int, tuple[str, float]] = {}
    for p, i, role in sorted(((p, i, r) for i, d in enumerate(dists) for r, p in d.items()), reverse=True):
        if i in chosen or any(r == role and not joined(i, j) for j, (r, _) in chosen.items()):
            continue
        chosen[i] = (role, p)
    return [chosen.get(i) or max(d.items(), key=lambda kv: kv[1]) for i, d in enumerate(dists)]


def _unit_reading(doc, lemmas: Sequence[str], start: int, end: int, dist: dict[str, float],
                  units: frozenset[tuple[str, ...]] = frozenset(),
                  learned: frozenset[tuple[tuple[str, ...], str]] = frozenset()) -> dict[str, float]:
    """The distribution with a frame the catalogue lists for the span's unit on top.

    The unit is the catalogue's multi-word unit the span is part of ("let go", "go along"),
    else the span's own words ("watch", "reach").  Said once or twice in the corpus, such a
    unit is left by the taggers to the frame its verb or its neighbours most often evoke
    ("go": Motion; "watch the tv": switching it on; "reach the dining room": Taking); the
    catalogue says what the unit evokes.  When the taggers' first frame is neither one of the
    unit's nor one the training data has for it (``learned``: HuRIC has "open the cold water"
    switching, which the catalogue leaves to Closure), the unit's frame they rate highest and
    their first swap probabilities, so the taggers' reading stays an alternative the world
    may still prefer.  A unit the catalogue does not list is left alone, and so is a single
    word the training data never has as a unit (``units``, the lemmas of ``learned``): a verb the taggers never saw evoke a frame is
    the dialogue's to ask about ("drop it in the trash can": the catalogue's releasing, meant
    as placing), as in :func:`_lexicon_span`.
    """
    unit = F.enclosing_unit(doc, lemmas, start, end)
    if unit is not None and len(unit[0]) != 1:
        return dist
    words = tuple(lemmas[unit[1]:unit[2]]) if unit is not None else tuple(lemmas[start:end])
    if unit is None and words not in units:
        return dist
    frames = unit[0] if unit is not None else F.lexicon().get(words, frozenset())
    top = max(dist, key=dist.get) if dist else None
    if not frames or top is None or top in frames or (words, top) in learned:
        return dist
    frame = max(sorted(frames), key=lambda f: dist.get(f, 0.0))
    out = dict(dist)
    out[frame], out[top] = dist[top], dist.get(frame, 0.0)
    return out


def _crf_frames(marginals, start: int, end: int, labels: Sequence[str]) -> dict[str, float]:
    """The task CRF's distribution over the frame of one span."""
    return _normalize({lab: span_probability(marginals, start, end, lab) for lab in labels})


def _detected(marginals, start: int, end: int) -> float:
    """Mean probability that the tokens of a span belong to some argument."""
    return sum(1.0 - marginals[k].get(OUTSIDE, 0.0) for k in range(start, end)) / (end - start)


def _fit_boundaries(docs, bases, instances) -> Classifier | None:
    """Train the split/join classifier on the phrase boundaries inside gold arguments and between adjacent ones.

    ``instances`` holds, per sentence, (predicate span, frame name, elements)
    triples; with no frame name only the first element is looked inside (the
    second is there to give the cut after it).  Tried on the argument
    extractor too (with its frames), it did not improve 10-fold CV there.
    """
    xs, ys = [], []
    for doc, base, sentence in zip(docs, bases, instances):
        for lu, name, elements in sentence:
            els = [el for el in elements if el.end <= lu[0] or el.start >= lu[1]]
            for el in els[:1] if not name else els:
                for b in F.phrase_boundaries(doc, lu, el.start, el.end):
                    xs.append(F.boundary_features(doc, base, b, lu, name))
                    ys.append("join")
            for b in {el.start for el in els} & {el.end for el in els}:
                if F.phrase_boundaries(doc, lu, b - 1, b + 1):
                    xs.append(F.boundary_features(doc, base, b, lu, name))
                    ys.append("split")
    if len(set(ys)) < 2:
        return None
    return Classifier.fit(xs, ys)


def _next(el, frames):
    """The element that follows ``el`` right after it, if any (a pair the type predictor must cut between)."""
    return [o for o in sentence_elements(frames) if o.start == el.end][:1]


def _resegmented(doc, base, spans, marginals, classifier, anchor_of, name: str):
    """The tagger's spans, cut or joined where two phrases of the predicate meet as the boundary classifier says.

    Each run of adjacent spans keeps the tagger's cuts that are not between two
    phrases of its predicate (``anchor_of`` the run); at those that are, a cut
    is made where the classifier, mixed with the tagger's belief that an
    argument begins there, puts one.
    """
    probs = {(s, e): span_probability(marginals, s, e, label) for s, e, label in spans}
    if classifier is None:
        return [(s, e, probs[(s, e)]) for s, e, _ in spans]
    out, run = [], []
    for s, e, _ in spans + [(-1, -1, "")]:
        if run and s == run[-1][1]:
            run.append((s, e))
            continue
        if run:
            out += _recut(doc, base, run, probs, marginals, classifier, anchor_of(*run[0]), name)
        run = [(s, e)]
    return out


def _recut(doc, base, run, probs, marginals, classifier, anchor, name):
    start, end = run[0][0], run[-1][1]
    cuts = {s for s, _ in run[1:]}
    points = set(F.phrase_boundaries(doc, anchor, start, end))
    keep = {c for c in cuts if c not in points}
    for b in points:
        clf = classifier.distribution(F.boundary_features(doc, base, b, anchor, name))
        begin = sum(v for k, v in marginals[b].items() if k.startswith("B-"))
        crf = begin / max(1.0 - marginals[b].get(OUTSIDE, 0.0), 1e-6)
        if _mix({"split": crf, "join": 1.0 - crf}, clf, BOUNDARY_WEIGHT)["split"] > 0.5:
            keep.add(b)
    if keep == cuts:
        return [(s, e, probs[(s, e)]) for s, e in run]
    edges = [start, *sorted(keep), end]
    return [(s, e, _detected(marginals, s, e)) for s, e in zip(edges, edges[1:])]


def _verb_phrases(doc, span: tuple[int, int, str], target) -> list[tuple[int, int, str]]:
    """A span the extractor ran over two noun phrases of the task's verb, cut into them ("is [the mug a cup]").

    spaCy reads "is the mug a cup" as the copula with a subject and an attribute; the extractor,
    which rarely saw a question of category, tags the two as one argument.  No argument in HuRIC
    is made of several nominal phrases each hung on the task's verb (0 of its 1,330 frame elements), so
    such a span is two arguments, each then given its own role.  "the tv in the living room", with
    the "in" phrase hung on the verb, is not cut: its second part is a preposition's.  Nor is any
    made of such a phrase and an apposition spaCy hangs on it (spaCy finds none in HuRIC's 656
    commands), which is how it reads the same two phrases when it misses the second's own link
    to the verb: "bring [me] [both of the mugs]", "is [the book] [a mug]".
    """
    s, e, label = span
    roots = F.roots(doc, s, e)
    if not all(r.pos_ in F.NOMINAL and r.head.i == target.i for r in roots):
        return [span]
    parts = sorted(roots + [t for r in roots for t in r.children if t.dep_ == "appos" and s < t.left_edge.i < e],
                   key=lambda t: t.i)
    if len(parts) < 2:
        return [span]
    starts = [s] + [max(t.left_edge.i, s) for t in parts[1:]]
    return [(a, b, label) for a, b in zip(starts, starts[1:] + [e])]


def _before_clauses(doc, spans, predicates: Sequence[tuple[int, int]], leads: frozenset[str],
                    conditions: frozenset[str] = frozenset()):
    """Spans cut before another task's clause they run into, one led by one of ``leads`` ("close [the fridge] after
    taking the juice", the extractor's Container_portal "the fridge after taking the juice") or marked by one of
    ``conditions`` ("close [the fridge] if it is open"); a relative clause ("take the coke that is in the kitchen",
    HuRIC's Theme) is no such clause."""
    out = []
    for s, e, label in spans:
        starts = [x for p, _ in predicates if s < p < e and (x := _clause_start(doc, p, leads, conditions)) is not None
                  and x >= s]
        if starts:
            e = min(starts)
            while e > s and doc[e - 1].lower_ in leads:
                e -= 1
        if s < e:
            out.append((s, e, label))
    return out


def _outside_clauses(doc, spans, predicates: Sequence[tuple[int, int]], leads: frozenset[str],
                     conditions: frozenset[str] = frozenset()):
    """Spans not wholly inside another task's clause led by one of ``leads`` or marked by one of ``conditions``
    (``predicates``: the other tasks' verbs): "if the bedroom door is open, close it" had the closing's Agent "is
    open", the condition's words."""
    clauses = [(x, doc[p].right_edge.i + 1) for p, _ in predicates
               if (x := _clause_start(doc, p, leads, conditions)) is not None]
    return [(s, e, label) for s, e, label in spans if not any(x <= s and e <= c for x, c in clauses)]


def _reason_verbs(doc, reasons: frozenset[str]) -> list[tuple[int, int]]:
    """The verbs of the clauses one of ``reasons`` marks ("since i am cold"), which say why and are no task
    (nlu/unasked.py): an argument ends before them ("close [the window] since i am cold")."""
    return [(t.i, t.i + 1) for t in doc if t.i > 0 and _led_by(t, reasons)]


def _clause_start(doc, p: int, leads: frozenset[str], conditions: frozenset[str]) -> int | None:
    """Where the clause of the predicate at ``p`` starts: the lead word right before it ("after taking the juice"),
    or the first word of a clause one of ``conditions`` marks ("if it is open"); None for any other predicate."""
    if doc[p - 1].lower_ in leads:
        return p - 1
    return doc[p].left_edge.i if _led_by(doc[p], conditions) else None


def _trimmed(doc, spans):
    """Spans without leading or trailing punctuation, interjections or the catalogue's ``[courtesy]`` words: HuRIC
    has no punctuation, so the taggers never learnt to stop at it, and none of its arguments starts or ends with an
    interjection ("find [it] please", where the extractor took "it please" and its head "please") or a courtesy
    ("take [the book] thanks" had the Goal "thanks": "There are no thanks in this world.")."""
    courtesy = catalogue.courtesy()
    out = []
    for s, e, label in spans:
        while s < e and (n := _edge_length(doc, s, e, courtesy, True)):
            s += n
        while e > s and (n := _edge_length(doc, s, e, courtesy, False)):
            e -= n
        if s < e:
            out.append((s, e, label))
    return out


def _edge_length(doc, s: int, e: int, courtesy: frozenset[tuple[str, ...]], first: bool) -> int:
    """How many words to cut off the span ``s:e`` at its start (``first``) or end: one punctuation mark or
    interjection, or the words of a courtesy (``courtesy``: "thank you"); 0 for none."""
    if _edge_word(doc[s] if first else doc[e - 1]):
        return 1
    if not first and (n := _dangling(doc, s, e)):
        return n
    words = [t.lower_ for t in doc[s:e]]
    found = [len(c) for c in courtesy
             if len(c) <= len(words) and tuple(words[:len(c)] if first else words[-len(c):]) == c]
    return max(found, default=0)


def _dangling(doc, s: int, e: int) -> int:
    """How many words at the end of the span ``s:e`` begin what was never said: an article spaCy makes the phrase's
    head, for want of its noun, with the prepositions it hangs on ("go [to the]": "There is no the in this world."),
    a subordinating conjunction with no clause in the span ("check [if]"; not a wh-adverb, "[where]", which stands
    for a place), or a preposition with no object that is no adverb either ("bring the mug [to]", "get [out of]";
    "turn it [on]" and "come [behind]" end in an adverb, as 19 of HuRIC's gold arguments do). None of HuRIC's gold
    arguments ends so."""
    last = doc[e - 1]
    if last.pos_ == "SCONJ" and last.tag_ == "IN" and not any(last.children) and not s <= last.head.i < e - 1:
        return 1
    if last.tag_ in ("IN", "TO") and (last.pos_ == "ADP" or last.dep_ == "prep") and not any(last.children) \
            and _adverbs() and last.lower_ not in _adverbs():
        return 1
    if "Art" not in last.morph.get("PronType") or last.dep_ == "det":
        return 0
    n = 1
    while e - n - 1 >= s and doc[e - n - 1].pos_ == "ADP" and doc[e - n].head.i == e - n - 1:
        n += 1
    return n


@functools.lru_cache(maxsize=1)
def _adverbs() -> frozenset[str]:
    """The adverbs of the lemmatizer's (WordNet's) index: the prepositions among them may end a phrase alone.  With
    another lemmatizer the index is empty, and no preposition is taken for a dangling one."""
    return lemma_index(load_spacy(), "adv")


def _edge_word(token) -> bool:
    return token.is_punct or token.pos_ == "INTJ"


def _lexicon_span(base: Sequence[dict], marginals, learned: frozenset[tuple[str, ...]],
                  asking: frozenset[int] = frozenset(), stating: frozenset[int] = frozenset()) -> list[tuple[int, int]]:
    """For a sentence the task tagger found no task in, the verb most likely to evoke one among the
    catalogue's lexical units that the tagger learned from ([] if it has none); an auxiliary
    counts only where it asks (``asking``, :func:`_question_copulas`), and a participle naming
    the state it asks about (``stating``) not at all.

    A command ("turn left", "veer to the left") whose construction is rare in the corpus can
    be tagged all outside, and the robot would answer that it did not understand; the
    catalogue says the verb evokes a frame, and the tagger's marginals say which verb and
    how sure it is (the task keeps that low confidence, so the dialogue may still ask what
    kind of task it is).  A verb the tagger never saw evoke a frame is left to the
    dialogue's questions about novel verbs: its marginals say nothing about its frame.
    """
    lemmas = [b["lemma"] for b in base]
    found = []
    for i in range(len(base)):
        if (base[i]["pos"] != "VERB" and i not in asking) or i in stating:
            continue
        end = _learned_unit_end(lemmas, i, learned)
        if end is not None:
            found.append((_detected(marginals, i, i + 1), i, end))
    return [max(found)[1:]] if found else []


def _question_copulas(doc) -> frozenset[int]:
    """The auxiliaries that head a question: a wh-word before them in their phrase ("where is
    bob", "which cup is mine"; also in a clause a verb takes, "tell me where the book is") or, heading
    the sentence, their subject after them ("is the fridge open", "are there any apples").

    A copula that states something ("the kitchen is nice") evokes no task, but one that asks
    is a request to be told, which the tagger misses where HuRIC has few questions of that
    shape (it finds "where is my phone", not "where is bob").
    """
    out = set()
    for t in doc:
        if t.pos_ != "AUX" or t.dep_ not in ("ROOT", "ccomp"):
            continue
        wh_before = any(w.tag_.startswith("W") and w.i < t.i for w in t.subtree)
        subject_after = any(c.dep_ in F.SUBJECTS and c.i > t.i for c in t.children)
        if wh_before or (subject_after and t.dep_ == "ROOT"):
            out.add(t.i)
    return frozenset(out)


def _conjoined_units(doc, lemmas: Sequence[str], spans: Sequence[tuple[int, int]],
                     learned: frozenset[tuple[str, ...]], leads: frozenset[str],
                     conditions: frozenset[str] = frozenset(),
                     finding: frozenset[int] = frozenset()) -> list[tuple[int, int]]:
    """Verbs (a copula too) the task tagger left outside although they are conjoined to a task's verb, or start a
    clause of it after one of ``leads``, and are catalogue units it learned from: "go in front of the main door and
    open it", "the tv is on and the radio is off", "go to the kitchen then come back", "close the fridge after
    taking the juice".

    In HuRIC every conjoined such verb (79 of 79) evokes a task; the tagger, which reads words and their
    neighbours, now and then misses one after a long first clause (HuRIC has no verb after "then", "after" or
    "before").  The span's frame is then the taggers' as for any span; its confidence is that frame's share, the
    task itself being the grammar's finding (the marginals would give it a low one, and a question on a task the
    person plainly asked for: "close the fridge after taking the juice" asked "Is this task similar to taking?").
    So is the verb of a clause one of ``conditions`` leads ("close the fridge if it is open":
    nlu/conditional.py), but not of one hanging on a verb the tagger reads as finding something out (``finding``:
    HuRIC's "check if the oven is hot" is one Inspecting, the clause its Desired_state).
    """
    return _untagged(_conjoined_verbs(doc, lemmas, spans, learned, leads, conditions, finding), spans)


def _untagged(units: Sequence[tuple[int, int]], spans: Sequence[tuple[int, int]]) -> list[tuple[int, int]]:
    """The units that start outside every one of the tagger's spans."""
    return [u for u in units if not any(s <= u[0] < e for s, e in spans)]


def _conjoined_verbs(doc, lemmas: Sequence[str], spans: Sequence[tuple[int, int]],
                     learned: frozenset[tuple[str, ...]], leads: frozenset[str],
                     conditions: frozenset[str] = frozenset(),
                     finding: frozenset[int] = frozenset()) -> list[tuple[int, int]]:
    """The verbs :func:`_conjoined_units` takes, whether the tagger left them outside or not: conjoined to the verb
    of a task other than their own (Parser.frames vouches for those the tagger found)."""
    out = []
    for t in doc:
        host = _clause_host(doc, t, leads)
        if host is None and _led_by(t, conditions) and not finds_out(t, spans, finding):
            host = t.head.i
        if not _clause_verb(t) or host is None or not any(s <= host < e and not s <= t.i < e for s, e in spans):
            continue
        end = _learned_unit_end(lemmas, t.i, learned)
        if end is not None:
            out.append((t.i, end))
    return out


def _relative_copulas(doc, lemmas: Sequence[str], spans: Sequence[tuple[int, int]],
                      learned: frozenset[tuple[str, ...]]) -> list[tuple[int, int]]:
    """Copulas with a subject of their own heading a clause a wh-adverb opens, relative, adverbial or complement ("go to
    the table where the book is", which spaCy hangs on "go"), that the task tagger left outside.

    HuRIC annotates the copula of each of its nine relative clauses ("take the coke that is in the kitchen") as a
    Being_located task, and the tagger finds them; it misses the one after "where", which HuRIC does not have,
    and the rules then cannot read the clause as saying which table (rules/world.lp where_clause/4).  A clause a
    relative pronoun opens stays the tagger's: "the mug that is not red" is the mug's description, which the
    rules read in its words (a task of its own made it two mugs to bring).  So is a clause spaCy makes the verb's
    complement after its object ("bring the mug where the book is": the extractor gave the clause's words no role, and
    the robot brought the mug to the speaker; the rules read the clause as where it goes, world.lp where_is/5), not
    right after the verb ("go where the mug is", whose words the rules read as where to go, world.lp loose_word/3).
    """
    out = []
    for t in doc:
        if t.dep_ not in ("relcl", "advcl", "ccomp") or t.pos_ != "AUX" or t.left_edge.tag_ != "WRB":
            continue
        if t.dep_ == "ccomp" and t.left_edge.i <= t.head.i + 1:  # "go where the mug is": where to go, no question
            continue
        if not _clause_verb(t) or any(s <= t.i < e for s, e in spans):
            continue
        end = _learned_unit_end(lemmas, t.i, learned)
        if end is not None:
            out.append((t.i, end))
    return out


def _question_marks() -> frozenset[str]:
    """The words that open a yes-or-no question in a clause (the catalogue's ``[reported]`` marks; else ``[condition]``)."""
    reported = catalogue.reported()
    return reported.marks if reported is not None else catalogue.condition_words()


def _led_by(t, words: frozenset[str]) -> bool:
    """Whether ``t`` heads an adverbial clause one of ``words`` marks ("if it is open")."""
    return t.dep_ == "advcl" and marked_by(t, words)


def _clause_verb(t) -> bool:
    """A verb, or a copula with a subject of its own ("the radio is off"; not "be careful", said to the robot)."""
    return t.pos_ == "VERB" or (t.pos_ == "AUX" and any(c.dep_ in ("nsubj", "expl", "attr") for c in t.children))


def _clause_host(doc, t, leads: frozenset[str]) -> int | None:
    """The position of the verb ``t`` is conjoined to, or whose clause it starts after one of ``leads`` (spaCy's
    ``dep`` or ``ccomp`` after "then", the ``pcomp`` of "after"); None otherwise."""
    if t.dep_ == "conj":
        return t.head.i
    if t.dep_ == "pcomp" and t.head.lower_ in leads and t.head.head.i != t.head.i:
        return t.head.head.i
    if t.dep_ in ("dep", "ccomp", "advcl") and t.i > 0 and doc[t.i - 1].lower_ in leads:
        return t.head.i
    return None


def _learned_unit_end(lemmas: Sequence[str], i: int, learned: frozenset[tuple[str, ...]]) -> int | None:
    """Where the longest catalogue unit the tagger learned from that starts at token ``i`` ends (None: none does)."""
    lengths = [len(u) for u in F.lexicon() if u in learned and tuple(lemmas[i:i + len(u)]) == u]
    return i + max(lengths) if lengths else None


def _unlabelled_spans(tags: Sequence[str]) -> list[tuple[int, int]]:
    """Frame-evoking spans regardless of label (B- opens, I- continues whatever its label)."""
    spans, start = [], -1
    for i, tag in enumerate(list(tags) + [OUTSIDE]):
        if start >= 0 and not tag.startswith("I-"):
            spans.append((start, i))
            start = -1
        if tag.startswith("B-") or (tag.startswith("I-") and start < 0):
            if start >= 0:
                spans.append((start, i))
            start = i
    return spans


def _normalize(dist: dict[str, float]) -> dict[str, float]:
    total = sum(dist.values())
    return {k: v / total for k, v in dist.items()} if total > 0 else dist


def _mix(a: dict[str, float], b: dict[str, float], weight: float) -> dict[str, float]:
    """Geometric mixture of two distributions (weight on b), renormalized."""
    keys = set(a) | set(b)
    eps = 1e-6
    return _normalize({k: math.exp((1 - weight) * math.log(a.get(k, 0.0) + eps)
                                   + weight * math.log(b.get(k, 0.0) + eps)) for k in keys})


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass

    def close(self) -> None:
        pass


def _progress(total: int, show: bool, desc: str):
    if not show:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="step", leave=False)
