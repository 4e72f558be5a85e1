"""Typed records of one HuRIC command: linguistic layers, frames, semantic map, groundings.

Token ids are HuRIC's, 1-based; spans are lists of token ids (HuRIC allows gaps).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any


@dataclass(frozen=True)
class Token:
    id: int
    surface: str
    lemma: str
    pos: str


@dataclass(frozen=True)
class Dependency:
    head: int  # 0 is the root
    dependent: int
    type: str


@dataclass
class FrameElement:
    role: str
    tokens: list[int]
    head: int | None = None  # the semantic head's token id


@dataclass
class Frame:
    name: str
    lexical_unit: list[int]
    elements: list[FrameElement] = field(default_factory=list)


@dataclass
class Entity:
    atom: str
    type: str
    lexical_references: list[str]
    contain: bool
    support: bool
    x: float
    y: float
    z: float = 0.0
    angle: float = 0.0


@dataclass(frozen=True)
class Grounding:
    atom: str
    token: int


@dataclass
class Command:
    """One annotated instruction with its semantic map."""

    id: str
    group: str
    sentence: str
    tokens: list[Token]
    dependencies: list[Dependency]
    frames: list[Frame]
    entities: list[Entity] = field(default_factory=list)
    groundings: list[Grounding] = field(default_factory=list)

    @property
    def words(self) -> list[str]:
        return [t.surface for t in self.tokens]

    def span_text(self, ids: list[int]) -> str:
        by_id = {t.id: t.surface for t in self.tokens}
        return " ".join(by_id[i] for i in sorted(ids) if i in by_id)

    def to_record(self) -> dict[str, Any]:
        """A compact JSON record: parallel token lists instead of objects."""
        return {
            "id": self.id,
            "group": self.group,
            "sentence": self.sentence,
            "words": [t.surface for t in self.tokens],
            "lemmas": [t.lemma for t in self.tokens],
            "pos": [t.pos for t in self.tokens],
            "token_ids": [t.id for t in self.tokens],
            "deps": [[d.head, d.dependent, d.type] for d in self.dependencies],
            "frames": [asdict(f) for f in self.frames],
            "entities": [asdict(e) for e in self.entities],
            "groundings": [[g.atom, g.token] for g in self.groundings],
        }

    @classmethod
    def from_record(cls, rec: dict[str, Any]) -> "Command":
        tokens = [Token(i, w, lem, p) for i, w, lem, p in
                  zip(rec["token_ids"], rec["words"], rec["lemmas"], rec["pos"])]
        frames = [Frame(f["name"], list(f["lexical_unit"]),
                        [FrameElement(e["role"], list(e["tokens"]), e["head"]) for e in f["elements"]])
                  for f in rec["frames"]]
        return cls(
            id=rec["id"], group=rec["group"], sentence=rec["sentence"], tokens=tokens,
            dependencies=[Dependency(*d) for d in rec["deps"]], frames=frames,
            entities=[Entity(**e) for e in rec["entities"]],
            groundings=[Grounding(a, t) for a, t in rec["groundings"]],
        )
