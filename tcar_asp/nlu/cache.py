"""The trained parser on disk, keyed by everything it was derived from.

The key hashes the corpus bytes, the hand-written examples' (``frames/examples``),
the source of every ``tcar_asp/nlu`` module, the frame catalogue and the spaCy pipeline's name and version, so editing any
of them retrains instead of loading a stale model.  Files are written
atomically and a lock file keeps two processes from training at once.
"""

from __future__ import annotations

import hashlib
import pickle
import sys
from pathlib import Path
from typing import Callable

from .. import config
from ..atomic import write_atomic
from ..errors import ConfigError

NLU_DIR = Path(__file__).resolve().parent
_LOADED: dict[str, object] = {}


def model_key() -> str:
    from ..corpus.examples import example_files
    from .pipeline import pipeline_id

    h = hashlib.sha256()
    for path in [config.corpus_file(), *example_files(), config.frames_dir() / "catalogue.toml",
                 *sorted(NLU_DIR.glob("*.py"))]:
        h.update(path.name.encode())
        h.update(path.read_bytes() if path.is_file() else b"")
    h.update(pipeline_id().encode())
    return h.hexdigest()[:20]


def model_path(key: str | None = None) -> Path:
    return config.cache_dir() / "models" / f"parser-{key or model_key()}.pkl"


def save(parser, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, pickle.dumps(parser, protocol=pickle.HIGHEST_PROTOCOL))


def _read(path: Path):
    try:
        with open(path, "rb") as fh:
            return pickle.load(fh)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError):
        return None  # unreadable or from other code: retrain


def _train(key: str, progress: bool):
    from ..corpus import training_corpus
    from ..corpus.examples import GROUP
    from .parser import Parser

    commands = training_corpus()
    parser = Parser.train(commands, progress=progress)
    parser.info["key"] = key
    parser.info["examples"] = sum(c.group == GROUP for c in commands)
    return parser


def train_and_save(progress: bool = True):
    """Train on the bundled corpus and the examples, and cache the result; returns the parser."""
    key = model_key()
    parser = _train(key, progress)
    save(parser, model_path(key))
    _LOADED[key] = parser
    return parser


def load_or_build(path: Path, build: Callable[[], object], notice: str = ""):
    """The model pickled at ``path``, or ``build()``'s, saved there; under the file's lock, so that two
    processes wanting the same model train it once.  ``notice`` is printed before a build."""
    model = _read(path) if path.is_file() else None
    if model is None:
        with _lock(path.with_suffix(".lock")):
            model = _read(path) if path.is_file() else None  # another process may have built it meanwhile
            if model is None:
                if notice:
                    print(notice, file=sys.stderr)
                model = build()
                save(model, path)
    return model


def load_or_train(progress: bool = True):
    key = model_key()
    if key not in _LOADED:
        notice = "tcar-asp: no trained parser cached; training it once (about a minute)" if progress else ""
        _LOADED[key] = load_or_build(model_path(key), lambda: _train(key, progress), notice)
    return _LOADED[key]


class _lock:
    """An exclusive advisory lock on a file (a no-op where fcntl is missing)."""

    def __init__(self, path: Path):
        self.path = path
        self.fh = None

    def __enter__(self):
        try:
            import fcntl
        except ImportError:
            return self
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.fh = open(self.path, "a")
            fcntl.flock(self.fh, fcntl.LOCK_EX)
        except OSError as err:
            raise ConfigError(f"{self.path}: cannot lock the model cache: {err}") from None
        return self

    def __exit__(self, *exc):
        if self.fh is not None:
            self.fh.close()  # closing releases the lock
        return False
