"""Fixtures the helicopter layer's test modules share: the X-Cell of analysis/data/xcell60.toml and its hover trim,
built once per test worker (a module that needs another model or trim defines its own)."""

import pytest

from analysis.helicopter.trim import level_flight, trim
from analysis.helicopter.xcell import Helicopter, load_params


@pytest.fixture(scope="session")
def heli():
    """The X-Cell 60 (``load_params("xcell60")``); no test changes it."""
    return Helicopter(load_params("xcell60"))


@pytest.fixture(scope="session")
def hover(heli):
    """Its trim in level flight at 0 m/s."""
    return trim(level_flight(0.0), heli)
