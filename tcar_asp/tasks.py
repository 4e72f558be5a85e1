"""The parsed-task model that flows from the parser to the logic program and the dialogue.

A :class:`Task` is one frame instance found in an instruction, with its
arguments as spans of the instruction's tokens.  Its JSON form is the one of
CONTRACT.md section 3 (``frame``, ``lexical_unit``, ``confidence``,
``arguments``); ``entities`` are added once a world has grounded them.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence


@dataclass
class Argument:
    """A frame element: its role, its words, and the word that carries its meaning."""

    role: str
    text: str
    start: int = -1  # first token index in the instruction; -1 when supplied by dialogue
    end: int = -1  # one past the last token
    head: str = ""  # the semantic head ("mug" of "the red mug"), lower-cased lemma or word
    confidence: float = 1.0
    source: str = "instruction"  # "instruction", "dialogue" or "world"


@dataclass
class Task:
    """One task (frame instance) of an instruction."""

    frame: str
    lexical_unit: str
    confidence: float
    arguments: list[Argument] = field(default_factory=list)
    lu_start: int = -1
    lu_end: int = -1
    #: Other frame readings of the same lexical unit with their probabilities, best first.
    alternatives: list[tuple[str, float]] = field(default_factory=list)
    entities: dict[str, str] = field(default_factory=dict)

    def argument(self, role: str) -> Argument | None:
        return next((a for a in self.arguments if a.role == role), None)

    def with_ends(self, ends: Sequence[int | None], make: Callable[[int, int, str, float], Argument]) -> "Task":
        """The task with each argument ending where ``ends`` says (None: where it does), made again by ``make``
        (start, end, role, confidence); one left with no words is dropped.  The parser's steps after the
        taggers cut words off an argument's end so (a stranded preposition, the robot's name)."""
        args = []
        for arg, end in zip(self.arguments, ends):
            if end is None or end == arg.end:
                args.append(arg)
            elif end > arg.start:
                args.append(make(arg.start, end, arg.role, arg.confidence))
        return dataclasses.replace(self, arguments=args) if args != self.arguments else self

    def to_json(self) -> dict[str, Any]:
        return {
            "frame": self.frame,
            "lexical_unit": self.lexical_unit,
            "confidence": round(float(self.confidence), 4),
            "arguments": {a.role: a.text for a in self.arguments},
            "entities": dict(self.entities),
        }


@dataclass
class ParsedInstruction:
    """An instruction with its tokens and the tasks found in it, in the order spoken."""

    text: str
    tokens: list[str]
    tasks: list[Task]
    lemmas: list[str] = field(default_factory=list)
    #: each token's universal part of speech ("ADJ"), where the parser gave one (logic/facts.py attribute/4)
    tags: list[str] = field(default_factory=list)
    #: prepositional phrases (start, end, head token, marker words): where a thing's description may end
    phrases: list[tuple[int, int, int, str]] = field(default_factory=list)
    #: the words (start, end) of command verbs said alongside the tasks that evoke none, from the verb on
    #: (nlu/unattended.py)
    unattended: list[tuple[int, int]] = field(default_factory=list)
    #: (condition, conditioned): the token positions where the verbs of a task said as a condition and of the task
    #: it is the condition of start ("switch off the lamp if it is on": nlu/conditional.py)
    conditions: list[tuple[int, int]] = field(default_factory=list)
    #: the token positions where the verbs of tasks said as statements, not asked, start ("bring me my aspirin, it is
    #: in the drawer": nlu/stated.py)
    statements: list[int] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {"instruction": self.text, "tasks": [t.to_json() for t in self.tasks]}
