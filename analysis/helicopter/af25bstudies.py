"""The AF25B chapter's studies as records: the trim, the extraction's readings, the quoted terms, the Mw sweep."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from analysis.base import units
from analysis.base.checks import CheckLog
from analysis.helicopter.derivatives import drag_damping_estimate, mass_for_drag_damping
from analysis.helicopter.kinematics import climb_rate, climb_rate_tolerance
from analysis.helicopter.matrixterms import rigid_body_jacobian
from analysis.helicopter.sanity import STATES, SanityTable, expected_terms, sanity_check
from analysis.io import load_linear_model, load_toml, matrix_field, published_values
from analysis.numerics.matrixstudy import closest_to_axis, column_of, neutral_entry, with_entries
from analysis.numerics.modes import modal_analysis, track_eigenvalues

__all__ = ["AF25BData", "load_af25b", "AF25BTrim", "af25b_trim", "extraction_readings", "AF25BDerivatives",
           "af25b_derivatives", "quoted_sanity", "log_velocity_items", "log_lateral_velocity_checks", "ModeLayout",
           "mode_layout", "log_gravity_checks", "log_kinematic_checks", "FuselageEstimate", "fuselage_estimate",
           "PhugoidSweep", "phugoid_sweep"]


@dataclass(frozen=True)
class AF25BData:
    """The AF25B data file: the model through the shared loader, the raw extraction and the text's values.

    Attributes
    ----------
    model : analysis.io.LinearModel
        The A-only model (:func:`analysis.io.load_linear_model`, as the generic review reads it).
    A : numpy.ndarray
        Its 8 x 8 state matrix, equal to the file's ``model.A`` [ft-based units].
    E : numpy.ndarray
        The 16 x 4 extraction of eq. (3.28) as printed [ft-based units].
    values : dict
        The text's published values (:func:`analysis.io.published_values`).
    states, state_units : list of str
        The file's states, in :data:`analysis.helicopter.sanity.STATES` order, and their units.
    index : dict
        State -> row/column [-].
    """

    model: object
    A: np.ndarray
    E: np.ndarray
    values: dict
    states: list
    state_units: list
    index: dict


def load_af25b(name: str = "af25b_40kt") -> AF25BData:
    """Read the AF25B file once, as the model and as raw tables, and check that the two agree.

    Parameters
    ----------
    name : str
        The data file's name.

    Returns
    -------
    AF25BData
        The model, the extraction, the values and the state index.

    Raises
    ------
    ValueError
        When the model's matrix differs from the file's ``model.A`` or the states are not in the order of
        :data:`analysis.helicopter.sanity.STATES`.
    """
    data = load_toml(name)
    file = data["__file__"]
    states, state_units = data["model"]["states"], data["model"]["state_units"]
    model = load_linear_model(name)
    if not np.array_equal(model.A, matrix_field(data["model"]["A"], file, "model.A.", (8, 8))):
        raise ValueError(f"{file}: the loaded model's A differs from model.A")
    if list(states) != list(STATES):
        raise ValueError(f"{file}: states {list(states)} are not in the order {list(STATES)}")
    return AF25BData(model, model.A, matrix_field(data["extraction"], file, "extraction.", (16, 4)),
                     published_values(data, file), states, state_units, {s: k for k, s in enumerate(states)})


@dataclass(frozen=True)
class AF25BTrim:
    """The trim of eq. (3.28) as the text prints it, with the rounding of its attitudes.

    Attributes
    ----------
    theta0, phi0 : float
        Pitch and roll attitudes [rad].
    U0, V0, W0 : float
        Body velocities [ft/s]; ``V0`` is not published and taken 0 (no sideslip).
    g : float
        The book's acceleration of gravity [ft/s^2].
    d_theta0, d_phi0 : float
        Half a unit in the last printed digit of the attitudes [rad].
    half_ulp : float
        Half a unit in the last printed digit of the matrix entries [unit of entry].
    """

    theta0: float
    phi0: float
    U0: float
    V0: float
    W0: float
    g: float
    d_theta0: float
    d_phi0: float
    half_ulp: float

    @property
    def airspeed(self) -> float:
        """``sqrt(U0^2 + V0^2 + W0^2)`` [ft/s]."""
        return float(np.sqrt(self.U0**2 + self.V0**2 + self.W0**2))

    @property
    def climb_rate(self) -> float:
        """Vertical speed in earth axes, :func:`analysis.helicopter.kinematics.climb_rate` [ft/s]."""
        return climb_rate(self.U0, self.V0, self.W0, self.theta0, self.phi0)

    @property
    def climb_rate_tolerance(self) -> float:
        """How much the climb rate can change within the attitudes' rounding [ft/s]."""
        return climb_rate_tolerance(self.U0, self.V0, self.W0, self.theta0, self.phi0, self.d_theta0, self.d_phi0)

    @property
    def alpha_deg(self) -> float:
        """The angle of attack ``arctan(W0/U0)`` [deg]."""
        return float(np.degrees(np.arctan2(self.W0, self.U0)))

    def implied_gravity(self, A_14: float) -> tuple[float, float]:
        """The gravity entry (1,4) implies, ``g = -A_14 / cos(theta0)`` (eq. 3.10), and its tolerance.

        Parameters
        ----------
        A_14 : float
            Entry (1,4) of the state matrix [ft/s^2/rad].

        Returns
        -------
        g : float
            The implied gravity [ft/s^2].
        tol : float
            ``abs(g tan(theta0)) d_theta0 + half_ulp / cos(theta0)``: the attitude's and the entry's rounding [ft/s^2].
        """
        g = -A_14 / np.cos(self.theta0)
        return g, abs(g * np.tan(self.theta0)) * self.d_theta0 + self.half_ulp / np.cos(self.theta0)

    def row2_reading(self) -> tuple[float, float]:
        """Row 2 of eq. (3.10) read literally and as four cells: what entry (2,3) gains, what (2,4) should be.

        Returns
        -------
        literal : float
            ``U0 - g cos(phi0) sin(theta0)``: all of the third printed cell in entry (2,3) [ft/s].
        expected : float
            ``-g cos(phi0) sin(theta0)``, the gravity term of entry (2,4) [ft/s^2].
        """
        return (self.U0 - self.g * np.cos(self.phi0) * np.sin(self.theta0),
                -self.g * np.cos(self.phi0) * np.sin(self.theta0))

    def closed_forms(self, index: Mapping[str, int], inertia=(1.0, 3.0, 3.5, 0.1)) -> tuple[np.ndarray, np.ndarray]:
        """The closed-form gravity, kinematic and velocity terms (zeros too) against a numerical Jacobian.

        The Jacobian is that of the rigid-body equations of eq. (3.8) without aerodynamics at this trim
        (:func:`analysis.helicopter.matrixterms.rigid_body_jacobian`); the inertias are arbitrary, the gyroscopic
        terms being products of rates that vanish at a trim without rotation.

        Parameters
        ----------
        index : mapping
            State -> row/column of the 8 x 8 matrix [-].
        inertia : tuple of float
            ``(Ixx, Iyy, Izz, Ixz)`` [slug ft^2].

        Returns
        -------
        derived, numeric : numpy.ndarray
            The terms of :func:`analysis.helicopter.sanity.expected_terms` and the same entries of the Jacobian
            [unit of entry].
        """
        x_trim = np.array([self.U0, self.W0, 0.0, self.theta0, self.V0, 0.0, 0.0, self.phi0])
        J_rb = rigid_body_jacobian(x_trim, self.g, inertia=inertia)
        terms = expected_terms(self.theta0, self.phi0, self.U0, self.V0, self.W0, self.g, include_zeros=True)
        return (np.array([terms[(r, c)].value for (r, c) in terms]),
                np.array([J_rb[index[r], index[c]] for (r, c) in terms]))

    def sanity(self, A, states: Sequence[str], *, g: float | None = None, rounding: bool = True,
               **kwargs) -> SanityTable:
        """:func:`analysis.helicopter.sanity.sanity_check` of ``A`` at this trim, print rounding as ``atol``.

        Parameters
        ----------
        A : array_like
            8 x 8 state matrix [ft-based units].
        states : sequence of str
            Its states.
        g : float, optional
            Gravity instead of the book's [ft/s^2].
        rounding : bool
            Propagate the rounding of the attitudes (``dtheta0``, ``dphi0``).
        **kwargs : dict
            Further options of ``sanity_check`` (``include_zeros``, ``include_velocity``, ``state_units``).

        Returns
        -------
        analysis.helicopter.sanity.SanityTable
            The entries checked.
        """
        if rounding:
            kwargs = dict(dtheta0=self.d_theta0, dphi0=self.d_phi0, **kwargs)
        return sanity_check(A, states, self.theta0, self.phi0, self.U0, self.V0, self.W0,
                            self.g if g is None else g, atol=self.half_ulp, **kwargs)


def af25b_trim(values: Mapping, d_theta0_deg: float, d_phi0_deg: float, half_ulp: float) -> AF25BTrim:
    """The trim from the published values (``theta0``, ``phi0`` [deg], ``U0``, ``W0`` [ft/s], ``g_text``).

    Parameters
    ----------
    values : mapping
        Name -> published value (``.value``), as :func:`analysis.io.published_values` gives them.
    d_theta0_deg, d_phi0_deg : float
        Half a unit in the last printed digit of the attitudes [deg].
    half_ulp : float
        Half a unit in the last printed digit of the matrix [unit of entry].

    Returns
    -------
    AF25BTrim
        The trim, ``V0 = 0``.
    """
    return AF25BTrim(np.radians(values["theta0"].value), np.radians(values["phi0"].value), values["U0"].value, 0.0,
                     values["W0"].value, values["g_text"].value, np.radians(d_theta0_deg), np.radians(d_phi0_deg),
                     half_ulp)


def extraction_readings(E) -> tuple[np.ndarray, np.ndarray]:
    """The two readings of the 16 x 4 extraction of eq. (3.28) as an 8 x 8 matrix.

    Parameters
    ----------
    E : array_like
        The extraction, 16 rows of 4 [ft-based units].

    Returns
    -------
    column_block : numpy.ndarray
        Rows 1-8 as columns 1-4 and rows 9-16 as columns 5-8, ``[E[:8], E[8:]]``.
    row_pair : numpy.ndarray
        Each pair of rows as one row of the matrix.
    """
    E = np.asarray(E)
    return np.hstack([E[:8], E[8:]]), np.vstack([np.concatenate([E[2 * k], E[2 * k + 1]]) for k in range(8)])


@dataclass(frozen=True)
class AF25BDerivatives:
    """The stability derivatives Sect. 3.6 discusses, as entries of eq. (3.28).

    Attributes
    ----------
    Xu, Zw, Mq, Lp : float
        Drag, heave, pitch and roll damping, entries (u, u), (w, w), (q, q), (p, p) [1/s].
    Mu, Mw : float
        Speed and angle-of-attack stability, entries (q, u), (q, w) [rad/(ft s)].
    Mp, Lq : float
        Cross-coupling, entries (q, p), (p, q) [1/s].
    Lv, Nv : float
        Dihedral effect and weathercock stability, entries (p, v), (r, v) [rad/(ft s)].
    """

    Xu: float
    Zw: float
    Mu: float
    Mw: float
    Mq: float
    Lp: float
    Mp: float
    Lq: float
    Lv: float
    Nv: float

    @property
    def lp_over_mq(self) -> float:
        """``abs(Lp) / abs(Mq)`` [-]."""
        return abs(self.Lp) / abs(self.Mq)


def af25b_derivatives(A, index: Mapping[str, int]) -> AF25BDerivatives:
    """Read the derivatives of :class:`AF25BDerivatives` off the state matrix, ``A[index[row], index[col]]``.

    Parameters
    ----------
    A : array_like
        The 8 x 8 state matrix of eq. (3.28) [ft-based units].
    index : mapping
        State -> row/column [-].

    Returns
    -------
    AF25BDerivatives
        The entries, unchanged.
    """
    A = np.asarray(A)
    rows = {"Xu": ("u", "u"), "Zw": ("w", "w"), "Mu": ("q", "u"), "Mw": ("q", "w"), "Mq": ("q", "q"),
            "Lp": ("p", "p"), "Mp": ("q", "p"), "Lq": ("p", "q"), "Lv": ("p", "v"), "Nv": ("r", "v")}
    return AF25BDerivatives(**{k: A[index[r], index[c]] for k, (r, c) in rows.items()})


def quoted_sanity(trim: AF25BTrim, states: Sequence[str], index: Mapping[str, int], values: Mapping,
                  entries: Sequence[tuple]) -> SanityTable:
    """The text's quoted values of some terms, in an otherwise zero matrix, against the trim's expected terms.

    Parameters
    ----------
    trim : AF25BTrim
        The trim.
    states : sequence of str
        The states.
    index : mapping
        State -> row/column [-].
    values : mapping
        The published values; ``entries`` name them.
    entries : sequence of (str, str, str)
        ``(row state, column state, key of the quoted value)``.

    Returns
    -------
    analysis.helicopter.sanity.SanityTable
        Gravity and kinematic terms (no velocity terms), same tolerances as the matrix's.
    """
    A_text = np.zeros((8, 8))
    for r, c, key in entries:
        A_text[index[r], index[c]] = values[key].value
    return trim.sanity(A_text, states, include_velocity=False)


def log_velocity_items(log: CheckLog, sanity: SanityTable, items: Sequence[tuple]) -> None:
    """Log the share of a velocity term in its entry (Sect. 3.6 items 2 and 5), at least two thirds.

    The checks ``item<n>_<row><col>_dominated``.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    sanity : analysis.helicopter.sanity.SanityTable
        The matrix's sanity check.
    items : sequence of (int, (str, str), str)
        Item number, entry ``(row, column)`` and the velocity's name (``"-W0"``).
    """
    for item, key, name in items:
        e = sanity[key]
        sh = e.expected / e.actual
        log.property(f"item{item}_{key[0]}{key[1]}_dominated",
                     f"share of entry ({e.i + 1},{e.j + 1}) = {e.actual:.4f} ft/s^2/(rad/s) due to {name} = "
                     f"{e.expected:.4f} ft/s [-]", sh, e.holds, ">= 2/3 (remainder at most half the velocity term)",
                     source=f"Sect. 3.6 item {item}", unit="-")


def log_lateral_velocity_checks(log: CheckLog, sanity: SanityTable,
                                entries: Sequence[tuple] = (("v", "p"), ("v", "r"))) -> None:
    """Log ``velocity_<row><col>_dominated``: the velocity term's share of each lateral entry, at least two thirds.

    The share is ``expected / actual`` of the sanity table's velocity entries, in the table's order.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    sanity : analysis.helicopter.sanity.SanityTable
        The matrix's sanity check.
    entries : sequence of (str, str)
        The ``(row, column)`` entries checked.
    """
    for e in sanity.select("velocity"):
        if (e.row, e.col) in tuple(entries):
            log.property(f"velocity_{e.row}{e.col}_dominated", f"share of entry ({e.i + 1},{e.j + 1}) due to "
                         f"{e.label.split()[-1]} [-]", e.expected / e.actual, e.holds, ">= 2/3",
                         source=f"{e.equation} (velocity term)", unit="-")


def log_gravity_checks(log: CheckLog, sanity: SanityTable, quoted: SanityTable, values: Mapping,
                       entries: Sequence[tuple], trim: AF25BTrim, entry_u_theta: float) -> None:
    """Log the gravity terms of eq. (3.28) and the text's quoted values against ``-g cos`` and ``-g sin`` forms.

    First ``item3_matrix_<i>_<j>`` for every entry, then ``item3_text_<i>_<j>``; the quoted (1,4) that does not
    hold gets the erratum: the attitude or the gravity it would need.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    sanity, quoted : analysis.helicopter.sanity.SanityTable
        The matrix's and the quoted values' sanity checks.
    values : mapping
        The published values (their ``source``).
    entries : sequence of (str, str, str)
        ``(row state, column state, key of the quoted value)``.
    trim : AF25BTrim
        The trim (``theta0`` [rad], ``g`` [ft/s^2]).
    entry_u_theta : float
        Entry (1,4) of the matrix [ft/s^2/rad].
    """
    for r, c, key in entries:
        e = sanity[(r, c)]
        log.compare(f"item3_matrix_{e.i + 1}_{e.j + 1}", f"entry ({e.i + 1},{e.j + 1}) of eq. (3.28) against "
                    f"{e.label} [ft/s^2/rad]", e.actual, e.expected, source=f"{e.equation}; eq. (3.28)",
                    unit="ft/s^2/rad", atol=e.tolerance)
    for r, c, key in entries:
        e = quoted[(r, c)]
        err = None
        if not e.holds and (r, c) == ("u", "theta"):
            th_needed = np.degrees(np.arccos(-e.actual / trim.g))
            g_needed = -e.actual / np.cos(trim.theta0)
            th0, g = f"{np.degrees(trim.theta0):g}", f"{trim.g:g}"  # as printed in the data file [deg], [ft/s^2]
            err = (f"The text's calculated -g cos(theta0) = {e.actual} does not follow from theta0 = {th0} deg: "
                   f"-{g} * cos({th0} deg) = {e.expected:.4f} ft/s^2 (and -{units.G0_FT:.4f} * cos({th0} deg) = "
                   f"{-units.G0_FT * np.cos(trim.theta0):.4f} with standard gravity); the difference "
                   f"{e.difference:+.4f} exceeds the {e.tolerance:.4f} allowed by the rounding of theta0. It would "
                   f"need |theta0| = {th_needed:.3f} deg at g = {g}, or g = {g_needed:.3f} ft/s^2 at {th0} deg. The "
                   f"matrix entry itself ({entry_u_theta}) agrees with -{g} cos(theta0); the other four "
                   f"quoted values agree with g = {g}, so this one is a slip in the text.")
        log.compare(f"item3_text_{e.i + 1}_{e.j + 1}", f"text's calculated {e.label} for entry ({e.i + 1},{e.j + 1}) "
                    f"[ft/s^2/rad]", e.actual, e.expected, source=values[key].source, unit="ft/s^2/rad",
                    atol=e.tolerance, erratum=err)


def log_kinematic_checks(log: CheckLog, sanity: SanityTable, quoted: SanityTable, values: Mapping,
                         entries: Sequence[tuple]) -> None:
    """Log the kinematic terms of rows 4 and 8 (Sect. 3.6 item 10): the matrix's, then the text's, per entry.

    The checks ``item10_matrix_<i>_<j>`` and ``item10_text_<i>_<j>`` alternating, then ``item10_matrix_8_6``
    (entry (8,6) against 1).

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    sanity, quoted : analysis.helicopter.sanity.SanityTable
        The matrix's and the quoted values' sanity checks.
    values : mapping
        The published values (their ``source``).
    entries : sequence of (str, str, str)
        ``(row state, column state, key of the quoted value)``.
    """
    for r, c, key in entries:
        e = sanity[(r, c)]
        log.compare(f"item10_matrix_{e.i + 1}_{e.j + 1}", f"entry ({e.i + 1},{e.j + 1}) of eq. (3.28) against "
                    f"{e.label} [-]", e.actual, e.expected, source=f"{e.equation}; eq. (3.28)", unit="-",
                    atol=e.tolerance)
        q_ = quoted[(r, c)]
        log.compare(f"item10_text_{e.i + 1}_{e.j + 1}", f"text's calculated {e.label} for entry ({e.i + 1},{e.j + 1}) "
                    "[-]", q_.actual, q_.expected, source=values[key].source, unit="-", atol=q_.tolerance)
    e86 = sanity[("phi", "p")]
    log.compare("item10_matrix_8_6", "entry (8,6) of eq. (3.28) against 1 [-]", e86.actual, e86.expected,
                source=f"{e86.equation}; eq. (3.28)", unit="-", atol=e86.tolerance)


@dataclass(frozen=True)
class FuselageEstimate:
    """Eq. (3.20)'s fuselage drag damping ``Xu/m = -rho U0 S_ref / m`` and what the printed value would need.

    Attributes
    ----------
    rho : float
        Air density [slug/ft^3].
    U0, airspeed : float
        Trim velocity along x and the airspeed [ft/s].
    S_ref : float
        Reference area [ft^2].
    m_slug : float
        The mass [slug].
    Xu, Xu_airspeed : float
        The estimate with ``U0`` and with the airspeed [1/s].
    m_needed : float
        The mass that gives the printed estimate with ``U0`` [kg].
    U_needed : float
        The speed that gives it with the stated mass [ft/s].
    """

    rho: float
    U0: float
    airspeed: float
    S_ref: float
    m_slug: float
    Xu: float
    Xu_airspeed: float
    m_needed: float
    U_needed: float


def fuselage_estimate(U0: float, airspeed: float, S_ref: float, mass_kg: float, printed: float) -> FuselageEstimate:
    """Eq. (3.20) with ISA sea-level density, the mass converted to slugs, and the inverse for the printed value.

    Parameters
    ----------
    U0, airspeed : float
        Trim velocity along x and the airspeed [ft/s].
    S_ref : float
        Reference area [ft^2].
    mass_kg : float
        The mass [kg].
    printed : float
        The text's estimate [1/s].

    Returns
    -------
    FuselageEstimate
        The estimates and the mass or speed the printed value would need.
    """
    rho = units.RHO0_SLUG_FT3
    m_slug = units.kg_to_slug(mass_kg)
    return FuselageEstimate(rho, U0, airspeed, S_ref, m_slug, drag_damping_estimate(rho, U0, S_ref, m_slug),
                            drag_damping_estimate(rho, airspeed, S_ref, m_slug),
                            units.slug_to_kg(mass_for_drag_damping(printed, rho, U0, S_ref)),
                            -printed * m_slug / (rho * S_ref))


@dataclass(frozen=True)
class PhugoidSweep:
    """The eigenvalues of eq. (3.28) tracked while ``Mw`` (entry (3,2)) goes from 0 to a multiple of its value.

    Attributes
    ----------
    A : numpy.ndarray
        The published matrix [ft-based units].
    entry : tuple of int
        The entry varied, 0-based [-].
    grid : numpy.ndarray
        Its values, the published one included [rad/(ft s)].
    k0 : int
        The step of the published value [-].
    tracks : numpy.ndarray
        Eigenvalues per step, one branch per column [1/s].
    named : numpy.ndarray
        The eigenvalue named phugoid by :func:`analysis.numerics.modes.modal_analysis` at every step [1/s].
    critical : float
        The value at which the phugoid becomes neutrally stable [rad/(ft s)].
    phugoid : complex
        The published phugoid eigenvalue [1/s].
    """

    A: np.ndarray
    entry: tuple
    grid: np.ndarray
    k0: int
    tracks: np.ndarray
    named: np.ndarray
    critical: float
    phugoid: complex

    def branch(self, s: complex) -> int:
        """The branch that holds an eigenvalue at the published step.

        Parameters
        ----------
        s : complex
            The eigenvalue [1/s].

        Returns
        -------
        int
            The column of :attr:`tracks` nearest to ``s`` at step :attr:`k0` [-].
        """
        return column_of(self.tracks, self.k0, s)

    @property
    def track(self) -> np.ndarray:
        """The phugoid's branch (the one nearest the published phugoid at the published step) [1/s]."""
        return self.tracks[:, int(np.argmin(np.abs(self.tracks[self.k0] - self.phugoid)))]

    @property
    def tracking_ok(self) -> bool:
        """The tracked branch (upper half-plane) is the eigenvalue named phugoid at every step, within 1e-9."""
        t = self.track
        return bool(np.allclose(np.where(t.imag < 0, t.conj(), t), self.named, atol=1e-9))

    @property
    def margin(self) -> np.ndarray:
        """The phugoid's stability margin ``-Re(s)`` per step [1/s]."""
        return -self.track.real

    def largest_shift(self, eigenvalues) -> float:
        """The largest distance of the branches of some eigenvalues from their published values over the sweep.

        Parameters
        ----------
        eigenvalues : iterable of complex
            Published eigenvalues [1/s].

        Returns
        -------
        float
            ``max abs(s_k - s_k0)`` over the steps and the branches [1/s].
        """
        return max(float(np.max(np.abs(self.tracks[:, jj] - self.tracks[self.k0, jj])))
                   for jj in (self.branch(s) for s in eigenvalues))

    def lateral_shift(self, modes) -> float:
        """:meth:`largest_shift` of the Dutch roll pair and the spiral root of the published model [1/s].

        Parameters
        ----------
        modes : analysis.numerics.modes.ModalAnalysis
            The published model's named modes (``"Dutch roll"``, ``"spiral"``).

        Returns
        -------
        float
            ``max abs(s_k - s_k0)`` over the steps and those branches [1/s].
        """
        dr, sp = modes["Dutch roll"].eigenvalue, modes["spiral"].eigenvalue
        return self.largest_shift((dr, dr.conjugate(), sp))


@dataclass(frozen=True)
class ModeLayout:
    """Where the fast mode lies against the others, and which mode is closest to the imaginary axis.

    Attributes
    ----------
    fast : analysis.numerics.modes.Mode
        The named fast mode (the roll/pitch oscillation).
    others : list of analysis.numerics.modes.Mode
        The other modes, in the analysis's order.
    far : float
        ``abs(Re(fast)) / max(abs(Re(other)))`` [-].
    closest : analysis.numerics.modes.Mode
        The mode with the smallest ``abs(Re)`` (:func:`analysis.numerics.matrixstudy.closest_to_axis`).
    """

    fast: object
    others: list
    far: float
    closest: object


def mode_layout(modes, fast: str = "roll/pitch oscillation") -> ModeLayout:
    """The fast mode's distance into the left half-plane relative to the other modes, and the closest to the axis.

    Parameters
    ----------
    modes : analysis.numerics.modes.ModalAnalysis
        The named modes.
    fast : str
        The fast mode's name.

    Returns
    -------
    ModeLayout
        The modes and the ratio [-].
    """
    rp = modes[fast]
    others = [m for m in modes if m.name != fast]
    far = abs(rp.eigenvalue.real) / max(abs(m.eigenvalue.real) for m in others)
    return ModeLayout(rp, others, far, closest_to_axis(modes))


def phugoid_sweep(A, states: Sequence[str], entry: tuple, phugoid: complex, factor: float = 2.5,
                  n: int = 51) -> PhugoidSweep:
    """Sweep one entry from 0 to ``factor`` times its value, tracking the eigenvalues and naming the phugoid.

    The grid is ``n`` equal steps plus the published value; the neutral value is found by Brent's method between
    the published value and the end of the sweep (:func:`analysis.numerics.matrixstudy.neutral_entry`).

    Parameters
    ----------
    A : array_like
        The published matrix [ft-based units].
    states : sequence of str
        Its states.
    entry : tuple of int
        The entry, 0-based [-].
    phugoid : complex
        The published phugoid eigenvalue [1/s].
    factor : float
        End of the sweep over the published value [-].
    n : int
        Equal steps from 0 to the end [-].

    Returns
    -------
    PhugoidSweep
        The tracks, the named phugoid per step and the neutral value.
    """
    A = np.asarray(A)
    x0 = A[entry]
    grid = np.unique(np.concatenate([np.linspace(0.0, factor * x0, n), [x0]]))
    k0 = int(np.flatnonzero(grid == x0)[0])
    tracks = track_eigenvalues(with_entries(A, {tuple(entry): x}) for x in grid)
    named = np.array([modal_analysis(with_entries(A, {tuple(entry): x}), states, flight="forward")["phugoid"]
                      .eigenvalue for x in grid])
    critical = neutral_entry(A, states, entry, "phugoid", x0, factor * x0, flight="forward")
    return PhugoidSweep(A, tuple(entry), grid, k0, tracks, named, critical, phugoid)
