"""Annotated instructions written by hand (``frames/examples/*.txt``), learnt from beside HuRIC's commands.

A new task type is recognised in English only once the taggers have seen it said.  HuRIC's ``.hrc`` files
need token ids, lemmas, tags and a dependency tree written out by hand, and ``corpus import`` rebuilds
the whole corpus from HuRIC's own folder; so a domain's author writes its instructions in brackets
instead, one per line::

    {Cleaning: wipe} [Location: the kitchen table]
    could you {Cleaning: clean} [Location: the table in the kitchen] please

``{Frame: words}`` are the words that evoke a task (the frame must be one of ``frames/catalogue.toml``),
``[Role: words]`` an argument of the task whose words come last before it (of the first task when none
does; ``[Role@2: ...]`` names the second task of the line).  Brackets nest, as HuRIC's spans do
("take [Theme: the coke {Being_located: that is} [Location: in the kitchen]]").  spaCy tokenizes and
analyses each line as it does a spoken instruction, so the words, lemmas, tags and tree are the ones the
parser will see; each argument's semantic head is the one the parser gives its own arguments.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from .. import catalogue, config
from ..errors import ConfigError
from .model import Command, Dependency, Frame, FrameElement, Token
from .store import load_corpus

#: what follows ``{`` or ``[``: a label (a frame's or a role's name, a role's optionally ``@`` a task's number), a colon
_OPENING = re.compile(r"\s*([A-Za-z][\w-]*)(?:@(\d+))?\s*:")
_CLOSING = {"{": "}", "[": "]"}
GROUP = "examples"


@dataclass(frozen=True)
class _Mark:
    """One bracket of a line, as character offsets into the line's plain text."""

    frame: bool
    label: str
    task: int | None  # the 1-based task number after "@"
    start: int
    end: int


def examples_dir() -> Path:
    return config.frames_dir() / "examples"


def example_files(directory: Path | None = None) -> list[Path]:
    """The example files, in the order they are read (the model cache key hashes them)."""
    directory = directory or examples_dir()
    return sorted(directory.glob("*.txt")) if directory.is_dir() else []


def training_corpus() -> list[Command]:
    """HuRIC's commands and the hand-written examples: what the robot's own models learn from.

    The evaluations' folds and splits are of HuRIC's commands alone (:func:`.store.load_corpus`)."""
    return load_corpus() + read_examples()


def read_examples(directory: Path | None = None) -> list[Command]:
    """Every example of every file, as corpus commands (group ``examples``)."""
    files = example_files(directory)
    return list(_read(tuple((str(p), p.stat().st_mtime_ns) for p in files)))


@lru_cache(maxsize=4)
def _read(files: tuple[tuple[str, int], ...]) -> tuple[Command, ...]:
    out: list[Command] = []
    for name, _ in files:
        path = Path(name)
        try:
            lines = path.read_text(encoding="utf-8-sig").splitlines()  # a BOM is no word
        except (OSError, UnicodeDecodeError) as err:
            raise ConfigError(f"{path}: cannot read: {err}") from None
        for n, line in enumerate(lines, 1):
            if line.strip() and not line.lstrip().startswith("#"):
                try:
                    out.append(parse_example(line, f"{path.stem}:{n}"))
                except ValueError as err:
                    raise ConfigError(f"{path}:{n}: {err}") from None
    return tuple(out)


def parse_example(line: str, example_id: str = "example") -> Command:
    """One bracketed line as a corpus command; ValueError says what is wrong with it."""
    plain, marks = _marks(line)
    frames_known = catalogue.frames()
    for m in marks:
        if m.frame and m.label not in frames_known:
            raise ValueError(f"{{{m.label}: ...}}: {m.label} is not a frame of frames/catalogue.toml")
    from ..nlu.features import semantic_head
    from ..nlu.pipeline import docs_from_words, tokenize

    tokens = tokenize(plain)
    if not tokens:
        raise ValueError("no words")
    spans = [_token_span(tokens, m, plain) for m in marks]
    doc = docs_from_words([[t.text for t in tokens]])[0]
    lexical = sorted(((s, m) for s, m in zip(spans, marks) if m.frame), key=lambda x: x[0])
    if not lexical:
        raise ValueError("no {Frame: words} on the line: every example says at least one task")
    frames = [Frame(m.label, _ids(*s)) for s, m in lexical]
    for span, m in zip(spans, marks):
        if not m.frame:
            owner = _owner(span[0], m, [s for s, _ in lexical])
            frames[owner].elements.append(FrameElement(m.label, _ids(*span), semantic_head(doc, *span) + 1))
    return Command(
        id=example_id, group=GROUP, sentence=" ".join(t.text for t in tokens),
        tokens=[Token(t.i + 1, w.text, t.lemma_, t.tag_) for t, w in zip(doc, tokens)],
        dependencies=[Dependency(0 if t.head.i == t.i else t.head.i + 1, t.i + 1, t.dep_) for t in doc],
        frames=frames)


def _marks(line: str) -> tuple[str, list[_Mark]]:
    """The line without its brackets, and each bracket's extent in it (nested brackets allowed)."""
    plain: list[str] = []
    open_: list[tuple[str, str, int | None, int]] = []
    marks: list[_Mark] = []
    i = 0
    while i < len(line):
        ch = line[i]
        if ch in _CLOSING:
            label = _OPENING.match(line, i + 1)
            if not label:
                raise ValueError(f"'{ch}' at column {i + 1} is not followed by a name and a colon")
            open_.append((ch, label.group(1), int(label.group(2)) if label.group(2) else None, len(plain)))
            i = label.end()
            continue
        if ch in _CLOSING.values():
            if not open_ or _CLOSING[open_[-1][0]] != ch:
                raise ValueError(f"'{ch}' at column {i + 1} closes no bracket opened before it")
            kind, name, task, start = open_.pop()
            text = "".join(plain)
            begin, end = start + len(text[start:]) - len(text[start:].lstrip()), len(text.rstrip())
            if end <= begin:
                raise ValueError(f"{kind}{name}: ...{ch} holds no words")
            if kind == "{" and task is not None:
                raise ValueError(f"{{{name}@{task}: ...}}: only an argument names its task with @")
            marks.append(_Mark(kind == "{", name, task, begin, end))
        else:
            plain.append(ch)
        i += 1
    if open_:
        kind, name, _, _ = open_[-1]
        raise ValueError(f"{kind}{name}: ... is not closed")
    return "".join(plain), marks


def _token_span(tokens, mark: _Mark, plain: str) -> tuple[int, int]:
    """The tokens a bracket holds; a bracket may not cut a word spaCy keeps whole."""
    inside = [n for n, t in enumerate(tokens) if t.idx < mark.end and t.idx + len(t.text) > mark.start]
    cut = [tokens[n].text for n in inside
           if tokens[n].idx < mark.start or tokens[n].idx + len(tokens[n].text) > mark.end]
    if cut:
        raise ValueError(f"the bracket of {mark.label} cuts the word '{cut[0]}' ({plain[mark.start:mark.end]!r})")
    return inside[0], inside[-1] + 1


def _owner(start: int, mark: _Mark, lexical: list[tuple[int, int]]) -> int:
    """The index of the task an argument belongs to: its @ number, else the last task said before it."""
    if mark.task is not None:
        if not 1 <= mark.task <= len(lexical):
            raise ValueError(f"[{mark.label}@{mark.task}: ...]: the line has {len(lexical)} task(s)")
        return mark.task - 1
    before = [n for n, (s, _) in enumerate(lexical) if s < start]
    return before[-1] if before else 0


def _ids(start: int, end: int) -> list[int]:
    return list(range(start + 1, end + 1))
