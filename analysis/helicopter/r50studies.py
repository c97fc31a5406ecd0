"""The R50 hover chapter's studies as records: the implied trim attitude, heave decoupling, the Mu root locus."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import control
import numpy as np

from analysis.base.checks import CheckLog
from analysis.helicopter.reducedmodel import characteristic_coefficients
from analysis.numerics.matrixstudy import eigenvalue_elasticity, mode_real_part, slow_roots_meet, with_entries
from analysis.numerics.modes import damp, modal_analysis, participation_factors, track_eigenvalues

__all__ = ["ImpliedAttitude", "implied_attitude", "gravity_attitude", "derivative_entries", "elasticities",
           "log_weak_checks", "EntryEffect",
           "entry_effect", "PitchDominance", "pitch_dominance", "HeaveDecoupling", "heave_decoupling",
           "ReducedPolynomial", "reduced_polynomial", "MuLocus", "mu_locus", "pitch_damping_cases", "StepSlope",
           "step_slope", "largest_real_parts", "DampCrossCheck", "damp_cross_check", "phase_falls"]


@dataclass(frozen=True)
class ImpliedAttitude:
    """The trim pitch attitude implied by the gravity terms of eq. (3.25): entry (1,4) and entry (2,4).

    Attributes
    ----------
    from_x : float
        ``arccos(-A_14 / g)`` (eq. 3.10: ``A_14 = -g cos(theta0)``) [rad].
    from_z : float
        ``arcsin(-A_24 / g)`` (``A_24 = -g cos(phi0) sin(theta0)`` with ``phi0 = 0``) [rad].
    tol : float
        ``half_ulp / (g sin(from_x)) + 0.5e-4 / g``: the rounding of both entries propagated [rad].
    """

    from_x: float
    from_z: float
    tol: float


def implied_attitude(A_14: float, A_24: float, g: float, half_ulp: float) -> ImpliedAttitude:
    """The attitude implied by each gravity term and the tolerance of their agreement.

    Parameters
    ----------
    A_14, A_24 : float
        Entries (1,4) and (2,4) of the state matrix [ft/s^2].
    g : float
        Gravity of the model [ft/s^2].
    half_ulp : float
        Half a unit in the last printed digit of the entries [ft/s^2].

    Returns
    -------
    ImpliedAttitude
        Both attitudes [rad] and the tolerance [rad].
    """
    from_x = np.arccos(min(1.0, -A_14 / g))
    from_z = np.arcsin(-A_24 / g)
    return ImpliedAttitude(from_x, from_z, half_ulp / (g * np.sin(from_x)) + 0.5e-4 / g)


def gravity_attitude(A_14: float, g: float) -> float:
    """The trim pitch attitude entry (1,4) implies for a given gravity, ``theta0 = arccos(-A_14 / g)`` (eq. 3.10).

    Unlike :func:`implied_attitude` the cosine is not clipped: a gravity below ``-A_14`` gives NaN.

    Parameters
    ----------
    A_14 : float
        Entry (1,4) of the state matrix, ``-g cos(theta0)`` [ft/s^2].
    g : float
        The gravity assumed [ft/s^2].

    Returns
    -------
    float
        ``theta0`` [rad].
    """
    return np.arccos(-A_14 / g)


def derivative_entries(index, forces: Mapping[str, str] | None = None,
                       states: Sequence[str] = ("u", "w", "q")) -> dict[str, tuple[int, int]]:
    """The entries of the longitudinal stability derivatives: ``"Xu"`` -> (row of u, column of u), and so on.

    Parameters
    ----------
    index : callable
        State name -> its 0-based index (``LinearModel.index``) [-].
    forces : mapping, optional
        Force or moment letter -> the state whose row holds it; by default X -> u, Z -> w, M -> q.
    states : sequence of str
        The states differentiated by, in the order of the columns listed.

    Returns
    -------
    dict
        ``"<force><state>"`` -> 0-based (row, column), force by force, each over ``states``.
    """
    forces = forces or {"X": "u", "Z": "w", "M": "q"}
    return {f"{f}{s}": (index(row), index(s)) for f, row in forces.items() for s in states}


def elasticities(A, entries: Mapping[str, tuple]) -> dict[str, float]:
    """The eigenvalue elasticity of every named entry (:func:`analysis.numerics.matrixstudy.eigenvalue_elasticity`).

    Parameters
    ----------
    A : array_like
        The state matrix [ft-based units].
    entries : mapping
        Name -> 0-based (row, column) [-].

    Returns
    -------
    dict
        Name -> elasticity [-], in the order of ``entries``.
    """
    return {name: eigenvalue_elasticity(A, i, j) for name, (i, j) in entries.items()}


def log_weak_checks(log: CheckLog, entries: Mapping[str, tuple], elasticity: Mapping[str, float],
                    claimed: Sequence[str], weak: float) -> None:
    """Log ``weak_<name>`` for every derivative the text calls weak: its eigenvalue elasticity below ``weak``.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    entries : mapping
        Derivative name -> 0-based (row, column) in the state matrix [-].
    elasticity : mapping
        Name -> eigenvalue elasticity (:func:`analysis.numerics.matrixstudy.eigenvalue_elasticity`) [-].
    claimed : sequence of str
        The derivatives called weak, in the order checked.
    weak : float
        The threshold [-].
    """
    for name in claimed:
        i, j = entries[name]
        log.property(f"weak_{name}", f"eigenvalue elasticity of {name} (entry ({i + 1},{j + 1})) [-]",
                     elasticity[name], elasticity[name] < weak, f"< {weak} (weak at hover)",
                     source="Sect. 3.5 text", unit="-")


@dataclass(frozen=True)
class EntryEffect:
    """The real part of one mode's eigenvalue with an entry of the state matrix as published and set to zero.

    Attributes
    ----------
    before : float
        ``Re(lambda)`` of the mode in the published model [1/s].
    after : float
        ``Re(lambda)`` of the mode with the entry zeroed [1/s].
    """

    before: float
    after: float


def entry_effect(A, states: Sequence[str], entry: tuple, mode: str) -> EntryEffect:
    """How much one entry moves the real part of a named hover mode: ``Re(lambda)`` with ``A[entry]`` and with 0.

    Parameters
    ----------
    A : array_like
        The hover state matrix [ft-based units].
    states : sequence of str
        Its states.
    entry : tuple of int
        The entry, 0-based [-].
    mode : str
        The mode's name (:func:`analysis.numerics.modes.modal_analysis`, hover names).

    Returns
    -------
    EntryEffect
        Both real parts [1/s].
    """
    A = np.asarray(A)
    before = modal_analysis(A, states, flight="hover")[mode].eigenvalue.real
    return EntryEffect(before, mode_real_part(with_entries(A, {tuple(entry): 0.0}), states, mode, flight="hover"))


@dataclass(frozen=True)
class PitchDominance:
    """The pitch damping against the other modes' eigenvalues.

    Attributes
    ----------
    damping : float
        ``abs(Mq/Iyy)``, the diagonal entry of the pitch rate [1/s].
    others : float
        The largest ``abs(lambda)`` of the eigenvalues other than the one with the smallest real part [1/s].
    """

    damping: float
    others: float

    @property
    def ratio(self) -> float:
        """``damping / others`` [-]."""
        return self.damping / self.others

    def dominates(self, factor: float) -> bool:
        """Whether ``damping > factor * others``.

        Parameters
        ----------
        factor : float
            The margin [-].

        Returns
        -------
        bool
            The comparison.
        """
        return bool(self.damping > factor * self.others)


def pitch_dominance(A, q: int) -> PitchDominance:
    """``abs(A[q, q])`` against the largest ``abs(lambda)`` of the eigenvalues left when the most negative is removed.

    Parameters
    ----------
    A : array_like
        The hover state matrix [ft-based units].
    q : int
        The pitch rate's index, 0-based [-].

    Returns
    -------
    PitchDominance
        Both magnitudes [1/s].
    """
    A = np.asarray(A)
    lam = participation_factors(A)[0]
    others = np.abs(np.delete(lam, np.argmin(lam.real)))
    return PitchDominance(abs(A[q, q]), others.max())


@dataclass(frozen=True)
class HeaveDecoupling:
    """The full hover model against the heave-decoupled approximation: ``[u, q, theta]`` plus the root ``Zw``.

    Attributes
    ----------
    modes : analysis.numerics.modes.ModalAnalysis
        Modes of the full model.
    reduced : analysis.numerics.modes.ModalAnalysis
        Modes of the reduced model (eq. 3.26).
    A_reduced : numpy.ndarray
        The reduced matrix [ft-based units].
    full, approx : numpy.ndarray
        Eigenvalues of the full model and of the approximation, sorted (``numpy.sort_complex``) [1/s].
    """

    modes: object
    reduced: object
    A_reduced: np.ndarray
    full: np.ndarray
    approx: np.ndarray

    @property
    def largest_difference(self) -> float:
        """``max(abs(full - approx) / abs(full))`` [-]."""
        return float(np.max(np.abs(self.full - self.approx) / np.abs(self.full)))


def heave_decoupling(A, states: Sequence[str], keep: Sequence[int], heave: int) -> HeaveDecoupling:
    """Modal analysis of the full model and of the reduced ``keep`` block, with the heave root ``A[heave, heave]``.

    Parameters
    ----------
    A : array_like
        The hover state matrix [ft-based units].
    states : sequence of str
        Its states.
    keep : sequence of int
        The states of the reduced model (``u, q, theta``), 0-based [-].
    heave : int
        The heave state's index; its diagonal entry is the decoupled heave root [1/s].

    Returns
    -------
    HeaveDecoupling
        Both modal analyses and the eigenvalues.
    """
    A = np.asarray(A)
    modes = modal_analysis(A, states, flight="hover")
    A_red = A[np.ix_(keep, keep)]
    reduced = modal_analysis(A_red, [states[k] for k in keep], flight="hover")
    return HeaveDecoupling(modes, reduced, A_red, np.sort_complex(modes.eigenvalues),
                           np.sort_complex(np.concatenate([reduced.eigenvalues, [A[heave, heave]]])))


@dataclass(frozen=True)
class ReducedPolynomial:
    """The characteristic polynomial of the reduced model ``[u, q, theta]`` (eq. 3.26) two ways.

    Attributes
    ----------
    Xu, Xq : float
        ``Xu/m`` [1/s] and ``Xq/m`` [ft/(s rad)], entries (u, u) and (u, q).
    Mu, Mq : float
        ``Mu/Iyy`` [rad/(ft s)] and ``Mq/Iyy`` [1/s], entries (q, u) and (q, q).
    g : float
        ``-A[u, theta]``, the gravity term [ft/s^2].
    formula : numpy.ndarray
        ``[1, a2, a1, a0]`` of eq. (3.27) from those entries [1/s^k].
    matrix : numpy.ndarray
        ``numpy.poly`` of the reduced matrix [1/s^k].
    """

    Xu: float
    Xq: float
    Mu: float
    Mq: float
    g: float
    formula: np.ndarray
    matrix: np.ndarray


def reduced_polynomial(A, A_reduced, u: int, q: int, theta: int) -> ReducedPolynomial:
    """Eq. (3.27) from the entries of the full matrix against ``det(sI - A_reduced)``.

    Parameters
    ----------
    A : array_like
        The hover state matrix [ft-based units].
    A_reduced : array_like
        The reduced matrix of eq. (3.26) [ft-based units].
    u, q, theta : int
        The indices of the forward speed, pitch rate and pitch attitude in ``A``, 0-based [-].

    Returns
    -------
    ReducedPolynomial
        The entries and both coefficient vectors.
    """
    A = np.asarray(A)
    Xu, Xq, Mu, Mq = A[u, u], A[u, q], A[q, u], A[q, q]
    g = -A[u, theta]
    return ReducedPolynomial(Xu, Xq, Mu, Mq, g, characteristic_coefficients(Xu, Xq, Mu, Mq, g), np.poly(A_reduced))


@dataclass(frozen=True)
class MuLocus:
    """The roots of the reduced model (eq. 3.26) as ``Mu/Iyy`` goes from 0 to its published value (Fig. 3.2).

    Attributes
    ----------
    A : numpy.ndarray
        The reduced matrix [ft-based units].
    entry : tuple of int
        The entry of ``Mu/Iyy`` in it, 0-based [-].
    grid : numpy.ndarray
        Its values [rad/(ft s)].
    tracks : numpy.ndarray
        The roots per step, one branch per column [1/s].
    meet : float
        The value at which the two slow roots meet on the real axis [rad/(ft s)].
    """

    A: np.ndarray
    entry: tuple
    grid: np.ndarray
    tracks: np.ndarray
    meet: float

    @property
    def pitch_branch(self) -> int:
        """The branch of the pitch root: the leftmost at ``Mu = 0`` [-]."""
        return int(np.argmin(self.tracks[0].real))

    @property
    def slow_branches(self) -> list[int]:
        """The other two branches [-]."""
        return [k for k in range(3) if k != self.pitch_branch]

    @property
    def pitch_shift(self) -> float:
        """The pitch root's movement over the sweep relative to its start [-]."""
        p = self.pitch_branch
        return abs(self.tracks[-1, p] - self.tracks[0, p]) / abs(self.tracks[0, p])

    @property
    def after_meeting(self) -> np.ndarray:
        """The first slow branch beyond ``1.001`` times the meeting value [1/s]."""
        return self.tracks[self.grid > self.meet * 1.001][:, self.slow_branches[0]]

    @property
    def pair_moves_right(self) -> bool:
        """After meeting the pair is complex, its real part increases at every step and ends positive."""
        after = self.after_meeting
        re = after.real
        return bool(np.all(np.abs(after.imag) > 0) and np.all(np.diff(re) > 0) and re[-1] > 0)


def mu_locus(A_reduced, entry: tuple, Mu: float, n: int = 401) -> MuLocus:
    """Track the roots of the reduced model over ``Mu/Iyy`` in ``linspace(0, Mu, n)`` and find where the slow meet.

    Parameters
    ----------
    A_reduced : array_like
        The reduced matrix of eq. (3.26) [ft-based units].
    entry : tuple of int
        The entry of ``Mu/Iyy``, 0-based [-].
    Mu : float
        Its published value [rad/(ft s)].
    n : int
        Steps of the sweep [-].

    Returns
    -------
    MuLocus
        The tracks and the meeting value (Brent's method from 1e-12 to ``Mu``, xtol 1e-14).
    """
    A_reduced = np.asarray(A_reduced)
    grid = np.linspace(0.0, Mu, n)
    tracks = track_eigenvalues(with_entries(A_reduced, {tuple(entry): x}) for x in grid)
    return MuLocus(A_reduced, tuple(entry), grid, tracks, slow_roots_meet(A_reduced, entry, 1e-12, Mu, xtol=1e-14))


def pitch_damping_cases(A, states: Sequence[str], entry: tuple, factors: Sequence[float]) -> list:
    """Modal analyses with the pitch damping ``Mq/Iyy`` scaled by each factor (Fig. 3.3).

    Parameters
    ----------
    A : array_like
        The hover state matrix [ft-based units].
    states : sequence of str
        Its states.
    entry : tuple of int
        The entry of ``Mq/Iyy``, 0-based [-].
    factors : sequence of float
        Scale factors [-].

    Returns
    -------
    list of analysis.numerics.modes.ModalAnalysis
        One per factor.
    """
    A = np.asarray(A)
    return [modal_analysis(with_entries(A, {tuple(entry): f * A[entry]}), states, flight="hover") for f in factors]


@dataclass(frozen=True)
class StepSlope:
    """The initial slope of a simulated unit step read off against the control power, with its tolerance.

    Attributes
    ----------
    read : float
        The slope read off the simulated response [unit of the state/s per unit input].
    expected : float
        The control power ``B[state, input]`` [unit of the state/s per unit input].
    tol : float
        ``2 dt^2 / 3 * abs((A A B)[state, input])``: twice the error ``-dt^2/3`` times the third derivative at 0,
        ``(A^2 B)[state, input]``, of the difference formula ``(-3 x0 + 4 x1 - x2) / (2 dt)`` [unit of the state/s
        per unit input].
    """

    read: float
    expected: float
    tol: float


def step_slope(responses, A, B, state: str, index: int, column: int = 0) -> StepSlope:
    """The initial slope of one state in the step response of one input against ``B[index, column]``.

    Parameters
    ----------
    responses : analysis.numerics.responses.Responses
        The responses; ``responses.inputs[column]`` is the input's.
    A, B : array_like
        The state and input matrices [ft-based units].
    state : str
        The state's name in that response.
    index : int
        The state's index in ``A`` and ``B``, 0-based [-].
    column : int
        The input's index, 0-based [-].

    Returns
    -------
    StepSlope
        The slope read off, the control power and the tolerance.
    """
    A, B = np.asarray(A), np.asarray(B)
    r = responses.inputs[column]
    return StepSlope(r.initial_slope[r.states.index(state)], B[index, column],
                     2 * (r.t[1] ** 2) / 3 * abs((A @ A @ B)[index, column]))


def largest_real_parts(cases) -> list[float]:
    """The largest real part of the eigenvalues of each case [1/s].

    Parameters
    ----------
    cases : sequence of analysis.numerics.modes.ModalAnalysis
        The modal analyses (:func:`pitch_damping_cases`).

    Returns
    -------
    list of float
        ``max(Re(lambda))`` per case [1/s].
    """
    return [float(np.max(mt.eigenvalues.real)) for mt in cases]


@dataclass(frozen=True)
class DampCrossCheck:
    """Natural frequencies of the state matrix by :func:`analysis.numerics.modes.damp` and by python-control.

    Attributes
    ----------
    ours : numpy.ndarray
        ``abs(lambda)`` from :func:`analysis.numerics.modes.damp`, sorted [rad/s].
    control : numpy.ndarray
        ``control.damp`` of the state-space system, sorted [rad/s].
    """

    ours: np.ndarray
    control: np.ndarray


def damp_cross_check(A, B) -> DampCrossCheck:
    """Both natural-frequency routines on ``(A, B)`` with all states as outputs, ``wn = abs(lambda)``.

    Parameters
    ----------
    A, B : array_like
        The state and input matrices [ft-based units].

    Returns
    -------
    DampCrossCheck
        Both sorted frequency vectors [rad/s].
    """
    A, B = np.asarray(A), np.asarray(B)
    n, m = B.shape
    wn_pc, _, _ = control.damp(control.ss(A, B, np.eye(n), np.zeros((n, m))), doprint=False)
    wn_ours, _ = damp(np.linalg.eigvals(A))
    return DampCrossCheck(np.sort(wn_ours), np.sort(wn_pc))


def phase_falls(phase_deg) -> int:
    """How often a phase curve falls through -180 deg: steps from above -180 to at or below it [-].

    Parameters
    ----------
    phase_deg : array_like
        Phase over increasing frequency [deg].

    Returns
    -------
    int
        The number of such steps.
    """
    ph = np.asarray(phase_deg)
    return int(np.sum((ph[:-1] > -180.0) & (ph[1:] <= -180.0)))
