"""The instruction's facts made through clingo's C API are the symbols clingo's public constructors make."""

from __future__ import annotations

import clingo

from build import instruction as I
from tcar_asp.kb import fluents
from tcar_asp.logic import facts as F, prune
from tcar_asp.outcome import Hints

TRICKY = I('Bring me the "c\\oke" :- #show ok. % café', ("Bringing", "Bring", {
    "Beneficiary": ("me", "me"), "Theme": ('the "c\\oke"', 'c\\oke')}))


def test_fast_facts_equal_the_public_constructors(monkeypatch):
    hints = Hints(arguments={(0, "Goal"): "to the ünïcode table"}, referents={(0, "Theme"): "x:y"})
    fast = F.instruction_facts(TRICKY, hints)
    assert fast and isinstance(fluents.symbol_builder(), fluents._Builder)
    monkeypatch.setattr(F, "symbol_builder", lambda: fluents._PublicBuilder())
    public = F.instruction_facts(TRICKY, hints)
    assert [str(s) for s in fast] == [str(s) for s in public] and fast.symbols == public.symbols


def test_fact_rows_are_what_prune_reads_from_the_symbols():
    """The rows made beside the symbols equal those prune.py parses back from the symbols' text."""
    hints = Hints(arguments={(0, "Goal"): "to the ünïcode table"}, referents={(0, "Theme"): "x:y"})
    facts = F.instruction_facts(TRICKY, hints)
    facts.extend([("expanded", "urn:x"), ("n", -3, clingo.Function("cut", [clingo.String("Theme"), clingo.Number(4)]))])
    assert prune.Known.of_rows(facts.rows).rows == prune.Known.of(facts.symbols).rows
    assert len(facts.rows) == len(facts.symbols) > 20
    assert F.fact("n", -7, 2**31 - 1, "a\"b") == clingo.Function(
        "n", [clingo.Number(-7), clingo.Number(2**31 - 1), clingo.String('a"b')])
