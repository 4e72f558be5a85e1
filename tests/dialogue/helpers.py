"""Running the real command line in-process (the parser stays loaded) or as a subprocess."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

from tcar_asp import cli

DATA = Path(__file__).resolve().parent / "data"
W = "https://w3id.org/tcar-asp/world/house#"


def world_copy(tmp_path: Path, name: str = "kitchen.ttl") -> Path:
    target = tmp_path / name
    shutil.copy(DATA / name, target)
    return target


def solve(capsys, tmp_path: Path, instruction: str, answers: list[str] | None = None,
          world: Path | None = None, extra: tuple[str, ...] = ()) -> tuple[int, dict]:
    """``tcar-asp solve --json`` in this process; returns the exit status and the JSON."""
    (tmp_path / "i.txt").write_text(instruction)
    args = ["solve", str(tmp_path / "i.txt"), "--json", *extra]
    if world is not None:
        args += ["--world", str(world)]
    if answers is not None:
        (tmp_path / "a.txt").write_text("".join(a + "\n" for a in answers))
        args += ["--answers", str(tmp_path / "a.txt")]
    capsys.readouterr()
    code = cli.main(args)
    out = capsys.readouterr().out
    return code, json.loads(out)


def run_cli(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    exe = shutil.which("tcar-asp")
    assert exe, "tcar-asp is not installed"
    return subprocess.run([exe, *args], input=stdin, capture_output=True, text=True, timeout=120)
