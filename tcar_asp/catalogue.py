"""The frame catalogue (``frames/catalogue.toml``) and question templates (``frames/questions.toml``).

Read once per process; the files are the only place frame names and
robot-facing wording live, so the engine stays free of domain words.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from . import config
from .errors import ConfigError


@dataclass(frozen=True)
class FrameInfo:
    name: str  # the FrameNet name, e.g. "Bringing"
    kind: str  # "action", "informational" or "unsupported"
    label: str  # how the robot names the task to a person
    gloss: str = ""
    lexical_units: tuple[str, ...] = ()
    reason: str = ""


def read_toml(path: Path) -> dict[str, Any]:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise ConfigError(f"{path}: not found") from None
    except tomllib.TOMLDecodeError as err:
        raise ConfigError(f"{path}: {err}") from None


@lru_cache(maxsize=4)
def frames(path: Path | None = None) -> dict[str, FrameInfo]:
    """All frames of the catalogue, by FrameNet name."""
    data = read_toml(path or config.frames_dir() / "catalogue.toml").get("frames", {})
    return {
        name: FrameInfo(name, spec.get("kind", "action"), spec.get("name", name.lower()),
                        spec.get("gloss", ""), tuple(spec.get("lexical_units", ())), spec.get("reason", ""))
        for name, spec in data.items()
    }


@lru_cache(maxsize=4)
def conjunctions(path: Path | None = None) -> frozenset[str]:
    """The words that join the members of a list in one argument (the catalogue's ``[coordination]``)."""
    return _words(path, "coordination", "conjunctions")


@lru_cache(maxsize=4)
def exclusions(path: Path | None = None) -> frozenset[str]:
    """The words after which a list in an argument says what is not meant (``[coordination]``)."""
    return _words(path, "coordination", "exclusions")


@lru_cache(maxsize=4)
def ordering(path: Path | None = None) -> tuple[frozenset[str], frozenset[str]]:
    """The words leading a clause done before and after the task it hangs on (the catalogue's ``[ordering]``)."""
    return _words(path, "ordering", "earlier"), _words(path, "ordering", "later")


@lru_cache(maxsize=4)
def clause_leads(path: Path | None = None) -> frozenset[str]:
    """The words a task's clause may start with, hanging on another task's verb (``[ordering]``: "after taking the
    juice", "then come back")."""
    earlier, later = ordering(path)
    return earlier | later | _words(path, "ordering", "next")


@lru_cache(maxsize=4)
def condition_words(path: Path | None = None) -> frozenset[str]:
    """The words leading a clause that says when a task is to be done at all (the catalogue's ``[condition]``)."""
    return _words(path, "condition", "words")


@lru_cache(maxsize=4)
def reason_words(path: Path | None = None) -> frozenset[str]:
    """The words leading a clause that says why a task is asked for, which asks nothing (the catalogue's ``[reason]``)."""
    return _words(path, "reason", "words")


@lru_cache(maxsize=4)
def courtesy(path: Path | None = None) -> frozenset[tuple[str, ...]]:
    """The words of courtesy said around a request, each as its words (the catalogue's ``[courtesy]``)."""
    return frozenset(tuple(w.split()) for w in _words(path, "courtesy", "words"))


@lru_cache(maxsize=4)
def finding_out(path: Path | None = None) -> frozenset[str]:
    """The frames whose clause led by a condition word is what they find out, not a condition ("check if the fridge
    is open": the catalogue's ``[condition] finding_out``)."""
    data = read_toml(path or config.frames_dir() / "catalogue.toml").get("condition", {})
    return frozenset(str(f) for f in data.get("finding_out", ()))


@lru_cache(maxsize=4)
def one_words(path: Path | None = None) -> frozenset[str]:
    """The words that stand for the noun of a thing said before them (the catalogue's ``[anaphora]``)."""
    return _words(path, "anaphora", "one_words")


@lru_cache(maxsize=4)
def speaker_subjects(path: Path | None = None) -> frozenset[str]:
    """The words the speaker is the subject by (the catalogue's ``[speaker]``)."""
    return _words(path, "speaker", "subjects")


@lru_cache(maxsize=4)
def addressees(path: Path | None = None) -> frozenset[str]:
    """The names people call the robot by when they speak to it (the catalogue's ``[addressee]``)."""
    return _words(path, "addressee", "names")


@dataclass(frozen=True)
class Possession:
    """How a question of what someone has is read (the catalogue's ``[possession]``): its verbs, and the frame
    and roles of the thing and of the one who has it."""

    verbs: frozenset[str]
    frame: str
    thing: str
    holder: str


@lru_cache(maxsize=4)
def possession(path: Path | None = None) -> Possession | None:
    """The catalogue's ``[possession]``, or None where the catalogue has none."""
    data = read_toml(path or config.frames_dir() / "catalogue.toml").get("possession")
    if not data:
        return None
    try:
        return Possession(_words(path, "possession", "verbs"), str(data["frame"]), str(data["thing"]),
                          str(data["holder"]))
    except KeyError as err:
        raise ConfigError(f"catalogue.toml [possession]: missing {err.args[0]}") from None


@dataclass(frozen=True)
class Reported:
    """How a question said inside another verb's clause is read (the catalogue's ``[reported]``): the verbs that
    report one, the marks that open a yes-or-no one, and the auxiliary a question of a verb without one takes,
    by spaCy's tag of the verb."""

    verbs: frozenset[str]
    marks: frozenset[str]
    do: dict[str, str]


@lru_cache(maxsize=4)
def reported(path: Path | None = None) -> Reported | None:
    """The catalogue's ``[reported]``, or None where the catalogue has none."""
    data = read_toml(path or config.frames_dir() / "catalogue.toml").get("reported")
    if not data:
        return None
    do = data.get("do", {})
    if not isinstance(do, dict):
        raise ConfigError("catalogue.toml [reported]: do must be a table of tags and words")
    return Reported(_words(path, "reported", "verbs"), _words(path, "reported", "marks"),
                    {str(tag): str(word) for tag, word in do.items()})


def _words(path: Path | None, section: str, key: str) -> frozenset[str]:
    """A list of words in a section of the catalogue, lower-cased."""
    data = read_toml(path or config.frames_dir() / "catalogue.toml").get(section, {})
    return frozenset(str(w).lower() for w in data.get(key, ()))


@lru_cache(maxsize=4)
def questions(path: Path | None = None) -> dict[str, Any]:
    """The question templates, as written in ``frames/questions.toml``."""
    path = path or config.frames_dir() / "questions.toml"
    return read_toml(path) if path.exists() else {}
