"""PDDL export of an instruction: rules/domain.pddl and one problem per planned task.

Why per task: tasks are serialized (a later goal may undo an earlier one, "take
the pen and bring it to me"), so one PDDL goal cannot state the instruction;
each problem starts from the state clingo's plan for the earlier tasks led to,
which is also what makes the planners' plan lengths comparable task by task.
The facts come from the same logic program (rules/pddl.lp), pruned to the
relevant individuals; IRIs become PDDL names, kept in a map for reading plans back.
"""

from __future__ import annotations

import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import clingo

from .. import config
from ..errors import TcarError
from ..kb.fluents import local_name
from ..kb.world import World
from ..outcome import Hints, Outcome, Step
from ..tasks import ParsedInstruction
from .messages import text_of
from .solver import SolveOptions, solve_run

_BAD = re.compile(r"[^a-z0-9_]+")


def domain_file() -> Path:
    return config.rules_dir() / "domain.pddl"


@dataclass
class Names:
    """IRIs and literals <-> PDDL names (unique, lower-case, starting with a letter)."""

    to_pddl: dict[str, str] = field(default_factory=dict)
    to_term: dict[str, str] = field(default_factory=dict)

    def name(self, sym: clingo.Symbol) -> str:
        if sym.type == clingo.SymbolType.Function and not sym.arguments:
            return sym.name  # a constant of the domain (s_on, ...)
        value = text_of(sym)
        if value not in self.to_pddl:
            base = _BAD.sub("_", local_name(value).lower()).strip("_") or "x"
            base = base if base[0].isalpha() else "o_" + base
            name, i = base, 1
            while name in self.to_term:
                i += 1
                name = f"{base}_{i}"
            self.to_pddl[value], self.to_term[name] = name, value
        return self.to_pddl[value]

    def atom(self, pred: clingo.Symbol, args: clingo.Symbol) -> str:
        inner = " ".join([pred.name, *(self.name(a) for a in args.arguments)])
        return f"({inner})"


@dataclass
class TaskProblem:
    """One task as a PDDL problem, with the plan clingo found for it."""

    task: int
    text: str
    plan: list[Step]


@dataclass
class Export:
    outcome: Outcome
    problems: list[TaskProblem]
    names: Names


def _problem_text(name: str, objects: list[str], init: list[str], goal: list[str]) -> str:
    return "\n".join([
        f"(define (problem {name})", "  (:domain tcar-home)",
        "  (:objects " + " ".join(objects) + ")" if objects else "  (:objects)",
        "  (:init", *(f"    {a}" for a in sorted(set(init))), "  )",
        "  (:goal (and " + " ".join(sorted(set(goal))) + "))", ")", ""])


def build(parsed: ParsedInstruction, world: World, hints: Hints | None = None,
          options: SolveOptions | None = None) -> Export:
    """Plan with clingo, then read the PDDL facts of every task's start state from the same Control."""
    outcome, run = solve_run(parsed, world, hints, options)
    if outcome.status != "planned":
        raise TcarError(f"nothing to export: the instruction is {outcome.status}"
                        + (f" ({outcome.explanation or outcome.question.text})"
                           if outcome.explanation or outcome.question else ""))
    run.ground_later("pddl")
    syms = run.solve(run.settled) or []
    names = Names()
    facts = [s for s in syms if s.match("pddl_fact", 3)]
    statics = [names.atom(s.arguments[0], s.arguments[1]) for s in syms if s.match("pddl_static", 2)]
    problems = []
    for k, start, end in run.segments:
        init = statics + [names.atom(s.arguments[1], s.arguments[2]) for s in facts
                          if s.arguments[0].number == start]
        goal = [names.atom(s.arguments[1], s.arguments[2]) for s in syms
                if s.match("pddl_goal", 3) and s.arguments[0].number == k]
        goal += [names.atom(s.arguments[2], s.arguments[3]) for s in syms
                 if s.match("pddl_kept", 4) and s.arguments[0].number == k and s.arguments[1].number == end]
        objects = sorted(n for n in names.to_term)
        text = _problem_text(f"task{k}", objects, init, goal)
        problems.append(TaskProblem(k, text, outcome.plan[start:end]))
    # every problem declares every object named by any of them
    objects = sorted(names.to_term)
    for p in problems:
        p.text = re.sub(r"\(:objects[^)]*\)", "(:objects " + " ".join(objects) + ")", p.text, count=1)
    return Export(outcome, problems, names)


def export(parsed: ParsedInstruction, world: World, out_dir: Path | str,
           hints: Hints | None = None, options: SolveOptions | None = None) -> tuple[Path, Path]:
    """Write domain.pddl and problem.pddl (and problem-K.pddl for each later task) to ``out_dir``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = build(parsed, world, hints, options)
    if not result.problems:
        raise TcarError("nothing to export: the instruction needs no action")
    domain = out / "domain.pddl"
    shutil.copyfile(domain_file(), domain)
    for stale in out.glob("problem-*.pddl"):  # of an earlier, longer instruction
        stale.unlink()
    paths = []
    for i, p in enumerate(result.problems):
        path = out / ("problem.pddl" if i == 0 else f"problem-{i + 1}.pddl")
        path.write_text(p.text, encoding="utf-8")
        paths.append(path)
    return domain, paths[0]
