"""The X-Cell's drag damping across speed: the complete X_u/m, the fuselage's part and eq. (3.20)'s estimate."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.derivatives import COMPONENT_OFF, drag_damping_estimate
from analysis.helicopter.linmodel import linearize_trim

__all__ = ["DragDampingSweep", "drag_damping_sweep"]


@dataclass(frozen=True)
class DragDampingSweep:
    """The normalised drag damping at each trim of a level-flight sweep.

    Attributes
    ----------
    V : ndarray
        Flight speed [m/s].
    U0 : ndarray
        Body-axis forward velocity at the trim [m/s].
    total : ndarray
        ``X_u/m`` of the complete helicopter [1/s].
    fuselage : ndarray
        The fuselage's part: complete minus without fuselage, linearized at the same trim [1/s].
    estimate : ndarray
        Eq. (3.20), ``-rho U0 S_ref/m`` with ``S_ref`` the fuselage's frontal drag area [1/s].
    v_i : ndarray
        The main rotor's induced velocity at the trim [m/s].
    downwash : ndarray
        The fuselage's drag damping in the rotor downwash, ``-rho S_ref v_i / (2 m)`` [1/s]: its hover value,
        where eq. (3.20) gives 0.
    """

    V: np.ndarray
    U0: np.ndarray
    total: np.ndarray
    fuselage: np.ndarray
    estimate: np.ndarray
    v_i: np.ndarray
    downwash: np.ndarray

    def fast(self, v_min: float) -> np.ndarray:
        """The trims at or above a speed, ``V >= v_min`` [-].

        Parameters
        ----------
        v_min : float
            The lowest speed [m/s].

        Returns
        -------
        ndarray of bool
            One flag per trim.
        """
        return self.V >= v_min

    def estimate_deviation(self, v_min: float) -> float:
        """The largest relative deviation of the fuselage part from eq. (3.20) at ``V >= v_min``,
        ``max(abs(fuselage / estimate - 1))`` [-].

        Parameters
        ----------
        v_min : float
            The lowest speed [m/s].

        Returns
        -------
        float
            The deviation [-].
        """
        f = self.fast(v_min)
        return np.max(abs(self.fuselage[f] / self.estimate[f] - 1))

    def fuselage_share(self, V: float) -> float:
        """``fuselage / total`` at the trim nearest a speed [-].

        Parameters
        ----------
        V : float
            The speed [m/s].

        Returns
        -------
        float
            The fuselage's share of ``X_u`` [-].
        """
        k = np.argmin(abs(self.V - V))
        return self.fuselage[k] / self.total[k]


def drag_damping_sweep(heli, models: Sequence) -> DragDampingSweep:
    """The drag damping and its fuselage part at each trim of a sweep, against eq. (3.20).

    ``X_u,fus/m = (X_u - X_u,without fuselage)/m`` and ``X_u/m ~ -rho U0 S_fus,x / m`` (eq. 3.20); in the hover
    downwash the fuselage's part is ``-rho S_fus,x v_i / (2 m)``.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model (``rho`` [kg/m³], ``S_fus_x`` [m²], ``m`` [kg]).
    models : sequence of analysis.helicopter.linmodel.LinearizedModel
        The linear models of the sweep's trims (:func:`analysis.helicopter.linmodel.linearize_sweep`).

    Returns
    -------
    DragDampingSweep
        One entry per model, in its order.
    """
    P = heli.params
    Vs, U0s, xu_tot, xu_fus, xu_est, vis = [], [], [], [], [], []
    for lm in models:
        d_full = lm.derivatives()
        d_nofus = linearize_trim(lm.trim, heli.with_params(**COMPONENT_OFF["fuselage"])).derivatives()
        Vs.append(lm.V)
        U0s.append(lm.U0)
        xu_tot.append(d_full["Xu"] / P.m)
        xu_fus.append((d_full["Xu"] - d_nofus["Xu"]) / P.m)
        xu_est.append(drag_damping_estimate(P.rho, lm.U0, P.S_fus_x, P.m))
        vis.append(lm.trim.outputs["v_i_mr"])
    vis = np.array(vis)
    return DragDampingSweep(*map(np.array, (Vs, U0s, xu_tot, xu_fus, xu_est)), vis,
                            -P.rho * P.S_fus_x * vis / (2 * P.m))
