"""The wheel carries the knowledge files; the editable install reads the checkout's.

Both are built with hatchling's own builder, as pip builds them, so a change to
pyproject.toml or hatch_build.py that drops the rules from the wheel, or copies them
into site-packages beside an editable install again, fails here.
"""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tcar_asp.config import RESOURCE_DIRS

hatchling = pytest.importorskip("hatchling.builders.wheel")

ROOT = Path(__file__).resolve().parents[1]


def _build(tmp_path: Path, version: str) -> zipfile.ZipFile:
    builder = hatchling.WheelBuilder(str(ROOT))
    (path,) = builder.build(directory=str(tmp_path / version), versions=[version])
    return zipfile.ZipFile(path)


def test_wheel_carries_every_knowledge_file(tmp_path: Path) -> None:
    names = set(_build(tmp_path, "standard").namelist())
    for folder in RESOURCE_DIRS:
        tracked = subprocess.run(
            ["git", "ls-files", folder], cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout.split()
        assert tracked, folder
        missing = [f for f in tracked if f"tcar_asp/_resources/{f}" not in names]
        assert not missing, missing[:5]


def test_editable_wheel_copies_nothing_into_site_packages(tmp_path: Path) -> None:
    names = _build(tmp_path, "editable").namelist()
    assert not [n for n in names if n.startswith("tcar_asp/")]
    assert any(n.endswith(".pth") for n in names)


def test_installed_wheel_finds_its_own_rules(tmp_path: Path) -> None:
    wheel = _build(tmp_path, "standard")
    target = tmp_path / "site"
    wheel.extractall(target)
    env = {k: v for k, v in os.environ.items() if k != "TCAR_ASP_HOME"}
    env["PYTHONPATH"] = str(target)
    out = subprocess.run(
        [sys.executable, "-c", "from tcar_asp import config; print(config.rules_dir())"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=True,
    ).stdout.strip()
    assert Path(out) == target / "tcar_asp" / "_resources" / "rules"
    assert sorted(p.name for p in Path(out).glob("*.lp")) == sorted(
        p.name for p in (ROOT / "rules").glob("*.lp")
    )
