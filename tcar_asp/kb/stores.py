"""Worlds beyond one file: an on-disk Oxigraph store (large worlds) or a SPARQL 1.1 endpoint (shared worlds).

``--store oxigraph:DIR`` keeps the world in the default graph of an Oxigraph
store in DIR; ``--store sparql:URL`` in the default graph of the endpoint
whose query service is URL (its update service is URL with a final
``/query`` replaced by ``/update``, Oxigraph's and Fuseki's layout, or URL
itself).  Several robots can share one endpoint.  Every change is sent as one
SPARQL Update (``DELETE DATA``/``INSERT DATA``), a single transaction on the
server, so another reader sees the world before or after it.  The declared
queries (fluents, laws) run on a snapshot of the world plus the vocabulary.
The file's prefixes are kept in the store's graph ``urn:tcar-asp:prefixes``,
never in the world.
"""

from __future__ import annotations

import json
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path
from typing import Iterable

import rdflib
from rdflib import BNode, Literal, URIRef
from rdflib.graph import DATASET_DEFAULT_GRAPH_ID

from ..errors import InputError
from .laws import Change
from .view import Triple
from .world import World

PREFIX_GRAPH = "urn:tcar-asp:prefixes"
_SH = "http://www.w3.org/ns/shacl#"
_PREFIX_QUERY = (f"SELECT ?p ?ns WHERE {{ GRAPH <{PREFIX_GRAPH}> {{ ?d <{_SH}prefix> ?p ; <{_SH}namespace> ?ns }} }}")
TIMEOUT = 30.0
_EXTRA = "the '{0}' store needs the stores extra: pip install 'tcar-asp[stores]'"


def _nt(triples: Iterable[Triple]) -> str:
    return "\n".join(f"{s.n3()} {p.n3()} {o.n3()} ." for s, p, o in triples)


def data_update(change: Change) -> str:
    """One SPARQL Update making ``change``; blank nodes cannot be named, so removing them is refused."""
    if any(isinstance(t, BNode) for triple in change.removed for t in triple):
        raise InputError("a store cannot remove facts about blank nodes; give the individual an IRI")
    parts = []
    if change.removed:
        parts.append("DELETE DATA {\n" + _nt(change.removed) + "\n}")
    if change.added:
        parts.append("INSERT DATA {\n" + _nt(change.added) + "\n}")
    return " ;\n".join(parts)


def _prefix_triples(prefixes: dict[str, str]) -> str:
    rows = []
    for prefix, ns in sorted(prefixes.items()):
        node = URIRef(f"urn:tcar-asp:prefix:{urllib.parse.quote(prefix, safe='')}")
        rows.append(f"{node.n3()} <{_SH}prefix> {Literal(prefix).n3()} ; <{_SH}namespace> {URIRef(ns).n3()} .")
    return "\n".join(rows)


def replace_update(graph: rdflib.Graph, prefixes: dict[str, str]) -> str:
    """One SPARQL Update replacing a store's world (and its prefixes) by ``graph``."""
    return (f"CLEAR SILENT DEFAULT ;\nCLEAR SILENT GRAPH <{PREFIX_GRAPH}> ;\n"
            f"INSERT DATA {{\n{_nt(graph)}\n}} ;\n"
            f"INSERT DATA {{ GRAPH <{PREFIX_GRAPH}> {{\n{_prefix_triples(prefixes)}\n}} }}")


class OxigraphBackend:
    """A world in the default graph of an on-disk Oxigraph store (one process at a time may open it)."""

    def __init__(self, directory: Path):
        try:
            from oxrdflib import OxigraphStore
            import pyoxigraph as ox
        except ImportError:
            raise InputError(_EXTRA.format("oxigraph")) from None
        self.ox = ox
        self.spec = f"oxigraph:{directory}"
        store = OxigraphStore()
        self.graph = rdflib.Graph(store=store, identifier=DATASET_DEFAULT_GRAPH_ID)
        try:
            self.graph.open(str(directory))
        except OSError as err:
            raise InputError(f"{directory}: cannot open the Oxigraph store: {str(err).splitlines()[0]}") from None
        self.inner = store._inner

    def prefixes(self) -> dict[str, str]:
        return {row[0].value: row[1].value for row in self.inner.query(_PREFIX_QUERY)}

    def ntriples(self) -> bytes:
        return self.inner.dump(format=self.ox.RdfFormat.N_TRIPLES, from_graph=self.ox.DefaultGraph())

    def run_update(self, text: str) -> None:
        self.inner.update(text)

    def commit(self, change: Change) -> None:
        if change:
            self.run_update(data_update(change))

    def flush(self) -> None:
        self.inner.flush()

    def close(self) -> None:
        """Release the store's lock so another process may open it."""
        if self.inner is not None:
            self.inner.flush()
            self.graph.close()
            self.inner = None


def _endpoints(url: str) -> tuple[str, str]:
    if not url.startswith(("http://", "https://")):
        raise InputError(f"sparql:{url}: the endpoint must be an http:// or https:// URL")
    update = url[: -len("/query")] + "/update" if url.rstrip("/").endswith("/query") else url
    return url, update


class SparqlBackend:
    """A world in the default graph of a SPARQL 1.1 endpoint (query and update services)."""

    def __init__(self, url: str):
        from rdflib.plugins.stores.sparqlstore import SPARQLUpdateStore
        self.spec = f"sparql:{url}"
        self.query_url, self.update_url = _endpoints(url)
        # not context-aware: queries and updates address the endpoint's default graph as such
        store = SPARQLUpdateStore(query_endpoint=self.query_url, update_endpoint=self.update_url,
                                  context_aware=False)
        self.graph = rdflib.Graph(store=store)

    def _post(self, url: str, body: str, content_type: str, accept: str | None = None) -> bytes:
        headers = {"Content-Type": content_type + "; charset=utf-8"}
        if accept:
            headers["Accept"] = accept
        request = urllib.request.Request(url, data=body.encode("utf-8"), headers=headers, method="POST")
        try:
            with urllib.request.urlopen(request, timeout=TIMEOUT) as response:
                return response.read()
        except urllib.error.HTTPError as err:
            detail = err.read().decode("utf-8", "replace").strip().splitlines()
            raise InputError(f"{url}: the endpoint refused: HTTP {err.code} {detail[0] if detail else ''}".strip()) from None
        except (urllib.error.URLError, OSError) as err:
            reason = getattr(err, "reason", err)
            raise InputError(f"{url}: cannot reach the SPARQL endpoint: {reason}") from None

    def select(self, query: str) -> list[dict]:
        data = self._post(self.query_url, query, "application/sparql-query", "application/sparql-results+json")
        return json.loads(data)["results"]["bindings"]

    def prefixes(self) -> dict[str, str]:
        return {row["p"]["value"]: row["ns"]["value"] for row in self.select(_PREFIX_QUERY)}

    def ntriples(self) -> bytes:
        return self._post(self.query_url, "CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }",
                          "application/sparql-query", "application/n-triples")

    def run_update(self, text: str) -> None:
        self._post(self.update_url, text, "application/sparql-update")

    def commit(self, change: Change) -> None:
        if change:
            self.run_update(data_update(change))

    def flush(self) -> None:
        """Each change is already one committed request."""

    def close(self) -> None:
        self.graph.close()


def backend_for(spec: str):
    """The backend a ``--store`` value names."""
    kind, sep, where = spec.partition(":")
    if not sep or not where:
        raise InputError(f"--store {spec!r}: want oxigraph:DIR or sparql:URL")
    if kind == "oxigraph":
        return OxigraphBackend(Path(where))
    if kind == "sparql":
        return SparqlBackend(where)
    raise InputError(f"--store {spec!r}: unknown store {kind!r}; want oxigraph:DIR or sparql:URL")


def open_store(spec: str) -> World:
    """The world kept in the store ``spec``."""
    return _world_of(backend_for(spec))


def _world_of(backend) -> World:
    prefixes = backend.prefixes()
    for prefix, ns in prefixes.items():
        backend.graph.bind(prefix, ns, override=True)
    return World(backend.graph, None, prefixes, backend=backend)


def import_world(world: World, spec: str) -> World:
    """Replace the world kept in the store ``spec`` by ``world`` (one update) and open it."""
    backend = backend_for(spec)
    graph = world.graph if world.backend is None else world.local_graph()
    backend.run_update(replace_update(graph, world.prefixes))
    backend.flush()
    return _world_of(backend)
