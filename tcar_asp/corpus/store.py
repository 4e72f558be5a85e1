"""The compact corpus copy under ``frames/corpus``: one gzipped JSON record per command.

Training and evaluation read only this copy, never the original corpus folder.
"""

from __future__ import annotations

import gzip
import json
import os
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Iterable

from .. import config
from ..errors import InputError
from .model import Command


def write_corpus(commands: Iterable[Command], path: Path | None = None) -> int:
    """Write the records atomically; returns how many were written."""
    path = path or config.corpus_file()
    path.parent.mkdir(parents=True, exist_ok=True)
    n = 0
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".corpus-", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as raw:
            with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as gz:
                for cmd in commands:
                    gz.write((json.dumps(cmd.to_record(), separators=(",", ":"), ensure_ascii=False) + "\n").encode())
                    n += 1
            raw.flush()
            os.fsync(raw.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return n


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
