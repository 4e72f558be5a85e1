"""Verbs said as commands alongside the tasks that evoke no task of their own.

"go to the bathroom and wash the towel": the task tagger has never seen
washing, so it tags "go" alone, and the robot would go to the bathroom and
say nothing of the rest.  A verb the catalogue lists is made a task by the
parser (``_conjoined_units``); any other that is conjoined to a task's verb
and is, like it, a command (the verb's base form, spaCy's VB: not "thank you",
not a noun misread as "stands") and whose words say no task ("tell me where it is" reports the question
the parser reads in it, nlu/reported.py) is kept here by position, for the rules to say
what the robot leaves out (the driver's ``unattended/3``, report.lp ``unattended_after/2``).  Which such verbs stand
for a task said before them ("do it slowly") is the rules' to say, not this
module's.
"""

from __future__ import annotations

import dataclasses

from ..tasks import ParsedInstruction
from .features import IMPERATIVE


def mark_unattended(parsed: ParsedInstruction, doc) -> ParsedInstruction:
    """The instruction with the words of its unattended command verbs, from each verb on (none: unchanged)."""
    if not parsed.tasks or len(doc) != len(parsed.tokens):
        return parsed
    lus = {i for task in parsed.tasks for i in range(max(task.lu_start, 0), max(task.lu_end, 0))}
    taken = lus | {i for task in parsed.tasks for a in task.arguments if a.source == "instruction"
                   for i in range(max(a.start, 0), max(a.end, 0))}
    found = [_said_with(t) for t in doc if t.tag_ == IMPERATIVE and t.i not in taken and _conjoined_to(t, lus)]
    found = [(s, e) for s, e in found if not any(s <= i < e for i in lus)]  # its words say a task: "tell me where"
    return dataclasses.replace(parsed, unattended=found) if found else parsed


def _said_with(verb) -> tuple[int, int]:
    """The verb and the words that belong to it ("wash the towel"), up to a verb conjoined to it."""
    later = {t.i for c in verb.children if c.dep_ in ("conj", "cc") for t in c.subtree}
    end = max(t.i for t in verb.subtree if t.i not in later and t.i >= verb.i)
    return verb.i, end + 1


def _conjoined_to(tok, lus: set[int]) -> bool:
    """Whether a chain of conjunct links leads from the verb up to a task's own words."""
    seen = set()
    while tok.dep_ == "conj" and tok.i not in seen:
        seen.add(tok.i)
        tok = tok.head
        if tok.i in lus:
            return True
    return False
