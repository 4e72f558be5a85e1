"""The same instruction on the same world gives the same plan in every process.

Among equally short plans the solver takes the first it finds, which hangs on the order the
world's facts enter the Control in.  That order had followed sets of strings, whose order
changes with Python's hash seed and with what the process did before: "bring me the mug"
went by the hallway in one process and by the dining room in another.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

_SCRIPT = r"""
import sys
sys.path.insert(0, sys.argv[2])
if sys.argv[1] == "busy":  # strings and symbols made before, as by the solves of earlier instructions
    import clingo
    junk = {f"s{i}": clingo.Function("p", [clingo.String(f"s{i}")]) for i in range(5000)}
from build import W, instruction
from tcar_asp.kb.world import load_world
from tcar_asp.logic.solver import solve
from tcar_asp.logic.program import Facts

seen = []
load = Facts.load
Facts.load = lambda self, ctl: (seen.append([str(s) for s in self.symbols()]), load(self, ctl))[1]
out = solve(instruction("Bring me the mug.", ("Bringing", "Bring", {"Beneficiary": ("me", "me"),
                                                                     "Theme": ("the mug", "mug")})),
            load_world(None))
print(" ".join(f"{s.action}({','.join(a.rsplit('#', 1)[-1] for a in s.args)})" for s in out.plan))
print("\n".join(seen[-1]))
"""


def _run(state: str, seed: str) -> list[str]:
    env = {**os.environ, "PYTHONHASHSEED": seed}
    done = subprocess.run([sys.executable, "-c", _SCRIPT, state, str(Path(__file__).parent)], capture_output=True,
                          text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def test_the_plan_and_the_order_of_the_worlds_facts_are_the_same_in_every_process():
    runs = [_run(state, seed) for state, seed in (("idle", "0"), ("busy", "10"), ("idle", "12"))]
    assert runs[0][0].startswith("move(kitchen_table) pick(mug,kitchen_table)") and len(runs[0]) > 100
    assert runs[1] == runs[0] and runs[2] == runs[0]
