"""The linearization's numerics as records: step study, small perturbations, rank tests, sanity checks per condition."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.helicopter.dimensional import STATES8
from analysis.helicopter.linmodel import (LinearizedModel)
from analysis.helicopter.sanity import SanityTable, sanity_check
from analysis.numerics.controllability import ctrb_matrix, numerical_rank, obsv_matrix, output_matrix, pbh_test
from analysis.numerics.matrixstudy import stacked
from analysis.numerics.stepstudy import relative_error, richardson_jacobian, step_study

__all__ = ["JacobianStudy", "SLOPE_RANGES", "jacobian_study", "PerturbationRemainder", "small_perturbation",
           "RankTests", "rank_tests", "log_rank_checks", "model_sanity", "holding", "log_sanity_checks", "ab_error",
           "kinematic_rows_max"]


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
