"""The linearization chapter's studies as records: step study, small perturbations, rank tests, sanity checks."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.config import flight_regime
from analysis.helicopter.derivatives import drag_damping_estimate, hub_moment_per_tilt
from analysis.helicopter.dimensional import FORCE_ROWS, STATE_UNITS8, STATES8, direct_derivatives, rigid_body_terms
from analysis.helicopter.linmodel import (LinearizedModel, linearize_full, linearize_sweep, linearize_trim,
                                          quasi_static_reduction)
from analysis.helicopter.modepairs import pair_modes
from analysis.helicopter.sanity import SanityTable, expected_terms, sanity_check
from analysis.helicopter.trim import TrimResult, coordinated_turn, level_flight, trim
from analysis.helicopter.xcell import INPUTS
from analysis.numerics.controllability import ctrb_matrix, numerical_rank, obsv_matrix, output_matrix, pbh_test
from analysis.numerics.matrixstudy import stacked
from analysis.numerics.heave import heave_response
from analysis.numerics.modes import match_modes, modal_analysis
from analysis.numerics.stepstudy import relative_error, richardson_jacobian, step_study

__all__ = ["JacobianStudy", "SLOPE_RANGES", "jacobian_study", "PerturbationRemainder", "small_perturbation",
           "RankTests", "rank_tests", "log_rank_checks", "model_sanity", "holding", "log_sanity_checks", "TURN_SANITY",
           "log_turn_sanity", "pitch_rate_remainders", "dominated_from", "turn_body_rates", "roll_yaw", "ab_error",
           "kinematic_rows_max", "straight_flight_derivatives", "changed_kinematic_entries", "TurnLinearization",
           "turn_linearization", "ReductionStudy", "reduction_study", "InertiaStudy", "inertia_study",
           "DerivativeSweep", "derivative_sweep", "TurnSanity", "turn_sanity", "TurnModes", "turn_modes", "heave_of",
           "DerivativeChecks", "derivative_checks"]


@dataclass(frozen=True)
class JacobianStudy:
    """The error of difference Jacobians of the rigid-body model against a Richardson reference, per condition.

    Attributes
    ----------
    studies : dict
        Condition (airspeed [m/s]) -> :class:`analysis.numerics.stepstudy.StepStudy` against the first reference.
    references : dict
        Condition -> the two Richardson references ``(R1, R2)`` of base steps ``ref_steps`` [-].
    """

    studies: dict
    references: dict

    @property
    def reference_floor(self) -> float:
        """Row-relative difference of the two references, worst over the conditions [-]."""
        return max(relative_error(*[r.J for r in self.references[V]])[0] for V in self.references)

    @property
    def reference_estimate(self) -> float:
        """The references' own error estimates (the last extrapolation's change), row-relative, worst over both
        references and the conditions [-]."""
        return max(float((r.error / np.max(np.abs(r.J), axis=1, keepdims=True)).max())
                   for V in self.references for r in self.references[V])

    def error_at(self, scheme: str, rel_step: float) -> dict:
        """The row-relative error of one scheme at one step, per condition.

        Parameters
        ----------
        scheme : {"forward", "central"}
            The difference scheme.
        rel_step : float
            The step parameter ``s`` [-].

        Returns
        -------
        dict
            Condition -> error [-].
        """
        return {V: self.studies[V].error_at(scheme, rel_step) for V in self.studies}

    def slopes(self, V: float) -> tuple:
        """The slopes of log error against log step over the ranges of :data:`SLOPE_RANGES`, at one condition.

        Parameters
        ----------
        V : float
            The condition's airspeed [m/s].

        Returns
        -------
        tuple of float
            One slope per range, in the order of :data:`SLOPE_RANGES` [-].
        """
        return tuple(self.studies[V].slope(scheme, lo, hi) for scheme, lo, hi in SLOPE_RANGES.values())

    def slope_spreads(self, V: float) -> dict:
        """How far each slope may move between machines (``StepStudy.slope_spread`` with :attr:`reference_floor`).

        Parameters
        ----------
        V : float
            The condition's airspeed [m/s].

        Returns
        -------
        dict
            Range name of :data:`SLOPE_RANGES` -> spread [-].
        """
        return {k: self.studies[V].slope_spread(scheme, lo, hi, floor=self.reference_floor)
                for k, (scheme, lo, hi) in SLOPE_RANGES.items()}

    def best_error(self, scheme: str) -> float:
        """The smallest error of one scheme over every step and condition of the study.

        Parameters
        ----------
        scheme : {"forward", "central"}
            The difference scheme.

        Returns
        -------
        float
            The error [-].
        """
        return min(self.studies[V].best(scheme)[1] for V in self.studies)


#: The step ranges whose slopes the step study measures: name -> (scheme, smallest step, largest step) [-]; forward
#: and central in their truncation ranges (slopes 1 and 2), central in its round-off range (slope -1).
SLOPE_RANGES = {"f": ("forward", 1e-6, 1e-3), "c": ("central", 1e-5, 1e-2), "rc": ("central", 1e-12, 1e-9)}


def jacobian_study(f: Callable, points: Mapping[float, tuple], rel_steps: Sequence[float],
                   ref_steps: tuple[float, float], *, levels: int = 4) -> JacobianStudy:
    """Study the step of difference Jacobians ``[A B]`` of a rigid-body model at trims.

    At each trim ``z0 = [x0[:8], u0]``; the reference is a Richardson extrapolation of central differences at
    ``h, h/2, ..., h/2^(levels-1)`` with a base step ``h`` of each of ``ref_steps``.

    Parameters
    ----------
    f : callable
        ``f(x8, u) -> x8'`` (``Helicopter.rigid_body_f``).
    points : mapping
        Condition (airspeed [m/s]) -> ``(X, U)`` of its trim [SI].
    rel_steps : sequence of float
        The step parameters ``s`` of the study [-].
    ref_steps : (float, float)
        Base steps of the two references [-].
    levels : int
        Richardson levels [-].

    Returns
    -------
    JacobianStudy
        The studies and references per condition.
    """
    studies, refs = {}, {}
    fz = stacked(f, 8)
    for V, (X, U) in points.items():
        z0 = np.concatenate([X[:8], U])
        R1 = richardson_jacobian(fz, z0, np.full(len(z0), ref_steps[0]), levels=levels)
        R2 = richardson_jacobian(fz, z0, np.full(len(z0), ref_steps[1]), levels=levels)
        refs[V] = (R1, R2)
        studies[V] = step_study(fz, z0, R1.J, rel_steps)
    return JacobianStudy(studies, refs)


@dataclass(frozen=True)
class PerturbationRemainder:
    """The remainder of the linear prediction ``A dx + B du`` of a nonlinear model's response to perturbations.

    Attributes
    ----------
    V : float
        Airspeed of the trim [m/s].
    sizes : tuple of float
        Perturbation sizes eps [SI units of x and u].
    absolute : tuple of float
        ``norm(dx' - A dx - B du)`` per size [SI units of x'].
    relative : tuple of float
        The same over ``norm(dx')`` per size [-].
    """

    V: float
    sizes: tuple
    absolute: tuple
    relative: tuple

    @property
    def ratios(self) -> list:
        """``R(eps_k) / R(eps_k+1)`` of consecutive sizes [-]: about 4 for halved sizes (remainder of second
        order)."""
        return [self.absolute[k] / self.absolute[k + 1] for k in range(len(self.absolute) - 1)]

    def rows(self) -> list:
        """One row per size: ``[V, eps, absolute, relative]`` (V as text).

        Returns
        -------
        list of list
            The rows [m/s as text, SI, SI units of x', -].
        """
        return [[f"{self.V:g}", e, a, r] for e, a, r in zip(self.sizes, self.absolute, self.relative)]


def small_perturbation(f: Callable, model: LinearizedModel, direction, sizes: Sequence[float]) -> PerturbationRemainder:
    """Perturb every state and input of a trim at once and compare with the linear prediction.

    With ``dx = eps d[:8]`` and ``du = eps d[8:]`` (eq. 3.4, ``x = x0 + dx``, ``u = u0 + du``), the remainder is
    ``norm(f(x0 + dx, u0 + du) - f(x0, u0) - A dx - B du)``.

    Parameters
    ----------
    f : callable
        ``f(x, u) -> x'`` of the model linearized (``Helicopter.rigid_body_f``).
    model : analysis.helicopter.linmodel.LinearizedModel
        Its linearization (``x0``, ``u0``, ``A``, ``B``, ``V``).
    direction : array_like
        The direction d, 8 state then 4 input components [-].
    sizes : sequence of float
        The sizes eps [SI units of x and u].

    Returns
    -------
    PerturbationRemainder
        The remainder per size.
    """
    direction = np.asarray(direction, dtype=float)
    n = len(model.x0)
    f0 = f(model.x0, model.u0)
    absolute, relative = [], []
    for e in sizes:
        dx, du = e * direction[:n], e * direction[n:]
        actual = f(model.x0 + dx, model.u0 + du) - f0
        pred = model.A @ dx + model.B @ du
        absolute.append(float(np.linalg.norm(actual - pred)))
        relative.append(float(np.linalg.norm(actual - pred) / np.linalg.norm(actual)))
    return PerturbationRemainder(model.V, tuple(sizes), tuple(absolute), tuple(relative))


@dataclass(frozen=True)
class RankTests:
    """Controllability with every input and observability with sensor sets, of one linear model.

    Attributes
    ----------
    V : float
        Airspeed [m/s].
    ctrb : (RankResult, PBHResult)
        Rank of the column-equilibrated controllability matrix ``[B, AB, ..., A^7 B]`` and the PBH test.
    obsv : dict
        Sensor set name -> rank of the row-equilibrated observability matrix ``[C; CA; ...; CA^7]`` and the PBH
        test.
    """

    V: float
    ctrb: tuple
    obsv: dict = field(default_factory=dict)

    def rows(self) -> list:
        """One row per test: ``[V, test, rank, margin, PBH passes]``.

        Returns
        -------
        list of list
            The rows [m/s as text, -, -, -, bool].
        """
        rM, pb = self.ctrb
        out = [[f"{self.V:g}", "controllability (4 inputs)", rM.rank, rM.kept_margin, pb.controllable]]
        for name, (rO, po) in self.obsv.items():
            out.append([f"{self.V:g}", f"observability, {name}", rO.rank, rO.kept_margin, po.observable])
        return out

    def pbh_rows(self, sensors: str) -> list:
        """The PBH test of one sensor set, mode by mode: ``[V, eigenvalue, rank, observable, margin]``.

        Parameters
        ----------
        sensors : str
            The sensor set's name.

        Returns
        -------
        list of list
            The rows [m/s as text, 1/s, -, bool, -].
        """
        return [[f"{self.V:g}", complex(md.eigenvalue), md.obsv.rank, md.observable, md.obsv.kept_margin]
                for md in self.obsv[sensors][1].modes]


def rank_tests(model: LinearizedModel, sensors: Mapping[str, Sequence[str]],
               states: Sequence[str] = STATES8) -> RankTests:
    """Rank and PBH tests of controllability and of observability with each sensor set.

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        The linear model (``A``, ``B``, ``V``).
    sensors : mapping
        Sensor set name -> the states it measures.
    states : sequence of str
        The model's states, in order.

    Returns
    -------
    RankTests
        The results.
    """
    A, B = model.A, model.B
    ctrb = (numerical_rank(ctrb_matrix(A, B), equilibrate="columns"), pbh_test(A, B, states=list(states)))
    obsv = {}
    for name, sens in sensors.items():
        C = output_matrix(states, sens)
        obsv[name] = (numerical_rank(obsv_matrix(A, C), equilibrate="rows"), pbh_test(A, None, C, states=list(states)))
    return RankTests(model.V, ctrb, obsv)


def log_rank_checks(log: CheckLog, tests: Mapping[float, RankTests], sensors: str) -> None:
    """Log, per condition, full rank of the controllability matrix and of one sensor set's observability matrix.

    The checks ``ctrb_<V>`` and ``obsv_ahrs_<V>``: rank 8 and every mode passing the PBH test (Sect. 3.3, text
    after eq. 3.15).

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    tests : mapping
        Condition (airspeed [m/s]) -> its :class:`RankTests`.
    sensors : str
        The sensor set of the observability checks (the AHRS set).
    """
    for V, t in tests.items():
        rM, pb = t.ctrb
        log.property(f"ctrb_{V:g}", f"rank of the controllability matrix at {V:g} m/s [-]", rM.rank,
                     rM.rank == 8 and bool(pb.controllable), "8, and every mode passes PBH (controllable)",
                     source="Sect. 3.3, text after eq. (3.15)", unit="-")
        rO, po = t.obsv[sensors]
        log.property(f"obsv_ahrs_{V:g}", f"rank of the observability matrix, AHRS sensors, at {V:g} m/s [-]",
                     rO.rank, rO.rank == 8 and bool(po.observable), "8, and every mode passes PBH (observable)",
                     source="Sect. 3.3, text after eq. (3.15)", unit="-")


def model_sanity(model: LinearizedModel, **kwargs) -> SanityTable:
    """:func:`analysis.helicopter.sanity.sanity_check` of a linear model's A at its own trim.

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        The model (``A``; trim attitude ``theta0``, ``phi0`` [rad], velocities ``U0``, ``V0``, ``W0`` [m/s],
        ``g`` [m/s²]), with the 8 states of :data:`analysis.helicopter.dimensional.STATES8`.
    **kwargs : dict
        Passed on to ``sanity_check`` (``atol``, ``include_zeros``, the trim rates, ...).

    Returns
    -------
    SanityTable
        The entries checked.
    """
    m = model
    return sanity_check(m.A, STATES8, m.theta0, m.phi0, m.U0, m.V0, m.W0, m.g, **kwargs)


def holding(table: SanityTable) -> str:
    """How many entries of a sanity table hold, ``"k of n"``.

    Parameters
    ----------
    table : SanityTable
        The entries (or a selection of them).

    Returns
    -------
    str
        The count as text.
    """
    return f"{sum(e.holds for e in table)} of {len(table)}"


def log_sanity_checks(log: CheckLog, tables: Mapping[float, SanityTable], conditions: Sequence[float]) -> None:
    """Log, per condition, the gravity and kinematic entries and the structural zeros of A holding.

    The checks ``sanity_exact_<V>`` and ``sanity_zeros_<V>`` (Sect. 3.3 text, eqs. 3.10-3.13).

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    tables : mapping
        Condition (airspeed [m/s]) -> its sanity table.
    conditions : sequence of float
        The conditions to log, in order (keys of ``tables``) [m/s].
    """
    for V in conditions:
        t = tables[V]
        ex = t.select("gravity", "kinematic")
        log.property(f"sanity_exact_{V:g}", f"gravity and kinematic entries holding at {V:g} m/s [-]", holding(ex),
                     ex.all_hold, "all, within the accuracy of the linearization",
                     source="Sect. 3.3 text, eqs. (3.10)-(3.13)", unit="-")
        zs = t.select("zero")
        log.property(f"sanity_zeros_{V:g}", f"structural zeros holding at {V:g} m/s [-]", holding(zs), zs.all_hold,
                     "all", source="eqs. (3.10)-(3.13)", unit="-")


#: The checks of the sanity table in a turn: (kinds of entry, check id, what holds).
TURN_SANITY = ((("gravity", "kinematic"), "turn_sanity_exact", "gravity and kinematic entries"),
               (("zero",), "turn_sanity_zeros", "structural zeros"),
               (("velocity", "rate"), "turn_sanity_rate", "velocity and rate terms, aerodynamic part removed"))


def log_turn_sanity(log: CheckLog, table: SanityTable) -> None:
    """Log the entries of the sanity table in a turn holding, kind by kind (:data:`TURN_SANITY`).

    Against eqs. (3.10)-(3.13) re-derived with the trim rates.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    table : SanityTable
        The extended sanity check in the turn (aerodynamic part removed from the velocity and rate entries).
    """
    for kinds, cid, what in TURN_SANITY:
        sel = table.select(*kinds)
        log.property(cid, f"{what} holding in the turn [-]", holding(sel), sel.all_hold,
                     "all, within the accuracy of the linearization", source="eqs. (3.10)-(3.13) re-derived with trim "
                     "rates (eqs. lin-turn-kin to lin-turn-inertia)", unit="-")


def pitch_rate_remainders(models: Sequence[LinearizedModel]) -> tuple[np.ndarray, np.ndarray]:
    """The aerodynamic part of entries (2,3) and (1,3) of A over their velocity term, per model.

    ``abs(a_wq - U0) / abs(U0)`` (``Z_q/m`` against ``U0``) and ``abs(a_uq + W0) / abs(W0)`` (``X_q/m`` against
    ``-W0``); NaN where the velocity is zero.

    Parameters
    ----------
    models : sequence of analysis.helicopter.linmodel.LinearizedModel
        The models (``entry``, ``U0``, ``W0`` [m/s]).

    Returns
    -------
    (ndarray, ndarray)
        The two ratios per model [-].
    """
    ratio_Z = np.array([abs(m.entry("w", "q") - m.U0) / abs(m.U0) if m.U0 else np.nan for m in models])
    ratio_X = np.array([abs(m.entry("u", "q") + m.W0) / abs(m.W0) if m.W0 else np.nan for m in models])
    return ratio_Z, ratio_X


def dominated_from(V, ok) -> float:
    """The lowest speed from which a property holds at every higher speed of a sweep.

    Parameters
    ----------
    V : array_like
        The speeds, ascending [m/s].
    ok : array_like of bool
        Whether the property holds at each.

    Returns
    -------
    float
        The speed [m/s]; NaN when it does not hold at the highest speed.
    """
    ok = np.asarray(ok)
    return float(np.asarray(V)[np.argmax(ok & np.cumprod(ok[::-1])[::-1].astype(bool))]) if ok[-1] else float("nan")


def turn_body_rates(psi_dot: float, theta0: float, phi0: float) -> np.ndarray:
    """The body rates of a steady turn at an attitude.

    ``(p, q, r) = psi' (-sin(theta0), sin(phi0) cos(theta0), cos(phi0) cos(theta0))`` (Euler-angle kinematics).

    Parameters
    ----------
    psi_dot : float
        Turn rate [rad/s].
    theta0, phi0 : float
        Pitch and roll attitudes [rad].

    Returns
    -------
    ndarray
        ``(p0, q0, r0)`` [rad/s].
    """
    return psi_dot * np.array([-np.sin(theta0), np.sin(phi0) * np.cos(theta0), np.cos(phi0) * np.cos(theta0)])


def roll_yaw(inertia, L, N) -> tuple:
    """Roll and yaw accelerations from the rolling and yawing moments, coupled by the product of inertia.

    ``p' = (I_zz L + I_xz N) / Gamma``, ``r' = (I_xz L + I_xx N) / Gamma``, ``Gamma = I_xx I_zz - I_xz^2``
    (eq. lin-gamma).

    Parameters
    ----------
    inertia : analysis.helicopter.dimensional.Inertia
        ``Ixx``, ``Izz``, ``Ixz`` [kg m²] and ``Gamma`` [kg² m⁴].
    L, N : float or ndarray
        Rolling and yawing moments, or their derivatives [N m per unit].

    Returns
    -------
    tuple
        ``(p', r')`` [rad/s² per unit].
    """
    I = inertia  # noqa: E741
    return (I.Izz * L + I.Ixz * N) / I.Gamma, (I.Ixz * L + I.Ixx * N) / I.Gamma


#: Rows of the 8-state A and B that are pure kinematics: theta' and phi'.
_KINEMATIC_ROWS = [STATES8.index("theta"), STATES8.index("phi")]


def ab_error(A, B, A_ref, B_ref, rows: Sequence[int] | None = None) -> float:
    """The larger row-relative error of two matrices against their references (:func:`relative_error`).

    ``max(e(A, A_ref), e(B, B_ref))`` with ``e(J, R) = max_ij abs(J_ij - R_ij) / max_k abs(R_ik)``.

    Parameters
    ----------
    A, B : ndarray
        The matrices compared (a state and an input matrix, or two derivative matrices) [unit of row per unit].
    A_ref, B_ref : ndarray
        Their references, of the same shapes.
    rows : sequence of int, optional
        Only these rows (all by default).

    Returns
    -------
    float
        The error [-].
    """
    if rows is not None:
        A, B, A_ref, B_ref = A[rows], B[rows], A_ref[rows], B_ref[rows]
    return max(relative_error(A, A_ref)[0], relative_error(B, B_ref)[0])


def kinematic_rows_max(M) -> float:
    """The largest magnitude in the theta' and phi' rows (rows 4 and 8) of an 8-state matrix.

    Parameters
    ----------
    M : ndarray
        A matrix with the rows of :data:`analysis.helicopter.dimensional.STATES8` (A, B, or D = J(A - K)).

    Returns
    -------
    float
        ``max abs(M_ij)`` over those rows [unit of the entries].
    """
    return float(np.abs(M[_KINEMATIC_ROWS]).max())


def straight_flight_derivatives(model: LinearizedModel) -> np.ndarray:
    """The derivatives a straight-flight reading of A gives about a turning trim, ``J (A - K_straight)``.

    ``K_straight`` is :func:`analysis.helicopter.dimensional.rigid_body_terms` at the trim with the body rates
    ``p, q, r`` set to zero (the general forms of eqs. 3.10-3.13).

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        The linearization about the turn (``A``, ``x0``, ``g`` [m/s²], ``inertia``).

    Returns
    -------
    ndarray
        The 8 x 8 derivatives [N or N m per unit of state].
    """
    x_straight = np.where(np.isin(STATES8, ("p", "q", "r")), 0.0, model.x0)
    return model.inertia.matrix() @ (model.A - rigid_body_terms(x_straight, model.g))


def changed_kinematic_entries(terms: Mapping, straight: Mapping, atol: float) -> list:
    """The kinematic entries of A whose term in a turn differs from the straight-flight term (zero where absent).

    Parameters
    ----------
    terms : mapping
        ``(row, col)`` -> :class:`analysis.helicopter.sanity.Term` of the turn
        (:func:`analysis.helicopter.sanity.expected_terms` with the trim rates).
    straight : mapping
        The same without rates.
    atol : float
        The smallest difference counted [unit of the entry].

    Returns
    -------
    list of (int, int)
        The entries' 1-based positions, sorted.
    """
    return sorted((STATES8.index(r) + 1, STATES8.index(c) + 1) for (r, c), t in terms.items()
                  if t.kind == "kinematic" and abs(t.value - (straight[(r, c)].value if (r, c) in straight else 0.0))
                  > atol)


@dataclass(frozen=True)
class TurnLinearization:
    """A coordinated turn trimmed with the PI and with the ideal governor, and its linear models.

    Attributes
    ----------
    trim : TrimResult
        The turn trimmed with the model's PI governor.
    trim_ideal : TrimResult
        The same turn with the ideal governor of the quasi-static model.
    model : LinearizedModel
        The quasi-static 8-state model linearized about :attr:`trim` (trim rates allowed).
    full : LinearizedModel
        The full model, rotor states kept, about the same trim.
    reduced : LinearizedModel
        :attr:`full` with the rotor states eliminated (quasi-static reduction).
    residual : float
        Largest derivative of the quasi-static model at :attr:`trim` [SI units of x'].
    """

    trim: TrimResult
    trim_ideal: TrimResult
    model: LinearizedModel
    full: LinearizedModel
    reduced: LinearizedModel
    residual: float

    @property
    def governor_difference(self) -> tuple:
        """Largest difference of the rigid-body states and of the inputs, PI against ideal-governor trim [SI]."""
        return (float(np.abs(self.trim.X[:8] - self.trim_ideal.X[:8]).max()),
                float(np.abs(self.trim.U - self.trim_ideal.U).max()))

    @property
    def reduction_error(self) -> float:
        """Row-relative difference of ``[A B]`` of :attr:`reduced` against :attr:`model` [-]."""
        return ab_error(self.reduced.A, self.reduced.B, self.model.A, self.model.B)


def turn_linearization(heli, V: float, psi_dot: float) -> TurnLinearization:
    """Trim a level coordinated turn with both governors and linearize it, quasi-static and full.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model with its PI governor.
    V : float
        Airspeed [m/s].
    psi_dot : float
        Turn rate [rad/s] (positive: to starboard).

    Returns
    -------
    TurnLinearization
        The trims and linear models.
    """
    turn = trim(coordinated_turn(V, psi_dot), heli)
    turn_ideal = trim(coordinated_turn(V, psi_dot), heli.with_governor("ideal"))
    model = linearize_trim(turn, heli, allow_rates=True)
    full = linearize_full(turn, heli, allow_rates=True)
    return TurnLinearization(turn, turn_ideal, model, full, quasi_static_reduction(full),
                             float(np.abs(heli.rigid_body_f(model.x0, model.u0)).max()))


@dataclass(frozen=True)
class ReductionStudy:
    """The full model with rotor states against the quasi-static 8-state model, per condition.

    Attributes
    ----------
    full : dict
        Condition (airspeed [m/s]) -> the full model, rotor states kept.
    reduced : dict
        Condition -> the full model with the rotor states eliminated (quasi-static reduction).
    quasi_static : dict
        Condition -> the quasi-static 8-state model.
    pairs : dict
        Condition -> the modes of both models side by side (:func:`analysis.helicopter.modepairs.pair_modes`), at
        the conditions paired.
    """

    full: dict
    reduced: dict
    quasi_static: dict
    pairs: dict

    @property
    def error(self) -> float:
        """Largest row-relative difference of ``[A B]``, reduced full model against quasi-static, over the
        conditions [-]."""
        return max(ab_error(self.reduced[V].A, self.reduced[V].B, self.quasi_static[V].A, self.quasi_static[V].B)
                   for V in self.full)

    @property
    def compared(self) -> dict:
        """``(condition, mode name) -> (reduced eigenvalue, full eigenvalue)`` for every named mode [1/s]."""
        return {(V, p.reduced_name): (p.reduced, p.full) for V in self.pairs for p in self.pairs[V]
                if p.reduced_name != "–"}

    def rows(self) -> list:
        """The pairs' table rows, condition by condition.

        Returns
        -------
        list of list
            One row per pair (:meth:`analysis.helicopter.modepairs.ModePair.row`).
        """
        return [p.row() for V in self.pairs for p in self.pairs[V]]

    def slow(self, real_above: float = -0.5) -> list:
        """The compared modes whose full-model eigenvalue has its real part above a bound.

        Parameters
        ----------
        real_above : float
            The bound [1/s].

        Returns
        -------
        list of tuple
            ``(condition, mode name)`` keys of :attr:`compared`.
        """
        comp = self.compared
        return [k for k in comp if comp[k][1].real > real_above]

    def slow_names(self, real_above: float = -0.5) -> str:
        """The slow modes' names, sorted and joined by commas.

        Parameters
        ----------
        real_above : float
            The bound on the real part [1/s].

        Returns
        -------
        str
            E.g. ``"dutch roll, heave, phugoid"``.
        """
        return ", ".join(sorted({k[1] for k in self.slow(real_above)}))

    def slow_error(self, real_above: float = -0.5) -> float:
        """Largest relative eigenvalue difference of the slow modes, ``abs(l_red - l_full) / abs(l_full)``.

        Parameters
        ----------
        real_above : float
            The bound on the real part [1/s].

        Returns
        -------
        float
            The difference [-].
        """
        comp = self.compared
        return max(abs(comp[k][0] - comp[k][1]) / abs(comp[k][1]) for k in self.slow(real_above))

    def mode(self, V: float, name: str) -> tuple:
        """One compared mode at one condition.

        Parameters
        ----------
        V : float
            The condition's airspeed [m/s].
        name : str
            The mode's name in the reduced model, e.g. ``"pitch"``.

        Returns
        -------
        tuple
            ``(reduced eigenvalue, full eigenvalue)`` [1/s].
        """
        return self.compared[(V, name)]


def reduction_study(heli, trims: Mapping[float, TrimResult], models: Mapping[float, LinearizedModel],
                    paired: Sequence[float], signatures8: Mapping, signatures12: Mapping) -> ReductionStudy:
    """Linearize the full model at each trim, eliminate its rotor states and pair its modes with the 8-state model's.

    The reduction is the Schur complement of eq. (3.8)'s 8-state form,
    ``A = A11 - A12 A22^-1 A21`` over the rotor states.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    trims : mapping
        Condition (airspeed [m/s]) -> its trim.
    models : mapping
        Condition -> the quasi-static 8-state model at that trim.
    paired : sequence of float
        The conditions whose modes are paired [m/s].
    signatures8, signatures12 : mapping
        Mode signatures of the 8-state and the full model (:func:`analysis.helicopter.linmodel.signatures`).

    Returns
    -------
    ReductionStudy
        The full and reduced models and the mode pairs.
    """
    full = {V: linearize_full(trims[V], heli) for V in trims}
    reduced = {V: quasi_static_reduction(full[V]) for V in trims}
    pairs = {V: pair_modes(f"{V:g}", modal_analysis(models[V].A, STATES8, signatures8, flight=flight_regime(V)),
                           modal_analysis(full[V].A, full[V].states, signatures12, flight=flight_regime(V)))
             for V in paired}
    return ReductionStudy(full, reduced, {V: models[V] for V in trims}, pairs)


@dataclass(frozen=True)
class InertiaStudy:
    """The roll and yaw rows with a product of inertia, and eq. (3.14)'s printed input rows, against the perturbation.

    Attributes
    ----------
    model : LinearizedModel
        The 8-state model of the data file (``I_xz = 0``).
    DB : ndarray
        Its input derivatives of the applied forces and moments, differentiated directly [N or N m per unit].
    coupled : LinearizedModel
        The same airframe with a what-if ``I_xz``, trimmed and linearized at the same speed.
    D_coupled, DB_coupled : ndarray
        Its state and input derivatives, differentiated directly [N or N m per unit].
    """

    model: LinearizedModel
    DB: np.ndarray
    coupled: LinearizedModel
    D_coupled: np.ndarray
    DB_coupled: np.ndarray

    @property
    def _rigid_body(self) -> np.ndarray:
        return rigid_body_terms(self.coupled.x0, self.coupled.g)

    @property
    def rows(self) -> tuple:
        """The ``p'`` and ``r'`` rows of ``A`` of :attr:`coupled` in the general form [rad/s² per unit].

        ``K + (I_zz L + I_xz N) / Gamma`` and ``K + (I_xz L + I_xx N) / Gamma`` (:func:`roll_yaw`), ``K`` the
        rigid-body terms at the trim.
        """
        K = self._rigid_body
        return tuple(K[i] + acc for i, acc in zip((_IP, _IR), roll_yaw(self.coupled.inertia, self.D_coupled[_IP],
                                                                        self.D_coupled[_IR])))

    def scale(self, state: str) -> float:
        """The largest magnitude in one row of ``A`` of :attr:`coupled`.

        Parameters
        ----------
        state : str
            The row's state, ``"p"`` or ``"r"``.

        Returns
        -------
        float
            The row's scale [rad/s² per unit].
        """
        return np.abs(self.coupled.A[STATES8.index(state)]).max()

    @property
    def naive_error(self) -> float:
        """Row-relative error of ``p' = K + L / I_xx`` (``I_xz`` ignored) against the perturbation [-]."""
        naive = self._rigid_body[_IP] + self.D_coupled[_IP] / self.coupled.inertia.Ixx
        return float(np.abs(naive - self.coupled.A[_IP]).max() / self.scale("p"))

    @property
    def M_theta_c(self) -> float:
        """The pitching moment per collective of :attr:`model` [N m/rad]."""
        return self.DB[_IQ, _ITC]

    @property
    def printed_31(self) -> float:
        """Entry (3,1) of ``B`` as eq. (3.14) prints it, ``M_theta_c / m`` [rad/s² per rad]."""
        return self.DB[_IQ, _ITC] / self.model.inertia.m

    @property
    def corrected_31(self) -> float:
        """Entry (3,1) corrected, ``M_theta_c / I_yy`` [rad/s² per rad]."""
        return self.DB[_IQ, _ITC] / self.model.inertia.Iyy

    @property
    def printed_r(self) -> np.ndarray:
        """Row 7 (``r'``) of ``B`` as printed, ``(I_xz L + I_xx M) / Gamma`` [rad/s² per rad]."""
        return roll_yaw(self.model.inertia, self.DB[_IP], self.DB[_IQ])[1]

    @property
    def corrected_r(self) -> np.ndarray:
        """Row 7 corrected, ``(I_xz L + I_xx N) / Gamma`` [rad/s² per rad]."""
        return roll_yaw(self.model.inertia, self.DB[_IP], self.DB[_IR])[1]

    @property
    def printed_p(self) -> np.ndarray:
        """Row 6 (``p'``) of ``B`` as printed, ``(I_zz L + I_xz M) / Gamma``, at ``I_xz = 0`` [rad/s² per rad]."""
        return roll_yaw(self.model.inertia, self.DB[_IP], self.DB[_IQ])[0]

    @property
    def printed_p_coupled(self) -> np.ndarray:
        """Row 6 as printed for :attr:`coupled` [rad/s² per rad]."""
        return roll_yaw(self.coupled.inertia, self.DB_coupled[_IP], self.DB_coupled[_IQ])[0]

    @property
    def corrected_p_coupled(self) -> np.ndarray:
        """Row 6 corrected for :attr:`coupled`, ``(I_zz L + I_xz N) / Gamma`` [rad/s² per rad]."""
        return roll_yaw(self.coupled.inertia, self.DB_coupled[_IP], self.DB_coupled[_IR])[0]


#: Rows of the 8-state model (and of its derivative matrix D: L, M, N) for p, q, r; column of theta_c in B.
_IP, _IQ, _IR = STATES8.index("p"), STATES8.index("q"), STATES8.index("r")
_ITC = INPUTS.index("theta_c")


def inertia_study(heli, model: LinearizedModel, V: float, Ixz: float) -> InertiaStudy:
    """Differentiate the forces and moments of a model directly, and of the same airframe with a product of inertia.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model of ``model``.
    model : LinearizedModel
        Its 8-state model in level flight at ``V``.
    V : float
        The airspeed [m/s].
    Ixz : float
        The what-if product of inertia [kg m²].

    Returns
    -------
    InertiaStudy
        Both models and their directly differentiated derivatives.
    """
    heli_xz = heli.with_params(Ixz=Ixz)
    coupled = linearize_trim(trim(level_flight(V), heli_xz), heli_xz)
    D_xz, DB_xz, _ = direct_derivatives(coupled, heli_xz)
    return InertiaStudy(model, direct_derivatives(model, heli)[1], coupled, D_xz, DB_xz)


@dataclass(frozen=True)
class DerivativeSweep:
    """The 8-state model's dimensional derivatives along a level-flight sweep, with two estimates.

    Attributes
    ----------
    models : list of LinearizedModel
        One per converged trim, from hover.
    continuation : analysis.helicopter.trim.Continuation
        The trims and the first failure.
    derivatives : list of analysis.helicopter.dimensional.Derivatives
        One per model.
    hover : TrimResult
        The hover trim whose thrust the flapping-lag estimate uses.
    params : analysis.helicopter.xcell.Params
        The model's parameters [SI].
    """

    models: list
    continuation: object
    derivatives: list
    hover: TrimResult
    params: object

    @property
    def V(self) -> np.ndarray:
        """Airspeeds of the models [m/s]."""
        return np.array([m.V for m in self.models])

    def series(self, name: str) -> np.ndarray:
        """One derivative along the sweep.

        Parameters
        ----------
        name : str
            E.g. ``"Xu"``.

        Returns
        -------
        ndarray
            One value per model [its unit].
        """
        return np.array([d[name] for d in self.derivatives])

    def fuselage_share(self, from_speed: float = 5.0) -> np.ndarray:
        """The eq. (3.20) fuselage estimate of ``X_u / m`` over the model's, from a speed on [-].

        ``X_u/m ~ -rho V S_x / m`` (:func:`analysis.helicopter.derivatives.drag_damping_estimate`).

        Parameters
        ----------
        from_speed : float
            The lowest speed compared [m/s].

        Returns
        -------
        ndarray
            One share per model at or above ``from_speed`` [-].
        """
        P, fwd = self.params, self.V >= from_speed
        est = drag_damping_estimate(P.rho, self.V[fwd], P.S_fus_x, P.m)
        return est / (self.series("Xu")[fwd] / P.m)

    @property
    def Mq_estimate(self) -> float:
        """The flapping-lag estimate of hover ``M_q``, ``-(K_beta + T h_mr) tau_e`` (eq. 3.21) [N m s/rad]."""
        P = self.params
        return -hub_moment_per_tilt(P.K_beta, self.hover.outputs["T_mr"], P.h_mr) * P.tau_e

    @property
    def Mw_ratio(self) -> float:
        """Hover ``M_w`` over the largest along the sweep, as magnitudes [-]."""
        Mw = self.series("Mw")
        return abs(Mw[0]) / np.abs(Mw).max()


def derivative_sweep(heli, speeds, hover: TrimResult) -> DerivativeSweep:
    """Trim by continuation from hover, linearize each trim and take its dimensional derivatives ``D = J (A - K)``.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    speeds : array_like
        Airspeeds [m/s], increasing from 0.
    hover : TrimResult
        The hover trim (its thrust enters the flapping-lag estimate) [N].

    Returns
    -------
    DerivativeSweep
        The models, the continuation and the derivatives.
    """
    models, cont = linearize_sweep(heli, speeds)
    return DerivativeSweep(models, cont, [m.derivatives() for m in models], hover, heli.params)


#: Rows of D that hold a force or a moment (the others are kinematics).
_FORCE_ROW_INDEX = [k for k, F in enumerate(FORCE_ROWS) if F is not None]


@dataclass(frozen=True)
class TurnSanity:
    """The sanity checks of a coordinated turn's linear model: extended forms, from ``A`` alone, straight-flight forms.

    Attributes
    ----------
    model : LinearizedModel
        The quasi-static 8-state model in the turn (trim rates allowed).
    derivatives : analysis.helicopter.dimensional.Derivatives
        Its dimensional derivatives ``D = J (A - K_turn)``.
    D, DB : ndarray
        The state and input derivatives of the applied forces and moments, differentiated directly [N or N m per
        unit].
    extended : SanityTable
        Gravity, kinematic, velocity and rate terms with the trim rates, the aerodynamic part ``J^-1 D`` removed.
    alone : SanityTable
        Gravity, kinematic and zero entries with the trim rates, from ``A`` alone.
    reduced : SanityTable
        The extended table of the reduced full model (rotor states kept, then eliminated).
    printed : SanityTable
        The straight-flight forms (zeros, kinematic rows) applied in the turn.
    terms, straight_terms : dict
        The expected rigid-body terms with and without the trim rates
        (:func:`analysis.helicopter.sanity.expected_terms`).
    atol : float
        The tolerance of the tables [unit of the entry].
    """

    model: LinearizedModel
    derivatives: object
    D: np.ndarray
    DB: np.ndarray
    extended: SanityTable
    alone: SanityTable
    reduced: SanityTable
    printed: SanityTable
    terms: dict
    straight_terms: dict
    atol: float

    @property
    def direct_error(self) -> float:
        """Row-relative difference of ``J (A - K_turn)`` against the direct derivatives, force and moment rows [-]."""
        d = self.derivatives
        return ab_error(self.D, self.DB, d.D, d.DB, rows=_FORCE_ROW_INDEX)

    @property
    def kinematic(self) -> float:
        """Largest entry of ``A - K_turn`` in the ``theta'`` and ``phi'`` rows [1/s or -]."""
        return kinematic_rows_max(self.derivatives.D)

    @property
    def printed_failures(self) -> list:
        """Positions ``(row, column)`` where the straight-flight forms fail in the turn, sorted."""
        return sorted(e.position for e in self.printed.failures())

    @property
    def expected_failures(self) -> list:
        """The non-zero rate-dependent kinematic entries, where they should fail (:func:`changed_kinematic_entries`)."""
        return changed_kinematic_entries(self.terms, self.straight_terms, self.atol)

    @property
    def straight_derivatives(self) -> np.ndarray:
        """``J (A - K_straight)``: the derivatives a straight-flight ``K`` would give [N or N m per unit]."""
        return straight_flight_derivatives(self.model)

    @property
    def straight_error(self) -> float:
        """Row-relative error of :attr:`straight_derivatives` against the direct ones, force and moment rows [-]."""
        return relative_error(self.D[_FORCE_ROW_INDEX], self.straight_derivatives[_FORCE_ROW_INDEX])[0]

    @property
    def straight_kinematic(self) -> float:
        """Largest ``theta'`` or ``phi'`` row entry of :attr:`straight_derivatives` [1/s or -]."""
        return kinematic_rows_max(self.straight_derivatives)


def turn_sanity(heli, turn: TurnLinearization, atol: float) -> TurnSanity:
    """Check a coordinated turn's linear model against the rigid-body terms with and without its trim rates.

    The extended tables use the inertia ``J`` with ``I_zz + I_rot`` (eq. lin-turn-inertia) and remove the
    aerodynamic part ``J^-1 D`` of ``A``; the printed forms are eqs. (3.10)-(3.13) of straight flight.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    turn : TurnLinearization
        The turn's trims and linear models.
    atol : float
        Tolerance of the sanity tables [unit of the entry].

    Returns
    -------
    TurnSanity
        The tables, the derivatives and the expected terms.
    """
    lt, red = turn.model, turn.reduced
    It = lt.inertia.moments()
    D, DB, _ = direct_derivatives(lt, heli)
    extended = model_sanity(lt, atol=atol, include_zeros=True, inertia=It, aerodynamic=lt.inertia.inverse() @ D,
                            state_units=STATE_UNITS8, **lt.rates())
    alone = model_sanity(lt, atol=atol, include_zeros=True, include_velocity=False, inertia=It, **lt.rates())
    D_red, _, _ = direct_derivatives(red, heli)
    reduced = model_sanity(red, atol=atol, include_zeros=True, inertia=red.inertia.moments(),
                           aerodynamic=red.inertia.inverse() @ D_red, **red.rates())
    printed = model_sanity(lt, atol=atol, include_zeros=True, include_velocity=False)
    terms = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g, inertia=It, **lt.rates())
    straight = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g)
    return TurnSanity(lt, lt.derivatives(), D, DB, extended, alone, reduced, printed, terms, straight, atol)


@dataclass(frozen=True)
class TurnModes:
    """The modes of level flight and of a coordinated turn at the same speed, paired by participation.

    Attributes
    ----------
    level, turn : analysis.numerics.modes.ModeTable
        The modes of the two 8-state models.
    turn_of : dict
        Index of a level-flight mode -> the turn's mode of most similar participation
        (:func:`analysis.numerics.modes.match_modes`).
    """

    level: object
    turn: object
    turn_of: dict

    def pair(self, name: str) -> tuple:
        """A level-flight mode and the turn's mode paired with it.

        Parameters
        ----------
        name : str
            The level-flight mode's name, e.g. ``"spiral"``.

        Returns
        -------
        tuple
            ``(level mode, turn mode)``; the turn's may carry another name.
        """
        m = self.level[name]
        return m, self.turn_of[self.level.modes.index(m)]


def turn_modes(level: LinearizedModel, turn: LinearizedModel, V: float, signatures8: Mapping) -> TurnModes:
    """Name the modes of level flight and of a turn at the same speed from their eigenvectors, and pair them.

    Parameters
    ----------
    level, turn : LinearizedModel
        The 8-state models at the same airspeed.
    V : float
        That airspeed (it decides the flight regime of the names) [m/s].
    signatures8 : mapping
        The mode signatures (:func:`analysis.helicopter.linmodel.signatures`).

    Returns
    -------
    TurnModes
        Both mode tables and the pairing.
    """
    mt_turn = modal_analysis(turn.A, STATES8, signatures8, flight=flight_regime(V))
    mt_lvl = modal_analysis(level.A, STATES8, signatures8, flight=flight_regime(V))
    return TurnModes(mt_lvl, mt_turn, {i: mt_turn.modes[j] for i, j, _ in match_modes(mt_lvl, mt_turn)})


def heave_of(model: LinearizedModel):
    """The first-order equivalent climb-rate response to collective about a model's trim (the heave requirements).

    Parameters
    ----------
    model : LinearizedModel
        An 8-state model (states ``u, w, q, theta, v, p, r, phi``).

    Returns
    -------
    analysis.numerics.heave.HeaveFit or None
        :func:`analysis.numerics.heave.heave_response` in m/s per rad; None without a collective input.
    """
    x0 = dict(zip(model.states, map(float, model.x0)))
    return heave_response(model.A, model.B, model.states, model.inputs, unit="m/s per rad",
                          trim={"theta0": x0["theta"], "phi0": x0["phi"], "U0": x0["u"], "V0": x0["v"],
                                "W0": x0["w"]})


@dataclass(frozen=True)
class DerivativeChecks:
    """The dimensional derivatives of several conditions, checked: normalisation, kinematic rows, the direct route.

    Attributes
    ----------
    models : dict
        Condition (airspeed [m/s]) -> the 8-state model.
    derivatives : dict
        Condition -> its derivatives ``D = J (A - K)``, ``D_B = J B``.
    direct : dict
        Condition -> ``(D, D_B, ...)`` of the applied forces and moments differentiated directly
        (:func:`analysis.helicopter.dimensional.direct_derivatives`) [N or N m per unit].
    """

    models: dict
    derivatives: dict
    direct: dict

    @property
    def normalisation_error(self) -> float:
        """Largest row-relative error of ``(A, B)`` rebuilt from ``D``: ``A = J^-1 D + K``, ``B = J^-1 D_B`` [-]."""
        return max(ab_error(*self.derivatives[V].normalised(), self.models[V].A, self.models[V].B)
                   for V in self.models)

    @property
    def kinematic(self) -> float:
        """Largest entry of ``A - K`` in the ``theta'`` and ``phi'`` rows over the conditions [1/s or -]."""
        return max(kinematic_rows_max(self.derivatives[V].D) for V in self.models)

    @property
    def direct_error(self) -> float:
        """Largest row-relative difference of ``J (A - K)`` against the direct derivatives, force and moment rows
        [-]."""
        return max(ab_error(*self.direct[V][:2], self.derivatives[V].D, self.derivatives[V].DB,
                            rows=_FORCE_ROW_INDEX) for V in self.models)

    def column_difference(self, input_a: str, input_b: str) -> float:
        """The smallest row-relative difference between two columns of ``B`` over the conditions.

        Parameters
        ----------
        input_a, input_b : str
            Inputs, e.g. ``"theta_cr"`` and ``"theta_c"``.

        Returns
        -------
        float
            ``min over V of e(B[:, a], B[:, b])``, the error relative to each row of the second [-].
        """
        a, b = INPUTS.index(input_a), INPUTS.index(input_b)
        return min(relative_error(self.models[V].B[:, [a]], self.models[V].B[:, [b]])[0] for V in self.models)


def derivative_checks(heli, models: Mapping[float, LinearizedModel]) -> DerivativeChecks:
    """Take the dimensional derivatives of each model both ways: from ``A`` and ``B``, and from the forces directly.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model the linear models are of.
    models : mapping
        Condition (airspeed [m/s]) -> the 8-state model.

    Returns
    -------
    DerivativeChecks
        The derivatives of both routes per condition.
    """
    return DerivativeChecks(dict(models), {V: models[V].derivatives() for V in models},
                            {V: direct_derivatives(models[V], heli) for V in models})
