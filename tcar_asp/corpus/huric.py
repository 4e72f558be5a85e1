"""Reader of HuRIC 2.1 ``.hrc`` XML files.

A file holds one example: a command (sentence, tokens, dependencies, frames)
and the semantic map it was given in.  The group is the folder name.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Iterator

from ..errors import InputError
from .model import Command, Dependency, Entity, Frame, FrameElement, Grounding, Token


def _bool(value: str | None) -> bool:
    return (value or "").strip().lower() == "true"


def _ids(element: ET.Element | None) -> list[int]:
    return [] if element is None else [int(t.get("id")) for t in element.findall("token")]


def _frame(el: ET.Element) -> Frame:
    elements = []
    for fe in el.findall("frameElements/frameElement"):
        head = fe.get("semanticHead")
        elements.append(FrameElement(fe.get("type", "").strip(), _ids(fe), int(head) if head else None))
    return Frame(el.get("name", "").strip(), _ids(el.find("lexicalUnit")), elements)


def _entity(el: ET.Element) -> Entity:
    attrs = {a.get("name"): [v.text or "" for v in a.findall("value")] for a in el.findall("attributes/attribute")}
    coord = el.find("coordinate")
    c = {k: float(coord.get(k, 0.0)) for k in ("x", "y", "z", "angle")} if coord is not None else {}
    return Entity(
        atom=el.get("atom", ""), type=el.get("type", ""),
        lexical_references=[v.strip() for v in attrs.get("lexical_references", []) if v.strip()],
        contain=_bool((attrs.get("contain_ability") or [""])[0]),
        support=_bool((attrs.get("support_ability") or [""])[0]),
        x=c.get("x", 0.0), y=c.get("y", 0.0), z=c.get("z", 0.0), angle=c.get("angle", 0.0),
    )


def read_hrc(path: Path, group: str | None = None) -> list[Command]:
    """The commands of one ``.hrc`` file (HuRIC keeps one per file)."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as err:
        raise InputError(f"{path}: cannot read HuRIC file: {err}") from None
    group = group or path.parent.name
    example_id = root.get("id", path.stem)
    entities = [_entity(e) for e in root.findall("semanticMap/entities/entity")]
    groundings = [Grounding(g.get("atom", ""), int(g.get("tokenId")))
                  for g in root.findall("lexicalGroundings/lexicalGrounding")]
    commands = []
    cmds = root.findall("commands/command")
    for n, cmd in enumerate(cmds):
        tokens = [Token(int(t.get("id")), t.get("surface", ""), t.get("lemma", ""), t.get("pos", ""))
                  for t in cmd.findall("tokens/token")]
        deps = [Dependency(int(d.get("from")), int(d.get("to")), d.get("type", ""))
                for d in cmd.findall("dependencies/dep")]
        frames = [_frame(f) for f in cmd.findall("semantics/frames/frame")]
        cid = example_id if len(cmds) == 1 else f"{example_id}.{n + 1}"
        commands.append(Command(cid, group, (cmd.findtext("sentence") or "").strip(), tokens, deps,
                                frames, entities, groundings))
    return commands


def read_corpus_dir(directory: Path) -> Iterator[Command]:
    """Every command under ``directory`` (``en/`` with one folder per group), in a stable order."""
    files = sorted(directory.rglob("*.hrc"), key=lambda p: (p.parent.name, int(p.stem) if p.stem.isdigit() else 0, p.stem))
    if not files:
        raise InputError(f"{directory}: no .hrc files found")
    for path in files:
        yield from read_hrc(path)
