"""The R50 hover chapter's studies as records: the implied trim attitude, heave decoupling, the Mu root locus."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.numerics.matrixstudy import slow_roots_meet, with_entries
from analysis.numerics.modes import modal_analysis, track_eigenvalues

__all__ = ["ImpliedAttitude", "implied_attitude", "log_weak_checks", "HeaveDecoupling", "heave_decoupling",
           "MuLocus", "mu_locus", "pitch_damping_cases", "phase_falls"]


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
