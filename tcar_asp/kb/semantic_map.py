"""HuRIC semantic maps as worlds, so every corpus command can be planned against the map it was recorded with.

A map lists entities (atom, type, words, coordinates, HuRIC's contain/support
flags) but no relations.  ``kb/huric-types.toml`` says which vocabulary
classes each type becomes and what the converter adds (a robot when the map
has none, the speaker unless a person of the map bears a speaker label, a room when
there is none); the relations come from
geometry: objects are on or in the nearest piece of furniture, everything
else is in the nearest room (furniture one can carry, a chair, stands in it).  Words become lower-cased labels, since the
planner grounds argument heads to individuals by label.  IRIs are
``https://w3id.org/tcar-asp/world/huric/<command id>#<atom>``: the same map
always gives the same world.
"""

from __future__ import annotations

import math
import re
import urllib.parse
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Iterable

from rdflib import RDF, RDFS, SKOS, Literal, Namespace, URIRef

from .. import config
from ..catalogue import read_toml
from ..corpus.model import Command, Entity
from ..errors import ConfigError, InputError
from .world import DEFAULT_PREFIXES, TCAR, World, new_graph

HURIC_WORLDS = "https://w3id.org/tcar-asp/world/huric/"
_NEEDED = ("Room", "Object", "Robot", "Person")


def _key(huric_type: str) -> str:
    """Types compare ignoring case, '_' and '-'."""
    return re.sub(r"[^a-z0-9]", "", huric_type.lower())


@dataclass(frozen=True)
class TypeMap:
    """``kb/huric-types.toml`` read and checked."""

    classes: dict[str, tuple[str, ...]]  # type key -> vocabulary class names
    flags: dict[str, str]  # "support"/"contain" -> the class a flagged listed type also gets
    add_grounded: bool  # add the atoms groundings name but the map lacks
    words: dict[str, tuple[str, ...]]  # type key -> words for every individual of the type
    unlisted: dict[str, str]
    initial_state: tuple[tuple[str, str], ...]
    places: frozenset[str]
    added: dict[str, dict]
    path: Path

    def classes_of(self, entity: Entity) -> tuple[str, ...]:
        found = self.classes.get(_key(entity.type))
        if found:
            if {"Room", "Object"} & set(found):
                return found
            extra = [self.flags[f] for f in ("support", "contain")
                     if getattr(entity, f) and f in self.flags and self.flags[f] not in found]
            return found + tuple(dict.fromkeys(extra))
        flag = "support" if entity.support else "contain" if entity.contain else "other"
        return (self.unlisted.get(flag) or self.unlisted.get("other") or "Object",)


def _check_class(name: str, path: Path) -> str:
    if (TCAR[name], RDF.type, RDFS.Class) not in _vocab():
        raise ConfigError(f"{path}: {name!r} is not a class of the vocabulary (kb/vocab.ttl)")
    return name


def _vocab():
    from .view import vocabulary
    return vocabulary()


@lru_cache(maxsize=4)
def type_map(path: Path | None = None) -> TypeMap:
    """The HuRIC type mapping (``kb/huric-types.toml`` unless ``path``)."""
    path = path or config.kb_dir() / "huric-types.toml"
    data = read_toml(path)
    classes: dict[str, list[str]] = {}
    for cls, types in data.get("classes", {}).items():
        _check_class(cls, path)
        for t in types:
            classes.setdefault(_key(t), []).append(cls)
    flags = {k: _check_class(v, path) for k, v in data.get("flags", {}).items()}
    unlisted = {k: _check_class(v, path) for k, v in data.get("unlisted", {}).items()}
    states = tuple((_check_class(c, path), str(s)) for c, s in data.get("initial_state", {}).items())
    places = frozenset(_check_class(c, path) for c in data.get("placement", {}).get("places", []))
    added = data.get("added", {})
    for role in ("robot", "speaker", "room", "place"):
        if not added.get(role, {}).get("atom"):
            raise ConfigError(f"{path}: [added.{role}] needs an atom")
    return TypeMap({k: tuple(v) for k, v in classes.items()}, flags,
                   bool(data.get("grounded", {}).get("add", False)),
                   {_key(t): tuple(ws) for t, ws in data.get("words", {}).items()}, unlisted, states, places, added, path)


@dataclass
class _Individual:
    iri: URIRef
    classes: tuple[str, ...]
    labels: list[str]
    x: float = 0.0
    y: float = 0.0

    def near(self, others: Iterable["_Individual"]) -> "_Individual | None":
        """The closest of ``others`` on the map; ties go to the smaller IRI, so the result is deterministic."""
        return min(others, key=lambda o: (math.hypot(o.x - self.x, o.y - self.y), str(o.iri)), default=None)


def _labels(words: Iterable[str], fallback: str) -> list[str]:
    out: list[str] = []
    for word in words:
        label = " ".join(word.replace("_", " ").lower().split())
        if label and label not in out:
            out.append(label)
    return out or [fallback]


def _added_atom(atom: str, used: set[str]) -> str:
    while atom in used:
        atom += "_added"
    used.add(atom)
    return atom


class _Builder:
    """Collects the individuals of one map, then writes the world's triples."""

    def __init__(self, command: Command, types: TypeMap):
        self.types = types
        self.ns = Namespace(f"{HURIC_WORLDS}{urllib.parse.quote(command.id, safe='')}#")
        self.used = {e.atom for e in command.entities}
        self.all = [self._entity(e) for e in command.entities]
        self.unmapped = self._grounded(command) if types.add_grounded else []
        self.all.extend(self.unmapped)

    def _grounded(self, command: Command) -> list[_Individual]:
        """Atoms the command's groundings name but its map lacks, when the atom's type is listed.

        The annotators grounded "the living room" to an atom of the house the
        map forgot; a pronoun's atom ("it_3") has no listed type and stays out.
        Labels: the grounded words together, and the type's words.
        """
        words = {t.id: t.surface for t in command.tokens}
        tokens: dict[str, list[int]] = {}
        for g in command.groundings:
            if g.atom not in self.used and g.token in words:
                tokens.setdefault(g.atom, []).append(g.token)
        out = []
        for atom, ids in sorted(tokens.items()):
            type_ = re.sub(r"_\d+$", "", atom)
            classes = self.types.classes.get(_key(type_))
            if not classes:
                continue
            said = " ".join(words[i] for i in sorted(ids))
            out.append(_Individual(self.ns[atom], classes,
                                   _labels([said, type_, *self.types.words.get(_key(type_), ())], type_)))
            self.used.add(atom)
        return out

    def _entity(self, e: Entity) -> _Individual:
        words = [*e.lexical_references, *self.types.words.get(_key(e.type), ())]
        return _Individual(self.ns[e.atom], self.types.classes_of(e),
                           _labels(words, _labels([e.type], "thing")[0]), e.x, e.y)

    def add(self, role: str, cls: str, x: float = 0.0, y: float = 0.0) -> _Individual:
        spec = self.types.added[role]
        ind = _Individual(self.ns[_added_atom(spec["atom"], self.used)], (cls,),
                          _labels(spec.get("labels", []), spec["atom"]), x, y)
        self.all.append(ind)
        return ind

    def of(self, cls: str, mapped: bool = False) -> list[_Individual]:
        """Individuals of ``cls``; ``mapped``: only those with a place on the map (not added from groundings)."""
        return [i for i in self.all if cls in i.classes and not (mapped and i in self.unmapped)]

    def speaker(self, x: float, y: float) -> _Individual:
        """The map's person bearing a speaker label (the first by atom), whom the groundings name; else one added."""
        words = set(_labels(self.types.added["speaker"].get("labels", []), ""))
        named = sorted((i for i in self.of("Person") if words & set(i.labels)), key=lambda i: str(i.iri))
        if named:
            named[0].classes = named[0].classes + ("Speaker",)
            return named[0]
        return self.add("speaker", "Speaker", x, y)


def world_from_command(command: Command, types: TypeMap | None = None) -> World:
    """The world of ``command``'s semantic map, in the tcar vocabulary (no file; ``save(path)`` writes one)."""
    types = types or type_map()
    b = _Builder(command, types)
    rooms = b.of("Room", mapped=True) or [b.add("room", "Room")]
    robots = b.of("Robot")
    robot = robots[0] if robots else b.add("robot", "Robot", rooms[0].x, rooms[0].y)
    for ind in b.unmapped:  # no coordinates: where the robot is
        ind.x, ind.y = robot.x, robot.y
    b.speaker(robot.x, robot.y)
    # furniture one can carry (a chair, a bin) holds things but is not where the map's objects are put
    places = [i for i in b.all if types.places & set(i.classes) and not {"Room", "Object"} & set(i.classes)
              and i not in b.unmapped]
    if not places and b.of("Object"):
        places = [b.add("place", "Furniture", robot.x, robot.y)]
    graph = new_graph({"w": str(b.ns)})
    states = dict(types.initial_state)
    for ind in b.all:
        _describe(graph, ind, states)
        if "Room" in ind.classes:
            continue
        carried_place = "Object" in ind.classes and types.places & set(ind.classes)
        if "Object" in ind.classes and not carried_place:
            graph.add((ind.iri, TCAR.at, ind.near(places).iri))
            continue
        room = ind.near(rooms)
        graph.add((ind.iri, TCAR.inRoom, room.iri))
        if carried_place:  # a chair stands in its room
            graph.add((ind.iri, TCAR.at, room.iri))
        if {"Robot", "Person", "Speaker"} & set(ind.classes):
            graph.add((ind.iri, TCAR.at, room.iri))
    prefixes = {"w": str(b.ns), **{p: str(DEFAULT_PREFIXES[p]) for p in ("tcar", "rdfs", "skos")}}
    return World(graph, None, prefixes)


def _describe(graph, ind: _Individual, states: dict[str, str]) -> None:
    for cls in ind.classes:
        graph.add((ind.iri, RDF.type, TCAR[cls]))
    graph.add((ind.iri, RDFS.label, Literal(ind.labels[0])))
    for label in ind.labels[1:]:
        graph.add((ind.iri, SKOS.altLabel, Literal(label)))
    state = next((states[c] for c in states if c in ind.classes), None)
    if state is not None:
        graph.add((ind.iri, TCAR.state, Literal(state)))


def find_command(command_id: str, commands: Iterable[Command] | None = None) -> Command:
    """The bundled corpus command with this id."""
    if commands is None:
        from ..corpus import load_corpus
        commands = load_corpus()
    for command in commands:
        if command.id == command_id:
            return command
    raise InputError(f"no HuRIC command with id {command_id!r} in the bundled corpus")
