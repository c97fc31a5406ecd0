"""Whether a model's kinematic rows have the form of eqs. (3.12)-(3.13): are its attitude states Euler angles?

The gravity and kinematic checks and the trim they infer (eqs. (3.10)-(3.13)) rest on the states of eq. (3.8)
being body-axis Euler angles. Their kinematic rows then have a form that holds at every trim: the theta row
(``theta' = q cos(phi) - r sin(phi)``) carries q and r, each coefficient a cosine or a sine (magnitude at most 1);
the phi row (``phi' = p + (q sin(phi) + r cos(phi)) tan(theta)``) carries p with the coefficient 1, and q, r; a
psi row (when present) carries q and r; the attitude columns enter through the trim rates alone; every other
column (the velocities, the theta row's p, the extra states) is zero. :func:`euler_form` judges each entry of
these rows within its accuracy (:func:`analysis.review.entries.entry_tolerance`).

**Beyond one mistyped entry.** A mistyped entry is the trim fit's to localize, never a structural finding. The
form is judged broken (*structural*) when two or more entries are off it and not every one of them is undone by
a single transcription error of the localization's classes (sign flip, decimal shift x10 ... /1000, two adjacent
digits swapped: :func:`repairs`; a theta-row coefficient undone must also lie on the unit circle with its partner,
cos^2 + sin^2 = 1, within accuracy: ``1.42`` beside ``-0.025`` is no decimal shift of a cosine). One entry off the
form, whatever its value, is not: the rest of the rows has the form that Euler angles give, and one wrong number
(of a known class or not) is more likely than states of another kind; nor are several entries each of which one
known error explains. A non-zero entry where the equation holds no state is undone by no class (each class scales
or permutes the digits of a number; none makes a zero).

A single error planted by check power (a sign flip, a decimal shift or swapped digits) changes one entry, so it is
left to the trim fit; two rows or columns swapped may break the form.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.3: the state
   vector of eq. (3.8) and the kinematic rows of eqs. (3.12)-(3.13).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from analysis.helicopter.rigidbody import EULER_COEFFICIENTS, EULER_KINEMATICS
from analysis.io import LinearModel, printed_text, swap_adjacent_digits
from analysis.review.entries import entry_tolerance

__all__ = ["OffForm", "EulerForm", "euler_form", "repairs", "EULER_SOURCE", "NOT_EULER"]

#: What the check rests on.
EULER_SOURCE = ("eq. (3.8) (states); eqs. (3.12)-(3.13) (kinematic rows: theta' = q cos(phi) - r sin(phi), "
                "phi' = p + (q sin(phi) + r cos(phi)) tan(theta))")
#: The structural finding, in words.
NOT_EULER = ("the states are not body-axis Euler angles (eqs. (3.12)-(3.13)); the gravity and kinematic checks do "
             "not apply")

#: Rounding of a computed coefficient of order 1 [-] (an exact entry against an exact form).
_FLOOR = 4 * np.finfo(float).eps


@dataclass(frozen=True)
class OffForm:
    """One entry of a kinematic row off the form of eqs. (3.12)-(3.13).

    Attributes
    ----------
    row, col : str
        State names: the entry is d(row')/d(col).
    value : float
        As read [-, or the entry's unit for a zero position].
    tol : float
        Its accuracy [same unit].
    form : str
        What the equation gives there (``0``, ``cos(phi0), magnitude at most 1``, ``1``).
    repair : str
        The transcription error whose undoing puts the entry on the form, or ``""`` (none).
    """

    row: str
    col: str
    value: float
    tol: float
    form: str
    repair: str = ""

    @property
    def key(self) -> tuple:
        """``(row, col)``."""
        return (self.row, self.col)

    def text(self) -> str:
        """``(theta,u) = 0.0523 where the equation gives 0``."""
        return f"({self.row},{self.col}) = {self.value:.6g} where the equation gives {self.form}"


@dataclass
class EulerForm:
    """The kinematic rows of a model judged against the Euler-angle form.

    Attributes
    ----------
    rows : list of str
        Attitude states whose rows were judged (``theta``, ``phi``, ``psi`` present).
    judged : list of tuple
        Every entry judged, ``(row, col)``.
    off : list of OffForm
        The entries off the form.
    structural : bool
        Whether the form is broken beyond one mistyped entry (the module's rule).
    """

    rows: list = field(default_factory=list)
    judged: list = field(default_factory=list)
    off: list = field(default_factory=list)
    structural: bool = False

    @property
    def entries(self) -> list:
        """The entries off the form, ``[(row, col), ...]``."""
        return [o.key for o in self.off]

    def finding(self) -> str:
        """The check's finding in words: which entries are off the form and what follows.

        Returns
        -------
        str
            ``""`` when every entry has the form; else the entries, and either :data:`NOT_EULER` or the single
            mistyped entry left to the trim fit.
        """
        if not self.off:
            return ""
        what = "; ".join(o.text() for o in self.off)
        if self.structural:
            return f"{NOT_EULER}: {what}"
        why = "; ".join(f"({o.row},{o.col}): {o.repair}" for o in self.off if o.repair)
        return (f"{what}: " + ("one entry off the form" if len(self.off) == 1 else "each a mistyped entry of a "
                               "known class") + (f" ({why})" if why else "")
                + "; left to the trim fit to localize, not a structural finding")


def repairs(value: float, text: str) -> list[tuple[str, float, float]]:
    """The values a printed number may have had before one transcription error of the localization's classes.

    Parameters
    ----------
    value : float
        The number as read [its unit].
    text : str
        As printed (for the digit swaps).

    Returns
    -------
    list of (str, float, float)
        ``(class, value before the error, factor of its accuracy)``: sign flip; decimal shift x10, /10, x100,
        /100, x1000, /1000 (the printed number is the true one times the shift); two adjacent digits swapped.
        The names are those of :func:`analysis.review.trimfit.classify_error`.
    """
    if value == 0.0:
        return []
    out = [("sign flip", -value, 1.0)]
    for f, name in ((10.0, "decimal shift x10"), (0.1, "decimal shift /10"), (100.0, "decimal shift x100"),
                    (0.01, "decimal shift /100"), (1000.0, "decimal shift x1000"), (0.001, "decimal shift /1000")):
        out.append((name, value / f, 1.0 / f))
    out += [("adjacent digits swapped", v, 1.0) for _, v in swap_adjacent_digits(text or repr(float(value)))]
    return out


def _on_form(kind: str, v: float, t: float) -> bool:
    if kind == "zero":
        return abs(v) <= t + _FLOOR
    if kind == "unit":
        return abs(v) <= 1.0 + t + _FLOOR
    return abs(v - 1.0) <= t + _FLOOR


def _on_circle(c: float, tc: float, s: float, ts: float) -> bool:
    """The theta row's pair on the unit circle (cos^2 + sin^2 = 1) within the accuracy it propagates."""
    h = float(np.hypot(c, s))
    return h > 0 and abs(h - 1.0) <= (abs(c) * tc + abs(s) * ts) / h + _FLOOR


def euler_form(model: LinearModel) -> EulerForm:
    """Judge the kinematic rows of ``model`` against the Euler-angle form (see the module docstring).

    Parameters
    ----------
    model : LinearModel
        The model (its states by name; each entry's accuracy from :func:`entry_tolerance`).

    Returns
    -------
    EulerForm
        The rows judged, the entries off the form (each with the single error that repairs it, if any), and
        whether the form is broken beyond one mistyped entry. Without an attitude state nothing is judged.
    """
    states = list(model.states)
    idx = {s: k for k, s in enumerate(states)}
    rows = [s for s in EULER_KINEMATICS if s in idx]
    if not rows:
        return EulerForm()
    A = model.A
    tol = entry_tolerance(model)
    judged, off, kinds = [], [], {}
    for r in rows:
        eq, cols = EULER_KINEMATICS[r]
        i = idx[r]
        for j, c in enumerate(states):
            judged.append((r, c))
            a, t = float(A[i, j]), float(tol[i, j])
            if c not in cols:
                kind, form = "zero", f"0 ({eq} holds no {c})"
            elif (r, c) in EULER_COEFFICIENTS:
                kind, f0 = EULER_COEFFICIENTS[(r, c)]
                form = f"{f0}, magnitude at most 1" if kind == "unit" else f0
            else:
                continue
            kinds[(r, c)] = (kind, i, j)
            if not _on_form(kind, a, t):
                off.append(OffForm(r, c, a, t, form))
    on = {o.key for o in off}
    for n, o in enumerate(off):
        kind, i, j = kinds[o.key]
        partner = {("theta", "q"): ("theta", "r"), ("theta", "r"): ("theta", "q")}.get(o.key)
        pj = idx.get(partner[1]) if partner and partner not in on else None
        for name, v, f in ([] if kind == "zero" else repairs(o.value, printed_text(model, i, j))):
            # the value before the error is known to the entry's own accuracy at least (a planted copy, or a file
            # with one accuracy for every entry, gives the shifted number the accuracy of the unshifted one)
            tv = o.tol * max(f, 1.0)
            if not _on_form(kind, v, tv):
                continue
            if pj is not None and not _on_circle(v, tv, float(A[i, pj]), float(tol[i, pj])):
                continue
            off[n] = OffForm(o.row, o.col, o.value, o.tol, o.form, name)
            break
    structural = len(off) >= 2 and not all(o.repair for o in off)
    return EulerForm(rows=rows, judged=judged, off=off, structural=structural)
