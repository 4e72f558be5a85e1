"""Understanding a person's reply to a question: yes, no, "I didn't understand", a phrase, or both.

The words are those of ``[replies]`` in ``frames/questions.toml`` so a
deployment can add its own ("aye", "negative") without touching code.  A
reply that is a new instruction is recognised by the conversation, which
has the parser; this module only looks at words.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Sequence

from .. import catalogue
from ..errors import ConfigError
from ..logic.messages import listed
from .templates import replies, section

_WORD = re.compile(r"[\w]+(?:['’][\w]+)*")

#: Reply kinds, most specific first; the first that matches wins.
KINDS = ("cancel", "teach", "not_understood", "dont_know", "no", "yes")


@dataclass(frozen=True)
class Reply:
    """A classified reply.  ``phrase`` is what is left once the yes/no words are taken off."""

    kind: str  # one of KINDS, "phrase" (only words) or "empty"
    phrase: str = ""
    text: str = ""

    @property
    def is_yes(self) -> bool:
        return self.kind == "yes"

    @property
    def is_no(self) -> bool:
        return self.kind in ("no", "dont_know")


def words_of(text: str) -> list[str]:
    """The words of a reply in their original case, apostrophes normalised."""
    return [w.replace("’", "'") for w in _WORD.findall(text or "")]


def normalise(text: str) -> str:
    """Lower-cased words separated by single spaces: the form list entries are compared in."""
    return " ".join(w.lower() for w in words_of(text))


@lru_cache(maxsize=8)
def _phrases(kind: str) -> tuple[tuple[str, ...], ...]:
    """The entries of one reply list as word tuples, longest first."""
    entries = {tuple(normalise(e).split()) for e in replies().get(kind, []) if normalise(e)}
    return tuple(sorted(entries, key=len, reverse=True))


@lru_cache(maxsize=1)
def _alone() -> frozenset[tuple[str, ...]]:
    return frozenset(tuple(normalise(e).split()) for e in replies().get("yes_alone", []))


def _strip_fillers(words: Sequence[str]) -> list[str]:
    """Drop meaningless words at both ends ("well, no" is a no; "the shelf please" the shelf)."""
    fillers = _phrases("fillers")
    words = list(words)
    changed = True
    while changed and words:
        changed = False
        low = [w.lower() for w in words]
        for f in fillers:
            if tuple(low[:len(f)]) == f and len(f) < len(words):
                words, changed = words[len(f):], True
                break
            if tuple(low[-len(f):]) == f and len(f) < len(words):
                words, changed = words[:-len(f)], True
                break
    return words


def _may_prefix(kind: str, entry: tuple[str, ...]) -> bool:
    """Whether an entry may open a longer reply, or must be the whole reply.

    Single words such as "what" or "sorry" also open ordinary sentences, so
    for the non-yes/no kinds only entries of several words count as a prefix;
    a withdrawal counts only as the whole reply ("cancel that" is one, "forget
    it on the shelf" is no answer to take back).
    """
    if kind == "cancel":
        return False
    if kind in ("yes", "no"):
        return entry not in _alone()
    return len(entry) > 1


def _match(kind: str, words: list[str]) -> list[str] | None:
    """The words left after a matching entry of ``kind``, or None when no entry matches."""
    low = tuple(w.lower() for w in words)
    for entry in _phrases(kind):
        if low == entry:
            return []
        if len(low) > len(entry) and low[:len(entry)] == entry and _may_prefix(kind, entry):
            return words[len(entry):]
    return None


def classify(text: str) -> Reply:
    """What a reply says: the first kind of KINDS whose words open it, else a bare phrase."""
    words = _strip_fillers(words_of(text))
    if not words:
        return Reply("empty", "", text or "")
    for kind in KINDS:
        rest = _match(kind, words)
        if rest is not None:
            rest = _strip_fillers(rest) if rest else rest
            return Reply(kind, " ".join(rest), text)
    return Reply("phrase", " ".join(words), text)


def courtesy(text: str) -> str | None:
    """The reply to a courtesy said as the whole text ("thanks", "thank you, robot": ``[courtesies]``), if it is one."""
    names = catalogue.addressees()
    words = [w for w in _strip_fillers(words_of(text)) if w.lower() not in names]
    said = normalise(" ".join(words))
    for name, entry in section("courtesies").items():
        if not isinstance(entry, dict) or not isinstance(entry.get("reply"), str):
            raise ConfigError(f"frames/questions.toml: [courtesies.{name}] needs said = [...] and reply = \"...\"")
        if said and said in {normalise(s) for s in _courtesy_words(name, entry)}:
            return _filled(entry["reply"])
    return None


def _courtesy_words(name: str, entry: dict) -> list[str]:
    """What a courtesy is said as: its own ``said`` words and those of the ``[replies]`` list its ``replies`` names
    (a withdrawal with nothing to withdraw is said as the replies that withdraw a request)."""
    words = list(entry.get("said", []))
    if "replies" in entry:
        if entry["replies"] not in replies():
            raise ConfigError(f"frames/questions.toml: [courtesies.{name}] names no [replies] list "
                              f"{entry['replies']!r}")
        words += replies()[entry["replies"]]
    return words


def _filled(reply: str) -> str:
    """A courtesy's reply with ``{tasks}`` the names of the task types the robot acts on, as a list reads."""
    if "{tasks}" not in reply:
        return reply
    names = [f.label for f in catalogue.frames().values() if f.kind == "action"]
    return reply.replace("{tasks}", listed(names, section("lists")))


def answer_word(kind: str) -> str:
    """The plain word for yes or no, for the simulated participant and for tests."""
    entries = replies().get(kind, [])
    if not entries:
        raise KeyError(f"frames/questions.toml [replies] has no {kind!r} words")
    return entries[0]


def ordinal(words: str, count: int) -> int | None:
    """The index a reply such as "the second one" or "the last" points at, if any."""
    low = normalise(words).split()
    for index, names in enumerate(replies().get("ordinals", [])):
        if index < count and any(normalise(n) in low for n in names):
            return index
    if any(normalise(w) in low for w in replies().get("last", [])) and count:
        return count - 1
    return None


def means_every(text: str) -> bool:
    """Whether a reply to a which-question means every candidate ("both", "all of them": ``every``)."""
    words = " ".join(_strip_fillers(words_of(text))).lower()
    return bool(words) and words in {normalise(e) for e in replies().get("every", [])}


def is_quit(text: str) -> bool:
    """Whether a chat line asks to end the session."""
    return normalise(text) in {normalise(q) for q in replies().get("quit", [])}
