"""Accuracy and printed text of a model's entries: what each entry of a file may be trusted to."""

from __future__ import annotations

import numpy as np

from analysis.base.config import REVIEW_RULES
from analysis.base.units import UNIT_SYSTEMS
from analysis.io import LinearModel, entry_factor, half_ulp, printed_accuracy

__all__ = ["entry_tolerance", "standard_g"]


def entry_tolerance(model: LinearModel, which: str = "A", rule: str | None = None) -> np.ndarray:
    """Accuracy of every entry of a matrix [unit of the entry].

    The file's declared ``atol`` (e.g. of a numerical linearization) where given; else, with ``rule="printed"``
    (the default, :data:`analysis.base.config.REVIEW_RULES`), half a unit in each entry's own last printed digit as the
    file wrote it (``model.accuracy``, read from the text; binary doubles as their shortest round-trip decimal), 0
    for an exact zero; with ``rule="matrix"`` (the earlier rule) half a unit in the last decimal of the most precise
    entry, for every entry. A file whose units were converted (``model.conversion``) has each accuracy scaled by
    its entry's factor ``|S_i/S_j|`` (:func:`analysis.io.entry_factor`).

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
    F = np.abs(entry_factor(model, which))  # a converted file: its atol and digits scale with the entries
    if which in model.entry_atol:
        return np.full(M.shape, model.entry_atol[which]) * F
    if rule == "printed":
        acc = model.accuracy.get(which)
        if acc is not None and np.shape(acc) == M.shape:
            return np.asarray(acc, float)
        return printed_accuracy(model.file_matrix(which)) * F
    Mf = model.file_matrix(which)
    nz = Mf[Mf != 0.0]
    if not nz.size:
        return np.zeros(M.shape)
    # a published matrix is printed to a fixed number of decimals: the most any entry shows (1.0000 is stored
    # as 1.0, so an entry's own digits would understate the precision)
    return np.full(M.shape, min(half_ulp(float(x)) for x in nz)) * F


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


