"""Accuracy and printed text of a model's entries: what each entry of a file may be trusted to."""

from __future__ import annotations

import numpy as np

from analysis.base.config import REVIEW_RULES
from analysis.io import LinearModel
from analysis.io import half_ulp, printed_accuracy
from analysis.base.units import UNIT_SYSTEMS

__all__ = ["entry_tolerance", "standard_g", "value_text", "printed_text"]


def entry_tolerance(model: LinearModel, which: str = "A", rule: str | None = None) -> np.ndarray:
    """Accuracy of every entry of a matrix [unit of the entry].

    The file's declared ``atol`` (e.g. of a numerical linearization) where given; else, with ``rule="printed"``
    (the default, :data:`analysis.base.config.REVIEW_RULES`), half a unit in each entry's own last printed digit as the
    file wrote it (``model.accuracy``, read from the text; binary doubles as their shortest round-trip decimal), 0
    for an exact zero; with ``rule="matrix"`` (the earlier rule) half a unit in the last decimal of the most precise
    entry, for every entry.

    Parameters
    ----------
    model : LinearModel
        The model.
    which : {"A", "B"}
        The matrix.
    rule : {"printed", "matrix"}, optional
        The precision rule (default ``REVIEW_RULES["precision"]``).

    Returns
    -------
    ndarray
        Shape of the matrix [unit of each entry]; all zero for an all-zero matrix under ``matrix``.
    """
    M = getattr(model, which)
    rule = rule or REVIEW_RULES["precision"]
    if which in model.entry_atol:
        return np.full(M.shape, model.entry_atol[which])
    if rule == "printed":
        acc = model.accuracy.get(which)
        if acc is not None and np.shape(acc) == M.shape:
            return np.asarray(acc, float)
        return printed_accuracy(M)
    nz = M[M != 0.0]
    if not nz.size:
        return np.zeros(M.shape)
    # a published matrix is printed to a fixed number of decimals: the most any entry shows (1.0000 is stored
    # as 1.0, so an entry's own digits would understate the precision)
    return np.full(M.shape, min(half_ulp(float(x)) for x in nz))


def standard_g(model) -> float:
    """Standard gravity of the model's unit system [ft/s^2 or m/s^2].

    Parameters
    ----------
    model : LinearModel
        The model (its ``units``, ``ft-slug`` or ``SI``).

    Returns
    -------
    float
        32.174... [ft/s^2] or 9.80665 [m/s^2].
    """
    return UNIT_SYSTEMS[model.units]["g0"]


def value_text(x) -> str:
    """A number as its file printed it (the text a :class:`analysis.io.PrintedFloat` keeps), else its repr.

    Parameters
    ----------
    x : float
        The number [any unit].

    Returns
    -------
    str
        Its printed text, else ``repr(float(x))``.
    """
    return getattr(x, "text", None) or repr(float(x))


def printed_text(model: LinearModel, i: int, j: int, which: str = "A") -> str:
    """Entry ``(i, j)`` of a matrix as the file printed it (its shortest round-trip decimal when the file gave
    binary doubles, or when the entry was changed since, as in a planted copy).

    Parameters
    ----------
    model : LinearModel
        The model.
    i, j : int
        0-based row and column.
    which : {"A", "B"}
        The matrix.

    Returns
    -------
    str
        The entry's text.
    """
    M = getattr(model, which)
    t = model.accuracy.get(f"{which}_text")
    if t is not None and np.shape(t) == M.shape and t[i, j] and float(t[i, j]) == M[i, j]:
        return str(t[i, j])
    return repr(float(M[i, j]))
