"""The paper's four systems (Table "Different methods used for task understanding and plan generation").

They differ only by switches, so one code path runs all of them: the
dialogue for missing arguments (the simulated participant answers), the
templates checked against the world model (Algorithm 1 and inference from
the world) and pronoun resolution.  Each later system adds one switch to the
one before, which is what lets the evaluation say how much each addition is
worth.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SystemConfig:
    key: str  # used on the command line and in the JSON report
    label: str  # as the paper names it
    dialogue: bool
    world_context: bool
    pronouns: bool

    def solve_options(self):
        """The logic program's switches for this system."""
        from ..logic.solver import SolveOptions

        return SolveOptions(use_world_context=self.world_context, resolve_pronouns=self.pronouns)


SYSTEMS: tuple[SystemConfig, ...] = (
    SystemConfig("baseline", "Baseline", dialogue=False, world_context=False, pronouns=False),
    SystemConfig("idp0", "TCAR-IdP0", dialogue=True, world_context=False, pronouns=False),
    SystemConfig("idpc", "TCAR-IdPc", dialogue=True, world_context=True, pronouns=False),
    SystemConfig("complete", "Complete", dialogue=True, world_context=True, pronouns=True),
)

#: The system whose runs give the gold goals, and whose failures are listed.
COMPLETE = SYSTEMS[-1]


def systems_named(keys: list[str] | None) -> tuple[SystemConfig, ...]:
    """The systems chosen on the command line, in the paper's order."""
    if not keys:
        return SYSTEMS
    known = {s.key: s for s in SYSTEMS}
    unknown = [k for k in keys if k not in known]
    if unknown:
        from ..errors import InputError

        raise InputError(f"unknown system {', '.join(unknown)} (known: {', '.join(known)})")
    return tuple(s for s in SYSTEMS if s.key in keys)
