"""Benchmarks of parse + solve (not a test): HuRIC latency, cold CLI, world size, clingo vs FD, compound.

    python benchmarks/solve_bench.py [--limit N] [--repeat R] [--sizes 10,30,100,300,1000]
                                     [--skip-fd] [--markdown FILE]

Protocol (printed with the numbers; every number is CPU-shared wall time, so
the machine load from ``os.getloadavg()`` is printed beside each part):
- HuRIC: every command of the bundled corpus (tcar_asp.corpus.load_corpus(),
  first --limit), on the world its semantic map converts to
  (world_from_command); one untimed warm-up solve per world, then one timed
  ``parser.parse(text)`` + ``solve``, text the command's words joined by spaces:
  the path of ``tcar-asp solve``, spaCy's analysis included (``parse_tokens``
  keeps the analysis of words it has seen, so timing it after the warm-up
  would leave spaCy out); median and p95 over commands, and the share of each
  status;
- cold CLI: ``python -m tcar_asp solve FILE --json`` (the code on PYTHONPATH, not
  whatever the ``tcar-asp`` script points at; its re-execution under the
  allocator included) as a subprocess on "Bring me the coke."
  (bundled world), one untimed run to fill the caches, then the
  median of --cold runs;
- world size: N objects no instruction mentions (label "thingI", on a random
  piece of furniture of the example world, seed 0); median of --repeat solves of
  "Bring me the coke" (hand-built parse, no parser time);
- clingo vs Fast Downward: the same instruction exported to PDDL (pddl.build,
  pruned to the relevant objects) at each size; clingo's time is the whole
  solve(); FD's the unified-planning OneshotPlanner call with the lama-first
  alias per problem (median of 3), next to FD on a one-action problem (its
  fixed cost: planner process start, translator, search start-up);
- compound: five tasks in one instruction (hand-built parse), median of
  --repeat solves; each task's plan length compared with an optimal planner
  (pyperplan's optimal search through unified-planning) on the exported problems;
- allocator: the benchmark re-executes itself under the C allocator
  ``TCAR_ASP_ALLOCATOR`` names (mimalloc by default), as the ``tcar-asp`` command
  does (tcar_asp/allocator.py), and prints which; ``TCAR_ASP_ALLOCATOR=system``
  measures the C library's malloc;
- machine speed, before and after each part: a fixed pure-Python loop (2 million
  additions, median of 3) and a reference solve ("Bring me the coke" on the
  bundled world, hand-built parse, median of 15).  This machine's speed has
  swung twofold within minutes; a latency is only comparable with another
  measured at a similar speed, so each part's numbers sit beside these two.
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

from tcar_asp import allocator

if __name__ == "__main__":
    allocator.start()  # as the command line does, before the heavy imports: this process under the allocator

from rdflib import Namespace  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests" / "logic"))

from build import EXAMPLE_WORLD, instruction as I  # noqa: E402
from tcar_asp.kb.world import load_world  # noqa: E402
from tcar_asp.logic import pddl  # noqa: E402
from tcar_asp.logic.solver import solve  # noqa: E402

sys.path.insert(0, str(HERE))
from logic_bench import grow, timed  # noqa: E402  (one way to grow a world and time a call)

TCAR = Namespace("https://w3id.org/tcar-asp/vocab#")
HOUSE = Namespace("https://w3id.org/tcar-asp/world/house#")

COKE = I("Bring me the coke.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"), "Theme": ("the coke", "coke")}))


def _bring(theme: str, to: tuple[str, str] = ("me", "me")) -> tuple:
    role = "Beneficiary" if to[0] == "me" else "Goal"
    return ("Bringing", "bring", {"Theme": (f"the {theme}", theme), role: to})


COMPOUND = I("Bring me the coke, bring the keys to the counter, bring the book to the nightstand, "
             "bring the mug to the sofa and bring the remote to the kitchen table.",
             _bring("coke"), _bring("keys", ("to the counter", "counter")),
             _bring("book", ("to the nightstand", "nightstand")), _bring("mug", ("to the sofa", "sofa")),
             _bring("remote", ("to the kitchen table", "table")))


def load() -> str:
    return "load {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def pct(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, max(0, round(q * (len(values) - 1))))]


def ms(seconds: float) -> str:
    return f"{1000 * seconds:.1f}"


class Report:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def __call__(self, line: str = "") -> None:
        print(line, flush=True)
        self.lines.append(line)


def speed(out: "Report", when: str) -> None:
    """The machine's speed now: an interpreter loop and a reference solve (see the protocol)."""
    def loop() -> int:
        total = 0
        for i in range(2_000_000):
            total += i
        return total
    py, _ = timed(loop, 3)
    world = load_world(EXAMPLE_WORLD)
    ref, _ = timed(lambda: solve(COKE, world), 15)
    out(f"\n_Machine speed {when}: Python loop {ms(py)} ms, reference solve {ms(ref)} ms ({load()})._")


# ---- parts ----

def huric(out: Report, limit: int | None) -> None:
    from tqdm import tqdm

    from tcar_asp.corpus import load_corpus
    from tcar_asp.kb.semantic_map import world_from_command
    from tcar_asp.nlu.parser import Parser

    parser = Parser.load()
    commands = load_corpus()[:limit] if limit else load_corpus()
    parser.parse(" ".join(commands[0].words))
    times, parse_times, statuses, skipped = [], [], Counter(), 0
    before = load()
    for c in tqdm(commands, desc="HuRIC", leave=False):
        try:
            world = world_from_command(c)
        except Exception:  # a map the converter refuses is not a latency sample
            skipped += 1
            continue
        text = " ".join(c.words)
        solve(parser.parse(text), world)  # warm-up: the world's facts, the caches
        t = time.perf_counter()
        parsed = parser.parse(text)  # analysed anew: parse() keeps no analysis
        t_parse = time.perf_counter()
        result = solve(parsed, world)
        times.append(time.perf_counter() - t)
        parse_times.append(t_parse - t)
        statuses[result.status] += 1
    n = len(times)
    out(f"\n## Warm end-to-end latency (parse + solve), HuRIC commands on their own maps ({before} -> {load()})\n")
    solve_times = [a - b for a, b in zip(times, parse_times)]
    out("| commands | part | median ms | p95 ms | max ms | goal |")
    out("|---|---|---|---|---|---|")
    for part, values in (("parse + solve", times), ("parse", parse_times), ("solve", solve_times)):
        out(f"| {n} (skipped {skipped}) | {part} | {ms(statistics.median(values))} | {ms(pct(values, 0.95))} | "
            f"{ms(max(values))} | {'median <= 30, p95 <= 100' if part == 'parse + solve' else ''} |")
    out("\n| status | share |")
    out("|---|---|")
    for status, k in statuses.most_common():
        out(f"| {status} | {100 * k / n:.1f}% |")


def cold(out: Report, runs: int) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "instruction.txt"
        path.write_text("Bring me the coke.\n")
        cmd = [sys.executable, "-m", "tcar_asp", "solve", str(path), "--json"]  # this checkout's code (PYTHONPATH)
        subprocess.run(cmd, capture_output=True, check=False)  # fills the model caches
        times, codes = [], set()
        before = load()
        for _ in range(runs):
            t = time.perf_counter()
            done = subprocess.run(cmd, capture_output=True, check=False)
            times.append(time.perf_counter() - t)
            codes.add(done.returncode)
    out(f"\n## Cold `tcar-asp solve` ({before} -> {load()})\n")
    out("| runs | median s | min s | max s | exit codes | goal |")
    out("|---|---|---|---|---|---|")
    out(f"| {runs} | {statistics.median(times):.2f} | {min(times):.2f} | {max(times):.2f} | "
        f"{sorted(codes)} | <= 2.5 s |")


def _fd(problem, alias: str = "lama-first"):
    from unified_planning.shortcuts import OneshotPlanner

    with OneshotPlanner(name="fast-downward", params={"fast_downward_alias": alias}) as planner:
        return planner.solve(problem)


_TRIVIAL = """(define (problem trivial) (:domain tcar-home)
  (:objects kitchen hallway)
  (:init (at_robot hallway) (reach hallway kitchen) (handempty))
  (:goal (and (at_robot kitchen))))
"""


def sizes(out: Report, sizes_: list[int], repeat: int, with_fd: bool) -> None:
    if with_fd:
        from unified_planning.io import PDDLReader
        from unified_planning.shortcuts import get_environment

        get_environment().credits_stream = None
        domain = pddl.domain_file().read_text()
        trivial = PDDLReader().parse_problem_string(domain, _TRIVIAL)
        t_fixed, _ = timed(lambda: _fd(trivial), 3)
    before = load()
    rows = []
    for n in sizes_:
        world = grow(load_world(EXAMPLE_WORLD), n)
        t_clingo, result = timed(lambda: solve(COKE, world), repeat)
        row = [str(n), ms(t_clingo), f"{result.status} {len(result.plan)}"]
        if with_fd:
            export = pddl.build(COKE, world)
            t_fd, steps = 0.0, 0
            for problem in export.problems:
                prob = PDDLReader().parse_problem_string(domain, problem.text)
                t, plan = timed(lambda: _fd(prob), 3)
                t_fd += t
                steps += len(plan.plan.actions) if plan.plan else 0
            row += [ms(t_fd), str(steps), f"{t_clingo / t_fd:.2f}"]
        rows.append(row)
    out(f"\n## Planning time against world size: 'Bring me the coke' + N unmentioned objects "
        f"({before} -> {load()})\n")
    if with_fd:
        out(f"Fast Downward's fixed cost (a one-action problem, same call): {ms(t_fixed)} ms.\n")
        out("| N | clingo solve() ms | clingo | FD lama-first ms | FD steps | clingo/FD |")
        out("|---|---|---|---|---|---|")
    else:
        out("| N | clingo solve() ms | clingo |")
        out("|---|---|---|")
    for row in rows:
        out("| " + " | ".join(row) + " |")


def compound(out: Report, repeat: int, verify: bool) -> None:
    world = load_world(EXAMPLE_WORLD)
    before = load()
    t, result = timed(lambda: solve(COMPOUND, world), repeat)
    out(f"\n## Compound instruction: 5 Bringing tasks ({before} -> {load()})\n")
    line = f"| {len(COMPOUND.tasks)} | {len(result.plan)} | {result.status} | {ms(t)} | <= 2000 |"
    out("| tasks | steps | status | median ms | goal ms |")
    out("|---|---|---|---|---|")
    out(line)
    if not verify:
        return
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    domain = pddl.domain_file().read_text()
    export = pddl.build(COMPOUND, world)
    out("\n| task | clingo steps | optimal (pyperplan-opt) steps |")
    out("|---|---|---|")
    for problem in export.problems:
        prob = PDDLReader().parse_problem_string(domain, problem.text)
        with OneshotPlanner(name="pyperplan-opt") as planner:
            opt = planner.solve(prob)
        out(f"| {problem.task} | {len(problem.plan)} | {len(opt.plan.actions) if opt.plan else 'none'} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--limit", type=int, default=None, help="the first N HuRIC commands only")
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--cold", type=int, default=5)
    ap.add_argument("--sizes", default="10,30,100,300,1000")
    ap.add_argument("--skip-fd", action="store_true")
    ap.add_argument("--skip-huric", action="store_true")
    ap.add_argument("--markdown", type=Path, help="also write the tables to this file")
    args = ap.parse_args()
    out = Report()
    out(f"Run {datetime.datetime.now().isoformat(timespec='minutes')} on {platform.node()}, "
        f"{os.cpu_count()} CPUs, Python {platform.python_version()}, {load()}; "
        f"allocator {allocator.describe()}.")
    speed(out, "at the start")
    if not args.skip_huric:
        huric(out, args.limit)
        speed(out, "after the HuRIC part")
    cold(out, args.cold)
    sizes(out, [int(s) for s in args.sizes.split(",")], args.repeat, not args.skip_fd)
    compound(out, args.repeat, not args.skip_fd)
    speed(out, "at the end")
    if args.markdown:
        args.markdown.write_text("\n".join(out.lines) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
