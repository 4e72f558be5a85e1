"""``tcar-asp corpus import DIR``, ``tcar-asp corpus stats`` and ``tcar-asp corpus examples``."""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

from ..errors import InputError
from .huric import read_corpus_dir
from .examples import examples_dir, read_examples, training_corpus
from .model import Command
from .store import write_corpus


def register(subparsers: argparse._SubParsersAction) -> None:
    corpus = subparsers.add_parser("corpus", help="import and inspect the HuRIC training corpus")
    sub = corpus.add_subparsers(dest="corpus_command", metavar="ACTION", parser_class=type(corpus))
    imp = sub.add_parser("import", help="re-create frames/corpus from HuRIC .hrc files")
    imp.add_argument("directory", type=Path, help="HuRIC's English folder (one sub-folder per group)")
    imp.add_argument("-o", "--output", type=Path, default=None, help="where to write (default: the bundled copy)")
    imp.set_defaults(func=cmd_import)
    stats = sub.add_parser("stats", help="counts per group and per frame (the examples as group 'examples')")
    stats.add_argument("--json", action="store_true")
    stats.set_defaults(func=cmd_stats)
    examples = sub.add_parser("examples", help="the hand-written examples of frames/examples, as the taggers read them")
    examples.add_argument("--json", action="store_true", help="one object per example, as the corpus keeps it")
    examples.set_defaults(func=cmd_examples)


def cmd_import(args: argparse.Namespace) -> int:
    if not args.directory.is_dir():
        raise InputError(f"{args.directory}: not a folder")
    n = write_corpus(read_corpus_dir(args.directory), args.output)
    print(f"imported {n} commands")
    return 0


def corpus_stats(commands) -> dict:
    groups = Counter(c.group for c in commands)
    frames_by_group = Counter(c.group for c in commands for _ in c.frames)
    frames = Counter(f.name for c in commands for f in c.frames)
    roles = Counter(f"{f.name}.{e.role}" for c in commands for f in c.frames for e in f.elements)
    predicates = {(c.id, tuple(f.lexical_unit)) for c in commands for f in c.frames}
    return {
        "commands": len(commands),
        "frames": sum(frames.values()),
        "predicates": len(predicates),  # distinct lexical units; one may evoke two frames
        "frame_elements": sum(roles.values()),
        "groups": {g: {"commands": groups[g], "frames": frames_by_group[g]} for g in sorted(groups)},
        "per_frame": dict(frames.most_common()),
        "per_frame_element": dict(roles.most_common()),
    }


def cmd_stats(args: argparse.Namespace) -> int:
    stats = corpus_stats(training_corpus())
    if args.json:
        print(json.dumps(stats, indent=2))
        return 0
    print(f"{stats['commands']} commands, {stats['frames']} frames on {stats['predicates']} predicates "
          f"(lexical units), {stats['frame_elements']} frame elements")
    print(f"\n{'group':<12}{'commands':>10}{'frames':>8}")
    for g, s in stats["groups"].items():
        print(f"{g:<12}{s['commands']:>10}{s['frames']:>8}")
    print(f"\n{'frame':<28}{'count':>6}")
    for f, n in stats["per_frame"].items():
        print(f"{f:<28}{n:>6}")
    return 0


def cmd_examples(args: argparse.Namespace) -> int:
    examples = read_examples()
    if args.json:
        print(json.dumps([c.to_record() for c in examples], indent=2, ensure_ascii=False))
        return 0
    if not examples:
        print(f"no examples in {examples_dir()}")
    for c in examples:
        print(f"{c.id}  {c.sentence}")
        for line in describe_frames(c):
            print(f"    {line}")
    return 0


def describe_frames(command: Command) -> list[str]:
    """One line per frame: its name, lexical unit and arguments, as the taggers will learn them."""
    return [f"{f.name} [{command.span_text(f.lexical_unit)}]"
            + "".join(f"; {e.role}={command.span_text(e.tokens)}" for e in f.elements)
            for f in command.frames]
