"""The real parser (spaCy + CRFs trained on HuRIC), loaded once for the NLU tests from the model cache."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def parser():
    from tcar_asp.nlu.parser import Parser

    return Parser.load(progress=False)
