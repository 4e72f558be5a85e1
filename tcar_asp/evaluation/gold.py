"""What a correct run of a HuRIC command achieves: its gold tasks, their referents and their goal.

The gold goal is not written by hand: the command's annotated frames and
elements are turned into the parser's output format, every element is bound
to the individual HuRIC grounds its semantic head to, and the complete system
solves that.  A predicted run is then correct for a task when its final state
satisfies what the gold run had to make true, so the evaluation checks the
same templates the robot uses, fed with the annotation instead of the parser.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from rdflib import RDFS, URIRef

from ..corpus.model import Command
from ..kb.fluents import local_name
from ..nlu.gold import gold_frames
from ..errors import TcarError
from ..outcome import Hints, Outcome
from ..tasks import Argument, ParsedInstruction, Task
from .goals import Atom, SolvedRun, solve_goals

#: HuRIC part-of-speech tags of prepositions; a span's core (its head noun phrase) ends at the first one.
_PREPOSITION_TAGS = ("IN", "TO")


def gold_instruction(command: Command) -> ParsedInstruction:
    """The command's annotation as if a perfect parser had read it."""
    words = command.words
    lemmas = [t.lemma.lower() for t in command.tokens]
    tasks = []
    for frame in gold_frames(command):
        args = [Argument(role=el.role, text=" ".join(words[el.start:el.end]), start=el.start, end=el.end,
                         head=lemmas[head_token(command, el.start, el.end, el.head)])
                for el in frame.elements]
        tasks.append(Task(frame=frame.name, lexical_unit=" ".join(words[frame.start:frame.end]),
                          confidence=1.0, arguments=args, lu_start=frame.start, lu_end=frame.end))
    tags = [_universal(t.pos) for t in command.tokens]
    return ParsedInstruction(text=" ".join(words), tokens=words, tasks=tasks, lemmas=lemmas, tags=tags)


def _universal(penn: str) -> str:
    """A HuRIC (Penn) tag as the universal part of speech the rules read (only adjectives and nouns matter)."""
    if penn.startswith("JJ"):
        return "ADJ"
    if penn.startswith("NNP"):
        return "PROPN"
    return "NOUN" if penn.startswith("NN") else penn


def _core(command: Command, start: int, end: int) -> tuple[int, int]:
    """The span's head noun phrase: past any leading prepositions, up to the next one."""
    pos = [t.pos for t in command.tokens]
    k = start
    while k < end - 1 and pos[k] in _PREPOSITION_TAGS:
        k += 1
    return k, next((i for i in range(k, end) if pos[i] in _PREPOSITION_TAGS), end)


def head_token(command: Command, start: int, end: int, head: int) -> int:
    """The annotated semantic head, or (missing, or outside the span) the last token of the span's core."""
    if start <= head < end:
        return head
    return _core(command, start, end)[1] - 1


def world_iris(world) -> dict[str, str]:
    """Individuals of a world by the local name of their IRI (HuRIC's atom)."""
    return {local_name(str(s)): str(s) for s in set(world.graph.subjects()) if isinstance(s, URIRef)}


def grounded_token(command: Command, start: int, end: int, head: int, grounded: set[int]) -> int | None:
    """The token of a span whose grounding names the span's referent, or None.

    The annotated semantic head when HuRIC grounds it.  When the head is
    missing or lies outside the span (annotation slips), the last grounded
    token of the span's core: the words before its first preposition, after
    any leading ones ("to the computer", "the glass jar", but not the table
    of "the radio on the table").
    """
    if start <= head < end:
        return head if head in grounded else None
    k, core_end = _core(command, start, end)
    return next((i for i in range(core_end - 1, k - 1, -1) if i in grounded), None)


def gold_referents(command: Command, gold: ParsedInstruction, world
                   ) -> tuple[dict[tuple[int, str], str], dict[tuple[int, str], str]]:
    """(task, role) -> IRI of the individual HuRIC grounds the element to, where the world has it.

    Also returns (task, role) -> atom for the groundings whose atom the world lacks.

    Groundings to atoms the semantic map lacks (pronouns such as "it", rooms
    named in the sentence but not mapped) give no referent; the complete
    system then resolves those words itself, as it would for the robot.
    """
    iris = world_iris(world)
    index = {t.id: n for n, t in enumerate(command.tokens)}
    atom_at = {index[g.token]: g.atom for g in command.groundings if g.token in index}
    # gold_instruction's tasks are the gold frames in order; two frames may share one lexical unit
    # ("please go to the kitchen and then in the bathroom" is two Motions of one "go")
    frames = gold_frames(command)
    referents: dict[tuple[int, str], str] = {}
    unmapped: dict[tuple[int, str], str] = {}
    for ti, (task, frame) in enumerate(zip(gold.tasks, frames)):
        if (task.lu_start, task.lu_end) != (frame.start, frame.end):
            raise ValueError(f"command {command.id}: the instruction is not the command's gold one")
        for el in frame.elements:
            tok = grounded_token(command, el.start, el.end, el.head, set(atom_at))
            if tok is None:
                continue
            if atom_at[tok] in iris:
                referents[(ti, el.role)] = iris[atom_at[tok]]
            else:
                unmapped[(ti, el.role)] = atom_at[tok]
    return referents, unmapped


@dataclass
class GoldRun:
    """The complete system's run on the annotation: what a correct run must make true, task by task."""

    instruction: ParsedInstruction
    referents: dict[tuple[int, str], str]
    #: (task, role) -> HuRIC atom grounded in the annotation but absent from the semantic map.
    unmapped: dict[tuple[int, str], str]
    run: SolvedRun | None = None
    error: str | None = None

    @property
    def outcome(self) -> Outcome | None:
        return self.run.outcome if self.run else None

    @property
    def solved(self) -> bool:
        return self.outcome is not None and self.outcome.status in ("planned", "answered")

    def goal(self, task: int) -> frozenset[Atom] | None:
        """The atoms gold task ``task`` must make true; None when the gold run has no plan for it."""
        if self.run is None or self.outcome is None or self.outcome.status != "planned":
            return None
        return self.run.goals.get(task, frozenset())


def participant_tasks(gold: GoldRun, world) -> list[Task]:
    """What the simulated participant knows: the annotated elements, and what the world fixes for the rest.

    A person asked "From where should I take the mug?" knows where the mug
    is, though the instruction does not say it; the annotation does not
    either, but the gold run inferred it from the world.  Such an element is
    answered with the individual's label; ``entities`` are the gold
    individuals, for "which one?" questions.
    """
    out = []
    solved = gold.outcome.tasks if gold.outcome is not None else []
    for ti, task in enumerate(gold.instruction.tasks):
        entities = dict(solved[ti].entities) if ti < len(solved) else {}
        entities.update({role: iri for (t, role), iri in gold.referents.items() if t == ti})
        args = list(task.arguments)
        said = {a.role for a in args}
        for role, iri in entities.items():
            label = world.graph.value(URIRef(iri), RDFS.label) if iri.startswith("http") else None
            if role not in said and label is not None:
                args.append(Argument(role, str(label), source="world"))
        out.append(dataclasses.replace(task, arguments=args, entities=entities))
    return out


def gold_run(command: Command, world, options) -> GoldRun:
    """Solve the annotation, its elements bound to HuRIC's groundings, with the given (complete) options."""
    instruction = gold_instruction(command)
    referents, unmapped = gold_referents(command, instruction, world)
    gold = GoldRun(instruction, referents, unmapped)
    try:
        gold.run = solve_goals(instruction, world, Hints(referents=dict(referents)), options)
    except TcarError as err:
        gold.error = str(err)
    return gold
