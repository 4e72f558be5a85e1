"""``tcar-asp solve`` and ``tcar-asp chat`` as users run them: exit statuses, one-line errors, a terminal."""

from __future__ import annotations

import json
import os
import shlex
import shutil
import subprocess
import time

import pytest

from tcar_asp import cli

from helpers import W, run_cli, world_copy


def _one_line_error(capsys, args) -> tuple[int, str]:
    capsys.readouterr()
    code = cli.main(args)
    err = capsys.readouterr().err
    return code, err


def test_bad_input_is_one_line_and_exit_2(capsys, tmp_path):
    (tmp_path / "i.txt").write_text("bring me the book")
    (tmp_path / "empty.txt").write_text("  \n")
    (tmp_path / "bad.ttl").write_text("@prefix tcar: <x#> .\nthis is not turtle\n")
    cases = [
        ["solve", str(tmp_path / "i.txt"), "--commit"],  # never the bundled world
        ["solve", str(tmp_path / "empty.txt")],
        ["solve", str(tmp_path / "missing.txt")],
        ["solve", str(tmp_path / "i.txt"), "--world", str(tmp_path / "bad.ttl")],
        ["solve", str(tmp_path / "i.txt"), "--answers", str(tmp_path / "none.txt")],
        ["chat", "--commit"],
    ]
    for args in cases:
        code, err = _one_line_error(capsys, args)
        assert code == 2, args
        assert err.count("\n") == 1 and "Traceback" not in err, (args, err)


def test_solve_from_stdin_ends_with_the_pending_question(tmp_path):
    world = world_copy(tmp_path)
    before = world.read_bytes()
    p = run_cli("solve", "-", "--world", str(world), "--json", "--commit", stdin="put it on the shelf\n")
    out = json.loads(p.stdout)
    assert (p.returncode, out["status"]) == (3, "needs_input")
    assert out["question"] and out["plan"] == [] and "Traceback" not in p.stderr
    assert world.read_bytes() == before  # nothing to commit while a question is pending


def test_readable_account_numbers_the_plan(capsys, tmp_path):
    (tmp_path / "i.txt").write_text("bring me the book")
    code = cli.main(["solve", str(tmp_path / "i.txt"), "--world", str(world_copy(tmp_path))])
    out = capsys.readouterr().out
    assert code == 0
    assert "status: planned" in out and "\n  1. move " in out and "Bringing" in out


@pytest.mark.skipif(not shutil.which("tmux"), reason="tmux not installed")
def test_chat_in_a_real_terminal(tmp_path):
    world = world_copy(tmp_path)
    session = f"tcar-chat-test-{os.getpid()}"
    env = (f"TCAR_ASP_CHAT_HISTORY={shlex.quote(str(tmp_path / 'history'))} "
           f"TCAR_ASP_USER_RULES={shlex.quote(str(tmp_path / 'rules'))}")
    chat = f"env {env} {shlex.quote(shutil.which('tcar-asp'))} chat --world {shlex.quote(str(world))}"
    # Keep the pane open a while after chat exits, so its last words can still be read.
    command = f"sh -c {shlex.quote(chat + '; sleep 30')}"
    tmux = shutil.which("tmux")

    def screen() -> str:
        return subprocess.run([tmux, "capture-pane", "-p", "-t", session], capture_output=True, text=True).stdout

    def wait_for(text: str, count: int = 1, timeout: float = 90) -> str:
        deadline = time.time() + timeout
        while time.time() < deadline:
            shown = screen()
            if shown.count(text) >= count:
                return shown
            time.sleep(0.3)
        raise AssertionError(f"{text!r} never shown; screen:\n{screen()}")

    def type_line(line: str) -> None:
        subprocess.run([tmux, "send-keys", "-t", session, "-l", line], check=True)
        subprocess.run([tmux, "send-keys", "-t", session, "Enter"], check=True)

    subprocess.run([tmux, "new-session", "-d", "-s", session, "-x", "150", "-y", "45", command], check=True)
    try:
        wait_for("you>")
        type_line("put it on the shelf")
        shown = wait_for("robot>")
        assert "What should I put" in shown or "?" in shown.split("robot>", 1)[1]
        type_line("the water")
        shown = wait_for("plan:")
        wait_for("you>", count=3)
        shown = screen()
        assert "  1. move " in shown and "shelf" in shown.split("plan:", 1)[1]
        type_line("quit")
        wait_for("Bye.")
    finally:
        subprocess.run([tmux, "kill-session", "-t", session], capture_output=True)
    assert (tmp_path / "history").is_file()
