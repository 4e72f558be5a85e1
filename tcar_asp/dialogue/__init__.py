"""The dialogue: asking only what is needed, understanding replies, the conversation, chat.

``Conversation`` (turn by turn) and ``SimulatedParticipant`` (for evaluations)
are imported lazily so that the command line starts fast.
"""

from __future__ import annotations

from typing import Any

__all__ = ["Conversation", "SimulatedParticipant"]


def __getattr__(name: str) -> Any:
    if name == "Conversation":
        from .conversation import Conversation

        return Conversation
    if name == "SimulatedParticipant":
        from .participant import SimulatedParticipant

        return SimulatedParticipant
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
