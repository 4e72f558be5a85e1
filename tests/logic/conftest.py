"""Fixtures of the logic tests: the example world (a copy in tests/data) and a checked solve."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from build import EXAMPLE_WORLD  # noqa: E402
from tcar_asp.kb.world import load_world  # noqa: E402


@pytest.fixture
def world():
    return load_world(EXAMPLE_WORLD)


@pytest.fixture(autouse=True)
def _no_user_rules(tmp_path, monkeypatch):
    """A user's own rules folder must not change what the tests see."""
    monkeypatch.setenv("TCAR_ASP_USER_RULES", str(tmp_path / "no-user-rules"))
