"""An autorotation trim's state: speeds along and across the path, descent, rotor speed, net torque, wake state."""

from __future__ import annotations

import math
from dataclasses import dataclass

from analysis.helicopter.trim.solve import TrimResult
from analysis.helicopter.xcell.model import STATES
from analysis.helicopter.xcell.rotor import wake_state

__all__ = ["Autorotation", "autorotation_state"]

_OMEGA = STATES.index("Omega")


@dataclass(frozen=True)
class Autorotation:
    """One autorotation trim, engine off, with what decides whether it is valid.

    Attributes
    ----------
    trim : TrimResult
        The trim.
    V : float
        Airspeed along the flight path [m/s].
    V_horizontal : float
        ``V cos(gamma_v)`` [m/s].
    gamma_v : float
        Flight-path angle [rad] (negative: descent).
    climb_rate : float
        ``V sin(gamma_v)`` [m/s]; ``descent_rate`` is its negative.
    theta_c : float
        Collective [rad].
    Omega : float
        Rotor speed [rad/s].
    thrust : float
        Main rotor thrust [N].
    net_torque : float
        ``Q_mr + n_tr Q_tr`` [N m], zero in a steady autorotation (no engine torque).
    wake : dict
        :func:`analysis.helicopter.xcell.wake_state` at the trim (``descent_ratio`` V_d / v_h [-], ``state``).
    """

    trim: TrimResult
    V: float
    V_horizontal: float
    gamma_v: float
    climb_rate: float
    theta_c: float
    Omega: float
    thrust: float
    net_torque: float
    wake: dict

    @property
    def descent_rate(self) -> float:
        """``-V sin(gamma_v)`` [m/s]."""
        return -self.climb_rate


def autorotation_state(result: TrimResult, params) -> Autorotation:
    """The autorotation state of a trim (Table 3.1 row 3, or the free-rotor variant).

    Parameters
    ----------
    result : TrimResult
        An engine-off trim.
    params : analysis.helicopter.xcell.Params
        The parameters it was trimmed with (``n_tr``, and the wake state's ``rho``, ``A_mr``).

    Returns
    -------
    Autorotation
        Speeds [m/s], angles [rad], rotor speed [rad/s], thrust [N], net torque [N m] and the wake state.
    """
    o = result.outputs
    return Autorotation(result, result.V, result.V * math.cos(result.gamma_v), result.gamma_v, result.climb_rate,
                        result.value("theta_c"), float(result.X[_OMEGA]), o["T_mr"],
                        o["Q_mr"] + params.n_tr * o["Q_tr"], wake_state(o, params))
