"""The paper's WordNet baseline: suggest task types by how similar their usual verbs are to the instruction's.

Only the evaluation uses it.  WordNet is read straight from the dictionary
files of Debian's ``wordnet-base`` (``/usr/share/wordnet``, or the folder in
``TCAR_ASP_WORDNET``) by the small reader below, so no extra Python package
is needed; without the files the baseline is skipped with a note.

Similarity follows NLTK's definitions for verbs (whose hierarchy has many
roots, joined under one simulated root): path similarity is 1 / (1 + the
shortest hypernym path), Wu-Palmer similarity 2·depth(LCS) / (len1 + len2).
A word's similarity to another is the best over their senses; a task type's
similarity to a verb the best over the task's most common training verbs.
"""

from __future__ import annotations

import os
from collections import Counter, defaultdict
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Iterable

from .. import catalogue
from ..corpus import Command, load_corpus
from .strategy import Ranked

#: Where Debian's wordnet-base puts the dictionary files.
DEFAULT_WORDNET_DIR = "/usr/share/wordnet"
#: How many of a task's commonest training verbs stand for it.
VERBS_PER_TASK = 3
MEASURES = ("wup", "path")
_ROOT = "*ROOT*"


def wordnet_dir() -> Path:
    return Path(os.environ.get("TCAR_ASP_WORDNET") or DEFAULT_WORDNET_DIR)


def available() -> bool:
    folder = wordnet_dir()
    return all((folder / f).is_file() for f in ("index.verb", "data.verb"))


@dataclass(eq=False)  # hashed by identity, for the memoised walks
class VerbNet:
    """WordNet's verb synsets: senses per lemma and hypernyms per synset (offsets as keys)."""

    senses: dict[str, list[str]]
    hypernyms: dict[str, list[str]]
    exceptions: dict[str, str]

    @classmethod
    def read(cls, folder: Path) -> "VerbNet":
        return cls(_read_index(folder / "index.verb"), _read_hypernyms(folder / "data.verb"),
                   _read_exceptions(folder / "verb.exc"))

    def synsets(self, lemma: str) -> list[str]:
        key = lemma.strip().lower().replace(" ", "_")
        return self.senses.get(key) or self.senses.get(self.exceptions.get(key, ""), [])

    @lru_cache(maxsize=None)
    def ancestors(self, synset: str) -> dict[str, int]:
        """Every hypernym with its shortest distance, the synset itself at 0, the simulated root last."""
        dist, frontier = {synset: 0}, [synset]
        while frontier:
            nxt = []
            for s in frontier:
                for h in self.hypernyms.get(s, ()):
                    if h not in dist:
                        dist[h] = dist[s] + 1
                        nxt.append(h)
            frontier = nxt
        dist[_ROOT] = 1 + min(d for s, d in dist.items() if not self.hypernyms.get(s))
        return dist

    @lru_cache(maxsize=None)
    def max_depth(self, synset: str) -> int:
        """Longest hypernym chain to a real root (0 for a root and for the simulated root)."""
        parents = self.hypernyms.get(synset, ()) if synset != _ROOT else ()
        return 1 + max(self.max_depth(h) for h in parents) if parents else 0

    def similarity(self, a: str, b: str, measure: str = "wup") -> float:
        """Path or Wu-Palmer similarity of two synsets."""
        da, db = self.ancestors(a), self.ancestors(b)
        common = set(da) & set(db)
        if measure == "path":
            return 1.0 / (1 + min(da[c] + db[c] for c in common))
        lcs = max(common, key=lambda c: (self.max_depth(c), -(da[c] + db[c])))
        depth = self.max_depth(lcs) + 1
        return 2.0 * depth / (da[lcs] + db[lcs] + 2 * depth)

    def word_similarity(self, w1: str, w2: str, measure: str = "wup") -> float | None:
        """Best similarity over the senses of two verbs; None when either is not in WordNet."""
        s1, s2 = self.synsets(w1), self.synsets(w2)
        if not s1 or not s2:
            return None
        return max(self.similarity(a, b, measure) for a in s1 for b in s2)


def _read_index(path: Path) -> dict[str, list[str]]:
    senses: dict[str, list[str]] = {}
    with open(path, encoding="utf-8", errors="replace") as fh:
        for line in fh:
            if line.startswith(" "):
                continue  # the licence header
            parts = line.split()
            n_synsets, n_pointers = int(parts[2]), int(parts[3])
            senses[parts[0]] = parts[4 + n_pointers + 2:][:n_synsets]
    return senses


def _read_hypernyms(path: Path) -> dict[str, list[str]]:
    hypernyms: dict[str, list[str]] = {}
    with open(path, encoding="utf-8", errors="replace") as fh:
        for line in fh:
            if line.startswith(" "):
                continue
            parts = line.split(" | ")[0].split()
            n_words = int(parts[3], 16)
            at = 4 + 2 * n_words
            n_pointers = int(parts[at])
            pointers = [parts[at + 1 + 4 * k: at + 5 + 4 * k] for k in range(n_pointers)]
            hypernyms[parts[0]] = [p[1] for p in pointers if p[0] in ("@", "@i") and p[2] == "v"]
    return hypernyms


def _read_exceptions(path: Path) -> dict[str, str]:
    if not path.is_file():
        return {}
    with open(path, encoding="utf-8", errors="replace") as fh:
        return {p[0]: p[1] for p in (ln.split() for ln in fh) if len(p) >= 2}


@lru_cache(maxsize=2)
def load_verbnet(folder: str | None = None) -> VerbNet:
    return VerbNet.read(Path(folder) if folder else wordnet_dir())


def common_verbs(commands: Iterable[Command], known: Iterable[str] | None = None,
                 per_task: int = VERBS_PER_TASK) -> dict[str, list[str]]:
    """The commonest lexical-unit lemmas of each known task type in the training data."""
    known = set(known if known is not None else catalogue.frames())
    counts: dict[str, Counter] = defaultdict(Counter)
    for c in commands:
        lemma = {t.id: t.lemma.lower() for t in c.tokens}
        for f in c.frames:
            if f.name in known and f.lexical_unit:
                counts[f.name]["_".join(lemma[i] for i in sorted(f.lexical_unit) if i in lemma)] += 1
    return {frame: [v for v, _ in cnt.most_common(per_task)] for frame, cnt in counts.items()}


@dataclass
class WordNetRanker:
    """Task types ordered by WordNet similarity of their usual verbs to one verb."""

    verbs: dict[str, list[str]]
    frequency: Counter
    wordnet: VerbNet
    measure: str = "wup"

    @classmethod
    def from_corpus(cls, commands: Iterable[Command] | None = None, measure: str = "wup") -> "WordNetRanker":
        commands = list(commands if commands is not None else load_corpus())
        known = set(catalogue.frames())
        freq = Counter(f.name for c in commands for f in c.frames if f.name in known)
        return cls(common_verbs(commands, known), freq, load_verbnet(), measure)

    def task_similarity(self, verb: str, frame: str) -> float:
        sims = [self.wordnet.word_similarity(verb, v, self.measure) for v in self.verbs.get(frame, [])]
        return max((s for s in sims if s is not None), default=0.0)

    def rank(self, verb: str, exclude: Iterable[str] = ()) -> list[Ranked]:
        """Every known task type, most similar first (corpus frequency breaks ties)."""
        excluded = set(exclude)
        frames = [f for f in self.verbs if f not in excluded]
        sims = {f: self.task_similarity(verb, f) for f in frames}
        order = sorted(frames, key=lambda f: (-round(sims[f], 9), -self.frequency[f], f))
        return [Ranked(f, sims[f]) for f in order]
