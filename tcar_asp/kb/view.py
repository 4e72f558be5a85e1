"""The dataset the declared queries (fluent mappings, write templates, laws) run on: a world plus the vocabulary.

World files never contain the vocabulary's axioms, yet ``isa`` must be closed
under them, so every declared query sees the world's triples together with
``kb/vocab.ttl``.  A view is a private, mutable copy: the law engine adds and
removes facts in it to see their consequences before anything reaches the
world.  It runs on pyoxigraph when installed (an in-memory store; fast enough
for a 10,000-object world) and on rdflib otherwise, with the same queries.
User queries and updates (``kb query``/``kb update``) see the world alone.
"""

from __future__ import annotations

import gc
import re
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path
from typing import Callable, Iterable, Iterator, Protocol, Sequence

import rdflib
from rdflib import BNode, Literal, URIRef
from rdflib.graph import ReadOnlyGraphAggregate
from rdflib.term import Node

from .. import config
from ..errors import ConfigError, InputError

try:  # the fast engine is optional (extras "stores"/"dev")
    import pyoxigraph as ox
except ImportError:  # pragma: no cover - exercised only without the extra
    ox = None

Triple = tuple[Node, Node, Node]
Row = tuple[Node | None, ...]
Groups = Iterable[tuple[Node, Node, Iterable[Node]]]  # (subject, predicate, objects)
Lexical = tuple[str, bool, str | None]  # (text, is an IRI, literal datatype IRI)

#: Where a view keeps the vocabulary (pyoxigraph); never a graph of any world.
VOCAB_GRAPH = "urn:tcar-asp:vocabulary"

_NS = {"tcar": "https://w3id.org/tcar-asp/vocab#",
       "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
       "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
       "skos": "http://www.w3.org/2004/02/skos/core#",
       "xsd": "http://www.w3.org/2001/XMLSchema#"}
_XSD_STRING = _NS["xsd"] + "string"
_LANG_STRING = _NS["rdf"] + "langString"
_WHERE = re.compile(r"\bWHERE\s*\{", re.IGNORECASE)


@contextmanager
def paused_gc() -> Iterator[None]:
    """Pause Python's cyclic garbage collector during bulk work on a big world.

    Building tens of thousands of terms and symbols triggers collections that
    each walk the whole rdflib graph; pausing them makes a 10,000-object
    translation about 40% faster.  Nothing made here is cyclic garbage, and
    the collector's previous state is restored.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def default_prefixes() -> dict[str, str]:
    """Prefixes every query may use without declaring them."""
    return dict(_NS)


@lru_cache(maxsize=4)
def _vocabulary(path: Path) -> rdflib.Graph:
    graph = rdflib.Graph()
    try:
        graph.parse(str(path), format="turtle")
    except FileNotFoundError:
        raise ConfigError(f"{path}: vocabulary not found") from None
    except Exception as err:
        raise ConfigError(f"{path}: malformed vocabulary: {str(err).splitlines()[0]}") from None
    return graph


def vocabulary() -> rdflib.Graph:
    """The core vocabulary (``kb/vocab.ttl``), read once; treat as read-only."""
    return _vocabulary(config.kb_dir() / "vocab.ttl")


def body(query: str) -> str:
    """The query without its comment lines, so headers never count as SPARQL."""
    return "\n".join(ln for ln in query.splitlines() if not ln.lstrip().startswith("#"))


def bind_values(query: str, names: Sequence[str], rows: Iterable[Sequence[Node]]) -> str | None:
    """``query`` with a VALUES block binding ``names`` to ``rows`` at the start of its WHERE group.

    Inside the group (rather than after the query) so the group's FILTERs see
    the bindings.  Rows holding blank nodes are left out (SPARQL cannot name
    them).  None when no row is left: such a query has no solutions anyway.
    """
    data = [" ".join(t.n3() for t in row) for row in rows
            if not any(isinstance(t, BNode) for t in row)]
    if not data:
        return None
    text = body(query)
    match = _WHERE.search(text)
    if not match:
        raise ConfigError(f"a declared query needs a 'WHERE {{' to bind its variables: {text.strip()[:60]}")
    block = " VALUES (" + " ".join("?" + n for n in names) + ") { " + " ".join(f"({d})" for d in data) + " } "
    return text[:match.end()] + block + text[match.end():]


class View(Protocol):
    """What the declared queries need from a dataset."""

    def select(self, query: str) -> tuple[list[str], list[Row]]: ...
    def select_native(self, query: str) -> tuple[list[str], list[tuple], Callable[[object], Lexical]]: ...
    def construct(self, query: str) -> set[Triple]: ...
    def update(self, update: str, prefixes: dict[str, str] | None = None) -> None: ...
    def add(self, triples: Iterable[Triple]) -> None: ...
    def remove(self, triples: Iterable[Triple]) -> None: ...
    def __contains__(self, triple: Triple) -> bool: ...
    def world_triples(self) -> set[Triple]: ...


#: N-Triples string escapes (ECHAR): what a plain literal's text needs between its quotes.
_NT_ESCAPES = str.maketrans({"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r"})


def _query_error(err: Exception) -> InputError:
    first = str(err).splitlines()[0] if str(err) else type(err).__name__
    return InputError(f"bad SPARQL: {first}")


def rdf_lexical(term: Node) -> Lexical:
    """An rdflib term as (text, is an IRI, literal datatype)."""
    datatype = getattr(term, "datatype", None)
    return str(term), isinstance(term, URIRef), str(datatype) if datatype else None


def _ox_lexical(term) -> Lexical:
    if isinstance(term, ox.Literal):
        return term.value, False, term.datatype.value
    return term.value, isinstance(term, ox.NamedNode), None


class OxView:
    """A pyoxigraph in-memory store: the world in the default graph, the vocabulary in its own graph."""

    def __init__(self, triples: Iterable[Triple] = (), ntriples: bytes | None = None, grouped: Groups = ()):
        self.store = ox.Store()
        self._to: dict[Node, object] = {}
        self._back: dict[object, Node] = {}
        if ntriples:
            self.store.load(ntriples, format=ox.RdfFormat.N_TRIPLES)
        self.add(triples)
        self._add_grouped(grouped)
        vocab = ox.NamedNode(VOCAB_GRAPH)
        self.store.extend([ox.Quad(*map(self._ox, t), vocab) for t in vocabulary()])
        self._union = [ox.DefaultGraph(), vocab]

    # --- term conversion (cached both ways, so results come back as the very rdflib terms put in) ---
    def _ox(self, term: Node):
        out = self._to.get(term)
        if out is None:
            if isinstance(term, URIRef):
                out = ox.NamedNode(term)
            elif isinstance(term, Literal):
                out = ox.Literal(str(term), language=term.language,
                                 datatype=ox.NamedNode(term.datatype) if term.datatype else None)
            elif isinstance(term, BNode):
                out = ox.BlankNode(str(term))
            else:
                raise InputError(f"not an RDF term: {term!r}")
            self._to[term] = out
            self._back.setdefault(out, term)
        return out

    def _rdf(self, term) -> Node | None:
        if term is None:
            return None
        out = self._back.get(term)
        if out is None:
            if isinstance(term, ox.NamedNode):
                out = URIRef(term.value)
            elif isinstance(term, ox.Literal):
                dt = term.datatype.value
                out = Literal(term.value, lang=term.language,
                              datatype=None if dt in (_XSD_STRING, _LANG_STRING) else URIRef(dt))
            else:
                out = BNode(term.value)
            self._back[term] = out
        return out

    def _quad(self, t: Triple):
        return ox.Quad(self._ox(t[0]), self._ox(t[1]), self._ox(t[2]), ox.DefaultGraph())

    def _add_grouped(self, grouped: Groups) -> None:
        """Add (subject, predicate, objects) groups as N-Triples text, each IRI written once.

        Text parsed by pyoxigraph is twice as fast as building its terms one by
        one; blank nodes go in as terms (its parser renames them), and typed
        literals are remembered so they come back as the very same terms.
        Plain literals, nearly all distinct (labels), are written directly:
        looking them up would cost rdflib's Python-level hash and equality.
        """
        text: dict[Node, str] = {}
        lines: list[str] = []
        odd: list[Triple] = []
        for s, p, objects in grouped:
            if isinstance(s, BNode):
                odd.extend((s, p, o) for o in objects)
                continue
            head = f"{text.get(s) or text.setdefault(s, s.n3())} {text.get(p) or text.setdefault(p, p.n3())} "
            for o in objects:
                if type(o) is Literal and o.datatype is None and o.language is None:
                    lines.append(f'{head}"{str.translate(o, _NT_ESCAPES)}" .\n')
                    continue
                word = text.get(o)
                if word is None:
                    if isinstance(o, BNode):
                        odd.append((s, p, o))
                        continue
                    word = text[o] = o.n3()
                    if isinstance(o, Literal) and o.datatype is not None:
                        self._ox(o)
                lines.append(head + word + " .\n")
        if lines:
            self.store.load("".join(lines).encode("utf-8"), format=ox.RdfFormat.N_TRIPLES)
        self.add(odd)

    def _run(self, query: str):
        try:
            return self.store.query(query, prefixes=_NS, default_graph=self._union)
        except SyntaxError as err:
            raise _query_error(err) from None

    def select_native(self, query: str) -> tuple[list[str], list[tuple], Callable[[object], Lexical]]:
        """Rows in pyoxigraph's own terms and the function describing one (text, IRI?, datatype).

        For the fact translation, which needs no rdflib term and converts
        each distinct term once.
        """
        result = self._run(query)
        return [v.value for v in result.variables], [tuple(sol) for sol in result], _ox_lexical

    def select(self, query: str) -> tuple[list[str], list[Row]]:
        result = self._run(query)
        get, rdf = self._back.get, self._rdf
        return [v.value for v in result.variables], [tuple([get(v) or rdf(v) for v in sol]) for sol in result]

    def construct(self, query: str) -> set[Triple]:
        rdf = self._rdf
        return {(rdf(t.subject), rdf(t.predicate), rdf(t.object)) for t in self._run(query)}

    def update(self, update: str, prefixes: dict[str, str] | None = None) -> None:
        """A user's update on the world alone; ``prefixes`` (the world's) add to the defaults."""
        try:
            self.store.update(update, prefixes={**(prefixes or {}), **_NS})
        except SyntaxError as err:
            raise _query_error(err) from None

    def add(self, triples: Iterable[Triple]) -> None:
        self.store.extend([self._quad(t) for t in triples])

    def remove(self, triples: Iterable[Triple]) -> None:
        for t in triples:
            self.store.remove(self._quad(t))

    def __contains__(self, triple: Triple) -> bool:
        return self._quad(triple) in self.store

    def world_triples(self) -> set[Triple]:
        rdf = self._rdf
        return {(rdf(q.subject), rdf(q.predicate), rdf(q.object))
                for q in self.store.quads_for_pattern(None, None, None, ox.DefaultGraph())}


class RdflibView:
    """The same on rdflib alone: a copy of the world beside the vocabulary."""

    def __init__(self, triples: Iterable[Triple] = ()):
        self.graph = rdflib.Graph()
        for t in triples:
            self.graph.add(t)
        self._union = ReadOnlyGraphAggregate([self.graph, vocabulary()])

    def _run(self, query: str):
        try:
            return self._union.query(query, initNs=_NS)
        except Exception as err:  # pyparsing and evaluation errors alike
            raise _query_error(err) from None

    def select(self, query: str) -> tuple[list[str], list[Row]]:
        result = self._run(query)
        return [str(v) for v in result.vars], [tuple(row) for row in result]

    def select_native(self, query: str) -> tuple[list[str], list[tuple], Callable[[object], Lexical]]:
        names, rows = self.select(query)
        return names, rows, rdf_lexical

    def construct(self, query: str) -> set[Triple]:
        return set(self._run(query))

    def update(self, update: str, prefixes: dict[str, str] | None = None) -> None:
        try:
            self.graph.update(update, initNs={**(prefixes or {}), **_NS})
        except Exception as err:
            raise _query_error(err) from None

    def add(self, triples: Iterable[Triple]) -> None:
        for t in triples:
            self.graph.add(t)

    def remove(self, triples: Iterable[Triple]) -> None:
        for t in triples:
            self.graph.remove(t)

    def __contains__(self, triple: Triple) -> bool:
        return triple in self.graph

    def world_triples(self) -> set[Triple]:
        return set(self.graph)


def fast_engine() -> bool:
    """Whether pyoxigraph is there to run the declared queries."""
    return ox is not None


def make_view(triples: Iterable[Triple] = (), ntriples: bytes | None = None, grouped: Groups = ()) -> View:
    """A view of ``triples`` (plus an N-Triples dump, plus (s, p, objects) groups) with the vocabulary."""
    if ox is not None:
        return OxView(triples, ntriples, grouped)
    triples = list(triples) + [(s, p, o) for s, p, objects in grouped for o in objects]
    if ntriples:
        graph = rdflib.Graph()
        graph.parse(data=ntriples, format="nt")
        triples = list(graph) + triples
    return RdflibView(triples)
