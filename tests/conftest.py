"""Shared fixtures: published models named after the equation they come from."""

import pytest

from analysis.io import load_linear_model


@pytest.fixture(scope="session")
def r50_eq3_25():
    """Yamaha R50 hover model, eq. (3.25)."""
    return load_linear_model("r50_hover")
