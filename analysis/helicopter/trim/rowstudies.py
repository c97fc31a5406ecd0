"""The trim chapter's studies of Table 3.1 rows and variants: level flight, climb, autorotation, turns, stability."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.trim.problems import (KNOT, autorotation, autorotation_free_rotor, climb_descent,
                                               coordinated_turn, coordinated_turn_bank, lateral_static_stability,
                                               level_flight, longitudinal_static_stability)
from analysis.helicopter.trim.solve import TrimResult, trim
from analysis.helicopter.trim.studies import (AutorotationSweep, ClimbSweep, StaticDerivatives, SweepAgreement,
                                              TurnSweep, autorotation_sweep, central_gradient, climb_sweep,
                                              largest_difference, sweep_agreement, trim_outward, turn_sweep)
from analysis.helicopter.trim.sweeps import Continuation, continuation, trim_sequence
from analysis.helicopter.xcell.model import STATES

__all__ = ["AutorotationStudy", "autorotation_study", "FreeRotorStudy", "free_rotor_study", "BankTurnStudy",
           "bank_turn_study", "LongitudinalStudy", "longitudinal_study", "LateralStudy", "lateral_study", "ClimbStudy",
           "climb_study", "TurnStudy", "turn_study", "LevelSweeps", "level_sweeps"]

#: Degrees per radian.
_DEG = 180 / math.pi
#: The trim variables compared between the turn-rate and the bank-angle declarations of a turn.
_TURN_CONTROLS = ("theta_c", "theta_1c", "theta_1s", "theta_cr", "theta")
#: The trim variables compared between the literal lateral row and the reference trim.
_LATERAL_VARIABLES = ("theta_1c", "theta_1s", "theta_cr", "phi", "theta")


@dataclass(frozen=True)
class AutorotationStudy:
    """Steady autorotations at several airspeeds, the energy estimate of their descent and the lowest airspeed.

    Attributes
    ----------
    V : ndarray
        Airspeeds along the path [m/s], ascending.
    trims : list of TrimResult
        One autorotation per airspeed, in the order of ``V``.
    sweep : AutorotationSweep
        Their descent, rotor speed and wake states.
    level : list of TrimResult
        Level flight (ideal governor) at each trim's horizontal speed.
    edge : Continuation
        The continuation downwards from the lowest airspeed until an autorotation fails.
    weight : float
        Weight of the helicopter [N].
    """

    V: np.ndarray
    trims: list
    sweep: AutorotationSweep
    level: list
    edge: Continuation
    weight: float

    @property
    def energy_rate(self) -> np.ndarray:
        """Power of level flight at each horizontal speed over the weight, ``P_level / W`` [m/s].

        The energy estimate of the descent rate: the rotor's power comes from the weight's work, ``W V_d = P``.
        """
        return np.array([r.outputs["P_req"] for r in self.level]) / self.weight

    @property
    def energy_error(self) -> np.ndarray:
        """Relative error of the energy estimate, ``abs(V_d / (P_level / W) - 1)`` per trim [-]."""
        return np.abs(self.sweep.descent_rate / self.energy_rate - 1)

    @property
    def lowest_speed(self) -> float:
        """The lowest airspeed with an autorotation: the continuation's last converged trim [m/s]."""
        return self.edge.results[-1].problem.condition.V

    def index(self, V: float) -> int:
        """The trim nearest an airspeed.

        Parameters
        ----------
        V : float
            Airspeed along the path [m/s].

        Returns
        -------
        int
            Index into :attr:`V` and :attr:`trims` [-].
        """
        return int(np.argmin(np.abs(self.V - V)))


def autorotation_study(heli, params, speeds, *, centre: float = 15.0, lowest: float = 9.99,
                       step: float = 0.5) -> AutorotationStudy:
    """Trim autorotations outwards from one airspeed, their energy estimate and the lowest airspeed that trims.

    The trim at ``centre`` starts from the level trim there; the others outwards from it. The energy estimate is
    level flight (ideal governor) at each trim's horizontal speed ``V cos(gamma_v)``, ``V_d = P_level / W``. The
    lowest airspeed: a continuation downwards from the lowest trim in steps of ``step`` to ``lowest``, the step
    halved towards the failing speed (8 times).

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    params : analysis.helicopter.xcell.Params
        Its parameters (weight, nominal rotor speed) [SI].
    speeds : array_like
        Airspeeds along the path [m/s], ascending, including ``centre``.
    centre : float
        The airspeed trimmed first [m/s].
    lowest : float
        End of the downward continuation [m/s].
    step : float
        Its step [m/s].

    Returns
    -------
    AutorotationStudy
        The trims, their states, the level trims and the downward continuation.
    """
    V = np.asarray(speeds, float)
    start = trim(autorotation(centre), heli, x0=trim(level_flight(centre), heli).values)
    around = V[V != centre]
    autos = trim_outward([autorotation(v) for v in around], around < centre, heli, x0=start, centre=start)
    sweep = autorotation_sweep(autos, params)
    level = trim_sequence([level_flight(float(v)) for v in sweep.V_horizontal], heli.with_governor("ideal"))
    edge = continuation(autorotation(), heli, np.arange(V[0], lowest, -step), x0=autos[0], refine=8)
    return AutorotationStudy(V, autos, sweep, level, edge, params.weight)


@dataclass(frozen=True)
class FreeRotorStudy:
    """Autorotation with a free rotor speed on the glide angle of a nominal-speed trim, the collective stepped.

    Attributes
    ----------
    nominal : TrimResult
        The nominal-speed autorotation whose glide angle and collective are held.
    start : TrimResult
        The free-rotor trim at that glide angle and collective, started away from it.
    trims : list of TrimResult
        The free-rotor trims with the collective stepped, in ascending collective.
    sweep : AutorotationSweep
        Their rotor speed, airspeed and wake states.
    Omega_offset : float
        How far the start's rotor-speed guess is from the nominal [rad/s].
    V_offset : float
        How far its airspeed guess is from the nominal trim's [m/s].
    """

    nominal: TrimResult
    start: TrimResult
    trims: list
    sweep: AutorotationSweep
    Omega_offset: float
    V_offset: float

    @property
    def slopes(self) -> np.ndarray:
        """``d Omega / d theta_c`` between neighbouring trims [(rad/s)/rad]."""
        return np.diff(self.sweep.Omega) / np.diff(self.sweep.theta_c)

    @property
    def nominal_slope(self) -> float:
        """``d Omega / d theta_c`` across the nominal collective, third to fifth trim [(rad/s)/rad]."""
        Om, tc = self.sweep.Omega, self.sweep.theta_c
        return (Om[4] - Om[2]) / (tc[4] - tc[2])


def free_rotor_study(heli, params, nominal: TrimResult, offsets, *, V_guess: float = 12.0,
                     Omega_fraction: float = 0.9) -> FreeRotorStudy:
    """Trim the free-rotor autorotation at a nominal trim's glide angle and collective, then step the collective.

    The first trim starts from the level trim's attitudes at the nominal airspeed, with ``V = V_guess`` and
    ``Omega = Omega_fraction Omega_nom``; the stepped ones outwards from it, the collective
    ``theta_c + offset`` for every non-zero offset.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    params : analysis.helicopter.xcell.Params
        Its parameters (nominal rotor speed) [SI].
    nominal : TrimResult
        The nominal-speed autorotation (rotor at ``Omega_nom``).
    offsets : array_like
        Steps of the collective [rad]; a zero step is left out.
    V_guess : float
        Airspeed of the first trim's initial guess [m/s].
    Omega_fraction : float
        Its rotor speed over the nominal [-].

    Returns
    -------
    FreeRotorStudy
        The start, the stepped trims and their states.
    """
    gv, tc = nominal.gamma_v, nominal.values["theta_c"]
    level = trim(level_flight(nominal.V), heli)
    start = trim(autorotation_free_rotor(gv, tc, V_guess=V_guess, Omega_guess=Omega_fraction * params.Omega_nom),
                 heli, x0=level.values)
    off = np.asarray(offsets, float)
    off = off[off != 0]
    frees = trim_outward([autorotation_free_rotor(gv, tc + d, V_guess=start.V) for d in off], off < 0, heli,
                         x0=start, centre=start)
    return FreeRotorStudy(nominal, start, frees, autorotation_sweep(frees, params),
                          params.Omega_nom - Omega_fraction * params.Omega_nom, nominal.V - V_guess)


@dataclass(frozen=True)
class BankTurnStudy:
    """Coordinated turns declared by bank angle: at the turn-rate trims' banks, and in round bank angles.

    Attributes
    ----------
    V : float
        Airspeed [m/s].
    g : float
        Gravitational acceleration [m/s²].
    reference : TrimResult
        The wings-level trim.
    rates : ndarray
        Turn rates of the turn-rate trims [rad/s].
    back : list of TrimResult
        The bank-angle trims at the roll attitude of each turn-rate trim.
    back_deviation : float
        Largest difference of the controls and pitch between the two declarations [rad].
    bank : ndarray
        Bank angles from the wings-level roll attitude [deg].
    trims : list of TrimResult
        One bank-angle trim per bank angle.
    sweep : TurnSweep
        Their resultant forces.
    """

    V: float
    g: float
    reference: TrimResult
    rates: np.ndarray
    back: list
    back_deviation: float
    bank: np.ndarray
    trims: list
    sweep: TurnSweep

    @property
    def back_rates(self) -> np.ndarray:
        """Turn rates the bank-angle trims find at the turn-rate trims' banks [rad/s]."""
        return np.array([r.turn_rate for r in self.back])

    @property
    def rate_error(self) -> float:
        """Largest difference of those turn rates from the turn-rate trims' [rad/s]."""
        return np.max(np.abs(self.back_rates - self.rates))

    @property
    def expected(self) -> np.ndarray:
        """``arctan(V psi' / g)`` per bank-angle trim, with the turn rate it finds [rad]."""
        return np.arctan(self.V * self.sweep.turn_rate / self.g)

    @property
    def steepest(self) -> int:
        """Index of the largest bank angle [-]."""
        return int(np.argmax(self.bank))

    @property
    def level_turn_rate(self) -> float:
        """``g tan(phi - phi_level) / V`` at the largest bank angle [rad/s]."""
        return self.g * math.tan(self.bank[self.steepest] / _DEG) / self.V

    @property
    def collective_rise(self) -> float:
        """Collective at the largest bank angle over the wings-level trim's [rad]."""
        return self.trims[self.steepest].values["theta_c"] - self.reference.values["theta_c"]

    @property
    def tilt_error(self) -> float:
        """Largest difference of the resultant's tilt from ``arctan(V psi' / g)`` [rad]."""
        return np.max(np.abs(self.sweep.tilt - self.expected))

    @property
    def bank_error(self) -> float:
        """Largest difference of the bank angle from ``arctan(V psi' / g)`` [deg]."""
        return np.max(np.abs(self.bank - self.expected * _DEG))


def bank_turn_study(heli, reference: TrimResult, V: float, turns: Sequence[TrimResult], rates, bank, g: float
                    ) -> BankTurnStudy:
    """Trim coordinated turns by bank angle at the banks of turn-rate trims, then in round bank angles.

    Each of the first trims starts from the wings-level trim at the roll attitude of a turn-rate trim; the round
    bank angles ``phi_level + bank`` are trimmed outwards from the wings-level trim.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    reference : TrimResult
        The wings-level trim at ``V``.
    V : float
        Airspeed [m/s].
    turns : sequence of TrimResult
        The turn-rate trims.
    rates : array_like
        Their turn rates [rad/s].
    bank : array_like
        Bank angles from the wings-level roll attitude [deg], ascending.
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    BankTurnStudy
        Both rows of bank-angle trims and the resultant forces of the round ones.
    """
    back = [trim(coordinated_turn_bank(V, r.values["phi"]), heli, x0=reference) for r in turns]
    bank = np.asarray(bank, float)
    phi = reference.values["phi"] + bank / _DEG
    banks = trim_outward([coordinated_turn_bank(V, float(x)) for x in phi], bank < 0, heli, x0=reference)
    return BankTurnStudy(V, g, reference, np.asarray(rates, float), back,
                         largest_difference(back, turns, _TURN_CONTROLS), bank, banks, turn_sweep(banks, heli))


@dataclass(frozen=True)
class LongitudinalStudy:
    """The longitudinal static stability row: collective held, speed varied.

    Attributes
    ----------
    V : ndarray
        Airspeeds [m/s], ascending, with the reference among them.
    V_ref : float
        The reference airspeed [m/s].
    trims : list of TrimResult
        One trim per airspeed, in the order of ``V``.
    derivatives : StaticDerivatives
        The rigid-body derivatives at the reference trim.
    """

    V: np.ndarray
    V_ref: float
    trims: list
    derivatives: StaticDerivatives

    @property
    def theta_1s(self) -> np.ndarray:
        """Longitudinal cyclic per trim [rad]."""
        return np.array([r.values["theta_1s"] for r in self.trims])

    @property
    def gamma_v(self) -> np.ndarray:
        """Flight-path angle the held collective gives, per trim [rad]."""
        return np.array([r.gamma_v for r in self.trims])

    @property
    def k_ref(self) -> int:
        """Index of the reference airspeed [-]."""
        return int(np.argmin(np.abs(self.V - self.V_ref)))

    @property
    def gradient(self) -> float:
        """``d theta_1s / dV`` at the reference by central difference over its neighbours [rad/(m/s)]."""
        k, t1s = self.k_ref, self.theta_1s
        return (t1s[k + 1] - t1s[k - 1]) / (self.V[k + 1] - self.V[k - 1])

    @property
    def estimate(self) -> float:
        """Quasi-static estimate of the gradient, ``-M_u / M_theta1s`` [rad/(m/s)]."""
        return -self.derivatives.Mu / self.derivatives.M_theta1s

    @property
    def estimate_share(self) -> float:
        """The estimate over the trim gradient, as a magnitude [-]."""
        return abs(self.derivatives.Mu / self.derivatives.M_theta1s / self.gradient)


def longitudinal_study(heli, reference: TrimResult, V_ref: float, speeds, derivatives: StaticDerivatives
                       ) -> LongitudinalStudy:
    """Trim the longitudinal static stability row outwards from the reference trim, collective held at its value.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    reference : TrimResult
        The level trim at ``V_ref``.
    V_ref : float
        Its airspeed [m/s].
    speeds : array_like
        Airspeeds [m/s], ascending; those up to ``V_ref`` are trimmed downwards.
    derivatives : StaticDerivatives
        The rigid-body derivatives at the reference trim.

    Returns
    -------
    LongitudinalStudy
        The trims and the gradient of the cyclic.
    """
    V = np.asarray(speeds, float)
    tc = reference.values["theta_c"]
    lons = trim_outward([longitudinal_static_stability(float(v), tc) for v in V], V <= V_ref, heli, x0=reference)
    return LongitudinalStudy(V, V_ref, lons, derivatives)


@dataclass(frozen=True)
class LateralStudy:
    """The lateral static stability row: collective held, sideslip of the flight path prescribed.

    Attributes
    ----------
    V : float
        Airspeed [m/s].
    gamma_h : ndarray
        Sideslips of the flight path [rad], ascending.
    trims : list of TrimResult
        One trim per sideslip.
    near : list of TrimResult
        Two trims at plus and minus half a degree, for the gradient at zero.
    literal : TrimResult
        The published row as printed (``gamma_h`` a variable), from ``gamma_h = 0.05`` rad.
    reference : TrimResult
        The level trim at ``V``.
    """

    V: float
    gamma_h: np.ndarray
    trims: list
    near: list
    literal: TrimResult
    reference: TrimResult

    @property
    def cyclic_gradient(self) -> float:
        """``d theta_1c / dv`` at zero sideslip [rad/(m/s)]."""
        return central_gradient(self.near, "theta_1c", "v")

    @property
    def pedal_gradient(self) -> float:
        """``d theta_cr / dv`` at zero sideslip [rad/(m/s)]."""
        return central_gradient(self.near, "theta_cr", "v")

    @property
    def beta(self) -> np.ndarray:
        """Body sideslip ``asin(v / V)`` per trim [rad]."""
        return np.array([math.asin(r.X[STATES.index("v")] / self.V) for r in self.trims])

    @property
    def literal_deviation(self) -> float:
        """Largest difference of the literal reading's cyclic, pedal and attitudes from the reference [rad]."""
        return max(abs(self.literal.values[k] - self.reference.values[k]) for k in _LATERAL_VARIABLES)


def lateral_study(heli, reference: TrimResult, V: float, gamma_h, *, literal_start: float = 0.05) -> LateralStudy:
    """Trim the lateral static stability row outwards from the reference, the two near trims and the literal row.

    The gradient at zero sideslip comes from trims at ``gamma_h = -0.5`` and ``+0.5`` deg (central difference).

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    reference : TrimResult
        The level trim at ``V``; its collective is held.
    V : float
        Airspeed [m/s].
    gamma_h : array_like
        Sideslips of the flight path [rad], ascending; those up to 0 are trimmed downwards.
    literal_start : float
        Initial sideslip of the literal reading [rad].

    Returns
    -------
    LateralStudy
        The trims and the literal reading.
    """
    gh = np.asarray(gamma_h, float)
    tc = reference.values["theta_c"]
    lats = trim_outward([lateral_static_stability(V, float(x), tc) for x in gh], gh <= 0, heli, x0=reference)
    near = trim_sequence([lateral_static_stability(V, s * 0.5 / _DEG, tc) for s in (-1, 1)], heli, x0=reference)
    literal = trim(lateral_static_stability(V, literal_start, tc, as_published=True), heli, x0=reference)
    return LateralStudy(V, gh, lats, near, literal, reference)


@dataclass(frozen=True)
class ClimbStudy:
    """The climb and descent row: the collective stepped around the level trim's, the flight-path angle found.

    Attributes
    ----------
    offsets : ndarray
        Steps of the collective from the level trim's [rad], ascending, one of them zero.
    sweep : ClimbSweep
        The trims and their power, thrust and download.
    """

    offsets: np.ndarray
    sweep: ClimbSweep

    @property
    def level(self) -> int:
        """Index of the level-flight collective (the smallest step) [-]."""
        return int(np.argmin(np.abs(self.offsets)))

    @property
    def near(self) -> list:
        """Indices two steps below and above the level trim, descent first [-]."""
        return [self.level - 2, self.level + 2]

    @property
    def thrust_change(self) -> np.ndarray:
        """Main rotor thrust at :attr:`near` over the level trim's [N]."""
        return self.sweep.thrust[self.near] - self.sweep.reference.outputs["T_mr"]


def climb_study(heli, reference: TrimResult, V: float, offsets, weight: float) -> ClimbStudy:
    """Trim the climb and descent row outwards from the level trim, the collective ``theta_c,level + offset``.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    reference : TrimResult
        The level trim at ``V``.
    V : float
        Airspeed [m/s].
    offsets : array_like
        Steps of the collective [rad], ascending; the negative ones are trimmed downwards.
    weight : float
        Weight of the helicopter [N].

    Returns
    -------
    ClimbStudy
        The steps and the sweep.
    """
    off = np.asarray(offsets, float)
    tc = reference.values["theta_c"]
    climbs = trim_outward([climb_descent(V, tc + d) for d in off], off < 0, heli, x0=reference)
    return ClimbStudy(off, climb_sweep(climbs, reference, weight))


@dataclass(frozen=True)
class TurnStudy:
    """The coordinated-turn row: level turns at prescribed turn rates and the level-turn relations.

    Attributes
    ----------
    V : float
        Airspeed [m/s].
    g : float
        Gravitational acceleration [m/s²].
    reference : TrimResult
        The wings-level trim.
    rates : ndarray
        Turn rates [rad/s], ascending, zero among them.
    sweep : TurnSweep
        The trims and their resultant forces.
    """

    V: float
    g: float
    reference: TrimResult
    rates: np.ndarray
    sweep: TurnSweep

    @property
    def trims(self) -> list:
        """The turn trims, in the order of :attr:`rates`."""
        return self.sweep.trims

    @property
    def expected(self) -> np.ndarray:
        """``arctan(V psi' / g)`` per turn rate: the level-turn tilt of the resultant [rad]."""
        return np.arctan(self.V * self.rates / self.g)

    @property
    def bank_change(self) -> np.ndarray:
        """Roll attitude per trim over the wings-level trim's [rad]."""
        return self.sweep.bank_change(self.reference.values["phi"])

    @property
    def tilt_error(self) -> float:
        """Largest difference of the resultant's tilt from :attr:`expected` [rad]."""
        return np.max(np.abs(self.sweep.tilt - self.expected))

    @property
    def load_error(self) -> float:
        """Largest ``abs(n cos(expected) - 1)``: the load factor against ``1 / cos`` of the tilt [-]."""
        return np.max(np.abs(self.sweep.load_factor * np.cos(self.expected) - 1))

    @property
    def bank_error(self) -> float:
        """Largest difference of :attr:`bank_change` from :attr:`expected` [rad]."""
        return np.max(np.abs(self.bank_change - self.expected))

    @property
    def fastest(self) -> int:
        """Index of the fastest turn to starboard [-]."""
        return int(np.argmax(self.rates))

    @property
    def wings_level(self) -> int:
        """Index of the zero turn rate [-]."""
        return self.rates.tolist().index(0.0)

    @property
    def collective_rise(self) -> float:
        """Collective of the fastest turn to starboard over the wings-level trim's [rad]."""
        return self.trims[self.fastest].values["theta_c"] - self.reference.values["theta_c"]


def turn_study(heli, reference: TrimResult, V: float, rates, g: float) -> TurnStudy:
    """Trim level coordinated turns outwards from the wings-level trim and take their resultant forces.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model.
    reference : TrimResult
        The wings-level trim at ``V``.
    V : float
        Airspeed [m/s].
    rates : array_like
        Turn rates [rad/s], ascending; the negative ones (to port) are trimmed downwards.
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    TurnStudy
        The trims and the level-turn relations.
    """
    w = np.asarray(rates, float)
    turns = trim_outward([coordinated_turn(V, x) for x in w], w < 0, heli, x0=reference)
    return TurnStudy(V, g, reference, w, turn_sweep(turns, heli))


@dataclass(frozen=True)
class LevelSweeps:
    """Level flight from hover towards ``V_ne`` by continuation: Newton with the PI governor, with the ideal one, and
    Broyden with the Jacobian reused.

    Attributes
    ----------
    speeds : ndarray
        The requested airspeeds [m/s].
    newton : Continuation
        Newton's method, PI governor, the step refined towards the first failure.
    ideal : Continuation
        Newton's method with the ideal governor (no power limit).
    broyden : Continuation
        Broyden's method with the Jacobian reused and a secant predictor, PI governor.
    """

    speeds: np.ndarray
    newton: Continuation
    ideal: Continuation
    broyden: Continuation

    @property
    def power(self) -> np.ndarray:
        """Shaft power required along :attr:`newton` [W]."""
        return self.newton.output("P_req")

    @property
    def minimum_power(self) -> int:
        """Index of the least power required along :attr:`newton` (the bucket) [-]."""
        return int(np.argmin(self.power))

    @property
    def last(self) -> TrimResult:
        """The last converged trim of :attr:`newton`."""
        return self.newton.results[-1]

    @property
    def V_edge(self) -> float:
        """Its airspeed: the edge of the envelope [m/s]."""
        return self.last.problem.condition.V

    @property
    def agreement(self) -> SweepAgreement:
        """Broyden's continuation against Newton's over their common trims."""
        return sweep_agreement(self.broyden, self.newton)


def level_sweeps(heli, V_ne: float, *, step: float = 1.0, refine: int = 14) -> LevelSweeps:
    """Continue level flight from hover in steps of ``step`` knots up to ``V_ne``, three ways.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model with its PI governor.
    V_ne : float
        The never-exceed speed [m/s].
    step : float
        The speed step [kt].
    refine : int
        Halvings of the step towards the first failure of Newton's PI-governor sweep [-].

    Returns
    -------
    LevelSweeps
        The speeds and the three continuations.
    """
    speeds = np.arange(0.0, V_ne / KNOT + 1e-9, step) * KNOT
    newton = continuation(level_flight(), heli, speeds, refine=refine)
    ideal = continuation(level_flight(), heli.with_governor("ideal"), speeds)
    broyden = continuation(level_flight(), heli, speeds, method="broyden", predictor="secant")
    return LevelSweeps(speeds, newton, ideal, broyden)
