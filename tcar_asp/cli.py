"""The ``tcar-asp`` command line: a thin dispatcher over command modules.

Each pipeline part registers its own subcommands (like spaCy's registry of
components), so adding a command touches only its module and the list below.
Every error the user can act on ends as one line on stderr with the exit
status of CONTRACT.md section 4; set ``TCAR_ASP_DEBUG=1`` to see tracebacks.
The console script (:func:`run`) first re-executes itself under the allocator
``TCAR_ASP_ALLOCATOR`` names (allocator.py); :func:`main` called from Python does not.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from typing import Sequence

from . import __version__, allocator
from .errors import EXIT_USAGE, TcarError

DESCRIPTION = ("tcar-asp: English instructions for a home robot to plans, through a frame-semantic "
               "parser, a dialogue and one answer set program over an RDF world model.")

#: Each command and the module whose ``register(subparsers)`` adds it (and sets ``func``).
#: Only the module of the command being run is imported, so ``tcar-asp kb ...`` does
#: not pay for loading the taggers; ``--help`` imports them all.
COMMANDS = {
    "solve": "tcar_asp.dialogue.commands",
    "chat": "tcar_asp.dialogue.commands",
    "parse": "tcar_asp.nlu.commands",
    "train": "tcar_asp.nlu.commands",
    "kb": "tcar_asp.kb.commands",
    "export-pddl": "tcar_asp.logic.commands",
    "corpus": "tcar_asp.corpus.commands",
    "eval": "tcar_asp.evaluation.commands",
    "allocator": "tcar_asp.allocator",
}
COMMAND_MODULES = tuple(dict.fromkeys(COMMANDS.values()))


class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors in one line with exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise TcarError(f"{self.prog}: {message} (see --help)")


def import_command_module(name: str):
    """The module, or None when it is not part of this installation (a missing dependency raises)."""
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as err:
        if not err.name or not name.startswith(err.name):
            raise
        return None


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The parser; with ``argv`` naming a command, only that command's module is loaded."""
    parser = _Parser(prog="tcar-asp", description=DESCRIPTION)
    parser.add_argument("--version", action="version", version=f"tcar-asp {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    first = next((a for a in argv or () if not a.startswith("-")), None)
    modules = (COMMANDS[first],) if first in COMMANDS else COMMAND_MODULES
    for name in modules:
        module = import_command_module(name)
        if module is not None:
            module.register(subparsers)
    return parser


def run() -> int:
    """The console script: :func:`main` under the allocator the setting names (allocator.py)."""
    return main(start_allocator=True)


def main(argv: Sequence[str] | None = None, start_allocator: bool = False) -> int:
    try:
        if start_allocator:
            allocator.start()
        argv = list(sys.argv[1:] if argv is None else argv)
        parser = build_parser(argv)
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help(sys.stderr)
            return EXIT_USAGE
        return int(args.func(args) or 0)
    except TcarError as err:
        print(f"tcar-asp: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("tcar-asp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as err:  # a bug: say so in one line unless debugging
        if os.environ.get("TCAR_ASP_DEBUG"):
            raise
        print(f"tcar-asp: internal error: {type(err).__name__}: {err} "
              "(set TCAR_ASP_DEBUG=1 for details)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(run())
