"""The trims across flight conditions as records: climb and descent, static stability, autorotation, turns."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.helicopter.trim.autorotation import autorotation_state
from analysis.helicopter.trim.solve import TrimResult
from analysis.helicopter.trim.turns import turn_force
from analysis.helicopter.xcell.model import INPUTS, STATES
from analysis.numerics.linearize import linearize

__all__ = ["ClimbSweep", "climb_sweep", "StaticDerivatives", "static_derivatives", "central_gradient",
           "AutorotationSweep", "autorotation_sweep", "TurnSweep", "turn_sweep"]


@dataclass(frozen=True)
class ClimbSweep:
    """Climb and descent trims with the collective held at values around the level trim.

    Attributes
    ----------
    trims : list of TrimResult
        In ascending order of collective.
    reference : TrimResult
        The level trim at the same airspeed.
    weight : float
        ``m g`` [N].
    """

    trims: list
    reference: TrimResult
    weight: float

    def _output(self, name: str) -> np.ndarray:
        return np.array([r.outputs[name] for r in self.trims])

    @property
    def theta_c(self) -> np.ndarray:
        """Collective per trim [rad]."""
        return np.array([r.value("theta_c") for r in self.trims])

    @property
    def gamma_v(self) -> np.ndarray:
        """Flight-path angle per trim [rad]."""
        return np.array([r.gamma_v for r in self.trims])

    @property
    def climb_rate(self) -> np.ndarray:
        """Climb rate ``V_c`` per trim [m/s]."""
        return np.array([r.climb_rate for r in self.trims])

    @property
    def dP(self) -> np.ndarray:
        """Change of shaft power from the level trim, ``P_req - P_req,level`` [W]."""
        return self._output("P_req") - self.reference.outputs["P_req"]

    @property
    def dP_mr(self) -> np.ndarray:
        """Change of main rotor power from the level trim [W]."""
        return self._output("P_mr") - self.reference.outputs["P_mr"]

    @property
    def thrust(self) -> np.ndarray:
        """Main rotor thrust per trim [N]."""
        return self._output("T_mr")

    @property
    def download(self) -> np.ndarray:
        """Vertical force of fuselage and tail in the downwash, ``Z_fus + Z_ht``, per trim [N]."""
        return np.array([r.outputs["Z_fus"] + r.outputs["Z_ht"] for r in self.trims])

    def power_ratio(self, k) -> np.ndarray:
        """Extra shaft power over the rate of work against gravity, ``dP / (W V_c)``, at trims ``k`` [-].

        Parameters
        ----------
        k : sequence of int
            Trim indices (not the level trim: ``V_c = 0`` there).

        Returns
        -------
        ndarray
            The ratios [-]; momentum theory in forward flight gives about 1.
        """
        return self.dP[k] / (self.weight * self.climb_rate[k])

    def main_rotor_ratio(self, k) -> np.ndarray:
        """Extra main rotor power over thrust times climb rate, ``dP_mr / (T V_c)``, at trims ``k`` [-].

        Parameters
        ----------
        k : sequence of int
            Trim indices (not the level trim).

        Returns
        -------
        ndarray
            The ratios [-].
        """
        return self.dP_mr[k] / (self.thrust[k] * self.climb_rate[k])

    def tail_share(self, k) -> np.ndarray:
        """The part of the extra shaft power that is not the main rotor's, ``(dP - dP_mr) / dP``, at trims ``k``
        [-].

        Parameters
        ----------
        k : sequence of int
            Trim indices (not the level trim).

        Returns
        -------
        ndarray
            The shares [-].
        """
        return (self.dP[k] - self.dP_mr[k]) / self.dP[k]


def climb_sweep(trims: Sequence[TrimResult], reference: TrimResult, weight: float) -> ClimbSweep:
    """The record of a climb-and-descent sweep.

    Parameters
    ----------
    trims : sequence of TrimResult
        The trims, in ascending order of collective.
    reference : TrimResult
        The level trim at the same airspeed.
    weight : float
        ``m g`` [N].

    Returns
    -------
    ClimbSweep
        The record.
    """
    return ClimbSweep(list(trims), reference, weight)


@dataclass(frozen=True)
class StaticDerivatives:
    """Speed, dihedral and weathercock derivatives and control powers of the rigid-body model at a trim.

    From a central-difference linearization ``(A, B)`` of ``Helicopter.rigid_body_f`` (8 states), divided by mass
    and inertia as the model's derivatives are.

    Attributes
    ----------
    A : ndarray
        The 8 x 8 state matrix [unit of row per unit of column].
    B : ndarray
        The 8 x 4 input matrix [unit of row per rad].
    """

    A: np.ndarray
    B: np.ndarray

    def a(self, row: str, col: str) -> float:
        """One entry of A.

        Parameters
        ----------
        row, col : str
            State names (``"q"``, ``"u"``, ...).

        Returns
        -------
        float
            d(row')/d(col) [unit of row' per unit of col].
        """
        return self.A[STATES.index(row), STATES.index(col)]

    def b(self, row: str, col: str) -> float:
        """One entry of B.

        Parameters
        ----------
        row : str
            A state name.
        col : str
            An input name (``"theta_1s"``, ...).

        Returns
        -------
        float
            d(row')/d(col) [unit of row' per rad].
        """
        return self.B[STATES.index(row), INPUTS.index(col)]

    @property
    def Mu(self) -> float:
        """``M_u``, d(q')/du [1/(m s)]: positive for a speed-stable rotorcraft."""
        return self.a("q", "u")

    @property
    def M_theta1s(self) -> float:
        """``M_theta1s``, d(q')/d(theta_1s) [1/s² per rad]."""
        return self.b("q", "theta_1s")

    @property
    def Lv(self) -> float:
        """``L_v``, d(p')/dv [rad/(m s)]: negative for a positive dihedral effect."""
        return self.a("p", "v")

    @property
    def Nv(self) -> float:
        """``N_v``, d(r')/dv [rad/(m s)]: positive for weathercock stability."""
        return self.a("r", "v")

    @property
    def lateral_controls(self) -> np.ndarray:
        """Roll and yaw control powers, ``[[L_theta1c, L_thetacr], [N_theta1c, N_thetacr]]`` [1/s² per rad]."""
        return np.array([[self.b("p", "theta_1c"), self.b("p", "theta_cr")],
                         [self.b("r", "theta_1c"), self.b("r", "theta_cr")]])

    @property
    def lateral_gradients(self) -> np.ndarray:
        """Quasi-static trim gradients ``d(theta_1c, theta_cr)/dv`` that hold the roll and yaw moments of a
        sideslip, solving ``C d/dv [theta_1c, theta_cr] = -[L_v, N_v]`` with C :attr:`lateral_controls`
        [rad/(m/s)]."""
        return np.linalg.solve(self.lateral_controls, -np.array([self.Lv, self.Nv]))


def static_derivatives(reference: TrimResult, heli) -> StaticDerivatives:
    """Linearize the rigid-body model at a trim (central differences, the project's default steps).

    Parameters
    ----------
    reference : TrimResult
        The trim (its state ``X``, rigid-body part first, and inputs ``U``).
    heli : analysis.helicopter.xcell.Helicopter
        The model (``rigid_body_f``).

    Returns
    -------
    StaticDerivatives
        ``A`` and ``B`` of the 8-state model.
    """
    A, B, _ = linearize(heli.rigid_body_f, reference.X[:8], reference.U)
    return StaticDerivatives(A, B)


def central_gradient(trims: Sequence[TrimResult], name: str, by: str) -> float:
    """Gradient of one trim quantity against another across two trims, ``(y_1 - y_0) / (x_1 - x_0)``.

    Parameters
    ----------
    trims : sequence of TrimResult
        Two trims on either side of the point.
    name : str
        The trim variable differentiated (``"theta_1c"``) [rad].
    by : str
        The state it is differentiated by (``"v"``) [its unit].

    Returns
    -------
    float
        The gradient [rad per unit of ``by``].
    """
    lo, hi = trims
    i = STATES.index(by)
    return (hi.values[name] - lo.values[name]) / (hi.X[i] - lo.X[i])


@dataclass(frozen=True)
class AutorotationSweep:
    """A row of autorotation trims with the quantities that decide whether each is valid.

    Attributes
    ----------
    states : list of analysis.helicopter.trim.Autorotation
        One per trim, in the order given.
    """

    states: list

    def _array(self, name: str) -> np.ndarray:
        return np.array([getattr(a, name) for a in self.states])

    @property
    def wakes(self) -> list:
        """The wake state of each trim (``descent_ratio`` [-], ``state``)."""
        return [a.wake for a in self.states]

    @property
    def net_torque(self) -> np.ndarray:
        """``Q_mr + n_tr Q_tr`` per trim [N m]."""
        return self._array("net_torque")

    @property
    def descent_rate(self) -> np.ndarray:
        """``-V sin(gamma_v)`` per trim [m/s]."""
        return self._array("descent_rate")

    @property
    def V_horizontal(self) -> np.ndarray:
        """``V cos(gamma_v)`` per trim [m/s]."""
        return self._array("V_horizontal")

    @property
    def V(self) -> np.ndarray:
        """Airspeed along the path per trim [m/s]."""
        return self._array("V")

    @property
    def theta_c(self) -> np.ndarray:
        """Collective per trim [rad]."""
        return self._array("theta_c")

    @property
    def gamma_v(self) -> np.ndarray:
        """Flight-path angle per trim [rad] (negative: descent)."""
        return self._array("gamma_v")

    @property
    def Omega(self) -> np.ndarray:
        """Rotor speed per trim [rad/s]."""
        return self._array("Omega")

    @property
    def descent_ratios(self) -> tuple:
        """The smallest and the largest ``V_d / v_h`` over the trims [-]."""
        r = [w["descent_ratio"] for w in self.wakes]
        return min(r), max(r)

    @property
    def clear_of_vortex_ring(self) -> bool:
        """No trim in the vortex-ring state (momentum theory has no valid solution for ``0 < V_d/v_h < 2``)."""
        return all(w["state"] != "vortex ring" for w in self.wakes)


def autorotation_sweep(trims: Sequence[TrimResult], params) -> AutorotationSweep:
    """The autorotation state (:func:`autorotation_state`) of each engine-off trim.

    Parameters
    ----------
    trims : sequence of TrimResult
        Engine-off trims (Table 3.1 row 3, or the free-rotor variant).
    params : analysis.helicopter.xcell.Params
        The parameters they were trimmed with.

    Returns
    -------
    AutorotationSweep
        The states, in the order of ``trims``.
    """
    return AutorotationSweep([autorotation_state(r, params) for r in trims])


@dataclass(frozen=True)
class TurnSweep:
    """A row of turn trims and their resultant forces (:func:`turn_force`).

    Attributes
    ----------
    trims : list of TrimResult
        The trims, in the order given.
    forces : list of analysis.helicopter.trim.TurnForce
        One per trim.
    """

    trims: list
    forces: list

    @property
    def turn_rate(self) -> np.ndarray:
        """Turn rate psi' per trim [rad/s]."""
        return np.array([r.turn_rate for r in self.trims])

    def bank_change(self, phi_level: float) -> np.ndarray:
        """Roll attitude per trim less that of the wings-level trim [rad].

        Parameters
        ----------
        phi_level : float
            The wings-level trim's roll attitude [rad].

        Returns
        -------
        ndarray
            ``phi - phi_level`` per trim [rad].
        """
        return np.array([r.values["phi"] - phi_level for r in self.trims])

    def log_level_turn(self, log: CheckLog, prefix: str, per: str, expected) -> None:
        """Log the load factor and the tilt of the resultant against the level-turn relations.

        ``n = 1 / cos(phi)`` and ``tan(phi) = V psi' / g``: the checks ``<prefix>_load_factor`` (rtol 1e-7) and
        ``<prefix>_force_tilt`` (atol 1e-8 rad).

        Parameters
        ----------
        log : analysis.base.checks.CheckLog
            The chapter's checks.
        prefix : str
            Start of the check ids (``"turn"``).
        per : str
            What the trims vary, in words (``"turn rate"``).
        expected : array_like
            ``arctan(V psi' / g)`` per trim [rad].
        """
        log.compare(f"{prefix}_load_factor", f"load factor |F_aero|/W per {per} [-]", self.load_factor,
                    1 / np.cos(expected), source="level turn: n = 1/cos(phi), tan(phi) = V Omega / g", unit="-",
                    rtol=1e-7)
        log.compare(f"{prefix}_force_tilt", f"tilt of the aerodynamic force from the vertical per {per} [rad]",
                    self.tilt, expected, source="level turn: tan(phi) = V Omega / g", unit="rad", atol=1e-8)

    @property
    def tilt(self) -> np.ndarray:
        """Tilt of the resultant from the vertical per trim [rad]; a level turn has ``tan(tilt) = V psi' / g``."""
        return np.array([f.tilt for f in self.forces])

    @property
    def load_factor(self) -> np.ndarray:
        """``n = abs(F) / W`` per trim [-]; a level turn has ``n = 1 / cos(tilt)``."""
        return np.array([f.load_factor for f in self.forces])

    @property
    def lean(self) -> list:
        """Direction of the resultant in the body's y-z plane per trim [rad]."""
        return [f.lean for f in self.forces]

    @property
    def euler_rate_error(self) -> list:
        """Error of the Euler rates against ``(0, 0, psi')`` per trim [rad/s]."""
        return [f.euler_rate_error for f in self.forces]


def turn_sweep(trims: Sequence[TrimResult], heli) -> TurnSweep:
    """The resultant force of each turn trim.

    Parameters
    ----------
    trims : sequence of TrimResult
        The trims.
    heli : object
        The model they were trimmed on.

    Returns
    -------
    TurnSweep
        The trims and one :class:`analysis.helicopter.trim.TurnForce` per trim.
    """
    return TurnSweep(list(trims), [turn_force(r, heli) for r in trims])
