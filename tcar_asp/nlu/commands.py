"""``tcar-asp train`` and ``tcar-asp parse TEXT [--json]``."""

from __future__ import annotations

import argparse
import json
import sys
import time

from ..errors import InputError


def register(subparsers: argparse._SubParsersAction) -> None:
    train = subparsers.add_parser("train", help="train the language-understanding models on HuRIC and cache them")
    train.add_argument("--quiet", action="store_true", help="no progress bar")
    train.set_defaults(func=cmd_train)
    parse = subparsers.add_parser("parse", help="the tasks and arguments found in TEXT (no world, no dialogue)")
    parse.add_argument("text", nargs="+", metavar="TEXT", help="the instruction ('-' reads standard input)")
    parse.add_argument("--json", action="store_true", help="print JSON (the tasks of CONTRACT.md section 3)")
    parse.set_defaults(func=cmd_parse)


def cmd_train(args: argparse.Namespace) -> int:
    from .cache import model_path, train_and_save

    t0 = time.perf_counter()
    parser = train_and_save(progress=not args.quiet)
    c = parser.info.get("c", {})
    examples = parser.info.get("examples")
    of_them = f" ({examples} of them examples of frames/examples)" if examples else ""
    print(f"trained on {parser.info.get('commands')} commands{of_them} in {time.perf_counter() - t0:.1f} s "
          f"(c1/c2: {', '.join(f'{k} {v[0]:g}/{v[1]:g}' for k, v in c.items())}); saved {model_path()}")
    return 0


def _read_text(args: argparse.Namespace) -> str:
    if args.text == ["-"]:
        try:
            return sys.stdin.buffer.read().decode("utf-8")
        except (OSError, UnicodeDecodeError) as err:
            raise InputError(f"cannot read the instruction from standard input: {err}") from None
    return " ".join(args.text)


def cmd_parse(args: argparse.Namespace) -> int:
    from .parser import Parser

    text = _read_text(args)
    if not text.strip():
        raise InputError("empty instruction")
    if "\0" in text:
        raise InputError("the instruction is not readable text")
    parsed = Parser.load(progress=True).parse(text)
    if args.json:
        print(json.dumps(parsed.to_json(), indent=2, ensure_ascii=False))
        return 0
    if not parsed.tasks:
        print("no task found")
    for n, task in enumerate(parsed.tasks, 1):
        alts = "".join(f", {name} {p:.2f}" for name, p in task.alternatives[:2])
        print(f"{n}. {task.frame} \"{task.lexical_unit}\" (confidence {task.confidence:.2f}{alts})")
        for arg in task.arguments:
            print(f"   {arg.role}: {arg.text}")
    return 0
