"""A simulated participant who knows what the instruction meant, for evaluations.

As in the paper: asked for a missing argument, it gives the gold argument's
words if the instruction does not already contain them, and says nothing
otherwise (it does not repeat itself to a robot that misheard); asked about a
task type, it says yes exactly when the suggestion is the intended task.
It never teaches composite tasks.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

from ..corpus import Command
from ..outcome import Outcome, Question
from ..tasks import Argument, Task
from .answers import answer_word, normalise

#: Question kinds about the task type, answered yes or no.
TASK_KINDS = ("confirm", "suggest", "clarify")


@dataclass
class SimulatedParticipant:
    """Callable as ``participant(question, outcome) -> reply or None``."""

    gold_tasks: Sequence[Task]
    #: Every exchange it took part in, as (question kind, reply), for the evaluation's counts.
    log: list[tuple[str, str | None]] = field(default_factory=list)

    @classmethod
    def from_command(cls, command: Command) -> "SimulatedParticipant":
        """The participant for a HuRIC command: its gold frames with their words."""
        tasks = [Task(frame=f.name, lexical_unit=command.span_text(f.lexical_unit), confidence=1.0,
                      arguments=[Argument(e.role, command.span_text(e.tokens)) for e in f.elements])
                 for f in command.frames]
        return cls(tasks)

    def __call__(self, question: Question, outcome: Outcome) -> str | None:
        reply = self._reply(question, outcome)
        self.log.append((question.kind, reply))
        return reply

    def _reply(self, question: Question, outcome: Outcome) -> str | None:
        gold = self._gold_for(question, outcome)
        if gold is None:
            return None
        if question.kind in TASK_KINDS:
            return answer_word("yes" if question.frame == gold.frame else "no")
        if question.kind == "missing" and question.role:
            return self._missing(gold, question.role, outcome.instruction)
        if question.kind == "which" and question.role:
            iri = gold.entities.get(question.role)
            return iri if iri and iri in question.candidates else None
        return None

    @staticmethod
    def _missing(gold: Task, role: str, instruction: str) -> str | None:
        arg = gold.argument(role)
        if arg is None or not arg.text:
            return None
        said = f" {normalise(instruction)} "
        return None if f" {normalise(arg.text)} " in said else arg.text

    def _gold_for(self, question: Question, outcome: Outcome) -> Task | None:
        """The gold task a question is about: same position and frame, else same frame, else same position."""
        golds = list(self.gold_tasks)
        if not golds:
            return None
        index = question.task if question.task is not None else 0
        if question.kind in TASK_KINDS:
            return golds[index] if index < len(golds) else golds[-1]
        frame = outcome.tasks[index].frame if index < len(outcome.tasks) else None
        if index < len(golds) and golds[index].frame == frame:
            return golds[index]
        same = [g for g in golds if g.frame == frame]
        if same:
            return same[0]
        return golds[index] if index < len(golds) else None
