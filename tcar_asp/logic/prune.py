"""Which rules can fire for one instruction: the rest are left out of its Control.

Why: clingo prepares every rule of a part at each ``ground`` call, tens of
microseconds a rule even when no fact matches it, and that fixed cost is most of
a solve on a small world.  Most rules concern a frame, a pronoun, a hint or a
problem the instruction does not have, so most have no ground instance.

How: an over-approximation of the atoms the grounder can make, per predicate
and argument position the set of values there (constants, and ``name/arity`` of
compound terms), or any value.  Starting from the actual facts, each rule is
evaluated once its body's predicates are final (predicate SCCs in dependency
order; recursive SCCs to a fixpoint): a positive body literal whose constant or
whose variable's values meet nothing there means no ground instance.  Negation,
aggregates, conditions and comparisons never rule a rule out, so a rule left out
would have grounded to nothing: the ground program, and every answer, is the
same.  Nothing here knows what the rules mean.
"""

from __future__ import annotations

import heapq
import itertools
import re
from collections import Counter
from dataclasses import dataclass, field
from typing import Iterable, Optional, Sequence

import clingo
from clingo import ast

Signature = tuple[str, int]
#: a constant symbol, or (name, arity) of a compound term
Key = object
#: per argument position the possible keys, None for any value
Values = list[Optional[set]]

_CONST, _VAR, _ANY = 0, 1, 2
_ANY_ARG = (_ANY, None)
#: the anonymous variable: any value too, but in a negated literal one not bound elsewhere ("not p(_)": no p at
#: all), where a computed term ("not task(K+1)") or a part's parameter depends on the values bound
_ANON_ARG = (_ANY, "_")


def key(sym: clingo.Symbol) -> Key:
    """The abstraction of a value as plain Python: a string, a number, or a function's name and arity.

    Plain values because clingo's symbols compare and hash through a foreign call each.
    """
    kind = sym.type
    if kind == clingo.SymbolType.String:
        return sym.string
    if kind == clingo.SymbolType.Number:
        return sym.number
    if kind == clingo.SymbolType.Function:
        return ("-" if sym.negative else "") + sym.name, len(sym.arguments)
    return str(sym), 0  # #inf, #sup


_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|-?\d+|#inf|#sup|-?[_\']*[a-z][A-Za-z0-9_\']*|[(),]')
_ESCAPE = re.compile(r"\\(.)")


def _unescape(text: str) -> str:
    return _ESCAPE.sub(lambda m: "\n" if m.group(1) == "n" else m.group(1), text[1:-1])


def _parse(tokens: list[str], i: int) -> tuple[object, int]:
    """One term from the tokens at ``i``: a str, an int or (name, [arguments]); and the next index."""
    tok = tokens[i]
    if tok[0] == '"':
        return _unescape(tok), i + 1
    if tok[0].isdigit() or (tok[0] == "-" and tok[1:2].isdigit()):
        return int(tok), i + 1
    name = "" if tok == "(" else tok
    if tok != "(":
        if i + 1 >= len(tokens) or tokens[i + 1] != "(":
            return (name, []), i + 1
        i += 1
    args, i = [], i + 1
    while tokens[i] != ")":
        arg, i = _parse(tokens, i)
        args.append(arg)
        if tokens[i] == ",":
            i += 1
    return (name, args), i + 1


def _exact(value: Key) -> bool:
    """Whether a key is the value itself (not the name and arity of a compound term)."""
    return not isinstance(value, tuple) or value[1] == 0


def _key_of(term: object) -> Key:
    return term if not isinstance(term, tuple) else (term[0], len(term[1]))


@dataclass
class _Atom:
    sig: Signature
    args: tuple  # (kind, value) per position
    #: (position, kind, value) of the arguments that are not ``_``: what matching looks at, read once
    fixed: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.fixed = tuple((i, kind, value) for i, (kind, value) in enumerate(self.args) if kind != _ANY)


@dataclass
class _Head:
    atom: _Atom
    condition: list[_Atom]  # of a choice's or disjunction's element: binds its local variables


@dataclass
class _Rule:
    index: int  # statement index in the program
    body: list[_Atom]
    heads: list[_Head]
    #: negative body literals without variables (but ``_``): a fact among them means no instance
    absent: list[_Atom] = field(default_factory=list)
    #: ``V = #min/#max { X : condition }``: V is one of X's values (or #inf, #sup); one entry per element
    assigns: list[tuple[str, list[tuple[str, list[_Atom]]]]] = field(default_factory=list)
    #: atoms the rule looks up without binding by them (negated, in aggregates and conditions)
    lookups: list[_Atom] = field(default_factory=list)
    #: predicates the rule mentions in yet other ways (all their facts may matter)
    loose: list[Signature] = field(default_factory=list)
    #: negative body literals with variables (constants, ``_`` and variables only): when each
    #: instance the bound values allow is a fact, the body is false in every instance
    negated: list[_Atom] = field(default_factory=list)
    #: body comparisons between variables and constants, (operator, left, right)
    tests: list[tuple[int, tuple, tuple]] = field(default_factory=list)
    #: the predicates of the positive body: a rule with one that has no values cannot fire
    needs: frozenset = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.needs = frozenset(a.sig for a in self.body)


class _Atoms(ast.Transformer):
    """Counts the predicate signatures of the symbolic atoms in a syntax tree."""

    def __init__(self) -> None:
        self.found: Counter[Signature] = Counter()
        self.opaque = False  # an atom whose predicate cannot be read (classical negation, pools)

    def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:
        term = atom.symbol
        if term.ast_type == ast.ASTType.Function:
            self.found[(term.name, len(term.arguments))] += 1
        elif term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
            self.found[(term.symbol.name, len(term.symbol.arguments))] += 1
        else:
            self.opaque = True
        return atom


def atom_counts(nodes: Iterable[ast.AST]) -> tuple[Counter[Signature], bool]:
    """How often each predicate occurs in syntax trees, and whether some atom's cannot be read."""
    collect = _Atoms()
    for node in nodes:
        collect(node)
    return collect.found, collect.opaque


class Unsupported(Exception):
    """A statement the analysis cannot bound (theory atoms, #const, scripts): prune nothing."""


_OP = ast.ComparisonOperator
#: the operator of a negated comparison (``not X < Y`` is ``X >= Y``)
_NEGATED = {int(_OP.Equal): int(_OP.NotEqual), int(_OP.NotEqual): int(_OP.Equal),
            int(_OP.LessThan): int(_OP.GreaterEqual), int(_OP.GreaterEqual): int(_OP.LessThan),
            int(_OP.GreaterThan): int(_OP.LessEqual), int(_OP.LessEqual): int(_OP.GreaterThan)}
_COMPARE = {int(_OP.Equal): lambda a, b: a == b, int(_OP.NotEqual): lambda a, b: a != b,
            int(_OP.LessThan): lambda a, b: a < b, int(_OP.LessEqual): lambda a, b: a <= b,
            int(_OP.GreaterThan): lambda a, b: a > b, int(_OP.GreaterEqual): lambda a, b: a >= b}


class _Compiler:
    """Syntax trees to _Rule, per part; parameters of a part are values unknown until grounding."""

    def __init__(self) -> None:
        self.params: set[str] = set()

    def arg(self, term: ast.AST) -> tuple:
        kind = term.ast_type
        if kind == ast.ASTType.Variable:
            return _ANON_ARG if term.name == "_" else (_VAR, term.name)
        if kind == ast.ASTType.SymbolicTerm:
            sym = term.symbol
            if sym.type == clingo.SymbolType.Function and not sym.arguments and sym.name in self.params:
                return _ANY_ARG
            return _CONST, key(sym)
        if kind == ast.ASTType.Function and not term.external:
            if not term.arguments and term.name in self.params:
                return _ANY_ARG
            return _CONST, (term.name, len(term.arguments))
        return _ANY_ARG

    def atom(self, atom: ast.AST) -> _Atom | None:
        """A symbolic atom's predicate and arguments (None: not a plain predicate atom)."""
        if atom.ast_type != ast.ASTType.SymbolicAtom:
            return None
        term = atom.symbol
        if term.ast_type == ast.ASTType.Function and not term.external:
            return _Atom((term.name, len(term.arguments)), tuple(self.arg(a) for a in term.arguments))
        if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
            sym = term.symbol
            return _Atom((sym.name, len(sym.arguments)), tuple((_CONST, key(a)) for a in sym.arguments))
        raise Unsupported("an atom whose predicate cannot be read")

    def body(self, literals: Sequence[ast.AST]) -> list[_Atom]:
        out = []
        for lit in literals:
            if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign:
                found = self.atom(lit.atom)
                if found is not None:
                    out.append(found)
        return out

    def absent(self, literals: Sequence[ast.AST]) -> list[_Atom]:
        out = []
        for lit in literals:
            if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.Negation:
                found = self.atom(lit.atom)
                if found is not None and all(x == _ANON_ARG or (x[0] == _CONST and _exact(x[1]))
                                             for x in found.args):
                    out.append(found)
        return out

    def negated(self, literals: Sequence[ast.AST]) -> list[_Atom]:
        out = []
        for lit in literals:
            if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.Negation:
                found = self.atom(lit.atom)
                if (found is not None and any(k == _VAR for k, _v in found.args)
                        and all(x == _ANON_ARG or x[0] == _VAR or (x[0] == _CONST and _exact(x[1]))
                                for x in found.args)):
                    out.append(found)
        return out

    def tests(self, literals: Sequence[ast.AST]) -> list[tuple[int, tuple, tuple]]:
        out = []
        for lit in literals:
            if lit.ast_type != ast.ASTType.Literal or lit.atom.ast_type != ast.ASTType.Comparison:
                continue
            cmp = lit.atom
            if len(cmp.guards) != 1 or not all(
                    t.ast_type in (ast.ASTType.Variable, ast.ASTType.SymbolicTerm) for t in (cmp.term, cmp.guards[0].term)):
                continue
            op = int(cmp.guards[0].comparison)
            if lit.sign == ast.Sign.Negation:
                op = _NEGATED[op]
            elif lit.sign != ast.Sign.NoSign:
                continue
            out.append((op, self.arg(cmp.term), self.arg(cmp.guards[0].term)))
        return out

    def assigns(self, literals: Sequence[ast.AST]) -> list[tuple[str, list[tuple[str, list[_Atom]]]]]:
        out = []
        for lit in literals:
            agg = lit.atom if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign else None
            if (agg is None or agg.ast_type != ast.ASTType.BodyAggregate or agg.right_guard is not None
                    or agg.function not in (ast.AggregateFunction.Min, ast.AggregateFunction.Max)
                    or agg.left_guard is None or agg.left_guard.comparison != ast.ComparisonOperator.Equal
                    or agg.left_guard.term.ast_type != ast.ASTType.Variable):
                continue
            elements = [(e.terms[0].name, self.body(e.condition)) for e in agg.elements
                        if e.terms and e.terms[0].ast_type == ast.ASTType.Variable]
            if len(elements) == len(agg.elements):
                out.append((agg.left_guard.term.name, elements))
        return out

    def lookups(self, rule: ast.AST) -> list[_Atom]:
        """The atoms of negated literals, aggregates' and conditional literals' elements, heads' conditions."""
        out: list[_Atom] = []

        def literal(lit: ast.AST, positive_binds: bool) -> None:
            if lit.ast_type == ast.ASTType.ConditionalLiteral:
                literal(lit.literal, False)
                for cond in lit.condition:
                    literal(cond, False)
                return
            if lit.ast_type != ast.ASTType.Literal:
                return
            atom = lit.atom
            if atom.ast_type == ast.ASTType.SymbolicAtom:
                if lit.sign != ast.Sign.NoSign or not positive_binds:
                    found = self.atom(atom)
                    if found is not None:
                        out.append(found)
            elif atom.ast_type in (ast.ASTType.BodyAggregate, ast.ASTType.Aggregate):
                for elem in atom.elements:
                    if elem.ast_type == ast.ASTType.ConditionalLiteral:
                        literal(elem, False)
                    else:
                        for cond in elem.condition:
                            literal(cond, False)

        for lit in rule.body:
            literal(lit, True)
        head = rule.head
        if head.ast_type in (ast.ASTType.Disjunction, ast.ASTType.Aggregate, ast.ASTType.HeadAggregate):
            for elem in head.elements:
                cond = elem.condition if head.ast_type == ast.ASTType.HeadAggregate else elem
                for c in cond.condition:
                    literal(c, False)
        return out

    def heads(self, head: ast.AST) -> list[_Head]:
        kind = head.ast_type
        if kind == ast.ASTType.Literal:
            found = self.atom(head.atom) if head.sign == ast.Sign.NoSign else None
            return [_Head(found, [])] if found is not None else []
        if kind in (ast.ASTType.Disjunction, ast.ASTType.Aggregate, ast.ASTType.HeadAggregate):
            out = []
            for elem in head.elements:
                cond = elem.condition if kind == ast.ASTType.HeadAggregate else elem
                lit = cond.literal
                found = self.atom(lit.atom) if lit.ast_type == ast.ASTType.Literal and lit.sign == ast.Sign.NoSign else None
                if found is not None:
                    out.append(_Head(found, self.body(cond.condition)))
            return out
        raise Unsupported(f"a head of kind {kind}")


@dataclass
class Analysis:
    """The rules of a program as the pruning reads them, in the order to evaluate them."""

    #: the compiled rules (kept as they are for :func:`encode`)
    rules: list[_Rule]
    #: indices of statements never left out (not rules, or rules of other parts)
    kept: frozenset[int]
    #: groups of rules to evaluate together (one predicate SCC each), dependencies first, with
    #: for a recursive group the rules using each predicate (None: not recursive)
    groups: list = field(default_factory=list)
    #: the predicates some rule (or external) defines; the others are facts only, matched row by row
    derived: frozenset[Signature] = frozenset()

    #: the statements that are rules analysed here (what the others mention, they may need all of)
    rule_indices: frozenset[int] = frozenset()

    def __post_init__(self) -> None:
        self.groups = _ordered(self.rules)
        self.derived = frozenset(h.atom.sig for r in self.rules for h in r.heads)
        self.rule_indices = frozenset(r.index for r in self.rules if r.index >= 0)


def analyse(statements: Sequence[ast.AST], parts: Iterable[str]) -> Analysis | None:
    """The analysis of the rules of ``parts`` (None if some statement defeats it).

    Walks every syntax tree through clingo's API (tenths of a second): remember it with
    :func:`encode`.
    """
    parts = frozenset(parts)
    comp = _Compiler()
    rules: list[_Rule] = []
    kept: set[int] = set()
    part: str | None = "base"
    try:
        for i, stmt in enumerate(statements):
            kind = stmt.ast_type
            if kind == ast.ASTType.Program:
                part = stmt.name
                comp.params = {p.name for p in stmt.parameters}
                kept.add(i)
            elif kind in (ast.ASTType.Definition, ast.ASTType.Script, ast.ASTType.TheoryDefinition):
                return None
            elif kind == ast.ASTType.Rule and part in parts:
                body, heads, lookups = comp.body(stmt.body), comp.heads(stmt.head), comp.lookups(stmt)
                counts, _ = atom_counts([stmt])
                counts.subtract([a.sig for a in body] + [a.sig for a in lookups] + [h.atom.sig for h in heads])
                rules.append(_Rule(i, body, heads, comp.absent(stmt.body), comp.assigns(stmt.body), lookups,
                                   sorted(sig for sig, n in counts.items() if n > 0), comp.negated(stmt.body),
                                   comp.tests(stmt.body)))
            elif kind == ast.ASTType.External and part in parts:
                kept.add(i)  # an external always exists; its atoms come from its condition
                head = comp.atom(stmt.atom)
                rules.append(_Rule(-1, comp.body(stmt.body), [_Head(head, [])] if head else []))
            else:
                kept.add(i)
    except Unsupported:
        return None
    return Analysis(rules, frozenset(kept))


def encode(analysis: Analysis | None) -> object:
    """The analysis as JSON values (None stays None)."""
    if analysis is None:
        return None

    def arg(x: tuple) -> list:
        return [x[0], list(x[1]) if isinstance(x[1], tuple) else x[1]]

    def atom(a: _Atom) -> list:
        return [a.sig[0], a.sig[1], [arg(x) for x in a.args]]
    return {"kept": sorted(analysis.kept),
            "rules": [[r.index, [atom(b) for b in r.body], [[atom(h.atom), [atom(c) for c in h.condition]]
                                                            for h in r.heads], [atom(a) for a in r.absent],
                       [[v, [[x, [atom(c) for c in cond]] for x, cond in elems]] for v, elems in r.assigns],
                       [atom(a) for a in r.lookups], [list(sig) for sig in r.loose], [atom(a) for a in r.negated],
                       [[op, arg(x), arg(y)] for op, x, y in r.tests]]
                      for r in analysis.rules]}


def decode(data: object) -> Analysis | None:
    """:func:`encode`'s inverse (raises KeyError, TypeError or ValueError on a broken file)."""
    if data is None:
        return None

    def arg(x: list) -> tuple:
        return x[0], tuple(x[1]) if isinstance(x[1], list) else x[1]

    def atom(a: list) -> _Atom:
        return _Atom((a[0], a[1]), tuple(arg(x) for x in a[2]))
    rules = [_Rule(i, [atom(b) for b in body], [_Head(atom(h), [atom(c) for c in cond]) for h, cond in heads],
                   [atom(a) for a in absent], [(v, [(x, [atom(c) for c in cond]) for x, cond in elems])
                                               for v, elems in assigns], [atom(a) for a in lookups],
                   [(n, a) for n, a in loose], [atom(a) for a in negated], [(op, arg(x), arg(y)) for op, x, y in tests])
             for i, body, heads, absent, assigns, lookups, loose, negated, tests in data["rules"]]
    return Analysis(rules, frozenset(data["kept"]))


def _ordered(rules: list[_Rule]) -> list:
    """Rules grouped by the SCC of their head predicates, in dependency order (Tarjan)."""
    defined: dict[Signature, list[_Rule]] = {}
    for rule in rules:
        for h in rule.heads:
            defined.setdefault(h.atom.sig, []).append(rule)
    deps = {sig: {b for r in rs for b in _uses(r) if b in defined} for sig, rs in defined.items()}
    order: list[list[Signature]] = []
    index: dict[Signature, int] = {}
    low: dict[Signature, int] = {}
    stack: list[Signature] = []
    on_stack: set[Signature] = set()

    def visit(v: Signature) -> None:  # recursion depth is bounded by the predicates' chain length
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in deps[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            order.append(comp)

    for sig in defined:
        if sig not in index:
            visit(sig)
    groups, placed = [], set()
    for comp in order:  # Tarjan emits an SCC after all it depends on
        comp = _deps_first(comp, deps)
        # a rule with several heads goes with the first of their SCCs: before every user of any
        group = [r for s in comp for r in defined[s] if id(r) not in placed]
        placed.update(id(r) for r in group)
        recursive = len(comp) > 1 or any(s in deps[s] for s in comp)
        groups.append((group, _users(group) if recursive else None))
    headless = [r for r in rules if not r.heads]  # constraints: fire after everything
    if headless:
        groups.append((headless, None))
    return groups


def _deps_first(comp: list[Signature], deps: dict[Signature, set[Signature]]) -> list[Signature]:
    """An SCC's predicates, each after those it depends on but through a cycle (a depth-first postorder)."""
    inside, seen, out = set(comp), set(), []

    def visit(v: Signature) -> None:
        seen.add(v)
        for w in sorted(deps[v] & inside):
            if w not in seen:
                visit(w)
        out.append(v)

    for v in comp:
        if v not in seen:
            visit(v)
    return out


def _uses(rule: _Rule) -> set[Signature]:
    """The predicates whose values a rule's evaluation reads (body, heads' and aggregates' conditions)."""
    return ({a.sig for a in rule.body} | {a.sig for h in rule.heads for a in h.condition}
            | {a.sig for _v, elems in rule.assigns for _x, cond in elems for a in cond})


def _users(group: list[_Rule]) -> dict[Signature, list[_Rule]]:
    """In a recursive group: the rules whose body (or heads' conditions) use each predicate."""
    out: dict[Signature, list[_Rule]] = {}
    for rule in group:
        for sig in _uses(rule):
            out.setdefault(sig, []).append(rule)
    return out


# ---- the abstract facts ----

Row = tuple  # the keys of one fact's arguments


@dataclass
class Known:
    """What is known of a set of facts: the values per position, and the facts themselves as rows."""

    values: dict[Signature, Values] = field(default_factory=dict)
    rows: dict[Signature, list[Row]] = field(default_factory=dict)
    #: (predicate, position) -> key -> rows, built on demand (a world's facts are matched many times)
    index: dict = field(default_factory=dict)
    #: the facts these extend: their index serves the predicates these add no facts to
    parent: "Known | None" = None
    inherited: frozenset[Signature] = frozenset()

    @classmethod
    def of(cls, symbols: Sequence[clingo.Symbol]) -> "Known":
        """Read from the text of all the facts at once: one foreign call instead of several per symbol."""
        return cls.of_terms(terms(symbols))

    @classmethod
    def of_terms(cls, parsed: list[tuple[str, list]]) -> "Known":
        """From facts already read by :func:`terms` (a world's are read once for this and its index)."""
        return cls.of_rows((name, tuple(_key_of(a) for a in args)) for name, args in parsed)

    @classmethod
    def of_rows(cls, rows: Iterable[tuple[str, Row]]) -> "Known":
        """From facts given as (name, the keys of their arguments)."""
        known = cls()
        for name, keys in rows:
            known.rows.setdefault((name, len(keys)), []).append(keys)
        for sig, found in known.rows.items():
            known.values[sig] = [set(col) for col in zip(*found)] if sig[1] else []
        return known

    def subset(self, rows: dict[Signature, list[int]]) -> "Known":
        """Only the facts numbered so (per predicate; those without arguments all kept)."""
        chosen = {sig: [self.rows[sig][n] for n in ns] for sig, ns in rows.items() if ns and sig in self.rows}
        chosen.update((sig, r) for sig, r in self.rows.items() if not sig[1])
        values = {sig: [set(col) for col in zip(*r)] if sig[1] else [] for sig, r in chosen.items()}
        return Known(values, chosen)

    def plus(self, other: "Known") -> "Known":
        """Both sets of facts (``self``'s index kept for the predicates ``other`` has no facts of)."""
        values = {sig: [None if s is None else set(s) for s in slots] for sig, slots in self.values.items()}
        rows = dict(self.rows)
        for sig, more in other.rows.items():
            rows[sig] = rows[sig] + more if sig in rows else more
            slots = values.get(sig)
            if slots is None:
                values[sig] = [set(s) for s in other.values[sig]]
            else:
                for slot, new in zip(slots, other.values[sig]):
                    slot |= new
        return Known(values, rows, parent=self, inherited=frozenset(self.rows.keys() - other.rows.keys()))

    def rows_with(self, sig: Signature, position: int, value: Key) -> list[int]:
        """The numbers of the rows of ``sig`` with ``value`` at ``position``."""
        return self.column(sig, position).get(value, [])

    def column(self, sig: Signature, position: int) -> dict[Key, list[int]]:
        """Per value at ``position``, the numbers of the rows of ``sig`` with it.

        Callers matching many values look the column up once (the lookups are most of the matching).
        """
        if sig in self.inherited:
            return self.parent.column(sig, position)
        found = self.index.get((sig, position))
        if found is None:
            found = self.index[(sig, position)] = {}
            for n, row in enumerate(self.rows[sig]):
                found.setdefault(row[position], []).append(n)
        return found


def terms(symbols: Sequence[clingo.Symbol]) -> list[tuple[str, list]]:
    """The symbols as plain Python terms, (name, [arguments]), read from their text at once as :meth:`Known.of` does."""
    if not symbols:
        return []
    facts, _ = _parse(_TOKEN.findall(str(clingo.Tuple_(list(symbols)))), 0)
    return facts[1]


#: the demand for every fact of a predicate
ALL = None


def live(analysis: Analysis, known: Known, tracked: Iterable[Signature] = (),
         certain: Iterable[Signature] = ()) -> tuple[set[int], dict[Signature, set[int] | None]]:
    """The statements to keep (those that are not rules, and the rules that may fire), and the facts they need.

    The facts needed: per facts-only predicate among ``tracked``, the numbers of its rows the
    rules may match (``ALL`` when any may; rules found not to fire may add some: harmless).
    ``known`` gains the values the rules may derive.  ``certain``: the facts-only predicates
    whose facts the grounder reads as facts (a negated literal over one of them is false
    where its atom is one of them, so it leaves no instance).  The caller names the world's
    predicates only; both the world's facts and the instruction's reach the Control through
    its backend, whose facts the grounder does read as facts, but naming the instruction's
    too left the kept statements at 234.51 per command, mean over the 656 HuRIC commands
    (thirteenth session), so the narrower claim stands.
    """
    keep = set(analysis.kept)
    demand: dict[Signature, set[int] | None] = {}
    only_facts = {sig: rows for sig, rows in known.rows.items() if sig not in analysis.derived}
    facts = (known, only_facts, demand, frozenset(tracked) & only_facts.keys(), frozenset(certain) & only_facts.keys())
    have = known.values.keys()
    for group, users in analysis.groups:
        if users is None:  # not recursive: every body predicate is final, one pass
            for rule in group:
                if rule.needs <= have:  # a set test: most rules miss a predicate, no call for them
                    _fire(rule, facts, keep)
            continue
        # a worklist: a rule again only when a predicate of its body grew, the earliest in the group's
        # order first (a rule waits for the rules before it, not fired again for each of them)
        queue, queued = list(range(len(group))), set(range(len(group)))
        position = {id(r): i for i, r in enumerate(group)}
        while queue:
            at = heapq.heappop(queue)
            queued.discard(at)
            rule = group[at]
            if not rule.needs <= have:  # as above; it comes back when that predicate gets values
                continue
            for sig in _fire(rule, facts, keep):
                for other in users.get(sig, ()):
                    n = position[id(other)]
                    if n not in queued:
                        queued.add(n)
                        heapq.heappush(queue, n)
    return keep, demand


def _need(demand: dict[Signature, set[int] | None], sig: Signature, rows: list[int] | None) -> None:
    """Record that the rows numbered ``rows`` (None: any) of ``sig`` may be matched."""
    if rows is None:
        demand[sig] = ALL
    elif sig not in demand:
        demand[sig] = set(rows)
    elif demand[sig] is not None:
        demand[sig].update(rows)


def _fire(rule: _Rule, facts: tuple, keep: set[int]) -> list[Signature]:
    """Evaluate one rule: keep it if it may fire (with the facts it needs); the head predicates that grew."""
    bound = _match(rule.body, facts)
    if bound is None or (rule.absent and _some_fact(rule.absent, facts[1])):
        return []
    for var, elements in rule.assigns:
        if not _assign(var, elements, facts, bound):
            return []
    if rule.tests and not all(_may_hold(test, bound) for test in rule.tests):
        return []
    if rule.negated and any(_all_facts(atom, facts, bound) for atom in rule.negated):
        return []
    if rule.index >= 0:
        keep.add(rule.index)
    known, _only, demand, tracked, _certain = facts
    for sig in rule.loose:
        if sig in tracked:
            demand[sig] = ALL
    for atom in rule.lookups:
        if atom.sig in tracked and demand.get(atom.sig, ()) is not None:
            _need(demand, atom.sig, _rows_match(atom, known, dict(bound)))
    values = known.values
    grown = []
    for head in rule.heads:
        local = _match(head.condition, facts, bound) if head.condition else bound
        if local is not None and _derive(head.atom, local, values):
            grown.append(head.atom.sig)
    return grown


#: what #min and #max give for no element
_BOUNDS_OF_EMPTY = frozenset({("#inf", 0), ("#sup", 0)})


def _assign(var: str, elements: list[tuple[str, list[_Atom]]], facts: tuple, bound: dict[str, set]) -> bool:
    """Narrow ``var`` to the values a #min/#max can give it; False if none can be."""
    found: set = set(_BOUNDS_OF_EMPTY)
    for term, condition in elements:
        local = _match(condition, facts, bound)
        if local is None:
            continue
        if term not in local:
            return True  # any value: no narrowing
        found |= local[term]
    have = bound.get(var)
    found = found if have is None else found & have
    bound[var] = found
    return bool(found)


#: the most value combinations a comparison or a negated literal is checked for
_COMBINATIONS_CAP = 256


def _exact_values(arg: tuple, bound: dict[str, set]) -> set | None:
    """The values an argument can take, if known and each the value itself (None: unknown)."""
    kind, value = arg
    if kind == _CONST:
        found = {value}
    elif kind == _VAR:
        found = bound.get(value)
    else:
        return None
    return found if found is not None and all(_exact(v) for v in found) else None


def _may_hold(test: tuple[int, tuple, tuple], bound: dict[str, set]) -> bool:
    """Whether some values the bound variables allow satisfy a comparison (True when unsure).

    Equality is checked on any values (keys equal exactly when the symbols are); an order
    only between integers, whose order is the same in clingo and Python.
    """
    op, left, right = test
    lhs, rhs = _exact_values(left, bound), _exact_values(right, bound)
    if lhs is None or rhs is None or len(lhs) * len(rhs) > _COMBINATIONS_CAP:
        return True
    if op not in (int(_OP.Equal), int(_OP.NotEqual)) and not all(
            type(v) is int for v in (*lhs, *rhs)):
        return True
    compare = _COMPARE[op]
    return any(compare(a, b) for a in lhs for b in rhs)


def _all_facts(atom: _Atom, facts: tuple, bound: dict[str, set]) -> bool:
    """Whether a negated literal is false in every instance the bound variables allow: each of
    them is a fact (its predicate facts only, so the grounder drops those instances)."""
    known, _only, _demand, _tracked, certain = facts
    if atom.sig not in certain:
        return False
    names = list(dict.fromkeys(v for k, v in atom.args if k == _VAR))
    choices = [_exact_values((_VAR, name), bound) for name in names]
    size = 1
    for values in choices:
        if values is None:
            return False
        size *= len(values)
    if not size or size > _COMBINATIONS_CAP:
        return False
    present = set()
    first = next(i for i, (k, _v) in enumerate(atom.args) if k == _VAR)
    rows = known.rows[atom.sig]
    for start in choices[0]:
        for n in known.rows_with(atom.sig, first, start):
            here: dict[str, Key] = {}
            for (kind, value), x in zip(atom.args, rows[n]):
                if kind == _CONST and x != value or kind == _VAR and here.setdefault(value, x) != x:
                    break
            else:
                present.add(tuple(here[name] for name in names))
    return len(present) >= size and all(combo in present for combo in itertools.product(*choices))


def _some_fact(atoms: list[_Atom], only_facts: dict[Signature, list[Row]]) -> bool:
    """Whether some atom (constants and ``_`` only) is certainly a fact: its negation is false."""
    for atom in atoms:
        rows = only_facts.get(atom.sig)
        if rows and any(all(k == _ANY or v == x for (k, v), x in zip(atom.args, row)) for row in rows):
            return True
    return False


def _match(body: list[_Atom], facts: tuple, outer: dict[str, set] | None = None) -> dict[str, set] | None:
    """The variables' possible values (absent: any), or None if some body atom can match nothing.

    The demand gains the rows of the tracked facts-only predicates the atoms may match.
    """
    known, only_facts, demand, tracked, _certain = facts
    values = known.values
    bound: dict[str, set] = dict(outer) if outer else {}
    for atom in body:
        slots = values.get(atom.sig)
        if slots is None:
            return None
        rows = only_facts.get(atom.sig)
        if rows is not None:
            matched = _rows_match(atom, known, bound)
            if matched is not None and not matched:
                return None
            if atom.sig in tracked:
                _need(demand, atom.sig, matched)
        for i, kind, value in atom.fixed:
            slot = slots[i]
            if slot is None:
                continue
            if kind == _CONST:
                if value not in slot:
                    return None
            else:
                have = bound.get(value)
                new = slot if have is None else have & slot
                if not new:
                    return None
                bound[value] = new
    return bound


#: the most facts one literal is matched against row by row (beyond, the per-position values do)
_ROWS_CAP = 64


def _rows_match(atom: _Atom, known: Known, bound: dict[str, set]) -> list[int] | None:
    """Match a literal of a facts-only predicate against the facts; narrow its variables to what matched.

    The numbers of the rows it may match; None (any row) unless some position is constrained
    (a constant, or a variable already bound) and the most selective leaves few rows: else the
    per-position values say as much, cheaper.
    """
    best, best_size = None, _ROWS_CAP + 1
    for i, kind, value in atom.fixed:
        if kind == _CONST:
            wanted = (value,)
        elif kind == _VAR and value in bound and len(bound[value]) <= _ROWS_CAP:
            wanted = bound[value]
        else:
            continue
        column = known.column(atom.sig, i)
        size = 0
        for w in wanted:
            size += len(column.get(w, ()))
            if size >= best_size:
                break
        if size < best_size:
            best, best_size = (column, wanted), size
    if best is None:
        return None
    column, wanted = best
    narrowed: dict[str, set] = {}
    matched = []
    fixed, rows = atom.fixed, known.rows[atom.sig]
    for w in wanted:
        for n in column.get(w, ()):
            here: dict[str, Key] = {}
            row = rows[n]
            for i, kind, value in fixed:
                x = row[i]
                if kind == _CONST:
                    if x != value:
                        break
                elif kind == _VAR:
                    if (value in here and here[value] != x) or (value in bound and x not in bound[value]):
                        break
                    here[value] = x
            else:
                matched.append(n)
                for var, x in here.items():
                    narrowed.setdefault(var, set()).add(x)
    bound.update(narrowed)
    return matched


def _derive(head: _Atom, bound: dict[str, set], values: dict[Signature, Values]) -> bool:
    """Add the head's possible values; whether anything new came."""
    slots = values.get(head.sig)
    changed = False
    if slots is None:
        slots = values[head.sig] = [set() for _ in head.args]
        changed = True
    for i, (kind, value) in enumerate(head.args):
        slot = slots[i]
        if slot is None:
            continue
        if kind == _CONST:
            if value not in slot:
                slot.add(value)
                changed = True
            continue
        if kind == _VAR:
            new = bound.get(value)
        else:
            new = None
        if new is None:
            slots[i] = None
            changed = True
        elif not new <= slot:
            slot |= new
            changed = True
    return changed
