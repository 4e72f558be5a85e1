"""Instructions that need no question get none: HuRIC commands with complete arguments, on their own maps."""

from __future__ import annotations

import pytest
from rdflib.namespace import RDFS, SKOS

from tcar_asp import catalogue
from tcar_asp.corpus import load_corpus
from tcar_asp.dialogue.conversation import Conversation, confidence_threshold
from tcar_asp.kb.semantic_map import world_from_command

SAMPLE = 25


def _unambiguous(world, command) -> bool:
    """Each argument names at most one individual of the map by its words (else "which?" is a fair question):
    no two labels both inside one argument ("to the kitchen and then in the bathroom"), no head word
    shared by two labels."""
    labels = {s: str(o).lower().split() for p in (RDFS.label, SKOS.altLabel) for s, o in world.graph.subject_objects(p)}
    by_id = {t.id: t.surface.lower() for t in command.tokens}
    for frame in command.frames:
        for element in frame.elements:
            words = command.span_text(element.tokens).lower().split()
            inside = {s for s, label in labels.items() if all(w in words for w in label)}
            head = by_id.get(element.head or -1)
            sharing = {s for s, label in labels.items() if head and head in label}
            if len(inside) > 1 or len(sharing) > 1:
                return False
    return True


def _complete(parsed, command) -> bool:
    """The parse is the annotation (same frames, roles and words, each task confident) and no
    argument is a bare pronoun ("take it to the restroom" rightly asks what "it" is)."""
    pos = {t.id: t.pos for t in command.tokens}
    if any(pos.get(e.head or -1, "").startswith("PRP") for f in command.frames for e in f.elements):
        return False
    if any(len({e.role for e in f.elements}) < len(f.elements) for f in command.frames):
        return False  # one role twice ("to the kitchen and then in the bathroom"): two goals for one task
    gold = [(f.name, {e.role: command.span_text(e.tokens).lower() for e in f.elements}) for f in command.frames]
    got = [(t.frame, {a.role: a.text.lower() for a in t.arguments}) for t in parsed.tasks]
    return got == gold and all(t.confidence >= confidence_threshold() for t in parsed.tasks)


def _only_a_direction(command) -> bool:
    """Motion with a direction and no goal ("go forward"): the logic program asks where to (known gap)."""
    return any(f.name == "Motion" and {e.role for e in f.elements} & {"Direction"}
               and not {e.role for e in f.elements} & {"Goal"} for f in command.frames)


def _sample(parser, keep=lambda c: not _only_a_direction(c)):
    actions = {n for n, f in catalogue.frames().items() if f.kind == "action"}
    for command in load_corpus():
        if len(command.frames) != 1 or command.frames[0].name not in actions or not keep(command):
            continue
        parsed = parser.parse_tokens(command.words)
        if _complete(parsed, command):
            world = world_from_command(command)
            if _unambiguous(world, command):
                yield command, world


def _questions(parser, commands) -> list[tuple[str, str, str]]:
    asked = []
    for command, world in commands:
        out = Conversation(world, parser).start(command.sentence)
        if out.status == "needs_input":
            asked.append((command.id, command.sentence, out.question.text))
    return asked


def test_complete_commands_are_planned_without_questions(parser):
    sample = [x for _, x in zip(range(SAMPLE), _sample(parser))]
    assert len(sample) == SAMPLE
    assert _questions(parser, sample) == []


def test_a_bare_direction_needs_no_question(parser):
    sample = list(_sample(parser, keep=_only_a_direction))
    assert sample and _questions(parser, sample) == []
