"""Estimates of stability derivatives from simple physics (Sect. 3.4), in any consistent unit system."""

from __future__ import annotations

import numpy as np

__all__ = ["fuselage_drag", "drag_damping_estimate", "mass_for_drag_damping", "share"]


def fuselage_drag(rho, U0, S_ref):
    """Fuselage parasite drag force along body x, ``X_FU = -rho U0^2 S_ref / 2`` (Sect. 3.4, text before eq. 3.20).

    Parameters
    ----------
    rho : float or array_like
        Air density [slug/ft^3] (or [kg/m^3]).
    U0 : float or array_like
        Trim forward speed along body x [ft/s] (or [m/s]).
    S_ref : float or array_like
        Equivalent flat-plate drag area [ft^2] (or [m^2]).

    Returns
    -------
    float or ndarray
        Force [lbf] (or [N]); negative (opposing a positive U0).
    """
    out = -0.5 * np.asarray(rho, float) * np.asarray(U0, float) ** 2 * np.asarray(S_ref, float)
    return float(out) if np.ndim(out) == 0 else out


def drag_damping_estimate(rho, U0, S_ref, m):
    """Fuselage estimate of the normalised drag damping, ``X_u/m = -rho U0 S_ref / m``, eq. (3.20).

    The derivative of :func:`fuselage_drag` with respect to u, divided by the mass. It leaves out the main-rotor
    H-force, so the full ``X_u/m`` of a helicopter is expected to be somewhat more negative.

    Parameters
    ----------
    rho : float or array_like
        Air density [slug/ft^3] (or [kg/m^3]).
    U0 : float or array_like
        Trim forward speed along body x [ft/s] (or [m/s]).
    S_ref : float or array_like
        Equivalent flat-plate drag area [ft^2] (or [m^2]).
    m : float or array_like
        Mass [slug] (or [kg]); it must be in the mass unit of the same system as rho and S_ref.

    Returns
    -------
    float or ndarray
        ``X_u/m`` [1/s] (the same in both unit systems).
    """
    m = np.asarray(m, float)
    if np.any(m <= 0):
        raise ValueError(f"mass must be positive, got {m!r}")
    out = -np.asarray(rho, float) * np.asarray(U0, float) * np.asarray(S_ref, float) / m
    return float(out) if np.ndim(out) == 0 else out


def mass_for_drag_damping(Xu_over_m, rho, U0, S_ref):
    """The mass that would make eq. (3.20) give ``Xu_over_m`` [1/s]: ``m = -rho U0 S_ref / (X_u/m)`` [slug or kg].

    Used to say what a published estimate implies when it does not follow from the stated mass.
    """
    out = -np.asarray(rho, float) * np.asarray(U0, float) * np.asarray(S_ref, float) / np.asarray(Xu_over_m, float)
    return float(out) if np.ndim(out) == 0 else out


def share(part, total):
    """Fraction of ``total`` explained by ``part`` [-] (e.g. the fuselage share of X_u)."""
    out = np.asarray(part, float) / np.asarray(total, float)
    return float(out) if np.ndim(out) == 0 else out
