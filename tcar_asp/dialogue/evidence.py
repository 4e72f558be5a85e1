"""What the parser knows beyond its best parse, for ranking task types: soft roles and frames at any verb.

The paper's T' uses the argument-type predictor's best role per span.  On a
novel verb that best role is often the one the verb's likeliest frame would
give ("the book" of "grasp the book" is Manipulation's Entity, with Theme a
close second); once that frame is refused, the second choice is the
evidence that is left.  Likewise a verb the task tagger left untagged ("keep
the same pace as he has") still has a frame distribution under the parser's
frame classifier and CRF marginals.

The parser has no public call for either yet (proposed: ``Parser.element_roles(doc)``
and ``Parser.frames_at(doc, span)``); until it has, they are computed here
from the CRF objects the parser exposes, and anything missing (a stand-in
parser in tests) falls back to the hard argument types and no distribution.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable, Mapping, Sequence

#: Roles of a span kept in its soft distribution: the best few, each at least this likely.
SOFT_ROLES = 3
MIN_ROLE = 0.01
#: Weight of the verb-free role counts of a span's head against the argument-type predictor's roles
#: (chosen with ``tcar-asp eval dialogue --validate``; 0 turns them off).
HEAD_WEIGHT = 0.5

RoleDistribution = Mapping[str, float]


def _doc(text: str):
    from ..nlu.pipeline import doc_from_text

    doc, _ = doc_from_text(text.strip())
    return doc


def _has(parser, *names: str) -> bool:
    return all(hasattr(parser, n) for n in names)


def head_roles(commands: Iterable) -> dict[str, Counter]:
    """Role counts per lemma of a frame element's semantic head in the corpus, whatever the frame.

    The argument-type predictor's roles depend on the verb ("the book" of
    "grasp" is an Entity); what a head word usually is regardless of the
    verb is the evidence left once the verb's frame has been refused.
    """
    out: dict[str, Counter] = defaultdict(Counter)
    for c in commands:
        lemma = {t.id: t.lemma.lower() for t in c.tokens}
        for f in c.frames:
            for e in f.elements:
                head = _head_id(e)
                if head in lemma:
                    out[lemma[head]][e.role] += 1
    return dict(out)


def _head_id(element) -> int | None:
    """The token id of a corpus frame element's semantic head (its last token when none is annotated)."""
    return element.head if element.head is not None else (element.tokens[-1] if element.tokens else None)


@lru_cache(maxsize=1)
def corpus_head_roles() -> dict[str, Counter]:
    from ..corpus import training_corpus

    return head_roles(training_corpus())


def person_words(world=None) -> frozenset[str]:
    """The words the rules take for a person (world.lp ``person_word/1``: person pronouns, speaker words,
    the world's persons' labels); the default world's when none is given."""
    from ..logic.program import knowledge, program, rule_files

    if world is None:
        return _default_person_words()
    known = knowledge(world, program(rule_files()))
    return frozenset(s.arguments[0].string for s in known.facts.by_signature.get(("person_word", 1), []))


@lru_cache(maxsize=1)
def _default_person_words() -> frozenset[str]:
    from ..kb.world import load_world

    return person_words(load_world(None))


def person_roles(commands: Iterable, words: frozenset[str]) -> Counter:
    """Role counts of the corpus's frame elements whose head is a person word ("bring me": Beneficiary).

    A person the argument-type predictor left out of every span ("keep the same pace as he has") is
    still evidence: it fills the roles persons fill, whatever the verb.
    """
    out: Counter = Counter()
    for c in commands:
        tokens = {t.id: t for t in c.tokens}
        for f in c.frames:
            for e in f.elements:
                head = tokens.get(_head_id(e))
                if head is not None and {head.surface.lower(), head.lemma.lower()} & words:
                    out[e.role] += 1
    return out


@lru_cache(maxsize=4)
def _corpus_person_roles(words: frozenset[str]) -> Counter:
    from ..corpus import training_corpus

    return person_roles(training_corpus(), words)


@dataclass(frozen=True)
class Persons:
    """Person evidence for the soft roles: the words for a person and the roles persons fill."""

    words: frozenset[str]
    roles: Mapping[str, int]

    @classmethod
    def of(cls, world=None, commands: Iterable | None = None) -> "Persons":
        words = person_words(world)
        return cls(words, person_roles(commands, words) if commands is not None else _corpus_person_roles(words))

    def spans(self, doc, spans: Sequence[tuple[int, int, str]]) -> list[dict[str, float]]:
        """A role distribution for each person word outside every argument span."""
        total = sum(self.roles.values())
        if not total:
            return []
        inside = {i for s, e, _ in spans for i in range(s, e)}
        dist = top_roles({r: n / total for r, n in self.roles.items()})
        return [dict(dist) for t in doc if t.i not in inside and t.text.lower() in self.words]


def role_distributions(parser, text: str, doc=None, heads: Mapping[str, Counter] | None = None,
                       head_weight: float | None = None,
                       persons: "Persons | None" = None) -> list[dict[str, float]] | None:
    """Per argument span of the argument-type predictor: its role distribution (best few, renormalised).

    The predictor's distribution is mixed with the corpus role counts of the
    span's head lemma (``heads``, the training corpus's by default: HuRIC's and the examples') with weight
    ``head_weight``.  With ``persons``, every person word outside the spans adds
    the roles persons fill (:class:`Persons`).  None when the parser does not
    expose its argument-type CRFs.
    """
    heads = corpus_head_roles() if heads is None else heads
    w = HEAD_WEIGHT if head_weight is None else head_weight
    if not _has(parser, "type_tagger", "type_classifier"):
        return None
    from ..nlu import features as F
    from ..nlu.parser import _trimmed
    from ..nlu.tagging import from_iob

    doc = doc if doc is not None else _doc(text)
    if doc is None or not len(doc):
        return []
    base = F.token_features(doc)
    spans = _trimmed(doc, from_iob(parser.type_tagger.tags(F.argument_type_features(doc, base))))
    out = []
    for s, e, _ in spans:
        verb, _ = F.governing_verb(F.span_root(doc, s, e))
        dist = parser.type_classifier.distribution(F.role_features(doc, base, s, e, (verb.i, verb.i + 1)))
        counts = heads.get(base[F.semantic_head(doc, s, e)]["lemma"], Counter()) if w > 0 else Counter()
        total = sum(counts.values())
        if total:
            dist = {r: (1 - w) * dist.get(r, 0.0) + w * counts[r] / total for r in set(dist) | set(counts)}
        out.append(top_roles(dist))
    return out + (persons.spans(doc, spans) if persons is not None else [])


def top_roles(dist: Mapping[str, float], k: int = SOFT_ROLES, floor: float = MIN_ROLE) -> dict[str, float]:
    """The best ``k`` roles of at least ``floor`` (always the best one), renormalised."""
    ranked = sorted(dist.items(), key=lambda kv: -kv[1])
    kept = [ranked[0]] + [(r, p) for r, p in ranked[1:k] if p >= floor] if ranked else []
    total = sum(p for _, p in kept) or 1.0
    return {r: p / total for r, p in kept}


def frames_at(parser, text: str, span: tuple[int, int], doc=None) -> dict[str, float]:
    """The parser's frame distribution at a verb (``span``) the task tagger did not tag.

    The same mixture the parser uses for tagged spans (CRF marginals of the
    span's frame labels, and the sentence classifier), without the tagger's
    detection probability, since the span is known to evoke some task here.
    """
    if not _has(parser, "task_tagger", "frame_classifier"):
        return {}
    from ..nlu import features as F
    from ..nlu.parser import _mix, _normalize
    from ..nlu.tagging import OUTSIDE, span_probability

    doc = doc if doc is not None else _doc(text)
    if doc is None or not len(doc):
        return {}
    base = F.token_features(doc)
    marginals = parser.task_tagger.read(base)[1]
    labels = sorted({t[2:] for t in parser.task_tagger.labels if t != OUTSIDE})
    crf = _normalize({lab: span_probability(marginals, span[0], span[1], lab) for lab in labels})
    clf = parser.frame_classifier.distribution(F.sentence_features(doc, base, span, [span]))
    weight = getattr(parser, "classifier_weight", 0.5)
    return dict(sorted(_mix(crf, clf, weight).items(), key=lambda kv: -kv[1]))


def hard_roles(distributions: Sequence[RoleDistribution]) -> set[str]:
    """The best role of every span: the paper's AT_P."""
    return {max(d.items(), key=lambda kv: kv[1])[0] for d in distributions if d}
