"""Telling candidates apart: describing them from the world and finding the one a reply means.

"Which mug do you mean: the red mug on the kitchen table or the blue mug on
the dinner table?" names each candidate by its label and where it is, so the
person can answer with either ("the red one", "the one on the dinner table",
"the second").  The wording per kind of place is ``[describe]`` in
``frames/questions.toml``; where things are comes from the contract's
vocabulary (``tcar:at``, ``tcar:inRoom``, ``tcar:holds``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from rdflib import URIRef
from rdflib.namespace import RDF, RDFS, SKOS

from ..kb.world import TCAR, World
from ..logic.messages import Speaker, fill, listed, sentence
from .answers import normalise, ordinal
from .templates import section


@dataclass(frozen=True)
class Candidate:
    iri: str
    description: str
    words: frozenset[str]  # every word of its names and of its place's names


def _names(world: World, node: URIRef) -> list[str]:
    return [str(v) for p in (RDFS.label, SKOS.prefLabel, SKOS.altLabel) for v in world.graph.objects(node, p)]


def _place(world: World, node: URIRef) -> URIRef | None:
    """Where an individual is: what it is at, who holds it, or its room."""
    graph = world.graph
    return (graph.value(node, TCAR.at) or graph.value(None, TCAR.holds, node)
            or graph.value(node, TCAR.inRoom))


def _describe(world: World, iri: str, speaker: Speaker) -> Candidate:
    node = URIRef(iri)
    name = speaker.name(iri)
    words = {w for n in _names(world, node) for w in normalise(n).split()}
    place = _place(world, node)
    if place is None:
        return Candidate(iri, name, frozenset(words))
    room = world.graph.value(place, TCAR.inRoom)
    for where in (place, room) if room is not None else (place,):
        words |= {w for n in _names(world, where) for w in normalise(n).split()}
    table = section("describe")
    types = {str(t).rsplit("#", 1)[-1] for t in world.graph.objects(place, RDF.type)}
    # "Person Furniture" before "Furniture": Bob is at the dining table, a mug on it
    own = {str(t).rsplit("#", 1)[-1] for t in world.graph.objects(node, RDF.type)}
    keys = [f"{o} {t}" for o in sorted(own) for t in sorted(types)] + sorted(types)
    template = next((table[k] for k in keys if k in table), table.get("default", "{name}"))
    return Candidate(iri, fill(template, {"name": name, "place": speaker.name(str(place))}) or name, frozenset(words))


def describe(world: World, candidates: Sequence[str], name_classes: Mapping[str, str] | None = None) -> list[Candidate]:
    """Each candidate with its description; where two read the same, only the place tells them apart anyway.
    ``name_classes`` are the rules' (report.lp name_class/2): "Alice", not "the Alice"."""
    speaker = Speaker(world, dict(name_classes or {}))
    return [_describe(world, iri, speaker) for iri in candidates]


def which_question(world: World, head: str, candidates: Sequence[str],
                   name_classes: Mapping[str, str] | None = None) -> str:
    """The [which] question of the logic program's wording, with candidates described by place."""
    table = section("which")
    described = [c.description for c in describe(world, candidates, name_classes)]
    names = listed(described, table)
    text = fill(table.get("default", []), {"head": head, "candidates": names}) or names + "?"
    return sentence(text)


def choose(world: World, candidates: Sequence[str], reply: str) -> str | None:
    """The candidate a reply points at: by IRI, by ordinal, or by the most words shared, if unique."""
    text = reply.strip()
    if text in candidates:
        return text
    index = ordinal(text, len(candidates))
    if index is not None:
        return candidates[index]
    said = set(normalise(text).split())
    scores = [(len(said & c.words), c.iri) for c in describe(world, candidates)]
    best = max((s for s, _ in scores), default=0)
    winners = [iri for s, iri in scores if s == best]
    return winners[0] if best > 0 and len(winners) == 1 else None
