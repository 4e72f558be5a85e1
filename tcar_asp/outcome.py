"""What one run of tcar-asp produces: status, tasks, dialogue, plan, answer, question, explanation.

Shared by the logic program (which decides the status), the dialogue (which
asks and folds answers back in) and the command line (which prints it as the
JSON of CONTRACT.md section 3 and exits with section 4's status).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .errors import STATUS_EXIT
from .tasks import Task

STATUSES = tuple(STATUS_EXIT)


@dataclass
class Question:
    """A pending question and what it is about, so an answer can be folded back in.

    ``kind`` is one of ``missing`` (a required frame element nobody gave),
    ``which`` (a referent matching several individuals; ``candidates`` are
    their IRIs), ``confirm`` (verify a low-confidence task type), ``suggest``
    (is this task similar to ``frame``?), ``clarify`` (a suggestion spelt out),
    ``teach`` (ask for the steps of an unknown composite task).
    """

    kind: str
    text: str
    task: int | None = None  # index into Outcome.tasks
    role: str | None = None
    frame: str | None = None
    candidates: list[str] = field(default_factory=list)
    #: the word a ``which`` question asks about ("Which {head} do you mean"): the argument's head, or the
    #: words a pronoun's antecedent was said with
    head: str = ""
    #: how the rules name the individuals the question may mention ([names] classes: person, speaker, self)
    name_classes: dict[str, str] = field(default_factory=dict)


@dataclass
class Step:
    action: str
    args: list[str]

    def to_json(self) -> dict[str, Any]:
        return {"action": self.action, "args": list(self.args)}


@dataclass
class Hints:
    """What the dialogue has learnt, handed back to the logic program on the next solve.

    Keys are (task index, role).  ``arguments`` are words the human supplied,
    ``referents`` individuals the human chose, ``frames`` task types the
    human confirmed or chose.  ``earlier`` are the individuals the conversation's instruction before
    this one was about, the latest first: a pronoun with no antecedent in this instruction may
    take one of them up ("bring me a mug", then "put it on the table").
    """

    arguments: dict[tuple[int, str], str] = field(default_factory=dict)
    referents: dict[tuple[int, str], str] = field(default_factory=dict)
    frames: dict[int, str] = field(default_factory=dict)
    earlier: tuple[str, ...] = ()
    #: Where the things the conversation's last plan moved had been, as (thing, holder): "put it back" after "take
    #: the book" is where the book was before that.
    moved: tuple[tuple[str, str], ...] = ()
    #: The tasks an earlier stage of the same solve planned, whose goals hold in the world it is given: a question
    #: said after them is asked of the world as they leave it (logic/solver.py ``_staged``), and they are not
    #: planned again.
    done_before: frozenset[int] = frozenset()
    #: Task -> the run of tasks copied together for one individual (logic/solver.py ``one_task_each``): a condition
    #: and the task it conditions copied so ("if the door is closed, open it") go with their own copy only.
    copy_groups: dict[int, int] = field(default_factory=dict)


@dataclass
class Outcome:
    instruction: str
    status: str
    tasks: list[Task] = field(default_factory=list)
    dialogue: list[dict[str, str]] = field(default_factory=list)
    plan: list[Step] = field(default_factory=list)
    answer: str | None = None
    question: Question | None = None
    explanation: str | None = None
    #: Things the robot tells the user on the way (Algorithm 1 corrections, inferred arguments).
    notes: list[str] = field(default_factory=list)
    #: The fluents true after the plan, as (name, args) pairs, for ``--commit``.
    final_state: list[tuple[str, tuple[str, ...]]] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        return STATUS_EXIT[self.status]

    def to_json(self) -> dict[str, Any]:
        return {
            "instruction": self.instruction,
            "status": self.status,
            "tasks": [t.to_json() for t in self.tasks],
            "dialogue": list(self.dialogue),
            "plan": [s.to_json() for s in self.plan],
            "answer": self.answer,
            "question": self.question.text if self.question else None,
            "explanation": self.explanation,
            "notes": list(self.notes),
        }
