"""Rotorcraft stability analysis: trim, linearization, modes and checks against published values."""

from importlib import metadata as _metadata

try:
    __version__ = _metadata.version("rotorstab-report")
except _metadata.PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"
