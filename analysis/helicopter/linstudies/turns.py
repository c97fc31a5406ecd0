"""The coordinated turn's linear models as records: body rates, trims with both governors, sanity, modes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.config import flight_regime
from analysis.helicopter.dimensional import FORCE_ROWS, STATE_UNITS8, STATES8, direct_derivatives, rigid_body_terms
from analysis.helicopter.linmodel import (LinearizedModel, linearize_full, linearize_trim,
                                          quasi_static_reduction)
from analysis.helicopter.sanity import SanityTable, expected_terms
from analysis.helicopter.trim import TrimResult, coordinated_turn, trim
from analysis.numerics.modes import match_modes, modal_analysis
from analysis.numerics.stepstudy import relative_error
from analysis.helicopter.linstudies.numerics import (
    ab_error, holding, kinematic_rows_max, model_sanity,
)

__all__ = ["TURN_SANITY", "log_turn_sanity", "pitch_rate_remainders", "turn_body_rates", "roll_yaw",
           "straight_flight_derivatives", "changed_kinematic_entries", "TurnLinearization", "turn_linearization",
           "TurnSanity", "turn_sanity", "TurnModes", "turn_modes"]


#: The checks of the sanity table in a turn: (kinds of entry, check id, what holds).
TURN_SANITY = ((("gravity", "kinematic"), "turn_sanity_exact", "gravity and kinematic entries"),
               (("zero",), "turn_sanity_zeros", "structural zeros"),
               (("velocity", "rate"), "turn_sanity_rate", "velocity and rate terms, aerodynamic part removed"))


def log_turn_sanity(log: CheckLog, table: SanityTable) -> None:
    """Log the entries of the sanity table in a turn holding, kind by kind (:data:`TURN_SANITY`).

    Against eqs. (3.10)-(3.13) re-derived with the trim rates.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    table : SanityTable
        The extended sanity check in the turn (aerodynamic part removed from the velocity and rate entries).
    """
    for kinds, cid, what in TURN_SANITY:
        sel = table.select(*kinds)
        log.property(cid, f"{what} holding in the turn [-]", holding(sel), sel.all_hold,
                     "all, within the accuracy of the linearization", source="eqs. (3.10)-(3.13) re-derived with trim "
                     "rates (eqs. lin-turn-kin to lin-turn-inertia)", unit="-")


def pitch_rate_remainders(models: Sequence[LinearizedModel]) -> tuple[np.ndarray, np.ndarray]:
    """The aerodynamic part of entries (2,3) and (1,3) of A over their velocity term, per model.

    ``abs(a_wq - U0) / abs(U0)`` (``Z_q/m`` against ``U0``) and ``abs(a_uq + W0) / abs(W0)`` (``X_q/m`` against
    ``-W0``); NaN where the velocity is zero.

    Parameters
    ----------
    models : sequence of analysis.helicopter.linmodel.LinearizedModel
        The models (``entry``, ``U0``, ``W0`` [m/s]).

    Returns
    -------
    (ndarray, ndarray)
        The two ratios per model [-].
    """
    ratio_Z = np.array([abs(m.entry("w", "q") - m.U0) / abs(m.U0) if m.U0 else np.nan for m in models])
    ratio_X = np.array([abs(m.entry("u", "q") + m.W0) / abs(m.W0) if m.W0 else np.nan for m in models])
    return ratio_Z, ratio_X


def turn_body_rates(psi_dot: float, theta0: float, phi0: float) -> np.ndarray:
    """The body rates of a steady turn at an attitude.

    ``(p, q, r) = psi' (-sin(theta0), sin(phi0) cos(theta0), cos(phi0) cos(theta0))`` (Euler-angle kinematics).

    Parameters
    ----------
    psi_dot : float
        Turn rate [rad/s].
    theta0, phi0 : float
        Pitch and roll attitudes [rad].

    Returns
    -------
    ndarray
        ``(p0, q0, r0)`` [rad/s].
    """
    return psi_dot * np.array([-np.sin(theta0), np.sin(phi0) * np.cos(theta0), np.cos(phi0) * np.cos(theta0)])


def roll_yaw(inertia, L, N) -> tuple:
    """Roll and yaw accelerations from the rolling and yawing moments, coupled by the product of inertia.

    ``p' = (I_zz L + I_xz N) / Gamma``, ``r' = (I_xz L + I_xx N) / Gamma``, ``Gamma = I_xx I_zz - I_xz^2``
    (eq. lin-gamma).

    Parameters
    ----------
    inertia : analysis.helicopter.dimensional.Inertia
        ``Ixx``, ``Izz``, ``Ixz`` [kg m²] and ``Gamma`` [kg² m⁴].
    L, N : float or ndarray
        Rolling and yawing moments, or their derivatives [N m per unit].

    Returns
    -------
    tuple
        ``(p', r')`` [rad/s² per unit].
    """
    I = inertia  # noqa: E741
    return (I.Izz * L + I.Ixz * N) / I.Gamma, (I.Ixz * L + I.Ixx * N) / I.Gamma


def straight_flight_derivatives(model: LinearizedModel) -> np.ndarray:
    """The derivatives a straight-flight reading of A gives about a turning trim, ``J (A - K_straight)``.

    ``K_straight`` is :func:`analysis.helicopter.dimensional.rigid_body_terms` at the trim with the body rates
    ``p, q, r`` set to zero (the general forms of eqs. 3.10-3.13).

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        The linearization about the turn (``A``, ``x0``, ``g`` [m/s²], ``inertia``).

    Returns
    -------
    ndarray
        The 8 x 8 derivatives [N or N m per unit of state].
    """
    x_straight = np.where(np.isin(STATES8, ("p", "q", "r")), 0.0, model.x0)
    return model.inertia.matrix() @ (model.A - rigid_body_terms(x_straight, model.g))


def changed_kinematic_entries(terms: Mapping, straight: Mapping, atol: float) -> list:
    """The kinematic entries of A whose term in a turn differs from the straight-flight term (zero where absent).

    Parameters
    ----------
    terms : mapping
        ``(row, col)`` -> :class:`analysis.helicopter.sanity.Term` of the turn
        (:func:`analysis.helicopter.sanity.expected_terms` with the trim rates).
    straight : mapping
        The same without rates.
    atol : float
        The smallest difference counted [unit of the entry].

    Returns
    -------
    list of (int, int)
        The entries' 1-based positions, sorted.
    """
    return sorted((STATES8.index(r) + 1, STATES8.index(c) + 1) for (r, c), t in terms.items()
                  if t.kind == "kinematic" and abs(t.value - (straight[(r, c)].value if (r, c) in straight else 0.0))
                  > atol)


@dataclass(frozen=True)
class TurnLinearization:
    """A coordinated turn trimmed with the PI and with the ideal governor, and its linear models.

    Attributes
    ----------
    trim : TrimResult
        The turn trimmed with the model's PI governor.
    trim_ideal : TrimResult
        The same turn with the ideal governor of the quasi-static model.
    model : LinearizedModel
        The quasi-static 8-state model linearized about :attr:`trim` (trim rates allowed).
    full : LinearizedModel
        The full model, rotor states kept, about the same trim.
    reduced : LinearizedModel
        :attr:`full` with the rotor states eliminated (quasi-static reduction).
    residual : float
        Largest derivative of the quasi-static model at :attr:`trim` [SI units of x'].
    """

    trim: TrimResult
    trim_ideal: TrimResult
    model: LinearizedModel
    full: LinearizedModel
    reduced: LinearizedModel
    residual: float

    @property
    def governor_difference(self) -> tuple:
        """Largest difference of the rigid-body states and of the inputs, PI against ideal-governor trim [SI]."""
        return (float(np.abs(self.trim.X[:8] - self.trim_ideal.X[:8]).max()),
                float(np.abs(self.trim.U - self.trim_ideal.U).max()))

    @property
    def reduction_error(self) -> float:
        """Row-relative difference of ``[A B]`` of :attr:`reduced` against :attr:`model` [-]."""
        return ab_error(self.reduced.A, self.reduced.B, self.model.A, self.model.B)


def turn_linearization(heli, V: float, psi_dot: float) -> TurnLinearization:
    """Trim a level coordinated turn with both governors and linearize it, quasi-static and full.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model with its PI governor.
    V : float
        Airspeed [m/s].
    psi_dot : float
        Turn rate [rad/s] (positive: to starboard).

    Returns
    -------
    TurnLinearization
        The trims and linear models.
    """
    turn = trim(coordinated_turn(V, psi_dot), heli)
    turn_ideal = trim(coordinated_turn(V, psi_dot), heli.with_governor("ideal"))
    model = linearize_trim(turn, heli, allow_rates=True)
    full = linearize_full(turn, heli, allow_rates=True)
    return TurnLinearization(turn, turn_ideal, model, full, quasi_static_reduction(full),
                             float(np.abs(heli.rigid_body_f(model.x0, model.u0)).max()))


#: Rows of D that hold a force or a moment (the others are kinematics).
_FORCE_ROW_INDEX = [k for k, F in enumerate(FORCE_ROWS) if F is not None]


@dataclass(frozen=True)
class TurnSanity:
    """The sanity checks of a coordinated turn's linear model: extended forms, from ``A`` alone, straight-flight forms.

    Attributes
    ----------
    model : LinearizedModel
        The quasi-static 8-state model in the turn (trim rates allowed).
    derivatives : analysis.helicopter.dimensional.Derivatives
        Its dimensional derivatives ``D = J (A - K_turn)``.
    D, DB : ndarray
        The state and input derivatives of the applied forces and moments, differentiated directly [N or N m per
        unit].
    extended : SanityTable
        Gravity, kinematic, velocity and rate terms with the trim rates, the aerodynamic part ``J^-1 D`` removed.
    alone : SanityTable
        Gravity, kinematic and zero entries with the trim rates, from ``A`` alone.
    reduced : SanityTable
        The extended table of the reduced full model (rotor states kept, then eliminated).
    printed : SanityTable
        The straight-flight forms (zeros, kinematic rows) applied in the turn.
    terms, straight_terms : dict
        The expected rigid-body terms with and without the trim rates
        (:func:`analysis.helicopter.sanity.expected_terms`).
    atol : float
        The tolerance of the tables [unit of the entry].
    """

    model: LinearizedModel
    derivatives: object
    D: np.ndarray
    DB: np.ndarray
    extended: SanityTable
    alone: SanityTable
    reduced: SanityTable
    printed: SanityTable
    terms: dict
    straight_terms: dict
    atol: float

    @property
    def direct_error(self) -> float:
        """Row-relative difference of ``J (A - K_turn)`` against the direct derivatives, force and moment rows [-]."""
        d = self.derivatives
        return ab_error(self.D, self.DB, d.D, d.DB, rows=_FORCE_ROW_INDEX)

    @property
    def kinematic(self) -> float:
        """Largest entry of ``A - K_turn`` in the ``theta'`` and ``phi'`` rows [1/s or -]."""
        return kinematic_rows_max(self.derivatives.D)

    @property
    def printed_failures(self) -> list:
        """Positions ``(row, column)`` where the straight-flight forms fail in the turn, sorted."""
        return sorted(e.position for e in self.printed.failures())

    @property
    def expected_failures(self) -> list:
        """The non-zero rate-dependent kinematic entries, where they should fail (:func:`changed_kinematic_entries`)."""
        return changed_kinematic_entries(self.terms, self.straight_terms, self.atol)

    @property
    def straight_derivatives(self) -> np.ndarray:
        """``J (A - K_straight)``: the derivatives a straight-flight ``K`` would give [N or N m per unit]."""
        return straight_flight_derivatives(self.model)

    @property
    def straight_error(self) -> float:
        """Row-relative error of :attr:`straight_derivatives` against the direct ones, force and moment rows [-]."""
        return relative_error(self.D[_FORCE_ROW_INDEX], self.straight_derivatives[_FORCE_ROW_INDEX])[0]

    @property
    def straight_kinematic(self) -> float:
        """Largest ``theta'`` or ``phi'`` row entry of :attr:`straight_derivatives` [1/s or -]."""
        return kinematic_rows_max(self.straight_derivatives)


def turn_sanity(heli, turn: TurnLinearization, atol: float) -> TurnSanity:
    """Check a coordinated turn's linear model against the rigid-body terms with and without its trim rates.

    The extended tables use the inertia ``J`` with ``I_zz + I_rot`` (eq. lin-turn-inertia) and remove the
    aerodynamic part ``J^-1 D`` of ``A``; the printed forms are eqs. (3.10)-(3.13) of straight flight.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    turn : TurnLinearization
        The turn's trims and linear models.
    atol : float
        Tolerance of the sanity tables [unit of the entry].

    Returns
    -------
    TurnSanity
        The tables, the derivatives and the expected terms.
    """
    lt, red = turn.model, turn.reduced
    It = lt.inertia.moments()
    D, DB, _ = direct_derivatives(lt, heli)
    extended = model_sanity(lt, atol=atol, include_zeros=True, inertia=It, aerodynamic=lt.inertia.inverse() @ D,
                            state_units=STATE_UNITS8, **lt.rates())
    alone = model_sanity(lt, atol=atol, include_zeros=True, include_velocity=False, inertia=It, **lt.rates())
    D_red, _, _ = direct_derivatives(red, heli)
    reduced = model_sanity(red, atol=atol, include_zeros=True, inertia=red.inertia.moments(),
                           aerodynamic=red.inertia.inverse() @ D_red, **red.rates())
    printed = model_sanity(lt, atol=atol, include_zeros=True, include_velocity=False)
    terms = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g, inertia=It, **lt.rates())
    straight = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g)
    return TurnSanity(lt, lt.derivatives(), D, DB, extended, alone, reduced, printed, terms, straight, atol)


@dataclass(frozen=True)
class TurnModes:
    """The modes of level flight and of a coordinated turn at the same speed, paired by participation.

    Attributes
    ----------
    level, turn : analysis.numerics.modes.ModeTable
        The modes of the two 8-state models.
    turn_of : dict
        Index of a level-flight mode -> the turn's mode of most similar participation
        (:func:`analysis.numerics.modes.match_modes`).
    """

    level: object
    turn: object
    turn_of: dict

    def pair(self, name: str) -> tuple:
        """A level-flight mode and the turn's mode paired with it.

        Parameters
        ----------
        name : str
            The level-flight mode's name, e.g. ``"spiral"``.

        Returns
        -------
        tuple
            ``(level mode, turn mode)``; the turn's may carry another name.
        """
        m = self.level[name]
        return m, self.turn_of[self.level.modes.index(m)]


def turn_modes(level: LinearizedModel, turn: LinearizedModel, V: float, signatures8: Mapping) -> TurnModes:
    """Name the modes of level flight and of a turn at the same speed from their eigenvectors, and pair them.

    Parameters
    ----------
    level, turn : LinearizedModel
        The 8-state models at the same airspeed.
    V : float
        That airspeed (it decides the flight regime of the names) [m/s].
    signatures8 : mapping
        The mode signatures (:func:`analysis.helicopter.linmodel.signatures`).

    Returns
    -------
    TurnModes
        Both mode tables and the pairing.
    """
    mt_turn = modal_analysis(turn.A, STATES8, signatures8, flight=flight_regime(V))
    mt_lvl = modal_analysis(level.A, STATES8, signatures8, flight=flight_regime(V))
    return TurnModes(mt_lvl, mt_turn, {i: mt_turn.modes[j] for i, j, _ in match_modes(mt_lvl, mt_turn)})
