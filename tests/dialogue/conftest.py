"""Fixtures of the dialogue tests: a private rules folder, and the real parser loaded once."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def _private_user_rules(tmp_path, monkeypatch):
    """Taught tasks go to a folder of the test's own, never the user's."""
    monkeypatch.setenv("TCAR_ASP_USER_RULES", str(tmp_path / "user-rules"))


@pytest.fixture(scope="session")
def parser():
    from tcar_asp.nlu.parser import Parser

    return Parser.load(progress=False)
