"""One system on one parsed command: solve, and while it asks, let the simulated participant answer.

The paper's systems use dialogue only for missing information (the task
type dialogue is evaluated on its own), so the loop here asks the logic
program's questions of the participant and folds the replies back as
:class:`Hints`, as the conversation does, starting from the parse the
protocol made (HuRIC's own tokens, the same parse for every system) rather
than from text the conversation would parse again.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

from ..dialogue.answers import classify as classify_reply
from ..kb.world import World
from ..outcome import Hints
from ..tasks import ParsedInstruction
from .goals import SolvedRun, solve_goals
from .systems import SystemConfig

#: Questions answered per command before giving up (a participant who keeps answering
#: a question that comes back is not helping).
MAX_TURNS = 6


@dataclass
class SystemRun:
    run: SolvedRun
    turns: int  # questions answered
    unanswered: str | None  # why a pending question stayed open


def run_system(system: SystemConfig, parsed: ParsedInstruction, world: World, participant) -> SystemRun:
    """Run ``system`` on a parse; ``participant(question, outcome)`` answers when the system has dialogue."""
    options = system.solve_options()
    hints = Hints()
    dialogue: list[dict[str, str]] = []
    turns = 0
    while True:
        run = solve_goals(copy.deepcopy(parsed), world, hints, options)
        parsed, hints = run.parsed or parsed, run.hints or hints  # as solved: the next answer is about these
        out = run.outcome
        out.dialogue = list(dialogue)
        if out.status != "needs_input" or out.question is None:
            return SystemRun(run, turns, None)
        if not system.dialogue:
            return SystemRun(run, turns, "no dialogue in this system")
        if turns >= MAX_TURNS:
            return SystemRun(run, turns, f"still asking after {turns} answers")
        q = out.question
        reply = participant(q, out)
        if reply is None:
            why = ("its words are in the instruction or the annotation has no such element"
                   if q.kind == "missing" else "it answers only missing arguments")
            return SystemRun(run, turns, f"the participant does not answer ({why})")
        dialogue.append({"robot": q.text, "human": reply})
        turns += 1
        key = (q.task or 0, q.role or "")
        if q.kind == "which" and reply in q.candidates:
            hints.referents[key] = reply
        else:
            hints.arguments[key] = classify_reply(reply).phrase or reply
