"""Section 3: the sanity table of the rigid-body entries and the eigenvalue shift of the structural zeros."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.config import REVIEW_RULES, ZEROS_SHIFT, ZEROS_SHIFT_FLOOR
from analysis.base.states import RIGID_BODY_STATES, VELOCITY_ENTRIES
from analysis.base.units import UNIT_SYSTEMS
from analysis.helicopter.rigidbody import EULER_KINEMATICS
from analysis.helicopter.sanity import sanity_check
from analysis.io import half_ulp
from analysis.numerics.modes import track_eigenvalues
from analysis.review.entries import entry_tolerance, standard_g
from analysis.review.inference import effective_A
from analysis.review.sections.context import Review
from analysis.review.sections.trim import _fault_note
from analysis.review.trimfit import ENTRY_TERMS, classify_error

__all__ = ["zeros_shift", "review_sanity"]


def zeros_shift(A, zero_entries) -> float:
    """Largest relative eigenvalue shift [-] when the given entries (i, j) are set to zero (tracked pairing).

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [the model's units].
    zero_entries : iterable of (int, int)
        0-based positions set to zero.

    Returns
    -------
    float
        ``max |lambda' - lambda| / max(|lambda|, ZEROS_SHIFT_FLOOR max |lambda|)`` [-], the eigenvalues paired by
        :func:`analysis.numerics.modes.track_eigenvalues` (a root near zero is measured against the floor
        :data:`~analysis.base.config.ZEROS_SHIFT_FLOOR`: its own relative shift is ill-conditioned).
    """
    A = np.asarray(A, float)
    B = A.copy()
    for i, j in zero_entries:
        B[i, j] = 0.0
    lam = track_eigenvalues([A, B])
    mag = np.abs(lam[0])
    scale = np.maximum(mag, ZEROS_SHIFT_FLOOR * float(mag.max()) if mag.size else 0.0)
    return float(np.max(np.abs(lam[1] - lam[0]) / np.maximum(scale, 1e-300)))


def review_sanity(rv: Review, log: CheckLog):
    """The sanity table of eqs. (3.10)-(3.13) on the rigid-body entries, at the trim of :func:`review_trim`.

    Gravity and kinematic entries are judged as the robust trim judged them: against the value the consistent
    observations imply, within the entry's own accuracy plus what the fit's uncertainty propagates to it; an entry
    at fault carries the implied value and the error class it matches. Other exact entries ((phi, p) = 1, the
    turn's rate terms) must agree within their accuracy plus the propagated trim uncertainty. A velocity term is
    checked for dominance only when its velocity is declared and is at least a tenth of the trim speed (a small
    velocity term has nothing to dominate). Structural zeros are judged together: setting them all to zero must
    move no eigenvalue by more than 1 % (extra states take no part in any of this). When the states are not Euler
    angles (``rv.structure.not_euler``) the gravity and kinematic entries are not judged, and the kinematic rows'
    zeros take no part in the structural zeros (the structure section judged their form). When nothing is
    localized (no consistent majority, ``rv.estimate.not_localized``) an entry the fit of all of them does not
    explain fails as ambiguous, with no implied value or error class.

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim`; ``sanity`` and ``zeros_shift`` are set.
    log : CheckLog
        Where the checks go.

    Returns
    -------
    analysis.helicopter.sanity.SanityTable
        The compared entries.
    """
    m, t = rv.model, rv.trim
    est = rv.estimate
    not_euler = rv.structure is not None and rv.structure.not_euler
    # nothing localized (no consistent majority): an entry the fit of all observations does not explain is named
    # ambiguous, with no implied value or error class (the fit is nobody's to trust)
    unlocalized = est.not_localized
    states = list(m.states)
    tol = entry_tolerance(m)
    d = {}
    for k in ("theta0", "phi0", "g"):
        if k in rv.declared and "declared (" in rv.trim_source.get(k, "")[:10] and "fitted" not in rv.trim_source[k]:
            p = rv.declared[k]
            exact = p.exact
            d[k] = 0.0 if exact else half_ulp(p.value) * (np.pi / 180 if p.unit == "deg" else 1.0)
        else:
            b = est.bound.get(k, 0.0)
            d[k] = b if np.isfinite(b) else 0.0
    if REVIEW_RULES["precision"] == "printed":
        atol = tol
    else:
        rigid = [s for s in states if s in RIGID_BODY_STATES]
        ri = [states.index(s) for s in rigid]
        atol = float(np.max(tol[np.ix_(ri, ri)])) if ri else 0.0
    fitted_keys = {(r, c) for r, c, *_ in est.entries}
    if est.rule == "robust" and fitted_keys >= {k for k in ENTRY_TERMS if k[0] in states and k[1] in states}:
        # every entry the trim's uncertainty reaches is judged below with the fit's own allowance ((phi, p) = 1
        # carries no trim): the first-order propagation by finite differences would be discarded
        d = {"theta0": 0.0, "phi0": 0.0, "g": 0.0}
    table = sanity_check(m.A, states, t["theta0"], t["phi0"], t["U0"], t["V0"], t["W0"], t["g"], atol=atol,
                         dtheta0=d["theta0"], dphi0=d["phi0"], dg=d["g"], include_zeros=True,
                         include_velocity=m.velocity_terms == "included", state_units=m.state_units)
    # the gravity and kinematic entries as the trim fit judged them (the same allowance as its consistency test)
    fitted = {(r, c): (f, a_) for r, c, _, f, a_ in est.entries}
    for k, e in enumerate(table.entries):
        key = (e.row, e.col)
        if e.kind in ("gravity", "kinematic") and key in fitted:
            f, allow = fitted[key]
            holds = bool(est.consistent.get(key, abs(e.actual - f) <= allow)) if est.rule == "robust" \
                else bool(abs(e.actual - f) <= allow)
            table.entries[k] = replace(e, expected=f, difference=e.actual - f, tolerance=float(allow), holds=holds)
    rv.sanity = table
    speed = float(np.sqrt(t["U0"] ** 2 + t["V0"] ** 2 + t["W0"] ** 2))
    other = UNIT_SYSTEMS["SI" if m.units == "ft-slug" else "ft-slug"]["g0"] / standard_g(m)
    for e in table:
        pos = f"({e.i + 1},{e.j + 1}) d{e.row}/d{e.col}"
        cid = f"sanity.{e.row}.{e.col}"
        key = (e.row, e.col)
        if e.kind in ("gravity", "kinematic") and not_euler:
            continue  # the states are not Euler angles: these checks do not apply (rv.not_applicable)
        if e.kind in ("gravity", "kinematic"):
            implied, cls, q = None, "", f"entry {pos} against {e.label} at the trim [{e.unit}]"
            if not e.holds and unlocalized:
                q += f"; not localized ({est.reason}): ambiguous, any of the entries may be the wrong one"
            elif not e.holds:
                implied = e.expected
                if key in est.classes:
                    cls = est.classes[key]
                elif key in est.observations:
                    cls = classify_error(est.observations[key], e.expected, e.tolerance - est.observations[key].tol,
                                         other)
                if key in est.implied:
                    q += "; " + _fault_note(key, est, e.unit) if est.majority else \
                        f"; not localized ({est.reason})"
            # an exact entry against an exact fit (structural accuracy 0, e.g. -0.0 beside theta0 = 0)
            # has tolerance 0; the floor is the rounding of the computed term (4 eps of its scale: g or 1)
            floor = 4 * np.finfo(float).eps * (standard_g(m) if e.kind == "gravity" else 1.0)
            log.compare(cid, q, e.actual, e.expected, source=f"{e.equation}, {e.kind} term", unit=e.unit,
                      atol=max(e.tolerance, floor), entries=[key], implied=implied, error_class=cls,
                      roles=["ambiguous" if key in est.ambiguous or unlocalized else "at fault"])
        elif e.kind == "velocity":
            name = VELOCITY_ENTRIES[(e.row, e.col)][0]
            if name in rv.declared and abs(t[name]) >= 0.1 * speed > 0:
                log.property(cid, f"share of entry {pos} due to its velocity term {e.label.split()[-1]} = "
                             f"{e.expected:.4g} [-]", e.expected / e.actual if e.actual else float("inf"),
                             e.holds, ">= 2/3 (remainder at most half the velocity term)",
                             source=f"{e.equation}, velocity term", unit="-", entries=[key])
    # (the kinematic rows' zeros belong to their form, judged in the structure section when it is broken)
    zeros = [(e.i, e.j) for e in table.select("zero") if e.actual != 0.0
             and not (not_euler and e.row in EULER_KINEMATICS)]
    Aeff = effective_A(m, t)
    rv.zeros_shift = zeros_shift(Aeff, zeros) if zeros else 0.0
    ok = rv.zeros_shift < ZEROS_SHIFT
    judged = [(states[i], states[j]) for i, j in zeros]
    if not ok:  # name the zeros that move the roots on their own, else all of them
        own = [(states[i], states[j]) for i, j in zeros if zeros_shift(Aeff, [(i, j)]) >= ZEROS_SHIFT]
        judged = own or judged
    log.property("sanity.zeros", f"largest relative eigenvalue shift when the {len(zeros)} non-zero structural "
                 "zeros are set to zero [-]", rv.zeros_shift, ok, f"< {ZEROS_SHIFT:g}",
                 source="eqs. (3.10)-(3.13) (structural zeros)", unit="-", entries=judged)
    return table
