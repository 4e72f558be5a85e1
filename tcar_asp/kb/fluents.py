"""The translation of a world graph into ASP facts, declared by SPARQL files under ``kb/fluents/``.

Each ``NAME.rq`` file is one SELECT query whose rows become facts of the
predicate NAME, arguments in the order of the SELECT variables.  A header of
``#@ key: value`` comment lines says how:

    #@ kind: fluent      rows are initial-state fluents: init(NAME(a, b))
    #@ kind: static      rows are static facts: NAME(a, b)  (the default)
    #@ const: ?var       values of ?var become ASP constants (IRI local name,
                         lower-cased) instead of strings

IRIs and literals become clingo strings, integers numbers; they are built as
clingo symbols, never spliced into program text.  Adding a world property and
a fluent is adding one ``.rq`` file: no Python changes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import clingo
from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from .. import config
from ..errors import ConfigError
from .world import World

_HEADER = re.compile(r"^#@\s*(\w+)\s*:\s*(.*?)\s*$")
_CONST = re.compile(r"^[a-z][A-Za-z0-9_]*$")


@dataclass(frozen=True)
class FluentMapping:
    name: str
    kind: str  # "fluent" or "static"
    query: str
    consts: frozenset[str]
    path: Path


def _read_mapping(path: Path) -> FluentMapping:
    text = path.read_text(encoding="utf-8")
    meta: dict[str, list[str]] = {}
    for line in text.splitlines():
        m = _HEADER.match(line.strip())
        if m:
            meta.setdefault(m.group(1), []).append(m.group(2))
    kind = (meta.get("kind") or ["static"])[0]
    if kind not in ("fluent", "static"):
        raise ConfigError(f"{path}: kind must be 'fluent' or 'static', not {kind!r}")
    consts = frozenset(v.lstrip("?") for vals in meta.get("const", []) for v in vals.split())
    return FluentMapping(path.stem, kind, text, consts, path)


@lru_cache(maxsize=8)
def mappings(directory: Path | None = None) -> tuple[FluentMapping, ...]:
    directory = directory or config.kb_dir() / "fluents"
    files = sorted(directory.glob("*.rq"))
    if not files:
        raise ConfigError(f"{directory}: no fluent mappings (*.rq)")
    return tuple(_read_mapping(p) for p in files)


def local_name(iri: str) -> str:
    return re.split(r"[#/]", iri.rstrip("/#"))[-1]


def _symbol(value, as_const: bool) -> clingo.Symbol:
    if as_const:
        name = local_name(str(value)).lower() if isinstance(value, URIRef) else str(value).lower()
        if _CONST.match(name):
            return clingo.Function(name)
    if isinstance(value, Literal) and value.datatype in (XSD.integer, XSD.int, XSD.long):
        try:
            return clingo.Number(int(value))
        except (TypeError, ValueError):
            pass
    return clingo.String(str(value))


def world_facts(world: World, directory: Path | None = None) -> list[clingo.Symbol]:
    """All facts the mappings derive from ``world``, as clingo symbols."""
    facts: list[clingo.Symbol] = []
    for mp in mappings(directory):
        result = world.query(mp.query)
        names = [str(v) for v in result.vars]
        for row in result:
            args = [_symbol(val, name in mp.consts) for name, val in zip(names, row) if val is not None]
            if len(args) != len(names):
                continue  # an unbound column: no fact
            atom = clingo.Function(mp.name, args)
            facts.append(clingo.Function("init", [atom]) if mp.kind == "fluent" else atom)
    return facts
