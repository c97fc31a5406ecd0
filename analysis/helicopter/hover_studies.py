"""The hover case study's studies as records: the singular and the square equilibrium problems, linearization, ranks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize

from analysis.base.checks import CheckLog
from analysis.helicopter.hover_case import STATES
from analysis.helicopter.hover_equilibrium import FixedInput, ReducedEquilibrium
from analysis.numerics.controllability import RankResult, balance, ctrb_matrix, numerical_rank, obsv_matrix, pbh_test
from analysis.numerics.linearize import jacobian, linearize
from analysis.numerics.newton import DEFAULTS as NEWTON_DEFAULTS
from analysis.numerics.newton import ConvergenceError, solve

__all__ = ["moment_force_ratios", "reading_spread", "position_projector", "ContinuumStudy", "continuum_study",
           "SquareEquilibrium", "square_equilibrium", "HoverLinearization", "hover_linearization",
           "unit_directions", "log_remainder_checks", "heave_subsidence", "HoverRanks", "hover_ranks"]

#: The state indices of the positions x1 and x3 (0-based).
_POSITIONS = [0, 2]


def moment_force_ratios(model) -> dict:
    """Coefficient-by-coefficient ratios of the moment polynomials to the force polynomials of eq. (3.16).

    ``m_w / z_w`` and ``m_theta_o / z_theta_o`` for ``(c2, c1, c0)``: a common factor would be a moment arm.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).

    Returns
    -------
    dict
        Ratio name -> the three ratios ``(c2, c1, c0)`` [-].
    """
    p = model.parameters
    return {"m_w / z_w": np.array(p["m_w"].coefficients) / np.array(p["z_w"].coefficients),
            "m_theta_o / z_theta_o": np.array(p["m_theta_o"].coefficients) / np.array(p["z_theta_o"].coefficients)}


def reading_spread(model, x0, u0) -> tuple[list, float]:
    """How much the Jacobian at the operating point changes over the readings of the garbled ``m_u`` coefficient.

    The largest entry of ``[df/dx, df/du](x0, u0)`` minus that of the adopted reading, over every reading of the
    ``theta_o^2`` coefficient of ``m_u`` (the adopted one and the alternatives of the model's metadata).

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).
    x0, u0 : array_like
        The operating point [unstated units, ref. [9]].

    Returns
    -------
    readings : list of float
        The coefficients tried, the adopted one first [unstated].
    spread : float
        The largest change of a Jacobian entry [unstated].
    """
    readings = [model.parameters["m_u"].coefficients[0], *model.meta["m_u"]["alternatives"]]
    jacs = []
    for c2 in readings:
        alt = model.with_coefficients("m_u", [c2, *model.parameters["m_u"].coefficients[1:]])
        jacs.append(np.hstack(alt.exact_jacobian(x0, u0)))
    return readings, max(float(np.abs(J - jacs[0]).max()) for J in jacs)


def position_projector(n: int) -> np.ndarray:
    """The orthogonal projector onto ``span(e1, e3)`` (the positions x1, x3) in ``n`` unknowns.

    Parameters
    ----------
    n : int
        The number of unknowns (6 states, or 8 with the inputs) [-].

    Returns
    -------
    numpy.ndarray
        ``n x n``, ones at ``(0, 0)`` and ``(2, 2)`` [-].
    """
    P = np.zeros((n, n))
    P[0, 0] = P[2, 2] = 1.0
    return P


def _null_distance(null_space, n: int) -> float:
    """Frobenius norm of ``N N^T - P`` with ``P`` the projector onto ``span(e1, e3)`` [-]."""
    return float(np.linalg.norm(null_space @ null_space.T - position_projector(n)))


@dataclass(frozen=True)
class ContinuumStudy:
    """The equilibrium problem ``f(x, u0) = 0`` for the six states, and ``f(x, u) = 0`` for all eight unknowns.

    Attributes
    ----------
    jac_x : analysis.numerics.controllability.RankResult
        Numerical rank of ``df/dx`` at ``(x0, u0)`` (central differences).
    null_distance : float
        Distance of the null space of ``df/dx`` from ``span(e1, e3)``, ``norm(N N^T - P)`` [-].
    jac_xu : analysis.numerics.controllability.RankResult
        Numerical rank of ``[df/dx, df/du]`` at ``(x0, u0)``.
    jac_xu_shape : tuple of int
        Its shape (equations, unknowns) [-].
    newton_refused : bool
        Newton's method stopped for a singular Jacobian.
    newton_reason : str
        Why it stopped (``"converged"`` when it did not stop).
    gauss_newton : analysis.numerics.newton.SolveResult
        Gauss-Newton, minimum-norm, on ``f(x, u0) = 0``.
    nearest : analysis.numerics.newton.SolveResult
        Gauss-Newton with ``minimum_norm=False`` (stays at the guess's positions).
    full : analysis.numerics.newton.SolveResult
        Gauss-Newton on ``f(x, u) = 0`` for all eight unknowns.
    x0, z0 : numpy.ndarray
        The text's state and ``(x0, u0)`` [unstated].
    guess : numpy.ndarray
        The states' initial guess [unstated].
    lm_starts : list of numpy.ndarray
        Starts of scipy's Levenberg-Marquardt on ``f(x, u0) = 0`` [unstated].
    lm : list of scipy.optimize.OptimizeResult
        Its solutions.
    residual : callable
        ``f(x, u0)``.
    """

    jac_x: RankResult
    null_distance: float
    jac_xu: RankResult
    jac_xu_shape: tuple
    newton_refused: bool
    newton_reason: str
    gauss_newton: object
    nearest: object
    full: object
    x0: np.ndarray
    z0: np.ndarray
    guess: np.ndarray
    lm_starts: list
    lm: list
    residual: object

    @staticmethod
    def _xtol(result) -> float:
        # ||f|| < tol resolves the unknowns to about tol / (smallest non-zero singular value); ten times that.
        return 10 * NEWTON_DEFAULTS["tol"] / result.singular_values[result.rank - 1]

    @property
    def gn_xtol(self) -> float:
        """Ten times the resolution ``tol / sigma_r`` of the Gauss-Newton solution of ``f(x, u0) = 0`` [unstated]."""
        return self._xtol(self.gauss_newton)

    @property
    def gn_error(self) -> float:
        """Largest ``x - x0`` of the minimum-norm Gauss-Newton solution, in magnitude [unstated]."""
        return float(np.abs(self.gauss_newton.x - self.x0).max())

    @property
    def gn_null_distance(self) -> float:
        """Distance of Gauss-Newton's null directions from ``span(e1, e3)`` [-]."""
        return _null_distance(self.gauss_newton.null_space, 6)

    @property
    def nearest_positions(self) -> list:
        """``(x1, x3)`` of the solution with ``minimum_norm=False`` [unstated]."""
        return self.nearest.x[_POSITIONS].tolist()

    @property
    def nearest_rest(self) -> float:
        """Largest magnitude of ``x2, x4, theta, q`` of that solution [unstated]."""
        return float(np.abs(self.nearest.x[[1, 3, 4, 5]]).max())

    @property
    def nearest_keeps_guess(self) -> bool:
        """The positions of that solution are those of the guess (to 1e-12) and the rest within :attr:`gn_xtol`."""
        return (bool(np.allclose(self.nearest.x[_POSITIONS], self.guess[_POSITIONS], atol=1e-12))
                and self.nearest_rest < self.gn_xtol)

    @property
    def full_xtol(self) -> float:
        """Ten times the resolution of the eight-unknown Gauss-Newton solution [unstated]."""
        return self._xtol(self.full)

    @property
    def full_error(self) -> float:
        """Largest ``z - z0`` of the eight-unknown solution, in magnitude [unstated]."""
        return float(np.abs(self.full.x - self.z0).max())

    @property
    def full_null_distance(self) -> float:
        """Distance of the eight-unknown solution's null directions from ``span(e1, e3)`` [-]."""
        return _null_distance(self.full.null_space, 8)

    @property
    def full_ok(self) -> bool:
        """Converged with rank 6, at ``z0`` within :attr:`full_xtol`, null directions within 1e-12 of (e1, e3)."""
        return (self.full.converged and self.full.rank == 6 and self.full_error < self.full_xtol
                and self.full_null_distance < 1e-12)

    @property
    def lm_positions(self) -> list:
        """``(x1, x3)`` of each Levenberg-Marquardt solution [unstated]."""
        return [r.x[_POSITIONS] for r in self.lm]

    @property
    def lm_rest(self) -> float:
        """Largest magnitude of ``x2, x4, theta, q`` over the Levenberg-Marquardt solutions [unstated]."""
        return max(float(np.abs(r.x[[1, 3, 4, 5]]).max()) for r in self.lm)

    @property
    def lm_continuum(self) -> bool:
        """Every LM run succeeded with residual below 1e-12, the rest below 1e-10 and the positions of its start."""
        ok = all(r.success and np.linalg.norm(self.residual(r.x)) < 1e-12 for r in self.lm)
        return ok and self.lm_rest < 1e-10 and all(bool(np.allclose(p, s[_POSITIONS]))
                                                   for p, s in zip(self.lm_positions, self.lm_starts))


def continuum_study(model, x0, u0, guess, lm_starts) -> ContinuumStudy:
    """Solve eq. (3.17) with the input held (6 unknowns) and with all 8 unknowns, by Newton, Gauss-Newton and LM.

    ``df/dx`` has rank 4 (x1 and x3 appear in no derivative), so Newton's method refuses, Gauss-Newton
    (pseudo-inverse steps) returns the minimum-norm equilibrium and scipy's ``root(method="lm")`` one on the
    continuum ``(x1, 0, x3, 0, 0, 0)``.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).
    x0, u0 : array_like
        The text's operating point [unstated units, ref. [9]].
    guess : array_like
        Initial states of Newton and Gauss-Newton; the inputs' guess of the eight-unknown problem is
        ``(0.003, 0.004)`` [unstated].
    lm_starts : sequence of array_like
        Starts of Levenberg-Marquardt (tolerances 1e-14) [unstated].

    Returns
    -------
    ContinuumStudy
        The ranks, the solutions and their distances.
    """
    x0, u0, guess = np.asarray(x0, float), np.asarray(u0, float), np.asarray(guess, float)
    z0 = np.concatenate([x0, u0])
    fixed = FixedInput(model, u0)
    Jx, _ = jacobian(fixed, x0)
    rk_x = numerical_rank(Jx)
    J_full, _ = jacobian(model.f_xu, z0)
    rk_full = numerical_rank(J_full)
    _, _, Vh = np.linalg.svd(Jx)
    null_distance = _null_distance(Vh[rk_x.rank:].T, 6)
    names = list(STATES)
    try:
        solve(fixed, guess, names=names, scheme="central")
        refused, reason = False, "converged"
    except ConvergenceError as exc:
        refused, reason = exc.reason == "singular Jacobian", exc.reason
    gn = solve(fixed, guess, names=names, scheme="central", method="gauss-newton")
    near = solve(fixed, guess, names=names, scheme="central", method="gauss-newton", minimum_norm=False)
    full = solve(model.f_xu, np.concatenate([guess, [0.003, 0.004]]), names=names + ["B1", "theta_o"],
                 scheme="central", method="gauss-newton")
    starts = [np.asarray(s, float) for s in lm_starts]
    lm = [scipy.optimize.root(fixed, s, method="lm", options={"xtol": 1e-14, "ftol": 1e-14}) for s in starts]
    return ContinuumStudy(rk_x, null_distance, rk_full, J_full.shape, refused, reason, gn, near, full, x0, z0, guess,
                          starts, lm, fixed)


@dataclass(frozen=True)
class SquareEquilibrium:
    """The square problem of eq. (3.17) with ``x1 = x3 = 0``: Newton's and scipy's solutions and the Jacobian there.

    Attributes
    ----------
    problem : analysis.helicopter.hover_equilibrium.ReducedEquilibrium
        ``f`` as a function of ``w = (x2, x4, theta, q, B1, theta_o)``.
    w_text : numpy.ndarray
        The text's equilibrium in ``w`` [unstated].
    newton : analysis.numerics.newton.SolveResult
        Newton's solution (central differences).
    scipy : scipy.optimize.OptimizeResult
        ``scipy.optimize.root(method="hybr", tol=1e-14)``.
    jac : analysis.numerics.controllability.RankResult
        Rank of the Jacobian at Newton's solution.
    cond : float
        Its 2-norm condition number [-].
    """

    problem: ReducedEquilibrium
    w_text: np.ndarray
    newton: object
    scipy: object
    jac: RankResult
    cond: float

    @property
    def x_tol(self) -> float:
        """Ten times ``tol / sigma_min(J)``, the resolution of the unknowns at ``norm(f) < tol`` [unstated]."""
        return 10 * NEWTON_DEFAULTS["tol"] / self.jac.singular_values[-1]


def square_equilibrium(model, x0, u0, guess) -> SquareEquilibrium:
    """Solve eq. (3.17) with the positions fixed, ``x1 = x3 = 0``, by Newton and by MINPACK's hybrid method.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).
    x0, u0 : array_like
        The text's operating point [unstated units, ref. [9]].
    guess : array_like
        Initial ``w = (x2, x4, theta, q, B1, theta_o)`` [unstated].

    Returns
    -------
    SquareEquilibrium
        Both solutions and the Jacobian's rank and condition.
    """
    g = ReducedEquilibrium(model)
    w_text = np.concatenate([np.asarray(x0, float)[g.free], np.asarray(u0, float)])
    newton = g.solve(guess)
    sp = scipy.optimize.root(g, guess, method="hybr", tol=1e-14)
    Jr, _ = jacobian(g, newton.x)
    return SquareEquilibrium(g, w_text, newton, sp, numerical_rank(Jr), float(np.linalg.cond(Jr)))


@dataclass(frozen=True)
class HoverLinearization:
    """Eq. (3.18)'s first-order terms: the perturbation Jacobians and the analytic ones, at and off the point.

    Attributes
    ----------
    A, B : numpy.ndarray
        ``df/dx`` and ``df/du`` by :func:`analysis.numerics.linearize.linearize` at ``(x0, u0)`` [unstated].
    n_evals : int
        Evaluations of ``f`` [-].
    Jx, Ju : numpy.ndarray
        The analytic Jacobians at ``(x0, u0)`` [unstated].
    A_frozen, B_frozen : numpy.ndarray
        ``A(x0, u0)`` and ``B(x0, u0)`` of eq. (3.16) [unstated].
    z_off : numpy.ndarray
        A point away from the operating point [unstated].
    J_off, J_off_exact : numpy.ndarray
        Perturbation and analytic ``[df/dx, df/du]`` at ``z_off`` [unstated].
    """

    A: np.ndarray
    B: np.ndarray
    n_evals: int
    Jx: np.ndarray
    Ju: np.ndarray
    A_frozen: np.ndarray
    B_frozen: np.ndarray
    z_off: np.ndarray
    J_off: np.ndarray
    J_off_exact: np.ndarray

    @property
    def AB(self) -> np.ndarray:
        """``[A, B]`` by perturbation [unstated]."""
        return np.hstack([self.A, self.B])

    @property
    def exact(self) -> np.ndarray:
        """``[Jx, Ju]``, analytic [unstated]."""
        return np.hstack([self.Jx, self.Ju])

    @property
    def frozen(self) -> np.ndarray:
        """``[A(x0, u0), B(x0, u0)]`` [unstated]."""
        return np.hstack([self.A_frozen, self.B_frozen])


def hover_linearization(model, x0, u0, z_off) -> HoverLinearization:
    """Linearize eq. (3.16) at ``(x0, u0)`` by perturbation and analytically, and compare both at ``z_off``.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).
    x0, u0 : array_like
        The operating point [unstated units, ref. [9]].
    z_off : array_like
        ``(x, u)`` away from it, eight entries [unstated].

    Returns
    -------
    HoverLinearization
        The Jacobians.
    """
    A, B, n_evals = linearize(model.f, x0, u0)
    Jx, Ju = model.exact_jacobian(x0, u0)
    A_frozen, B_frozen = model.matrices(x0, u0)
    z_off = np.asarray(z_off, float)
    J_off, _ = jacobian(model.f_xu, z_off)
    return HoverLinearization(A, B, n_evals, Jx, Ju, A_frozen, B_frozen, z_off, J_off,
                              np.hstack(model.exact_jacobian(z_off[:6], z_off[6:])))


def unit_directions(rng, n: int, dim: int) -> np.ndarray:
    """``n`` random unit directions in ``dim`` dimensions: standard normal draws, each divided by its norm.

    Parameters
    ----------
    rng : numpy.random.Generator
        The generator (its state advances).
    n, dim : int
        Number of directions and their dimension [-].

    Returns
    -------
    numpy.ndarray
        ``n x dim``, rows of norm 1 [-].
    """
    dirs = rng.standard_normal((n, dim))
    return dirs / np.linalg.norm(dirs, axis=1, keepdims=True)


def log_remainder_checks(log: CheckLog, remainder, unit: str) -> None:
    """Log, per direction, the Taylor remainder's slope (2) and coefficient (``norm(D^2 f[d, d])/2``), eq. (3.18).

    The checks ``remainder_slope_d<k>`` (slope for eps <= 1e-3 against 2, atol 0.05) and
    ``remainder_coefficient_d<k>`` (``R(eps)/eps^2`` at the smallest eps against the second central difference,
    rtol 1e-3), alternating, direction by direction.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    remainder : analysis.numerics.taylor.TaylorRemainder
        The remainder study (``eps``, ``slopes``, ``coefficient``, ``second``).
    unit : str
        The unit of the coefficients (unstated in the source).
    """
    for k in range(len(remainder.slopes)):
        log.compare(f"remainder_slope_d{k + 1}", f"log-log slope of the Taylor remainder along direction d{k + 1} "
                    "(eps <= 1e-3)", remainder.slopes[k], 2.0, source="eq. (3.18): dropped terms are second order",
                    unit="-", atol=0.05)
        log.compare(f"remainder_coefficient_d{k + 1}", f"R(eps)/eps^2 at eps = {remainder.eps[0]:g} along d{k + 1} "
                    "against ||D^2 f[d, d]||/2 by a second central difference", remainder.coefficient[k],
                    remainder.second[k], source="eq. (3.18): the second-order term", unit=unit, rtol=1e-3)


def heave_subsidence(A) -> float:
    """The heave subsidence: the real part of the eigenvalue of ``A`` nearest ``A[3, 3]`` (the ``z_w`` entry).

    Parameters
    ----------
    A : array_like
        The linearized ``A`` of eq. (3.19) [unstated].

    Returns
    -------
    float
        The eigenvalue's real part [unstated].
    """
    A = np.asarray(A)
    eig = np.linalg.eigvals(A)
    return eig[np.argmin(np.abs(eig - A[3, 3]))].real


@dataclass(frozen=True)
class HoverRanks:
    """Controllability and observability of the hover model: ranks under three scalings, PBH, printed matrices.

    Attributes
    ----------
    ctrb, obsv : dict
        Scaling (``"raw"``, ``"columns equilibrated"``/``"rows equilibrated"``, ``"balanced states"``) -> the
        :class:`analysis.numerics.controllability.RankResult` of ``M = [B AB ... A^5 B]`` and ``O = [C; ...; CA^5]``.
    T : numpy.ndarray
        The balancing scale ``x = T z`` (powers of two) [-].
    pbh : analysis.numerics.controllability.PBHResult
        The PBH test per distinct eigenvalue.
    ctrb_printed, obsv_printed : analysis.numerics.controllability.RankResult
        Ranks of ``M`` and ``O`` from the printed ``A``, ``B`` of eq. (3.19).
    obsv_positions : analysis.numerics.controllability.RankResult
        Rank of ``O`` with ``x1`` and ``x3`` added to the outputs.
    obsv_reduced : analysis.numerics.controllability.RankResult
        Rank of ``O`` of the four-state model ``(x2, x4, theta, q)``.
    """

    ctrb: dict
    obsv: dict
    T: np.ndarray
    pbh: object
    ctrb_printed: RankResult
    obsv_printed: RankResult
    obsv_positions: RankResult
    obsv_reduced: RankResult

    @property
    def obsv_missing(self) -> int:
        """Singular values of the raw ``O`` below its rank tolerance, ``n - rank`` [-]."""
        return len(self.obsv["raw"].singular_values) - self.obsv["raw"].rank

    @property
    def ctrb_ranks(self) -> dict:
        """Scaling -> rank of ``M`` [-]."""
        return {k: r.rank for k, r in self.ctrb.items()}

    @property
    def obsv_ranks(self) -> dict:
        """Scaling -> rank of ``O`` [-]."""
        return {k: r.rank for k, r in self.obsv.items()}

    @property
    def unobservable_directions(self) -> np.ndarray:
        """The right null vectors of ``[A - lambda I; C]`` of every unobservable mode, side by side [-]."""
        unobs = self.pbh.unobservable
        return np.hstack([m.unobservable_directions for m in unobs]) if unobs else np.zeros((6, 0))

    @property
    def unobservable_span_error(self) -> float:
        """Distance of the span of :attr:`unobservable_directions` from ``span(e1, e3)`` (inf when none) [-]."""
        if not self.pbh.unobservable:
            return float("inf")
        D = self.unobservable_directions
        return float(np.linalg.norm(D @ np.linalg.pinv(D) - position_projector(6)))

    @property
    def ctrb_robust(self) -> bool:
        """The rank of ``M`` is the same under the three scalings, each kept singular value above 1e6 tol."""
        ranks = set(self.ctrb_ranks.values())
        return len(ranks) == 1 and min(r.kept_margin for r in self.ctrb.values()) > 1e6

    @property
    def obsv_robust(self) -> bool:
        """The rank of ``O`` is the same under the three scalings, with a gap ``sigma_r/sigma_(r+1)`` above 1e10."""
        ranks = set(self.obsv_ranks.values())
        return len(ranks) == 1 and min(r.gap for r in self.obsv.values()) > 1e10

    @property
    def positions_unobservable(self) -> bool:
        """Only ``lambda = 0`` fails the PBH observability test, with two directions spanning ``(x1, x3)``."""
        unobs = self.pbh.unobservable
        return (len(unobs) == 1 and abs(unobs[0].eigenvalue) < 1e-12 and self.unobservable_directions.shape[1] == 2
                and self.unobservable_span_error < 1e-12)

    def observability_erratum(self) -> str:
        """The finding on the text's observability rank 6: the computed rank, its singular values and why.

        Columns 1 and 3 of ``A`` and of ``C`` are zero, so ``e1`` and ``e3`` lie in the kernel of every block
        ``C A^k`` and ``rank O <= 4`` whatever the other entries.

        Returns
        -------
        str
            The erratum text with the raw rank, singular values 5 and 6, the tolerance and the gap [-].
        """
        r = self.obsv["raw"]
        return (f"The text states rank 6; the computed rank is {r.rank}: singular values 5-6 are "
                f"{r.singular_values[4]:.1e} and {r.singular_values[5]:.1e} against tol {r.tol:.1e}, a gap "
                f"sigma_4/sigma_5 = {r.gap:.1e}. This is structural, not numerical: columns 1 and 3 of A (x1, x3) "
                "and of C are zero, so e1 and e3 satisfy A e = 0 and C e = 0 and lie in the kernel of every block "
                "C A^k, whatever the other entries; rank O <= 6 - 2 = 4 for any A of the form (3.16) with y = "
                "[theta, x4]. Physically, the positions are pure integrators of the velocities that feed back into "
                "nothing and are not measured, so a constant position offset never shows in theta or x4. Full rank "
                "would need position outputs.")

    @property
    def pbh_deficiency(self) -> int:
        """The PBH observability deficiencies summed over the unobservable eigenvalues [-]."""
        return sum(m.obsv.deficiency for m in self.pbh.unobservable)


def hover_ranks(A, B, C, A_printed, B_printed) -> HoverRanks:
    """Rank tests of ``(A, B, C)``: ``M`` and ``O`` raw, equilibrated, balanced; PBH; the printed matrices.

    Parameters
    ----------
    A, B : array_like
        The linearized model of eq. (3.19), computed (6 x 6, 6 x 2) [unstated].
    C : array_like
        The output matrix of ``y = [theta, x4]`` (2 x 6) [-].
    A_printed, B_printed : array_like
        The matrices as printed in eq. (3.19) [unstated].

    Returns
    -------
    HoverRanks
        The ranks and the PBH result.
    """
    C = np.asarray(C)
    M, O = ctrb_matrix(A, B), obsv_matrix(A, C)
    Ab, Bb, Cb, T = balance(A, B, C)
    ctrb = {"raw": numerical_rank(M), "columns equilibrated": numerical_rank(M, equilibrate="columns"),
            "balanced states": numerical_rank(ctrb_matrix(Ab, Bb))}
    obsv = {"raw": numerical_rank(O), "rows equilibrated": numerical_rank(O, equilibrate="rows"),
            "balanced states": numerical_rank(obsv_matrix(Ab, Cb))}
    pbh = pbh_test(A, B, C, states=list(STATES))
    C_pos = np.vstack([C, np.eye(6)[_POSITIONS]])
    keep = [STATES.index(s) for s in ("x2", "x4", "theta", "q")]
    return HoverRanks(ctrb, obsv, T, pbh, numerical_rank(ctrb_matrix(A_printed, B_printed)),
                      numerical_rank(obsv_matrix(A_printed, C)), numerical_rank(obsv_matrix(A, C_pos)),
                      numerical_rank(obsv_matrix(np.asarray(A)[np.ix_(keep, keep)], C[:, keep])))
