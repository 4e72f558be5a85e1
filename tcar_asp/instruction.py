"""Reading an instruction from a file or standard input, for every command that takes one."""

from __future__ import annotations

import sys
from pathlib import Path

from .errors import InputError


def read_instruction(name: str) -> str:
    """The instruction in file ``name`` (``-`` is standard input), stripped; empty is an error."""
    try:
        text = sys.stdin.read() if name == "-" else Path(name).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"{name}: cannot read the instruction: {err}") from None
    if not text.strip():
        raise InputError(f"{name}: the instruction is empty")
    return text.strip()
