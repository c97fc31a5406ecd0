"""Check power on B: the control-derivative error classes planted one at a time, the whole review re-run on each."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from analysis.io import LinearModel
from analysis.io.inputs import declaration_of
from analysis.review.power.full import _named
from analysis.review.power.result import LocalizationRow, tally
from analysis.review.progress import steps
from analysis.review.sections import run_checks
from analysis.review.sections.controls import KINEMATIC_STATES

__all__ = ["B_ERROR_CLASSES", "control_injections", "control_power"]

#: The transcription errors of B a reviewer fears (input conventions and units vary from house to house).
B_ERROR_CLASSES = ("B: on-axis control power sign flipped", "B: a column in degrees (read as radians)",
                   "B: an entry in a kinematic row")
_DEG = float(np.degrees(1.0))


def control_injections(model: LinearModel) -> list[tuple]:
    """Every planted error of :data:`B_ERROR_CLASSES` in the model's B: each input's on-axis control power (of an
    input of known kind whose row the model has) with its sign flipped; each non-empty column divided by 180/pi (a
    column printed per degree and read per radian); each entry of a kinematic row (theta, phi, psi) set to the
    largest magnitude of its column, with that entry's sign (a value typed into the wrong row).

    Parameters
    ----------
    model : LinearModel
        The model (its B, inputs and their declarations).

    Returns
    -------
    list of (str, str, ndarray, set, bool)
        Class, where in words, the planted B [the model's units], the planted entries as (row state, input) pairs,
        and whether naming some of them is enough (the column: every entry of it is planted).
    """
    B = model.B
    states, inputs = list(model.states), list(model.inputs)
    out = []
    for j, name in enumerate(inputs):
        row = declaration_of(model, name).row
        if row in states and B[states.index(row), j] != 0.0:
            i = states.index(row)
            Bp = B.copy()
            Bp[i, j] = -B[i, j]
            out.append((B_ERROR_CLASSES[0], f"({i + 1},{j + 1})", Bp, {(row, name)}, False))
    for j, name in enumerate(inputs):
        nz = [i for i in range(len(states)) if B[i, j] != 0.0]
        if nz:
            Bp = B.copy()
            Bp[:, j] = B[:, j] / _DEG
            out.append((B_ERROR_CLASSES[1], f"column {j + 1}", Bp, {(states[i], name) for i in nz}, True))
    for s in KINEMATIC_STATES:
        if s not in states:
            continue
        i = states.index(s)
        for j, name in enumerate(inputs):
            big = float(np.max(np.abs(B[:, j]))) if B.shape[0] else 0.0
            if big == 0.0 or B[i, j] != 0.0:
                continue
            Bp = B.copy()
            Bp[i, j] = big
            out.append((B_ERROR_CLASSES[2], f"({i + 1},{j + 1})", Bp, {(s, name)}, False))
    return out


def control_power(model: LinearModel) -> list[LocalizationRow]:
    """Rows of the localization table for B's error classes: each planted error of :func:`control_injections`,
    the whole review re-run (:func:`run_checks`), detected when a check that held on the model as given fails,
    and what the new failures name.

    Parameters
    ----------
    model : LinearModel
        The model as given.

    Returns
    -------
    list of LocalizationRow
        One per class of :data:`B_ERROR_CLASSES` that has an injection, as
        :meth:`analysis.review.power.result.PowerResult.localization_rows` gives A's; ``[]`` without B.
    """
    if not model.inputs:
        return []
    _, base = run_checks(model)
    base_v = {c.id: c.verdict for c in base.checks}
    loc = {c: [0, 0, 0, 0, 0, 0] for c in B_ERROR_CLASSES}
    for cls, _, Bp, planted, within in steps(control_injections(model), "check power of B", "planted errors"):
        loc[cls][0] += 1
        try:
            _, log = run_checks(replace(model, B=Bp))
            hit, named = _named(log, base_v)
        except (ValueError, np.linalg.LinAlgError):
            hit, named = ["review refused"], set()
        if hit:
            loc[cls][1] += 1
            tally(loc[cls], named, planted, within)
    return [LocalizationRow(c, *counts) for c, counts in loc.items() if counts[0]]
