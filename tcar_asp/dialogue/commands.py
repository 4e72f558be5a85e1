"""``tcar-asp solve`` and ``tcar-asp chat``: the conversation on the command line (CONTRACT.md sections 2-4)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..errors import InputError
from ..instruction import read_instruction
from ..outcome import Outcome, Question


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "solve", help="understand one instruction, ask what is missing, and plan it",
        description="Read one instruction from FILE ('-': standard input), ask what neither the instruction "
                    "nor the world fixes, and print the plan.  Replies come from --answers (one per line, in "
                    "order), else from the terminal; with neither, a pending question ends the run with "
                    "status needs_input.  Exit status: 0 planned or answered, 2 bad input, 3 needs_input, "
                    "4 infeasible, 5 not_understood.")
    p.add_argument("file", metavar="FILE", help="a file holding the instruction ('-' reads standard input)")
    p.add_argument("--world", metavar="W.ttl", help="the world model (Turtle); default: the bundled world")
    p.add_argument("--answers", metavar="A.txt", help="the human's replies, one per line, used in order")
    p.add_argument("--json", action="store_true", help="print the outcome as one JSON object")
    p.add_argument("--commit", action="store_true",
                   help="write the state the plan leads to back into W.ttl (atomically); needs --world")
    p.set_defaults(func=run_solve)

    c = subparsers.add_parser(
        "chat", help="talk to the robot: one instruction after another, the world carried over",
        description="An interactive conversation on the terminal (line editing and history on a real "
                    "terminal; plain lines from a pipe).  Each plan changes the world in memory for the "
                    "next instruction; --commit also writes it back into W.ttl after each plan.")
    c.add_argument("--world", metavar="W.ttl", help="the world model (Turtle); default: the bundled world")
    c.add_argument("--commit", action="store_true", help="write the world back after every plan; needs --world")
    c.set_defaults(func=run_chat)


def read_answers(name: str) -> list[str]:
    """One reply per line; blank lines are skipped (they answer nothing)."""
    try:
        lines = Path(name).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"{name}: cannot read the answers: {getattr(err, 'strerror', None) or err}") from None
    return [ln.strip() for ln in lines if ln.strip()]


def _file_answerer(lines: list[str]):
    queue = list(lines)

    def answer(_question: Question, _outcome: Outcome) -> str | None:
        return queue.pop(0) if queue else None

    return answer


def _require_world_for_commit(args: argparse.Namespace) -> None:
    if args.commit and not args.world:
        raise InputError("--commit needs --world W.ttl (the bundled default world is never modified)")


def run_solve(args: argparse.Namespace) -> int:
    _require_world_for_commit(args)

    text = read_instruction(args.file)
    answers = read_answers(args.answers) if args.answers else None
    from ..kb.world import load_world
    from .conversation import Conversation
    from .terminal import LineReader, account, terminal_answerer

    world = load_world(args.world)
    conversation = Conversation(world)
    if answers is not None:
        answerer = _file_answerer(answers)
    elif sys.stdin.isatty() and args.file != "-":
        answerer = terminal_answerer(LineReader(), sys.stderr if args.json else sys.stdout)
    else:
        answerer = None
    outcome = conversation.run(text, answerer) if answerer else conversation.start(text)
    if args.commit and outcome.status == "planned":
        world.save()
    if args.json:
        print(json.dumps(outcome.to_json(), ensure_ascii=False, indent=2))
    else:
        print(account(outcome))
    return outcome.exit_code


def run_chat(args: argparse.Namespace) -> int:
    _require_world_for_commit(args)
    from ..kb.world import load_world
    from .conversation import Conversation
    from .terminal import LineReader, chat

    conversation = Conversation(load_world(args.world))
    return chat(conversation, LineReader(), commit=args.commit)
