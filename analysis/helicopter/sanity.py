"""Gravity and kinematic sanity check of a rigid-body state matrix against eqs. (3.10)-(3.13).

The entries of ``A`` that do not come from aerodynamics follow from the rigid-body equations alone. In body axes,
with Euler angles (psi, theta, phi) and a trim in straight flight (no angular rates, p0 = q0 = r0 = 0):

    u' = X/m - g sin(theta)              + r v - q w
    v' = Y/m + g sin(phi) cos(theta)     + p w - r u
    w' = Z/m + g cos(phi) cos(theta)     + q u - p v
    theta' = q cos(phi) - r sin(phi)
    phi'   = p + (q sin(phi) + r cos(phi)) tan(theta)

Differentiating about (U0, V0, W0, theta0, phi0) gives

* gravity terms (exact): du'/dtheta = -g cos(theta0); dw'/dtheta = -g cos(phi0) sin(theta0);
  dw'/dphi = -g sin(phi0) cos(theta0); dv'/dtheta = -g sin(phi0) sin(theta0); dv'/dphi = g cos(phi0) cos(theta0);
  du'/dphi = 0;
* kinematic terms (exact): dtheta'/dq = cos(phi0); dtheta'/dr = -sin(phi0); dphi'/dp = 1;
  dphi'/dq = sin(phi0) tan(theta0); dphi'/dr = cos(phi0) tan(theta0); every other entry of the theta' and phi'
  rows is zero;
* velocity terms (added to an aerodynamic derivative, so only "dominant"): du'/dq = X_q/m - W0,
  du'/dr = X_r/m + V0, dw'/dq = Z_q/m + U0, dw'/dp = Z_p/m - V0, dv'/dp = Y_p/m + W0, dv'/dr = Y_r/m - U0;
* structural zeros of the moment rows in the attitude columns (no gravity moment about the c.g.).

These are the general forms printed in eqs. (3.10)-(3.13); :func:`rigid_body_rates` is the nonlinear model they
come from, so they can be re-derived by numerical differentiation (see the tests and the AF25B chapter).

Trim with angular rates (steady turn, p0, q0, r0 not all zero). The printed forms assume straight flight; about a
turning trim the same equations give, in addition (and leave the gravity and velocity terms above unchanged):

* kinematic terms (exact) in the attitude columns of the kinematic rows, replacing three structural zeros:
  dtheta'/dphi = -q0 sin(phi0) - r0 cos(phi0); dphi'/dtheta = (q0 sin(phi0) + r0 cos(phi0)) / cos^2(theta0);
  dphi'/dphi = (q0 cos(phi0) - r0 sin(phi0)) tan(theta0);
* Coriolis rate terms of the force rows (added to an aerodynamic derivative, kind ``rate``): du'/dv = X_v/m + r0,
  du'/dw = X_w/m - q0, dv'/du = Y_u/m - r0, dv'/dw = Y_w/m + p0, dw'/du = Z_u/m + q0, dw'/dv = Z_v/m - p0;
* inertia-coupling rate terms of the moment rows (kind ``rate``, need the inertias): from Euler's equations with
  L_g = (Iyy - Izz) q r + Ixz p q, M_g = (Izz - Ixx) p r + Ixz (r^2 - p^2), N_g = (Ixx - Iyy) p q - Ixz q r,
  dq'/dp = ((Izz - Ixx) r0 - 2 Ixz p0)/Iyy, dq'/dr = ((Izz - Ixx) p0 + 2 Ixz r0)/Iyy, and the p' and r' rows
  (Izz dL_g + Ixz dN_g)/Gamma, (Ixz dL_g + Ixx dN_g)/Gamma in the columns p, q, r, e.g.
  dp'/dr = (Izz (Iyy - Izz) - Ixz^2) q0/Gamma, dr'/dp = (Ixx (Ixx - Iyy) + Ixz^2) q0/Gamma.

A rate term shares its entry with an aerodynamic derivative, so the entry of a linearized model cannot be checked
against it from ``A`` alone; :func:`sanity_check` compares it only when the aerodynamic part of ``A`` is given
(``aerodynamic``, e.g. ``J^-1 D`` from directly differentiated forces and moments).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.3: the state
   order of eq. (3.8), the partition of eq. (3.9) and the general forms of eqs. (3.10)-(3.13), and the sanity check
   of the gravity and kinematic terms.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.states import LATERAL, LONGITUDINAL, RIGID_BODY_STATES
from analysis.helicopter.rigidbody import STRAIGHT_TERMS, straight_terms

__all__ = ["STATES", "LONGITUDINAL", "LATERAL", "Term", "SanityEntry", "SanityTable", "expected_terms",
           "sanity_check", "rigid_body_rates", "block_of", "entry_unit"]

#: State order of eq. (3.8) (:data:`analysis.base.states.RIGID_BODY_STATES`).
STATES = RIGID_BODY_STATES

_BLOCK_EQ = {("long", "long"): ("A_long", "eq. (3.10)"), ("long", "lat"): ("A_long/lat", "eq. (3.11)"),
             ("lat", "long"): ("A_lat/long", "eq. (3.12)"), ("lat", "lat"): ("A_lat", "eq. (3.13)")}


def block_of(row: str, col: str) -> tuple[str, str]:
    """Sub-matrix of eq. (3.9) holding entry (row, col), and the equation printing its general form.

    Parameters
    ----------
    row, col : str
        State names of eq. (3.8); a name outside :data:`~analysis.base.states.LONGITUDINAL` counts as lateral.

    Returns
    -------
    block, equation : str, str
        ``"A_long"``, ``"A_long/lat"``, ``"A_lat/long"`` or ``"A_lat"``, and ``"eq. (3.10)"`` .. ``"eq. (3.13)"``.
    """
    side = lambda s: "long" if s in LONGITUDINAL else "lat"  # noqa: E731
    return _BLOCK_EQ[(side(row), side(col))]


def entry_unit(row_unit: str, col_unit: str) -> str:
    """Unit of ``A[i, j]``: unit of the time derivative of state i per unit of state j (``ft/s^2/rad``).

    Parameters
    ----------
    row_unit, col_unit : str
        Units of state i and state j (``"ft/s"``, ``"rad"``, ``"rad/s"``).

    Returns
    -------
    str
        ``"-"`` when the rate of state i has the unit of state j, ``"1/s"`` when both states have one unit, else
        ``"<rate unit>/<col unit>"`` (the column unit in parentheses when it holds a ``/``).
    """
    rate = row_unit[:-2] + "/s^2" if row_unit.endswith("/s") else f"{row_unit}/s"
    if rate == col_unit:
        return "-"
    if row_unit == col_unit:
        return "1/s"
    if col_unit in ("", "-"):
        return rate
    return f"{rate}/({col_unit})" if "/" in col_unit else f"{rate}/{col_unit}"


@dataclass(frozen=True)
class Term:
    """One entry of A whose value (or dominant part) follows from the rigid-body equations.

    Attributes
    ----------
    row, col : str
        State names (eq. 3.8): the entry is d(row')/d(col).
    kind : str
        ``gravity``, ``kinematic`` (exact), ``velocity`` (dominant part of an entry that also holds an aerodynamic
        derivative), ``rate`` (a Coriolis or inertia-coupling term of a turning trim, also added to an aerodynamic
        derivative) or ``zero`` (structural zero).
    label : str
        The general form, e.g. ``-g cos(theta0)``.
    value : float
        Its value at the trim [unit of the entry].
    """

    row: str
    col: str
    kind: str
    label: str
    value: float

    @property
    def exact(self) -> bool:
        """Whether the entry must equal the value (gravity, kinematic, zero), not merely be dominated by it."""
        return self.kind != "velocity"


def expected_terms(theta0: float, phi0: float, U0: float, V0: float, W0: float, g: float, *,
                   include_zeros: bool = True, include_velocity: bool = True, p0: float = 0.0, q0: float = 0.0,
                   r0: float = 0.0, inertia: tuple[float, float, float, float] | None = None,
                   include_rates: bool = True) -> dict[tuple[str, str], Term]:
    """Gravity, kinematic and velocity terms of the 8x8 state matrix at a trim, straight or turning.

    With the default ``p0 = q0 = r0 = 0`` these are the general forms of eqs. (3.10)-(3.13) (straight flight).
    With trim rates (a steady turn) the same rigid-body equations give more entries (see the module docstring,
    "Trim with angular rates"): exact kinematic entries of the theta' and phi' rows in the attitude columns (which
    replace three structural zeros), and rate terms (kind ``rate``) added to an aerodynamic derivative: the
    Coriolis terms of the force rows and, when ``inertia`` is given, the inertia-coupling terms of the moment rows.

    Parameters
    ----------
    theta0, phi0 : float
        Trim pitch and roll attitudes [rad].
    U0, V0, W0 : float
        Trim velocities along body x, y, z [length/s, e.g. ft/s].
    g : float
        Acceleration of gravity [length/s^2, same length unit as U0].
    include_zeros : bool
        Include the structural zeros of the attitude columns and kinematic rows.
    include_velocity : bool
        Include the velocity terms (which an aerodynamic derivative adds to).
    p0, q0, r0 : float
        Trim body rates [rad/s] (default 0: straight flight, eqs. 3.10-3.13 exactly as printed).
    inertia : (Ixx, Iyy, Izz, Ixz), optional
        Moments and product of inertia [mass length^2] of the moment equations, for their inertia-coupling
        (gyroscopic) rate terms; without it those terms are left out (they vanish in straight flight).
    include_rates : bool
        Include the rate terms of the force and moment rows (kind ``rate``; only present when a rate is non-zero).

    Returns
    -------
    dict of (str, str) to Term
        ``{(row, col): Term}`` with state names of eq. (3.8); values in the entry's unit.
    """
    st, ct = np.sin(theta0), np.cos(theta0)
    sp, cp = np.sin(phi0), np.cos(phi0)
    tt = np.tan(theta0)
    terms = [Term(r, c, kind, form, v)
             for (r, c, kind, form), v in zip(STRAIGHT_TERMS, straight_terms(theta0, phi0, g))]
    turning = bool(p0 or q0 or r0)
    if turning:
        terms += [
            Term("theta", "phi", "kinematic", "-q0 sin(phi0) - r0 cos(phi0)", -q0 * sp - r0 * cp),
            Term("phi", "theta", "kinematic", "(q0 sin(phi0) + r0 cos(phi0)) / cos^2(theta0)",
                 (q0 * sp + r0 * cp) / ct**2),
            Term("phi", "phi", "kinematic", "(q0 cos(phi0) - r0 sin(phi0)) tan(theta0)", (q0 * cp - r0 * sp) * tt),
        ]
    if turning and include_rates:
        terms += [
            Term("u", "v", "rate", "X_v/m + r0", r0),
            Term("u", "w", "rate", "X_w/m - q0", -q0),
            Term("w", "u", "rate", "Z_u/m + q0", q0),
            Term("w", "v", "rate", "Z_v/m - p0", -p0),
            Term("v", "u", "rate", "Y_u/m - r0", -r0),
            Term("v", "w", "rate", "Y_w/m + p0", p0),
        ]
        if inertia is not None:
            Ixx, Iyy, Izz, Ixz = (float(a) for a in inertia)
            G = Ixx * Izz - Ixz**2
            # Gyroscopic parts of L and N (Euler's equations, -omega x I omega), differentiated in p, q, r:
            dL = {"p": Ixz * q0, "q": (Iyy - Izz) * r0 + Ixz * p0, "r": (Iyy - Izz) * q0}
            dN = {"p": (Ixx - Iyy) * q0, "q": (Ixx - Iyy) * p0 - Ixz * r0, "r": -Ixz * q0}
            terms += [
                Term("q", "p", "rate", "M_p/Iyy + ((Izz - Ixx) r0 - 2 Ixz p0)/Iyy",
                     ((Izz - Ixx) * r0 - 2 * Ixz * p0) / Iyy),
                Term("q", "r", "rate", "M_r/Iyy + ((Izz - Ixx) p0 + 2 Ixz r0)/Iyy",
                     ((Izz - Ixx) * p0 + 2 * Ixz * r0) / Iyy),
            ]
            forms_p = {"p": "Ixz q0 (Izz + Ixx - Iyy)/Gamma",
                       "q": "(Izz ((Iyy - Izz) r0 + Ixz p0) + Ixz ((Ixx - Iyy) p0 - Ixz r0))/Gamma",
                       "r": "(Izz (Iyy - Izz) - Ixz^2) q0/Gamma"}
            forms_r = {"p": "(Ixz^2 + Ixx (Ixx - Iyy)) q0/Gamma",
                       "q": "(Ixz ((Iyy - Izz) r0 + Ixz p0) + Ixx ((Ixx - Iyy) p0 - Ixz r0))/Gamma",
                       "r": "Ixz q0 (Iyy - Izz - Ixx)/Gamma"}
            for c in ("p", "q", "r"):
                terms.append(Term("p", c, "rate", f"(Izz L_{c} + Ixz N_{c})/Gamma + {forms_p[c]}",
                                  (Izz * dL[c] + Ixz * dN[c]) / G))
                terms.append(Term("r", c, "rate", f"(Ixz L_{c} + Ixx N_{c})/Gamma + {forms_r[c]}",
                                  (Ixz * dL[c] + Ixx * dN[c]) / G))
    if include_velocity:
        terms += [
            Term("u", "q", "velocity", "X_q/m - W0", -W0),
            Term("u", "r", "velocity", "X_r/m + V0", V0),
            Term("w", "q", "velocity", "Z_q/m + U0", U0),
            Term("w", "p", "velocity", "Z_p/m - V0", -V0),
            Term("v", "p", "velocity", "Y_p/m + W0", W0),
            Term("v", "r", "velocity", "Y_r/m - U0", -U0),
        ]
    if include_zeros:
        terms.append(Term("u", "phi", "zero", "0", 0.0))
        for r in ("q", "p", "r"):
            for c in ("theta", "phi"):
                terms.append(Term(r, c, "zero", "0", 0.0))
        # In a turn (theta, phi), (phi, theta) and (phi, phi) are kinematic entries, not zeros.
        nonzero = {("theta", "phi"), ("phi", "theta"), ("phi", "phi")} if turning else set()
        for c in ("u", "w", "theta", "v", "p", "phi"):
            if ("theta", c) not in nonzero:
                terms.append(Term("theta", c, "zero", "0", 0.0))
        for c in ("u", "w", "theta", "v", "phi"):
            if ("phi", c) not in nonzero:
                terms.append(Term("phi", c, "zero", "0", 0.0))
    return {(t.row, t.col): Term(t.row, t.col, t.kind, t.label, float(t.value)) for t in terms}


def rigid_body_rates(x, g: float, *, inertia: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 0.0)
                     ) -> np.ndarray:
    """Time derivative of the eq. (3.8) states under gravity and body-axis kinematics alone (no aerodynamics).

    The nonlinear model behind :func:`expected_terms`: its Jacobian at any trim holds exactly the gravity,
    kinematic, velocity and (with rates) rate terms, and zero elsewhere.

    Parameters
    ----------
    x : array_like, shape (8,)
        ``[u, w, q, theta, v, p, r, phi]`` [length/s, length/s, rad/s, rad, length/s, rad/s, rad/s, rad].
    g : float
        Acceleration of gravity [length/s^2].
    inertia : (Ixx, Iyy, Izz, Ixz)
        Moments and product of inertia [mass length^2] for the gyroscopic terms of the moment equations
        (they are quadratic in the rates, so they enter A only at a trim with rotation).

    Returns
    -------
    ndarray, shape (8,)
        ``[u', w', q', theta', v', p', r', phi']`` [length/s^2, length/s^2, rad/s^2, rad/s, length/s^2, rad/s^2,
        rad/s^2, rad/s].
    """
    u, w, q, th, v, p, r, ph = np.asarray(x, dtype=float)
    Ixx, Iyy, Izz, Ixz = inertia
    gam = Ixx * Izz - Ixz**2
    # Euler's equations with zero applied moment: I omega' = -omega x (I omega).
    Lg = -(Izz - Iyy) * q * r + Ixz * p * q
    Mg = -(Ixx - Izz) * p * r - Ixz * (p**2 - r**2)
    Ng = -(Iyy - Ixx) * p * q - Ixz * q * r
    return np.array([
        r * v - q * w - g * np.sin(th),
        q * u - p * v + g * np.cos(ph) * np.cos(th),
        Mg / Iyy,
        q * np.cos(ph) - r * np.sin(ph),
        p * w - r * u + g * np.sin(ph) * np.cos(th),
        (Izz * Lg + Ixz * Ng) / gam,
        (Ixz * Lg + Ixx * Ng) / gam,
        p + (q * np.sin(ph) + r * np.cos(ph)) * np.tan(th),
    ])


@dataclass
class SanityEntry:
    """One compared entry of A.

    Attributes
    ----------
    label : str
        General form (``-g cos(theta0)``).
    kind : str
        ``gravity``, ``kinematic``, ``velocity``, ``rate`` or ``zero`` (see :class:`Term`).
    row, col : str
        State names.
    i, j : int
        0-based indices in the given state list; :attr:`position` is the 1-based ``(i+1, j+1)`` of the text.
    block, equation : str
        Sub-matrix of eq. (3.9) and the equation printing its general form.
    expected, actual, difference : float
        Expected value, the matrix entry, and ``actual - expected`` [unit].
    tolerance : float
        Allowed ``|difference|`` [unit]. For a velocity term compared without ``aerodynamic`` it is
        ``dominance * |expected|``.
    holds : bool
        ``|difference| <= tolerance``.
    unit : str
        Unit of the entry (:func:`entry_unit`), ``""`` when the state units were not given.
    """

    label: str
    kind: str
    row: str
    col: str
    i: int
    j: int
    block: str
    equation: str
    expected: float
    actual: float
    difference: float
    tolerance: float
    holds: bool
    unit: str = ""

    @property
    def position(self) -> tuple[int, int]:
        return (self.i + 1, self.j + 1)


@dataclass
class SanityTable:
    """Expected against actual gravity/kinematic entries of a state matrix (the result of :func:`sanity_check`).

    Indexing by state names ``("u", "theta")`` or by 1-based position ``(1, 4)`` gives that :class:`SanityEntry`.

    Parameters
    ----------
    entries : list of SanityEntry
        The compared entries.
    """

    entries: list

    COLUMNS = ["entry", "block", "kind", "general form", "expected [unit]", "actual [unit]", "difference [unit]",
               "tolerance [unit]", "unit", "holds"]

    def __iter__(self):
        return iter(self.entries)

    def __len__(self) -> int:
        return len(self.entries)

    def __getitem__(self, key) -> SanityEntry:
        """An entry by state names ``("u", "theta")`` or by its 1-based position ``(1, 4)``."""
        for e in self.entries:
            if key == (e.row, e.col) or key == e.position:
                return e
        raise KeyError(f"no entry {key!r} in the sanity table")

    @property
    def all_hold(self) -> bool:
        return all(e.holds for e in self.entries)

    def failures(self) -> list:
        """Entries that do not hold.

        Returns
        -------
        list of SanityEntry
            In the table's order.
        """
        return [e for e in self.entries if not e.holds]

    def select(self, *kinds: str) -> "SanityTable":
        """The entries of the given kinds.

        Parameters
        ----------
        *kinds : str
            ``"gravity"``, ``"kinematic"``, ``"velocity"``, ``"rate"``, ``"zero"``.

        Returns
        -------
        SanityTable
            A new table of those entries, in this table's order.
        """
        return SanityTable([e for e in self.entries if e.kind in kinds])

    def rows(self) -> list[list]:
        """Rows for ``display.table`` with :attr:`COLUMNS`.

        Returns
        -------
        list of list
            Per entry: ``"(i,j) drow/dcol"``, block, kind, general form, expected, actual, difference and tolerance
            [unit of the entry], the unit, and ``"yes"`` or ``"NO"``.
        """
        return [[f"({e.i + 1},{e.j + 1}) d{e.row}/d{e.col}", e.block, e.kind, e.label, e.expected, e.actual,
                 e.difference, e.tolerance, e.unit, "yes" if e.holds else "NO"] for e in self.entries]

    def records(self, columns: Sequence[str] | None = None) -> list[dict]:
        """The rows as records keyed by column name.

        Parameters
        ----------
        columns : sequence of str, optional
            The columns to keep, in this order (names from :attr:`COLUMNS`); all by default.

        Returns
        -------
        list of dict
            One record per entry, ``{column: value}``.
        """
        keep = list(columns) if columns is not None else self.COLUMNS
        return [{c: full[c] for c in keep} for full in (dict(zip(self.COLUMNS, r)) for r in self.rows())]

    def named_rows(self, columns: Sequence[str]) -> list[list]:
        """Rows of the named columns only, in the order given (names from :attr:`COLUMNS`).

        Parameters
        ----------
        columns : sequence of str
            The columns to keep, in this order.

        Returns
        -------
        list of list
            One row per entry.
        """
        return [[rec[c] for c in columns] for rec in self.records(columns)]


def _propagated(theta0, phi0, U0, V0, W0, g, key, dtheta0, dphi0, dg, rates=(0.0, 0.0, 0.0),
                inertia=None) -> float:
    """|d term/d theta0| dtheta0 + |d term/d phi0| dphi0 + |d term/d g| dg, by central differences."""
    if not (dtheta0 or dphi0 or dg):
        return 0.0
    p0, q0, r0 = rates
    f = lambda th, ph, gg: expected_terms(th, ph, U0, V0, W0, gg, p0=p0, q0=q0, r0=r0,  # noqa: E731
                                          inertia=inertia)[key].value
    h = 1e-6
    out = 0.0
    if dtheta0:
        out += abs((f(theta0 + h, phi0, g) - f(theta0 - h, phi0, g)) / (2 * h)) * dtheta0
    if dphi0:
        out += abs((f(theta0, phi0 + h, g) - f(theta0, phi0 - h, g)) / (2 * h)) * dphi0
    if dg:
        out += abs(f(theta0, phi0, g + 1.0) - f(theta0, phi0, g - 1.0)) / 2.0 * dg  # linear in g
    return out


def sanity_check(A, states: Sequence[str], theta0: float, phi0: float, U0: float, V0: float, W0: float,
                 g: float, *, atol: float = 0.0, rtol: float = 0.0, dtheta0: float = 0.0, dphi0: float = 0.0,
                 dg: float = 0.0, zero_atol: float | None = None, dominance: float = 0.5,
                 include_zeros: bool = False, include_velocity: bool = True,
                 state_units: Sequence[str] | None = None, p0: float = 0.0, q0: float = 0.0, r0: float = 0.0,
                 inertia: tuple[float, float, float, float] | None = None, include_rates: bool = True,
                 aerodynamic=None) -> SanityTable:
    """Compare the gravity and kinematic entries of ``A`` with their values from the trim (eqs. 3.10-3.13).

    With trim rates ``p0, q0, r0`` (a steady turn) the expected terms are those of the turning trim
    (:func:`expected_terms`): the rate-dependent kinematic entries are compared as exact entries; the rate terms
    of the force and moment rows (kind ``rate``) only when ``aerodynamic`` is given.

    Works on the 8-state model of eq. (3.8) and on any subset of its states (e.g. ``[u, w, q, theta]`` or
    ``[u, q, theta]``): only entries whose row and column states are both present are compared. States with other
    names (rotor states, psi) are ignored.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [the model's units: 1/s, length/s^2/rad ...].
    states : sequence of str
        Names of its states (symbols of eq. 3.8).
    theta0, phi0 : float
        Trim pitch and roll attitudes [rad].
    U0, V0, W0 : float
        Trim body velocities [length/s].
    g : float
        Acceleration of gravity [length/s^2] (explicit: no default, the source's own value may differ from
        standard gravity).
    atol, rtol : float
        Tolerance of exact (gravity, kinematic) entries: ``atol + rtol * |expected|`` [unit of the entry], e.g. half
        a unit in the last printed digit, or the accuracy of a numerical linearization. ``atol`` may also be an
        array of A's shape: the accuracy of each entry.
    dtheta0, dphi0, dg : float
        Uncertainty of the trim attitudes [rad] and of g [length/s^2] (e.g. their rounding in a publication),
        propagated to each exact entry to first order and added to its tolerance.
    zero_atol : float, optional
        Absolute tolerance of the structural zeros [unit of the entry] (default ``atol``).
    dominance : float
        A velocity term dominates its entry when the aerodynamic remainder ``|actual - expected|`` is at most
        ``dominance * |expected|`` [-] (default 0.5: the velocity term is at least twice the remainder). Velocity
        terms whose velocity is zero are left out (there is nothing to dominate).
    include_zeros, include_velocity : bool
        Also compare the structural zeros / the velocity terms.
    state_units : sequence of str, optional
        Units of the states, to label each entry's unit.
    p0, q0, r0 : float
        Trim body rates [rad/s] (default 0: straight flight, the printed forms).
    inertia : (Ixx, Iyy, Izz, Ixz), optional
        Inertias [mass length^2] for the inertia-coupling rate terms of the moment rows.
    include_rates : bool
        Also compare the rate terms (needs ``aerodynamic``; ignored without it).
    aerodynamic : array_like, shape (n, n), optional
        The aerodynamic part of ``A`` (``J^-1 D``, obtained independently of ``A``) [units of A]. When given,
        velocity and rate
        entries are compared *exactly*: ``A - aerodynamic`` against the term, tolerance as for gravity entries.
        Without it, rate terms are left out (their entry also holds an aerodynamic derivative of unknown size).

    Returns
    -------
    SanityTable
        Entries in the order: gravity, kinematic, velocity, rate, zeros.

    Raises
    ------
    ValueError
        When A's shape does not match the states, a trim value or rate is not finite, an attitude is beyond
        pi/2 (theta0) or pi (phi0) (degrees given for radians), the units, ``atol`` or ``aerodynamic`` do not
        match, or ``dominance`` is not positive.
    """

    A = np.asarray(A, dtype=float)
    states = list(states)
    if A.ndim != 2 or A.shape != (len(states), len(states)):
        raise ValueError(f"A has shape {A.shape} but {len(states)} state names were given")
    if not np.all(np.isfinite([theta0, phi0, U0, V0, W0, g])):
        raise ValueError("trim values must be finite")
    if abs(theta0) > np.pi / 2 or abs(phi0) > np.pi:
        raise ValueError(f"trim attitudes must be in radians, got theta0={theta0!r}, phi0={phi0!r}")
    if state_units is not None and len(state_units) != len(states):
        raise ValueError(f"{len(state_units)} units for {len(states)} states")
    if dominance <= 0:
        raise ValueError("dominance must be positive")
    if not np.all(np.isfinite([p0, q0, r0])):
        raise ValueError("trim rates must be finite")
    aero = None
    if aerodynamic is not None:
        aero = np.asarray(aerodynamic, dtype=float)
        if aero.shape != A.shape:
            raise ValueError(f"aerodynamic has shape {aero.shape}, A has {A.shape}")
    atol_of = (lambda i, j: float(atol[i, j])) if np.ndim(atol) == 2 else (lambda i, j: float(atol))  # noqa: E731
    if np.ndim(atol) == 2 and np.shape(atol) != A.shape:
        raise ValueError(f"atol has shape {np.shape(atol)}, A has {A.shape}")
    zero_of = atol_of if zero_atol is None else (lambda i, j: float(zero_atol))  # noqa: E731
    terms = expected_terms(theta0, phi0, U0, V0, W0, g, include_zeros=include_zeros,
                           include_velocity=include_velocity, p0=p0, q0=q0, r0=r0, inertia=inertia,
                           include_rates=include_rates and aero is not None)
    order = {"gravity": 0, "kinematic": 1, "velocity": 2, "rate": 3, "zero": 4}
    entries = []
    for (r, c), t in sorted(terms.items(), key=lambda kv: order[kv[1].kind]):
        if r not in states or c not in states:
            continue
        if t.kind in ("velocity", "rate") and t.value == 0.0 and aero is None:
            continue
        i, j = states.index(r), states.index(c)
        actual = float(A[i, j])
        if aero is not None and t.kind in ("velocity", "rate"):
            actual -= float(aero[i, j])  # the rigid-body part of the entry
        diff = actual - t.value
        if t.kind == "velocity" and aero is None:
            tol = dominance * abs(t.value)
        elif t.kind == "zero":
            tol = zero_of(i, j)
        else:
            tol = atol_of(i, j) + rtol * abs(t.value) + _propagated(theta0, phi0, U0, V0, W0, g, (r, c),
                                                           dtheta0, dphi0, dg, (p0, q0, r0), inertia)
        block, eq = block_of(r, c)
        unit = entry_unit(state_units[i], state_units[j]) if state_units is not None else ""
        entries.append(SanityEntry(label=t.label, kind=t.kind, row=r, col=c, i=i, j=j, block=block, equation=eq,
                                   expected=t.value, actual=actual, difference=diff, tolerance=float(tol),
                                   holds=bool(abs(diff) <= tol), unit=unit))
    return SanityTable(entries)
