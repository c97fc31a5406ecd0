"""Sequences of trims: continuation in speed (or any parameter), each trim started from the last."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.trim.problems import TrimProblem
from analysis.helicopter.trim.solve import TrimError, TrimResult, trim

__all__ = ["trim_sequence", "Continuation", "continuation"]


def trim_sequence(problems: Sequence[TrimProblem], heli, x0=None, method: str = "newton") -> list:
    """Trim a sequence of problems, each started from the previous solution (continuation in any parameter:
    collective, speed, sideslip, turn rate).

    Unlike :func:`continuation`, which records the first failure and stops (to locate the edge of an envelope),
    this raises: use it where every trim must converge (a chapter's build then stops).

    Parameters
    ----------
    problems : sequence of TrimProblem
        In the order to solve them; neighbours should be close.
    heli : object
        The model, as for :func:`trim`.
    x0 : array_like, dict or TrimResult, optional
        Initial guess of the first trim (as for :func:`trim`) [unit of each variable].
    method : {"newton", "chord", "broyden", "gauss-newton"}
        The iteration of every trim.

    Returns
    -------
    list of TrimResult
        One per problem, in order.

    Raises
    ------
    TrimError
        At the first problem that does not trim (its message names the problem and its condition).
    """
    out = []
    guess = x0
    for prob in problems:
        res = trim(prob, heli, method=method, x0=guess)
        out.append(res)
        guess = res
    return out


@dataclass
class Continuation:
    """A sequence of trims, each started from the last.

    Attributes
    ----------
    speeds : ndarray
        Requested airspeeds [m/s].
    results : list of TrimResult
        Converged trims, in order (fewer than ``speeds`` if the sweep stopped).
    failure : TrimError or None
        The error at the first speed that did not trim.
    failed_speed : float or None
        That speed [m/s].
    """

    speeds: np.ndarray
    results: list
    failure: TrimError | None = None
    failed_speed: float | None = None

    @property
    def V(self) -> np.ndarray:
        """Speeds of the converged trims [m/s]."""
        return np.array([r.problem.condition.V for r in self.results])

    def value(self, name: str) -> np.ndarray:
        """A trim variable against speed.

        Parameters
        ----------
        name : str
            A trim variable (``theta_c``, ``theta``, ``omega_i`` ...).

        Returns
        -------
        ndarray
            Its value at each converged trim [its unit], in the order of :attr:`results`.
        """
        return np.array([r.values[name] for r in self.results])

    def output(self, name: str) -> np.ndarray:
        """A model output against speed.

        Parameters
        ----------
        name : str
            A key of :meth:`analysis.helicopter.xcell.Helicopter.outputs` (``P_mr``, ``T_mr`` ...).

        Returns
        -------
        ndarray
            Its value at each converged trim [its unit], in the order of :attr:`results`.
        """
        return np.array([r.outputs[name] for r in self.results])

    @property
    def n_evals(self) -> int:
        return sum(r.n_evals for r in self.results)


def continuation(problem: TrimProblem, heli, speeds: Sequence[float], method: str = "newton",
                 x0=None, *, refine: int = 0, reuse_jacobian: bool = True,
                 predictor: str | None = None) -> Continuation:
    """Trim at each speed in turn, each started from the previous solution (Sect. 3.2's remedy for the initial
    guess); stops at the first failure and records it.

    Parameters
    ----------
    problem : TrimProblem
        Template; its condition's ``V`` is replaced by each speed [m/s].
    heli : object
        The model, as for :func:`trim`.
    speeds : sequence of float
        Airspeeds [m/s], increasing.
    method : {"newton", "chord", "broyden", "gauss-newton"}
        The iteration of every trim.
    x0 : array_like, dict or TrimResult, optional
        Initial guess of the first trim (as for :func:`trim`) [unit of each variable].
    refine : int
        After a failure, up to this many halvings of the speed step towards the failing speed (to locate the edge
        of the envelope); the refined trims are appended to ``results``.
    reuse_jacobian : bool
        With ``chord`` or ``broyden``, start each trim from the last Jacobian of the previous one (no Jacobian is
        formed by differences unless a step fails to reduce the residual).
    predictor : {None, "secant"}
        Initial guess of each trim: the previous solution (None), or its linear extrapolation in speed through the
        two previous solutions (``secant``; the first two trims start from the previous solution).

    Returns
    -------
    Continuation
        The converged trims in order (refined trims appended), and the first failure with its speed.

    Raises
    ------
    ValueError
        For a predictor other than None and ``"secant"``.
    """
    if predictor not in (None, "secant"):
        raise ValueError(f"predictor must be None or 'secant', got {predictor!r}")
    speeds = np.asarray(speeds, dtype=float)
    out = Continuation(speeds=speeds, results=[])
    guess = x0
    reuse = reuse_jacobian and method in ("chord", "broyden")
    for V in speeds:
        J0 = guess.jacobian if reuse and isinstance(guess, TrimResult) else None
        start = guess
        if predictor == "secant" and len(out.results) >= 2:
            r1, r2 = out.results[-1], out.results[-2]
            V1, V2 = r1.problem.condition.V, r2.problem.condition.V
            start = r1.x + (float(V) - V1) / (V1 - V2) * (r1.x - r2.x) if V1 != V2 else r1.x
        try:
            res = trim(problem.at(V=float(V)), heli, method=method, x0=start, jacobian0=J0)
        except TrimError as exc:
            out.failure, out.failed_speed = exc, float(V)
            break
        out.results.append(res)
        guess = res
    if out.failure is not None and out.results and refine > 0:
        lo, hi = out.results[-1].problem.condition.V, out.failed_speed
        for _ in range(refine):
            mid = 0.5 * (lo + hi)
            try:
                res = trim(problem.at(V=mid), heli, method=method, x0=out.results[-1])
            except TrimError as exc:
                hi, out.failure, out.failed_speed = mid, exc, mid
                continue
            out.results.append(res)
            lo = mid
    return out


