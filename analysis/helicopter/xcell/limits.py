"""The X-Cell's thrust limits at a trim: the tail rotor's thrust at its limit, the slopes of the smooth C_T limits."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Mapping

from analysis.helicopter.xcell.params import Params

__all__ = ["tail_thrust_limit", "saturation_slope", "ThrustLimits", "thrust_limits"]


def tail_thrust_limit(P: Params) -> float:
    """The tail rotor's thrust at its thrust-coefficient limit at nominal rotor speed [N].

    ``T_tr,max = C_T,max,tr rho A_tr (n_tr Omega_nom R_tr)^2``.

    Parameters
    ----------
    P : analysis.helicopter.xcell.Params
        The parameters (``C_T_max_tr`` [-], ``rho`` [kg/m³], ``R_tr`` [m], gear ratio ``n_tr`` [-],
        ``Omega_nom`` [rad/s]).

    Returns
    -------
    float
        The thrust [N].
    """
    return P.C_T_max_tr * P.rho * P.A_tr * (P.n_tr * P.Omega_nom * P.R_tr) ** 2


def saturation_slope(y: float, hi: float, s: float) -> float:
    """Slope d(saturated)/d(unsaturated) of the upper softplus corner of
    :func:`~analysis.helicopter.xcell.rotor.smooth_sat` at the saturated value ``y``.

    Inverting ``y = x - s ln(1 + exp((x - hi)/s))`` gives ``dy/dx = 1 - exp(-(hi - y)/s)``; the lower corner is
    left out (negligible for ``y`` near ``hi``).

    Parameters
    ----------
    y : float
        The saturated value [any unit], below ``hi``.
    hi : float
        The upper limit [unit of y].
    s : float
        The corner's width [unit of y], positive.

    Returns
    -------
    float
        The slope [-]: near 1 far below the limit, 0 at it.
    """
    return 1.0 - math.exp(-(hi - y) / s)


@dataclass(frozen=True)
class ThrustLimits:
    """How close a trim's rotors are to their thrust limits.

    Attributes
    ----------
    T_tr : float
        The tail rotor's thrust [N].
    T_tr_max : float
        Its thrust at the limit, :func:`tail_thrust_limit` [N].
    slope_mr, slope_tr : float
        Slopes of the main and tail rotor's smooth C_T limits, :func:`saturation_slope` [-].
    """

    T_tr: float
    T_tr_max: float
    slope_mr: float
    slope_tr: float

    @property
    def tail_ratio(self) -> float:
        """``T_tr / T_tr_max`` [-]: 1 at the tail rotor's limit."""
        return self.T_tr / self.T_tr_max

    def to_record(self) -> dict:
        """The fields by name, and :attr:`ThrustLimits.tail_ratio`."""
        return {**asdict(self), "tail_ratio": self.tail_ratio}


def thrust_limits(outputs: Mapping[str, float], P: Params) -> ThrustLimits:
    """The thrust limits at a trim, from its outputs.

    Parameters
    ----------
    outputs : mapping
        A trim's outputs: ``T_tr`` [N], ``C_T_mr`` and ``C_T_tr`` [-].
    P : analysis.helicopter.xcell.Params
        The parameters it was trimmed with (``C_T_max_mr``, ``C_T_max_tr``, the smoothing width ``s_CT`` as a
        fraction of each limit [-]).

    Returns
    -------
    ThrustLimits
    """
    return ThrustLimits(T_tr=outputs["T_tr"], T_tr_max=tail_thrust_limit(P),
                        slope_mr=saturation_slope(outputs["C_T_mr"], P.C_T_max_mr, P.s_CT * P.C_T_max_mr),
                        slope_tr=saturation_slope(outputs["C_T_tr"], P.C_T_max_tr, P.s_CT * P.C_T_max_tr))
