"""Talking on a terminal: reading lines (with editing and history on a real terminal) and showing outcomes.

On a terminal, prompt_toolkit gives line editing and a history kept in the
cache folder across sessions; piped input falls back to ``input()`` so
scripts can drive ``tcar-asp chat`` too.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Callable, TextIO

from .. import config
from ..errors import TcarError
from ..outcome import Outcome, Question
from .answers import is_quit
from .conversation import Conversation
from .templates import section

HISTORY_FILE = "chat-history"


def history_path() -> Path:
    """Where the chat's line history is kept: ``TCAR_ASP_CHAT_HISTORY``, else the cache folder."""
    named = os.environ.get("TCAR_ASP_CHAT_HISTORY")
    return Path(named) if named else config.cache_dir() / HISTORY_FILE


def _is_terminal() -> bool:
    return sys.stdin.isatty() and sys.stdout.isatty()


class LineReader:
    """One line at a time from the person; None at end of input (Ctrl-D, end of a pipe)."""

    def __init__(self, terminal: bool | None = None):
        self._session = None
        if _is_terminal() if terminal is None else terminal:
            from prompt_toolkit import PromptSession
            from prompt_toolkit.history import FileHistory

            self._session = PromptSession(history=FileHistory(str(history_path())))

    def read(self, prompt: str) -> str | None:
        try:
            if self._session is not None:
                return self._session.prompt(prompt)
            return input(prompt)
        except EOFError:
            return None


def _chat_words() -> dict[str, str]:
    return {"prompt": "> ", "robot": "", "greeting": "", "farewell": ""} | section("chat")


def terminal_answerer(reader: LineReader, out: TextIO = sys.stdout,
                      said: list[str] | None = None) -> Callable[[Question, Outcome], str | None]:
    """Ask each question on the terminal (``solve`` with no --answers on a terminal).

    In a chat (``said``, the remarks made so far) the robot's new remarks come before the question
    they lead to ("I take that as a new instruction.", then what it asks of that one), not after
    the whole exchange; ``solve`` prints them all in its account instead."""
    words = _chat_words()

    def answer(question: Question, outcome: Outcome) -> str | None:
        if said is not None:
            _remark(outcome.notes, said, words, out)
        print(f"{words['robot']}{question.text}", file=out, flush=True)
        return reader.read(words["prompt"])

    return answer


def _remark(notes: list[str], said: list[str], words: dict[str, str], out: TextIO) -> None:
    """Say the notes not said yet, once each."""
    for note in notes:
        if note not in said:
            said.append(note)
            print(f"{words['robot']}{note}", file=out)


# --- showing an outcome ------------------------------------------------------------------------------

def short(value: str) -> str:
    """An IRI by its local name, so plans stay readable; literals unchanged."""
    return value.rsplit("#", 1)[-1] if "://" in value else value


def account(outcome: Outcome, with_dialogue: bool = True) -> str:
    """The readable account of ``solve`` without --json: tasks, dialogue, notes, plan, status."""
    lines = [f"instruction: {outcome.instruction}", f"status: {outcome.status}"]
    if outcome.tasks:
        lines.append("tasks:")
        for k, task in enumerate(outcome.tasks, 1):
            args = "; ".join(f"{a.role} \"{a.text}\"" + (f" = {short(task.entities[a.role])}"
                                                        if a.role in task.entities else "")
                             for a in task.arguments)
            lines.append(f"  {k}. {task.frame} ({task.lexical_unit}, {task.confidence:.2f})"
                         + (f": {args}" if args else ""))
    if with_dialogue and outcome.dialogue:
        lines.append("dialogue:")
        for turn in outcome.dialogue:
            lines += [f"  robot: {turn.get('robot', '')}", f"  human: {turn.get('human', '')}"]
    lines += [f"note: {n}" for n in outcome.notes]
    lines += _result(outcome)
    return "\n".join(lines)


def _result(outcome: Outcome) -> list[str]:
    lines = []
    if outcome.plan:
        lines.append("plan:")
        lines += [f"  {k}. {s.action} {' '.join(short(a) for a in s.args)}".rstrip()
                  for k, s in enumerate(outcome.plan, 1)]
    elif outcome.status == "planned":
        lines.append("plan: (empty: nothing to do)")
    if outcome.answer:
        lines.append(f"answer: {outcome.answer}")
    if outcome.question is not None and outcome.status == "needs_input":
        lines.append(f"question: {outcome.question.text}")
    if outcome.explanation:
        lines.append(f"explanation: {outcome.explanation}")
    return lines


# --- the chat session --------------------------------------------------------------------------------

def chat(conversation: Conversation, reader: LineReader, commit: bool = False, out: TextIO = sys.stdout) -> int:
    """Instruction after instruction until end of input or a quit word; the world carries over."""
    words = _chat_words()
    if words["greeting"]:
        print(words["greeting"], file=out, flush=True)
    while True:
        line = reader.read(words["prompt"])
        if line is None or is_quit(line):
            break
        if not line.strip():
            continue
        try:
            outcome = _one_instruction(conversation, line, reader, words, out)
            if commit and outcome.status == "planned" and outcome.plan:
                conversation.world.save()
        except TcarError as err:  # one bad instruction does not end the session
            print(f"{words['robot']}{err}", file=out, flush=True)
    if words["farewell"]:
        print(words["farewell"], file=out, flush=True)
    return 0


def _one_instruction(conversation: Conversation, line: str, reader: LineReader,
                     words: dict[str, str], out: TextIO) -> Outcome:
    said: list[str] = []
    outcome = conversation.run(line, terminal_answerer(reader, out, said))
    _remark(outcome.notes, said, words, out)
    for text in _result(outcome):
        if not text.startswith("question:"):
            print(f"{words['robot']}{text}" if not text.startswith("  ") else text, file=out)
    out.flush()
    return outcome

