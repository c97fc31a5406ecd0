"""The trims as solutions: started outward, hover balance, two solvers, envelope end, tallies, sweeps that agree."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.trim.problems import KNOT, TrimProblem, level_flight
from analysis.helicopter.trim.solve import TrimResult, jacobian_null_direction, trim, trim_scipy
from analysis.helicopter.trim.sweeps import Continuation, continuation, trim_sequence
from analysis.helicopter.xcell.limits import ThrustLimits, thrust_limits

__all__ = ["trim_outward", "HoverBalance", "hover_balance", "MethodComparison", "compare_methods", "EnvelopeEnd",
           "envelope_end", "largest_difference", "TrimTally", "tally", "SweepAgreement", "sweep_agreement"]


#: The trim variables that keep their value when the rotation direction is reversed.
_SYMMETRIC = ("theta_c", "theta_1s", "theta_cr", "theta")


#: The trim variables that change sign when the rotation direction is reversed.
_MIRRORED = ("phi", "theta_1c")


def trim_outward(problems: Sequence[TrimProblem], below, heli, x0, *, centre: TrimResult | None = None) -> list:
    """Trim a row of problems outwards from one start: those marked ``below`` downwards, the others upwards.

    The problems not marked are solved in their order, each from the previous solution, the first from ``x0``;
    the marked ones in reverse order, likewise from ``x0`` (two :func:`trim_sequence` runs). A trim already made
    at the start (``centre``) is placed between the two.

    Parameters
    ----------
    problems : sequence of TrimProblem
        In ascending order of the varied parameter.
    below : sequence of bool
        Per problem: on the lower side of the start (solved from the start downwards).
    heli : object
        The model, as for :func:`trim`.
    x0 : array_like, dict or TrimResult
        The start of both runs [unit of each variable].
    centre : TrimResult, optional
        The trim at the start, between the lower and the upper trims in the result (none by default).

    Returns
    -------
    list of TrimResult
        One per problem, in the order of ``problems``, with ``centre`` (when given) after the marked ones.

    Raises
    ------
    TrimError
        At the first problem that does not trim.
    """
    below = [bool(b) for b in below]
    if len(below) != len(problems):
        raise ValueError(f"{len(below)} marks for {len(problems)} problems")
    low = [p for p, b in zip(problems, below) if b]
    high = [p for p, b in zip(problems, below) if not b]
    down = trim_sequence(low[::-1], heli, x0=x0)
    up = trim_sequence(high, heli, x0=x0)
    return down[::-1] + ([centre] if centre is not None else []) + up


@dataclass(frozen=True)
class HoverBalance:
    """The force, power and yaw balance of a hover trim against momentum theory, and its mirror image.

    Attributes
    ----------
    vertical_thrust : float
        Vertical component of the main rotor force, ``-F_z cos(phi) cos(theta)`` [N].
    weight : float
        ``m g`` [N].
    download : float
        Vertical force of fuselage and horizontal tail in the downwash, ``Z_fus + Z_ht`` [N].
    thrust : float
        Main rotor thrust ``T`` [N].
    v_i : float
        The model's induced velocity [m/s].
    v_momentum : float
        Momentum theory's ``sqrt(T / (2 rho A))`` [m/s].
    power : float
        The model's main rotor power [W].
    power_momentum : float
        Ideal induced plus profile power, ``T v_mom + rho A (Omega R)^3 sigma C_D0 / 8`` [W].
    tail_moment : float
        Yaw moment of tail rotor and fin, ``l_tr abs(Y_tr + Y_vf)`` [N m].
    torque : float
        Main rotor torque ``Q_mr`` [N m].
    mirror_deviation : float
        With the rotation reversed: largest change of ``theta_c, theta_1s, theta_cr, theta`` plus the largest
        change of ``phi, theta_1c`` from their mirror images [rad].
    mirror_holds : bool
        Every such change below 1e-9 rad.
    """

    vertical_thrust: float
    weight: float
    download: float
    thrust: float
    v_i: float
    v_momentum: float
    power: float
    power_momentum: float
    tail_moment: float
    torque: float
    mirror_deviation: float
    mirror_holds: bool

    @property
    def weight_and_download(self) -> float:
        """``W + download`` [N], what the vertical thrust carries."""
        return self.weight + self.download

    def to_record(self) -> dict:
        """The fields by name and ``weight_and_download``.

        Returns
        -------
        dict
            Field name -> value [N, m/s, W, N m, rad, or bool, as documented above].
        """
        return {**self.__dict__, "weight_and_download": self.weight_and_download}


def hover_balance(hover: TrimResult, mirror: TrimResult, P) -> HoverBalance:
    """Balance the hover trim against momentum theory and compare it with the trim of the mirrored rotor.

    ``v_mom = sqrt(T / (2 rho A))`` and ``P_mom = T v_mom + rho A (Omega_nom R)^3 sigma C_D0 / 8``.

    Parameters
    ----------
    hover : TrimResult
        The hover trim (its ``outputs``: ``T_mr`` [N], ``F_mr`` [N], ``Z_fus``, ``Z_ht``, ``Y_tr``, ``Y_vf`` [N],
        ``v_i_mr`` [m/s], ``P_mr`` [W], ``Q_mr`` [N m]).
    mirror : TrimResult
        The same problem trimmed with the rotation direction reversed.
    P : analysis.helicopter.xcell.Params
        The parameters (``rho`` [kg/m³], ``A_mr`` [m²], ``Omega_nom`` [rad/s], ``R_mr`` [m], ``sigma_mr`` [-],
        ``C_D0_mr`` [-], ``l_tr`` [m], ``weight`` [N]).

    Returns
    -------
    HoverBalance
        The balances [N, m/s, W, N m] and the mirror deviation [rad].
    """
    o, v = hover.outputs, hover.values
    v_mom = math.sqrt(o["T_mr"] / (2 * P.rho * P.A_mr))
    P_mom = o["T_mr"] * v_mom + P.rho * P.A_mr * (P.Omega_nom * P.R_mr) ** 3 * P.sigma_mr * P.C_D0_mr / 8
    m = mirror.values
    deviation = (max(abs(m[k] - v[k]) for k in _SYMMETRIC) + max(abs(m[k] + v[k]) for k in _MIRRORED))
    holds = (all(abs(m[k] - v[k]) < 1e-9 for k in _SYMMETRIC) and all(abs(m[k] + v[k]) < 1e-9 for k in _MIRRORED))
    return HoverBalance(-o["F_mr"][2] * math.cos(v["phi"]) * math.cos(v["theta"]), P.weight, o["Z_fus"] + o["Z_ht"],
                        o["T_mr"], o["v_i_mr"], v_mom, o["P_mr"], P_mom, P.l_tr * abs(o["Y_tr"] + o["Y_vf"]),
                        o["Q_mr"], deviation, holds)


@dataclass(frozen=True)
class MethodComparison:
    """One trim problem solved by Newton's, the chord and Broyden's method and by scipy's ``root``.

    Attributes
    ----------
    newton, chord, broyden, scipy : TrimResult
        The four solutions from the declared initial guess.
    """

    newton: TrimResult
    chord: TrimResult
    broyden: TrimResult
    scipy: TrimResult

    @property
    def chord_ratios(self) -> np.ndarray:
        """The chord method's residual ratios ``e_{k+1}/e_k`` from its second iteration on [-]."""
        e = self.chord.residual_norms
        return e[2:] / e[1:-1]

    @property
    def chord_settled(self) -> float:
        """The median of :attr:`chord_ratios` after the first three [-], the linear rate the chord method settles
        at."""
        return np.median(self.chord_ratios[3:])

    @property
    def broyden_ratios(self) -> np.ndarray:
        """Broyden's residual ratios ``e_{k+1}/e_k`` [-]."""
        e = self.broyden.residual_norms
        return e[1:] / e[:-1]

    def difference(self, method: str) -> float:
        """Largest difference of the trim variables of ``method`` from Newton's [rad].

        Parameters
        ----------
        method : {"chord", "broyden", "scipy"}
            The solution compared.

        Returns
        -------
        float
            ``max abs(x_method - x_newton)`` [rad].
        """
        return float(np.max(np.abs(getattr(self, method).x - self.newton.x)))


def compare_methods(problem: TrimProblem, heli, newton: TrimResult | None = None) -> MethodComparison:
    """Solve one problem by the four methods from its declared initial guess.

    Parameters
    ----------
    problem : TrimProblem
        The trim problem.
    heli : object
        The model, as for :func:`trim`.
    newton : TrimResult, optional
        Newton's solution of this problem from its declared guess, when the caller has it already (solved again
        otherwise: the solve is deterministic, so either is the same).

    Returns
    -------
    MethodComparison
        The four solutions.
    """
    return MethodComparison(newton if newton is not None else trim(problem, heli, method="newton"),
                            trim(problem, heli, method="chord"), trim(problem, heli, method="broyden"),
                            trim_scipy(problem, heli))


@dataclass(frozen=True)
class EnvelopeEnd:
    """Where the level-flight trims without a power limit (ideal governor) end, and what sets that end.

    Attributes
    ----------
    speeds : ndarray
        The requested airspeeds, 1 kt apart up to twice ``V_ne`` [m/s].
    beyond : Continuation
        The ideal-governor continuation over ``speeds`` (refined towards the first failure).
    null_stop : dict
        :func:`jacobian_null_direction` at its last converged trim.
    null_end : dict
        The same at the last trim of the shorter ideal-governor sweep the study continues.
    smooth_stop : dict
        Smoothing width ``s_CT`` [-] -> the stop speed with it, for half and twice the nominal [m/s].
    V_stop_wider : float
        The stop speed with ``C_T,max,tr`` 10 % higher [m/s].
    limits : ThrustLimits
        The thrust limits at the last converged trim.
    """

    speeds: np.ndarray
    beyond: Continuation
    null_stop: dict
    null_end: dict
    smooth_stop: dict
    V_stop_wider: float
    limits: ThrustLimits

    @property
    def last(self) -> TrimResult:
        """The last converged trim of :attr:`beyond`."""
        return self.beyond.results[-1]

    @property
    def V_stop(self) -> float:
        """Its airspeed [m/s]."""
        return self.last.problem.condition.V

    @property
    def last10(self) -> list:
        """The trims of the last 10 kt before the stop."""
        return [r for r in self.beyond.results if r.problem.condition.V >= self.V_stop - 10 * KNOT]

    @property
    def column_norms(self) -> np.ndarray:
        """Column norms of the trim Jacobian at the stop, one per trim variable [unit of target per unit]."""
        return np.linalg.norm(self.null_stop["jacobian"], axis=0)

    def column(self, name: str) -> np.ndarray:
        """The Jacobian's column of one trim variable at the stop.

        Parameters
        ----------
        name : str
            A trim variable, e.g. ``"theta_cr"``.

        Returns
        -------
        ndarray
            d(target)/d(variable), one per target [unit of target per unit].
        """
        return self.null_stop["jacobian"][:, self.last.names.index(name)]

    def column_norm(self, name: str) -> float:
        """Norm of one trim variable's Jacobian column at the stop.

        Parameters
        ----------
        name : str
            A trim variable, e.g. ``"theta_cr"``.

        Returns
        -------
        float
            The 2-norm of its column [unit of target per unit].
        """
        return self.column_norms[self.last.names.index(name)]

    def other_column_norm(self, name: str) -> float:
        """The smallest Jacobian column norm at the stop of the trim variables but one.

        Parameters
        ----------
        name : str
            The trim variable left out, e.g. ``"theta_cr"``.

        Returns
        -------
        float
            The smallest 2-norm of the other columns [unit of target per unit].
        """
        return min(np.delete(self.column_norms, self.last.names.index(name)))

    def column_terms(self, name: str, *, rel: float = 1e-3) -> list:
        """The targets one trim variable's column acts on at the stop: entries above ``rel`` of its largest.

        Parameters
        ----------
        name : str
            A trim variable, e.g. ``"theta_cr"``.
        rel : float
            Threshold relative to the column's largest magnitude [-].

        Returns
        -------
        list of tuple
            ``(target, d(target)/d(variable))`` in the order of the targets [unit of target per unit].
        """
        col = self.column(name)
        return [(t, c) for t, c in zip(self.last.targets, col) if abs(c) > rel * np.max(np.abs(col))]

    def null_others(self, name: str) -> float:
        """Largest magnitude of the near-null variable direction at the stop apart from one variable.

        Parameters
        ----------
        name : str
            The trim variable left out, e.g. ``"theta_cr"``.

        Returns
        -------
        float
            The largest magnitude of the other components [-].
        """
        return max(abs(v) for k, v in self.null_stop["variables"].items() if k != name)

    @property
    def smooth_spread(self) -> float:
        """Largest distance of the stop speeds with ``s_CT`` halved and doubled from the nominal stop [m/s]."""
        return max(abs(v - self.V_stop) for v in self.smooth_stop.values())

    def shown(self, knots: Sequence[float], *, refined: int = 3) -> list:
        """The trims at chosen speeds of the 1 kt grid and the last ones of the refinement towards the failure.

        Parameters
        ----------
        knots : sequence of float
            Speeds of the grid [kt], whole knots.
        refined : int
            How many of the last trims to add [-].

        Returns
        -------
        list of TrimResult
            The trims at ``knots`` in their order, then the last ``refined`` of :attr:`beyond`.
        """
        grid = {round(r.problem.condition.V / KNOT, 6): r for r in self.beyond.results}
        return [grid[k] for k in knots] + list(self.beyond.results[-refined:])

    @property
    def K_ht_deviation(self) -> float:
        """Largest ``abs(K_ht - 1)`` of the wake switch over :attr:`last10` [-]."""
        return max(abs(r.outputs["K_ht"] - 1) for r in self.last10)

    @property
    def inflow_iterations(self) -> int:
        """The most inflow iterations of any rotor at any trim of :attr:`beyond` [-]."""
        return max(max(r.outputs["inflow_iterations"]) for r in self.beyond.results)


def envelope_end(heli, ideal: Continuation, *, refine: int = 20) -> EnvelopeEnd:
    """Continue the ideal-governor level-flight trims to twice ``V_ne`` and probe what ends them.

    At the stop the trim Jacobian (central differences) gives the near-null direction; the stop is found again
    with the smoothing width ``s_CT`` halved and doubled, and with the tail rotor's ``C_T,max,tr`` 10 % higher.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model with the ideal governor (``params``: ``V_ne`` [m/s], ``s_CT`` [-], ``C_T_max_tr`` [-]).
    ideal : Continuation
        The shorter ideal-governor sweep, up to ``V_ne``.
    refine : int
        Halvings of the step towards each failing speed [-].

    Returns
    -------
    EnvelopeEnd
        The continuation, the null directions and the stop speeds [m/s].
    """
    P = heli.params
    speeds = np.arange(0.0, 2 * P.V_ne / KNOT, 1.0) * KNOT
    beyond = continuation(level_flight(), heli, speeds, refine=refine)
    last = beyond.results[-1]
    smooth = {}
    for s_CT in (0.5 * P.s_CT, 2.0 * P.s_CT):
        smooth[s_CT] = continuation(level_flight(), heli.with_params(s_CT=s_CT), speeds,
                                    refine=refine).results[-1].problem.condition.V
    wider = continuation(level_flight(), heli.with_params(C_T_max_tr=1.1 * P.C_T_max_tr), speeds, refine=refine)
    return EnvelopeEnd(speeds, beyond, jacobian_null_direction(last, heli),
                       jacobian_null_direction(ideal.results[-1], heli), smooth,
                       wider.results[-1].problem.condition.V, thrust_limits(last.outputs, P))


def largest_difference(these: Sequence[TrimResult], those: Sequence[TrimResult], names: Sequence[str]) -> float:
    """Largest difference of the named trim variables between two rows of trims, pair by pair.

    ``max_k max_n abs(a_k[n] - b_k[n])``.

    Parameters
    ----------
    these, those : sequence of TrimResult
        Trims of the same conditions, in the same order.
    names : sequence of str
        Trim variables [rad].

    Returns
    -------
    float
        The difference [rad].
    """
    return max(max(abs(b.values[k] - t.values[k]) for k in names) for b, t in zip(these, those))


@dataclass(frozen=True)
class TrimTally:
    """How a group of trims converged.

    Attributes
    ----------
    n : int
        Trims [-].
    iterations : int
        Most iterations of any [-].
    residual : float
        Largest final residual 2-norm [m/s², rad/s²].
    tol : float
        Smallest tolerance [m/s², rad/s²].
    evaluations : int
        Model evaluations in all [-].
    converged : bool
        Every trim converged below its tolerance.
    """

    n: int
    iterations: int
    residual: float
    tol: float
    evaluations: int
    converged: bool

    def to_record(self) -> dict:
        """The fields by name.

        Returns
        -------
        dict
            Field name -> value.
        """
        return dict(self.__dict__)


def tally(trims: Sequence[TrimResult]) -> TrimTally:
    """Count a group of trims: iterations, residuals, tolerances, evaluations, convergence.

    Parameters
    ----------
    trims : sequence of TrimResult
        The trims (at least one).

    Returns
    -------
    TrimTally
        The counts.
    """
    return TrimTally(len(trims), max(r.iterations for r in trims), max(r.residual_norm for r in trims),
                     min(r.problem.tol for r in trims), sum(r.n_evals for r in trims),
                     all(r.converged and r.residual_norm < r.problem.tol for r in trims))


@dataclass(frozen=True)
class SweepAgreement:
    """Two continuations over the same speeds compared where both trimmed.

    Attributes
    ----------
    n_common : int
        Trims both made (the shorter's count) [-].
    difference : float
        Largest difference of the trim variables over those trims [rad].
    reference_evaluations : int
        Model evaluations of the reference continuation over those trims [-].
    """

    n_common: int
    difference: float
    reference_evaluations: int


def sweep_agreement(other: Continuation, reference: Continuation) -> SweepAgreement:
    """Compare a continuation with a reference one over their common trims.

    Parameters
    ----------
    other : Continuation
        E.g. Broyden's with the Jacobian reused.
    reference : Continuation
        E.g. Newton's, over the same speeds.

    Returns
    -------
    SweepAgreement
        The common count, the largest difference [rad], the reference's evaluations.
    """
    n = min(len(other.results), len(reference.results))
    d = max(float(np.abs(a.x - b.x).max()) for a, b in zip(other.results[:n], reference.results[:n]))
    return SweepAgreement(n, d, sum(r.n_evals for r in reference.results[:n]))
