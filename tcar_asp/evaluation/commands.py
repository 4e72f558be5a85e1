"""``tcar-asp eval KIND``: one parser, each evaluation registered by the module that owns it."""

from __future__ import annotations

import argparse
import sys

#: Each evaluation and the module exposing its ``register_eval(subparsers)``.
EVALUATIONS = {
    "nlu": "tcar_asp.nlu.evaluate",
    "dialogue": "tcar_asp.dialogue.evaluate",
    "plans": "tcar_asp.evaluation.plans",
}


def register(subparsers: argparse._SubParsersAction) -> None:
    from ..cli import import_command_module

    ev = subparsers.add_parser("eval", help="reproduce the paper's evaluations (nlu, dialogue, plans)")
    sub = ev.add_subparsers(dest="eval_command", metavar="KIND", parser_class=type(ev))
    argv = sys.argv[1:]
    named = next((a for a in argv[argv.index("eval") + 1:] if not a.startswith("-")), None) if "eval" in argv else None
    modules = (EVALUATIONS[named],) if named in EVALUATIONS else tuple(EVALUATIONS.values())
    for name in modules:
        module = import_command_module(name)
        if module is not None:
            module.register_eval(sub)
