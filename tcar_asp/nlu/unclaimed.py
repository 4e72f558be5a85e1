"""Words after a task's verb that no argument took, given the role the argument-type predictor reads in them, and
a clause a preposition of the verb takes, of the role the role classifier reads in it (:func:`claim_clauses`).

The argument extractor tags each frame instance's elements; now and then it
tags none of the words that follow the verb although they are plainly one
("move [to bedroom]", with no article; "please find me [the black cushion]
which is on the bed"), and the robot then asks for what it was told.  The
argument-type predictor, which tags frame elements with no task given, often
still reads those words, with a role.  Its span becomes the task's argument
when it takes only words no argument and no verb holds, lies after the task's
verb and before the next task's, and its role is one the task's frame takes
that the task does not have yet.  (No part of speech is required of it:
spaCy's small model tags "bedroom" in "move to bedroom" a verb.)

The predictor costs about as much again as the rest of the parse, so it runs
only when some task leaves a content word after its verb unclaimed.
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Mapping, Sequence

from ..tasks import Argument, ParsedInstruction, Task
from . import features as F

#: (start, end, role, probability) of an argument-type span.
TypeSpan = tuple[int, int, str, float]


def claim_unclaimed(parsed: ParsedInstruction, doc, roles: Mapping[str, frozenset[str]],
                    types: Callable[[], Sequence[TypeSpan]],
                    argument: Callable[[int, int, str, float], Argument]) -> ParsedInstruction:
    """The instruction with each task given the argument-type spans of its frame's roles in its unclaimed words.

    ``roles``: the roles each frame takes; ``types``: the predictor's spans (called at most once);
    ``argument``: an Argument of a span (its words, head and confidence).
    """
    taken = _taken(parsed)
    regions = [_region(parsed.tasks, k, len(doc)) for k in range(len(parsed.tasks))]
    if not any(_loose_content(doc, region, taken) for region in regions):  # the common case: nothing to claim
        return parsed
    spans = types()
    tasks: list[Task] = []
    for task, (first, last) in zip(parsed.tasks, regions):
        have = {a.role for a in task.arguments}
        added = [argument(s, e, role, p) for s, e, role, p in spans
                 if first <= s and e <= last and role in roles.get(task.frame, ()) and role not in have
                 and not any(s < e2 and s2 < e for s2, e2 in taken)]
        tasks.append(dataclasses.replace(task, arguments=[*task.arguments, *added]) if added else task)
    return dataclasses.replace(parsed, tasks=tasks)


def _taken(parsed: ParsedInstruction) -> list[tuple[int, int]]:
    """The words some argument or some task's verb holds."""
    spans = [(a.start, a.end) for t in parsed.tasks for a in t.arguments if 0 <= a.start < a.end]
    return spans + [(t.lu_start, t.lu_end) for t in parsed.tasks if 0 <= t.lu_start < t.lu_end]


def _region(tasks: Sequence[Task], k: int, length: int) -> tuple[int, int]:
    """From the end of task k's verb to the start of the next verb after it (or the end)."""
    start = tasks[k].lu_end if tasks[k].lu_end >= 0 else length
    after = [t.lu_start for t in tasks if t.lu_start >= start]
    return start, min(after, default=length)


#: Universal POS tags of words an argument may be made of (not "please", "thanks", punctuation)
_CONTENT = F.NOMINAL | {"VERB", "ADJ", "ADV"}


def _loose_content(doc, region: tuple[int, int], taken: list[tuple[int, int]]) -> bool:
    return any(doc[i].pos_ in _CONTENT and not any(s <= i < e for s, e in taken) for i in range(*region))


#: spaCy's tags of a wh-word that stands for what its clause is about ("whoever", "whatever")
_WH = frozenset({"WP", "WDT"})
#: spaCy's labels of a preposition hung on a verb, and of a clause a preposition takes
_VERB_PREPOSITION = frozenset({"prep", "dative"})
_CLAUSE_OBJECT = "pcomp"


def claim_clauses(parsed: ParsedInstruction, doc,
                  role_of: Callable[[int, int, Task], tuple[str, float] | None],
                  argument: Callable[[int, int, str, float], Argument]) -> ParsedInstruction:
    """Each task given a clause its verb's preposition takes, said of a wh-word and headed by another task's verb,
    with the preposition ("give the remote [to whoever is in the kitchen]", "go [to whoever is in the dining room]").

    The tagger makes the clause's copula a task (Being_located, "whoever" its Theme), and the extractor, which
    HuRIC taught no such clause (none of its commands has one), gave the verb's task none of its words: the robot
    gave the remote to the speaker and answered where Alice is, and "go" planned no move.  ``role_of`` gives the span's
    role for the task's frame (the role classifier's best), and the argument is added where the task has no
    argument of that role and none holding the preposition; the rules read the wh-word (rules/language.lp
    ``own_antecedent/1``).
    """
    verbs = {i for t in parsed.tasks for i in range(t.lu_start, t.lu_end) if t.lu_start >= 0}
    tasks = []
    for task in parsed.tasks:
        added = []
        for s, e in _clause_objects(doc, task, verbs):
            if any(a.start <= s < a.end for a in task.arguments):
                continue
            found = role_of(s, e, task)
            if found and found[0] not in {a.role for a in [*task.arguments, *added]}:
                added.append(argument(s, e, *found))
        tasks.append(dataclasses.replace(task, arguments=[*task.arguments, *added]) if added else task)
    return dataclasses.replace(parsed, tasks=tasks)


def _clause_objects(doc, task: Task, verbs: set[int]) -> list[tuple[int, int]]:
    """(start, end) of each preposition of the task's verb with the clause it takes, of another task's verb and
    said of a wh-word."""
    if task.lu_start < 0:
        return []
    out = []
    for i in range(task.lu_start, task.lu_end):
        for prep in doc[i].children:
            if prep.dep_ not in _VERB_PREPOSITION or prep.i < task.lu_end:
                continue
            for clause in prep.children:
                if (clause.dep_ == _CLAUSE_OBJECT and clause.i in verbs
                        and any(w.tag_ in _WH and w.dep_.startswith("nsubj") for w in clause.children)):
                    out.append((prep.i, clause.right_edge.i + 1))
    return out
