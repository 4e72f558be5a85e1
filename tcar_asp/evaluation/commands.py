"""``tcar-asp eval KIND``: one parser, each evaluation registered by the module that owns it."""

from __future__ import annotations

import argparse
import importlib

#: Modules exposing ``register_eval(subparsers)``.
EVALUATIONS = (
    "tcar_asp.nlu.evaluate",
    "tcar_asp.dialogue.evaluate",
    "tcar_asp.evaluation.plans",
)


def register(subparsers: argparse._SubParsersAction) -> None:
    ev = subparsers.add_parser("eval", help="reproduce the paper's evaluations (nlu, dialogue, plans)")
    sub = ev.add_subparsers(dest="eval_command", metavar="KIND", parser_class=type(ev))
    for name in EVALUATIONS:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as err:
            if not err.name or not name.startswith(err.name):
                raise
            continue
        module.register_eval(sub)
