"""A world model: an rdflib graph in the tcar vocabulary, read from and written to a Turtle file.

Parse errors become one line naming the file and the line, so a robot
operator can fix a hand-edited world without reading a traceback.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import rdflib
from rdflib.namespace import RDF, RDFS, SKOS, Namespace

from .. import config
from ..errors import InputError

TCAR = Namespace("https://w3id.org/tcar-asp/vocab#")

#: Prefixes every query may use without declaring them.
DEFAULT_PREFIXES = {"tcar": TCAR, "rdf": RDF, "rdfs": RDFS, "skos": SKOS,
                    "xsd": Namespace("http://www.w3.org/2001/XMLSchema#")}

_LINE = re.compile(r"at line (\d+)")


def _syntax_message(path: Path, err: Exception) -> str:
    text = str(err)
    line = _LINE.search(text)
    detail = next((ln.strip() for ln in text.splitlines() if ln.strip().lower().startswith("bad syntax")), "")
    detail = re.sub(r"\s*at \^ in:.*", "", detail) or text.splitlines()[0] if text else type(err).__name__
    where = f"{path}:{line.group(1)}" if line else str(path)
    return f"{where}: malformed world: {detail}"


def parse_graph(path: Path, fmt: str | None = None) -> rdflib.Graph:
    """Read a world file, raising :class:`InputError` with file and line on any problem."""
    graph = rdflib.Graph()
    for prefix, ns in DEFAULT_PREFIXES.items():
        graph.bind(prefix, ns, override=False)
    try:
        graph.parse(str(path), format=fmt or rdflib.util.guess_format(str(path)) or "turtle")
    except FileNotFoundError:
        raise InputError(f"{path}: no such world file") from None
    except (IsADirectoryError, PermissionError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: cannot read world file: {err}") from None
    except Exception as err:  # rdflib raises BadSyntax, ParserError, ValueError, ...
        raise InputError(_syntax_message(path, err)) from None
    return graph


@dataclass
class World:
    """A world graph and where it came from (``path`` is None for a world built in memory)."""

    graph: rdflib.Graph
    path: Path | None = None
    prefixes: dict[str, str] = field(default_factory=dict)

    def query(self, sparql: str) -> rdflib.query.Result:
        """Run a read-only SPARQL query with the default prefixes known."""
        return self.graph.query(sparql, initNs=DEFAULT_PREFIXES)


def load_world(path: Path | str | None = None) -> World:
    """The world in ``path``, or the bundled default world."""
    path = Path(path) if path else config.default_world()
    graph = parse_graph(path)
    return World(graph, path, {p: str(ns) for p, ns in graph.namespaces()})
