"""A task said in a clause a condition word leads is the condition of the task the clause hangs on.

"switch off the lamp if it is on", "if bob is in the kitchen, bring him the mug": the robot had done the
task whatever the world said, and answered the condition as a question besides ("No, Bob is at the
dining table ...", then brought him the mug all the same).  The clause is found by spaCy's parse only,
as nlu/ordered.py finds an ordering clause: its verb (the copula of "if it is on"), a task the tagger
found, has a ``mark`` that is a word of the catalogue's ``[condition]``, and the task it is a condition
of is the one whose verb the clause hangs on (each member of a list said with that verb: "turn off the
tv and the radio if ...").  HuRIC's "check if the fridge is open" is an Inspecting whose Desired_state
is the clause: the catalogue's ``finding_out`` frames take their clause as what they find out.  The pairs are token positions of the two tasks' verbs, not task indices: the dialogue copies
and settles tasks, and the rules find each task again by where its verb is said (``lu_at/3``).
What the condition asks is the rules' to answer (report.lp ``unmet/1``).
"""

from __future__ import annotations

import dataclasses

from ..tasks import ParsedInstruction
from .features import IMPERATIVE


def mark_conditions(parsed: ParsedInstruction, doc, words: frozenset[str],
                    finding_out: frozenset[str] = frozenset()) -> ParsedInstruction:
    """The instruction with (condition verb, conditioned verb) positions of its conditions (none: unchanged);
    the clause of a task of a ``finding_out`` frame is what it finds out ("check if the fridge is open")."""
    if not words or len(doc) != len(parsed.tokens) or not any(w.lower() in words for w in parsed.tokens):
        return parsed
    starts = {t.lu_start for t in parsed.tasks if 0 <= t.lu_start < t.lu_end}
    found = []
    for start in sorted(starts):
        verb = doc[start]
        if not marked_by(verb, words):
            continue
        hosts = [t for t in parsed.tasks if t.lu_start != start and any(t.lu_start <= h < t.lu_end for h in _hosts(verb))]
        before = [t for t in parsed.tasks if 0 <= t.lu_end <= verb.left_edge.i]
        finds = [t for t in hosts + before[-1:] if t.frame in finding_out]  # the last task said before it, too
        if hosts and not finds:
            found.append((start, hosts[0].lu_start))
    return dataclasses.replace(parsed, conditions=found) if found else parsed


def _hosts(verb) -> list[int]:
    """Where the verb the condition's clause hangs on may be: its head; but, said with no comma, spaCy may make a
    command after the clause the clause's own complement ("if you have the mug put it on the table": "put" the
    ccomp of "have", also where "have" is conjoined to a task before it), or the clause the root, the command
    conjoined to it: then that command."""
    later = [c.i for c in verb.children if c.dep_ == "ccomp" and c.i > verb.i and c.tag_ == IMPERATIVE]
    if later:
        return later
    if verb.head.i != verb.i:
        return [verb.head.i]
    return [c.i for c in verb.children if c.dep_ in ("conj", "dep") and c.i > verb.i]


def marked_by(verb, words: frozenset[str]) -> bool:
    """Whether the verb's clause is marked by one of ``words`` (spaCy's ``mark``: the "if" of "if it is on")."""
    return any(c.dep_ == "mark" and c.lower_ in words for c in verb.children)
