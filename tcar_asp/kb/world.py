"""A world model: an rdflib graph in the tcar vocabulary, read from and written to a Turtle file or a store.

Parse errors become one line naming the file and the line, so a robot
operator can fix a hand-edited world without reading a traceback.  Every
change goes through the world laws (``kb/laws``, newer fact wins) and is
computed in a view before it touches the world, so a world is never left
half-updated; a file world reaches its file on :meth:`World.save`, which
writes atomically and keeps the file's prefixes and mode.  A world in a store
(``oxigraph:DIR``, ``sparql:URL``; see :mod:`tcar_asp.kb.stores`) receives
each change as one transaction.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterable, Protocol

import rdflib
from rdflib.namespace import Namespace
from rdflib.plugins.stores.memory import Memory

from .. import config
from ..errors import InputError
from ..atomic import write_atomic
from .laws import Change, settle
from .view import Triple, View, default_prefixes, make_view, paused_gc

if TYPE_CHECKING:
    import clingo

    from .fluents import Atom

#: Prefixes every query may use without declaring them (tcar, rdf, rdfs, skos, xsd).
DEFAULT_PREFIXES = {p: Namespace(ns) for p, ns in default_prefixes().items()}
TCAR = DEFAULT_PREFIXES["tcar"]

_QUERY_PREFIXES = default_prefixes()
_LINE = re.compile(r"(?:at line|line:?)\s*(\d+)", re.IGNORECASE)
_FORMATS = {"turtle": "turtle", "nt": "nt", "ntriples": "nt", "xml": "xml", "n3": "n3",
            "json-ld": "json-ld", "trig": "trig", "nquads": "nquads"}


class CountingMemory(Memory):
    """rdflib's memory store, counting changes so a view built from it is rebuilt only when stale."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.generation = 0

    def add(self, triple, context, quoted: bool = False) -> None:  # type: ignore[override]
        self.generation += 1
        super().add(triple, context, quoted)

    def remove(self, triple, context=None) -> None:  # type: ignore[override]
        self.generation += 1
        super().remove(triple, context)

    def grouped(self):
        """(subject, predicate, objects) groups straight from the index, faster than rdflib's generic
        iteration, which resolves each triple's contexts.  A world graph is the store's only graph."""
        spo = getattr(self, "_Memory__spo", None)
        if spo is None:  # another rdflib release: the generic way
            for (s, p, o), _ in self.triples((None, None, None), None):
                yield s, p, (o,)
            return
        for s, po in spo.items():
            for p, objects in po.items():
                yield s, p, objects


def new_graph(prefixes: dict[str, str] | None = None) -> rdflib.Graph:
    """An empty world graph with the default prefixes (and ``prefixes``) bound."""
    graph = rdflib.Graph(store=CountingMemory(), bind_namespaces="none")
    for prefix, ns in (prefixes or {}).items():
        graph.bind(prefix, ns, override=True, replace=True)
    for prefix, ns in DEFAULT_PREFIXES.items():
        graph.bind(prefix, ns, override=False)
    return graph


def _error_line(err: Exception) -> int | None:
    """The 1-based line of a parse error: counted from the parser's own text and offset when it keeps them
    (rdflib's Turtle parser does; its "at line N" is sometimes off), else read from the message."""
    text, offset = getattr(err, "_str", None), getattr(err, "_i", None)
    if isinstance(text, (bytes, str)) and isinstance(offset, int):
        return text[:offset].count(b"\n" if isinstance(text, bytes) else "\n") + 1
    found = _LINE.search(str(err))
    return int(found.group(1)) if found else None


def _syntax_message(path: Path, err: Exception) -> str:
    text = str(err)
    line = _error_line(err)
    detail = next((ln.strip() for ln in text.splitlines() if ln.strip().lower().startswith("bad syntax")), "")
    detail = re.sub(r"\s*at \^ in:.*", "", detail) or (text.splitlines()[0] if text else type(err).__name__)
    where = f"{path}:{line}" if line else str(path)
    return f"{where}: malformed world: {detail}"


def _format(path: Path, fmt: str | None) -> str:
    return fmt or rdflib.util.guess_format(str(path)) or "turtle"


def read_graph(path: Path, fmt: str | None = None) -> tuple[rdflib.Graph, dict[str, str]]:
    """A world file's graph and the prefixes the file declares; :class:`InputError` on any problem."""
    graph = rdflib.Graph(store=CountingMemory(), bind_namespaces="none")
    try:
        with paused_gc():
            graph.parse(str(path), format=_format(path, fmt))
    except FileNotFoundError:
        raise InputError(f"{path}: no such world file") from None
    except (IsADirectoryError, PermissionError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: cannot read world file: {err}") from None
    except Exception as err:  # rdflib raises BadSyntax, ParserError, ValueError, ...
        raise InputError(_syntax_message(path, err)) from None
    declared = {p: str(ns) for p, ns in graph.namespaces() if p not in ("xml",)}
    for prefix, ns in DEFAULT_PREFIXES.items():
        graph.bind(prefix, ns, override=False)
    return graph, declared


def parse_graph(path: Path, fmt: str | None = None) -> rdflib.Graph:
    """Read a world file, raising :class:`InputError` with file and line on any problem."""
    return read_graph(path, fmt)[0]


class Backend(Protocol):
    """Where a store world lives (see :mod:`tcar_asp.kb.stores`)."""

    spec: str

    def ntriples(self) -> bytes: ...
    def commit(self, change: Change) -> None: ...
    def flush(self) -> None: ...
    def close(self) -> None: ...


def turtle_bytes(graph: rdflib.Graph, prefixes: dict[str, str]) -> bytes:
    """Turtle for ``graph`` declaring every prefix in ``prefixes``, used or not."""
    data = graph.serialize(format="turtle", encoding="utf-8")
    declared = {m.decode() for m in re.findall(rb"^@prefix\s+([^\s:]*):", data, re.MULTILINE)}
    extra = "".join(f"@prefix {p}: <{ns}> .\n" for p, ns in sorted(prefixes.items()) if p not in declared)
    return extra.encode("utf-8") + data


@dataclass
class World:
    """A world graph and where it came from (``path`` is None for a world built in memory).

    ``read_only`` marks the bundled default world, which tcar-asp never
    writes; ``backend`` is set for a world that lives in a store.
    """

    graph: rdflib.Graph
    path: Path | None = None
    prefixes: dict[str, str] = field(default_factory=dict)
    read_only: bool = False
    backend: Backend | None = field(default=None, repr=False)
    _view: tuple[int, View] | None = field(default=None, init=False, repr=False, compare=False)
    #: (cache key, the world's ASP facts, the strings among them that are IRIs): kb/fluents.py
    _facts: tuple[object, list, frozenset] | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def generation(self) -> int | None:
        """Changes so far to an in-memory world (None when they cannot be counted: stores, foreign graphs)."""
        return getattr(self.graph.store, "generation", None)

    # --- reading -------------------------------------------------------------------------------
    def query(self, sparql: str) -> rdflib.query.Result:
        """Run a read-only SPARQL query on the world (not the vocabulary); the default prefixes and the
        world's own (``w:`` in the bundled house) need no PREFIX lines."""
        return self.graph.query(sparql, initNs={**self.prefixes, **_QUERY_PREFIXES})

    def view(self) -> View:
        """The world plus the vocabulary, for the declared queries; rebuilt only when the world changed."""
        generation = self.generation
        if self._view is not None and generation is not None and self._view[0] == generation:
            return self._view[1]
        with paused_gc():
            if self.backend is not None:
                view = make_view(ntriples=self.backend.ntriples())
            elif isinstance(self.graph.store, CountingMemory):
                view = make_view(grouped=self.graph.store.grouped())
            else:
                view = make_view(self.graph)
        if generation is not None:
            self._view = (generation, view)
        return view

    def facts(self) -> list["clingo.Symbol"]:
        """The ASP facts the fluent mappings derive (see :func:`tcar_asp.kb.fluents.world_facts`)."""
        from .fluents import world_facts
        return world_facts(self)

    def fluents(self) -> set["Atom"]:
        """The world's fluent atoms as (name, args) with string args: what :meth:`apply_state` takes."""
        from .fluents import world_fluents
        return world_fluents(self)

    def violations(self) -> list[str]:
        """The world laws this world breaks, one line each (empty for a lawful world)."""
        from .laws import describe, violations
        return describe(violations(self.view()))

    # --- changing ------------------------------------------------------------------------------
    def change(self, remove: Iterable[Triple] = (), add: Iterable[Triple] = (), view: View | None = None,
               check: Callable[[View], None] | None = None) -> Change:
        """Remove and add facts under the world laws: an added fact replaces the old ones it contradicts.

        ``check`` may inspect the settled view and raise before anything reaches the world.
        """
        view = view or self.view()
        try:
            change = settle(view, remove, add)
            if check is not None:
                check(view)
            self._commit(change)
        except BaseException:
            self._view = None  # the view may be half-changed; build it afresh next time
            raise
        return change

    def add_facts(self, triples: Iterable[Triple]) -> Change:
        """An update: new facts win over the old facts they contradict."""
        return self.change((), triples)

    def observe(self, facts: rdflib.Graph | Iterable[Triple]) -> Change:
        """Perception: what the robot sees wins over what the world (or the planner) said."""
        return self.add_facts(iter(facts))

    def update(self, sparql_update: str) -> Change:
        """Run a SPARQL 1.1 Update on the world; its inserts then go through the laws like any new facts."""
        view = self.view()
        before = view.world_triples()
        try:
            view.update(sparql_update, self.prefixes)
        except BaseException:
            self._view = None
            raise
        after = view.world_triples()
        removed, added = before - after, after - before
        view.remove(added)  # back to the world as it is; settle re-applies the update under the laws
        view.add(removed)
        return self.change(removed, added, view)

    def apply_state(self, fluents: Iterable["Atom"]) -> Change:
        """Make the world's fluents exactly ``fluents`` (the planner's final state), writing only the differences.

        Each fluent mapping's ``#@ add:``/``#@ remove:`` templates say which
        triples make an atom true or false; the laws then keep the world
        consistent (the robot's room follows its place, an object handed to
        a person leaves its furniture).  Call :meth:`save` to write the file.
        """
        from .fluents import check_state, state_update
        fluents = list(fluents)
        view = self.view()
        remove, add = state_update(view, fluents)
        return self.change(remove, add, view, check=lambda settled: check_state(settled, fluents))

    def _commit(self, change: Change) -> None:
        if self.backend is not None:
            self.backend.commit(change)
            return
        for triple in change.removed:
            self.graph.remove(triple)
        for triple in change.added:
            self.graph.add(triple)
        if self._view is not None:  # the view already holds the change
            self._view = (self.generation, self._view[1])

    # --- copies and files ----------------------------------------------------------------------
    def local_graph(self) -> rdflib.Graph:
        """The world's triples in a new in-memory graph (a snapshot, for a store world)."""
        graph = new_graph(self.prefixes)
        if self.backend is None:
            for triple in self.graph:
                graph.add(triple)
        else:
            graph.parse(data=self.backend.ntriples(), format="nt")
        return graph

    def copy(self) -> "World":
        """An independent in-memory copy for what-if planning; it has no file, so it never overwrites one."""
        return World(self.local_graph(), None, dict(self.prefixes))

    @property
    def writable(self) -> bool:
        return not self.read_only and (self.path is not None or self.backend is not None)

    def save(self, path: Path | str | None = None) -> Path | None:
        """Write the world: atomically to its file (or ``path``), or flush its store.

        The file is rewritten from the graph, so what the graph does not hold (the
        user's comments, their layout) would be lost: the file it replaces is kept
        beside it as ``NAME.bak`` (one generation, like ``sed -i.bak``).  Refuses to
        write the bundled default world.
        """
        if path is None and self.backend is not None:
            self.backend.flush()
            return None
        target = Path(path) if path is not None else self.path
        if target is None:
            raise InputError("this world has no file; say where to save it")
        if self.read_only and self.path is not None and target.resolve() == self.path.resolve():
            raise InputError(f"{target}: the bundled default world is never modified; give --world FILE")
        fmt = _FORMATS.get(_format(target, None), "turtle")
        graph = self.graph if self.backend is None else self.local_graph()
        if fmt == "turtle":
            data = turtle_bytes(graph, self.prefixes)
        else:
            data = graph.serialize(format=fmt, encoding="utf-8")
        _keep_previous(target, data)
        write_atomic(target, data)
        return target

    def close(self) -> None:
        if self.backend is not None:
            self.backend.close()


def backup_path(path: Path) -> Path:
    return path.with_name(path.name + ".bak")


def _keep_previous(target: Path, data: bytes) -> None:
    """Copy the file about to be replaced to its backup, unless nothing would change."""
    try:
        previous = target.read_bytes()
    except FileNotFoundError:
        return
    except OSError as err:
        raise InputError(f"{target}: cannot read: {err.strerror or err}") from None
    if previous != data:
        write_atomic(backup_path(target), previous)


def load_world(path: Path | str | None = None, store: str | None = None) -> World:
    """The world in ``path``, in the store ``store`` (``oxigraph:DIR``, ``sparql:URL``), or the bundled default world."""
    if store:
        if path:
            raise InputError("give a world file or a store, not both (load a file into a store with 'kb load')")
        from .stores import open_store
        return open_store(store)
    bundled = path is None
    path = Path(path) if path else config.default_world()
    graph, declared = read_graph(path)
    return World(graph, path, declared, read_only=bundled)
