#!/usr/bin/env python3
"""Benchmark: translating a generated world into the planner's facts (kb/fluents/*.rq), 1,000 to 10,000 objects.

Goal: at most 1 s for 10,000 objects, growing linearly.  Each size is timed
on fresh copies of the world, so no view or fact cache from an earlier run
helps; "cold" includes building the query view (world + vocabulary), "warm
view" only the queries and the clingo symbols.  Wall and CPU time are both
reported: on a shared machine CPU time is the steadier of the two.

    python3 benchmarks/kb_fluents.py                      # 1k, 2k, 5k, 10k with pyoxigraph
    python3 benchmarks/kb_fluents.py --engine rdflib --sizes 1000 2000
    python3 benchmarks/kb_fluents.py --load               # also parse the world from a Turtle file
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from rdflib import RDF, RDFS, SKOS, Literal, Namespace

from tcar_asp.kb import view as view_module
from tcar_asp.kb.fluents import world_facts
from tcar_asp.kb.world import TCAR, World, load_world, new_graph

W = Namespace("https://example.org/bench#")


def generate(objects: int) -> World:
    """A house with ``objects`` objects: one room per 200, one piece of furniture per 10 (every fifth a
    closed container), a device per 20, two people, the speaker and the robot."""
    g = new_graph({"w": str(W)})
    rooms = [W[f"room{i}"] for i in range(max(5, objects // 200))]
    for i, room in enumerate(rooms):
        g.add((room, RDF.type, TCAR.Room))
        g.add((room, RDFS.label, Literal(f"room {i}")))
        if i:
            g.add((room, TCAR.connectedTo, rooms[i - 1]))
    places = [W[f"place{i}"] for i in range(max(10, objects // 10))]
    for i, place in enumerate(places):
        container = i % 5 == 0
        g.add((place, RDF.type, TCAR.Container if container else TCAR.Furniture))
        g.add((place, RDFS.label, Literal(f"place {i}")))
        g.add((place, TCAR.inRoom, rooms[i % len(rooms)]))
        if container:
            g.add((place, TCAR.state, Literal("closed")))
    for i in range(max(1, objects // 20)):
        device = W[f"device{i}"]
        g.add((device, RDF.type, TCAR.Device))
        g.add((device, RDFS.label, Literal(f"device {i}")))
        g.add((device, TCAR.inRoom, rooms[i % len(rooms)]))
        g.add((device, TCAR.state, Literal("off")))
    for i in range(objects):
        thing = W[f"thing{i}"]
        g.add((thing, RDF.type, TCAR.Object))
        g.add((thing, RDFS.label, Literal(f"thing {i}")))
        if i % 4 == 0:
            g.add((thing, SKOS.altLabel, Literal(f"item {i}")))
        g.add((thing, TCAR.at, places[i % len(places)]))
    for name, cls in (("robot", TCAR.Robot), ("me", TCAR.Speaker), ("ann", TCAR.Person), ("bo", TCAR.Person)):
        g.add((W[name], RDF.type, cls))
        g.add((W[name], RDFS.label, Literal(name)))
        g.add((W[name], TCAR.inRoom, rooms[0]))
        g.add((W[name], TCAR.at, rooms[0]))
    return World(g, None, {"w": str(W)})


def timed(fn) -> tuple[float, float, object]:
    wall, cpu = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - wall, time.process_time() - cpu, out


def measure(world: World, repeat: int) -> dict[str, float]:
    cold_wall, cold_cpu, warm_wall, warm_cpu = [], [], [], []
    facts = 0
    for _ in range(repeat):
        fresh = world.copy()
        wall, cpu, out = timed(lambda: world_facts(fresh))
        cold_wall.append(wall)
        cold_cpu.append(cpu)
        facts = len(out)
        fresh._facts = None  # keep the view, drop the facts
        wall, cpu, _ = timed(lambda: world_facts(fresh))
        warm_wall.append(wall)
        warm_cpu.append(cpu)
    med = statistics.median
    return {"triples": len(world.graph), "facts": facts, "cold_wall": med(cold_wall), "cold_cpu": med(cold_cpu),
            "warm_wall": med(warm_wall), "warm_cpu": med(warm_cpu)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000, 5000, 10000])
    parser.add_argument("--repeat", type=int, default=3, help="runs per size (median reported)")
    parser.add_argument("--engine", choices=["pyoxigraph", "rdflib"], default="pyoxigraph")
    parser.add_argument("--load", action="store_true", help="also time load_world() of the world as Turtle")
    args = parser.parse_args(argv)
    if args.engine == "rdflib":
        view_module.ox = None
    elif not view_module.fast_engine():
        print("pyoxigraph is not installed (pip install 'tcar-asp[stores]'); use --engine rdflib", file=sys.stderr)
        return 2
    print(f"engine: {args.engine}; median of {args.repeat} runs on fresh copies; times in seconds")
    print(f"{'objects':>8} {'triples':>8} {'facts':>7} {'cold wall':>10} {'cold cpu':>9} "
          f"{'warm wall':>10} {'warm cpu':>9} {'us/object':>10}" + (f" {'load':>7}" if args.load else ""))
    base = None
    for n in args.sizes:
        world = generate(n)
        r = measure(world, args.repeat)
        line = (f"{n:>8} {r['triples']:>8} {r['facts']:>7} {r['cold_wall']:>10.3f} {r['cold_cpu']:>9.3f} "
                f"{r['warm_wall']:>10.3f} {r['warm_cpu']:>9.3f} {1e6 * r['cold_cpu'] / n:>10.1f}")
        if args.load:
            with tempfile.TemporaryDirectory() as d:
                path = world.save(Path(d) / "world.ttl")
                line += f" {timed(lambda: load_world(path))[0]:>7.3f}"
        print(line, flush=True)
        base = base or (n, r["cold_cpu"])
    if len(args.sizes) > 1:
        n0, t0 = base
        print(f"growth {args.sizes[0]} -> {args.sizes[-1]} objects: x{args.sizes[-1] / n0:.0f} objects, "
              f"x{r['cold_cpu'] / t0:.1f} cold CPU time (linear would be x{args.sizes[-1] / n0:.0f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
