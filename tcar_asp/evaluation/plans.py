"""``tcar-asp eval plans``: the paper's plan-generation tables, on HuRIC, for the four systems.

Every command is run against the world converted from its own semantic map,
by each system of :data:`SYSTEMS` (switches, not copies of code), under
cross-validation (parsers that never saw the command) and in-sample.  Each
gold task counts as identified, planned and - stricter than the paper -
correct when the plan reaches the goal the annotation gives through the same
templates (see :mod:`.gold`).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from tqdm import tqdm

from ..corpus import Command, load_corpus
from ..errors import InputError
from ..figures import png_path
from .gold import GoldRun, gold_run, participant_tasks
from .protocol import Protocol, parse_commands
from .report import failure_counts, format_table, gains, plot, tally, write_failures
from .scoring import TaskResult, score_command
from .systems import COMPLETE, SYSTEMS, SystemConfig, systems_named

PROTOCOL_CHOICES = {"cv": ("cv",), "in-sample": ("in_sample",), "both": ("cv", "in_sample")}


@dataclass
class Evaluation:
    groups: list[str]
    systems: tuple[SystemConfig, ...]
    settings: dict[str, dict] = field(default_factory=dict)
    #: protocol -> system key -> task results
    results: dict[str, dict[str, list[TaskResult]]] = field(default_factory=dict)

    def report(self) -> dict:
        return {p: {s: tally(rs, self.groups) for s, rs in per.items()} for p, per in self.results.items()}

    def failures(self) -> dict[str, dict[str, list[TaskResult]]]:
        return {p: {s: [r for r in rs if not r.correct] for s, rs in per.items()} for p, per in self.results.items()}

    def to_json(self) -> dict:
        report = self.report()
        data: dict = dict(report)
        data["settings"] = self.settings
        data["systems"] = {s.key: {"label": s.label, "dialogue": s.dialogue, "world_context": s.world_context,
                                   "pronouns": s.pronouns} for s in self.systems}
        data["gains"] = {p: gains(per, self.systems) for p, per in report.items()}
        data["failure_classes"] = {p: {s: failure_counts(rs) for s, rs in per.items()}
                                   for p, per in self.failures().items()}
        return data


def select(corpus: Sequence[Command], groups: Sequence[str] | None, limit: int | None,
           ids: Sequence[str] | None = None) -> list[Command]:
    known = sorted({c.group for c in corpus})
    if ids:
        missing = sorted(set(ids) - {c.id for c in corpus})
        if missing:
            raise InputError(f"no HuRIC command with id {', '.join(missing)}")
    if groups:
        unknown = [g for g in groups if g not in known]
        if unknown:
            raise InputError(f"unknown group {', '.join(unknown)} (known: {', '.join(known)})")
    chosen = [c for c in corpus if (not groups or c.group in groups) and (not ids or c.id in ids)]
    if limit is not None:
        if limit < 1:
            raise InputError("--limit must be at least 1")
        chosen = chosen[:limit]
    return chosen


def gold_runs(commands: Sequence[Command], progress: bool) -> tuple[dict[str, object], dict[str, GoldRun]]:
    """Each command's world and its gold run (the complete system on the annotation)."""
    from ..kb.semantic_map import world_from_command

    worlds, golds = {}, {}
    for c in tqdm(commands, desc="gold goals", unit="cmd", disable=not progress):
        worlds[c.id] = world_from_command(c)
        golds[c.id] = gold_run(c, worlds[c.id], COMPLETE.solve_options())
    return worlds, golds


def evaluate(commands: Sequence[Command], corpus: Sequence[Command], protocols: Sequence[Protocol],
             systems: Sequence[SystemConfig] = SYSTEMS, progress: bool = True) -> Evaluation:
    """Run every system on every command under every protocol; parse once per command and protocol."""
    from ..dialogue.participant import SimulatedParticipant
    from .runner import run_system

    groups = [g for g in sorted({c.group for c in corpus}) if any(c.group == g for c in commands)]
    ev = Evaluation(groups, tuple(systems))
    started = time.monotonic()
    worlds, golds = gold_runs(commands, progress)
    ev.settings["gold"] = {"commands": len(commands), "solved": sum(g.solved for g in golds.values()),
                           "seconds": round(time.monotonic() - started, 1)}
    for protocol in protocols:
        started = time.monotonic()
        parses = parse_commands(commands, corpus, protocol, progress=progress)
        per_system: dict[str, list[TaskResult]] = {s.key: [] for s in systems}
        for c in tqdm(commands, desc=f"solve ({protocol.name})", unit="cmd", disable=not progress):
            for system in systems:
                participant = SimulatedParticipant(participant_tasks(golds[c.id], worlds[c.id]))
                done = run_system(system, parses[c.id], worlds[c.id], participant)
                per_system[system.key] += score_command(c, golds[c.id], parses[c.id], done.run, done.unanswered)
        ev.results[protocol.name] = per_system
        ev.settings[protocol.name] = {**protocol.describe(), "commands": len(commands),
                                      "seconds": round(time.monotonic() - started, 1)}
    return ev


# --- command line ------------------------------------------------------------------------------

def register_eval(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "plans", help="plan generation on HuRIC for the paper's four systems (cv and in-sample)",
        description=__doc__.splitlines()[0])
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.add_argument("--protocol", choices=sorted(PROTOCOL_CHOICES), default="both",
                   help="cv: parsers that never saw the command; in-sample: one parser trained on all (default both)")
    p.add_argument("--folds", type=int, default=10, help="cross-validation folds (default 10)")
    p.add_argument("--seed", type=int, default=0, help="seed of the fold assignment (default 0)")
    p.add_argument("--tune", action="store_true",
                   help="tune the CRFs' regularization inside each training fold (slow; default: fixed values)")
    p.add_argument("--groups", nargs="+", metavar="GROUP", help="HuRIC groups to run (default all)")
    p.add_argument("--systems", nargs="+", metavar="SYSTEM",
                   help=f"systems to run (default all: {', '.join(s.key for s in SYSTEMS)})")
    p.add_argument("--limit", type=int, default=None, metavar="N", help="only the first N selected commands")
    p.add_argument("--commands", nargs="+", metavar="ID", help="only these HuRIC command ids (to work a failure down)")
    p.add_argument("--plot", type=Path, metavar="FILE.png", help="bar chart of plans per group and system")
    p.add_argument("--failures", type=Path, metavar="FILE",
                   help="the tasks not planned correctly with their reason class (.json: all systems; "
                        "else Markdown for the most complete system)")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.set_defaults(func=cmd_plans)


def cmd_plans(args: argparse.Namespace) -> int:
    if args.folds < 2:
        raise InputError("--folds must be at least 2")
    if args.plot is not None:
        png_path(args.plot)
    corpus = load_corpus()
    systems = systems_named(args.systems)
    commands = select(corpus, args.groups, args.limit, args.commands)
    protocols = [Protocol(name, args.folds, args.seed, args.tune) for name in PROTOCOL_CHOICES[args.protocol]]
    ev = evaluate(commands, corpus, protocols, systems, progress=not args.no_progress)
    report = ev.report()
    if args.plot is not None:
        plot(report, systems, ev.groups, args.plot)
    if args.failures is not None:
        write_failures(ev.failures(), systems, args.failures)
    if args.json:
        json.dump(ev.to_json(), sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(format_table(report, systems, ev.groups, ev.settings))
        counts = {p: failure_counts(per[systems[-1].key]) for p, per in ev.failures().items()}
        for p, c in counts.items():
            if c:
                sys.stdout.write(f"{systems[-1].label} ({p}) not correct: "
                                 + ", ".join(f"{k} {n}" for k, n in c.items()) + "\n")
    return 0
