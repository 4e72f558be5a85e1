"""Which parser reads which command: cross-validation folds, or one parser trained on everything.

Under ``cv`` every command is parsed by a parser that never saw it; folds
are made over the whole corpus (stratified by group, seeded), so a run on a
few groups or with ``--limit`` parses each command exactly as the full run
does.  Under ``in-sample`` the cached parser trained on the whole corpus
parses everything, which is how the paper's numbers may have been obtained.
Each command is parsed once per protocol; all systems reuse that parse.
"""

from __future__ import annotations

import hashlib
import pickle
import random
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from tqdm import tqdm

from ..atomic import write_atomic
from ..corpus.model import Command
from ..tasks import ParsedInstruction

PROTOCOLS = ("cv", "in_sample")
#: Modules of the NLU package that do not change a parse (its command line and its own evaluation).
_NOT_PARSING = ("commands.py", "evaluate.py")


@dataclass(frozen=True)
class Protocol:
    name: str  # "cv" or "in_sample"
    folds: int = 10
    seed: int = 0
    tune: bool = False  # tune the CRFs' c1/c2 inside each training fold

    def describe(self) -> dict:
        if self.name == "cv":
            return {"protocol": "cv", "folds": self.folds, "seed": self.seed,
                    "split": "by command, stratified by group",
                    "regularization": "tuned in each training fold" if self.tune else "fixed defaults"}
        return {"protocol": "in_sample", "training": "all commands (the cached parser)"}


def assign_folds(commands: Sequence[Command], k: int, seed: int) -> dict[str, int]:
    """Command id -> fold, dealing each group's shuffled commands round-robin."""
    rng = random.Random(seed)
    by_group: dict[str, list[Command]] = defaultdict(list)
    for c in commands:
        by_group[c.group].append(c)
    folds: dict[str, int] = {}
    offset = 0
    for group in sorted(by_group):
        members = sorted(by_group[group], key=lambda c: c.id)
        rng.shuffle(members)
        for n, c in enumerate(members):
            folds[c.id] = (offset + n) % k
        offset += len(members)  # spread the remainders of small groups over different folds
    return folds


def parse_commands(selected: Sequence[Command], corpus: Sequence[Command], protocol: Protocol,
                   progress: bool = True) -> dict[str, ParsedInstruction]:
    """Command id -> the parse of its HuRIC tokens under the protocol."""
    from ..nlu.parser import Parser

    if protocol.name == "in_sample":
        parser = Parser.load(progress=progress)
        return {c.id: parser.parse_tokens(c.words)
                for c in tqdm(selected, desc="parse (in-sample)", unit="cmd", disable=not progress)}
    fold_of = assign_folds(corpus, protocol.folds, protocol.seed)
    cache = _cache_file(corpus, protocol)
    parses = _read_cache(cache)
    todo = [c for c in selected if c.id not in parses]
    wanted = sorted({fold_of[c.id] for c in todo})
    for fold in tqdm(wanted, desc=f"train {protocol.folds}-fold parsers", unit="fold", disable=not progress):
        parser = Parser.train([c for c in corpus if fold_of[c.id] != fold], progress=False, tune=protocol.tune,
                              seed=protocol.seed)
        for c in corpus:  # the whole held-out fold: a later run on other groups finds it cached
            if fold_of[c.id] == fold:
                parses[c.id] = parser.parse_tokens(c.words)
        _write_cache(cache, parses)
    return {c.id: parses[c.id] for c in selected}


# --- the cross-validation parses are kept: the logic changes far more often than the parser ----

def _cache_file(corpus: Sequence[Command], protocol: Protocol) -> Path:
    """A file named by everything the parses depend on: corpus, catalogue, parser code, spaCy pipeline, folds."""
    from .. import config
    from ..nlu import pipeline

    digest = hashlib.sha256()
    parts: list[bytes | object] = [config.corpus_file().read_bytes(),
                                   (config.frames_dir() / "catalogue.toml").read_bytes()]
    for path in sorted(Path(pipeline.__file__).parent.glob("*.py")):
        if path.name not in _NOT_PARSING:
            parts += [path.name, path.read_bytes()]
    parts += [pipeline.pipeline_id(), len(corpus), (protocol.folds, protocol.seed, protocol.tune)]
    for part in parts:
        digest.update(part if isinstance(part, bytes) else repr(part).encode())
    return config.cache_dir() / "eval-plans" / f"cv-parses-{digest.hexdigest()[:16]}.pkl"


def _read_cache(path: Path) -> dict[str, ParsedInstruction]:
    try:
        with open(path, "rb") as fh:
            data = pickle.load(fh)
        return data if isinstance(data, dict) else {}
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError):
        return {}


def _write_cache(path: Path, parses: dict[str, ParsedInstruction]) -> None:
    """Atomically: a run stopped half-way leaves the previous file whole."""
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, pickle.dumps(parses))
