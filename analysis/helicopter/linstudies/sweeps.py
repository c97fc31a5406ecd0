"""The linear models across speed as records: full against reduced, product of inertia, derivatives, heave fit."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from analysis.base.config import flight_regime
from analysis.helicopter.derivatives import drag_damping_estimate, hub_moment_per_tilt
from analysis.helicopter.dimensional import STATES8, direct_derivatives, rigid_body_terms
from analysis.helicopter.linmodel import (LinearizedModel, linearize_full, linearize_sweep, linearize_trim,
                                          quasi_static_reduction)
from analysis.helicopter.modepairs import pair_modes
from analysis.helicopter.trim import TrimResult, level_flight, trim
from analysis.helicopter.xcell import INPUTS
from analysis.numerics.heave import heave_response
from analysis.numerics.modes import modal_analysis
from analysis.numerics.stepstudy import relative_error
from analysis.helicopter.linstudies.numerics import (
    ab_error, kinematic_rows_max,
)
from analysis.helicopter.linstudies.turns import (
    _FORCE_ROW_INDEX, roll_yaw,
)

__all__ = ["dominated_from", "ReductionStudy", "reduction_study", "InertiaStudy", "inertia_study", "DerivativeSweep",
           "derivative_sweep", "heave_of", "DerivativeChecks", "derivative_checks"]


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
