"""The compact corpus copy under ``frames/corpus``: one gzipped JSON record per command.

Training and evaluation read only this copy, never the original corpus folder.
"""

from __future__ import annotations

import gzip
import json
from functools import lru_cache
from pathlib import Path
from typing import Iterable

from .. import config
from ..atomic import write_atomic
from ..errors import InputError
from .model import Command


def write_corpus(commands: Iterable[Command], path: Path | None = None) -> int:
    """Write the records atomically; returns how many were written."""
    path = path or config.corpus_file()
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [json.dumps(cmd.to_record(), separators=(",", ":"), ensure_ascii=False) + "\n" for cmd in commands]
    write_atomic(path, gzip.compress("".join(lines).encode(), mtime=0))
    return len(lines)


@lru_cache(maxsize=4)
def _load(path: str, mtime: float) -> tuple[Command, ...]:
    with gzip.open(path, "rt", encoding="utf-8") as fh:
        return tuple(Command.from_record(json.loads(line)) for line in fh if line.strip())


def load_corpus(path: Path | None = None) -> list[Command]:
    """All commands of the bundled corpus (cached per file version)."""
    path = path or config.corpus_file()
    if not path.is_file():
        raise InputError(f"{path}: corpus not found; run 'tcar-asp corpus import DIR'")
    return list(_load(str(path), path.stat().st_mtime))
