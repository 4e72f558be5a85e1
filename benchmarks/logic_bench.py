"""Benchmarks of the logic program (not a test): latency, world-size scaling, clingo vs Fast Downward.

    python benchmarks/logic_bench.py [--world W.ttl] [--repeat N] [--sizes 10,100,1000] [--skip-fd]

Protocol (printed with the numbers):
- warm latency: solve() on hand-built parses of the conformance instructions,
  after one warm-up call; median over --repeat runs per instruction;
- world size: N unrelated objects (rdfs:label "thingI", on a random piece of
  furniture, seed 0) added to the world; median solve time of "Bring me the coke";
- clingo vs Fast Downward: the same pruned PDDL problems (pddl.build); clingo's
  time is the whole solve() of the instruction, FD's the unified-planning call
  with the lama-first alias (translator and search, one process per problem);
- compound: five Bringing tasks in one instruction (about 30 steps).
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

from rdflib import RDF, RDFS, Literal, Namespace

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests" / "logic"))

from build import EXAMPLE_WORLD, instruction as I  # noqa: E402
from tcar_asp.kb.world import load_world  # noqa: E402
from tcar_asp.logic import pddl  # noqa: E402
from tcar_asp.logic.solver import solve  # noqa: E402
from tcar_asp.outcome import Hints  # noqa: E402

TCAR = Namespace("https://w3id.org/tcar-asp/vocab#")
HOUSE = Namespace("https://w3id.org/tcar-asp/world/house#")


def bring(theme: str, to: tuple[str, str] = ("me", "me")) -> tuple:
    role = "Beneficiary" if to[0] == "me" else "Goal"
    return ("Bringing", "bring", {"Theme": (f"the {theme}", theme), role: to})


CASES = [
    (I("Turn on the tv.", ("Change_operational_state", "Turn", {"Operational_state": ("on", "on"),
                                                                "Device": ("the tv", "tv")})), None),
    (I("Bring me the book.", bring("book")), None),
    (I("Take the mug and bring it to me.", ("Taking", "Take", {"Theme": ("the mug", "mug")}),
       ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")})), None),
    (I("Bring me the coke.", bring("coke")), None),
    (I("Where is the remote?", ("Being_located", "is", {"Theme": ("the remote", "remote")})), None),
    (I("Bring me the umbrella.", bring("umbrella")), None),
    (I("Put it on the bookshelf.", ("Placing", "Put", {"Theme": ("it", "it"), "Goal": ("on the bookshelf", "bookshelf")})), None),
    (I("Put it on the bookshelf.", ("Placing", "Put", {"Theme": ("it", "it"), "Goal": ("on the bookshelf", "bookshelf")})),
     Hints(arguments={(0, "Theme"): "the keys"})),
]

COMPOUND = I("Bring me the book, bring the mug to the counter, bring the coke to the bookshelf, "
             "bring the keys to the sofa and bring the remote to the kitchen table.",
             bring("book"), bring("mug", ("to the counter", "counter")), bring("coke", ("to the bookshelf", "bookshelf")),
             bring("keys", ("to the sofa", "sofa")), bring("remote", ("to the kitchen table", "table")))


def timed(fn, repeat: int) -> tuple[float, object]:
    result = fn()  # warm-up
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), result


def grow(world, n: int, seed: int = 0):
    rng = random.Random(seed)
    furniture = sorted(world.graph.subjects(RDF.type, TCAR.Furniture))
    for i in range(n):
        o = HOUSE[f"bench_thing{i}"]
        world.graph.add((o, RDF.type, TCAR.Object))
        world.graph.add((o, RDFS.label, Literal(f"thing{i}")))
        world.graph.add((o, TCAR.at, rng.choice(furniture)))
    return world


def latency(world_path: Path, repeat: int) -> None:
    world = load_world(world_path)
    print(f"\n## warm latency (median of {repeat} runs after a warm-up), world {world_path.name}")
    medians = []
    for parsed, hints in CASES:
        med, out = timed(lambda: solve(parsed, world, hints), repeat)
        medians.append(med)
        print(f"  {1000 * med:7.1f} ms  {out.status:12s} {len(out.plan):2d} steps  {parsed.text}")
    print(f"  median over instructions: {1000 * statistics.median(medians):.1f} ms (goal <= 30 ms)")


def scaling(world_path: Path, sizes: list[int], repeat: int) -> None:
    print(f"\n## world size: 'Bring me the coke' with N unrelated objects (median of {repeat})")
    for n in sizes:
        world = grow(load_world(world_path), n)
        med, out = timed(lambda: solve(CASES[3][0], world), repeat)
        print(f"  N={n:5d}: {1000 * med:7.1f} ms  {out.status} {len(out.plan)} steps")


def compound(world_path: Path, repeat: int) -> None:
    world = load_world(world_path)
    med, out = timed(lambda: solve(COMPOUND, world), repeat)
    print(f"\n## compound: 5 tasks, {len(out.plan)} steps, {out.status}: {1000 * med:.1f} ms "
          f"(median of {repeat}; goal <= 2 s)")


def versus_fd(world_path: Path, repeat: int) -> None:
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    world = load_world(world_path)
    domain = pddl.domain_file().read_text()
    print("\n## clingo (whole solve) vs Fast Downward lama-first (same pruned problems, via unified-planning)")
    ratios = []
    for parsed, hints in [c for c in CASES if c[0].text not in ("Where is the remote?", "Bring me the umbrella.")
                          and not (c[0].text.startswith("Put it") and c[1] is None)] + [(COMPOUND, None)]:
        t_clingo, _ = timed(lambda: solve(parsed, world, hints), repeat)
        export = pddl.build(parsed, world, hints)
        t_fd, fd_steps = 0.0, 0
        for problem in export.problems:
            prob = PDDLReader().parse_problem_string(domain, problem.text)

            def run_fd():
                with OneshotPlanner(name="fast-downward", params={"fast_downward_alias": "lama-first"}) as planner:
                    return planner.solve(prob)
            t, result = timed(run_fd, max(1, repeat // 5))
            t_fd += t
            fd_steps += len(result.plan.actions) if result.plan else 0
        ratios.append(t_clingo / t_fd)
        print(f"  clingo {1000 * t_clingo:7.1f} ms ({len(export.outcome.plan)} steps)  "
              f"FD {1000 * t_fd:7.1f} ms ({fd_steps} steps)  ratio {t_clingo / t_fd:.2f}  {parsed.text[:50]}")
    print(f"  median ratio clingo/FD: {statistics.median(ratios):.2f} (goal <= 1.0)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", type=Path, default=EXAMPLE_WORLD)
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--sizes", default="10,100,1000")
    ap.add_argument("--skip-fd", action="store_true")
    args = ap.parse_args()
    latency(args.world, args.repeat)
    scaling(args.world, [int(s) for s in args.sizes.split(",")], max(3, args.repeat // 3))
    compound(args.world, max(3, args.repeat // 3))
    if not args.skip_fd:
        versus_fd(args.world, max(3, args.repeat // 3))
    return 0


if __name__ == "__main__":
    sys.exit(main())
