"""Hand-built parser output for the logic tests (the parser's own tests live with the parser)."""

from __future__ import annotations

import re
from pathlib import Path

from tcar_asp.tasks import Argument, ParsedInstruction, Task

DATA = Path(__file__).resolve().parent.parent / "data"
EXAMPLE_WORLD = DATA / "logic-example-world.ttl"
W = "https://w3id.org/tcar-asp/world/house#"


def tokens_of(text: str) -> list[str]:
    return re.findall(r"\w+|[^\w\s]", text)


def _find(tokens: list[str], words: list[str], after: int = 0) -> int:
    low = [t.lower() for t in tokens]
    for i in range(after, len(low) - len(words) + 1):
        if low[i:i + len(words)] == [w.lower() for w in words]:
            return i
    return -1


def instruction(text: str, *tasks: tuple) -> ParsedInstruction:
    """tasks: (frame, lexical unit, {role: (words, head)}, [alternatives]) in spoken order."""
    tokens = tokens_of(text)
    out, cursor = [], 0
    for spec in tasks:
        frame, lu, args = spec[0], spec[1], spec[2]
        alts = spec[3] if len(spec) > 3 else []
        lu_start = _find(tokens, tokens_of(lu), cursor)
        cursor = max(cursor, lu_start + 1)
        arguments = []
        for role, (words, head) in args.items():
            wt = tokens_of(words)
            start = _find(tokens, wt, max(lu_start, 0))
            if start < 0:
                start = _find(tokens, wt)
            arguments.append(Argument(role, words, start, start + len(wt) if start >= 0 else -1, head))
        conf = alts[0][1] if alts and alts[0][0] == frame else 0.95
        out.append(Task(frame, lu, conf, arguments, lu_start, lu_start + len(tokens_of(lu)),
                        alternatives=list(alts)))
    return ParsedInstruction(text, tokens, out, lemmas=[t.lower() for t in tokens])
