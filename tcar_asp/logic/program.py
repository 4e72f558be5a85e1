"""The rule files as the driver hands them to clingo: parsed once, split once, the world's part solved once.

Why: clingo prepares every rule of a part anew at each ``ground`` call, a fixed
cost of tens of microseconds per rule that dominates a solve.  So:

- the files are parsed once per set of file versions (comments dropped);
- the base rules that depend only on the world and on the rule files' own facts
  (places, rooms, where things are, how to name them: found by predicate
  dependencies, no rule named here) are solved once per world, in a Control of
  their own; their model is handed to each instruction's Control, with the
  world's facts, through its backend (facts to the grounder, as program facts
  are; grounding so takes 9.6% fewer instructions than with one callback rule
  per predicate, measured with callgrind in the thirteenth session);
- parts with one parameter (clingo's incmode ``#program step(t).``) are rewritten
  to parts over a block of values, so the planner grounds several steps in one
  call instead of one call per step;
- each instruction's Control gets only the rules that can fire on its facts and
  the world's facts those rules can match (prune.py): the ground program is the
  same, most of the fixed per-rule cost is gone.

The rule files keep their plain form; everything here is about predicates and
parts, never about what the rules mean.
"""

from __future__ import annotations

import hashlib
import sys
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import clingo
from clingo import ast

from .. import config
from ..atomic import write_atomic
from ..errors import ConfigError, TcarError
from ..kb.fluents import world_facts, world_individuals
from ..kb.world import World
from . import plans, prune, relevance
from .facts import INPUT_PREDICATES, FactSet, add_facts

Signature = tuple[str, int]

_LOC = ast.Location(ast.Position("<tcar-asp>", 1, 1), ast.Position("<tcar-asp>", 1, 1))
_BLOCK_VAR = "TcarBlockStep"
_BOUNDS = ("tcar_first", "tcar_last")


def rule_files(extra: Sequence[Path] = ()) -> list[Path]:
    """The bundled rules, then extra folders, then the user's (teaching writes there)."""
    dirs = [config.rules_dir(), *map(Path, extra)]
    user = config.user_rules_dir()
    if user.is_dir() and user not in dirs:
        dirs.append(user)
    return [p for d in dirs for p in sorted(Path(d).glob("*.lp"))]


@dataclass
class Program:
    """The rules of one set of file versions, split for the driver."""

    stamp: tuple
    #: statements of every instruction's Control (the static rules left out)
    dynamic: list
    #: base rules whose predicates depend on the world and the rule files only
    static: list
    static_predicates: frozenset[Signature] = frozenset()
    #: which dynamic rules may fire, read per instruction (None: keep them all)
    analysis: prune.Analysis | None = None
    #: per dynamic statement, the predicates it mentions (the world's facts of no other are loaded)
    mentions: list[frozenset[Signature]] = field(default_factory=list)
    #: the rules' literals ranging over every world fact matching their constants (relevance.py)
    enumerations: list[relevance.Enumeration] = field(default_factory=list)
    #: per dynamic statement, the part it belongs to (a ``#program`` directive: the part it opens)
    parts: list[str] = field(default_factory=list)


_PROGRAMS: dict[tuple, Program] = {}


def program(files: Sequence[Path]) -> Program:
    """The parsed, split rules, once per set of file versions."""
    stamp = tuple((str(p), p.stat().st_mtime) for p in files)
    if stamp not in _PROGRAMS:
        _PROGRAMS.clear()
        _PROGRAMS[stamp] = _remembered(files, _parse(files), stamp)
    return _PROGRAMS[stamp]


#: the parts a solve grounds, whose rules are left out when they cannot fire; the others
#: (``pddl``) are grounded later, by others, into the same Control (:func:`later_part`)
_PRUNED_PARTS = ("base", "step", "check")


def _remembered(files: Sequence[Path], parsed: list, stamp: tuple) -> Program:
    """The program split and analysed, the answers kept in the cache folder per version of the rules and of this code.

    Rewriting the step parts into blocks, the split and the pruning analysis walk the
    rules through clingo's syntax-tree API in Python (0.1 to 0.4 s each); a cold
    ``tcar-asp solve`` reads their answers instead (the rewritten statements as text).
    """
    digest = hashlib.sha256(b"".join(Path(m.__file__).read_bytes() for m in (sys.modules[__name__], prune, relevance)))
    digest.update(repr(sorted(INPUT_PREDICATES)).encode())
    for path in files:
        digest.update(str(path).encode() + b"\0" + path.read_bytes() + b"\0")
    cached = config.cache_dir() / "rules" / f"split-{digest.hexdigest()[:20]}.json"
    try:
        data = json.loads(cached.read_text())
        statements = _unblocked(parsed, data["blocks"])
        prog = _program(statements, stamp, set(data["static"]), frozenset((n, a) for n, a in data["predicates"]),
                        prune.decode(data["prune"]))
        prog.mentions = [frozenset((n, a) for n, a in sigs) for sigs in data["mentions"]]
        prog.enumerations = [(n, a, tuple(tuple(v) if isinstance(v, list) else v for v in pattern))
                             for n, a, pattern in data["enumerations"]]
        if len(prog.mentions) == len(prog.dynamic):
            return prog
    except (OSError, ValueError, KeyError, TypeError, IndexError, RuntimeError):
        pass
    blocks = _Blocks()
    rewritten = [(i, out) for i, s in enumerate(parsed) for out in blocks.program(s)]
    statements = [out for _i, out in rewritten]
    moved, preds = _split(statements)
    prog = _program(statements, stamp, moved, preds, None)
    prog.analysis = prune.analyse(prog.dynamic, _PRUNED_PARTS)
    prog.mentions = [_mentioned(st) for st in prog.dynamic]
    prog.enumerations = relevance.enumerations(prog.dynamic, INPUT_PREDICATES)
    try:
        cached.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(cached, json.dumps({
            "blocks": [i if out is parsed[i] else str(out) for i, out in rewritten],
            "static": sorted(moved), "predicates": sorted(preds), "prune": prune.encode(prog.analysis),
            "mentions": [sorted(m) for m in prog.mentions],
            "enumerations": [[n, a, [list(v) if isinstance(v, tuple) else v for v in pattern]]
                             for n, a, pattern in prog.enumerations]}).encode())
    except (OSError, TcarError):
        pass  # a read-only cache only costs the analysis next time
    return prog


def _unblocked(parsed: list, blocks: list) -> list:
    """The rewritten statements from the cache: a number is a parsed statement kept as it is, a text a rewritten one."""
    texts = [b for b in blocks if isinstance(b, str)]
    again: list = []
    ast.parse_string("\n".join(texts), again.append)
    if len(again) != len(texts) + 1:  # parsing starts with an implicit "#program base."
        raise ValueError("the remembered statements do not parse back one by one")
    rest = iter(again[1:])
    return [parsed[b] if isinstance(b, int) else next(rest) for b in blocks]


def _program(statements: list, stamp: tuple, moved: set[int], preds: frozenset[Signature],
             analysis: prune.Analysis | None) -> Program:
    static = [ast.Program(_LOC, "base", [])] + [statements[i] for i in sorted(moved)]
    dynamic = [st for i, st in enumerate(statements) if i not in moved]
    return Program(stamp, dynamic, static, preds, analysis, parts=_parts_of(dynamic))


def _parts_of(statements: list) -> list[str]:
    part, out = "base", []
    for st in statements:
        if st.ast_type == ast.ASTType.Program:
            part = st.name
        out.append(part)
    return out


#: what a statement with an atom whose predicate cannot be read mentions
_ANY_PREDICATE = ("", -1)


def _mentioned(statement: ast.AST) -> frozenset[Signature]:
    """The predicates a statement mentions anywhere (``#show p/n`` mentions p/n)."""
    if statement.ast_type == ast.ASTType.ShowSignature:
        return frozenset({(statement.name, statement.arity)})
    found, opaque = _atoms([statement])
    return frozenset(found | {_ANY_PREDICATE}) if opaque else frozenset(found)


def statements_for(prog: Program, world: "Knowledge", facts: FactSet) -> tuple[list, "Facts"]:
    """The dynamic statements an instruction's Control needs, and the world's facts they may use.

    The world's facts are first narrowed to the individuals the instruction can concern
    (relevance.py); of those, the rules that cannot fire are left out, and the facts
    no rule left can match.
    """
    given = prune.Known.of_rows(facts.rows)
    rows = world.relevant_rows(given)
    solved = [part in _PRUNED_PARTS for part in prog.parts]
    if prog.analysis is None:
        return [st for st, s in zip(prog.dynamic, solved) if s], world.facts.select(rows)
    known = world.known.subset(rows)
    keep, demand = prune.live(prog.analysis, known.plus(given), world.facts.by_signature,
                              world.facts.by_signature.keys() - given.rows.keys())
    keep = {i for i in keep if solved[i]}
    for i in keep - prog.analysis.rule_indices:
        for sig in prog.mentions[i]:
            demand[sig] = prune.ALL
    statements = [st for i, st in enumerate(prog.dynamic) if i in keep]
    if _ANY_PREDICATE in demand:
        return statements, world.facts.select(rows)
    chosen = {}
    for sig, numbers in demand.items():
        mine = rows.get(sig)
        if mine:
            chosen[sig] = mine if numbers is None else [mine[n] for n in sorted(numbers) if n < len(mine)]
    return statements, world.facts.select(chosen)


def later_part(prog: Program, world: "Knowledge", facts: FactSet, part: str) -> tuple[list, list[clingo.Symbol]]:
    """A part no solve grounds (:data:`_PRUNED_PARTS`): its statements, whole, and the world's facts
    they mention among those the instruction can concern, to add to a solved Control and ground."""
    mine = [i for i, p in enumerate(prog.parts) if p == part]
    if not mine:
        raise TcarError(f"internal error: the rules have no part {part!r}")
    mentioned = set().union(*(prog.mentions[i] for i in mine))
    rows = world.relevant_rows(prune.Known.of_rows(facts.rows))
    if _ANY_PREDICATE not in mentioned:
        rows = {sig: numbers for sig, numbers in rows.items() if sig in mentioned}
    return [prog.dynamic[i] for i in mine], world.facts.select(rows).symbols()


def _parse(files: Sequence[Path]) -> list:
    errors: list[str] = []
    statements: list = []
    try:
        ast.parse_files([str(p) for p in files], statements.append,
                        logger=lambda _code, msg: errors.append(msg))
    except RuntimeError:
        detail = errors[0].strip().splitlines()[0] if errors else "syntax error"
        raise ConfigError(f"the rules do not load: {detail}") from None
    return [s for s in statements if s.ast_type != ast.ASTType.Comment]


# ---- static / dynamic split by predicate dependencies ----

def _atoms(nodes: Iterable[ast.AST]) -> tuple[set[Signature], bool]:
    """The predicates of the symbolic atoms in syntax trees, and whether some atom's cannot be read."""
    found, opaque = prune.atom_counts(nodes)
    return set(found), opaque


def _split(statements: list) -> tuple[set[int], frozenset[Signature]]:
    """(indices of the static base rules, the static predicates).

    A predicate is static when every rule defining it is a normal base rule whose
    body uses static predicates only; the instruction's facts (facts.py) and
    anything defined outside base, by a choice or as an external are not.
    """
    part = "base"
    rules: list[tuple[int, Signature, set[Signature]]] = []  # candidate static rules
    dynamic: set[Signature] = set()
    dynamic_names = set(INPUT_PREDICATES)
    for i, stmt in enumerate(statements):
        kind = stmt.ast_type
        if kind == ast.ASTType.Program:
            part = stmt.name if not stmt.parameters else None
            continue
        if kind == ast.ASTType.Rule:
            head = stmt.head
            heads, opaque_head = _atoms([head])
            body, opaque_body = _atoms(stmt.body)
            simple = (head.ast_type == ast.ASTType.Literal and head.sign == ast.Sign.NoSign
                      and head.atom.ast_type == ast.ASTType.SymbolicAtom and len(heads) == 1)
            if part == "base" and simple and not opaque_head and not opaque_body:
                rules.append((i, next(iter(heads)), body))
            else:
                dynamic |= heads
        elif kind in (ast.ASTType.External,):
            found, _ = _atoms([stmt.atom])
            dynamic |= found
    changed = True
    while changed:
        changed = False
        for _i, head, body in rules:
            if head in dynamic:
                continue
            if any(b in dynamic or b[0] in dynamic_names for b in body) or head[0] in dynamic_names:
                dynamic.add(head)
                changed = True
    moved = {i for i, head, _ in rules if head not in dynamic}
    static_preds = frozenset(head for _i, head, _ in rules if head not in dynamic)
    return moved, static_preds


# ---- parts over blocks of steps ----

class _Blocks(ast.Transformer):
    """Rewrites a part with one parameter (``#program step(t).``) into a part over a block of values.

    The driver grounds ``step(first, last)`` and ``check(first, last)``.  The
    parameter becomes a variable bound by a ``_tcar_NAME(first, last, V)`` literal
    added to every statement with a body (the block's bounds in it, so a later
    block does not see an earlier one's values).
    """

    def __init__(self) -> None:
        self.param: str | None = None
        self.guard = None

    def program(self, stmt: ast.AST) -> list[ast.AST]:
        if stmt.ast_type == ast.ASTType.Program:
            if len(stmt.parameters) != 1:
                self.param = None
                return [stmt]
            name, loc = stmt.name, stmt.location
            self.param = stmt.parameters[0].name
            bounds = [ast.SymbolicTerm(loc, clingo.Function(b)) for b in _BOUNDS]
            self.guard = ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(
                ast.Function(loc, f"_tcar_{name}", [*bounds, ast.Variable(loc, _BLOCK_VAR)], 0)))
            fact = ast.Rule(loc, ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(
                ast.Function(loc, f"_tcar_{name}", [*bounds, ast.Interval(loc, *bounds)], 0))), [])
            return [ast.Program(loc, name, [ast.Id(loc, b) for b in _BOUNDS]), fact]
        if self.param is None:
            return [stmt]
        stmt = self(stmt)
        if "body" in stmt.child_keys:
            stmt = stmt.update(body=[*stmt.body, self.guard])
        return [stmt]

    def visit_SymbolicTerm(self, term: ast.AST) -> ast.AST:
        sym = term.symbol
        if sym.type == clingo.SymbolType.Function and sym.name == self.param and not sym.arguments:
            return ast.Variable(term.location, _BLOCK_VAR)
        return term


def block(first: int, last: int) -> list[clingo.Symbol]:
    """The arguments of a block part: steps ``first`` to ``last``."""
    return [clingo.Number(first), clingo.Number(last)]


# ---- the world's part, solved once per world ----

@dataclass
class Facts:
    """The world's facts grouped by predicate, in the order prune.py numbers their rows.

    They enter a Control through its backend, where the grounder takes them as facts (it
    simplifies ``not p(a)`` away as it does for facts of the program) at no cost of a
    rule per predicate and a Python callback per grounding.
    """

    by_signature: dict[Signature, list[clingo.Symbol]] = field(default_factory=dict)
    constants: list[clingo.Symbol] = field(default_factory=list)  # facts without arguments

    @classmethod
    def of(cls, symbols: Iterable[clingo.Symbol]) -> "Facts":
        groups: dict[Signature, list[clingo.Symbol]] = {}
        constants = []
        for sym in symbols:
            arity = len(sym.arguments)
            if arity:
                groups.setdefault((sym.name, arity), []).append(sym)
            else:
                constants.append(sym)
        return cls(groups, constants)

    def select(self, rows: dict[Signature, list[int]]) -> "Facts":
        """Only the facts numbered so in ``rows`` (in order), per predicate, the predicates in this one's order
        (``rows`` may come in any: an order of a set of strings changes with Python's hash seed)."""
        return Facts({sig: [facts[n] for n in rows[sig]] for sig, facts in self.by_signature.items() if rows.get(sig)},
                     self.constants)

    def symbols(self) -> list[clingo.Symbol]:
        return [*self.constants, *(sym for facts in self.by_signature.values() for sym in facts)]

    def load(self, ctl: clingo.Control) -> None:
        """Add the facts to a Control, before it grounds."""
        add_facts(ctl, self.symbols())


@dataclass
class Knowledge:
    """What a Control needs of one world: its fluents and the world's part of the program, solved."""

    #: the initial fluents, as the Outcome gives fluents, in their sorted order (plans.state_at)
    fluents: dict[clingo.Symbol, plans.Fluent]
    facts: Facts
    #: the facts as prune.py reads them
    known: prune.Known = field(default_factory=prune.Known)
    #: the facts by the individuals in them (relevance.py)
    index: relevance.WorldIndex = field(default_factory=relevance.WorldIndex)
    #: the individuals every instruction may concern (what the rules' enumerations match, what
    #: the rule files' own words name; closed)
    always: frozenset[str] = frozenset()

    def relevant_rows(self, instruction: prune.Known) -> dict[Signature, list[int]]:
        """Per predicate, the numbers of the facts about the individuals ``instruction``'s facts can concern."""
        index = self.index
        return index.facts(index.closure(self.always | index.seeds(relevance.strings(instruction))))


_KNOWLEDGE: dict[int, tuple[object, World, Knowledge]] = {}


def knowledge(world: World, prog: Program) -> Knowledge:
    """The world's facts and the static rules' model, recomputed only when the world or the rules changed.

    Kept per World object and its graph's generation, so an unchanged world costs
    no SPARQL and no Python loop over its facts.
    """
    generation = getattr(world, "generation", None)
    stamp = (generation if generation is not None else hash(frozenset(world.graph)), prog.stamp)
    cached = _KNOWLEDGE.get(id(world))
    if cached and cached[1] is world and cached[0] == stamp:
        return cached[2]
    syms = world_facts(world)
    fluents = dict(sorted(((f.arguments[0], plans.as_fluent(f.arguments[0])) for f in syms if f.match("init", 1)),
                          key=lambda item: item[1]))
    model = _static_model(syms, prog)
    terms = prune.terms(model)  # read once, for prune and for the relevance index
    facts_known = prune.Known.of_terms(terms)
    static = [f for f in syms if not f.match("init", 1)]
    index = relevance.WorldIndex.of(terms, world_individuals(world), static, facts_known)
    always = frozenset(index.closure(relevance.enumerated(index, prog.enumerations) | index.seeds(index.own_words())))
    known = Knowledge(fluents, Facts.of(model), facts_known, index, always)
    if len(_KNOWLEDGE) > 8:
        _KNOWLEDGE.clear()
    _KNOWLEDGE[id(world)] = (stamp, world, known)
    return known


def _static_model(world_syms: list[clingo.Symbol], prog: Program) -> list[clingo.Symbol]:
    """The world's facts and what the static rules derive from them (their one answer set)."""
    errors: list[str] = []
    ctl = clingo.Control(["--warn=none", "--models=2"], logger=lambda _code, msg: errors.append(msg))
    given = Facts.of(world_syms)
    try:
        with ast.ProgramBuilder(ctl) as builder:
            for stmt in prog.static:
                builder.add(stmt)
        given.load(ctl)
        ctl.ground([("base", [])])
    except RuntimeError as err:
        detail = errors[0].strip().splitlines()[0] if errors else str(err)
        raise ConfigError(f"the rules do not load: {detail}") from None
    models: list[list[clingo.Symbol]] = []
    ctl.solve(on_model=lambda m: models.append(m.symbols(atoms=True)))
    if len(models) != 1:  # cannot happen for normal rules without cycles through negation
        raise ConfigError(f"the rules do not load: the world's part has {len(models)} answer sets, not one")
    # in their order of value, so that the order the instruction's Control takes the facts in (which decides
    # among equally short plans: tests/logic/test_determinism.py) owes nothing to the order the world's triples
    # came in from the store
    return sorted(models[0])
