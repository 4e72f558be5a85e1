"""Leaving out the rules that cannot fire changes nothing: the same outcome, with fewer rules grounded."""

from __future__ import annotations

import clingo
import pytest

from build import instruction as I
from tcar_asp.logic import program as P
from tcar_asp.logic import prune
from tcar_asp.logic.facts import instruction_facts
from tcar_asp.logic.solver import solve
from tcar_asp.outcome import Hints

CASES = [
    (I("Bring me the coke.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the coke", "coke")})), None),
    (I("Take the mug and bring it to me.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
       ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")})), None),
    (I("Put it on the bookshelf.", ("Placing", "Put", {"Theme": ("it", "it"), "Goal": ("on the bookshelf", "bookshelf")})),
     Hints(arguments={(0, "Theme"): "the keys"})),
    (I("Where is the remote?", ("Being_located", "is", {"Theme": ("the remote", "remote")})), None),
    (I("Bring me the umbrella.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the umbrella", "umbrella")})),
     None),
    (I("Turn on the tv.", ("Change_operational_state", "Turn", {"Operational_state": ("on", "on"),
                                                                "Device": ("the tv", "tv")})), None),
]


@pytest.mark.parametrize("parsed,hints", CASES, ids=[c[0].text for c in CASES])
def test_pruned_program_gives_the_same_outcome(parsed, hints, world, monkeypatch):
    pruned = solve(parsed, world, hints)
    prog = P.program(P.rule_files([]))
    assert prog.analysis is not None
    known = P.knowledge(world, prog)
    kept, used = P.statements_for(prog, known, instruction_facts(parsed, hints))
    assert len(kept) < len(prog.dynamic)  # it does leave rules out
    assert any(0 < len(used.by_signature.get(sig, ())) < len(rows)  # and facts no rule left can match
               for sig, rows in known.facts.by_signature.items())
    monkeypatch.setattr(prog, "analysis", None)
    assert solve(parsed, world, hints) == pruned


def test_values_are_read_from_the_facts_text():
    tricky = clingo.String('a "quoted" \\ word\nnext')
    facts = [clingo.Function("f", [tricky, clingo.Number(-3), clingo.Function("g", [clingo.Number(1)]),
                                   clingo.Function("c"), clingo.Tuple_([clingo.Number(1)])]),
             clingo.Function("h")]
    values = prune.Known.of(facts).values
    assert values == {("f", 5): [{tricky.string}, {-3}, {("g", 1)}, {("c", 0)}, {("", 1)}], ("h", 0): []}
    assert [prune.key(a) for a in facts[0].arguments] == [next(iter(v)) for v in values[("f", 5)]]


def test_a_rule_whose_body_meets_no_fact_is_left_out():
    statements: list = []
    clingo.ast.parse_string("""
        p(X) :- q(X, "a").  r(X) :- q(X, "b").  s(X) :- r(X).  t :- not r(1).  u :- not q(1, "a").
        z(X) :- q(X, "c").  y :- z(1).  x :- z(2).""", statements.append)
    analysis = prune.analyse(statements, ["base"])
    facts = [clingo.Function("q", [clingo.Number(n), clingo.String(w)]) for n, w in ((1, "a"), (2, "c"), (3, "d"))]
    keep, demand = prune.live(analysis, prune.Known.of(facts), [("q", 2)])
    # r has no fact with "b"; q(1, "a") is a fact; the facts q(_, "c") say z(2) only
    assert [str(s) for i, s in enumerate(statements) if i in keep] == [
        "#program base.", 'p(X) :- q(X,"a").', "t :- not r(1).", 'z(X) :- q(X,"c").', "x :- z(2)."]
    assert demand[("q", 2)] == {0, 1}  # no rule left can match q(3, "d")


def test_a_negated_computed_term_is_not_taken_for_the_anonymous_variable():
    """"not task(K+1)" is false only where task(K+1) is a fact, not wherever some task is, as "not task(_)" is: the
    rule for the last task's words (world.lp loose_name/2) was left out whenever the instruction had a task."""
    statements: list = []
    clingo.ast.parse_string("""
        n(K) :- q(K), not task(K+1).  m :- not task(_).  o(K, X) :- q(K), r(X), not pair(X, K+1).
        p(X) :- r(X), not pair(X, _).""", statements.append)
    num, fn = clingo.Number, clingo.Function
    facts = [fn("q", [num(0)]), fn("task", [num(0)]), fn("r", [num(1)]), fn("pair", [num(1), num(5)])]
    keep, _ = prune.live(prune.analyse(statements, ["base"]), prune.Known.of(facts), [("task", 1), ("pair", 2)],
                         certain=[("task", 1), ("pair", 2)])
    assert [str(s) for i, s in enumerate(statements) if i in keep] == [
        "#program base.", "n(K) :- q(K); not task((K+1)).", "o(K,X) :- q(K); r(X); not pair(X,(K+1))."]
    ctl = clingo.Control()
    ctl.add("base", [], "".join(f"{f}." for f in facts) + "".join(str(s) for i, s in enumerate(statements)
                                                                 if i in keep and i))
    ctl.ground([("base", [])])
    with ctl.solve(yield_=True) as models:
        shown = {str(a) for a in next(iter(models)).symbols(atoms=True)}
    assert {"n(0)", "o(0,1)"} <= shown  # what the rules left in derive


def test_a_negated_fact_or_an_impossible_comparison_leaves_a_rule_out():
    statements: list = []
    clingo.ast.parse_string("""
        a(X) :- q(X), not known(X).  b(X) :- q(X), not known(X), X != 9.  c(X) :- r(X), not known(X).
        d(X, Y) :- q(X), s(Y), X != Y.  e(X, Y) :- q(X), r(Y), X != Y.  f(X) :- q(X), X > 1.  g(X) :- r(X), X > 1.
        h(X) :- q(X), not fact(X).""", statements.append)
    analysis = prune.analyse(statements, ["base"])
    num = clingo.Number
    facts = ([clingo.Function("q", [num(1)]), clingo.Function("s", [num(1)])]
             + [clingo.Function("r", [num(n)]) for n in (1, 2)]
             + [clingo.Function("known", [num(1)]), clingo.Function("fact", [num(1)])])
    known = prune.Known.of(facts)
    keep, _ = prune.live(analysis, known, certain=[("known", 1)])
    kept = [str(s) for i, s in enumerate(statements) if i in keep]
    # known(1) is a fact: not known(X) is false wherever q(X) holds, but not for r(2);
    # q and s hold only 1, so X != Y never; q holds no X > 1.  fact/1 is not certain: h stays.
    assert kept == ["#program base.", "c(X) :- r(X); not known(X).", "e(X,Y) :- q(X); r(Y); X != Y.",
                    "g(X) :- r(X); X > 1.", "h(X) :- q(X); not fact(X)."]
    # nothing certain: only the comparisons rule rules out
    keep, _ = prune.live(prune.analyse(statements, ["base"]), prune.Known.of(facts))
    assert {str(s) for i, s in enumerate(statements) if i in keep} >= {"a(X) :- q(X); not known(X)."}


def test_a_part_no_solve_grounds_is_left_to_whoever_grounds_it(world):
    # the PDDL export's part is not in a solve's Control; later_part gives it whole, with its facts
    parsed, hints = CASES[0]
    prog = P.program(P.rule_files([]))
    known = P.knowledge(world, prog)
    facts = instruction_facts(parsed, hints)
    kept, _used = P.statements_for(prog, known, facts)
    pddl = [st for st, part in zip(prog.dynamic, prog.parts) if part == "pddl"]
    assert pddl and not any(st in kept for st in pddl)
    statements, world_facts = P.later_part(prog, known, facts, "pddl")
    assert statements == pddl
    assert any(s.name == "isa" for s in world_facts)
