"""The X-Cell's equations of motion, x' = f(X, U) of eq. (3.1): states, inputs and the helicopter."""

from __future__ import annotations

from dataclasses import replace

import math
import numpy as np

from analysis.base.states import RIGID_BODY_STATES
from analysis.helicopter.xcell.params import Params, _check_value, load_params
from analysis.helicopter.xcell.rotor import _sabs, inflow, smooth_sat

__all__ = ["STATES", "INPUTS", "ROTOR_STATES", "Helicopter"]


#: Full state vector: the 8 rigid-body states in eq. (3.8) order, heading, then the rotor states.
#: a1 [rad] tip-path-plane tilt aft, b1 [rad] tilt to starboard, Omega [rad/s] rotor speed,
#: omega_i [rad] integral of the governor's speed error.
STATES = RIGID_BODY_STATES + ("psi", "a1", "b1", "Omega", "omega_i")


#: Inputs in eq. (3.8) order [rad]: collective, longitudinal cyclic, lateral cyclic, tail rotor collective.
INPUTS = ("theta_c", "theta_1s", "theta_1c", "theta_cr")


#: The rotor and drive-train states.
ROTOR_STATES = ("a1", "b1", "Omega", "omega_i")


_I = {n: i for i, n in enumerate(STATES)}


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
