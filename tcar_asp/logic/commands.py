"""``tcar-asp export-pddl``: an instruction as PDDL (domain.pddl, problem.pddl per task)."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import TcarError
from ..instruction import read_instruction


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "export-pddl", help="write the PDDL domain and problem(s) of an instruction",
        description="Parse the instruction in FILE, ground it in the world and write domain.pddl and "
                    "problem.pddl (problem-2.pddl, ... for later tasks, each from the state the earlier "
                    "tasks lead to), pruned to the individuals the tasks touch.")
    p.add_argument("file", metavar="FILE", help="a file holding the instruction ('-' reads standard input)")
    p.add_argument("--world", metavar="W", help="the world model (Turtle); default: the bundled world")
    p.add_argument("-o", "--out", metavar="DIR", required=True, help="the folder to write to")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..kb.world import load_world
    from .pddl import export

    text = read_instruction(args.file)
    world = load_world(args.world)
    try:
        from ..nlu.parser import Parser  # heavy: loaded only when this command runs
        parser = Parser.load()
    except ImportError as err:
        raise TcarError(f"the parser is not available: {err}") from None
    parsed = parser.parse(text)
    domain, problem = export(parsed, world, args.out)
    print(domain)
    for path in sorted(Path(args.out).glob("problem*.pddl")):
        print(path)
    return 0
