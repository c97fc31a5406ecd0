"""The X-Cell's equations of motion, x' = f(X, U) of eq. (3.1): states, inputs and the helicopter."""

from __future__ import annotations

from dataclasses import replace

import math
import numpy as np

from analysis.base.states import RIGID_BODY_STATES
from analysis.helicopter.xcell.params import Params, _check_value, load_params
from analysis.helicopter.xcell.components import (drive, flapping, fuselage, horizontal_tail, loads, main_rotor,
                                                  rigid_body, tail_rotor, vertical_fin)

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
        """The state derivative at (X, U) from the components of :mod:`.components`; fills ``out`` when given."""
        P = self.params
        u, w, q, theta, v, p, r, phi, psi, a1, b1, Om, om_i = X
        th_c, th_1s, th_1c, th_cr = U
        mr = main_rotor(P, u, v, w, p, q, r, a1, b1, Om, th_c)
        fl = flapping(P, mr, th_c, th_1s, th_1c, p, q, a1, b1, Om)
        tr = tail_rotor(P, u, v, w, p, q, r, Om, th_cr)
        Y_vf = vertical_fin(P, tr, p)
        ht = horizontal_tail(P, u, w, q, mr.v_i)
        fus = fuselage(P, u, v, w, mr.v_i)
        dr = drive(P, Om, om_i, mr.Q_mr, tr.Q_tr, engine_on, ideal_governor)
        F = loads(P, mr, tr, Y_vf, ht, fus, dr.N_drive)
        xd = rigid_body(P, X, F, ideal_governor, dr.Q_ms, mr.Q_mr)
        xd[9], xd[10] = fl.a1_dot, fl.b1_dot
        if out is not None:
            Q_mr, Q_tr, Om_t = mr.Q_mr, tr.Q_tr, tr.Om_t
            out.update(
                T_mr=mr.T, C_T_mr=mr.CT, lambda0_mr=mr.lam0, v_i_mr=mr.v_i, mu=math.sqrt(mr.mu2), mu_z=mr.mu_z,
                Q_mr=Q_mr, P_mr=Q_mr * Om, F_mr=mr.F_mr, L_mr=mr.L_mr, M_mr=mr.M_mr, a1=a1, b1=b1,
                a1_ss=fl.a1_ss, b1_ss=fl.b1_ss, tau_e=fl.tau_e, inflow_iterations=(mr.n_in, tr.n_it),
                T_tr=tr.T_tr, C_T_tr=tr.CT_t, lambda0_tr=tr.lam_t, v_i_tr=tr.v_it, Q_tr=Q_tr, P_tr=Q_tr * Om_t,
                Y_tr=tr.Y_tr, Y_vf=Y_vf, Z_ht=ht.Z_ht, M_ht=ht.M_ht, K_ht=ht.K_ht, X_fus=fus[0], Y_fus=fus[1],
                Z_fus=fus[2], Q_e=dr.Q_e, Q_shaft=dr.Q_ms, N_drive=dr.N_drive, throttle=dr.throttle,
                P_req=Q_mr * Om + Q_tr * Om_t, P_eng=dr.Q_e * Om, F_body=(F.Fx, F.Fy, F.Fz), M_body=(F.L, F.M, F.N),
            )
        return xd
