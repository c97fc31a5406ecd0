"""Nonlinear 6-DOF model of a small flybar helicopter (default airframe: X-Cell 60), x' = f(X, U), eq. (3.1).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook: the nonlinear system of
   eq. (3.1) and the trim conditions of Table 3.1 (Sect. 3.2), the state order of eq. (3.8) (Sect. 3.3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Mapping

import numpy as np

from analysis.io import DataError, load_toml
from analysis.base.states import RIGID_BODY_STATES

__all__ = [
    "STATES", "INPUTS", "RIGID_BODY_STATES", "ROTOR_STATES", "PARAMETER_UNITS", "Params", "Helicopter",
    "load_params", "parameter_rows", "smooth_sat", "inflow", "wake_state",
]

#: Full state vector: the 8 rigid-body states in eq. (3.8) order, heading, then the rotor states.
#: a1 [rad] tip-path-plane tilt aft, b1 [rad] tilt to starboard, Omega [rad/s] rotor speed,
#: omega_i [rad] integral of the governor's speed error.
STATES = RIGID_BODY_STATES + ("psi", "a1", "b1", "Omega", "omega_i")
#: Inputs in eq. (3.8) order [rad]: collective, longitudinal cyclic, lateral cyclic, tail rotor collective.
INPUTS = ("theta_c", "theta_1s", "theta_1c", "theta_cr")
#: The rotor and drive-train states.
ROTOR_STATES = ("a1", "b1", "Omega", "omega_i")

_I = {n: i for i, n in enumerate(STATES)}

#: Parameter name -> unit the data file must give.
PARAMETER_UNITS = {
    "m": "kg", "Ixx": "kg m^2", "Iyy": "kg m^2", "Izz": "kg m^2", "Ixz": "kg m^2",
    "rotation": "-", "Omega_nom": "rad/s", "R_mr": "m", "c_mr": "m", "n_b_mr": "-", "a_mr": "1/rad",
    "C_D0_mr": "-", "C_T_max_mr": "-", "I_beta_mr": "kg m^2", "I_rot": "kg m^2", "K_beta": "N m/rad",
    "gamma_fb": "-", "A_dlon": "rad/rad", "B_dlat": "rad/rad", "K_mu": "-", "h_mr": "m",
    "R_tr": "m", "c_tr": "m", "n_b_tr": "-", "a_tr": "1/rad", "C_D0_tr": "-", "C_T_max_tr": "-", "n_tr": "-",
    "delta_r_trim": "rad", "l_tr": "m", "h_tr": "m", "S_vf": "m^2", "C_L_alpha_vf": "1/rad", "eps_vf_tr": "-",
    "S_ht": "m^2", "C_L_alpha_ht": "1/rad", "l_ht": "m", "S_fus_x": "m^2", "S_fus_y": "m^2", "S_fus_z": "m^2",
    "P_eng_idle": "W", "P_eng_max": "W", "n_es": "-", "K_p": "s/rad", "K_i": "1/rad",
    "rho": "kg/m^3", "g": "m/s^2", "V_ne": "m/s",
    "s_CT": "-", "s_throttle": "-", "eps_V": "m/s", "s_wake": "m/s",
    # configuration parameters for derivative build-ups (Sect. 3.4); defaults leave the model unchanged
    "x_cg": "m", "dh_vf": "m", "k_fus": "-", "k_ht": "-", "k_vf": "-", "k_tr": "-", "k_blow_total": "-",
    "k_coning": "-",
}
# Parameters that may be zero or negative (everything else must be > 0).
_SIGNED = {"Ixz", "rotation", "P_eng_idle", "K_p", "K_i", "h_tr", "delta_r_trim", "K_mu",
           "x_cg", "dh_vf", "k_fus", "k_ht", "k_vf", "k_tr", "k_blow_total", "k_coning"}


@dataclass(frozen=True)
class Params:
    """Airframe parameters in SI units (see ``analysis/data/xcell60.toml`` for meaning and source of each).

    ``meta`` holds, per parameter, the unit, description, source citation and whether it is assumed.

    Parameters
    ----------
    m : float
        Helicopter mass [kg].
    Ixx : float
        Rolling moment of inertia [kg m^2].
    Iyy : float
        Pitching moment of inertia [kg m^2].
    Izz : float
        Yawing moment of inertia (taken as the airframe without the rotor; the paper does not say) [kg m^2].
    Ixz : float
        Product of inertia [kg m^2].
    rotation : float
        Main rotor rotation direction: +1 counter-clockwise, -1 clockwise seen from above [-].
    Omega_nom : float
        Nominal main rotor speed (governor set point) [rad/s].
    R_mr : float
        Main rotor radius [m].
    c_mr : float
        Main rotor chord [m].
    n_b_mr : float
        Number of main rotor blades [-].
    a_mr : float
        Main rotor blade lift curve slope [1/rad].
    C_D0_mr : float
        Main rotor blade zero-lift drag coefficient [-].
    C_T_max_mr : float
        Main rotor maximum thrust coefficient [-].
    I_beta_mr : float
        Main rotor blade flapping inertia [kg m^2].
    I_rot : float
        Polar moment of inertia of the rotating drive train (rotor, flybar, gears) about the shaft [kg m^2].
    K_beta : float
        Hub torsional stiffness (hub moment per tip-path-plane tilt) [N m/rad].
    gamma_fb : float
        Stabilizer-bar Lock number (tau_e = 16/(gamma_fb Omega)) [-].
    A_dlon : float
        Longitudinal cyclic to tip-path-plane tilt gain [rad/rad].
    B_dlat : float
        Lateral cyclic to tip-path-plane tilt gain [rad/rad].
    K_mu : float
        Scaling of the flap response to speed (blow-back) [-].
    h_mr : float
        Main rotor hub height above c.g [m].
    R_tr : float
        Tail rotor radius [m].
    c_tr : float
        Tail rotor chord [m].
    n_b_tr : float
        Number of tail rotor blades [-].
    a_tr : float
        Tail rotor blade lift curve slope [1/rad].
    C_D0_tr : float
        Tail rotor blade zero-lift drag coefficient [-].
    C_T_max_tr : float
        Tail rotor maximum thrust coefficient [-].
    n_tr : float
        Gear ratio of tail rotor to main rotor [-].
    delta_r_trim : float
        Tail rotor pitch trim offset (used only as the initial guess of theta_cr) [rad].
    l_tr : float
        Tail rotor hub location behind c.g [m].
    h_tr : float
        Tail rotor height above c.g. (also the vertical fin's) [m].
    S_vf : float
        Effective vertical fin area [m^2].
    C_L_alpha_vf : float
        Vertical fin lift curve slope [1/rad].
    eps_vf_tr : float
        Fraction of vertical fin area exposed to tail rotor induced velocity [-].
    S_ht : float
        Effective horizontal tail area [m^2].
    C_L_alpha_ht : float
        Horizontal tail lift curve slope [1/rad].
    l_ht : float
        Horizontal tail location behind c.g. (at c.g. height) [m].
    S_fus_x : float
        Frontal fuselage drag area [m^2].
    S_fus_y : float
        Side fuselage drag area [m^2].
    S_fus_z : float
        Vertical fuselage drag area [m^2].
    P_eng_idle : float
        Engine idle power [W].
    P_eng_max : float
        Engine maximum power [W].
    n_es : float
        Gear ratio of engine shaft to main rotor (engine speed only; the drive train is lumped in I_rot) [-].
    K_p : float
        Proportional gain, rpm governor (throttle per rotor speed error) [s/rad].
    K_i : float
        Integral gain, rpm governor (throttle per integrated speed error) [1/rad].
    rho : float
        Air density [kg/m^3].
    g : float
        Acceleration of gravity [m/s^2].
    V_ne : float
        Never-exceed speed used as the end of the hover-to-Vne continuation [m/s].
    s_CT : float
        Width of the smooth thrust-coefficient saturation, as a fraction of C_T_max [-].
    s_throttle : float
        Width of the smooth throttle saturation to [0, 1] [-].
    eps_V : float
        Speed regularising |v| and sqrt(v^2) in drag terms [m/s].
    s_wake : float
        Width of the smooth switch of the main rotor wake on the horizontal tail [m/s].
    x_cg : float
        C.g. position ahead of the main rotor shaft (positive: c.g. forward of the shaft); tail arms l_tr, l_ht stay
        measured from the c.g [m].
    dh_vf : float
        Height of the vertical fin's centre of pressure above the tail rotor hub (fin height above c.g. is h_tr + dh_vf)
        [m].
    k_fus : float
        Factor on the fuselage drag forces (1: as modelled, 0: fuselage removed) [-].
    k_ht : float
        Factor on the horizontal tail force (1: as modelled, 0: no horizontal stabilizer) [-].
    k_vf : float
        Factor on the vertical fin side force (1: as modelled, 0: no fin) [-].
    k_tr : float
        Factor on the tail rotor thrust, torque and induced velocity (1: as modelled, 0: tail rotor removed) [-].
    k_blow_total : float
        Fraction of the axial flow mu_z counted in the inflow of the blow-back term, 2 K_mu (4/3 theta_c - (lambda_0 - k
        mu_z)) (0: induced inflow only, as the published model; 1: total inflow, as classical flapping theory) [-].
    k_coning : float
        Fraction of the classical coning-induced lateral flapping d (4/3) mu_x a0 / (1 + mu^2/2) added to the lateral
        tip-path-plane tilt b1, with the coning a0 = (gamma/8)(theta_c (1 + mu^2) - (4/3) lambda) / (1 + K_beta/(I_beta
        Omega^2)) of the main blades (0: the published model, which has no such term) [-].
    name : str
        The airframe's name (the data file's title).
    meta : mapping
        Per parameter: unit, description, source key, citation, whether assumed and why, value.
    """

    m: float; Ixx: float; Iyy: float; Izz: float; Ixz: float
    rotation: float; Omega_nom: float; R_mr: float; c_mr: float; n_b_mr: float; a_mr: float
    C_D0_mr: float; C_T_max_mr: float; I_beta_mr: float; I_rot: float; K_beta: float
    gamma_fb: float; A_dlon: float; B_dlat: float; K_mu: float; h_mr: float
    R_tr: float; c_tr: float; n_b_tr: float; a_tr: float; C_D0_tr: float; C_T_max_tr: float; n_tr: float
    delta_r_trim: float; l_tr: float; h_tr: float; S_vf: float; C_L_alpha_vf: float; eps_vf_tr: float
    S_ht: float; C_L_alpha_ht: float; l_ht: float; S_fus_x: float; S_fus_y: float; S_fus_z: float
    P_eng_idle: float; P_eng_max: float; n_es: float; K_p: float; K_i: float
    rho: float; g: float; V_ne: float
    s_CT: float; s_throttle: float; eps_V: float; s_wake: float
    x_cg: float = 0.0; dh_vf: float = 0.0; k_fus: float = 1.0; k_ht: float = 1.0; k_vf: float = 1.0
    k_tr: float = 1.0; k_blow_total: float = 0.0; k_coning: float = 0.0
    name: str = "xcell60"
    meta: Mapping = field(default_factory=dict, repr=False, compare=False)

    # ---- derived quantities
    @property
    def sigma_mr(self) -> float:
        """Main rotor solidity n_b c / (pi R) [-]."""
        return self.n_b_mr * self.c_mr / (math.pi * self.R_mr)

    @property
    def sigma_tr(self) -> float:
        """Tail rotor solidity [-]."""
        return self.n_b_tr * self.c_tr / (math.pi * self.R_tr)

    @property
    def A_mr(self) -> float:
        """Main rotor disc area [m^2]."""
        return math.pi * self.R_mr ** 2

    @property
    def A_tr(self) -> float:
        """Tail rotor disc area [m^2]."""
        return math.pi * self.R_tr ** 2

    @property
    def weight(self) -> float:
        """m g [N]."""
        return self.m * self.g

    @property
    def tau_e(self) -> float:
        """Rotor/flybar time constant 16/(gamma_fb Omega_nom) [s]."""
        return 16.0 / (self.gamma_fb * self.Omega_nom)

    @property
    def lock_number_mr(self) -> float:
        """Main rotor blade Lock number rho a c R^4 / I_beta [-] (for reference; the flybar's governs tau_e)."""
        return self.rho * self.a_mr * self.c_mr * self.R_mr ** 4 / self.I_beta_mr


def _check_value(file: str, name: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise DataError(f"{file}: field 'parameters.{name}.value' must be a number, got {type(v).__name__} {v!r}")
    v = float(v)
    if not math.isfinite(v):
        raise DataError(f"{file}: field 'parameters.{name}.value' must be finite, got {v!r}")
    if name not in _SIGNED and v <= 0.0:
        raise DataError(f"{file}: field 'parameters.{name}.value' must be > 0, got {v!r}")
    if name == "rotation" and v not in (1.0, -1.0):
        raise DataError(f"{file}: field 'parameters.rotation.value' must be +1 (counter-clockwise seen from above) "
                        f"or -1 (clockwise), got {v!r}")
    return v


def load_params(name: str = "xcell60", **overrides: float) -> Params:
    """Read an airframe's parameters from ``analysis/data/<name>.toml`` (schema ``analysis.helicopter.xcell/1``).

    Each ``[parameters.<key>]`` table needs ``value`` (finite number), ``unit`` (must equal
    :data:`PARAMETER_UNITS`), ``description`` and ``source`` (a key of ``[sources]``); an ``assumed = true`` value
    also needs a ``reason``.

    Parameters
    ----------
    name : str
        Data-file name or path.
    **overrides : float
        Values replacing those of the file (SI units), e.g. ``rotation=+1.0``.

    Returns
    -------
    Params
        The parameters [SI units], ``name`` the file's title, ``meta`` each parameter's unit, description, source,
        citation and assumption.

    Raises
    ------
    DataError
        Naming the file and field: missing or unknown parameter, wrong unit, non-finite or non-positive value,
        missing source or reason (an override too: named ``override``).
    KeyError
        For an override that names no parameter.
    """
    data = load_toml(name)
    file = data["__file__"]
    sources = data.get("sources", {})
    table = data.get("parameters")
    if not isinstance(table, dict):
        raise DataError(f"{file}: table 'parameters' is missing")
    unknown = sorted(set(table) - set(PARAMETER_UNITS))
    if unknown:
        raise DataError(f"{file}: unknown parameter(s) {unknown}; expected names are {sorted(PARAMETER_UNITS)}")
    values, meta = {}, {}
    for key, unit in PARAMETER_UNITS.items():
        if key not in table:
            raise DataError(f"{file}: field 'parameters.{key}' is missing (expected a value in {unit})")
        entry = table[key]
        if not isinstance(entry, dict) or "value" not in entry:
            raise DataError(f"{file}: field 'parameters.{key}' must be a table with value, unit, description, source")
        values[key] = _check_value(file, key, entry["value"])
        if entry.get("unit") != unit:
            raise DataError(f"{file}: field 'parameters.{key}.unit' must be {unit!r}, got {entry.get('unit')!r}")
        src = entry.get("source")
        if src not in sources or "citation" not in sources[src]:
            raise DataError(f"{file}: field 'parameters.{key}.source' must name a table of [sources] with a "
                            f"citation, got {src!r}")
        assumed = bool(entry.get("assumed", False))
        if assumed and not entry.get("reason"):
            raise DataError(f"{file}: field 'parameters.{key}.reason' is missing (required when assumed = true)")
        meta[key] = {"unit": unit, "description": entry.get("description", ""), "source": src,
                     "citation": sources[src]["citation"], "assumed": assumed, "reason": entry.get("reason", ""),
                     "value": values[key]}
    for key, v in overrides.items():
        if key not in PARAMETER_UNITS:
            raise KeyError(f"unknown parameter {key!r}")
        values[key] = _check_value("override", key, v)
    return Params(**values, name=str(data.get("title", name)), meta=meta)


def parameter_rows(params: Params) -> list[list]:
    """Rows ``[symbol, value, unit, description, source or 'assumed: reason']`` for the report's parameter table.

    Parameters
    ----------
    params : Params
        Parameters read by :func:`load_params` (their ``meta`` lists the rows).

    Returns
    -------
    list of list
        One row per parameter in the file's order; the value a float [its unit], the rest str.
    """
    rows = []
    for key, m in params.meta.items():
        src = f"assumed: {m['reason']}" if m["assumed"] else m["source"]
        rows.append([key, getattr(params, key), m["unit"], m["description"], src])
    return rows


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


# ---------------------------------------------------------------------------------------------- the model
class Helicopter:
    """Nonlinear single-main-rotor helicopter model ``X' = f(X, U)`` (eq. 3.1), body axes, SI units.

    States :data:`STATES`, inputs :data:`INPUTS`. Components: main rotor (blade element + Glauert inflow relative
    to the tip-path plane, thrust saturation, profile torque and H-force), first-order tip-path-plane flapping with
    the flybar time constant ``tau_e = 16/(gamma_fb Omega)`` and hub moment ``(K_beta + T h_mr)`` per tilt, tail
    rotor (same theory), fuselage drag, vertical fin and horizontal tail, rotor-speed degree of freedom with an
    engine and PI governor (or no engine power, for autorotation), gravity and rigid-body dynamics.

    Sign conventions (independent of the rotation direction ``rotation`` = +1 counter-clockwise seen from above,
    -1 clockwise): ``theta_1s > 0`` tilts the tip-path plane aft (a1 > 0, nose-up moment); ``theta_1c > 0`` tilts
    it to starboard (b1 > 0, right roll); ``theta_cr > 0`` gives tail rotor thrust that opposes the main rotor
    torque. The gyroscopic cross-coupling of flapping with body rates, the rotor torque reaction and the tail rotor
    side force change sign with ``rotation``.

    Rotor and drive-train angular momentum in the rigid-body equations (the same in every governor variant). The
    rotating parts (polar inertia ``I_rot`` about the shaft, the body z axis) turn at ``Omega`` relative to the
    body, so their angular momentum is ``I_rot (r - d Omega)`` along z (``d = rotation``); body rates turn it,
    which takes the moment ``I_rot (r - d Omega) (q, -p, 0)``. The spin part ``-d I_rot Omega`` is the gyroscopic
    moment the flapping equations carry (their ``d p/Omega`` and ``-d q/Omega`` terms, written with the rotor speed
    relative to the hub, reach the fuselage through the hub moment and the thrust tilt), so Euler's equations do
    not repeat it. The part ``I_rot r`` turns with the body and is in no flapping term, so Euler's gyroscopic terms
    use ``Izz + I_rot``: ``(Iyy - Izz - I_rot) q r`` and ``(Izz + I_rot - Ixx) p r``. In the yaw balance the drive
    train acts through its reaction torque ``d Q_shaft`` when ``Omega`` is a state (PI governor, engine off), and
    as ``I_rot`` added to ``Izz`` with the ideal governor (rotor speed held relative to the body); eliminating
    ``Omega`` from the former gives the latter exactly, in straight flight and in a turn. Not modelled: the
    gyroscopic moment of non-rotor drive-train parts spinning at engine speed (not published).

    Coning-induced lateral flapping. In forward flight the coned blades meet an upflow over the nose and a
    downflow over the tail, which tilts the tip-path plane sideways by ``(4/3) mu a0 / (1 + mu^2/2)`` (to starboard
    for ``rotation = +1``). The published model (Gavrilets et al. 2001) has no such term and identifies no gain for
    it: its flapping is the flybar-dominated first-order response, whose only speed terms are the blow-back scaled
    by ``K_mu``. The published blade data do give the coning, ``a0 = (gamma/8)(theta_c (1 + mu^2) - 4/3 lambda)
    / (1 + K_beta/(I_beta Omega^2))`` with the blade Lock number ``gamma = rho a c R^4 / I_beta`` = 3.7, but not how
    much the flybar attenuates the lateral response; so the term is available as the parameter ``k_coning``
    (fraction of the classical value, 0 in ``xcell60.toml``: the published model). Its size at the level trims:
    ``a0`` about 0.023-0.027 rad; unattenuated (``k_coning = 1``) b1 = 0.0024 rad at 10 m/s and 0.0053 rad at
    20 m/s (about half the trim b1 there, worth 0.0006 and 0.0013 rad of lateral cyclic at ``B_dlat`` = 4.2);
    attenuated like the blow-back (``k_coning = K_mu`` = 0.2), a fifth of that.

    Parameters
    ----------
    params : Params, optional
        Airframe parameters (default: :func:`load_params` of ``xcell60``).
    governor : {"pi", "ideal"}
        ``pi``: engine power ``P_eng_max`` times the smoothly saturated throttle of the PI governor (``K_p``,
        ``K_i``); ``ideal``: the engine supplies whatever torque holds ``Omega`` (no power limit), a diagnostic.
    """

    states = STATES
    inputs = INPUTS
    state_units = ("m/s", "m/s", "rad/s", "rad", "m/s", "rad/s", "rad/s", "rad", "rad", "rad", "rad", "rad/s", "rad")
    input_units = ("rad", "rad", "rad", "rad")

    def __init__(self, params: Params | None = None, governor: str = "pi"):
        if governor not in ("pi", "ideal"):
            raise ValueError(f"governor must be 'pi' or 'ideal', got {governor!r}")
        self.params = params if params is not None else load_params()
        self.governor = governor

    def with_params(self, **changes: float) -> "Helicopter":
        """A copy of the model with some parameters replaced (SI units), e.g. ``rotation=+1.0``.

        Parameters
        ----------
        **changes : float
            Parameter name and its new value [the unit of :data:`PARAMETER_UNITS`].

        Returns
        -------
        Helicopter
            A new model with the same governor.

        Raises
        ------
        DataError
            For a non-finite value, a non-positive value of a positive parameter or a rotation other than +1/-1.
        TypeError
            For a name that is not a parameter (from :func:`dataclasses.replace`).
        """
        for key, v in changes.items():
            _check_value("with_params", key, v)
        return Helicopter(replace(self.params, **changes), self.governor)

    def with_governor(self, governor: str) -> "Helicopter":
        """A copy with another governor model (``pi`` or ``ideal``).

        Parameters
        ----------
        governor : {"pi", "ideal"}
            The governor model (see :class:`Helicopter`).

        Returns
        -------
        Helicopter
            A new model with the same parameters.
        """
        return Helicopter(self.params, governor)

    # ---- states
    def default_state(self) -> np.ndarray:
        """Hover-like state: all zero except rotor speed at ``Omega_nom`` and the governor integral at 50 % throttle.

        Returns
        -------
        ndarray, shape (13,)
            The state :data:`STATES` [m/s, rad/s, rad, rad/s, rad]; ``omega_i = 0.5 / K_i`` [rad] (0 when K_i is 0).
        """
        X = np.zeros(len(STATES))
        X[_I["Omega"]] = self.params.Omega_nom
        X[_I["omega_i"]] = 0.5 / self.params.K_i if self.params.K_i > 0 else 0.0
        return X

    def closure(self, engine_on: bool = True) -> list[tuple[str, str, float, float]]:
        """Rotor states that must also be steady in a trim: ``(state, target, step, guess)`` per pair.

        Flapping a1, b1 with their derivatives; with the engine on, the governor integral omega_i with the
        rotor-speed derivative (the governor holds Omega at Omega_nom and omega_i is the throttle it needs).
        With the engine off the rotor-speed balance is a trim target of the problem itself (autorotation row
        of Table 3.1).

        Parameters
        ----------
        engine_on : bool
            Whether the engine drives the rotor (False: autorotation, no governor pair).

        Returns
        -------
        list of (str, str, float, float)
            Per pair: the state, the output that must vanish, the perturbation step [rad] and the initial guess
            [rad] (``omega_i``: ``0.5 / K_i``, 50 % throttle). The governor pair only with the PI governor.
        """
        out = [("a1", "a1_dot", 1e-7, 0.0), ("b1", "b1_dot", 1e-7, 0.0)]
        if engine_on and self.governor == "pi":
            out.append(("omega_i", "Omega_dot", 1e-6, 0.5 / self.params.K_i))
        return out

    # ---- the state derivative
    def f(self, X, U, engine_on: bool = True) -> np.ndarray:
        """State derivative ``X'`` (eq. 3.1), same order and units per second as :data:`STATES`.

        Parameters
        ----------
        X : array_like, shape (13,)
            State :data:`STATES` [m/s, rad/s, rad, rad/s, rad].
        U : array_like, shape (4,)
            Inputs ``[theta_c, theta_1s, theta_1c, theta_cr]`` [rad].
        engine_on : bool
            False: no engine torque (autorotation).

        Returns
        -------
        ndarray, shape (13,)
            ``X'`` [m/s^2, rad/s^2, rad/s, rad/s^2, rad/s] in the order of :data:`STATES`.
        """
        ideal = engine_on and self.governor == "ideal"
        return np.array(self._evaluate(list(map(float, X)), list(map(float, U)), engine_on, ideal, None))

    def outputs(self, X, U, engine_on: bool = True) -> dict:
        """Intermediate quantities at (X, U): thrusts [N], inflows [-, m/s], torques [N m], powers [W], forces [N]
        and moments [N m] per component, throttle [-], tip-path-plane tilts [rad], advance ratio [-].

        Parameters
        ----------
        X : array_like, shape (13,)
            State :data:`STATES` [m/s, rad/s, rad, rad/s, rad].
        U : array_like, shape (4,)
            Inputs :data:`INPUTS` [rad].
        engine_on : bool
            False: no engine torque (autorotation).

        Returns
        -------
        dict
            The quantities by name (floats in the units above), and ``"xdot"``, the state derivative of :meth:`f`.
        """
        out = {}
        ideal = engine_on and self.governor == "ideal"
        xd = self._evaluate(list(map(float, X)), list(map(float, U)), engine_on, ideal, out)
        out["xdot"] = np.array(xd)
        return out

    def rigid_body_f(self, x8, U, psi: float = 0.0) -> np.ndarray:
        """Rigid-body derivatives ``[u', w', q', theta', v', p', r', phi']`` with the rotor states eliminated
        quasi-statically (for the 8-state linear model of eq. 3.8).

        Flapping is set to its steady value (a1' = b1' = 0, solved by fixed-point iteration to 1e-14 rad), the
        rotor speed is held at ``Omega_nom`` by an ideal governor (the engine supplies the torque the rotors need,
        so the rotor inertia adds to the yaw inertia). A trim of the model with any governor (PI, ideal, or engine
        off with the rotor speed at its nominal value) is an equilibrium of this function, also in a turn.

        Parameters
        ----------
        x8 : array_like, shape (8,)
            ``[u, w, q, theta, v, p, r, phi]`` [m/s, m/s, rad/s, rad, m/s, rad/s, rad/s, rad].
        U : array_like, shape (4,)
            Inputs [rad].
        psi : float
            Heading [rad] (does not affect the derivatives).

        Returns
        -------
        ndarray, shape (8,)
            ``[u', w', q', theta', v', p', r', phi']`` [m/s^2, m/s^2, rad/s^2, rad/s, m/s^2, rad/s^2, rad/s^2, rad/s].
        """

        X = list(map(float, x8)) + [float(psi), 0.0, 0.0, self.params.Omega_nom, 0.0]
        Ul = list(map(float, U))
        a1 = b1 = 0.0
        for _ in range(50):
            X[9], X[10] = a1, b1
            out = {}
            self._evaluate(X, Ul, True, True, out)
            a1n, b1n = out["a1_ss"], out["b1_ss"]
            if abs(a1n - a1) < 1e-14 and abs(b1n - b1) < 1e-14:
                a1, b1 = a1n, b1n
                break
            a1, b1 = a1n, b1n
        X[9], X[10] = a1, b1
        xd = self._evaluate(X, Ul, True, True, None)
        return np.array(xd[:8])

    def _evaluate(self, X: list, U: list, engine_on: bool, ideal_governor: bool, out: dict | None) -> list:
        P = self.params
        u, w, q, theta, v, p, r, phi, psi, a1, b1, Om, om_i = X
        th_c, th_1s, th_1c, th_cr = U
        d = P.rotation
        rho = P.rho
        epsV = P.eps_V

        # ---------------- main rotor: velocities at the hub (0, 0, -h_mr), tip-path-plane normal n
        u_h = u - q * P.h_mr
        v_h = v + p * P.h_mr
        w_h = w
        if P.x_cg != 0.0:                                    # c.g. x_cg ahead of the shaft: hub at (-x_cg, 0, -h)
            v_h = v_h - r * P.x_cg
            w_h = w_h + q * P.x_cg
        nn = math.sqrt(1.0 + a1 * a1 + b1 * b1)
        n_x, n_y, n_z = -a1 / nn, b1 / nn, -1.0 / nn        # unit thrust direction (up, tilted)
        OmR = Om * P.R_mr
        Vn = u_h * n_x + v_h * n_y + w_h * n_z               # hub velocity along thrust direction
        ip_x, ip_y, ip_z = u_h - Vn * n_x, v_h - Vn * n_y, w_h - Vn * n_z   # in-plane hub velocity
        mu2 = (ip_x * ip_x + ip_y * ip_y + ip_z * ip_z) / (OmR * OmR)
        mu_z = -Vn / OmR                                     # upflow through the TPP
        a_sig = P.a_mr * P.sigma_mr
        lam0, CT, n_in = inflow(th_c, mu2, mu_z, a_sig, P.C_T_max_mr, P.s_CT)
        qA = rho * P.A_mr * OmR * OmR
        T = CT * qA
        v_i = lam0 * OmR
        CQ = CT * (lam0 - mu_z) + P.sigma_mr * P.C_D0_mr / 8.0 * (1.0 + mu2)
        Q_mr = CQ * qA * P.R_mr
        kH = -P.sigma_mr * P.C_D0_mr / 4.0 * rho * P.A_mr * OmR       # H-force per in-plane velocity
        F_mr = (T * n_x + kH * ip_x, T * n_y + kH * ip_y, T * n_z + kH * ip_z)
        # moments about c.g. of the hub force at r = (0, 0, -h) plus the hub spring
        L_mr = P.h_mr * F_mr[1] + P.K_beta * b1
        M_mr = -P.h_mr * F_mr[0] + P.K_beta * a1
        N_mr_cg = -P.x_cg * F_mr[1] if P.x_cg != 0.0 else 0.0   # yaw moment of the hub force about an offset c.g.
        if P.x_cg != 0.0:
            M_mr = M_mr + P.x_cg * F_mr[2]

        # ---------------- flapping (first-order tip-path plane with flybar), quasi-static targets
        tau_e = 16.0 / (P.gamma_fb * Om)
        mu_x, mu_y = u_h / OmR, v_h / OmR
        blow = 2.0 * P.K_mu * (4.0 / 3.0 * th_c - lam0)
        if P.k_blow_total != 0.0:                            # blow-back on the total inflow lam0 - mu_z
            blow = blow + 2.0 * P.K_mu * P.k_blow_total * mu_z
        a1_ss = P.A_dlon * th_1s + blow * mu_x - tau_e * q + d * p / Om
        b1_ss = P.B_dlat * th_1c - blow * mu_y - tau_e * p - d * q / Om
        if P.k_coning != 0.0:                                # coning-induced lateral flapping (off as published)
            a0 = (P.lock_number_mr / 8.0 * (th_c * (1.0 + mu2) - 4.0 / 3.0 * (lam0 - mu_z))
                  / (1.0 + P.K_beta / (P.I_beta_mr * Om * Om)))
            b1_ss = b1_ss + d * P.k_coning * 4.0 / 3.0 * mu_x * a0 / (1.0 + 0.5 * mu2)
        a1_dot = (a1_ss - a1) / tau_e
        b1_dot = (b1_ss - b1) / tau_e

        # ---------------- tail rotor at (-l_tr, 0, -h_tr), thrust along (0, d, 0) for theta_cr > 0
        u_t = u - q * P.h_tr
        v_t = v - r * P.l_tr + p * P.h_tr
        w_t = w + q * P.l_tr
        Om_t = P.n_tr * Om
        OmR_t = Om_t * P.R_tr
        mu2_t = (u_t * u_t + w_t * w_t) / (OmR_t * OmR_t)
        muz_t = -d * v_t / OmR_t
        lam_t, CT_t, n_it = inflow(th_cr, mu2_t, muz_t, P.a_tr * P.sigma_tr, P.C_T_max_tr, P.s_CT)
        qA_t = rho * P.A_tr * OmR_t * OmR_t
        T_tr = CT_t * qA_t
        CQ_t = CT_t * (lam_t - muz_t) + P.sigma_tr * P.C_D0_tr / 8.0 * (1.0 + mu2_t)
        Q_tr = CQ_t * qA_t * P.R_tr
        v_it = lam_t * OmR_t
        if P.k_tr != 1.0:                                    # tail rotor scaled (0: removed, with its wake)
            T_tr, Q_tr, v_it = P.k_tr * T_tr, P.k_tr * Q_tr, P.k_tr * v_it
        Y_tr = d * T_tr

        # ---------------- vertical fin (at the tail rotor), partly in the tail rotor wake
        v_vf = v_t + d * P.eps_vf_tr * v_it
        if P.dh_vf != 0.0:                                   # fin centre dh_vf above the tail rotor hub
            v_vf = v_vf + p * P.dh_vf
        V_vf = math.sqrt(u_t * u_t + w_t * w_t + epsV * epsV)
        Y_vf = -0.5 * rho * P.S_vf * (P.C_L_alpha_vf * V_vf + _sabs(v_vf, epsV)) * v_vf
        if P.k_vf != 1.0:
            Y_vf = P.k_vf * Y_vf

        # ---------------- horizontal tail at (-l_ht, 0, 0), in the main rotor wake at low speed
        s_w = (v_i - w) - P.h_mr * _sabs(u, epsV) / (P.R_mr + P.l_ht)
        K_ht = 0.5 * (1.0 + math.tanh(s_w / P.s_wake))
        w_ht = w + q * P.l_ht - K_ht * v_i
        Z_ht = -0.5 * rho * P.S_ht * (P.C_L_alpha_ht * _sabs(u, epsV) * w_ht + _sabs(w_ht, epsV) * w_ht)
        if P.k_ht != 1.0:
            Z_ht = P.k_ht * Z_ht
        M_ht = P.l_ht * Z_ht

        # ---------------- fuselage drag at the c.g., in the rotor downwash
        w_f = w - v_i
        V_f = math.sqrt(u * u + v * v + w_f * w_f + epsV * epsV)
        k_f = -0.5 * rho * V_f
        X_fus, Y_fus, Z_fus = k_f * P.S_fus_x * u, k_f * P.S_fus_y * v, k_f * P.S_fus_z * w_f
        if P.k_fus != 1.0:
            X_fus, Y_fus, Z_fus = P.k_fus * X_fus, P.k_fus * Y_fus, P.k_fus * Z_fus

        # ---------------- engine, governor, rotor speed
        I_rot = P.I_rot
        if ideal_governor:
            throttle = float("nan")
            Q_e = Q_mr + P.n_tr * Q_tr
        elif engine_on:
            delta = P.K_p * (P.Omega_nom - Om) + P.K_i * om_i
            throttle, _ = smooth_sat(delta, 0.0, 1.0, P.s_throttle)
            Q_e = (P.P_eng_idle + (P.P_eng_max - P.P_eng_idle) * throttle) / Om
        else:
            throttle = 0.0
            Q_e = 0.0
        Q_ms = Q_e - P.n_tr * Q_tr                           # torque in the main rotor shaft
        N_drive = d * Q_ms                                   # its reaction on the fuselage

        # ---------------- totals and rigid-body dynamics
        Fx = F_mr[0] + X_fus
        Fy = F_mr[1] + Y_tr + Y_vf + Y_fus
        Fz = F_mr[2] + Z_ht + Z_fus
        L = L_mr + P.h_tr * (Y_tr + Y_vf)
        if P.dh_vf != 0.0:
            L = L + P.dh_vf * Y_vf
        M = M_mr + M_ht
        N = N_drive - P.l_tr * (Y_tr + Y_vf)
        if P.x_cg != 0.0:
            N = N + N_mr_cg
        sphi, cphi = math.sin(phi), math.cos(phi)
        sth, cth = math.sin(theta), math.cos(theta)
        g = P.g
        m = P.m
        u_dot = r * v - q * w - g * sth + Fx / m
        v_dot = p * w - r * u + g * sphi * cth + Fy / m
        w_dot = q * u - p * v + g * cphi * cth + Fz / m
        Ixx, Iyy, Ixz = P.Ixx, P.Iyy, P.Ixz
        # Rotor and drive-train angular momentum (see the class docstring): the part I_rot r that turns with the
        # body's yaw rate enters the gyroscopic terms of Euler's equations in every governor variant; the yaw
        # inertia of the balance holds I_rot only where an ideal governor ties the rotor to the body (with a
        # rotor-speed state the drive-train reaction torque N_drive carries it).
        Izz_gyro = P.Izz + I_rot
        Izz = P.Izz + (I_rot if ideal_governor else 0.0)
        L1 = L + (Iyy - Izz_gyro) * q * r + Ixz * p * q
        N1 = N + (Ixx - Iyy) * p * q - Ixz * q * r
        Gam = Ixx * Izz - Ixz * Ixz
        p_dot = (Izz * L1 + Ixz * N1) / Gam
        r_dot = (Ixz * L1 + Ixx * N1) / Gam
        q_dot = (M + (Izz_gyro - Ixx) * p * r + Ixz * (r * r - p * p)) / Iyy
        phi_dot = p + (q * sphi + r * cphi) * sth / cth
        theta_dot = q * cphi - r * sphi
        psi_dot = (q * sphi + r * cphi) / cth
        if ideal_governor:
            Om_dot = 0.0
        else:
            Om_dot = d * r_dot + (Q_ms - Q_mr) / I_rot
        om_i_dot = P.Omega_nom - Om

        if out is not None:
            out.update(
                T_mr=T, C_T_mr=CT, lambda0_mr=lam0, v_i_mr=v_i, mu=math.sqrt(mu2), mu_z=mu_z, Q_mr=Q_mr,
                P_mr=Q_mr * Om, F_mr=F_mr, L_mr=L_mr, M_mr=M_mr, a1=a1, b1=b1, a1_ss=a1_ss, b1_ss=b1_ss,
                tau_e=tau_e, inflow_iterations=(n_in, n_it),
                T_tr=T_tr, C_T_tr=CT_t, lambda0_tr=lam_t, v_i_tr=v_it, Q_tr=Q_tr, P_tr=Q_tr * Om_t, Y_tr=Y_tr,
                Y_vf=Y_vf, Z_ht=Z_ht, M_ht=M_ht, K_ht=K_ht, X_fus=X_fus, Y_fus=Y_fus, Z_fus=Z_fus,
                Q_e=Q_e, Q_shaft=Q_ms, N_drive=N_drive, throttle=throttle, P_req=Q_mr * Om + Q_tr * Om_t,
                P_eng=Q_e * Om, F_body=(Fx, Fy, Fz), M_body=(L, M, N),
            )
        return [u_dot, w_dot, q_dot, theta_dot, v_dot, p_dot, r_dot, phi_dot, psi_dot, a1_dot, b1_dot,
                Om_dot, om_i_dot]
