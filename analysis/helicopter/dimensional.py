"""Dimensional stability and control derivatives: the mass and inertia, the rigid-body terms K, D = J (A - K)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.states import RIGID_BODY_STATES
from analysis.helicopter.sanity import expected_terms
from analysis.helicopter.xcell import Helicopter, INPUTS
from analysis.numerics.linearize import default_steps, jacobian

__all__ = ["STATES8", "STATE_UNITS8", "INPUT_UNITS", "FORCE_ROWS", "KEY_DERIVATIVES", "Inertia", "derivative_unit",
           "Derivatives", "rigid_body_terms", "dimensional_derivatives", "forces_moments", "direct_derivatives"]

#: States of eq. (3.8) (:data:`analysis.base.states.RIGID_BODY_STATES`, under the name the linearization chapters use)
#: and their units (SI, as the nonlinear model); the units of the inputs.
STATES8 = RIGID_BODY_STATES
STATE_UNITS8 = tuple(Helicopter.state_units[:8])
INPUT_UNITS = tuple(Helicopter.input_units)



#: Force or moment symbol of each row of A (None for the kinematic rows theta', phi').
FORCE_ROWS = ("X", "Z", "M", None, "Y", "L", "N", None)


#: The key derivatives of Sect. 3.4 plotted against speed.
KEY_DERIVATIVES = ("Xu", "Zw", "Mu", "Mw", "Mq", "Lv", "Lp", "Nv", "Nr")


_FORCE_UNIT = {"X": "N", "Y": "N", "Z": "N", "L": "N m", "M": "N m", "N": "N m"}


@dataclass(frozen=True)
class Inertia:
    """Mass and inertia that normalise the force and moment derivatives (eqs. 3.10-3.14).

    Attributes
    ----------
    m : float
        Mass [kg].
    Ixx, Iyy, Izz, Ixz : float
        Moments and product of inertia [kg m^2]; ``Izz`` is the effective yaw inertia of the model linearized
        (with the drive train's ``I_rot`` added when an ideal governor holds the rotor speed).
    """

    m: float
    Ixx: float
    Iyy: float
    Izz: float
    Ixz: float

    @classmethod
    def of(cls, heli: Helicopter, ideal_governor: bool = True) -> "Inertia":
        """The inertia seen by :meth:`Helicopter.rigid_body_f` (``ideal_governor``) or by the full model.

        Parameters
        ----------
        heli : Helicopter
            The model whose parameters give the mass and inertia.
        ideal_governor : bool
            Add the drive train's ``I_rot`` to ``Izz`` (the rotor speed held by an ideal governor).

        Returns
        -------
        Inertia
            Mass [kg] and inertias [kg m^2].
        """
        P = heli.params
        return cls(P.m, P.Ixx, P.Iyy, P.Izz + (P.I_rot if ideal_governor else 0.0), P.Ixz)

    def moments(self) -> tuple[float, float, float, float]:
        """``(Ixx, Iyy, Izz, Ixz)`` [kg m^2], the ``inertia`` argument of :mod:`analysis.helicopter.sanity`.

        Returns
        -------
        tuple of 4 float
            ``(Ixx, Iyy, Izz, Ixz)`` [kg m^2].
        """
        return (self.Ixx, self.Iyy, self.Izz, self.Ixz)

    @property
    def Gamma(self) -> float:
        """``Ixx Izz - Ixz^2`` [kg^2 m^4]."""
        return self.Ixx * self.Izz - self.Ixz ** 2

    def matrix(self) -> np.ndarray:
        """``J`` (8x8): ``J @ (A - K) = D``; rows u, w, v by m, q by Iyy, (p, r) by [[Ixx, -Ixz], [-Ixz, Izz]].

        Returns
        -------
        ndarray, shape (8, 8)
            In the state order of eq. (3.8) [kg, kg m^2; 1 in the kinematic rows].
        """
        J = np.eye(8)
        for s in ("u", "w", "v"):
            J[STATES8.index(s), STATES8.index(s)] = self.m
        iq, ip, ir = (STATES8.index(s) for s in ("q", "p", "r"))
        J[iq, iq] = self.Iyy
        J[ip, ip], J[ip, ir] = self.Ixx, -self.Ixz
        J[ir, ip], J[ir, ir] = -self.Ixz, self.Izz
        return J

    def inverse(self) -> np.ndarray:
        """``J^-1`` in closed form: the p and r rows are ``[Izz, Ixz] / Gamma`` and ``[Ixz, Ixx] / Gamma``.

        Returns
        -------
        ndarray, shape (8, 8)
            In the state order of eq. (3.8) [1/kg, 1/(kg m^2); 1 in the kinematic rows].
        """
        Ji = np.eye(8)
        for s in ("u", "w", "v"):
            Ji[STATES8.index(s), STATES8.index(s)] = 1.0 / self.m
        iq, ip, ir = (STATES8.index(s) for s in ("q", "p", "r"))
        Ji[iq, iq] = 1.0 / self.Iyy
        G = self.Gamma
        Ji[ip, ip], Ji[ip, ir] = self.Izz / G, self.Ixz / G
        Ji[ir, ip], Ji[ir, ir] = self.Ixz / G, self.Ixx / G
        return Ji


def derivative_unit(row: str, col_unit: str) -> str:
    """Unit of a dimensional derivative: force/moment unit of ``row`` per unit of the state or input.

    Parameters
    ----------
    row : str
        Force or moment symbol, one of ``X Y Z L M N``.
    col_unit : str
        Unit of the state or input (``"m/s"``, ``"rad/s"``, ``"rad"``).

    Returns
    -------
    str
        ``"N s/m"`` or ``"N s"`` per velocity, ``"<F> s/rad"`` per rate, else ``"<F>/<col_unit>"`` (``"N/rad"``).

    Raises
    ------
    KeyError
        For a row that is not a force or moment symbol.
    """
    f = _FORCE_UNIT[row]
    if col_unit == "m/s":
        return {"N": "N s/m", "N m": "N s"}[f]
    if col_unit == "rad/s":
        return f"{f} s/rad"
    return f"{f}/{col_unit}"


@dataclass
class Derivatives:
    """Dimensional stability (``D``, 8x8) and control (``DB``, 8x4) derivatives, eq. (3.6) generalised.

    Rows follow :data:`FORCE_ROWS` (the kinematic rows theta and phi hold zero, they have no force); ``D[i, j]``
    is ``dF_i/dx_j`` with the gravity and velocity terms removed, e.g. ``D[0, 0] = X_u`` [N s/m]. Indexing by name
    (``derivatives["Mu"]``) gives one derivative [:meth:`unit`] (``KeyError`` for an unknown name).

    Attributes
    ----------
    D : ndarray, shape (8, 8)
        Stability derivatives [N or N m per unit of each state].
    DB : ndarray, shape (8, 4)
        Control derivatives [N or N m per rad].
    inertia : Inertia
        The mass and inertia of ``J``.
    K : ndarray, shape (8, 8)
        The rigid-body terms removed (:func:`rigid_body_terms`) [units of A].
    states, inputs : tuple of str
        Column names (eq. 3.8 order; :data:`INPUTS`).
    state_units, input_units : tuple of str
        Their units (SI).
    """

    D: np.ndarray
    DB: np.ndarray
    inertia: Inertia
    K: np.ndarray
    states: tuple = STATES8
    inputs: tuple = INPUTS
    state_units: tuple = STATE_UNITS8
    input_units: tuple = INPUT_UNITS

    def names(self) -> list[tuple[str, int, int, bool]]:
        """``(name, row, column, is_control)`` of every derivative: ``Xu``, ..., ``Nphi``, ``X_theta_c``, ...

        Returns
        -------
        list of (str, int, int, bool)
            Per force row of :data:`FORCE_ROWS`: the stability derivatives, then the control derivatives.
        """
        out = []
        for i, F in enumerate(FORCE_ROWS):
            if F is None:
                continue
            out += [(f"{F}{s}", i, j, False) for j, s in enumerate(self.states)]
            out += [(f"{F}_{s}", i, j, True) for j, s in enumerate(self.inputs)]
        return out

    def __getitem__(self, name: str) -> float:
        for nm, i, j, ctl in self.names():
            if nm == name:
                return float(self.DB[i, j] if ctl else self.D[i, j])
        raise KeyError(f"no derivative {name!r}")

    def unit(self, name: str) -> str:
        """Unit of a derivative by name.

        Parameters
        ----------
        name : str
            A derivative of :meth:`names` (``"Mu"``, ``"X_theta_c"``).

        Returns
        -------
        str
            Its unit (:func:`derivative_unit`).

        Raises
        ------
        KeyError
            For an unknown name.
        """
        for nm, i, j, ctl in self.names():
            if nm == name:
                return derivative_unit(FORCE_ROWS[i], (self.input_units if ctl else self.state_units)[j])
        raise KeyError(f"no derivative {name!r}")

    def normalised(self) -> tuple[np.ndarray, np.ndarray]:
        """``(A, B) = (K + J^-1 D, J^-1 D_B)``: the inverse of :func:`dimensional_derivatives`.

        Returns
        -------
        A, B : ndarray
            State (8x8) and input (8x4) matrices [SI units of the 8-state model].
        """
        Ji = self.inertia.inverse()
        return self.K + Ji @ self.D, Ji @ self.DB

    def rows(self, controls: bool = False) -> list[list]:
        """Table rows ``[name, value, unit]``.

        Parameters
        ----------
        controls : bool
            The control derivatives (True) or the stability derivatives (False).

        Returns
        -------
        list of list
            ``[name, value [unit], unit]`` per derivative, in the order of :meth:`names`.
        """
        return [[nm, float(self.DB[i, j] if ctl else self.D[i, j]), self.unit(nm)]
                for nm, i, j, ctl in self.names() if ctl == controls]


# --------------------------------------------------------------------------------------------- derivatives
def rigid_body_terms(x0, g: float, states: Sequence[str] = STATES8, inertia=None) -> np.ndarray:
    """``K``: the gravity, kinematic and velocity terms of A at a trim (eqs. 3.10-3.13), from
    :func:`analysis.helicopter.sanity.expected_terms` (every other entry of K is zero).

    At a trim with angular rates (``x0`` has non-zero p, q, r) K also holds the rate-dependent kinematic entries,
    the Coriolis terms of the force rows and the inertia-coupling terms of the moment rows; the latter need
    ``inertia`` (an :class:`Inertia` or ``(Ixx, Iyy, Izz, Ixz)`` [kg m^2], the inertia of the equations linearized),
    and a turning trim without it raises ``ValueError``. In straight flight ``inertia`` changes nothing.

    Parameters
    ----------
    x0 : array_like
        The trim state in the order of ``states`` [m/s, rad/s, rad].
    g : float
        Acceleration of gravity [m/s^2].
    states : sequence of str
        Names of the states (must include u, v, w, theta, phi).
    inertia : Inertia or tuple of 4 float, optional
        The inertia [kg m^2] for the inertia-coupling terms of a turning trim.

    Returns
    -------
    ndarray, shape (n, n)
        K in the order of ``states`` [units of A].

    Raises
    ------
    ValueError
        A turning trim without ``inertia``.
    """
    states = list(states)
    x = dict(zip(states, np.asarray(x0, float)))
    p0, q0, r0 = (float(x.get(s, 0.0)) for s in ("p", "q", "r"))
    if isinstance(inertia, Inertia):
        inertia = inertia.moments()
    if (p0 or q0 or r0) and inertia is None:
        raise ValueError(f"trim rates (p0, q0, r0) = ({p0}, {q0}, {r0}) rad/s: the inertia-coupling terms of the "
                         "moment rows need the inertia")
    terms = expected_terms(x["theta"], x["phi"], x["u"], x["v"], x["w"], g, include_zeros=False, p0=p0, q0=q0,
                           r0=r0, inertia=inertia)
    K = np.zeros((len(states), len(states)))
    for (r, c), t in terms.items():
        K[states.index(r), states.index(c)] = t.value
    return K


def dimensional_derivatives(model: LinearizedModel) -> Derivatives:
    """Dimensional derivatives ``D = J (A - K)``, ``D_B = J B`` of an 8-state model (see the module docstring).

    The kinematic rows (theta', phi') of ``A - K`` must vanish; they are kept (as zero rows of ``D`` up to the
    accuracy of the differences) so that the transformation stays square and invertible.

    Parameters
    ----------
    model : LinearizedModel
        An 8-state model in the order of eq. (3.8).

    Returns
    -------
    Derivatives
        ``D`` [N or N m per state unit], ``D_B`` [N or N m per rad], the inertia and ``K``.

    Raises
    ------
    ValueError
        When the model's states are not those of eq. (3.8) in order, or a turning trim lacks the inertia.
    """
    if tuple(model.states) != STATES8:
        raise ValueError(f"dimensional derivatives need the states {STATES8}, got {model.states}")
    K = rigid_body_terms(model.x0, model.g, inertia=model.inertia)
    J = model.inertia.matrix()
    return Derivatives(D=J @ (model.A - K), DB=J @ model.B, inertia=model.inertia, K=K)


def forces_moments(heli: Helicopter, x8, U, psi: float = 0.0) -> np.ndarray:
    """Applied forces and moments ``[X, Z, M, 0, Y, L, N, 0]`` [N, N m] with flapping at its quasi-static value and
    the rotor speed held (ideal governor), from :meth:`Helicopter.outputs`: an independent route to the dimensional
    derivatives (no division by mass or inertia, no gravity or kinematic terms to remove).

    Parameters
    ----------
    heli : Helicopter
        The nonlinear model (evaluated with an ideal governor).
    x8 : array_like, shape (8,)
        ``[u, w, q, theta, v, p, r, phi]`` [m/s, m/s, rad/s, rad, m/s, rad/s, rad/s, rad].
    U : array_like, shape (4,)
        Inputs [rad].
    psi : float
        Heading [rad].

    Returns
    -------
    ndarray, shape (8,)
        ``[X, Z, M, 0, Y, L, N, 0]`` [N, N, N m, -, N, N m, N m, -], the kinematic rows zero.
    """
    ideal = heli.with_governor("ideal")
    X = np.concatenate([np.asarray(x8, float), [psi, 0.0, 0.0, heli.params.Omega_nom, 0.0]])
    a1 = b1 = 0.0
    for _ in range(60):
        X[9], X[10] = a1, b1
        out = ideal.outputs(X, U)
        a1n, b1n = out["a1_ss"], out["b1_ss"]
        done = abs(a1n - a1) < 1e-15 and abs(b1n - b1) < 1e-15
        a1, b1 = a1n, b1n
        if done:
            break
    X[9], X[10] = a1, b1
    out = ideal.outputs(X, U)
    (Fx, Fy, Fz), (L, M, N) = out["F_body"], out["M_body"]
    return np.array([Fx, Fz, M, 0.0, Fy, L, N, 0.0])


def direct_derivatives(model: LinearizedModel, heli: Helicopter) -> tuple[np.ndarray, np.ndarray, int]:
    """``(D, D_B, n_evals)``: derivatives of :func:`forces_moments` by central differences at the model's trim,
    with the model's steps (the independent cross-check of :func:`dimensional_derivatives`).

    Parameters
    ----------
    model : LinearizedModel
        An 8-state model (its trim point and steps are used; default steps when it has none).
    heli : Helicopter
        The nonlinear model.

    Returns
    -------
    D : ndarray, shape (8, 8)
        Stability derivatives [N or N m per state unit].
    D_B : ndarray, shape (8, 4)
        Control derivatives [N or N m per rad].
    n_evals : int
        Evaluations of :func:`forces_moments`.
    """
    x0, u0 = model.x0, model.u0
    hx = model.x_steps if model.x_steps is not None else default_steps(x0)
    hu = model.u_steps if model.u_steps is not None else default_steps(u0)
    D, na = jacobian(lambda x: forces_moments(heli, x, u0), x0, hx, scheme="central")
    DB, nb = jacobian(lambda u: forces_moments(heli, x0, u), u0, hu, scheme="central")
    return D, DB, na + nb
