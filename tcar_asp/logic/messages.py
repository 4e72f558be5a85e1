"""Turning the program's message atoms into sentences, with frames/questions.toml's wording.

The rules decide *what* to say (a key and its arguments: ``e(IRI)``,
``w("words")``, ``frame(F)``, ``reason(F)``); this module only looks the key up
in a section of the question file and fills in names, so every robot-facing
word lives in ``frames/``.
"""

from __future__ import annotations

import string
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Mapping, Sequence

import clingo
from rdflib import URIRef
from rdflib.namespace import RDFS, SKOS

from .. import catalogue
from ..errors import ConfigError
from ..kb.fluents import local_name
from ..kb.world import World


def text_of(sym: clingo.Symbol) -> str:
    """A symbol as the plain value the outside world sees (IRI, literal or constant)."""
    if sym.type == clingo.SymbolType.String:
        return sym.string
    if sym.type == clingo.SymbolType.Number:
        return str(sym.number)
    return str(sym)


@lru_cache(maxsize=4096)
def plural(phrase: str) -> bool:
    """Whether a phrase takes a plural verb: its head is plural ("the keys"), coordinated ("the mug
    and the plate") or "you" (spaCy's morphology; the names come from the world, so no word list)."""
    from ..nlu.pipeline import doc_from_text

    doc, _ = doc_from_text(phrase)
    if doc is None:
        return False
    root = doc[:].root
    return ("Plur" in root.morph.get("Number") or "2" in root.morph.get("Person")
            or any(c.dep_ == "conj" for c in root.children))


class Several(str):
    """Names joined into one list (:func:`listed`): plural whatever spaCy makes of its words."""


class _Agreeing(string.Formatter):
    """``{0:is|are}`` in a template is "is" said of argument 0, or "are" when that argument is plural
    ("the keys"); the template holds both forms, so any word can agree ("{0:it|them}"). ``{1:a}`` is
    argument 1 with the indefinite article [articles] gives it ("an oven"; none when plural: "people").
    Any other spec is str.format's."""

    def format_field(self, value: Any, format_spec: str) -> str:
        if "|" in format_spec:
            one, many = format_spec.split("|", 1)
            return many if _many(value) else one
        if format_spec == "a":
            return str(value) if _many(value) else f"{_article(str(value))} {value}"
        try:
            return super().format_field(value, format_spec)
        except ValueError:
            raise ConfigError(f"frames/questions.toml: {{:{format_spec}}} is neither a pair of forms "
                              "(singular|plural), nor a (an article), nor a format of its value") from None


def _many(value: Any) -> bool:
    return isinstance(value, Several) or plural(str(value))


def _article(word: str) -> str:
    """The indefinite article of a word, by its first letter ([articles] of frames/questions.toml)."""
    table = catalogue.questions().get("articles", {})
    vowel = word[:1].lower() in table.get("before_letters", "")
    return table.get("before" if vowel else "default", "a")


_FORMATTER = _Agreeing()


def fill(templates: Any, fields: Mapping[str, str], values: Sequence[str] = ()) -> str | None:
    """The first template (a string or a list) whose placeholders can all be filled."""
    for tpl in [templates] if isinstance(templates, str) else list(templates or []):
        try:
            return _FORMATTER.vformat(tpl, list(values), dict(fields))
        except (KeyError, IndexError):
            continue
    return None


def listed(names: Sequence[str], table: Mapping[str, str], last: str = " or ") -> str:
    """Names joined as a list reads: "a, b or c" with [which]'s separators, "a, b and c" with [lists]'."""
    sep, final = table.get("separator", ", "), table.get("last_separator", last)
    return final.join([sep.join(names[:-1]), names[-1]]) if len(names) > 1 else "".join(names)


def sentence(text: str) -> str:
    return text[:1].upper() + text[1:] if text else text


@dataclass
class Speaker:
    """Names individuals and renders message keys for one world."""

    world: World
    name_classes: dict[str, str] = field(default_factory=dict)

    @property
    def texts(self) -> dict[str, Any]:
        return catalogue.questions()

    def label(self, iri: str) -> str:
        graph, ref = self.world.graph, URIRef(iri)
        for prop in (RDFS.label, SKOS.prefLabel, SKOS.altLabel):
            value = graph.value(ref, prop)
            if value is not None:
                return str(value)
        return local_name(iri).replace("_", " ")

    def name(self, iri: str) -> str:
        names = self.texts.get("names", {})
        tpl = names.get(self.name_classes.get(iri, "default"), names.get("default", "{label}"))
        return tpl.format(label=self.label(iri))

    def frame_name(self, frame: str) -> str:
        info = catalogue.frames().get(frame)
        return info.label if info else frame

    def voiced(self, words: str, head: str, iri: str | None) -> str:
        """The speaker's words as the robot repeats them: a head naming the speaker or the robot is said
        as ``[names]`` says ("bring to me" is asked back as "bring to you")."""
        if not iri or self.name_classes.get(iri) not in ("speaker", "self") or not head:
            return words
        name = self.name(iri)
        return " ".join(name if w.lower() == head.lower() else w for w in words.split())

    def reason(self, frame: str) -> str:
        info = catalogue.frames().get(frame)
        return info.reason if info and info.reason else self.frame_name(frame)

    def argument(self, sym: clingo.Symbol, section: str = "") -> str:
        """An argument as words: ``e(IRI)`` its name, ``w(..)`` the words, ``m(Key, Args)`` the message
        ``Key`` of the same section ("Yes, {0}" said of where a thing is)."""
        if sym.type == clingo.SymbolType.Function and sym.name == "m" and len(sym.arguments) == 2:
            key, args = sym.arguments
            return self._phrase(section, key.name, [self.argument(a, section) for a in args.arguments])
        if sym.type == clingo.SymbolType.Function and len(sym.arguments) == 1 and sym.name:
            inner = text_of(sym.arguments[0])
            render = {"e": self.name, "w": str, "frame": self.frame_name, "reason": self.reason}
            return render.get(sym.name, str)(inner)
        return text_of(sym)

    def render(self, section: str, key: str, args: Sequence[clingo.Symbol], **extra: str) -> str:
        """The message ``key`` of ``section`` with positional arguments {0}, {1}, ..."""
        return self._render(section, key, [self.argument(a, section) for a in args], extra)

    def _render(self, section: str, key: str, values: list[str], extra: Mapping[str, str] | None = None) -> str:
        return sentence(self._phrase(section, key, values, extra))

    def _phrase(self, section: str, key: str, values: list[str], extra: Mapping[str, str] | None = None) -> str:
        text = fill(self.texts.get(section, {}).get(key), extra or {}, values)
        return text or " ".join([key.replace("_", " "), *values])

    def sentences(self, section: str, messages: Sequence[tuple[int, str, Sequence[clingo.Symbol]]],
                  across: bool = False) -> list[str]:
        """One sentence per message (task, key, arguments), in order; messages of one task and key that
        differ only in the individual they start with are said once, of all of them, where the first was
        ("The milk and the juice are in the fridge.", [lists] joining the names), not once each, and with
        ``across`` those of several tasks too (notes: "turn everything off" says "Nothing to do for the oven
        and the tv: ..."; an answer is each question's own); a sentence two tasks give alike (the copies of
        "put all the mugs in the dishwasher": no dishwasher) is said once."""
        groups: dict[tuple, list[Sequence[clingo.Symbol]]] = {}
        for k, key, args in messages:
            joins = bool(args) and args[0].type == clingo.SymbolType.Function and args[0].name == "e"
            kind = (key, joins, *map(str, args[1:] if joins else args))
            groups.setdefault(kind if across else (*kind, k), []).append(args)
        out = []
        for (key, joins, *_), group in groups.items():
            values = [self.argument(a, section) for a in group[0]]
            if joins and len(group) > 1:  # (the same individual of several tasks is named once)
                names = list(dict.fromkeys(self.argument(args[0], section) for args in group))
                if len(names) > 1:
                    values[0] = Several(listed(names, self.texts.get("lists", {}), " and "))
            text = self._render(section, key, values)
            if text not in out:
                out.append(text)
        return out

    def missing(self, frame: str, role: str, fields: Mapping[str, str]) -> str:
        table = self.texts.get("missing", {})
        extra = {"role": role.lower().replace("_", " "), "name": self.frame_name(frame)} | dict(fields)
        text = fill(table.get(frame, {}).get(role, []), extra) or fill(table.get("default", []), extra)
        return sentence(text or f"{role}?")

    def which(self, head: str, candidates: Sequence[str], fields: Mapping[str, str]) -> str:
        table = self.texts.get("which", {})
        names = listed([self.name(c) for c in candidates], table)
        extra = {"head": head, "candidates": names} | dict(fields)
        return sentence(fill(table.get("default", []), extra) or names + "?")
