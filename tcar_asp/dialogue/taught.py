"""Composite tasks taught in conversation, kept as ASP facts in the user's rules folder.

"Set the table" is none of the robot's task types, but a person can say its
steps.  The steps are kept as their own words, one sentence per fact, and
re-parsed each time the task is asked for, so a better parser (or an edited
catalogue) improves old lessons too.  How the steps were understood when
taught is kept beside them, as facts a rule file may use:

    composite("set the table", 1, "put the plate on the kitchen table").
    composite_task("set the table", 1, "Placing").
    composite_argument("set the table", 1, "Theme", "the plate").

Names and words are clingo strings; the file is rewritten atomically.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import clingo

from .. import config
from ..errors import ConfigError
from ..atomic import write_atomic
from ..tasks import Task
from .answers import normalise
from .templates import section

FILE_NAME = "taught.lp"
_SENTENCE_END = re.compile(r"(?<=[.;!?])\s+|\n+")
_HEADER = """\
% Composite tasks taught in conversation with tcar-asp (edit or delete freely).
% composite(Name, Step, Words): the Step-th sentence of the steps, parsed again at use time.
% composite_task(Name, K, Frame), composite_argument(Name, K, Role, Words): the K-th task as understood when taught.
"""


@dataclass(frozen=True)
class Composite:
    name: str
    steps: tuple[str, ...]
    #: The task types of the steps as confirmed when taught, in order (may be empty).
    frames: tuple[str, ...] = ()

    @property
    def text(self) -> str:
        """The steps as one instruction, for the parser."""
        return " ".join(s if s.rstrip()[-1:] in ".;!?" else s + "." for s in self.steps)


def request_key(text: str) -> str:
    """The form a request is remembered and looked up in: normalised words, politeness dropped."""
    words = normalise(text).split()
    prefixes = sorted((normalise(p).split() for p in section("teaching").get("ignore_prefixes", [])),
                      key=len, reverse=True)
    changed = True
    while changed:
        changed = False
        for p in prefixes:
            if p and words[:len(p)] == p and len(words) > len(p):
                words, changed = words[len(p):], True
    return " ".join(words)


def split_steps(text: str) -> tuple[str, ...]:
    return tuple(s.strip() for s in _SENTENCE_END.split(text.strip()) if s and s.strip())


class TaughtTasks:
    """The composites of one rules file (by default ``taught.lp`` in ``config.user_rules_dir()``)."""

    def __init__(self, path: Path | None = None):
        self.path = Path(path) if path else config.user_rules_dir() / FILE_NAME

    def load(self) -> dict[str, Composite]:
        """Every composite in the file, by name; an unreadable file is a one-line error."""
        if not self.path.is_file():
            return {}
        steps: dict[str, dict[int, str]] = {}
        for sym in _facts(self.path, "composite", 3):
            name, index, words = sym.arguments
            steps.setdefault(name.string, {})[index.number] = words.string
        frames: dict[str, dict[int, str]] = {}
        for sym in _facts(self.path, "composite_task", 3):
            name, index, frame = sym.arguments
            frames.setdefault(name.string, {})[index.number] = frame.string
        return {n: Composite(n, tuple(s[k] for k in sorted(s)),
                             tuple(frames.get(n, {})[k] for k in sorted(frames.get(n, {}))))
                for n, s in steps.items()}

    def lookup(self, request: str) -> Composite | None:
        return self.load().get(request_key(request))

    def remember(self, request: str, steps_text: str, tasks: Iterable[Task] = ()) -> Composite:
        """Add (or replace) a composite and rewrite the file atomically."""
        tasks = list(tasks)
        composite = Composite(request_key(request), split_steps(steps_text), tuple(t.frame for t in tasks))
        known = self.load()
        understood = {n: self._facts_of(n) for n in known}
        known[composite.name] = composite
        understood[composite.name] = _understood(composite.name, tasks)
        lines = [_HEADER]
        for name, comp in known.items():
            lines += [f"{_fact('composite', name, k, s)}" for k, s in enumerate(comp.steps, 1)]
            lines += understood.get(name, [])
            lines.append("")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(self.path, "\n".join(lines).encode("utf-8"))
        return composite

    def _facts_of(self, name: str) -> list[str]:
        """The understood-task facts already in the file for one composite (kept on rewrite)."""
        out = []
        for pred, arity in (("composite_task", 3), ("composite_argument", 4)):
            out += [str(s) + "." for s in _facts(self.path, pred, arity) if s.arguments[0].string == name]
        return out


def _fact(pred: str, *args: str | int) -> str:
    terms = [clingo.Number(a) if isinstance(a, int) else clingo.String(a) for a in args]
    return str(clingo.Function(pred, terms)) + "."


def _understood(name: str, tasks: list[Task]) -> list[str]:
    lines = []
    for k, task in enumerate(tasks, 1):
        lines.append(_fact("composite_task", name, k, task.frame))
        lines += [_fact("composite_argument", name, k, a.role, a.text) for a in task.arguments]
    return lines


def _facts(path: Path, pred: str, arity: int) -> list[clingo.Symbol]:
    """Ground a rules file alone and return its atoms of one predicate."""
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none"], logger=lambda _code, msg: messages.append(msg.strip()))
    try:
        ctl.load(str(path))
        ctl.ground([("base", [])])
    except RuntimeError:
        first = messages[0].splitlines()[0] if messages else "cannot be parsed"
        raise ConfigError(f"{path}: {first}") from None
    return [a.symbol for a in ctl.symbolic_atoms.by_signature(pred, arity)
            if all(t.type in (clingo.SymbolType.String, clingo.SymbolType.Number) for t in a.symbol.arguments)]
