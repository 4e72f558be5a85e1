"""From text to plan: the real parser (CRFs trained on HuRIC) and the logic program.

Skipped while the parser cannot be loaded; the hand-built parses of
test_solve.py cover the logic program itself.
"""

from __future__ import annotations

import pytest

from build import W
from checking import solve_checked
from tcar_asp.outcome import Hints


@pytest.fixture(scope="module")
def parser():
    try:
        from tcar_asp.nlu.parser import Parser
        return Parser.load()
    except (ImportError, FileNotFoundError) as err:
        pytest.skip(f"the parser is not available: {err}")


CASES = [  # the conformance scenarios: instruction, hints, status, a fluent true afterwards
    ("Turn on the tv.", None, "planned", ("current_state", (W + "tv", "on"))),
    ("Bring me the book.", None, "planned", ("hasobject", (W + "user", W + "book"))),
    ("Take the mug and bring it to me.", None, "planned", ("hasobject", (W + "user", W + "mug"))),
    ("Bring me the coke.", None, "planned", ("hasobject", (W + "user", W + "coke"))),
    ("Where is the remote?", None, "answered", None),
    ("Bring me the umbrella.", None, "infeasible", None),
    ("Put it on the bookshelf.", None, "needs_input", None),
    ("Put it on the bookshelf.", {"the keys"}, "planned", ("hasobject", (W + "bookshelf", W + "keys"))),
]


@pytest.mark.parametrize("text,answer,status,fluent", CASES, ids=[f"{c[0]}{' +answer' if c[1] else ''}" for c in CASES])
def test_conformance_instructions(parser, world, text, answer, status, fluent):
    parsed = parser.parse(text)
    hints = None
    if answer:
        first = solve_checked(parsed, world)
        assert first.question is not None
        hints = Hints(arguments={(first.question.task, first.question.role): next(iter(answer))})
    out = solve_checked(parsed, world, hints)
    assert out.status == status, (out.explanation, out.question, [t.to_json() for t in out.tasks])
    if fluent:
        assert fluent in out.final_state
