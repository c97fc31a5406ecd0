"""Rotor aerodynamics of the X-Cell model: smooth saturations, the momentum-theory inflow, the wake state."""

from __future__ import annotations

from typing import Mapping

import math

from analysis.helicopter.xcell.params import Params

__all__ = ["smooth_sat", "inflow", "wake_state"]


# ---------------------------------------------------------------------------------------------- smooth functions
def _softplus(z: float) -> float:
    if z > 35.0:
        return z
    if z < -35.0:
        return math.exp(z)
    return math.log1p(math.exp(z))


def _sigmoid(z: float) -> float:
    if z >= 0.0:
        return 1.0 / (1.0 + math.exp(-z))
    e = math.exp(z)
    return e / (1.0 + e)


def smooth_sat(x: float, lo: float, hi: float, s: float) -> tuple[float, float]:
    """Smooth saturation of ``x`` to ``[lo, hi]`` by two softplus corners of width ``s``; returns value and slope.

    ``x - s softplus((x - hi)/s) + s softplus((lo - x)/s)``: equal to ``x`` to within ``s exp(-d/s)`` at a distance
    ``d`` from the limits, infinitely differentiable (the chapter's remark on smoothing for Newton, Sect. 3.2).

    Parameters
    ----------
    x : float
        The value [any unit].
    lo, hi : float
        The limits [unit of x].
    s : float
        Width of the corners [unit of x], positive.

    Returns
    -------
    y, dy : float, float
        The saturated value [unit of x] and its slope ``dy/dx`` [-].
    """
    y = x - s * _softplus((x - hi) / s) + s * _softplus((lo - x) / s)
    dy = 1.0 - _sigmoid((x - hi) / s) - _sigmoid((lo - x) / s)
    return y, dy


def _sabs(x: float, eps: float) -> float:
    """Smooth |x| = sqrt(x^2 + eps^2)."""
    return math.sqrt(x * x + eps * eps)


def inflow(theta: float, mu2: float, mu_z: float, a_sigma: float, CT_max: float, s_CT: float,
           tol: float = 1e-15, max_iter: int = 60) -> tuple[float, float, int]:
    """Uniform induced inflow and thrust coefficient of a rotor by blade element + Glauert momentum theory.

    Solves ``2 lambda_0 sqrt(mu^2 + (lambda_0 - mu_z)^2) = C_T`` with
    ``C_T = sat(a sigma / 2 (theta (1/3 + mu^2/2) + (mu_z - lambda_0)/2))`` by Newton's method on lambda_0,
    converged to ``tol`` (absolute, far below any perturbation step).

    Parameters
    ----------
    theta : float
        Blade collective pitch [rad] (untwisted blade).
    mu2 : float
        Square of the in-plane advance ratio [-].
    mu_z : float
        Flow up through the tip-path plane over the tip speed [-] (positive when descending).
    a_sigma : float
        Lift curve slope times solidity [1/rad].
    CT_max, s_CT : float
        Thrust-coefficient limit [-] and its smoothing width as a fraction of the limit [-].
    tol : float
        Convergence when the Newton step on lambda_0 is at most this [-].
    max_iter : int
        Most Newton steps.

    Returns
    -------
    lambda_0 : float
        Induced inflow over tip speed [-] (positive down through the disc); NaN if the iteration fails.
    C_T : float
        Thrust coefficient [-]; NaN if the iteration fails.
    iterations : int
        Newton steps made (``max_iter`` when it fails).
    """
    c1 = 0.5 * a_sigma * (theta * (1.0 / 3.0 + 0.5 * mu2) + 0.5 * mu_z)
    c2 = 0.25 * a_sigma
    s = s_CT * CT_max
    # initial guess: hover momentum theory on the unsaturated thrust, corrected for edgewise flow
    ct0 = min(max(c1, -CT_max), CT_max)
    lh = math.copysign(math.sqrt(abs(ct0) / 2.0), ct0)
    lam = ct0 / (2.0 * math.sqrt(mu2 + lh * lh + 1e-30)) if ct0 != 0.0 else 0.0
    lam = lh if abs(lh) < abs(lam) else lam
    for k in range(1, max_iter + 1):
        ct, dct = smooth_sat(c1 - c2 * lam, -CT_max, CT_max, s)
        d = lam - mu_z
        S = math.sqrt(mu2 + d * d)
        g = 2.0 * lam * S - ct
        dg = 2.0 * S + (2.0 * lam * d / S if S > 0.0 else 0.0) + c2 * dct
        if dg <= 0.0:
            dg = 2.0 * S + c2 * dct + 1e-12
        dl = g / dg
        # keep the step bounded (the inflow is O(0.1)); Newton converges quadratically once close
        if dl > 0.05:
            dl = 0.05
        elif dl < -0.05:
            dl = -0.05
        lam -= dl
        if abs(dl) <= tol:
            ct, _ = smooth_sat(c1 - c2 * lam, -CT_max, CT_max, s)
            return lam, ct, k
    return float("nan"), float("nan"), max_iter


def wake_state(outputs: Mapping, params: Params) -> dict:
    """Where a main-rotor operating point lies relative to the vortex-ring region, in which the momentum inflow
    model of :func:`inflow` is not valid.

    Axial momentum theory has a solution for climb and for descent faster than twice the hover induced velocity
    (windmill-brake state), none in between: there the wake is not carried away from the disc (vortex ring and
    turbulent wake states) and the uniform-inflow model is unreliable. An edgewise speed of the order of the
    induced velocity sweeps the wake away. The region flagged here, ``0 < V_d / v_h < 2`` with in-plane speed
    ``V_x / v_h < 1``, is that approximate, conservative boundary (published boundaries vary), with ``v_h`` the
    hover induced velocity at the current thrust.

    Parameters
    ----------
    outputs : mapping
        :meth:`Helicopter.outputs` at the operating point (uses ``T_mr``, ``mu``, ``mu_z``, and the tip speed
        through ``v_i_mr / lambda0_mr``).
    params : Params
        Airframe parameters (air density and disc area for ``v_h``).


    Returns
    -------
    dict
        ``v_h`` [m/s], ``descent_ratio`` V_d / v_h (flow up through the disc, positive in descent) [-],
        ``edgewise_ratio`` V_x / v_h [-], ``state`` (``climb or edgewise``, ``windmill brake``, ``vortex ring``).
    """
    T = max(float(outputs["T_mr"]), 1e-9)
    v_h = math.sqrt(T / (2.0 * params.rho * params.A_mr))
    lam = float(outputs["lambda0_mr"])
    tip = float(outputs["v_i_mr"]) / lam if abs(lam) > 1e-12 else params.Omega_nom * params.R_mr
    vd = float(outputs["mu_z"]) * tip / v_h
    vx = float(outputs["mu"]) * tip / v_h
    if 0.0 < vd < 2.0 and vx < 1.0:
        state = "vortex ring"
    elif vd >= 2.0:
        state = "windmill brake"
    else:
        state = "climb or edgewise"
    return {"v_h": v_h, "descent_ratio": vd, "edgewise_ratio": vx, "state": state}
