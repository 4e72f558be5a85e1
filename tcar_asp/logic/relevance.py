"""Which individuals of the world an instruction can concern: only their facts enter its Control.

Why: a world of a thousand objects the instruction does not mention still gave
the Control every fact about each of them (rules copy all of ``init/1``, range
over every label, class and fluent), and grounding, loading and matching them
grew with the world.  The individuals that can matter are few, and found from
the facts' shapes, never from what they mean:

- seeds: individuals the instruction names (an IRI among its facts' strings, as
  a settled referent), or whose own facts hold one of its strings (its words,
  n-grams, heads: a label or name said);
- everyone a rule ranges over on its own (a body literal over world facts with a
  constant, sharing no variable with literals an instruction or a rule decides:
  ``isa(U, speaker)`` for the speaker slot, ``init(holds(O))`` for what is put
  down): every speaker, every room, what the robot holds and where it is;
- closed over the facts that locate them: from an individual at a *key*
  position of a predicate (one fact per value there in this world: an object
  has one holder, a place one room), to the other individuals of that fact, so
  an object brings its container, the container its room.  (In a small world a
  table holding one object is a key of that fact too, and brings the object:
  more facts than needed, never fewer.)

What this assumes (and the tests check, it is not derived): a rule that copies
world facts wholesale into a predicate of its own (``atom(A) :- init(A)``,
``init_state(A) :- init(A)``) and the rules mapping those copies on
(``key/2``, ``mentions/2``) only feed rules that join them with what the
instruction decided, so the copies of an unconcerned individual's facts derive
nothing shown.  A new rule ranging over such a copy on its own (no variable the
instruction binds) would see only the relevant individuals: such a rule needs
its world literal written over the world's own predicate, where it is found.

A fact enters the Control when every individual in it is relevant.  Facts of
the others (an unmentioned object on a table, its label, its class) do not:
every outcome stays the same (tests/logic/test_relevance.py checks it against
the whole world on a sample of the bundled corpus and on crowded worlds where
an unmentioned object matters).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Sequence

import clingo
from clingo import ast

from . import prune

Signature = tuple[str, int]
Row = tuple[Signature, int]  # a fact: its predicate and its number among that predicate's facts


def _leaves(term: object, path: tuple = ()) -> Iterable[tuple[tuple, object]]:
    """(shape, value) of each argument leaf of a parsed term (prune's text reading); shape names the position."""
    if isinstance(term, tuple):
        name, args = term
        for i, arg in enumerate(args):
            yield from _leaves(arg, (*path, name, len(args), i))
    else:
        yield path, term


@dataclass
class WorldIndex:
    """The world's facts by the individuals in them, built once per world."""

    #: per predicate, per fact number, the individuals in it
    members: dict[Signature, list[tuple[str, ...]]] = field(default_factory=dict)
    #: individual -> the facts it is in where it is in fewest facts of their individuals
    facts_of: dict[str, list[Row]] = field(default_factory=dict)
    #: individual -> the individuals its locating facts (it at a key position) bring along
    follow: dict[str, set[str]] = field(default_factory=dict)
    #: a string some world fact holds -> the individuals of those facts (what a word names)
    named: dict[str, set[str]] = field(default_factory=dict)
    #: per predicate, the numbers of its facts without individuals (always kept)
    plain: dict[Signature, list[int]] = field(default_factory=dict)
    #: the facts as prune reads them (per predicate, per fact, the keys of its arguments)
    rows: dict[Signature, list[tuple]] = field(default_factory=dict)
    individuals: frozenset[str] = frozenset()

    @classmethod
    def of(cls, terms: list[tuple[str, list]], individuals: frozenset[str],
           given: Iterable[clingo.Symbol], known: prune.Known) -> "WorldIndex":
        """``terms``: the facts the Control may be given (world and static rules) as :func:`prune.terms`
        reads them; ``given``: the world's static facts, whose words name individuals (``known``: the
        same facts as :meth:`prune.Known.of_terms` reads them)."""
        index = cls(individuals=individuals, rows=known.rows)
        counts: dict[Signature, int] = {}
        shapes: dict[tuple, dict[object, int]] = {}  # (predicate, leaf shape) -> value -> facts with it there
        leaves_of: list[tuple[Row, list[tuple[tuple, str]]]] = []
        for name, args in terms:
            sig = (name, len(args))
            if not args:
                continue
            n = counts.get(sig, 0)
            counts[sig] = n + 1
            found = [(shape, v) for arg_i, arg in enumerate(args) for shape, v in _leaves(arg, (arg_i,))
                     if isinstance(v, str) and v in individuals]
            index.members.setdefault(sig, []).append(tuple(dict.fromkeys(v for _s, v in found)))
            if not found:
                index.plain.setdefault(sig, []).append(n)
                continue
            leaves_of.append(((sig, n), found))
            for shape, v in found:
                seen = shapes.setdefault((sig, shape), {})
                seen[v] = seen.get(v, 0) + 1
        index._file(leaves_of)
        for (sig, _n), found in leaves_of:
            people = {v for _s, v in found}
            if len(people) < 2:
                continue
            for shape, v in found:
                if shapes[(sig, shape)][v] == 1:  # a key: this fact is the one locating v
                    index.follow.setdefault(v, set()).update(people - {v})
        index.named = _named(prune.terms(list(given)), individuals)
        return index

    def _file(self, leaves_of: list[tuple[Row, list[tuple[tuple, str]]]]) -> None:
        """Each fact under the one of its individuals in fewest facts: a fact is kept only when all
        of them are relevant, so looking under that one finds it, and a room does not make
        every fact locating something in it looked at."""
        degree: dict[str, int] = {}
        for _row, found in leaves_of:
            for v in {v for _s, v in found}:
                degree[v] = degree.get(v, 0) + 1
        for row, found in leaves_of:
            rarest = min({v for _s, v in found}, key=lambda v: (degree[v], v))
            self.facts_of.setdefault(rarest, []).append(row)

    def seeds(self, words: Iterable[str]) -> set[str]:
        """The individuals some strings are (IRIs) or name (the words of their facts)."""
        out: set[str] = set()
        for w in words:
            if w in self.individuals:
                out.add(w)
            out |= self.named.get(w, set())
        return out

    def own_words(self) -> set[str]:
        """The strings of the facts without individuals (the rule files' own: a rule may look a label up by one)."""
        return {v for sig, ns in self.plain.items() for n in ns for v in self.rows[sig][n] if isinstance(v, str)}

    def closure(self, seeds: Iterable[str]) -> set[str]:
        """The seeds and what their locating facts bring along, transitively."""
        out: set[str] = set()
        todo = [s for s in seeds if s in self.individuals]
        while todo:
            v = todo.pop()
            if v in out:
                continue
            out.add(v)
            todo.extend(self.follow.get(v, ()))
        return out

    def around(self, individual: str) -> set[str]:
        """The individuals sharing a fact with one (what a table holds, the room it is in), for the rules'
        ``expand/1``: a place asked about brings what is there, which no locating fact does."""
        return {m for rows in self.members.values() for ms in rows if individual in ms for m in ms}

    def holding(self, constant: str) -> set[str]:
        """The individuals of the facts that hold ``constant`` (a name with no arguments), for the rules'
        ``expand/1`` of a class: "switch off all the devices" concerns every individual of it, which
        no word of the instruction names."""
        key, out = (constant, 0), set()
        for sig, rows in self.rows.items():
            members = self.members.get(sig, [])
            out.update(m for n, row in enumerate(rows) if key in row and n < len(members) for m in members[n])
        return out

    def facts(self, relevant: set[str]) -> dict[Signature, list[int]]:
        """Per predicate, the numbers of the facts whose individuals are all relevant (and those with none)."""
        rows: dict[Signature, set[int]] = {sig: set(ns) for sig, ns in self.plain.items()}
        members = self.members
        for v in relevant:
            for sig, n in self.facts_of.get(v, ()):
                if all(m in relevant for m in members[sig][n]):
                    rows.setdefault(sig, set()).add(n)
        return {sig: sorted(ns) for sig, ns in rows.items()}


def _named(terms: list, individuals: frozenset[str]) -> dict[str, set[str]]:
    """Words (strings that are not individuals) -> the individual of each fact holding them with one."""
    out: dict[str, set[str]] = {}
    for _name, args in terms:
        values = [v for arg_i, arg in enumerate(args) for _s, v in _leaves(arg, (arg_i,)) if isinstance(v, str)]
        people = [v for v in values if v in individuals]
        if len(people) != 1:
            continue
        for v in values:
            if v not in individuals:
                out.setdefault(v, set()).add(people[0])
    return out


class _Variables(ast.Transformer):
    """The variables of a syntax tree (inside compound terms too)."""

    def __init__(self) -> None:
        self.names: set[str] = set()

    def visit_Variable(self, var: ast.AST) -> ast.AST:
        if var.name != "_":
            self.names.add(var.name)
        return var


def _pattern(term: ast.AST) -> object:
    """An argument as prune keys: a constant's key, a compound's (name, arity), None for anything."""
    if term.ast_type == ast.ASTType.SymbolicTerm:
        return prune.key(term.symbol)
    if term.ast_type == ast.ASTType.Function and not term.external:
        return (term.name, len(term.arguments))
    return None


#: an enumerating literal: its predicate and per argument the key it must have (None: any)
Enumeration = tuple[str, int, tuple]


def enumerations(statements: Sequence[ast.AST], anchored: Iterable[str]) -> list[Enumeration]:
    """The body literals that range over every world fact matching their constants.

    A positive literal over a predicate no rule defines, with some argument that is not
    a variable, joined by no variable to a literal over a predicate a rule defines or
    an instruction gives (``anchored``): ``isa(U, speaker)`` in a rule about the speaker
    slot; or such a literal inside an aggregate, a condition or a negation sharing no
    variable with the rule's positive body.  Each individual it matches may be used
    whatever was said.  (A literal of variables only, ``atom(A) :- init(A)``, copies
    facts for other rules to join: those rules' literals are what is read.)
    """
    literals: list[tuple[list[ast.AST], list[ast.AST]]] = []
    defined = set(anchored)
    for st in statements:
        if st.ast_type == ast.ASTType.External:
            defined.update(_predicates([st.atom]))
        if st.ast_type != ast.ASTType.Rule:
            continue
        defined.update(_predicates([st.head]))
        body = [lit.atom.symbol for lit in st.body
                if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign
                and lit.atom.ast_type == ast.ASTType.SymbolicAtom
                and lit.atom.symbol.ast_type == ast.ASTType.Function]
        inner = _Atoms()
        inner(st)
        literals.append((body, [t for t in inner.terms if not any(t is b for b in body)]))

    def world_only(term: ast.AST) -> bool:
        return term.name not in defined and (term.name, len(term.arguments)) not in defined

    out: list[ast.AST] = []
    for body, inner in literals:
        for group in _joined([_names_of(term) for term in body]):
            atoms = [body[i] for i in group]
            if all(world_only(t) for t in atoms):
                out.extend(atoms)
        # in an aggregate, a condition or under negation: ranging over the facts unless a body variable binds it
        bound = set().union(*(_names_of(t) for t in body)) if body else set()
        out.extend(t for t in inner if world_only(t) and not (_names_of(t) & bound))
    found = {(t.name, len(t.arguments), tuple(_pattern(a) for a in t.arguments)) for t in out}
    return sorted((e for e in found if any(p is not None for p in e[2])), key=repr)


class _Atoms(ast.Transformer):
    """The function terms of every symbolic atom in a syntax tree."""

    def __init__(self) -> None:
        self.terms: list[ast.AST] = []

    def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:
        if atom.symbol.ast_type == ast.ASTType.Function:
            self.terms.append(atom.symbol)
        return atom


def _predicates(nodes: Iterable[ast.AST]) -> set[Signature]:
    return set(prune.atom_counts(nodes)[0])


def _names_of(term: ast.AST) -> set[str]:
    found = _Variables()
    found(term)
    return found.names


def _joined(variables: list[set[str]]) -> list[list[int]]:
    """Literals (by their variables) grouped by shared variables: connected components."""
    parent = list(range(len(variables)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[str, int] = {}
    for i, names in enumerate(variables):
        for name in names:
            if name in owner:
                parent[find(i)] = find(owner[name])
            else:
                owner[name] = i
    groups: dict[int, list[int]] = {}
    for i in range(len(variables)):
        groups.setdefault(find(i), []).append(i)
    return list(groups.values())


def enumerated(index: WorldIndex, found: Iterable[Enumeration]) -> set[str]:
    """The individuals of the world's facts the enumerating literals match."""
    out: set[str] = set()
    for name, arity, pattern in found:
        rows = index.rows.get((name, arity))
        members = index.members.get((name, arity))
        if not rows or not members:
            continue
        wanted = [(i, v) for i, v in enumerate(pattern) if v is not None]
        for n, row in enumerate(rows):
            if all(row[i] == v for i, v in wanted):
                out.update(members[n])
    return out


def strings(known: prune.Known) -> set[str]:
    """Every string among some facts (as prune reads them: compound terms' insides are not looked at)."""
    return {v for rows in known.rows.values() for row in rows for v in row if isinstance(v, str)}
