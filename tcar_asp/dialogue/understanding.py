"""Settling the task type of uncertain tasks by asking, as the paper's dialogue strategy does.

For each task the parser is not sure of (confidence below the threshold, or
no task found at all) the robot asks one mandatory verification ("Is this
task similar to placing?"); if refused, it suggests the task types of T' one
by one; a suggestion the person does not understand is spelt out with the
instruction's own words; once T' is exhausted the robot may ask to be taught
the steps, and otherwise gives up (an expert is needed).

This class only keeps the state and words of that exchange; the conversation
parses replies that may be new instructions or taught steps, and the
evaluation drives it directly with a simulated participant.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence, TypeVar, Union

from .. import catalogue
from ..errors import TcarError
from ..outcome import Question
from ..tasks import Argument, ParsedInstruction
from .answers import Reply
from .strategy import TaskRanker, parser_distribution
from .templates import clarification, frame_name, say, section

T = TypeVar("T")

#: Which confident predictions at a verb no training frame has are verified: none, all, or only those whose
#: verb the predicted frame's catalogue lexical units do not list either (``TCAR_ASP_VERIFY_NEW_VERBS``).
NEW_VERB_POLICIES = ("off", "all", "unlisted")

#: Evidence for T' given as it is, or as a function computing it on first use (it costs a world program and
#: the corpus, and most instructions never ask for it).
Evidence = Union[T, Callable[[], T]]

#: What answering a question leads to (``Move.event``).
ASK, SETTLED, TEACH_STEPS, BEYOND = "ask", "settled", "teach_steps", "beyond"


@dataclass
class Move:
    """The result of one answer: ask the next question, go on with the frames settled, learn steps, or give up."""

    event: str
    question: Question | None = None
    steps_text: str = ""


@dataclass
class _State:
    task: int
    stage: str  # "confirm", "suggest", "clarify", "teach"
    frame: str | None
    remaining: list[str] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)
    suggested: bool = False  # whether T' has been computed


class TaskUnderstanding:
    """The task-type questions for one parsed instruction, one at a time."""

    def __init__(self, parsed: ParsedInstruction, argument_types: Evidence[Sequence[Argument]], ranker: TaskRanker,
                 threshold: float, phrase: Callable[[Argument], str] | None = None,
                 offer_teaching: bool | None = None,
                 suggester: Callable[[int, Sequence[str]], list[str]] | None = None,
                 roles: Evidence[Sequence[Mapping[str, float]] | None] = None,
                 verb_frames: Evidence[Mapping[str, float] | None] = None, verify_new_verbs: bool | str = False,
                 ruled_out: Mapping[int, Sequence[str]] | None = None):
        self.parsed = parsed
        self._evidence = {"argument_types": argument_types, "roles": roles, "verb_frames": verb_frames}
        #: Also verify confident predictions at a verb the training corpus never has as a lexical unit.
        self.verify_new_verbs = new_verb_policy(verify_new_verbs)
        self.ranker = ranker
        self.threshold = threshold
        self.phrase = phrase or (lambda a: a.text)
        #: Another ranking of task types (task index, excluded frames -> frames), e.g. the WordNet baseline.
        self.suggester = suggester
        self.offer_teaching = (bool(section("teaching").get("offer_after_suggestions", True))
                               if offer_teaching is None else offer_teaching)
        #: Task index -> frames the world ruled out: verify only these tasks, and never suggest those frames.
        self.ruled_out = {k: list(v) for k, v in (ruled_out or {}).items()}
        #: Task index -> the frame the person agreed to.
        self.settled: dict[int, str] = {}
        self._queue = sorted(self.ruled_out) if ruled_out is not None else self._uncertain()
        self._state: _State | None = None
        self.question: Question | None = None

    # --- the evidence T' is ranked by: computed when first asked for (most instructions need no T') ---

    def _get(self, name: str):
        value = self._evidence[name]
        if callable(value):
            value = self._evidence[name] = value()
        return value

    @property
    def argument_types(self) -> list[Argument]:
        """The argument-type predictor's spans (AT_P)."""
        return list(self._get("argument_types") or [])

    @property
    def roles(self) -> list[Mapping[str, float]] | None:
        """Role distribution per argument span (soft AT_P), when the parser gives them."""
        roles = self._get("roles")
        return list(roles) if roles is not None else None

    @property
    def verb_frames(self) -> dict[str, float]:
        """The parser's frame distribution at the verb when it found no task there."""
        return dict(self._get("verb_frames") or {})

    # --- the flow ---------------------------------------------------------------------------

    def _uncertain(self) -> list[int]:
        """Tasks to verify, in spoken order; with no task at all, one unknown task at index 0."""
        if not self.parsed.tasks:
            return [0]
        return [i for i, t in enumerate(self.parsed.tasks) if self._doubtful(t)]

    def _doubtful(self, task) -> bool:
        """Below the confidence threshold, or (``verify_new_verbs``) evoked by a verb no training frame has
        ("unlisted": and that the predicted frame's catalogue lexical units do not list either)."""
        if task.confidence < self.threshold:
            return not self._only_telling(task)
        lemmas = self.parsed.lemmas[task.lu_start:task.lu_end] if task.lu_start >= 0 else []
        if self.verify_new_verbs == "off" or not lemmas or not self.ranker.is_new_verb(lemmas):
            return False
        if possessive_reading(task.frame, lemmas):  # the catalogue's reading, not the parser's guess
            return False
        return self.verify_new_verbs == "all" or not listed_unit(task.frame, lemmas)

    def _only_telling(self, task) -> bool:
        """Whether the readings that carry most of the frames' probability (all but less than the
        threshold's share) only tell something from the world ("where is my phone?": telling where it is 0.39,
        whether it is in a category 0.24): a wrong guess among them acts on nothing, it answers
        another question, so it is not worth a verification first."""
        spread = frame_spread(task)
        known = catalogue.frames()
        telling = sum(p for frame, p in spread.items()
                      if frame in known and known[frame].kind == "informational")
        # a share of the frames' probability: the rest of the word's is that it evokes no task at all
        # ("where is alice": telling 0.43 of the frames' 0.50), which no reading acts on either
        total = sum(spread.values())
        return known.get(task.frame) is not None and known[task.frame].kind == "informational" \
            and total > 0 and telling / total >= 1 - self.threshold

    def start(self) -> Move:
        """The first question, or SETTLED when every task is certain enough."""
        return self._next_task()

    def accept_unasked(self) -> Move:
        """The pending verification taken as agreed, unasked (the conversation found every reading the
        question would choose among acting alike in the world), and the next move."""
        assert self._state is not None and self._state.stage == "confirm"
        return self._accept(self._state.frame)

    def _next_task(self) -> Move:
        if not self._queue:
            self._state, self.question = None, None
            return Move(SETTLED)
        index = self._queue.pop(0)
        frame = self.parsed.tasks[index].frame if index < len(self.parsed.tasks) else None
        self._state = _State(index, "confirm", frame, refused=list(self.ruled_out.get(index, [])))
        if frame is None:
            return self._suggest_next()
        return self._ask("confirm", frame)

    def teach(self, task: int = 0) -> Move:
        """Ask for the steps now (the person offered to teach in reply to some other question)."""
        if self._state is None:
            self._state = _State(task, "teach", None)
        return self._ask_steps()

    def answer(self, reply: Reply) -> Move:
        """Fold one classified reply in and say what happens next."""
        state = self._state
        if state is None:
            return Move(SETTLED)
        if state.stage == "teach":
            return self._teach_reply(reply)
        if reply.kind == "teach":
            return self._ask_steps()
        if reply.is_yes:
            return self._accept(state.frame)
        if reply.kind == "not_understood" and state.stage != "clarify":
            return self._clarify()
        if reply.is_no or reply.kind == "not_understood":
            if state.frame:
                state.refused.append(state.frame)
            return self._suggest_next()
        return self._again()

    # --- moves ------------------------------------------------------------------------------

    def _accept(self, frame: str | None) -> Move:
        assert self._state is not None and frame
        self.settled[self._state.task] = frame
        return self._next_task()

    def _suggest_next(self) -> Move:
        state = self._state
        assert state is not None
        if not state.suggested:
            state.remaining = (self.suggester(state.task, list(state.refused)) if self.suggester else
                               [r.frame for r in self.suggestions(state.task, exclude=state.refused)])
            state.suggested = True
        state.remaining = [f for f in state.remaining if f not in state.refused]
        if not state.remaining:
            return self._ask_steps() if self.offer_teaching else Move(BEYOND)
        frame = state.remaining.pop(0)
        state.frame, state.stage = frame, "suggest"
        return self._ask("suggest", frame)

    def suggestions(self, task: int, exclude: Sequence[str] = ()):
        """T' for one task: the argument types' ranking mixed with the parser's frame distribution."""
        at_p = {a.role for a in self.argument_types}
        dist: dict[str, float] = dict(self.verb_frames)
        if task < len(self.parsed.tasks):
            t = self.parsed.tasks[task]
            dist = parser_distribution(t.frame, t.confidence, t.alternatives)
        return self.ranker.rank(at_p, exclude=exclude, parser=dist, soft=self.roles)

    def _clarify(self) -> Move:
        state = self._state
        assert state is not None and state.frame
        state.stage = "clarify"
        text = clarification(state.frame, self.slot_values())
        self.question = Question("clarify", text, task=state.task, frame=state.frame)
        return Move(ASK, self.question)

    def _ask_steps(self) -> Move:
        state = self._state
        assert state is not None
        state.stage, state.frame = "teach", None
        text = say("teaching", "ask_steps", request=self.parsed.text.strip().rstrip(".!?"))
        self.question = Question("teach", text, task=state.task)
        return Move(ASK, self.question)

    def _teach_reply(self, reply: Reply) -> Move:
        if reply.is_no or reply.kind == "empty":
            return Move(BEYOND)
        if reply.kind in ("not_understood", "teach") or (reply.is_yes and not reply.phrase):
            return self._again()
        return Move(TEACH_STEPS, steps_text=reply.phrase if reply.is_yes else reply.text)

    def _again(self) -> Move:
        """Re-ask the pending question, saying the reply was not understood (it counts as a new question)."""
        assert self.question is not None
        q = self.question
        self.question = Question(q.kind, f"{say('task_questions', 'again')} {q.text}", task=q.task,
                                 role=q.role, frame=q.frame, candidates=list(q.candidates))
        return Move(ASK, self.question)

    def _ask(self, kind: str, frame: str) -> Move:
        assert self._state is not None
        self.question = Question(kind, say("task_questions", kind, name=frame_name(frame)),
                                 task=self._state.task, frame=frame)
        return Move(ASK, self.question)

    # --- words for the templates -----------------------------------------------------------------

    def slot_values(self) -> Mapping[str, str]:
        """Role -> words for the clarification templates: the argument-type predictor's, then the parser's."""
        values: dict[str, str] = {}
        state = self._state
        task_args = (self.parsed.tasks[state.task].arguments
                     if state is not None and state.task < len(self.parsed.tasks) else [])
        for arg in list(self.argument_types) + list(task_args):
            values.setdefault(arg.role, self.phrase(arg))
        return values


def frame_spread(task) -> dict[str, float]:
    """A task's frame and its alternatives with their probabilities."""
    spread = dict(task.alternatives)
    spread[task.frame] = max(task.confidence, spread.get(task.frame, 0.0))
    return spread


def plausible_readings(task, threshold: float) -> list[str]:
    """The frames of a task's reading and its alternatives that carry all of their probability but less than
    the threshold's share, most probable first: those a verification would choose among.

    A share of the frames' probability: the rest of the word's is that it evokes no task at all ("where is
    alice": telling 0.43 of the frames' 0.50), which a verification does not choose either.
    """
    spread = frame_spread(task)
    total = sum(spread.values())
    out, carried = [], 0.0
    for frame, p in sorted(spread.items(), key=lambda kv: (-kv[1], kv[0])):
        if total <= 0 or carried / total >= 1 - threshold:
            break
        out.append(frame)
        carried += p
    return out


def new_verb_policy(value: bool | str) -> str:
    """One of NEW_VERB_POLICIES from a policy name or a flag (True: "all", False: "off")."""
    if isinstance(value, bool):
        return "all" if value else "off"
    if value not in NEW_VERB_POLICIES:
        raise TcarError(f"verify new verbs: {value!r} is none of {', '.join(NEW_VERB_POLICIES)}")
    return value


def possessive_reading(frame: str | None, lemmas: Sequence[str]) -> bool:
    """Whether a task is the catalogue's reading of a question of what someone has (``[possession]``: "if you
    have the mug", nlu/possessed.py), whose verb HuRIC never has."""
    found = catalogue.possession()
    return found is not None and frame == found.frame and " ".join(lemmas).lower() in found.verbs


def listed_unit(frame: str | None, lemmas: Sequence[str]) -> bool:
    """Whether the catalogue lists these lemmas among the frame's lexical units (frames/catalogue.toml)."""
    info = catalogue.frames().get(frame or "")
    return info is not None and " ".join(lemmas).lower() in {u.lower() for u in info.lexical_units}
