"""Counting, printing and plotting plan-generation results: the paper's Tables and a bar chart.

Counts are kept per protocol, system and group, with the group ``all`` for
the whole selection, in the JSON shape other tools read
(``report[protocol][system][group][count]``).
"""

from __future__ import annotations

import json
from collections import Counter, defaultdict
from pathlib import Path
from typing import Iterable, Sequence

from ..figures import pyplot, save_png
from .scoring import CLASSES, TaskResult
from .systems import SystemConfig

ALL = "all"
COUNTS = ("commands", "tasks", "identified", "parser_identified", "planned", "correct", "unsupported",
          "unsupported_handled")
PROTOCOL_LABELS = {"cv": "cross-validation", "in_sample": "in-sample"}


def tally(results: Iterable[TaskResult], groups: Sequence[str]) -> dict[str, dict[str, int]]:
    """group -> counts, with ``all`` summing the groups."""
    table: dict[str, Counter] = {g: Counter() for g in (*groups, ALL)}
    seen: dict[str, set[str]] = defaultdict(set)
    for r in results:
        for g in (r.group, ALL):
            t = table.setdefault(g, Counter())
            seen[g].add(r.command)
            t["tasks"] += 1
            t["identified"] += r.identified
            t["parser_identified"] += r.parser_identified
            t["planned"] += r.planned
            t["correct"] += r.correct
            if r.kind == "unsupported":
                t["unsupported"] += 1
                t["unsupported_handled"] += r.correct
    return {g: {k: (len(seen[g]) if k == "commands" else int(table[g][k])) for k in COUNTS} for g in table}


def failure_counts(results: Iterable[TaskResult]) -> dict[str, int]:
    counts = Counter(r.failure for r in results if r.failure)
    return {c: counts[c] for c in CLASSES if counts[c]}


def pct(n: int, d: int) -> str:
    return f"{100.0 * n / d:.1f}%" if d else "-"


def format_table(report: dict, systems: Sequence[SystemConfig], groups: Sequence[str],
                 settings: dict) -> str:
    """The terminal table: one block per protocol, rows per system and group."""
    lines = []
    for protocol, per_system in report.items():
        s = settings.get(protocol, {})
        how = f"{s.get('folds')} folds, seed {s.get('seed')}" if protocol == "cv" else "trained on all commands"
        lines.append(f"== {PROTOCOL_LABELS.get(protocol, protocol)} ({how}) ==")
        lines.append(f"{'system':<11}{'group':<11}{'cmds':>5}{'tasks':>6}{'identified':>17}"
                     f"{'planned':>17}{'correct':>17}")
        for system in systems:
            if system.key not in per_system:
                continue
            for g in (*groups, ALL):
                c = per_system[system.key].get(g)
                if not c or not c["tasks"]:
                    continue
                cell = lambda k: f"{c[k]:>5} {pct(c[k], c['tasks']):>7}"  # noqa: E731
                lines.append(f"{system.label:<11}{g:<11}{c['commands']:>5}{c['tasks']:>6}    {cell('identified')}"
                             f"    {cell('planned')}    {cell('correct')}")
            lines.append("")
        lines += _gains(per_system, systems)
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def gains(per_system: dict, systems: Sequence[SystemConfig]) -> list[dict]:
    """What each system adds to the one before it, overall, in points of tasks planned and correct."""
    out = []
    present = [s for s in systems if s.key in per_system]
    for before, after in zip(present, present[1:]):
        a, b = per_system[before.key][ALL], per_system[after.key][ALL]
        row = {"from": before.key, "to": after.key}
        for k in ("planned", "correct"):
            row[k] = b[k] - a[k]
            row[f"{k}_points"] = round(100.0 * (b[k] / b["tasks"] - a[k] / a["tasks"]), 1) if a["tasks"] else 0.0
        out.append(row)
    return out


def _gains(per_system: dict, systems: Sequence[SystemConfig]) -> list[str]:
    labels = {s.key: s.label for s in systems}
    return [f"{labels[g['from']]} -> {labels[g['to']]}: planned {g['planned']:+d} tasks "
            f"({g['planned_points']:+.1f} points), correct {g['correct']:+d} ({g['correct_points']:+.1f} points)"
            for g in gains(per_system, systems)]


def plot(report: dict, systems: Sequence[SystemConfig], groups: Sequence[str], path: Path) -> None:
    """Bars of correct plans (solid) over tasks with a plan (light), per group and system, one panel a protocol."""
    plt = pyplot()
    protocols = list(report)
    cols = [*groups, ALL]
    fig, axes = plt.subplots(len(protocols), 1, figsize=(max(7, 1.3 * len(cols) + 2), 3.6 * len(protocols)),
                             squeeze=False)
    width = 0.8 / max(1, len(systems))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, protocol in zip(axes[:, 0], protocols):
        for n, system in enumerate(systems):
            if system.key not in report[protocol]:
                continue
            rows = [report[protocol][system.key].get(g, {}) for g in cols]
            xs = [i + (n - (len(systems) - 1) / 2) * width for i in range(len(cols))]
            share = lambda k: [100.0 * r.get(k, 0) / r["tasks"] if r.get("tasks") else 0 for r in rows]  # noqa: E731
            colour = colours[n % len(colours)]
            ax.bar(xs, share("planned"), width, color=colour, alpha=0.3)
            ax.bar(xs, share("correct"), width, color=colour, label=system.label)
        ax.set_xticks(range(len(cols)), cols)
        ax.set_ylim(0, 112)
        ax.set_yticks(range(0, 101, 20))
        ax.set_ylabel("% of tasks")
        ax.set_title(f"Correct plans (solid) and plans (light), {PROTOCOL_LABELS.get(protocol, protocol)}")
        ax.grid(axis="y", alpha=0.3)
        ax.legend(loc="upper left", fontsize=8, ncol=len(systems), frameon=False)
    fig.tight_layout()
    save_png(fig, path)


def write_failures(failures: dict[str, dict[str, list[TaskResult]]], systems: Sequence[SystemConfig],
                   path: Path) -> None:
    """The tasks that are not correct: JSON for all systems (``.json``), else a Markdown list per class."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".json":
        data = {p: {s: [r.to_json() for r in rs] for s, rs in per.items()} for p, per in failures.items()}
        path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
        return
    path.write_text(failures_markdown(failures, systems), encoding="utf-8")


def failures_markdown(failures: dict[str, dict[str, list[TaskResult]]], systems: Sequence[SystemConfig]) -> str:
    """The most complete system's failures, grouped by class, largest class first."""
    labels = {s.key: s.label for s in systems}
    lines = []
    for protocol, per_system in failures.items():
        key = next((s.key for s in reversed(systems) if s.key in per_system), None)
        if key is None:
            continue
        rs = per_system[key]
        lines.append(f"## {labels[key]}, {PROTOCOL_LABELS.get(protocol, protocol)}: {len(rs)} tasks not correct\n")
        by_class: dict[str, list[TaskResult]] = defaultdict(list)
        for r in rs:
            by_class[r.failure or "?"].append(r)
        for cls, items in sorted(by_class.items(), key=lambda kv: -len(kv[1])):
            lines.append(f"### {cls} ({len(items)})\n")
            lines.append("| command | group | task | frame | status | what happened |")
            lines.append("|---|---|---|---|---|---|")
            for r in sorted(items, key=lambda r: (r.group, _num(r.command), r.task)):
                detail = r.detail.replace("|", "\\|").replace("\n", " ")
                lines.append(f"| {r.command} | {r.group} | {r.task} | {r.frame} | {r.status} | {detail} |")
            lines.append("")
    return "\n".join(lines)


def _num(s: str):
    return (0, int(s)) if s.isdigit() else (1, s)
