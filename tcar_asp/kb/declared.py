"""Reading the declared query files under ``kb/`` (fluent mappings, laws): their ``#@`` headers.

A header line is ``#@ key: value``; a value may go on over the following
lines that start with ``#@`` and three or more spaces, so a long template
stays readable::

    #@ add:
    #@    CONSTRUCT { ?o tcar:at ?holder }
    #@    WHERE { FILTER NOT EXISTS { ?holder a/rdfs:subClassOf* tcar:Person } }
"""

from __future__ import annotations

import re
from pathlib import Path

from rdflib import URIRef

from ..errors import ConfigError
from .view import default_prefixes

_KEY = re.compile(r"^#@\s?([A-Za-z_][\w-]*)\s*:\s*(.*?)\s*$")
_MORE = re.compile(r"^#@\s{3,}(.*?)\s*$")


def read_headers(text: str, path: Path) -> dict[str, list[str]]:
    """Header values by key, in file order (a key may repeat)."""
    meta: dict[str, list[str]] = {}
    last: tuple[str, int] | None = None
    for raw in text.splitlines():
        line = raw.strip()
        more = _MORE.match(raw.lstrip())
        if more and last:
            key, i = last
            meta[key][i] = (meta[key][i] + " " + more.group(1)).strip()
            continue
        match = _KEY.match(line)
        if match:
            values = meta.setdefault(match.group(1), [])
            values.append(match.group(2))
            last = (match.group(1), len(values) - 1)
        elif line.startswith("#@"):
            raise ConfigError(f"{path}: cannot read header line {line!r} (want '#@ key: value')")
        else:
            last = None
    return meta


def variables(value: str) -> frozenset[str]:
    """``?a ?b`` as {"a", "b"}."""
    return frozenset(v.lstrip("?$") for v in value.split())


def expand(curie: str, path: Path) -> URIRef:
    """``tcar:at`` (a default prefix) or ``<iri>`` as an IRI."""
    curie = curie.strip()
    if curie.startswith("<") and curie.endswith(">"):
        return URIRef(curie[1:-1])
    prefix, sep, local = curie.partition(":")
    namespaces = default_prefixes()
    if not sep or prefix not in namespaces:
        raise ConfigError(f"{path}: {curie!r} is not <iri> or a prefixed name with one of {sorted(namespaces)}")
    return URIRef(namespaces[prefix] + local)


def local_name(iri: str) -> str:
    """The part of an IRI after its last '#' or '/': how people read it in messages."""
    return re.split(r"[#/]", str(iri).rstrip("/#"))[-1]
