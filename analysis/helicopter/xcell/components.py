"""The X-Cell's components, one function each: rotors, flapping, fin, tail, fuselage, drive and the rigid body."""

from __future__ import annotations

from typing import NamedTuple

import math

from analysis.helicopter.xcell.params import Params
from analysis.helicopter.xcell.rotor import _sabs, inflow, smooth_sat

__all__ = ["MainRotor", "Flapping", "TailRotor", "HorizontalTail", "Drive", "Loads",
           "main_rotor", "flapping", "tail_rotor", "vertical_fin", "horizontal_tail", "fuselage", "drive",
           "loads", "rigid_body"]


class MainRotor(NamedTuple):
    """The main rotor's state at the hub: velocities [m/s], advance ratios [-], thrust [N], torque [N m], loads."""

    u_h: float
    v_h: float
    OmR: float
    mu2: float
    mu_z: float
    lam0: float
    CT: float
    n_in: int
    T: float
    v_i: float
    Q_mr: float
    F_mr: tuple
    L_mr: float
    M_mr: float
    N_mr_cg: float


class Flapping(NamedTuple):
    """First-order tip-path plane: time constant [s], steady tilts [rad], tilt rates [rad/s]."""

    tau_e: float
    a1_ss: float
    b1_ss: float
    a1_dot: float
    b1_dot: float


class TailRotor(NamedTuple):
    """The tail rotor: hub velocities [m/s], speed [rad/s], inflow [-], thrust [N], torque [N m], side force [N]."""

    u_t: float
    v_t: float
    w_t: float
    Om_t: float
    lam_t: float
    CT_t: float
    n_it: int
    T_tr: float
    Q_tr: float
    v_it: float
    Y_tr: float


class HorizontalTail(NamedTuple):
    """The horizontal tail: wake factor [-], lift [N] along z, pitching moment [N m]."""

    K_ht: float
    Z_ht: float
    M_ht: float


class Drive(NamedTuple):
    """Engine and governor: throttle [-], engine torque [N m], shaft torque [N m], reaction yaw moment [N m]."""

    throttle: float
    Q_e: float
    Q_ms: float
    N_drive: float


class Loads(NamedTuple):
    """The sum of the component forces [N] and moments [N m] about the c.g., body axes."""

    Fx: float
    Fy: float
    Fz: float
    L: float
    M: float
    N: float


def main_rotor(P: Params, u: float, v: float, w: float, p: float, q: float, r: float, a1: float, b1: float,
               Om: float, th_c: float) -> MainRotor:
    """Main rotor thrust, torque, force and moments at the hub ``(-x_cg, 0, -h_mr)``, blade element + Glauert inflow.

    The thrust acts along the tip-path-plane normal ``n = (-a1, b1, -1)/sqrt(1 + a1^2 + b1^2)``; the inflow of
    :func:`inflow` is relative to that plane (``mu_z = -V.n/(Omega R)``); the torque coefficient is
    ``C_Q = C_T (lambda_0 - mu_z) + sigma C_D0 (1 + mu^2)/8``; the H-force is ``-sigma C_D0 rho A Omega R/4`` per
    in-plane velocity [N s/m]; moments ``L = h F_y + K_beta b1``, ``M = -h F_x + K_beta a1 (+ x_cg F_z)``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    u, v, w : float
        Body velocities [m/s].
    p, q, r : float
        Body rates [rad/s].
    a1, b1 : float
        Tip-path-plane tilts [rad].
    Om : float
        Rotor speed [rad/s].
    th_c : float
        Collective [rad].

    Returns
    -------
    MainRotor
        Hub velocities [m/s], tip speed [m/s], ``mu^2`` and ``mu_z`` [-], inflow and thrust coefficient [-], inflow
        iterations, thrust [N], induced velocity [m/s], torque [N m], hub force [N] and moments [N m].
    """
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
    qA = P.rho * P.A_mr * OmR * OmR
    T = CT * qA
    v_i = lam0 * OmR
    CQ = CT * (lam0 - mu_z) + P.sigma_mr * P.C_D0_mr / 8.0 * (1.0 + mu2)
    Q_mr = CQ * qA * P.R_mr
    kH = -P.sigma_mr * P.C_D0_mr / 4.0 * P.rho * P.A_mr * OmR       # H-force per in-plane velocity
    F_mr = (T * n_x + kH * ip_x, T * n_y + kH * ip_y, T * n_z + kH * ip_z)
    # moments about c.g. of the hub force at r = (0, 0, -h) plus the hub spring
    L_mr = P.h_mr * F_mr[1] + P.K_beta * b1
    M_mr = -P.h_mr * F_mr[0] + P.K_beta * a1
    N_mr_cg = -P.x_cg * F_mr[1] if P.x_cg != 0.0 else 0.0   # yaw moment of the hub force about an offset c.g.
    if P.x_cg != 0.0:
        M_mr = M_mr + P.x_cg * F_mr[2]
    return MainRotor(u_h, v_h, OmR, mu2, mu_z, lam0, CT, n_in, T, v_i, Q_mr, F_mr, L_mr, M_mr, N_mr_cg)


def flapping(P: Params, mr: MainRotor, th_c: float, th_1s: float, th_1c: float, p: float, q: float, a1: float,
             b1: float, Om: float) -> Flapping:
    """Tip-path-plane flapping with the flybar: ``a1' = (a1_ss - a1)/tau_e``, ``tau_e = 16/(gamma_fb Omega)``.

    ``a1_ss = A_dlon theta_1s + k mu_x - tau_e q + d p/Omega`` and ``b1_ss = B_dlat theta_1c - k mu_y - tau_e p -
    d q/Omega`` with the blow-back ``k = 2 K_mu (4/3 theta_c - lambda_0 (+ k_blow_total mu_z))`` and, when
    ``k_coning`` is not 0, the coning-induced lateral tilt ``d k_coning (4/3) mu_x a0/(1 + mu^2/2)``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    mr : MainRotor
        The main rotor at the same state (:func:`main_rotor`).
    th_c, th_1s, th_1c : float
        Collective, longitudinal and lateral cyclic [rad].
    p, q : float
        Roll and pitch rate [rad/s].
    a1, b1 : float
        Tip-path-plane tilts [rad].
    Om : float
        Rotor speed [rad/s].

    Returns
    -------
    Flapping
        ``tau_e`` [s], steady tilts [rad], tilt rates [rad/s].
    """
    d = P.rotation
    lam0, mu_z, mu2, OmR = mr.lam0, mr.mu_z, mr.mu2, mr.OmR
    tau_e = 16.0 / (P.gamma_fb * Om)
    mu_x, mu_y = mr.u_h / OmR, mr.v_h / OmR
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
    return Flapping(tau_e, a1_ss, b1_ss, a1_dot, b1_dot)


def tail_rotor(P: Params, u: float, v: float, w: float, p: float, q: float, r: float, Om: float,
               th_cr: float) -> TailRotor:
    """Tail rotor at ``(-l_tr, 0, -h_tr)``, speed ``n_tr Omega``, thrust along ``(0, d, 0)`` for theta_cr > 0.

    The same blade-element and inflow theory as the main rotor (:func:`inflow`, ``mu_z = -d v_t/(Omega_t R_t)``),
    all three of thrust, torque and induced velocity scaled by ``k_tr``; the side force is ``Y_tr = d T_tr``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    u, v, w : float
        Body velocities [m/s].
    p, q, r : float
        Body rates [rad/s].
    Om : float
        Main rotor speed [rad/s].
    th_cr : float
        Tail rotor collective [rad].

    Returns
    -------
    TailRotor
        Hub velocities [m/s], tail rotor speed [rad/s], inflow and thrust coefficient [-], iterations, thrust [N],
        torque [N m], induced velocity [m/s], side force [N].
    """
    d = P.rotation
    u_t = u - q * P.h_tr
    v_t = v - r * P.l_tr + p * P.h_tr
    w_t = w + q * P.l_tr
    Om_t = P.n_tr * Om
    OmR_t = Om_t * P.R_tr
    mu2_t = (u_t * u_t + w_t * w_t) / (OmR_t * OmR_t)
    muz_t = -d * v_t / OmR_t
    lam_t, CT_t, n_it = inflow(th_cr, mu2_t, muz_t, P.a_tr * P.sigma_tr, P.C_T_max_tr, P.s_CT)
    qA_t = P.rho * P.A_tr * OmR_t * OmR_t
    T_tr = CT_t * qA_t
    CQ_t = CT_t * (lam_t - muz_t) + P.sigma_tr * P.C_D0_tr / 8.0 * (1.0 + mu2_t)
    Q_tr = CQ_t * qA_t * P.R_tr
    v_it = lam_t * OmR_t
    if P.k_tr != 1.0:                                    # tail rotor scaled (0: removed, with its wake)
        T_tr, Q_tr, v_it = P.k_tr * T_tr, P.k_tr * Q_tr, P.k_tr * v_it
    Y_tr = d * T_tr
    return TailRotor(u_t, v_t, w_t, Om_t, lam_t, CT_t, n_it, T_tr, Q_tr, v_it, Y_tr)


def vertical_fin(P: Params, tr: TailRotor, p: float) -> float:
    """Side force of the vertical fin at the tail rotor, partly in its wake [N].

    ``Y_vf = -rho S_vf (C_L_alpha_vf V_vf + sabs(v_vf)) v_vf / 2`` with ``v_vf = v_t + d eps_vf_tr v_it (+ p dh_vf)``
    and ``V_vf = sqrt(u_t^2 + w_t^2 + eps_V^2)``, scaled by ``k_vf``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    tr : TailRotor
        The tail rotor at the same state (:func:`tail_rotor`).
    p : float
        Roll rate [rad/s].

    Returns
    -------
    float
        ``Y_vf`` [N].
    """
    epsV = P.eps_V
    v_vf = tr.v_t + P.rotation * P.eps_vf_tr * tr.v_it
    if P.dh_vf != 0.0:                                   # fin centre dh_vf above the tail rotor hub
        v_vf = v_vf + p * P.dh_vf
    V_vf = math.sqrt(tr.u_t * tr.u_t + tr.w_t * tr.w_t + epsV * epsV)
    Y_vf = -0.5 * P.rho * P.S_vf * (P.C_L_alpha_vf * V_vf + _sabs(v_vf, epsV)) * v_vf
    if P.k_vf != 1.0:
        Y_vf = P.k_vf * Y_vf
    return Y_vf


def horizontal_tail(P: Params, u: float, w: float, q: float, v_i: float) -> HorizontalTail:
    """Horizontal tail at ``(-l_ht, 0, 0)``, in the main rotor wake at low speed.

    Wake factor ``K_ht = (1 + tanh(s_w/s_wake))/2``, ``s_w = v_i - w - h_mr sabs(u)/(R_mr + l_ht)``; local downwash
    ``w_ht = w + q l_ht - K_ht v_i``; ``Z_ht = -rho S_ht (C_L_alpha_ht sabs(u) w_ht + sabs(w_ht) w_ht)/2`` scaled by
    ``k_ht``; ``M_ht = l_ht Z_ht``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    u, w : float
        Body velocities [m/s].
    q : float
        Pitch rate [rad/s].
    v_i : float
        Main rotor induced velocity [m/s].

    Returns
    -------
    HorizontalTail
        ``K_ht`` [-], ``Z_ht`` [N], ``M_ht`` [N m].
    """
    epsV = P.eps_V
    s_w = (v_i - w) - P.h_mr * _sabs(u, epsV) / (P.R_mr + P.l_ht)
    K_ht = 0.5 * (1.0 + math.tanh(s_w / P.s_wake))
    w_ht = w + q * P.l_ht - K_ht * v_i
    Z_ht = -0.5 * P.rho * P.S_ht * (P.C_L_alpha_ht * _sabs(u, epsV) * w_ht + _sabs(w_ht, epsV) * w_ht)
    if P.k_ht != 1.0:
        Z_ht = P.k_ht * Z_ht
    M_ht = P.l_ht * Z_ht
    return HorizontalTail(K_ht, Z_ht, M_ht)


def fuselage(P: Params, u: float, v: float, w: float, v_i: float) -> tuple[float, float, float]:
    """Fuselage drag at the c.g., in the rotor downwash: ``X = -rho V S_fus_x u/2`` etc. [N].

    ``V = sqrt(u^2 + v^2 + (w - v_i)^2 + eps_V^2)``, the z drag on ``w - v_i``; all three scaled by ``k_fus``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    u, v, w : float
        Body velocities [m/s].
    v_i : float
        Main rotor induced velocity [m/s].

    Returns
    -------
    tuple of float
        ``(X_fus, Y_fus, Z_fus)`` [N].
    """
    epsV = P.eps_V
    w_f = w - v_i
    V_f = math.sqrt(u * u + v * v + w_f * w_f + epsV * epsV)
    k_f = -0.5 * P.rho * V_f
    X_fus, Y_fus, Z_fus = k_f * P.S_fus_x * u, k_f * P.S_fus_y * v, k_f * P.S_fus_z * w_f
    if P.k_fus != 1.0:
        X_fus, Y_fus, Z_fus = P.k_fus * X_fus, P.k_fus * Y_fus, P.k_fus * Z_fus
    return X_fus, Y_fus, Z_fus


def drive(P: Params, Om: float, om_i: float, Q_mr: float, Q_tr: float, engine_on: bool,
          ideal_governor: bool) -> Drive:
    """Engine, governor and the torque in the main rotor shaft.

    Ideal governor: ``Q_e = Q_mr + n_tr Q_tr``. PI governor: throttle ``smooth_sat(K_p (Omega_nom - Omega) +
    K_i omega_i, 0, 1)``, ``Q_e = (P_idle + (P_max - P_idle) throttle)/Omega``. Engine off: ``Q_e = 0``. Shaft
    torque ``Q_ms = Q_e - n_tr Q_tr``, reaction on the fuselage ``N_drive = d Q_ms``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    Om : float
        Rotor speed [rad/s].
    om_i : float
        Governor integral [rad].
    Q_mr, Q_tr : float
        Main and tail rotor torque [N m].
    engine_on, ideal_governor : bool
        The engine drives the rotor; the ideal governor holds the rotor speed.

    Returns
    -------
    Drive
        Throttle [-] (NaN with the ideal governor), engine, shaft and reaction torque [N m].
    """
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
    N_drive = P.rotation * Q_ms                          # its reaction on the fuselage
    return Drive(throttle, Q_e, Q_ms, N_drive)


def loads(P: Params, mr: MainRotor, tr: TailRotor, Y_vf: float, ht: HorizontalTail,
          fus: tuple[float, float, float], N_drive: float) -> Loads:
    """The components' forces [N] and moments [N m] about the c.g., summed in body axes.

    ``F = F_mr + (X_fus, Y_tr + Y_vf + Y_fus, Z_ht + Z_fus)``; ``L = L_mr + h_tr (Y_tr + Y_vf) (+ dh_vf Y_vf)``,
    ``M = M_mr + M_ht``, ``N = N_drive - l_tr (Y_tr + Y_vf) (+ N_mr_cg)``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    mr, tr, Y_vf, ht, fus, N_drive
        The components at one state: :func:`main_rotor`, :func:`tail_rotor`, :func:`vertical_fin` [N],
        :func:`horizontal_tail`, :func:`fuselage` [N] and the drive's reaction torque [N m] (:func:`drive`).

    Returns
    -------
    Loads
        ``Fx, Fy, Fz`` [N] and ``L, M, N`` [N m].
    """
    F_mr = mr.F_mr
    X_fus, Y_fus, Z_fus = fus
    Fx = F_mr[0] + X_fus
    Fy = F_mr[1] + tr.Y_tr + Y_vf + Y_fus
    Fz = F_mr[2] + ht.Z_ht + Z_fus
    L = mr.L_mr + P.h_tr * (tr.Y_tr + Y_vf)
    if P.dh_vf != 0.0:
        L = L + P.dh_vf * Y_vf
    M = mr.M_mr + ht.M_ht
    N = N_drive - P.l_tr * (tr.Y_tr + Y_vf)
    if P.x_cg != 0.0:
        N = N + mr.N_mr_cg
    return Loads(Fx, Fy, Fz, L, M, N)


def rigid_body(P: Params, X: list, F: Loads, ideal_governor: bool, Q_ms: float, Q_mr: float) -> list:
    """Rigid-body and rotor-speed derivatives from the summed loads: Newton and Euler in body axes.

    ``u' = r v - q w - g sin(theta) + Fx/m`` (and v', w'); Euler's equations with ``Ixz`` and the rotor inertia
    ``I_rot`` in the gyroscopic terms (``Izz + I_rot``) and, with the ideal governor only, in the yaw inertia;
    the Euler-angle rates; ``Omega' = d r' + (Q_ms - Q_mr)/I_rot`` (0 with the ideal governor) and
    ``omega_i' = Omega_nom - Omega``.

    Parameters
    ----------
    P : Params
        Airframe parameters.
    X : list of float
        The state :data:`~analysis.helicopter.xcell.model.STATES` [m/s, rad/s, rad, rad/s, rad].
    F : Loads
        The summed forces [N] and moments [N m] (:func:`loads`).
    ideal_governor : bool
        The ideal governor holds the rotor speed.
    Q_ms, Q_mr : float
        Shaft torque and main rotor torque [N m].

    Returns
    -------
    list of float
        The state derivative, order of ``STATES`` [m/s^2, rad/s^2, rad/s, rad/s^2, rad/s]; the flapping rates
        (indices 9, 10) are 0 here and filled in by the caller.
    """
    u, w, q, theta, v, p, r, phi, psi, a1, b1, Om, om_i = X
    Fx, Fy, Fz, L, M, N = F
    I_rot = P.I_rot
    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    g = P.g
    m = P.m
    u_dot = r * v - q * w - g * sth + Fx / m
    v_dot = p * w - r * u + g * sphi * cth + Fy / m
    w_dot = q * u - p * v + g * cphi * cth + Fz / m
    Ixx, Iyy, Ixz = P.Ixx, P.Iyy, P.Ixz
    # Rotor and drive-train angular momentum (see the Helicopter docstring): the part I_rot r that turns with the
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
        Om_dot = P.rotation * r_dot + (Q_ms - Q_mr) / I_rot
    om_i_dot = P.Omega_nom - Om
    return [u_dot, w_dot, q_dot, theta_dot, v_dot, p_dot, r_dot, phi_dot, psi_dot, 0.0, 0.0, Om_dot, om_i_dot]
