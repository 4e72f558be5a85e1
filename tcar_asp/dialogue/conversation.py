"""The conversation: one instruction, turn by turn, until there is a plan, an answer or nothing to do.

A robot's software drives it one turn at a time::

    conv = Conversation(load_world("house.ttl"))
    out = conv.start("put it on the bookshelf")
    while out.status == "needs_input":
        out = conv.reply(ask_the_person(out.question.text))

The robot asks only what neither the instruction nor the world fixes: the
task type when the parser is unsure (the paper's strategy, in
:mod:`.understanding`), then whatever the logic program says it lacks (a
missing frame element, or which of several individuals).  A reply may be a
yes or no, words for the element, a new instruction (which starts over) or
the steps of a task it was taught.  When a plan is found the world is
changed as the plan leaves it (the robot is assumed to carry it out), so the
next instruction starts from there.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os
from typing import Callable, Protocol, Sequence

from .. import catalogue
from ..errors import InputError, TcarError
from ..kb.world import World, load_world
from ..logic.solver import SolveOptions, one_task_each, solve_run
from ..outcome import Hints, Outcome, Question
from ..tasks import Argument, ParsedInstruction, Task
from . import evidence, referents
from .answers import Reply, classify, courtesy, means_every
from .strategy import TaskRanker, default_ranker
from .taught import Composite, TaughtTasks
from .templates import say, section
from .understanding import (ASK, BEYOND, NEW_VERB_POLICIES, SETTLED, TEACH_STEPS, Move, TaskUnderstanding,
                            new_verb_policy, plausible_readings)

#: Below this confidence a task type is verified with the person (``TCAR_ASP_CONFIDENCE_THRESHOLD``).
#: Chosen with ``tcar-asp eval dialogue --validate 3``: at 0.4 about 1% of the right predictions of
#: held-out HuRIC commands are verified for nothing (0.6: 3%, 0.9: 18%); wrong predictions mostly
#: come with high confidence, so a higher threshold buys few caught errors for many needless questions.
DEFAULT_CONFIDENCE_THRESHOLD = 0.4
#: Verify a confident prediction when its verb is no lexical unit of the training corpus, as the paper's
#: strategy verifies every prediction at a novel verb: the parser guessed the verb's frame from the words
#: around it (``TCAR_ASP_VERIFY_NEW_VERBS``: off/0, all/1, or unlisted: only when the predicted frame's
#: catalogue lexical units do not list the verb either).  On held-out HuRIC commands (``--validate 3``,
#: 3 folds) at the 0.4 threshold, "all" catches 0.188 of the wrong predictions against 0.125 for the
#: threshold alone or "unlisted", for 1.9% of the right ones verified for nothing against 0.4%.
DEFAULT_VERIFY_NEW_VERBS = "all"
#: A reply parsed as a task at least this sure is a new instruction (``TCAR_ASP_NEW_INSTRUCTION_CONFIDENCE``).
DEFAULT_NEW_INSTRUCTION_CONFIDENCE = 0.8
#: How often a question is repeated after replies that do not answer it before the robot stops asking.
MAX_REPEATS = 2
#: Question kinds of the task-type strategy (the rest come from the logic program).
TASK_KINDS = ("confirm", "suggest", "clarify", "teach")

#: Another ranking of task types for a parsed instruction: (task index, refused frames) -> frames.
Suggester = Callable[[ParsedInstruction], Callable[[int, Sequence[str]], list[str]]]

#: Someone who answers questions: ``(question, outcome so far) -> reply``, None when they say nothing.
Answerer = Callable[[Question, Outcome], "str | None"]


class ParserLike(Protocol):
    def parse(self, text: str) -> ParsedInstruction: ...

    def argument_types(self, text: str) -> list[Argument]: ...


def _setting(name: str, default: float) -> float:
    """A confidence bound from the environment; NaN is refused, since no confidence compares with it
    and "nan" would silently switch the check off."""
    raw = os.environ.get(name)
    if not raw:
        return default
    try:
        value = float(raw)
    except ValueError:
        value = math.nan
    if math.isnan(value):
        raise TcarError(f"{name}={raw!r}: not a number")
    return value


def confidence_threshold() -> float:
    return _setting("TCAR_ASP_CONFIDENCE_THRESHOLD", DEFAULT_CONFIDENCE_THRESHOLD)


def verify_new_verbs_setting() -> str:
    """Which confident predictions at a verb no training frame has are verified all the same
    (understanding.NEW_VERB_POLICIES; ``TCAR_ASP_VERIFY_NEW_VERBS``: off/0, all/1 or unlisted)."""
    raw = os.environ.get("TCAR_ASP_VERIFY_NEW_VERBS", "").strip().lower()
    if not raw:
        return new_verb_policy(DEFAULT_VERIFY_NEW_VERBS)
    try:  # the flag it was before: a number, 0 for off ("nan" is none, and no policy either)
        flag = float(raw)
        value = raw if math.isnan(flag) else "all" if flag else "off"
    except ValueError:
        value = raw
    if value not in NEW_VERB_POLICIES:
        raise TcarError(f"TCAR_ASP_VERIFY_NEW_VERBS={raw!r}: not one of 0, 1, {', '.join(NEW_VERB_POLICIES)}")
    return value


def new_instruction_confidence() -> float:
    return _setting("TCAR_ASP_NEW_INSTRUCTION_CONFIDENCE", DEFAULT_NEW_INSTRUCTION_CONFIDENCE)


# --- words of the instruction, as the templates want them --------------------------------------

def _analysis(text: str):
    from ..nlu.pipeline import doc_from_text

    return doc_from_text(text.strip())[0]


def phrase_function(parsed: ParsedInstruction) -> Callable[[Argument], str]:
    """Argument -> its words without a leading preposition ("to the bowl" -> "the bowl").

    The clarification templates put their own preposition before a slot;
    which tokens are prepositions the spaCy analysis says, not a word list.
    """
    doc = _analysis(parsed.text) if parsed.text.strip() else None

    def phrase(arg: Argument) -> str:
        if doc is None or not (0 <= arg.start < arg.end <= len(doc)):
            return arg.text
        start = arg.start
        while start < arg.end - 1 and doc[start].pos_ == "ADP":
            start += 1
        return " ".join(parsed.tokens[start:arg.end]) if len(parsed.tokens) >= arg.end else arg.text

    return phrase


def understanding_for(parser: ParserLike, parsed: ParsedInstruction, ranker: TaskRanker | None = None,
                      threshold: float | None = None, suggester: Suggester | None = None,
                      verify_new_verbs: bool | str | None = None,
                      ruled_out: dict[int, list[str]] | None = None, world: World | None = None) -> TaskUnderstanding:
    """The task-type dialogue for one parsed instruction (shared by the conversation and the evaluation).

    ``suggester`` replaces tcar's ranking by another (parsed instruction -> ranking), e.g. WordNet's;
    ``ruled_out`` (task -> frames the world ruled out) verifies only those tasks, without those frames;
    ``world`` says which words name a person (the default world's when None), evidence for T'.
    """
    text = parsed.text.strip()
    doc = functools.cache(lambda: _analysis(text))  # analysed once, when the first evidence needs it

    def roles():
        return evidence.role_distributions(parser, text, doc(), persons=evidence.Persons.of(world))

    def verb_frames():
        return evidence.frames_at(parser, text, _first_verb(doc()), doc())

    return TaskUnderstanding(parsed, (lambda: parser.argument_types(parsed.text)) if text else [],
                             ranker or default_ranker(),
                             confidence_threshold() if threshold is None else threshold,
                             phrase=phrase_function(parsed),
                             suggester=suggester(parsed) if suggester is not None else None,
                             roles=roles if text else None,
                             verb_frames=verb_frames if text and not parsed.tasks else None,
                             verify_new_verbs=(verify_new_verbs_setting() if verify_new_verbs is None
                                               else verify_new_verbs),
                             ruled_out=ruled_out)


def reframe(parser: ParserLike, parsed: ParsedInstruction, settled: dict[int, str],
            ranker: TaskRanker | None = None) -> ParsedInstruction:
    """The instruction with the task types the person settled, arguments read again for the new type.

    A task's frame elements depend on its type ("put on the tv" has a Device
    and an Operational_state as switching, a Theme as placing), so they are
    extracted again with the settled type; with no task at all (a verb the
    parser did not recognise) one is made from the first verb.
    """
    ranker = ranker or default_ranker()
    tasks = list(parsed.tasks)
    doc = None
    for index, frame in sorted(settled.items()):
        old = tasks[index] if index < len(tasks) else None
        if old is not None and old.frame == frame:
            continue
        doc = doc if doc is not None else _analysis(parsed.text)
        lu = (old.lu_start, old.lu_end) if old is not None and old.lu_start >= 0 else _first_verb(doc)
        args = _arguments_for(parser, parsed, doc, lu, frame, [(t.lu_start, t.lu_end) for t in tasks], ranker)
        confidence = dict(old.alternatives).get(frame, 0.0) if old is not None else 0.0
        new = Task(frame=frame, lexical_unit=" ".join(parsed.tokens[lu[0]:lu[1]]), confidence=confidence,
                   arguments=args, lu_start=lu[0], lu_end=lu[1],
                   alternatives=[(f, p) for f, p in (old.alternatives if old else []) if f != frame])
        if index < len(tasks):
            tasks[index] = new
        else:
            tasks.append(new)
    return dataclasses.replace(parsed, tasks=tasks)


def _first_verb(doc) -> tuple[int, int]:
    verbs = [t.i for t in doc if t.pos_ == "VERB"] if doc is not None else []
    return (verbs[0], verbs[0] + 1) if verbs else (0, 1)


def _arguments_for(parser, parsed, doc, lu, frame, lus, ranker) -> list[Argument]:
    """Frame elements for a settled type: the argument extractor given that type, else the type-free spans."""
    extract = getattr(parser, "arguments", None)
    out: list[Argument] = []
    if callable(extract) and doc is not None:
        for start, end, role, p in extract(doc, lu, frame, [x for x in lus if x[0] >= 0] or [lu]):
            out.append(Argument(role, " ".join(parsed.tokens[start:end]), start, end,
                                _head(doc, start, end, parsed), round(p, 4)))
    if not out:
        allowed = ranker.roles_of(frame)
        out = [a for a in parser.argument_types(parsed.text) if a.role in allowed]
    return out


def _head(doc, start: int, end: int, parsed: ParsedInstruction) -> str:
    from ..nlu.features import semantic_head

    return parsed.tokens[semantic_head(doc, start, end)].lower()


# --- the conversation ------------------------------------------------------------------------------

def _tag(tags: Sequence[str], i: int) -> str:
    """The part of speech at position i, "" where the parse has none."""
    return tags[i] if 0 <= i < len(tags) else ""


class Conversation:
    """One instruction at a time; ``start`` then ``reply`` while ``outcome.status`` is ``needs_input``.

    ``world`` is changed in place by every plan (pass ``world.copy()`` to
    keep yours); ``parser`` defaults to the cached parser; ``threshold`` is
    the confidence below which a task type is verified.
    """

    def __init__(self, world: World | None = None, parser: ParserLike | None = None, *,
                 threshold: float | None = None, options: SolveOptions | None = None,
                 taught: TaughtTasks | None = None, ranker: TaskRanker | None = None,
                 execute: bool = True, suggester: Suggester | None = None,
                 verify_new_verbs: bool | str | None = None):
        self.world = world if world is not None else load_world(None)
        if parser is None:
            from ..nlu.parser import Parser

            parser = Parser.load(progress=False)
        self.parser = parser
        self.threshold = confidence_threshold() if threshold is None else threshold
        self.options = options or SolveOptions()
        self.taught = taught or TaughtTasks()
        self.ranker = ranker or default_ranker()
        self.execute = execute
        self.suggester = suggester
        self.verify_new_verbs = verify_new_verbs
        self.outcome: Outcome | None = None
        #: What the last instruction carried out or answered was about (Hints.earlier), for the next one.
        self._earlier: tuple[str, ...] = ()
        #: Where what the last plan moved had been (Hints.moved), for the next instruction.
        self._moved: tuple[tuple[str, str], ...] = ()
        self._reset("")

    # --- public turns ---------------------------------------------------------------------

    def start(self, instruction: str) -> Outcome:
        """Take a new instruction (any pending question is dropped)."""
        text = (instruction or "").strip()
        if not text:
            raise InputError("empty instruction")
        polite = courtesy(text)
        if polite is not None:  # "thanks": answered, and what came before stays what later words refer to
            if self.question is not None:
                self._reset(text)
            self.outcome = Outcome(text, "answered", answer=polite)
            return self.outcome
        if self._teaches_the_refused(text):
            self._dialogue.append({"robot": self.outcome.explanation or "", "human": text})
            return self._after(self._teaching().teach(0))
        elided = self._elided(text)
        self._reset(elided)
        if elided != text:
            self._notes.append(say("task_questions", "elided", request=elided))
        return self._begin(elided)

    def _elided(self, text: str) -> str:
        """"and the book" after "take the mug": the last task carried out again, the words said now in place of
        its argument of the role they take after its verb ("take the book"; "bring me the book" after "bring me
        the mug"; "where is the remote" after "where is the book"); so too a correction, words said after "no"
        or a word standing for a noun ("the red one" after "bring me the mug": "bring me the red mug"); the text
        itself when it is neither (frames/catalogue.toml, frames/questions.toml [replies]) or has a task of its
        own."""
        rest, last = _continuation(text), self._last_task()
        if rest is None or last is None or self.parser.parse(rest).tasks:
            return text
        task, tokens, tags = last
        said = sorted((a for a in task.arguments if a.start >= 0), key=lambda a: a.start)
        first = min([task.lu_start] + [a.start for a in said])
        end = max([task.lu_end] + [a.end for a in said])
        prefix = tokens[first:task.lu_end]
        trial = self.parser.parse(" ".join(prefix + [rest]))
        at = len(prefix)
        role = next((a.role for t in trial.tasks for a in t.arguments if a.start <= at < a.end), None)
        if role is None:
            return text
        replaced = next((a for a in said if a.role == role and a.start >= task.lu_end), None)
        if replaced is None:
            return " ".join(tokens[first:end] + [rest])
        rest = _standing_for(rest, replaced.head)
        start = replaced.start
        if _tag(tags, start) == "ADP" and _tag(trial.tags, at) != "ADP":
            start += 1  # "and the bedroom" after "go to the kitchen": "go to the bedroom"
        return " ".join(tokens[first:start] + [rest] + tokens[replaced.end:end])

    def _last_task(self) -> tuple[Task, list[str], list[str]] | None:
        """The last task of the last instruction, if it was carried out or answered, and that instruction's words
        and their parts of speech."""
        out, parsed = self.outcome, self._parsed
        if out is None or out.status not in ("planned", "answered") or parsed is None or not parsed.tasks:
            return None
        task = parsed.tasks[-1]
        return (task, list(parsed.tokens), list(parsed.tags)) if 0 <= task.lu_start < task.lu_end else None

    def _teaches_the_refused(self, text: str) -> bool:
        """"Let me teach you" right after a refusal: the robot did not know the request as meant, so the
        person teaches that request (its steps are asked for) instead of starting a new one."""
        out = self.outcome
        if out is None or out.status not in ("infeasible", "not_understood") or self._composite is not None:
            return False
        reply = classify(text)
        return reply.kind == "teach" and not reply.phrase

    def reply(self, text: str) -> Outcome:
        """Answer the pending question."""
        question = self.question
        if question is None:
            raise InputError("no question is pending; start a new instruction")
        self._dialogue.append({"robot": question.text, "human": text})
        reply = classify(text)
        if reply.kind == "cancel":  # "never mind": the request is withdrawn, nothing is done
            request = self._request.rstrip(".!?")
            return self._finish(Outcome(self._request, "not_understood", tasks=self._tasks(),
                                        explanation=say("task_questions", "cancelled", request=request)))
        if question.kind != "teach" and self._is_new_instruction(text, reply):
            dialogue = self._dialogue
            self._reset(text.strip())  # the remarks, hints and parse of the dropped instruction go with it
            self._dialogue = dialogue
            self._notes.append(say("task_questions", "restart"))
            return self._begin(self._request)
        if question.kind in TASK_KINDS:
            return self._after(self._understanding.answer(reply))
        if reply.kind == "teach":
            return self._after(self._teaching().teach(question.task or 0))
        if question.kind == "which":
            return self._which_reply(question, reply)
        return self._missing_reply(question, reply)

    @property
    def question(self) -> Question | None:
        """The pending question, if any."""
        out = self.outcome
        return out.question if out is not None and out.status == "needs_input" else None

    @property
    def stuck(self) -> bool:
        """Whether the pending question was repeated MAX_REPEATS times without an answer."""
        return self._repeats > MAX_REPEATS

    def run(self, instruction: str, answer: Answerer) -> Outcome:
        """Start and keep asking ``answer`` until it says nothing, no question is left, or it is stuck."""
        out = self.start(instruction)
        while out.status == "needs_input" and out.question is not None and not self.stuck:
            text = answer(out.question, out)
            if text is None:
                break
            out = self.reply(text)
        return out

    # --- the steps ---------------------------------------------------------------------

    def _reset(self, request: str) -> None:
        self._request = request
        self._dialogue: list[dict[str, str]] = []
        self._notes: list[str] = []
        self._hints = Hints(earlier=self._earlier, moved=self._moved)
        self._parsed: ParsedInstruction | None = None
        self._understanding: TaskUnderstanding | None = None
        #: Tasks whose type was settled without asking (_readings_alike).
        self._unasked: set[int] = set()
        self._composite: Composite | None = None
        self._repeats = 0

    def _begin(self, text: str) -> Outcome:
        """Parse (a taught composite's steps instead of its name) and settle uncertain task types."""
        composite = self.taught.lookup(text)
        if composite is not None:
            return self._run_composite(composite)
        self._parsed = self.parser.parse(text)
        self._understanding = understanding_for(self.parser, self._parsed, self.ranker, self.threshold,
                                                self.suggester, self.verify_new_verbs, world=self.world)
        move = self._understanding.start()
        if move.event == ASK and self._parsed.tasks:
            answered = self._answered_as_parsed()
            if answered is not None:
                return answered
        while move.event == ASK and self._readings_alike(move.question):
            self._unasked.add(move.question.task)
            move = self._understanding.accept_unasked()
        return self._after(move)

    def _readings_alike(self, question: Question) -> bool:
        """Whether the readings a verification of the parser's guess would choose among all do the same in the
        world: the same plan leaving the same state, or the same answer ("take the remote and give it to
        alice": giving at 0.35, bringing 0.14; either hands Alice the remote).  The person's answer could then
        change nothing the robot does, so it is not asked.  A single reading is still verified (the doubt is
        then whether the words are that task at all), as is a guess at a verb the training data lacks.
        """
        assert self._parsed is not None and self._understanding is not None
        k = question.task
        if question.kind != "confirm" or k is None or k >= len(self._parsed.tasks):
            return False
        task = self._parsed.tasks[k]
        readings = plausible_readings(task, self.threshold)
        if task.confidence >= self.threshold or question.frame != task.frame or len(readings) < 2:
            return False
        seen = set()
        for frame in readings:
            settled = {**self._understanding.settled, k: frame}
            hints = dataclasses.replace(self._hints, frames={**self._hints.frames, **settled})
            out, _ = solve_run(reframe(self.parser, self._parsed, settled, self.ranker), self.world, hints,
                               self.options)
            if out.status not in ("planned", "answered"):
                return False
            seen.add((out.status, tuple((s.action, *s.args) for s in out.plan), tuple(sorted(out.final_state)),
                      out.answer))
        return len(seen) == 1

    def _answered_as_parsed(self) -> Outcome | None:
        """The instruction's answer, where the world reads it as a question it can answer whatever the parser's
        doubtful frames ("where did i leave my keys": releasing at 0.38, but a where-question for the rules
        whatever its verb, rules/world.lp where_asked/3); None otherwise.

        An answer acts on nothing, so a verification of the parser's guess first, as the paper does for any
        low-confidence prediction, would only ask about a reading the world did not take (the reason
        TaskUnderstanding does not verify a guess among telling frames only).  Where the rules find no
        answer of their own, the guess is verified as before.
        """
        out, run = solve_run(self._parsed, self.world, self._hints, self.options)
        if out.status != "answered" or not run.answered:
            return None
        self._parsed, self._hints, self._understanding = run.parsed, run.hints, None
        return self._finish(out)

    def _run_composite(self, composite: Composite) -> Outcome:
        """A taught task: its steps as one instruction, their task types as confirmed when taught."""
        self._composite = composite
        self._notes.append(say("teaching", "known", request=composite.name, steps=_joined(composite.steps)))
        self._parsed = self.parser.parse(composite.text)
        if len(composite.frames) == len(self._parsed.tasks):
            settled = dict(enumerate(composite.frames))
            self._parsed = reframe(self.parser, self._parsed, settled, self.ranker)
            self._hints.frames.update(settled)
        self._understanding = None
        return self._solve()

    def _after(self, move: Move) -> Outcome:
        if move.event == ASK:
            return self._ask(move.question)
        if move.event == BEYOND:
            request = self._request.rstrip(".!?")
            return self._finish(Outcome(self._request, "not_understood", tasks=self._tasks(),
                                        explanation=say("task_questions", "beyond", request=request)))
        if move.event == TEACH_STEPS:
            return self._learn(move.steps_text)
        assert move.event == SETTLED and self._understanding is not None and self._parsed is not None
        settled = self._understanding.settled
        if set(settled) - self._unasked:
            self._notes.append(say("task_questions", "understood"))
            self._parsed = reframe(self.parser, self._parsed, settled, self.ranker)
            self._hints.frames.update(settled)
        return self._solve()

    def _learn(self, steps_text: str) -> Outcome:
        """Remember the steps of an unknown task under the request's words, then do them."""
        steps = self.parser.parse(steps_text)
        if not steps.tasks:
            question = self._understanding.question if self._understanding else None
            if question is None:
                raise TcarError("internal error: steps without a teaching question")
            again = Question("teach", f"{say('teaching', 'steps_not_understood')} {question.text}",
                             task=question.task)
            self._understanding.question = again
            return self._ask(again)
        composite = self.taught.remember(self._request, steps_text, steps.tasks)
        self._notes.append(say("teaching", "learned", request=composite.name, steps=_joined(composite.steps)))
        self._composite, self._parsed, self._understanding = composite, steps, None
        self._hints = Hints(frames={k: t.frame for k, t in enumerate(steps.tasks)})
        return self._solve()

    def _solve(self) -> Outcome:
        assert self._parsed is not None
        self._repeats = 0
        out, run = solve_run(self._parsed, self.world, self._hints, self.options)
        # the instruction as solved: a task meant for each of several individuals ("close all the doors") is
        # one task per individual there, and a later answer is about one of those
        self._parsed, self._hints = run.parsed, run.hints
        doubtful = self._doubtful_reading(out)
        if doubtful is not None:
            return self._verify_reading(doubtful, out)
        if out.status == "needs_input" and out.question is not None:
            question = self._described(out.question)
            return self._finish(dataclasses.replace(out, question=question))
        if out.status == "planned" and self.execute and out.final_state:
            self._moved = _moved(self.world.fluents(), out.final_state)
            self.world.apply_state(out.final_state)
        return self._finish(out)

    def _doubtful_reading(self, out: Outcome) -> int | None:
        """A task the world read otherwise than the parser, as a frame the parser gave little weight that
        still needs a question: the world ruled the parser's frame out without confirming its own choice.

        Its question would be about a frame element of a guess the person may not mean, so the guess is
        verified first, as the paper verifies any low-confidence prediction.
        """
        question, parsed = out.question, self._parsed
        if out.status != "needs_input" or question is None or question.task is None or parsed is None:
            return None
        k = question.task
        if k in self._hints.frames or k >= len(parsed.tasks) or k >= len(out.tasks):
            return None
        old, frame = parsed.tasks[k], out.tasks[k].frame
        if frame == old.frame or _reading_confidence(old, frame) >= self.threshold:
            return None
        return k

    def _verify_reading(self, k: int, out: Outcome) -> Outcome:
        """The task-type dialogue for task ``k`` as the world read it, the parser's ruled-out frame never suggested."""
        assert self._parsed is not None
        old, frame = self._parsed.tasks[k], out.tasks[k].frame
        task = dataclasses.replace(old, frame=frame, confidence=_reading_confidence(old, frame),
                                   alternatives=[(f, p) for f, p in old.alternatives if f != frame]
                                   + [(old.frame, old.confidence)])
        tasks = list(self._parsed.tasks)
        tasks[k] = task
        # the understanding asks about the world's reading; the parse itself stays as it was, so the
        # frame settled is read again with its own arguments (reframe)
        as_read = dataclasses.replace(self._parsed, tasks=tasks)
        self._understanding = understanding_for(self.parser, as_read, self.ranker, self.threshold,
                                                self.suggester, self.verify_new_verbs,
                                                ruled_out={k: [old.frame]}, world=self.world)
        return self._after(self._understanding.start())

    def _described(self, question: Question) -> Question:
        """A [which] question names its candidates with where they are, so they can be told apart."""
        if question.kind != "which" or len(question.candidates) < 2:
            return question
        text = referents.which_question(self.world, question.head or question.role or "", question.candidates,
                                        question.name_classes)
        return dataclasses.replace(question, text=text)

    # --- replies to the logic program's questions ------------------------------------------

    def _missing_reply(self, question: Question, reply: Reply) -> Outcome:
        if not reply.phrase or reply.kind in ("not_understood", "teach"):
            return self._reask(question)
        role = question.role or ""
        for k in self._alike(question.task or 0, role):
            self._hints.arguments[(k, role)] = reply.phrase
        return self._solve()

    def _which_reply(self, question: Question, reply: Reply) -> Outcome:
        role = question.role or ""
        if means_every(reply.text) and self._parsed is not None:  # "both": the task once for each candidate
            each = {k: (role, list(question.candidates)) for k in self._alike(question.task or 0, role)}
            self._parsed, self._hints = one_task_each(self._parsed, self._hints, each)
            return self._solve()
        words = reply.phrase or reply.text
        chosen = referents.choose(self.world, question.candidates, words) if words else None
        if chosen is None:
            return self._reask(question)
        for k in self._alike(question.task or 0, role):
            self._hints.referents[(k, role)] = chosen
        return self._solve()

    def _alike(self, k: int, role: str) -> list[int]:
        """Task ``k`` and the tasks made from the same words (the members of a list, the copies of a task meant
        for each of several individuals: "put all the mugs on the table") that say ``role`` in the same words
        or not at all: one answer about ``role`` is the answer for each, not a question per member."""
        tasks = self._parsed.tasks if self._parsed is not None else []
        if not 0 <= k < len(tasks) or tasks[k].lu_start < 0:
            return [k]

        def words(task: Task) -> tuple[int, int, tuple[int, int] | None]:
            arg = task.argument(role)
            return task.lu_start, task.lu_end, (arg.start, arg.end) if arg else None

        return [i for i, task in enumerate(tasks) if words(task) == words(tasks[k])]

    def _teaching(self) -> TaskUnderstanding:
        """The task-type dialogue to teach through, made when the instruction needed none."""
        if self._understanding is None:
            parsed = self._parsed or ParsedInstruction(self._request, self._request.split(), [])
            self._understanding = understanding_for(self.parser, parsed, self.ranker, self.threshold,
                                                    self.suggester, self.verify_new_verbs, world=self.world)
        return self._understanding

    def _reask(self, question: Question) -> Outcome:
        self._repeats += 1
        again = say("task_questions", "again")
        text = question.text if question.text.startswith(again) else f"{again} {question.text}"
        out = dataclasses.replace(self.outcome, question=dataclasses.replace(question, text=text))
        return self._finish(out)

    def _is_new_instruction(self, text: str, reply: Reply) -> bool:
        """A reply that is itself a confident task ("no wait, bring me the book") starts over."""
        if reply.kind in ("yes", "no", "not_understood", "dont_know", "teach", "empty") and not reply.phrase:
            return False
        try:
            parsed = self.parser.parse(text)
        except InputError:
            return False
        return any(t.confidence >= new_instruction_confidence() for t in parsed.tasks)

    # --- outcomes ----------------------------------------------------------------------------

    def _tasks(self) -> list[Task]:
        return list(self._parsed.tasks) if self._parsed is not None else []

    def _ask(self, question: Question) -> Outcome:
        self._repeats = 0
        return self._finish(Outcome(self._request, "needs_input", tasks=self._tasks(), question=question))

    def _finish(self, out: Outcome) -> Outcome:
        """The outcome as the person sees it: their words, the whole dialogue, the robot's remarks."""
        notes = list(self._notes) + [n for n in out.notes if n not in self._notes]
        out = dataclasses.replace(out, instruction=self._request, dialogue=list(self._dialogue), notes=notes)
        self.outcome = out
        if out.status in ("planned", "answered"):
            self._earlier = _about(out.tasks)
        return out


def _continuation(text: str) -> str | None:
    """The words that go on from the last task, if the text is such: after a conjunction ("and the book"), after
    "no" ("no, the blue one"), or said with a word standing for a noun ("the red one"); None otherwise ("thanks")."""
    words = text.split()
    if len(words) >= 2 and words[0].lower().strip(",") in catalogue.conjunctions():
        return " ".join(words[1:])
    reply = classify(text)
    if not reply.phrase or reply.kind not in ("no", "phrase"):
        return None
    ones = catalogue.one_words()
    if reply.kind == "no" or any(w.lower() in ones for w in reply.phrase.split()):
        return reply.phrase
    return None


def _standing_for(words: str, head: str) -> str:
    """The words with a word standing for a noun ("one") as the noun of the argument they replace ("the red one"
    in place of "the mug": "the red mug"), which the rules can no longer find in the words before them."""
    ones = catalogue.one_words()
    if not head or head.lower() in ones:
        return words
    return " ".join(head if w.lower() in ones else w for w in words.split())


def _moved(before: set, after: Sequence) -> tuple[tuple[str, str], ...]:
    """(thing, holder) for each thing a plan takes from where it was, the holder being where it was before."""
    now = {tuple(args) for name, args in after if name == "hasobject"}
    gone = [tuple(args) for name, args in before if name == "hasobject" and tuple(args) not in now]
    return tuple(sorted((thing, holder) for holder, thing in gone))


def _about(tasks: list[Task]) -> tuple[str, ...]:
    """The individuals tasks were about, the last task's first, each task's in the order it said them."""
    seen: dict[str, None] = {}
    for task in reversed(tasks):
        said = [task.entities[a.role] for a in task.arguments if a.role in task.entities]
        for iri in said + list(task.entities.values()):
            seen.setdefault(iri, None)
    return tuple(seen)


def _reading_confidence(task: Task, frame: str) -> float:
    """The parser's confidence in a reading of ``task``; a frame it did not give at all is one the world
    derived from its reading (rules/world.lp implied/3), as sure as that."""
    return dict(task.alternatives).get(frame, task.confidence)


def _joined(steps: Sequence[str]) -> str:
    sep = section("teaching").get("step_separator", ", then ")
    return sep.join(s[:1].lower() + s[1:].rstrip(".;!?") for s in steps)
