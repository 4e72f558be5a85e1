"""Which parser reads which command: cross-validation folds, or one parser trained on everything.

Under ``cv`` every command is parsed by a parser that never saw it; folds
are made over the whole corpus (stratified by group, seeded), so a run on a
few groups or with ``--limit`` parses each command exactly as the full run
does.  Under ``in-sample`` the cached parser trained on the whole corpus
parses everything, which is how the paper's numbers may have been obtained.
Each command is parsed once per protocol; all systems reuse that parse.
"""

from __future__ import annotations

import random
from collections import defaultdict
from dataclasses import dataclass
from typing import Sequence

from tqdm import tqdm

from ..corpus.model import Command
from ..tasks import ParsedInstruction

PROTOCOLS = ("cv", "in_sample")


@dataclass(frozen=True)
class Protocol:
    name: str  # "cv" or "in_sample"
    folds: int = 10
    seed: int = 0

    def describe(self) -> dict:
        if self.name == "cv":
            return {"protocol": "cv", "folds": self.folds, "seed": self.seed,
                    "split": "by command, stratified by group"}
        return {"protocol": "in_sample", "training": "all commands"}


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
        parser = Parser.load()
        return {c.id: parser.parse_tokens(c.words)
                for c in tqdm(selected, desc="parse (in-sample)", unit="cmd", disable=not progress)}
    fold_of = assign_folds(corpus, protocol.folds, protocol.seed)
    wanted = sorted({fold_of[c.id] for c in selected})
    parses: dict[str, ParsedInstruction] = {}
    for fold in tqdm(wanted, desc=f"train {protocol.folds}-fold parsers", unit="fold", disable=not progress):
        parser = Parser.train([c for c in corpus if fold_of[c.id] != fold], progress=False)
        for c in selected:
            if fold_of[c.id] == fold:
                parses[c.id] = parser.parse_tokens(c.words)
    return parses
