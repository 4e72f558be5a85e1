"""HuRIC annotations as token spans: the training targets of the taggers and the reference of the evaluation.

HuRIC gives spans as lists of 1-based token ids, which may in principle have
gaps; a span here always runs from its first to its last token (the bundled
corpus has no gapped span, so nothing is lost).  Frames are kept in spoken
order (by the position of their lexical unit).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..corpus.model import Command


@dataclass(frozen=True)
class Element:
    role: str
    start: int
    end: int
    head: int  # token index of the semantic head; -1 when HuRIC gives none


@dataclass
class FrameSpan:
    name: str
    start: int  # lexical unit span
    end: int
    elements: list[Element] = field(default_factory=list)

    @property
    def lu(self) -> tuple[int, int]:
        return self.start, self.end


def _span(command: Command, ids: list[int]) -> tuple[int, int]:
    index = {t.id: n for n, t in enumerate(command.tokens)}
    positions = sorted(index[i] for i in ids if i in index)
    return (positions[0], positions[-1] + 1) if positions else (-1, -1)


def gold_frames(command: Command) -> list[FrameSpan]:
    """The frames of a command in spoken order, spans as token indices."""
    index = {t.id: n for n, t in enumerate(command.tokens)}
    frames = []
    for frame in command.frames:
        start, end = _span(command, frame.lexical_unit)
        if start < 0:
            continue
        elements = []
        for fe in frame.elements:
            s, e = _span(command, fe.tokens)
            if s >= 0:
                elements.append(Element(fe.role, s, e, index.get(fe.head, -1) if fe.head else -1))
        frames.append(FrameSpan(frame.name, start, end, sorted(elements, key=lambda x: x.start)))
    return sorted(frames, key=lambda f: f.start)


def sentence_elements(frames: list[FrameSpan]) -> list[Element]:
    """Frame elements of a sentence without their frames, for the argument-type predictor.

    An element overlapping one kept from an earlier frame is dropped (it is
    usually the same words playing a role in two frames).
    """
    kept: list[Element] = []
    for frame in frames:
        for el in frame.elements:
            if all(el.end <= k.start or el.start >= k.end for k in kept):
                kept.append(el)
    return sorted(kept, key=lambda x: x.start)
