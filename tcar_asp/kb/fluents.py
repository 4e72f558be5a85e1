"""The translation between a world graph and the planner's facts, declared by SPARQL files under ``kb/fluents/``.

Each ``NAME.rq`` file is one SELECT query whose rows become facts of the
predicate NAME, arguments in the order of the SELECT variables.  The queries
run over the world plus ``kb/vocab.ttl`` (so ``isa`` is closed under the
vocabulary's subclass axioms).  A header of ``#@ key: value`` comment lines
says how (see :mod:`tcar_asp.kb.declared` for long values):

    #@ kind: fluent      rows are initial-state fluents: init(NAME(a, b))
    #@ kind: static      rows are static facts: NAME(a, b)  (the default)
    #@ const: ?var       values of ?var become ASP constants (IRI local name,
                         lower-cased) instead of strings
    #@ literal: ?var     on write-back, values of ?var are literals, not IRIs
    #@ add: CONSTRUCT …  on write-back, the triples that make a fluent true
    #@ remove: CONSTRUCT …  on write-back, the triples that make it false

The write-back templates run with the SELECT variables bound to the fluent's
arguments; what they add goes through the world laws (``kb/laws``), so the
newer fact replaces what it contradicts.  IRIs and literals become clingo
strings, integers numbers; they are built as clingo symbols, never spliced
into program text.  Adding a world property and a fluent is adding one
``.rq`` file: no Python changes.
"""

from __future__ import annotations

import re
import threading
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Iterable, Sequence

import clingo
from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from .. import config
from ..errors import ConfigError, InputError
from .declared import local_name, read_headers, variables
from .view import Row, Triple, View, bind_values, body, paused_gc

if TYPE_CHECKING:
    from .world import World

#: A fluent atom as the planner hands it back: ("hasobject", (holder_iri, object_iri)).
Atom = tuple[str, tuple[str, ...]]

_CONST = re.compile(r"^[a-z][A-Za-z0-9_]*$")
_PREFIX = re.compile(r"^\s*PREFIX\s+[\w.-]*:\s*<[^>]*>", re.IGNORECASE | re.MULTILINE)
_IRI = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:[^\s<>\"{}|^`\\]*$")
_INTEGERS = frozenset(str(t) for t in (XSD.integer, XSD.int, XSD.long, XSD.short, XSD.nonNegativeInteger))


@dataclass(frozen=True)
class FluentMapping:
    name: str
    kind: str  # "fluent" or "static"
    query: str
    consts: frozenset[str]
    path: Path
    literals: frozenset[str] = frozenset()
    add: tuple[str, ...] = ()
    remove: tuple[str, ...] = ()


def _read_mapping(path: Path) -> FluentMapping:
    text = path.read_text(encoding="utf-8")
    meta = read_headers(text, path)
    kind = (meta.get("kind") or ["static"])[0]
    if kind not in ("fluent", "static"):
        raise ConfigError(f"{path}: kind must be 'fluent' or 'static', not {kind!r}")
    if not re.search(r"\bSELECT\b", body(text), re.IGNORECASE):
        raise ConfigError(f"{path}: a fluent mapping is one SELECT query")
    prologue = "".join(m.group(0) + "\n" for m in _PREFIX.finditer(body(text)))  # templates share the file's prefixes
    return FluentMapping(
        path.stem, kind, text,
        consts=frozenset().union(*map(variables, meta.get("const", []))),
        path=path,
        literals=frozenset().union(*map(variables, meta.get("literal", []))),
        add=tuple(prologue + t for t in meta.get("add", [])),
        remove=tuple(prologue + t for t in meta.get("remove", [])))


@lru_cache(maxsize=8)
def mappings(directory: Path | None = None) -> tuple[FluentMapping, ...]:
    """The fluent mappings in ``kb/fluents`` (or ``directory``), by file name."""
    directory = directory or config.kb_dir() / "fluents"
    files = sorted(directory.glob("*.rq"))
    if not files:
        raise ConfigError(f"{directory}: no fluent mappings (*.rq)")
    return tuple(_read_mapping(p) for p in files)


def _select(view: View, mp: FluentMapping) -> tuple[list[str], list[Row]]:
    """The mapping's rows, each once: facts are a set, whatever the engine's paths repeat."""
    try:
        names, rows = view.select(mp.query)
    except InputError as err:  # a broken mapping file is the installation's fault, not the user's
        raise ConfigError(f"{mp.path}: {err}") from None
    return names, list(dict.fromkeys(rows))


def world_rows(world: "World", directory: Path | None = None) -> dict[str, tuple[list[str], list[Row]]]:
    """Every mapping's (variables, rows) on ``world``: the facts before they become symbols."""
    view = world.view()
    return {mp.name: _select(view, mp) for mp in mappings(directory)}


class _Builder:
    """Makes clingo symbols through clingo's C API, reusing one argument buffer.

    A world of 10,000 objects is about 75,000 symbols, and clingo's Python
    constructors spend most of their time allocating a fresh C buffer for each
    one; calling the same C functions with one reused buffer is about six
    times faster.  The C API is reached through clingo's own cffi module, so
    the builder checks at start that it makes exactly the symbols the public
    constructors make, and falls back to those if anything is different.
    """

    def __init__(self) -> None:
        from clingo._internal import _ffi, _lib  # clingo's own cffi binding (clingo >= 5.5)
        from clingo.symbol import Symbol

        self._lib, self._wrap = _lib, Symbol
        self._args = _ffi.new("clingo_symbol_t[]", 16)
        self._out = _ffi.new("clingo_symbol_t*")
        self._create = _lib.clingo_symbol_create_function
        self._names: dict[str, bytes] = {}
        probe = clingo.Function("f", [clingo.String("a\"b"), clingo.Number(-3), clingo.Function("c")])
        if self.function("f", [self.string("a\"b"), self.number(-3), self.function("c", ())]) != probe:
            raise ImportError("clingo's C API does not behave as expected")

    def function(self, name: str, args: Sequence[clingo.Symbol]) -> clingo.Symbol:
        if len(args) > 16:
            return clingo.Function(name, args)
        buf = self._args
        for i, arg in enumerate(args):
            buf[i] = arg._rep
        encoded = self._names.get(name) or self._names.setdefault(name, name.encode())
        if not self._create(encoded, buf, len(args), True, self._out):
            return clingo.Function(name, args)  # let clingo raise its own error
        return self._wrap(self._out[0])

    def string(self, text: str) -> clingo.Symbol:
        if not self._lib.clingo_symbol_create_string(text.encode(), self._out):
            return clingo.String(text)
        return self._wrap(self._out[0])

    def number(self, value: int) -> clingo.Symbol:
        if not -2**31 <= value < 2**31:
            return clingo.Number(value)  # clingo's own range error
        self._lib.clingo_symbol_create_number(value, self._out)
        return self._wrap(self._out[0])


class _PublicBuilder:
    """The same through clingo's public constructors, where its C API cannot be reached."""

    function = staticmethod(clingo.Function)
    string = staticmethod(clingo.String)
    number = staticmethod(clingo.Number)


def _builder() -> _Builder | _PublicBuilder:
    try:
        return _Builder()
    except Exception:  # any other clingo build: the public way is always right
        return _PublicBuilder()


_LOCAL = threading.local()


def symbol_builder() -> _Builder | _PublicBuilder:
    """This thread's symbol builder, made once (its argument buffer is not shared between threads).

    For code making many small symbols each time, as the facts of every instruction
    (tcar_asp/logic/facts.py): clingo's public constructors cost a fresh C buffer each.
    """
    build = getattr(_LOCAL, "build", None)
    if build is None:
        build = _LOCAL.build = _builder()
    return build


class _Symbols:
    """Engine terms to clingo symbols, each distinct term converted once (a big world repeats most terms)."""

    def __init__(self, describe, build: _Builder | _PublicBuilder) -> None:
        self._describe = describe
        self._build = build
        self._cache: tuple[dict, dict] = ({}, {})
        #: the texts of the IRIs made strings: the world's individuals (a label is a literal, never one)
        self.iris: set[str] = set()

    def rows(self, rows: Iterable[tuple], flags: Sequence[bool]) -> list[list[clingo.Symbol]]:
        """Each row's symbols, leaving out rows with an unbound column (no fact)."""
        caches = [self._cache[f] for f in flags]
        describe, out = self._describe, []
        for row in rows:
            args = []
            for value, cache, as_const in zip(row, caches, flags):
                sym = cache.get(value)
                if sym is None:
                    if value is None:
                        break
                    sym = cache[value] = self._symbol(*describe(value), as_const)
                args.append(sym)
            else:
                out.append(args)
        return out

    def _symbol(self, text: str, is_iri: bool, datatype: str | None, as_const: bool) -> clingo.Symbol:
        if as_const:
            name = (local_name(text) if is_iri else text).lower()
            if _CONST.match(name):
                return self._build.function(name, ())
        if datatype in _INTEGERS:
            try:
                return clingo.Number(int(text))
            except ValueError:
                pass
        if is_iri:
            self.iris.add(text)
        return self._build.string(text)


def world_facts(world: "World", directory: Path | None = None) -> list[clingo.Symbol]:
    """All facts the mappings derive from ``world``, as clingo symbols (a fresh list each call).

    Remembered until the world changes, so a conversation planning task after
    task on an unchanged world translates it once.
    """
    return list(_translated(world, directory)[0])


def world_individuals(world: "World", directory: Path | None = None) -> frozenset[str]:
    """The strings of :func:`world_facts` that are IRIs (individuals), not literals (words).

    Why: both are clingo strings in the facts, and the logic's relevance closure
    (tcar_asp/logic/relevance.py) must tell a thing from a word naming it.
    """
    return _translated(world, directory)[1]


def _translated(world: "World", directory: Path | None) -> tuple[list[clingo.Symbol], frozenset[str]]:
    """The facts and individuals, remembered until the world changes (one translation for both)."""
    key = (world.generation, directory)
    if key[0] is not None and world._facts is not None and world._facts[0] == key:
        return world._facts[1], world._facts[2]
    with paused_gc():
        facts, iris = _translate(world, directory)
    if key[0] is not None:
        world._facts = (key, facts, iris)
    return facts, iris


def _translate(world: "World", directory: Path | None) -> tuple[list[clingo.Symbol], frozenset[str]]:
    facts: list[clingo.Symbol] = []
    view = world.view()
    build = _builder()
    symbols = None
    for mp in mappings(directory):
        try:
            names, rows, describe = view.select_native(mp.query)
        except InputError as err:
            raise ConfigError(f"{mp.path}: {err}") from None
        symbols = symbols or _Symbols(describe, build)
        atoms = [build.function(mp.name, args) for args in
                 symbols.rows(dict.fromkeys(rows), [name in mp.consts for name in names])]
        facts.extend([build.function("init", (a,)) for a in atoms] if mp.kind == "fluent" else atoms)
    return facts, frozenset(symbols.iris if symbols else ())


def _fluent_mappings(directory: Path | None) -> dict[str, FluentMapping]:
    return {mp.name: mp for mp in mappings(directory) if mp.kind == "fluent"}


def current_fluents(view: View, directory: Path | None = None) -> dict[str, tuple[list[str], set[tuple[str, ...]]]]:
    """Each fluent mapping's variables and its atoms' arguments (as strings) in ``view``."""
    out = {}
    for name, mp in _fluent_mappings(directory).items():
        names, rows = _select(view, mp)
        out[name] = (names, {tuple(str(v) for v in row) for row in rows if None not in row})
    return out


def world_fluents(world: "World", directory: Path | None = None) -> set[Atom]:
    """The world's fluent atoms, in the form :meth:`World.apply_state` takes."""
    return {(name, args) for name, (_, atoms) in current_fluents(world.view(), directory).items()
            for args in atoms}


def _arg_text(value) -> str:
    """A fluent argument as the planner may give it (str, rdflib term or clingo symbol) as a string."""
    if isinstance(value, clingo.Symbol):
        if value.type == clingo.SymbolType.String:
            return value.string
        if value.type == clingo.SymbolType.Number:
            return str(value.number)
        return str(value)
    return str(value)


def _normalise(fluents: Iterable[Atom | clingo.Symbol]) -> set[Atom]:
    out = set()
    for item in fluents:
        if isinstance(item, clingo.Symbol):  # init(f(..)) or f(..)
            if item.name == "init" and len(item.arguments) == 1:
                item = item.arguments[0]
            item = (item.name, tuple(item.arguments))
        try:
            name, args = item
        except (TypeError, ValueError):
            raise InputError(f"a fluent is (name, args), not {item!r}") from None
        out.add((str(name), tuple(_arg_text(a) for a in args)))
    return out


def _term(mp: FluentMapping, var: str, text: str):
    if var in mp.literals:
        return Literal(text)
    if not _IRI.match(text):
        raise InputError(f"fluent {mp.name}: argument ?{var} must be an IRI, not {text!r}")
    return URIRef(text)


def _instantiate(view: View, mp: FluentMapping, templates: Sequence[str], names: list[str],
                 atoms: Iterable[tuple[str, ...]], what: str) -> set[Triple]:
    rows = []
    for args in atoms:
        if len(args) != len(names):
            raise InputError(f"fluent {mp.name} takes {len(names)} arguments, not {len(args)}: {args}")
        rows.append(tuple(_term(mp, var, a) for var, a in zip(names, args)))
    if not rows:
        return set()
    if not templates:
        raise ConfigError(f"{mp.path}: no '#@ {what}:' template, so the world cannot record this change of {mp.name}")
    triples: set[Triple] = set()
    for template in templates:
        query = bind_values(template, names, rows)
        if query:
            try:
                triples |= view.construct(query)
            except InputError as err:
                raise ConfigError(f"{mp.path}: '#@ {what}:' template: {err}") from None
    return triples


def state_update(view: View, fluents: Iterable[Atom | clingo.Symbol],
                 directory: Path | None = None) -> tuple[set[Triple], set[Triple]]:
    """The triples to remove and to add so that ``view``'s fluents become exactly ``fluents``.

    Names without a fluent mapping (atoms the rules derive, such as
    near_device) are ignored: the world records only what the mappings read.
    """
    target = _normalise(fluents)
    maps = _fluent_mappings(directory)
    remove: set[Triple] = set()
    add: set[Triple] = set()
    for name, (names, now) in current_fluents(view, directory).items():
        wanted = {args for n, args in target if n == name}
        mp = maps[name]
        remove |= _instantiate(view, mp, mp.remove, names, now - wanted, "remove")
        add |= _instantiate(view, mp, mp.add, names, wanted - now, "add")
    return remove, add


def check_state(view: View, fluents: Iterable[Atom | clingo.Symbol], directory: Path | None = None) -> None:
    """Raise unless ``view``'s fluents are exactly ``fluents``: a state breaking the laws cannot be written."""
    target = _normalise(fluents)
    names = set(_fluent_mappings(directory))
    now = {(name, args) for name, (_, atoms) in current_fluents(view, directory).items() for args in atoms}
    wanted = {(n, a) for n, a in target if n in names}
    lost, extra = sorted(wanted - now), sorted(now - wanted)
    if lost or extra:
        shown = [f"{n}({', '.join(map(local_name, a))})" for n, a in (lost or extra)[:3]]
        raise InputError(("the state breaks the world laws; it cannot hold " if lost else
                          "the state breaks the world laws; it would also make true ") + ", ".join(shown))
