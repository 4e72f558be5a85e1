"""The dialogue's wording, read from ``frames/questions.toml``.

Every sentence the robot says in the task-type strategy and every word it
understands in a reply lives in that file; this module only fills slots.
"""

from __future__ import annotations

import string
from typing import Any, Mapping

from .. import catalogue
from ..errors import ConfigError

_FORMATTER = string.Formatter()


def section(name: str) -> dict[str, Any]:
    """One table of frames/questions.toml (empty when absent)."""
    value = catalogue.questions().get(name, {})
    if not isinstance(value, dict):
        raise ConfigError(f"frames/questions.toml: [{name}] must be a table")
    return value


def replies() -> dict[str, Any]:
    return section("replies")


def slots_of(template: str) -> list[str]:
    """The placeholder names of a template, in order."""
    return [field for _, field, _, _ in _FORMATTER.parse(template) if field]


def fill(template: str, values: Mapping[str, str]) -> str | None:
    """The template with its slots filled, or None when a slot has no value."""
    if any(not values.get(slot) for slot in slots_of(template)):
        return None
    return template.format_map(dict(values))


def say(table: str, key: str, **values: str) -> str:
    """A sentence of ``[table]`` with its slots filled; a missing entry is a configuration error."""
    template = section(table).get(key)
    if not isinstance(template, str):
        raise ConfigError(f"frames/questions.toml: [{table}] lacks {key!r}")
    text = fill(template, values)
    if text is None:
        missing = [s for s in slots_of(template) if not values.get(s)]
        raise ConfigError(f"frames/questions.toml: [{table}] {key}: no value for {', '.join(missing)}")
    return text


def frame_name(frame: str) -> str:
    """How the robot names a task type to a person (catalogue ``name``)."""
    info = catalogue.frames().get(frame)
    return info.label if info else frame.replace("_", " ").lower()


def frame_gloss(frame: str) -> str:
    info = catalogue.frames().get(frame)
    return info.gloss if info and info.gloss else frame_name(frame)


def clarification(frame: str, arguments: Mapping[str, str]) -> str:
    """The suggestion of ``frame`` spelt out with the instruction's own words.

    The first template whose slots the arguments fill wins, so a frame can
    list a precise wording first and a vaguer one after it.
    """
    templates = section("clarify").get(frame, [])
    if isinstance(templates, str):
        templates = [templates]
    for template in templates:
        text = fill(template, arguments)
        if text is not None:
            return text
    return say("clarify", "default", name=frame_name(frame), gloss=frame_gloss(frame))
