"""Verbs tagged as tasks that the instruction does not ask the robot to do.

People explain an instruction by what they are about to do, and ask about a
state in the words of the action that makes it: "i want to go to sleep turn
off the light" asks for one thing, the light; "check whether the lights are
switched off" asks for a check.  HuRIC annotates no Motion in the first and
no Change_operational_state in the second, but a tagger that has seen few
such sentences tags "go" and "switched" all the same, and the robot then looks
for a place called "sleep" or asks what to switch off.  The grammar says
whose action it is:

- the speaker's own: the verb is the open complement (xcomp) of a verb whose
  subject is the speaker, with no subject or object between them that would
  be the one who acts ("i want *you* to go", "i would like *you* to bring");
- a state: the verb is passive ("the lights are switched off");
- a reason: the verb heads a clause one of the catalogue's ``[reason]`` words marks ("switch off the lamp
  because it is on"): the clause says why the robot is asked, and asks nothing itself (it had been answered
  as a question, "Yes, the lamp is on.", and, asked of the world the switching leaves, "No, the lamp is not
  on."). HuRIC has no such clause.

Such a task is dropped when the instruction has another task; alone ("i want
to go to the kitchen", "the door is closed") it stays, and what the robot
makes of it is the user's to confirm.  The speaker's subject words come from
the catalogue (``[speaker]``).
"""

from __future__ import annotations

import dataclasses
from typing import Collection

from ..tasks import ParsedInstruction, Task
from .conditional import marked_by
from .features import SUBJECTS

#: dependency labels of an object of a verb's governor that controls it (its own subject: features.SUBJECTS)
_OBJECTS = ("dobj", "dative", "iobj")
#: dependency labels that make a verb passive
_PASSIVE = ("auxpass", "nsubjpass")


def drop_unasked(parsed: ParsedInstruction, doc, subjects: Collection[str],
                 reasons: frozenset[str] = frozenset()) -> ParsedInstruction:
    """The instruction without the tasks it does not ask for, if any other task is left."""
    unasked = [k for k, task in enumerate(parsed.tasks) if _unasked(doc, task, subjects, reasons)]
    if not unasked or len(unasked) == len(parsed.tasks):
        return parsed
    return dataclasses.replace(parsed, tasks=[t for k, t in enumerate(parsed.tasks) if k not in unasked])


def _unasked(doc, task: Task, subjects: Collection[str], reasons: frozenset[str]) -> bool:
    if not 0 <= task.lu_start < task.lu_end <= len(doc):
        return False
    verbs = doc[task.lu_start:task.lu_end]
    return any(_speakers(verb, subjects) or _passive(verb) or marked_by(verb, reasons) for verb in verbs)


def _speakers(verb, subjects: Collection[str]) -> bool:
    """Whether the verb is an xcomp of a verb whose subject, a speaker word, is the one who acts."""
    if verb.dep_ != "xcomp" or any(c.dep_ in SUBJECTS for c in verb.children):
        return False
    governor = verb.head
    if any(c.dep_ in _OBJECTS for c in governor.children):
        return False
    return any(c.dep_ in SUBJECTS and c.lower_ in subjects for c in governor.children)


def _passive(verb) -> bool:
    return any(c.dep_ in _PASSIVE for c in verb.children)
