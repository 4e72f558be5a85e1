"""The world laws (``kb/laws/*.rq``) and the rule that resolves a contradiction: the newer fact wins.

An update is a set of facts to remove and a set to add.  The added facts are
the new ones; each law triggered by a new fact either retracts the old facts
it contradicts or derives further facts, until nothing changes.  Everything
happens in a view (the world plus the vocabulary), so the world itself sees
one finished change or none.  The laws are files: the engine knows no
property of the vocabulary.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Iterable

from rdflib import URIRef

from .. import config
from ..errors import ConfigError, InputError
from .declared import expand, local_name, read_headers
from .view import Triple, View, bind_values, body

#: More rounds than any sensible set of laws needs; a loop among user laws ends here.
MAX_ROUNDS = 20
EFFECTS = ("retract", "derive")


@dataclass(frozen=True)
class Law:
    name: str
    on: URIRef
    effect: str
    query: str
    path: Path


@dataclass
class Change:
    """What an update did to a world: the facts it removed and the facts it added."""

    removed: set[Triple] = field(default_factory=set)
    added: set[Triple] = field(default_factory=set)

    def __bool__(self) -> bool:
        return bool(self.removed or self.added)

    def summary(self) -> str:
        return f"{len(self.added)} facts added, {len(self.removed)} removed"


def _read_law(path: Path) -> Law:
    text = path.read_text(encoding="utf-8")
    meta = read_headers(text, path)
    if len(meta.get("on", [])) != 1 or len(meta.get("effect", [])) != 1:
        raise ConfigError(f"{path}: a law needs one '#@ on: PROPERTY' and one '#@ effect: retract|derive'")
    effect = meta["effect"][0]
    if effect not in EFFECTS:
        raise ConfigError(f"{path}: effect must be one of {', '.join(EFFECTS)}, not {effect!r}")
    if not body(text).lstrip().upper().startswith("CONSTRUCT"):
        raise ConfigError(f"{path}: a law is one CONSTRUCT query")
    return Law(path.stem, expand(meta["on"][0], path), effect, text, path)


@lru_cache(maxsize=8)
def laws(directory: Path | None = None) -> tuple[Law, ...]:
    """The laws declared in ``kb/laws`` (or ``directory``)."""
    directory = directory or config.kb_dir() / "laws"
    return tuple(_read_law(p) for p in sorted(directory.glob("*.rq")))


def _consequences(view: View, fresh: set[Triple], effect: str,
                  declared: Iterable[Law]) -> dict[Triple, Law]:
    """Triples the laws of ``effect`` construct for the ``fresh`` facts, with the law that made each."""
    out: dict[Triple, Law] = {}
    for law in declared:
        if law.effect != effect:
            continue
        query = bind_values(law.query, ("s", "o"), [(s, o) for s, p, o in fresh if p == law.on])
        if query:
            for triple in view.construct(query):
                out.setdefault(triple, law)
    return out


def violations(view: View, declared: Iterable[Law] | None = None) -> list[tuple[Law, Triple]]:
    """Where a world breaks its laws: old facts a retract law would remove, facts a derive law is missing.

    Every fact is taken as new, so a world passes only if no fact contradicts
    another and nothing that follows is absent.  For hand-written worlds.
    """
    found: list[tuple[Law, Triple]] = []
    for law in tuple(laws() if declared is None else declared):
        _, rows = view.select(f"SELECT ?s ?o WHERE {{ ?s {law.on.n3()} ?o }}")
        query = bind_values(law.query, ("s", "o"), rows)
        for triple in sorted(view.construct(query)) if query else ():
            if (triple in view) == (law.effect == "retract"):
                found.append((law, triple))
    return found


def describe(found: list[tuple[Law, Triple]]) -> list[str]:
    """One line per broken law, as a person reads it."""
    return [f"{'contradicted' if law.effect == 'retract' else 'missing'}: '{_say(t)}' (law {law.name})"
            for law, t in found]


def _say(triple: Triple) -> str:
    return " ".join(local_name(t) for t in triple)


def settle(view: View, remove: Iterable[Triple], add: Iterable[Triple],
           declared: Iterable[Law] | None = None) -> Change:
    """Apply an update to ``view`` under the laws; the returned change is what the world must undergo.

    Raises :class:`InputError` when the added facts contradict each other
    (no "newer" one to prefer).
    """
    declared = tuple(laws() if declared is None else declared)
    new = set(add)
    change = Change()
    change.removed = {t for t in set(remove) - new if t in view}
    view.remove(change.removed)
    change.added = {t for t in new if t not in view}
    view.add(change.added)
    fresh = set(new)
    for _ in range(MAX_ROUNDS):
        retracted = _consequences(view, fresh, "retract", declared)
        clash = next((t for t in retracted if t in new), None)
        if clash:
            law = retracted[clash]
            raise InputError(f"the new facts contradict each other: law {law.name} ({law.path.name}) "
                             f"retracts '{_say(clash)}', which is one of them")
        gone = {t for t in retracted if t in view}
        view.remove(gone)
        change.removed |= gone
        derived = {t for t in _consequences(view, fresh, "derive", declared) if t not in view}
        if not derived:
            return change
        view.add(derived)
        change.added |= derived
        new |= derived
        fresh = derived
    raise ConfigError(f"the world laws in {config.kb_dir() / 'laws'} do not settle after {MAX_ROUNDS} rounds")
