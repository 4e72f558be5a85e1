"""What the robot does with each of a file of instructions, for comparing two trees (not a test).

    python benchmarks/probes.py [FILE] [--out OUT] [--world TTL]
    python benchmarks/probes.py --compare OLD NEW

A change to a rule or to the parser can fix the instruction it was made for and
quietly change others; the suite pins the behaviours someone thought of, this
shows every one that moved.  Protocol: each line of FILE (default
benchmarks/probes.txt: the instructions of the tests and the docs, and ones seen
going wrong; ``#`` starts a comment) is the first turn of a new
``Conversation`` on a fresh copy of the world (default the bundled one), with
the cached parser; its outcome is written as one block (status, tasks with
their arguments, plan, answer, question, explanation, notes), confidences left
out so that a retrained parser's rounding does not show as a change.  The
blocks are in the file's order, so two runs compare block by block:
``--compare`` prints the instructions whose blocks differ, old then new.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
DEFAULT_PROBES = HERE / "probes.txt"


def instructions(path: Path) -> list[str]:
    """The file's instructions: one a line, blank lines and ``#`` comments skipped."""
    lines = (line.split("#", 1)[0].strip() for line in path.read_text(encoding="utf-8").splitlines())
    return [line for line in lines if line]


def block(outcome) -> str:
    """One outcome as the lines a person compares: what was understood, done and said."""
    out = [f"> {outcome.instruction}", f"  status: {outcome.status}"]
    for task in outcome.tasks:
        args = "; ".join(f"{a.role}={a.text}" for a in task.arguments)
        out.append(f"  task: {task.frame} [{task.lexical_unit}] {args}".rstrip())
    out += [f"  step: {step.action}({', '.join(a.rsplit('#', 1)[-1] for a in step.args)})" for step in outcome.plan]
    for name in ("answer", "explanation"):
        if getattr(outcome, name):
            out.append(f"  {name}: {getattr(outcome, name)}")
    if outcome.question is not None:
        out.append(f"  question: {outcome.question.text}")
    out += [f"  note: {note}" for note in outcome.notes]
    return "\n".join(out)


def run(lines: list[str], world_path: Path | None) -> list[str]:
    """Each instruction's block, each on a fresh world; an input the robot refuses is a block too."""
    from tqdm import tqdm

    from tcar_asp.dialogue.conversation import Conversation
    from tcar_asp.errors import TcarError
    from tcar_asp.kb.world import load_world
    from tcar_asp.nlu.parser import Parser

    parser = Parser.load(progress=True)
    world = load_world(world_path)
    blocks = []
    for text in tqdm(lines, desc="probes", unit="instruction"):
        try:
            blocks.append(block(Conversation(world.copy(), parser).start(text)))
        except TcarError as err:
            blocks.append(f"> {text}\n  error: {err}")
    return blocks


def read_blocks(path: Path) -> dict[str, str]:
    """A run's blocks by instruction (the first line of each, after "> ")."""
    blocks = path.read_text(encoding="utf-8").split("\n\n")
    return {b.split("\n", 1)[0][2:]: b for b in (b.strip("\n") for b in blocks) if b.startswith("> ")}


def compare(old: Path, new: Path) -> int:
    """Print the blocks that differ (old, then new) and a count; the instructions in only one run are listed."""
    a, b = read_blocks(old), read_blocks(new)
    changed = [k for k in a if k in b and a[k] != b[k]]
    for k in changed:
        print(f"--- {old.name}\n{a[k]}\n+++ {new.name}\n{b[k]}\n")
    for k in (k for k in b if k not in a):
        print(f"only in {new.name}: {k}")
    for k in (k for k in a if k not in b):
        print(f"only in {old.name}: {k}")
    print(f"{len(changed)} of {len(set(a) & set(b))} instructions changed")
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file", nargs="?", type=Path, default=DEFAULT_PROBES)
    ap.add_argument("--out", type=Path, help="write the blocks here (default: standard output)")
    ap.add_argument("--world", type=Path, help="the world file (default: the bundled one)")
    ap.add_argument("--compare", nargs=2, type=Path, metavar=("OLD", "NEW"))
    args = ap.parse_args(argv)
    if args.compare:
        return compare(*args.compare)
    text = "\n\n".join(run(instructions(args.file), args.world)) + "\n"
    if args.out:
        from tcar_asp.atomic import write_atomic

        write_atomic(args.out, text.encode("utf-8"))
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
