"""Flight-path kinematics of a trim: the vertical speed in earth axes of the body velocities, and its sensitivity."""

from __future__ import annotations

import numpy as np

__all__ = ["climb_rate", "climb_rate_tolerance"]


def climb_rate(U0: float, V0: float, W0: float, theta: float, phi: float) -> float:
    """Vertical speed in earth axes (positive up) of body velocities at an attitude.

    ``h' = U0 sin(theta) - V0 sin(phi) cos(theta) - W0 cos(phi) cos(theta)``.

    Parameters
    ----------
    U0, V0, W0 : float
        Body-axis velocities [ft/s] (any speed unit).
    theta, phi : float
        Pitch and roll attitudes [rad].

    Returns
    -------
    float
        The climb rate [unit of the velocities].
    """
    return U0 * np.sin(theta) - V0 * np.sin(phi) * np.cos(theta) - W0 * np.cos(phi) * np.cos(theta)


def climb_rate_tolerance(U0: float, V0: float, W0: float, theta: float, phi: float, d_theta: float,
                         d_phi: float, h: float = 1e-7) -> float:
    """How much the climb rate can change within the rounding of the attitudes.

    ``|dh'/dtheta| d_theta + |dh'/dphi| d_phi``, the derivatives by central differences of step ``h``.

    Parameters
    ----------
    U0, V0, W0 : float
        Body-axis velocities [ft/s] (any speed unit).
    theta, phi : float
        Pitch and roll attitudes [rad].
    d_theta, d_phi : float
        Rounding of the printed attitudes [rad].
    h : float
        Difference step [rad].

    Returns
    -------
    float
        The tolerance [unit of the velocities].
    """
    dth = (climb_rate(U0, V0, W0, theta + h, phi) - climb_rate(U0, V0, W0, theta - h, phi)) / (2 * h)
    dph = (climb_rate(U0, V0, W0, theta, phi + h) - climb_rate(U0, V0, W0, theta, phi - h)) / (2 * h)
    return abs(dth) * d_theta + abs(dph) * d_phi
