"""Where the slow tests (marked ``slow``) find the build they read: ``$ROTORSTAB_BUILD`` (default ``build``, relative
to the project's root), as ``make report`` and ``make verification`` wrote it. A slow test never builds: a file
missing there fails it (a skip would hide that the build was not tested)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BUILD_ENV = "ROTORSTAB_BUILD"


def build_dir() -> Path:
    """The build folder the slow tests read."""
    return (ROOT / os.environ.get(BUILD_ENV, "build")).resolve()


def built(rel: str) -> Path:
    """``rel`` in the build folder; fails the calling test when it is not there."""
    path = build_dir() / rel
    if not path.is_file():
        pytest.fail(f"{path}: not built. Slow tests read what `make report` and `make verification` built "
                    f"(set {BUILD_ENV} to another build folder); they never build it.", pytrace=False)
    return path
