"""The X-Cell split into components: bit for bit the derivative and outputs of the one function it was."""

import math

import numpy as np
import pytest

from analysis.helicopter.trim import level_flight, trim
from analysis.helicopter.xcell import STATES, Helicopter
from analysis.helicopter.xcell.components import (drive, flapping, fuselage, horizontal_tail, loads, main_rotor,
                                                  tail_rotor, vertical_fin)
from analysis.helicopter.xcell.rotor import _sabs, inflow, smooth_sat


def _evaluate_before_split(self, X, U, engine_on, ideal_governor, out):
    """``Helicopter._evaluate`` as it was before the split into components (commit 74636b1), verbatim."""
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


_VARIANTS = {
    "published": {},
    "offsets": dict(x_cg=0.01, dh_vf=0.05, k_coning=1.0, k_blow_total=0.5),
    "scaled": dict(k_tr=0.5, k_vf=0.8, k_ht=1.2, k_fus=0.7, rotation=1.0),
}


def _points(h):
    """Trim points of the package (hover, 10 m/s) and a perturbed state with rates and tilts."""
    pts = []
    for V in (0.0, 10.0):
        X, U = trim(level_flight(V), h)
        pts.append((np.asarray(X, float), np.asarray(U, float)))
    X, U = pts[1]
    rng = np.random.default_rng(27)
    Xp = X + rng.normal(0.0, 0.05, len(X)) * np.r_[np.ones(8), 0.0, 0.1, 0.1, 10.0, 0.1]
    pts.append((Xp, U + rng.normal(0.0, 0.01, 4)))
    return pts


def _same(a, b):
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b or (math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize("variant", sorted(_VARIANTS))
@pytest.mark.parametrize("governor", ["pi", "ideal"])
def test_split_gives_the_derivative_and_outputs_of_the_one_function(variant, governor):
    h = Helicopter(governor=governor).with_params(**_VARIANTS[variant]) if _VARIANTS[variant] else Helicopter(
        governor=governor)
    for X, U in _points(Helicopter(governor=governor)):
        for engine_on in (True, False):
            ideal = engine_on and governor == "ideal"
            Xl, Ul = list(map(float, X)), list(map(float, U))
            out_new, out_old = {}, {}
            new = h._evaluate(Xl, Ul, engine_on, ideal, out_new)
            old = _evaluate_before_split(h, Xl, Ul, engine_on, ideal, out_old)
            assert new == old                                      # bit for bit, every state derivative
            assert sorted(out_new) == sorted(out_old)
            assert all(_same(out_new[k], out_old[k]) for k in out_old), [k for k in out_old
                                                                         if not _same(out_new[k], out_old[k])]


def test_components_sum_to_the_body_loads_at_a_trim_point():
    """At the 10 m/s trim the components' forces add up to F_body, and the force balance holds (u', w' = 0)."""
    h = Helicopter()
    P = h.params
    X, U = trim(level_flight(10.0), h)
    u, w, q, theta, v, p, r, phi, psi, a1, b1, Om, om_i = map(float, X)
    mr = main_rotor(P, u, v, w, p, q, r, a1, b1, Om, float(U[0]))
    tr = tail_rotor(P, u, v, w, p, q, r, Om, float(U[3]))
    Y_vf = vertical_fin(P, tr, p)
    ht = horizontal_tail(P, u, w, q, mr.v_i)
    fus = fuselage(P, u, v, w, mr.v_i)
    dr = drive(P, Om, om_i, mr.Q_mr, tr.Q_tr, True, False)
    F = loads(P, mr, tr, Y_vf, ht, fus, dr.N_drive)
    out = h.outputs(X, U)
    assert (F.Fx, F.Fy, F.Fz) == out["F_body"] and (F.L, F.M, F.N) == out["M_body"]
    assert F.Fx == pytest.approx(mr.F_mr[0] + fus[0], abs=0) and F.Fz < 0.0 < mr.T
    fl = flapping(P, mr, *map(float, U[:3]), p, q, a1, b1, Om)
    assert abs(fl.a1_dot) < 1e-8 and abs(fl.b1_dot) < 1e-8       # a trim: the tilts are steady
    assert np.allclose(out["xdot"][[STATES.index("u"), STATES.index("w")]], 0.0, atol=1e-8)
