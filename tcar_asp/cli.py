"""The ``tcar-asp`` command line: a thin dispatcher over command modules.

Each pipeline part registers its own subcommands (like spaCy's registry of
components), so adding a command touches only its module and the list below.
Every error the user can act on ends as one line on stderr with the exit
status of CONTRACT.md section 4; set ``TCAR_ASP_DEBUG=1`` to see tracebacks.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from typing import Sequence

from . import __version__
from .errors import EXIT_USAGE, TcarError

#: Modules exposing ``register(subparsers)``; each sets ``func`` on its parsers.
COMMAND_MODULES = (
    "tcar_asp.corpus.commands",
    "tcar_asp.nlu.commands",
    "tcar_asp.kb.commands",
    "tcar_asp.logic.commands",
    "tcar_asp.dialogue.commands",
    "tcar_asp.evaluation.commands",
)


class _Parser(argparse.ArgumentParser):
    """argparse that reports usage errors in one line with exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise TcarError(f"{self.prog}: {message} (see --help)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="tcar-asp", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"tcar-asp {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as err:
            if not err.name or not name.startswith(err.name):  # a missing dependency, not a missing command module
                raise
            continue
        module.register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    try:
        parser = build_parser()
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
    sys.exit(main())
