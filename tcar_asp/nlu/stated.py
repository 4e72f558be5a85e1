"""Which tasks are said as statements, not asked: "bring me my aspirin, it is in one of the drawers".

A question about the world said after a task the robot acts for is asked of the world as the plan leaves it
(rules/report.lp ``asked_later/1``): "take the mug and tell me where it is" is "I have the mug.".  A statement
said there is not: "it is in one of the drawers of the bathroom" tells where the aspirin is now, before the
robot brings it, and asked after the bringing it had been answered "No, the aspirin is with you.".  The grammar
tells the two apart: a statement has its subject before its verb, and nothing that asks, neither a wh-word
opening its clause ("what is on the table", "tell me where the book is"), nor a mark ("tell me if the fridge is
open", "if it is open, ..."), nor an auxiliary before the subject ("is the fridge open", "is the robot holding
the mug"), nor a question mark after it.  The positions of the statements' verbs go to the rules (the driver's
``stated/1``), which say what a statement does.
"""

from __future__ import annotations

import dataclasses

from ..tasks import ParsedInstruction
from .features import AUXILIARIES, SUBJECTS


def mark_statements(parsed: ParsedInstruction, doc) -> ParsedInstruction:
    """The instruction with the positions of the verbs of its tasks said as statements (none: unchanged)."""
    if len(doc) != len(parsed.tokens):
        return parsed
    found = sorted({t.lu_start for t in parsed.tasks if 0 <= t.lu_start < len(doc) and _stated(doc[t.lu_start])})
    return dataclasses.replace(parsed, statements=found) if found else parsed


def _stated(verb) -> bool:
    """Whether the clause ``verb`` heads (or is the auxiliary of) states something rather than asks it."""
    head = verb.head if verb.dep_ in AUXILIARIES else verb
    subject = next((c for c in head.children if c.dep_ in SUBJECTS), None)
    if subject is None or subject.i > verb.i:
        return False
    if head.left_edge.tag_.startswith("W") or any(c.dep_ == "mark" for c in head.children):
        return False
    if any(c.dep_ in AUXILIARIES and c.i < subject.i for c in head.children):
        return False
    end = head.right_edge.i + 1  # (spaCy hangs the question mark on the verb, or leaves it after the clause)
    return not any(t.text == "?" for t in head.doc[head.left_edge.i:end + 1])
