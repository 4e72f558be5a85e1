"""The order in which the robot suggests task types: the paper's T'.

The verb of a novel or ambiguous instruction is exactly what the parser cannot
be trusted on, but the roles around it still say a lot ("some water" and "to
the bowl" are a Theme and a Goal whatever the verb).  So the argument-type
predictor's role set AT_P is compared with the role sets AT_D of every task
instance of the training corpus; a task type is as likely as the share of its
instances that contain AT_P.

Two choices the paper leaves open, made here:

* ``AT_P ⊆ AT_D`` (subset or equal) rather than a proper subset: with a proper
  subset, "put the book on the table" ({Theme, Goal}) would not count the
  Placing instances that have exactly a Theme and a Goal, the commonest ones.
* When no instance holds every predicted role (a spurious role, or one the
  corpus rarely annotates), the rarest role is dropped until some instance
  does: a single wrong role then costs a little precision, not the whole list.
  An empty AT_P is contained in every AT_D, so the ranking falls back to how
  common each task type is.

Beyond the paper, measured with ``tcar-asp eval dialogue --validate 3``
(the parser's own mistakes on held-out HuRIC commands) and reported by the
evaluation: the score mixes the counts with the parser's frame distribution
(``parser_weight``, 0.5 by default: the paper's counts alone need far more
questions on those mistakes); a role only refused task types have is
dropped; and after the supported task types the rest follow (``relax``), so
every known type is suggested before the robot gives up.  ``combine =
"product"`` is the Bayesian alternative P_parser(T) · P(AT_P ⊆ AT_D | T).
Ties are broken by the parser, then corpus frequency, then name.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable, Mapping, Sequence

from .. import catalogue
from ..corpus import Command, training_corpus

#: Add-half smoothing of P(AT_P ⊆ AT_D | T) in the product ranking.
LIKELIHOOD_PRIOR = 0.5
#: Probability given to task types the parser did not report (it drops those below 1%).
PARSER_FLOOR = 0.005
#: How the counted subsets are compared: "subset" (AT_P ⊆ AT_D) or "proper" (AT_P ⊂ AT_D, the paper's symbol).
RELATIONS = ("subset", "proper")


@dataclass(frozen=True)
class Ranked:
    frame: str
    probability: float


@dataclass(frozen=True)
class TaskRanker:
    """Task-type instances of the training corpus as (frame, role set) pairs."""

    instances: tuple[tuple[str, frozenset[str]], ...]
    relation: str = "subset"
    backoff: bool = True
    #: Weight of the parser's own frame distribution in the "mix" score (0: the paper's T').
    parser_weight: float = 0.5
    #: Append the task types neither expert supports, so a long dialogue still reaches every known type.
    relax: bool = True
    #: "product": P(T | verb, AT_P) ∝ P_parser(T) · P(AT_P ⊆ AT_D | T); "mix": the weighted mixture.
    combine: str = "mix"
    #: Drop predicted roles that only refused task types have (evidence for nothing left).
    generalise: bool = True
    #: Use every likely role of a span (its role distribution), not only the best one.
    soft_roles: bool = True
    #: Lemmas of the lexical units of the training corpus: a verb outside them is new to the parser.
    units: frozenset[str] = frozenset()

    @classmethod
    def from_commands(cls, commands: Iterable[Command], known: Iterable[str] | None = None,
                      **options) -> "TaskRanker":
        """AT_D of every frame instance whose frame the robot knows (the catalogue's)."""
        known = set(known if known is not None else catalogue.frames())
        commands = list(commands)
        instances = tuple((f.name, frozenset(e.role for e in f.elements))
                          for c in commands for f in c.frames if f.name in known)
        return cls(instances, units=frozenset(lexical_unit_lemmas(commands)), **options)

    def is_new_verb(self, lemmas: Sequence[str]) -> bool:
        """Whether no training frame was evoked by these lemmas (known only when the ranker has units)."""
        return bool(self.units) and " ".join(lemmas).lower() not in self.units

    @property
    def frequency(self) -> Counter:
        return Counter(frame for frame, _ in self.instances)

    def roles_of(self, frame: str) -> frozenset[str]:
        """Every role the corpus annotates for a frame: where a chosen frame's arguments may come from."""
        return frozenset(r for f, roles in self.instances if f == frame for r in roles)

    def _contains(self, at_d: frozenset[str], at_p: frozenset[str]) -> bool:
        return at_p < at_d if self.relation == "proper" else at_p <= at_d

    def counts(self, at_p: Iterable[str]) -> Counter:
        """Instances per task type whose role set contains AT_P (the paper's counts)."""
        at_p = frozenset(at_p)
        return Counter(f for f, at_d in self.instances if self._contains(at_d, at_p))

    def supported_roles(self, at_p: Iterable[str]) -> frozenset[str]:
        """AT_P itself, or with its rarest roles dropped until some instance contains it."""
        roles = frozenset(at_p)
        if not self.backoff:
            return roles
        role_freq = Counter(r for _, rs in self.instances for r in rs)
        while roles and not self.counts(roles):
            roles = roles - {min(roles, key=lambda r: (role_freq[r], r))}
        return roles

    def rank(self, at_p: Iterable[str], exclude: Iterable[str] = (),
             parser: Mapping[str, float] | None = None,
             soft: Sequence[Mapping[str, float]] | None = None) -> list[Ranked]:
        """T': task types by estimated probability, best first, without the excluded ones.

        With ``parser_weight`` 0 this is the paper's T' (only task types some
        instance supports), the parser's distribution only breaking ties;
        above 0 the score is the mixture ``(1 - w) P_AT + w P_parser`` over
        both experts' task types, each renormalised over what is left.
        ``soft`` (one role distribution per argument span) replaces AT_P by
        its expectation when ``soft_roles`` is on: see :meth:`soft_support`.
        """
        excluded = set(exclude)
        if self.generalise and excluded:
            at_p = self.without_refused_roles(at_p, excluded)
        if self.combine == "product":
            return self._product(at_p, excluded, parser or {})
        at = (self.soft_support(soft, excluded) if soft and self.soft_roles else None)
        if at is None:
            at = self.support(at_p, excluded)
        known = {f for f, _ in self.instances}
        parser = _normalised({f: p for f, p in (parser or {}).items() if f not in excluded and f in known})
        w = self.parser_weight
        frames = {f for f, p in at.items() if p > 0} | (set(parser) if w > 0 else set())
        scores = {f: (1 - w) * at.get(f, 0.0) + w * parser.get(f, 0.0) for f in frames}
        freq = self.frequency
        order = sorted(frames, key=lambda f: (-round(scores[f], 9), -parser.get(f, 0.0), -freq[f], f))
        ranked = [Ranked(f, scores[f]) for f in order]
        if self.relax:
            ranked += [Ranked(f, 0.0) for f in self._relaxed(at_p, excluded | set(order))]
        return ranked

    def support(self, at_p: Iterable[str], excluded: set[str]) -> dict[str, float]:
        """P_AT: the paper's normalised counts of instances containing AT_P, over the task types left."""
        counts = self.counts(self.supported_roles(at_p))
        counts = Counter({f: n for f, n in counts.items() if f not in excluded})
        total = sum(counts.values())
        return {f: n / total for f, n in counts.items()} if total else {}

    def soft_support(self, soft: Sequence[Mapping[str, float]], excluded: set[str]) -> dict[str, float] | None:
        """P_AT averaged over the role sets the spans' role distributions allow, each by its probability.

        A role set holding a role that only refused task types have is
        impossible once they are refused, so its weight goes to the others
        ("the book" as Entity once grasping is refused leaves it a Theme).
        None when every role set is impossible (the hard path then applies).
        """
        elsewhere = ({r for f, roles in self.instances if f not in excluded for r in roles}
                     if self.generalise and excluded else None)
        acc: Counter = Counter()
        weight = 0.0
        for roles, p in _assignments([d for d in soft if d]):
            if elsewhere is not None and not roles <= elsewhere:
                continue
            for f, q in self.support(roles, excluded).items():
                acc[f] += p * q
            weight += p
        if weight <= 0:
            return None
        return {f: v / weight for f, v in acc.items()}

    def without_refused_roles(self, at_p: Iterable[str], refused: set[str]) -> frozenset[str]:
        """AT_P without the roles only refused task types have.

        The argument-type predictor names roles as the verb's likely frame
        would ("the book" is the Entity of grasping); once that frame is
        refused, a role no other task type has says nothing about the rest.
        """
        elsewhere = {r for f, roles in self.instances if f not in refused for r in roles}
        return frozenset(r for r in at_p if r in elsewhere)

    def _product(self, at_p: Iterable[str], excluded: set[str], parser: Mapping[str, float]) -> list[Ranked]:
        """The two experts as independent evidence: the parser's P(T | words) times P(AT_P | T) from AT_D.

        The likelihood is add-half smoothed so a task type no instance
        supports is unlikely, not impossible; the parser's distribution gets
        a small floor for the types below its reporting cut-off, and with no
        parser reading at all the corpus frequency stands in for it.
        """
        freq = self.frequency
        counts = self.counts(self.supported_roles(at_p))
        prior = _normalised(dict(freq))
        parser = _normalised({f: p for f, p in parser.items() if f in freq and f not in excluded})
        scores = {f: (counts[f] + LIKELIHOOD_PRIOR) / (n + 2 * LIKELIHOOD_PRIOR)
                  * (parser.get(f, 0.0) + PARSER_FLOOR if parser else prior[f])
                  for f, n in freq.items() if f not in excluded}
        total = sum(scores.values()) or 1.0
        order = sorted(scores, key=lambda f: (-round(scores[f], 12), -parser.get(f, 0.0), -freq[f], f))
        return [Ranked(f, scores[f] / total) for f in order]

    def _relaxed(self, at_p: Iterable[str], listed: set[str]) -> list[str]:
        """The task types no expert supports, from the evidence relaxed role by role (rarest role first).

        Dropping roles until none is left ends at the corpus frequencies, so
        every known task type is suggested at last, the least likely last.
        """
        role_freq = Counter(r for _, rs in self.instances for r in rs)
        roles, out = frozenset(at_p), []
        while True:
            counts = self.counts(roles)
            out += [f for f, _ in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))
                    if f not in listed and f not in out]
            if not roles:
                return out
            roles = roles - {min(roles, key=lambda r: (role_freq[r], r))}


def lexical_unit_lemmas(commands: Iterable[Command]) -> set[str]:
    """The lemmas of every lexical unit of the corpus, as one lower-cased string each."""
    out = set()
    for c in commands:
        lemma = {t.id: t.lemma.lower() for t in c.tokens}
        for f in c.frames:
            out.add(" ".join(lemma[i] for i in f.lexical_unit if i in lemma))
    return out


def _assignments(soft: Sequence[Mapping[str, float]]) -> list[tuple[frozenset[str], float]]:
    """Every combination of one role per span, with its probability (spans independent)."""
    out: list[tuple[frozenset[str], float]] = [(frozenset(), 1.0)]
    for dist in soft:
        out = [(roles | {r}, p * q) for roles, p in out for r, q in dist.items()]
    return out


def _normalised(dist: Mapping[str, float]) -> dict[str, float]:
    total = sum(dist.values())
    return {k: v / total for k, v in dist.items()} if total > 0 else dict(dist)


def parser_distribution(frame: str | None, confidence: float,
                        alternatives: Sequence[tuple[str, float]]) -> dict[str, float]:
    """The parser's frame distribution for one task, from its best frame and alternatives."""
    dist = {f: p for f, p in alternatives}
    if frame:
        dist[frame] = max(confidence, dist.get(frame, 0.0))
    return dist


def default_ranker(**options) -> TaskRanker:
    """The ranker over the parser's training data (the bundled corpus and the examples); options as
    :class:`TaskRanker`'s."""
    return _default_ranker(tuple(sorted(options.items())))


@lru_cache(maxsize=8)
def _default_ranker(options: tuple) -> TaskRanker:
    return TaskRanker.from_commands(training_corpus(), **dict(options))
