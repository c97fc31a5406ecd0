"""The sections of a model review, each a function that records its checks and returns what it found.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook: the state vector and the
   partition of A, eqs. (3.8)-(3.9), and the general forms of eqs. (3.10)-(3.13) (Sect. 3.3); the expected signs
   of the stability derivatives (Sect. 3.4); the modes named from their eigenvectors (Sects. 3.5-3.6).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from ..checks import CheckLog, safe_id
from ..config import EXTRA_SHARE, G_RTOL, HOVER_SPEED, REVIEW_RULES, VELOCITY_AGREEMENT, ZEROS_SHIFT
from ..controllability import ctrb_matrix, numerical_rank, obsv_matrix, pbh_test
from ..criteria import part60_tolerance
from ..data import LinearModel, Published
from ..derivatives import STATE_OF_ROW, expected_sign, load_claims, near_zero_fraction, sign_holds
from ..modelfile import half_ulp
from ..modes import REVIEW_SIGNATURES, eigen_analysis, modal_analysis, track_eigenvalues
from ..sanity import _propagated, expected_terms, sanity_check
from ..states import GRAVITY_ENTRIES, LATERAL, LONGITUDINAL, RIGID_BODY_STATES, VELOCITY_ENTRIES, rigid_and_extra
from ..trimfit import ENTRY_TERMS, classify_error
from ..units import FT, UNIT_SYSTEMS
from .entries import entry_tolerance, standard_g
from .inference import TrimEstimate, effective_A, infer_trim, trim_from_values

__all__ = ["Structure", "Review", "review_structure", "review_trim", "review_sanity", "Reduction", "quasi_static",
           "review_signs", "review_modes", "Coupling", "coupling", "review_coupling", "review_controllability",
           "review_published", "zeros_shift", "ErrataLog", "ReviewRun", "run_checks"]


# --------------------------------------------------------------------------------------------- 1. structure
@dataclass
class Structure:
    """States of a model sorted into rigid-body (eq. 3.8, by name) and extra states.

    Attributes
    ----------
    n : int
        Number of states.
    rigid, extra : list of str
        Rigid-body states in the file's order, and the others.
    longitudinal, lateral : list of str
        Rigid-body states of each side of eq. (3.9) present.
    units : str
        The unit system, ``ft-slug`` or ``SI``.
    velocity, accel : str
        Velocity and acceleration units of the unit system.
    """

    n: int
    rigid: list
    extra: list
    longitudinal: list
    lateral: list
    units: str
    velocity: str
    accel: str

    def rows(self, model) -> list[list]:
        """Table rows: each state with its unit and kind.

        Parameters
        ----------
        model : LinearModel
            The model the structure was found for.

        Returns
        -------
        list of list
            ``[state, unit, "rigid body (eq. 3.8)" or "extra"]`` per state, in the model's order.
        """
        return [[s, u, "rigid body (eq. 3.8)" if s in self.rigid else "extra"]
                for s, u in zip(model.states, model.state_units)]


def review_structure(model: LinearModel, log: CheckLog | None = None) -> Structure:
    """Sort the states; check that the attitude states have their rates (the kinematic rows need them).

    Parameters
    ----------
    model : LinearModel
        The model reviewed.
    log : CheckLog, optional
        Where the two structure checks go (none without it).

    Returns
    -------
    Structure
        The rigid-body and extra states, each side of eq. (3.9), and the unit system's units.
    """
    rigid, extra = rigid_and_extra(model.states)
    sys = UNIT_SYSTEMS[model.units]
    st = Structure(n=model.n_states, rigid=rigid, extra=extra, longitudinal=[s for s in rigid if s in LONGITUDINAL],
                   lateral=[s for s in rigid if s in LATERAL], units=model.units, velocity=sys["velocity"],
                   accel=sys["accel"])
    if log is not None:
        ok = bool(np.all(np.isfinite(model.A))) and model.A.shape == (st.n, st.n)
        log.property("structure.A", f"state matrix: {st.n} x {st.n}, finite entries", f"{model.A.shape}", ok,
                     "square, one row per named state, finite", source="eq. (3.8) (state vector)")
        missing = [(a, r) for a, r in (("theta", "q"), ("phi", "p")) if a in rigid and r not in rigid]
        log.property("structure.rigid_states", "rigid-body states recognised by name", ", ".join(rigid) or "none",
                     bool(rigid) and not missing, "at least one; every attitude with its rate (theta with q, "
                     "phi with p)", source="eq. (3.8)")
    return st




def _si(p: Published) -> float:
    return float(np.radians(p.value)) if p.unit == "deg" else float(p.value)


@dataclass
class Review:
    """What the sections found, for the later sections and the chapter (filled in as the review proceeds).

    Attributes
    ----------
    model : LinearModel
        The model reviewed.
    structure : Structure or None
        :func:`review_structure`.
    estimate : TrimEstimate or None
        The trim inferred by :func:`review_trim`.
    declared : dict of str to Published
        The file's declared trim.
    trim : dict of str to float
        The trim the later sections use: ``theta0``, ``phi0`` [rad], ``U0``, ``V0``, ``W0`` [the model's velocity
        unit], ``g`` [its acceleration unit].
    trim_source : dict of str to str
        Where each trim value comes from, in words.
    flight : str
        ``hover`` or ``forward`` (declared, else from the trim speed).
    sanity : analysis.sanity.SanityTable or None
        :func:`review_sanity`.
    zeros_shift : float
        Largest relative eigenvalue shift when the structural zeros are set to zero [-].
    modes : analysis.modes.ModeTable or None
        :func:`review_modes`.
    signs : list
        The rows of :func:`review_signs`.
    coupling : Coupling or None
        :func:`review_coupling`.
    controllability : dict
        :func:`review_controllability`.
    reduction : Reduction or None
        The quasi-static reduction of the extra states used by the signs.
    """

    model: LinearModel
    structure: Structure | None = None
    estimate: TrimEstimate | None = None
    declared: dict = field(default_factory=dict)
    trim: dict = field(default_factory=dict)
    trim_source: dict = field(default_factory=dict)
    flight: str = ""
    sanity: object = None
    zeros_shift: float = float("nan")
    modes: object = None
    signs: list = field(default_factory=list)
    coupling: object = None
    controllability: dict = field(default_factory=dict)
    reduction: object = None


def _fault_note(key, est: TrimEstimate, unit: str = "") -> str:
    """"(u,theta) reads -98.081; the other 8 observations imply -9.808 (ratio 10.0): a decimal shift x10"."""
    o = est.observations[key]
    imp, u = est.implied[key]
    name = (f"({key[0]},{key[1]})" if key[0] != "trim" else "standard gravity of the unit system"
            if key[1] == "g_standard" else f"declared {key[1]}")
    shown = o.value / (o.scale or 1.0)
    imp_shown = imp / (o.scale or 1.0)
    n_ok = len(est.observations) - len(est.at_fault) - len(est.ambiguous)
    ratio = o.value / imp if imp else float("inf")
    cls = est.classes.get(key, "")
    amb = (" (ambiguous: the largest consistent sets leave out different observations among "
           + ", ".join(f"({k[0]},{k[1]})" if k[0] != "trim" else "standard g" if k[1] == "g_standard" else
                       f"declared {k[1]}" for k in est.ambiguous)
           + ")") if key in est.ambiguous else ""
    who = (f"the other {n_ok} observations (the largest consistent set)" if not est.ambiguous else
           f"the {n_ok} observations common to every largest consistent set")
    return (f"{name} reads {o.text or f'{shown:.6g}'}; {who} imply "
            f"{imp_shown:.6g} ± {u / (o.scale or 1.0):.2g}{(' ' + unit) if unit else ''} (ratio {ratio:.4g})"
            + (f": {cls}" if cls else ": consistent with them within that looser uncertainty"
               if est.consistent.get(key, False) else ": no known error class matches") + amb)


def review_trim(rv: Review, log: CheckLog) -> TrimEstimate:
    """Infer the trim; check the fit's residuals, g against the unit system and every declared trim value.

    The declared trim values take part in the robust fit as observations of their own (half a unit in their
    printed digit; exact ones exactly): a declared value that the matrix contradicts is named at fault, and the
    trim used by the later sections is the fit of the consistent observations. Velocities not declared come from
    the velocity terms (or are 0 when the convention excludes them, said in ``trim_source``).

    Parameters
    ----------
    rv : Review
        The review so far (its ``model``); ``declared``, ``estimate``, ``trim``, ``trim_source`` and ``flight``
        are set.
    log : CheckLog
        Where the checks go.

    Returns
    -------
    TrimEstimate
        The inferred trim (also ``rv.estimate``).
    """
    m = rv.model
    declared = trim_from_values(m)
    rv.declared = declared
    est = infer_trim(m, declared if REVIEW_RULES["trim_fit"] == "robust" else None)
    rv.estimate = est
    g_std = standard_g(m)
    sys = UNIT_SYSTEMS[m.units]
    entry_keys = [(r, c) for r, c, *_ in est.entries]
    used = ", ".join(f"({r},{c})" for r, c in entry_keys)
    if est.entries:
        sus = est.suspects if est.majority else entry_keys
        faults = [k for k in est.at_fault + est.ambiguous]
        n_obs = len(est.observations) if est.rule == "robust" else len(est.entries)
        if est.rule == "robust":
            what = (f"gravity and kinematic entries {used}" + (" and the declared trim" if n_obs > len(est.entries)
                                                               else "") +
                    f": observations that one trim does not explain within their accuracy [-] (largest "
                    f"residual / allowance {est.max_residual_ratio:.3g})")
            if faults and est.majority:
                what += "; " + "; ".join(("ambiguous: " if k in est.ambiguous else "at fault: ") + _fault_note(k, est)
                                         for k in faults)
            elif not est.majority and est.reason:
                what += f"; not localized: {est.reason}"
            bad = faults if est.majority else [k for k in est.observations if not est.consistent.get(k, True)]
            log.property("trim.fit_residuals", what, len(bad), not bad,
                         "0 (one trim explains every gravity and kinematic entry and the declared trim)",
                         source="eqs. (3.10)-(3.13)", unit="-", entries=sus if bad else entry_keys)
        else:
            log.property("trim.fit_residuals", f"largest |entry - fitted term| / entry accuracy over {used} [-]",
                         est.max_residual_ratio, est.max_residual_ratio <= 1.0,
                         "<= 1 (one trim explains every gravity and kinematic entry)", source="eqs. (3.10)-(3.13)",
                         unit="-", entries=entry_keys)
    if "g" not in est.fixed:
        grav = [k for k in entry_keys if k in GRAVITY_ENTRIES]
        other = UNIT_SYSTEMS["SI" if m.units == "ft-slug" else "ft-slug"]["g0"]
        ok = abs(est.g - g_std) <= G_RTOL * g_std
        cls = "wrong g for the unit system" if (not ok and abs(est.g - other) <= G_RTOL * other) else ""
        log.compare("trim.g_unit_system", f"g implied by the gravity entries vs standard gravity in {m.units} "
                  f"[{sys['accel']}]", est.g, g_std, source="eqs. (3.10)-(3.13); standard gravity (ISO 80000-3)",
                  unit=sys["accel"], rtol=G_RTOL, entries=grav, error_class=cls,
                  implied=g_std if not ok else None)
    for k in ("theta0", "phi0", "g"):
        if k not in declared or k in est.fixed:
            continue
        p = declared[k]
        key = ("trim", k)
        scale = 180.0 / np.pi if p.unit == "deg" else 1.0
        if key in est.implied:
            imp, unc = est.implied[key]
            cls = est.classes.get(key, "")
            at_fault = key in est.at_fault or key in est.ambiguous
        else:  # the earlier rule: the least-squares fit of the entries alone
            imp, unc = getattr(est, k), (est.bound[k] if np.isfinite(est.bound[k]) else 0.0)
            cls, at_fault = "", False
        q = (f"declared {k} vs {k} implied by the matrix [{p.unit}]"
             + (f"; {_fault_note(key, est, p.unit)}" if at_fault else ""))
        if k == "g":
            log.compare(f"trim.declared_{k}", q, imp, p.value, source=p.source, unit=p.unit,
                      atol=half_ulp(p.value) + unc, implied=imp if at_fault else None, error_class=cls)
        else:
            log.compare(f"trim.declared_{k}", q, imp * scale, p.value, source=p.source, unit=p.unit,
                      atol=half_ulp(p.value) + unc * scale, implied=imp * scale if at_fault else None,
                      error_class=cls)
    trim, src = {}, {}
    for k in ("theta0", "phi0", "g"):
        key = ("trim", k)
        if k in declared and (key not in est.observations or not est.majority):
            trim[k], src[k] = _si(declared[k]), f"declared ({declared[k].source})"
        elif k in declared and (key in est.at_fault or key in est.ambiguous):
            trim[k] = getattr(est, k)
            src[k] = (f"inferred from the matrix (robust fit): the declared value ({declared[k].source}) is "
                      "contradicted by the consistent entries")
        elif k in declared:
            trim[k] = getattr(est, k)
            src[k] = f"declared ({declared[k].source}), fitted with the consistent entries"
        else:
            trim[k] = getattr(est, k)
            src[k] = ("inferred: " + est.fixed[k][1] if k in est.fixed else
                      "inferred from the matrix (" + ("robust fit: the largest consistent set of entries)"
                                                      if est.rule == "robust" else "least squares)"))
    for k in ("U0", "V0", "W0"):
        if k in declared:
            trim[k], src[k] = float(declared[k].value), f"declared ({declared[k].source})"
        elif k in est.velocities:
            val, ents, _ = est.velocities[k]
            trim[k] = val
            src[k] = ("inferred from the velocity term(s) " + ", ".join(f"({r},{c})" for r, c in ents) +
                      (" (median)" if len(ents) > 1 else "") + ", aerodynamic part neglected")
        else:
            trim[k] = 0.0
            src[k] = ("taken as 0: no velocity term carries it" if m.velocity_terms == "included"
                      else "taken as 0: the file's derivatives exclude the velocity terms")
    rv.trim, rv.trim_source = trim, src
    _review_velocity_terms(rv, log)
    # the flight regime from the trim speed; an inferred W0 takes no part: Xq - W0 and Yp + W0 hold the rotor's
    # large Xq and Yp, which agree with each other by the rotor's symmetry at hover (the X-Cell's read W0 = -1.2 m/s
    # from both), so the velocity terms do not tell W0 from them
    w0 = trim["W0"] if "W0" in declared else 0.0
    speed = float(np.sqrt(trim["U0"] ** 2 + trim["V0"] ** 2 + w0 ** 2))
    speed_si = speed * (FT if m.units == "ft-slug" else 1.0)
    rv.flight = m.flight or ("hover" if speed_si < HOVER_SPEED else "forward")
    return est




def _review_velocity_terms(rv: Review, log: CheckLog) -> None:
    """Where two velocity terms carry the same trim velocity (U0 in Zq and -Yr ...), check that they agree; when
    they do not and the velocity is declared, the one farther from it is named."""
    m, est = rv.model, rv.estimate
    sys = UNIT_SYSTEMS[m.units]
    for k, (val, ents, vals) in est.velocities.items():
        if len(ents) < 2:
            continue
        big = max(abs(v) for v in vals)
        if big * (FT if m.units == "ft-slug" else 1.0) < HOVER_SPEED:
            continue  # a hover model's velocity terms are aerodynamic remainders only
        ok = max(vals) - min(vals) <= VELOCITY_AGREEMENT * big
        fault = ents
        if not ok and k in rv.declared:
            ref = float(rv.declared[k].value)
            fault = [max(zip(ents, vals), key=lambda ev: abs(ev[1] - ref))[0]]
        log.property(f"trim.velocity_{k}_agree", f"{k} read from the velocity terms "
                     + ", ".join(f"({r},{c}) = {v:.5g}" for (r, c), v in zip(ents, vals)) + f" [{sys['velocity']}]",
                     vals, ok, f"agree within {VELOCITY_AGREEMENT:g} of the larger (each is {k} plus an aerodynamic "
                     "remainder of at most half of it)", source="eqs. (3.10)-(3.13), velocity terms",
                     unit=sys["velocity"], entries=ents if ok else fault)


# --------------------------------------------------------------------------------------------- 3. sanity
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
        ``max |lambda' - lambda| / |lambda|`` [-], the eigenvalues paired by :func:`analysis.modes.track_eigenvalues`.
    """
    A = np.asarray(A, float)
    B = A.copy()
    for i, j in zero_entries:
        B[i, j] = 0.0
    lam = track_eigenvalues([A, B])
    return float(np.max(np.abs(lam[1] - lam[0]) / np.maximum(np.abs(lam[0]), 1e-300)))


def review_sanity(rv: Review, log: CheckLog):
    """The sanity table of eqs. (3.10)-(3.13) on the rigid-body entries, at the trim of :func:`review_trim`.

    Gravity and kinematic entries are judged as the robust trim judged them: against the value the consistent
    observations imply, within the entry's own accuracy plus what the fit's uncertainty propagates to it; an entry
    at fault carries the implied value and the error class it matches. Other exact entries ((phi, p) = 1, the
    turn's rate terms) must agree within their accuracy plus the propagated trim uncertainty. A velocity term is
    checked for dominance only when its velocity is declared and is at least a tenth of the trim speed (a small
    velocity term has nothing to dominate). Structural zeros are judged together: setting them all to zero must
    move no eigenvalue by more than 1 % (extra states take no part in any of this).

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim`; ``sanity`` and ``zeros_shift`` are set.
    log : CheckLog
        Where the checks go.

    Returns
    -------
    analysis.sanity.SanityTable
        The compared entries.
    """
    m, t = rv.model, rv.trim
    est = rv.estimate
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
        if e.kind in ("gravity", "kinematic"):
            implied, cls, q = None, "", f"entry {pos} against {e.label} at the trim [{e.unit}]"
            if not e.holds:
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
                      atol=max(e.tolerance, floor), entries=[key], implied=implied, error_class=cls)
        elif e.kind == "velocity":
            name = VELOCITY_ENTRIES[(e.row, e.col)][0]
            if name in rv.declared and abs(t[name]) >= 0.1 * speed > 0:
                log.property(cid, f"share of entry {pos} due to its velocity term {e.label.split()[-1]} = "
                             f"{e.expected:.4g} [-]", e.expected / e.actual if e.actual else float("inf"),
                             e.holds, ">= 2/3 (remainder at most half the velocity term)",
                             source=f"{e.equation}, velocity term", unit="-", entries=[key])
    zeros = [(e.i, e.j) for e in table.select("zero") if e.actual != 0.0]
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


# --------------------------------------------------------------------------------------------- 4. signs
@dataclass
class Reduction:
    """The quasi-static reduction of a model's extra states onto its rigid-body states.

    ``0 = A_er x + A_ee z`` gives ``A_red = A_rr - A_re A_ee^-1 A_er`` (as :func:`analysis.linmodel.
    quasi_static_reduction` does for the X-Cell's rotor states).

    Attributes
    ----------
    rigid, eliminated : list of str
        States kept and states eliminated.
    A : ndarray
        The reduced state matrix, rows and columns in ``rigid`` order [the model's units].
    extra_modes : dict
        Per eliminated state: the eigenvalues [1/s] of the full model's modes it dominates (largest share of its
        participation).
    rigid_fastest : float
        Largest |eigenvalue| [1/s] among the full model's modes carried by the rigid-body states.
    faster : dict
        Per eliminated state: whether all its modes are faster than ``rigid_fastest``.
    """

    rigid: list
    eliminated: list
    A: np.ndarray
    extra_modes: dict
    rigid_fastest: float
    faster: dict

    def entry(self, row: str, col: str) -> float:
        """An entry of the reduced matrix by state names.

        Parameters
        ----------
        row, col : str
            Rigid-body state names.

        Returns
        -------
        float
            The entry [the model's unit of it].

        Raises
        ------
        ValueError
            When a name is not a kept state.
        """
        return float(self.A[self.rigid.index(row), self.rigid.index(col)])

    def why(self) -> str:
        """Which states were eliminated and what the eigenvalues say about it, in words.

        Returns
        -------
        str
            The eliminated states, the fastest rigid-body mode, and which eliminated states are faster than it.
        """
        fast = [s for s in self.eliminated if self.faster[s]]
        slow = [s for s in self.eliminated if not self.faster[s]]
        out = (f"eliminated {', '.join(self.eliminated)} (quasi-static: their derivatives set to zero). The fastest "
               f"rigid-body mode of the full model has |lambda| = {self.rigid_fastest:.4g} 1/s")
        if fast:
            out += "; faster than it, and so the first to settle: " + ", ".join(
                f"{s} (|lambda| >= {min(abs(v) for v in self.extra_modes[s]):.4g} 1/s)" for s in fast)
        if slow:
            out += ("; not faster (their elimination is a reading, e.g. an ideal governor holding the rotor speed, "
                    "not a time-scale argument): " + ", ".join(
                        f"{s} (|lambda| down to {min(abs(v) for v in self.extra_modes[s]):.4g} 1/s)"
                        if self.extra_modes[s] else f"{s} (no mode of its own)" for s in slow))
        return out


def quasi_static(model: LinearModel, modes=None) -> Reduction | None:
    """The quasi-static reduction of the extra states of a model (None without extra states, or when the extra
    states' block is singular).

    Parameters
    ----------
    model : LinearModel
        The model.
    modes : optional
        Unused (the modes are computed here from A).

    Returns
    -------
    Reduction or None
        None without extra or without rigid-body states, or when the extra states' block has a condition number
        above 1e12.
    """
    rigid, extra = rigid_and_extra(model.states)
    if not extra or not rigid:
        return None
    states = list(model.states)
    r = [states.index(s) for s in rigid]
    e = [states.index(s) for s in extra]
    A = model.A
    Aee = A[np.ix_(e, e)]
    if np.linalg.cond(Aee) > 1e12:
        return None
    Ared = A[np.ix_(r, r)] - A[np.ix_(r, e)] @ np.linalg.solve(Aee, A[np.ix_(e, r)])
    # participation factors, rows states, columns modes (defined for a defective A as well, where the
    # eigenvector matrix is singular and inv(V) raised LinAlgError)
    lam, _, share, _ = eigen_analysis(A)
    extra_modes = {s: [] for s in extra}
    rigid_lams = []
    for k in range(len(lam)):
        if share[e, k].sum() > EXTRA_SHARE:
            top = extra[int(np.argmax(share[e, k]))]
            extra_modes[top].append(complex(lam[k]))
        else:
            rigid_lams.append(abs(lam[k]))
    fastest = float(max(rigid_lams, default=0.0))
    faster = {s: bool(v) and min(abs(x) for x in v) > fastest for s, v in extra_modes.items()}
    return Reduction(rigid=rigid, eliminated=extra, A=Ared, extra_modes=extra_modes, rigid_fastest=fastest,
                     faster=faster)


def review_signs(rv: Review, log: CheckLog) -> list:
    """The signs Sect. 3.4 argues for the stability derivatives present, for hover or forward flight.

    A matrix entry is the normalised derivative (``Mu/Iyy``; for the roll and yaw rows the Gamma combination of
    eq. (3.13), whose sign is that of ``Lv``, ``Lp`` ... when ``Ixz`` is small). With extra states (flapping,
    stabilizer bar, inflow, rotor speed), the signs are those of the quasi-static reduction of the extra states
    onto the rigid-body states (:func:`quasi_static`): the rotor's pitch and roll damping may enter through the
    flap states, the rigid-body entry then holding only the fuselage's share (or 0). Rotation-dependent signs are
    checked only when the file declares the rotor's direction. Returns rows (key, name, entry, value judged,
    file's entry, expected, checked or not, the text's argument or why the sign is not checked).

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim` (its ``flight``); ``signs`` and ``reduction`` are set.
    log : CheckLog
        Where the checks go.

    Returns
    -------
    list of list
        The rows above, one per derivative of Sect. 3.4 the model has.
    """

    m = rv.model
    states = list(m.states)
    frac, _ = near_zero_fraction()
    rotation = {"counter-clockwise": 1.0, "clockwise": -1.0}.get(m.rotor_rotation)
    red = quasi_static(m)
    rv.reduction = red

    def value(r, c):
        return red.entry(r, c) if red is not None else float(m.A[states.index(r), states.index(c)])

    rows = []
    for c in load_claims():
        if c.is_control:
            continue
        r, col = STATE_OF_ROW[c.row], c.column
        if r not in states or col not in states:
            continue
        raw = float(m.A[states.index(r), states.index(col)])
        val = value(r, col)
        exp = getattr(c, rv.flight)
        why = ""
        if not exp:
            why = f"no sign stated for {rv.flight}"
        elif c.rotation_dependent and rotation is None:
            why = "sign depends on the rotor's direction, which the file does not declare"
        ref = None
        if exp == "~0" and not why:
            rr = c.near_zero_reference
            rr_state = rr[1:]
            if rr_state in states:
                ref = value(r, rr_state)
            else:
                why = f"reference derivative {rr} not in the model"
        where = f"entry ({states.index(r) + 1},{states.index(col) + 1})"
        if red is not None:
            where += f" after the quasi-static reduction of {', '.join(red.eliminated)} (file's entry {raw:.4g})"
        if not why:
            e = expected_sign(c, rv.flight, rotation or 1.0)
            holds = sign_holds(val, e, ref, frac)
            log.property(f"sign.{c.key}", f"{c.name} {c.key}, {where}",
                         val, holds, f"{e}" + (f" (|.| < {frac:g} |{c.near_zero_reference}|)" if e == "~0" else "")
                         + f" at {rv.flight}", source=c.source, entries=[(r, col)])
            rows.append([c.key, c.name, f"({r}, {col})", val, raw, e, "checked", c.argument])
        else:
            rows.append([c.key, c.name, f"({r}, {col})", val, raw, exp or "–", "not checked", why])
    rv.signs = rows
    return rows


# --------------------------------------------------------------------------------------------- 5. modes
def review_modes(rv: Review, log: CheckLog):
    """Modes named from their participation factors; extra states get modes of their own (never a rigid-body
    name such as phugoid).

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim` (the modes are those of :func:`~analysis.review.effective_A`);
        ``modes`` is set.
    log : CheckLog
        Where the check goes (with extra states only).

    Returns
    -------
    analysis.modes.ModeTable
        The modes.
    """
    m = rv.model
    rigid, extra = rigid_and_extra(m.states)
    modes = modal_analysis(effective_A(m, rv.trim), m.states, REVIEW_SIGNATURES, extra=extra or None,
                           extra_share=EXTRA_SHARE)
    rv.modes = modes
    if extra:
        rigid_names = set(REVIEW_SIGNATURES) | {"unnamed"}
        carried = [md for md in modes if sum(md.participation[s] for s in extra) > EXTRA_SHARE]
        bad = [md.name for md in carried if md.name in rigid_names]
        log.property("modes.extra_named", "modes carried by the extra states "
                     f"({', '.join(extra)}) for more than {EXTRA_SHARE:.2f} of their participation, and their names",
                     "; ".join(md.name for md in carried) or "none", not bad,
                     "named after the extra states, never after a rigid-body mode",
                     source="Sect. 3.6 text (modes named from eigenvectors); eq. (3.8)")
    return modes


# --------------------------------------------------------------------------------------------- 6. coupling
@dataclass
class Coupling:
    """Eigenvalues with and without the coupling blocks A_long/lat, A_lat/long of eq. (3.9), paired by tracking
    the roots while the coupling is removed gradually.

    Attributes
    ----------
    coupled, decoupled : ndarray of complex
        The roots with the coupling and without it, paired [1/s].
    shift : ndarray
        ``|decoupled - coupled| / |coupled|`` per root [-].
    """

    coupled: np.ndarray
    decoupled: np.ndarray
    shift: np.ndarray

    @property
    def max_shift(self) -> float:
        return float(self.shift.max())


def coupling(A, states: Sequence[str], steps: int = 201) -> Coupling:
    """Remove the coupling blocks of eq. (3.9) (rigid-body longitudinal rows x lateral columns and vice versa;
    extra states keep all their entries) along ``A_diag + (1 - t)(A - A_diag)``, tracking the roots.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [the model's units].
    states : sequence of str
        State names.
    steps : int
        Values of t from 0 to 1.

    Returns
    -------
    Coupling
        Relative change ``|lambda_decoupled - lambda| / |lambda|`` [-] of every root.
    """
    A = np.asarray(A, float)
    states = list(states)
    lon = [k for k, s in enumerate(states) if s in LONGITUDINAL]
    lat = [k for k, s in enumerate(states) if s in LATERAL]
    A_diag = A.copy()
    A_diag[np.ix_(lon, lat)] = 0.0
    A_diag[np.ix_(lat, lon)] = 0.0
    h = track_eigenvalues(A_diag + (1 - t) * (A - A_diag) for t in np.linspace(0.0, 1.0, steps))
    lam_c, lam_d = h[0], h[-1]
    return Coupling(coupled=lam_c, decoupled=lam_d, shift=np.abs(lam_d - lam_c) / np.maximum(np.abs(lam_c), 1e-300))


def review_coupling(rv: Review, log: CheckLog) -> Coupling | None:
    """Coupling of the eq. (3.9) blocks, when both longitudinal and lateral states are present (no verdict: the
    review reports how much the blocks matter; the tracked end points are checked against a direct eigensolve).

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim` and :func:`review_structure`; ``coupling`` is set.
    log : CheckLog
        Where the end-point check goes.

    Returns
    -------
    Coupling or None
        None without both longitudinal and lateral states.
    """
    m = rv.model
    st = rv.structure
    if not (st.longitudinal and st.lateral):
        return None
    Aeff = effective_A(m, rv.trim)
    c = coupling(Aeff, m.states)
    rv.coupling = c
    lon = [k for k, s in enumerate(m.states) if s in LONGITUDINAL]
    lat = [k for k, s in enumerate(m.states) if s in LATERAL]
    A_diag = Aeff.copy()
    A_diag[np.ix_(lon, lat)] = 0.0
    A_diag[np.ix_(lat, lon)] = 0.0
    direct = np.sort_complex(np.linalg.eigvals(A_diag))
    log.compare("coupling.tracked_endpoint", "decoupled roots reached by tracking vs eigenvalues of the "
              "block-diagonal matrix [1/s]", np.sort_complex(c.decoupled), direct, source="eq. (3.9)",
              unit="1/s", rtol=1e-8, atol=1e-10, unordered=True)
    return c


def review_controllability(rv: Review, log: CheckLog) -> dict:
    """Rank of the controllability (observability) matrix by SVD and the PBH test, when B (C) is given.

    No verdict of its own: the rank of the controllability matrix of a stiff model (fast rotor modes beside a
    slow phugoid) is numerically unreliable (its singular values span many decades), and the PBH test, mode by
    mode, is the one to trust. A file's published claims (kinds ``controllable``, ``observable``) are asserted
    with the PBH test in :func:`review_published`.

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim`; ``controllability`` is set (when B or C is given).
    log : CheckLog
        Unused: the section records no check.

    Returns
    -------
    dict
        ``"pbh"`` (:class:`analysis.controllability.PBHResult`) and ``"controllability"``/``"observability"``
        (:class:`analysis.controllability.RankResult` of the row-equilibrated matrix); empty without B and C.
    """

    m = rv.model
    out = {}
    B = m.B if m.B.size else None
    C = m.C if m.C is not None and m.C.size else None
    if B is None and C is None:
        return out
    A = effective_A(m, rv.trim)
    pbh = pbh_test(A, B, C, states=m.states)
    out["pbh"] = pbh
    for name, M, flag in (("controllability", ctrb_matrix(A, B) if B is not None else None, pbh.controllable),
                          ("observability", obsv_matrix(A, C) if C is not None else None, pbh.observable)):
        if M is None:
            continue
        rk = numerical_rank(M, equilibrate="rows")
        out[name] = rk

    rv.controllability = out
    return out


# --------------------------------------------------------------------------------------------- 7. published
def review_published(rv: Review, log: CheckLog) -> None:
    """Assert every published value of the file; a mismatch is an erratum when the file records one beside it.

    Parameters
    ----------
    rv : Review
        The review after :func:`review_modes` (and :func:`review_controllability` for controllability claims).
    log : CheckLog
        Where the checks go, one per published value.
    """
    m = rv.model
    modes = rv.modes
    states = list(m.states)
    for k, p in enumerate(m.published):
        cid = f"published.{safe_id(p.key)}"
        err = p.erratum or None
        q = p.quantity or p.kind
        tol = {"atol": p.atol, "rtol": p.rtol}
        if not (p.atol or p.rtol):
            tol = {"atol": half_ulp(p.value) if isinstance(p.value, (int, float, complex)) and
                   not isinstance(p.value, bool) else 0.0}
        if p.tolerance:  # a named tolerance: 14 CFR Part 60 App. C Table C2A (analysis.criteria)
            tol = {"atol": part60_tolerance(p.tolerance, p.kind, p.value)[0]}
            q = f"{q}, {p.tolerance} tolerance {part60_tolerance(p.tolerance, p.kind, p.value)[1]}"
        mode = None
        if p.mode and p.kind not in ("mode",):
            try:
                mode = modes[p.mode]
            except KeyError:
                log.property(cid, f"{q}: mode {p.mode!r} found", ", ".join(modes.names), False,
                             f"a mode named {p.mode!r}", source=p.source, erratum=err)
                continue
        if p.kind == "eigenvalue":
            if mode is not None:
                s = mode.eigenvalue
            else:
                ev = modes.eigenvalues
                s = ev[int(np.argmin(np.abs(ev - p.value)))]
            pub = p.value if (mode is None or p.value.imag >= 0) else p.value.conjugate()
            log.compare(cid, f"{q} (eigenvalue{' of the ' + p.mode if p.mode else ', nearest'}) [1/s]", complex(s),
                      complex(pub), source=p.source, unit=p.unit or "1/s", erratum=err, **tol)
        elif p.kind in ("frequency", "damping", "time_constant", "period"):
            attr = {"frequency": "wn", "damping": "zeta", "time_constant": "time_constant", "period": "period"}
            log.compare(cid, f"{q} ({p.kind} of the {p.mode}) [{p.unit}]", getattr(mode, attr[p.kind]), p.value,
                      source=p.source, unit=p.unit, erratum=err, **tol)
        elif p.kind == "mode":
            log.property(cid, f"{q or 'mode'}: a mode named {p.value!r} among the modes found", ", ".join(modes.names),
                         p.value in modes.names, f"contains {p.value!r}", source=p.source, erratum=err)
        elif p.kind == "stable":
            sel = [mode] if mode is not None else list(modes)
            val = all(md.stable for md in sel)
            what = f"the {p.mode}" if mode is not None else "every mode"
            log.property(cid, f"{q or 'stability'}: {what} stable (real part < 0)",
                         [md.eigenvalue.real for md in sel], val == p.value,
                         f"{'stable' if p.value else 'not stable'}", source=p.source, unit="1/s", erratum=err)
        elif p.kind in ("controllable", "observable"):
            pbh = rv.controllability.get("pbh")
            flag = None if pbh is None else getattr(pbh, p.kind)
            log.property(cid, f"{q or p.kind}: every mode {p.kind} (PBH test)", flag, flag is not None and
                         flag == p.value, f"{'yes' if p.value else 'no'}", source=p.source, erratum=err)
        elif p.kind == "derivative":
            M = m.A if p.matrix == "A" else m.B
            cols = states if p.matrix == "A" else list(m.inputs)
            i, j = states.index(p.entry[0]), cols.index(p.entry[1])
            log.compare(cid, f"{q or 'derivative'}: entry ({i + 1},{j + 1}) of {p.matrix}, d{p.entry[0]}/d{p.entry[1]} "
                      f"[{p.unit}]", float(M[i, j]), p.value, source=p.source, unit=p.unit, erratum=err,
                      entries=[tuple(p.entry)], **tol)
        elif p.kind == "trim_term":
            e = rv.sanity[p.entry] if rv.sanity is not None else None
            if e is None:
                continue
            # a published term was computed by the source from its own trim: compared at the declared trim (the
            # fit where the file declares none), within the rounding the declared values carry
            t, dd = _declared_first(rv)
            tt = expected_terms(t["theta0"], t["phi0"], t["U0"], t["V0"], t["W0"], t["g"])[p.entry]
            extra_tol = _propagated(t["theta0"], t["phi0"], t["U0"], t["V0"], t["W0"], t["g"], p.entry,
                                    dd["theta0"], dd["phi0"], dd["g"])
            log.compare(cid, f"{q or 'published term'}: {tt.label} for entry ({e.i + 1},{e.j + 1}) at the trim "
                      f"[{p.unit}]", p.value, tt.value, source=p.source, unit=p.unit, erratum=err,
                      atol=tol.get("atol", 0.0) + extra_tol, rtol=tol.get("rtol", 0.0), entries=[tuple(p.entry)])


def _declared_first(rv: Review) -> tuple[dict, dict]:
    """The trim with every declared value as declared (SI angles), and the uncertainty of each attitude and g:
    half a unit in the declared value's last digit (0 if exact), else the fit's bound."""
    t = dict(rv.trim)
    d = {}
    for k in ("theta0", "phi0", "g"):
        if k in rv.declared:
            p = rv.declared[k]
            t[k] = _si(p)
            d[k] = 0.0 if p.exact else half_ulp(p.value) * (np.pi / 180 if p.unit == "deg"
                                                                                   else 1.0)
        else:
            b = rv.estimate.bound.get(k, 0.0)
            d[k] = b if np.isfinite(b) else 0.0
    return t, d


# --------------------------------------------------------------------------------------------- all together
class ErrataLog:
    """A CheckLog that attaches the file's ``[errata]`` (check local id -> reason) to the checks they name.

    A finding about the model as published (e.g. two entries that no single trim reproduces) is recorded in the
    model file, beside the model, like an erratum beside a published value.

    Every other attribute is the wrapped log's.

    Parameters
    ----------
    log : CheckLog
        The log the checks go to.
    errata : dict of str to str, optional
        The file's ``[errata]``: check local id -> reason.
    """

    def __init__(self, log: CheckLog, errata: dict | None):
        self.log = log
        self.errata = dict(errata or {})
        self.used: set = set()

    def _err(self, id, erratum):
        if id in self.errata:
            self.used.add(id)
            return erratum or self.errata[id]
        return erratum

    def compare(self, id, *args, erratum=None, **kw):
        """:meth:`CheckLog.compare` with the file's erratum for ``id`` when the caller gives none.

        Parameters
        ----------
        id : str
            Local check id.
        *args : tuple
            ``quantity, computed, published`` as for :meth:`CheckLog.compare`.
        erratum : str, optional
            The caller's erratum (takes precedence over the file's).
        **kw : dict
            ``source``, ``unit``, ``rtol``, ``atol`` ... as for :meth:`CheckLog.compare`.

        Returns
        -------
        Check
            The check made.
        """
        return self.log.compare(id, *args, erratum=self._err(id, erratum), **kw)

    close = compare

    def property(self, id, *args, erratum=None, **kw):
        """:meth:`CheckLog.property` with the file's erratum for ``id`` when the caller gives none.

        Parameters
        ----------
        id : str
            Local check id.
        *args : tuple
            ``quantity, computed, holds, expected`` as for :meth:`CheckLog.property`.
        erratum : str, optional
            The caller's erratum (takes precedence over the file's).
        **kw : dict
            ``source``, ``unit``, ``entries`` ... as for :meth:`CheckLog.property`.

        Returns
        -------
        Check
            The check made.
        """
        return self.log.property(id, *args, erratum=self._err(id, erratum), **kw)

    def __getattr__(self, name):
        return getattr(self.log, name)

    def check_unused(self) -> None:
        """A recorded erratum naming no check of the review is stale: a failed check."""
        unused = sorted(set(self.errata) - self.used)
        self.log.property("errata.all_used", "[errata] of the file that name no check of the review",
                          ", ".join(unused) or "none", not unused, "none (every recorded finding is attached)",
                          source="model file [errata]")


class ReviewRun:
    """The review's sections in their order, one call each: a chapter narrates between them, :func:`run_checks`
    runs them all. The conditions (which sections run, when stale errata are checked) live here only.

    Parameters
    ----------
    model : analysis.data.LinearModel
        The model file as read.
    log : analysis.checks.CheckLog, optional
        Where the checks go (a new ``CheckLog("review")`` by default).
    full : bool
        Add the coupling section, and the controllability section also when the file publishes no
        controllability or observability claim (both hold no verdict about the entries).

    Attributes
    ----------
    review : Review
        What the sections found so far.
    log : ErrataLog
        ``log`` with the file's recorded errata attached.
    base : analysis.checks.CheckLog
        The log given (or created).
    """

    #: The sections, in order (method names).
    SECTIONS = ("structure", "trim", "sanity", "signs", "modes", "coupling", "controllability", "published")

    def __init__(self, model: LinearModel, log: CheckLog | None = None, *, full: bool = False):
        self.base = log or CheckLog("review")
        self.log = ErrataLog(self.base, model.meta.get("errata"))
        self.review = Review(model=model)
        self.full = full

    def structure(self) -> Structure:
        """Section 1, :func:`review_structure`.

        Returns
        -------
        Structure
            The states sorted into rigid-body and extra ones (also kept in ``review.structure``).
        """
        self.review.structure = review_structure(self.review.model, self.log)
        return self.review.structure

    def trim(self) -> TrimEstimate:
        """Section 2, :func:`review_trim`.

        Returns
        -------
        TrimEstimate
            The trim inferred from the entries.
        """
        return review_trim(self.review, self.log)

    def sanity(self):
        """Section 3, :func:`review_sanity`.

        Returns
        -------
        analysis.sanity.SanityTable
            The term-by-term table of the rigid-body entries.
        """
        return review_sanity(self.review, self.log)

    def signs(self) -> list:
        """Section 4, :func:`review_signs`.

        Returns
        -------
        list
            The sign rows of the derivatives Sect. 3.4 argues for.
        """
        return review_signs(self.review, self.log)

    def modes(self):
        """Section 5, :func:`review_modes`.

        Returns
        -------
        analysis.modes.ModeTable
            The modes, named from their eigenvectors.
        """
        return review_modes(self.review, self.log)

    def coupling(self) -> Coupling | None:
        """Section 6a, :func:`review_coupling` when ``full``.

        Returns
        -------
        Coupling or None
            The coupling of the eq. (3.9) blocks, or None when not run.
        """
        return review_coupling(self.review, self.log) if self.full else None

    def controllability(self) -> dict:
        """Section 6b, :func:`review_controllability` when ``full`` or the file publishes a controllability or
        observability claim.

        Returns
        -------
        dict
            Its result, or ``{}`` when not run.
        """
        if self.full or any(p.kind in ("controllable", "observable") for p in self.review.model.published):
            return review_controllability(self.review, self.log)
        return {}

    def published(self) -> None:
        """Section 7, :func:`review_published`, then (when the file records errata) the check that none is stale."""
        review_published(self.review, self.log)
        if self.log.errata:
            self.log.check_unused()

    def run(self) -> tuple[Review, CheckLog]:
        """Every section in order.

        Returns
        -------
        (Review, analysis.checks.CheckLog)
            What the review found, and the log given (or created) with its checks.
        """
        for name in self.SECTIONS:
            getattr(self, name)()
        return self.review, self.base


def run_checks(model: LinearModel, log: CheckLog | None = None, *, full: bool = False) -> tuple[Review, CheckLog]:
    """Every check of the review in order (:class:`ReviewRun`; ``full`` adds the coupling and controllability
    sections, which hold no verdict about the entries).

    Parameters
    ----------
    model : analysis.data.LinearModel
        The model file as read.
    log : analysis.checks.CheckLog, optional
        Where the checks go.
    full : bool
        Add the coupling and controllability sections.

    Returns
    -------
    (Review, analysis.checks.CheckLog)
        What the review found, and the log with its checks.
    """
    return ReviewRun(model, log, full=full).run()
