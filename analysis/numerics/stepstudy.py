"""Step-size study of the perturbation Jacobian: truncation against round-off, against an independent reference.

The reference is a Richardson-extrapolated central difference: central differences at steps ``h, h/2, h/4, ...``
combined to cancel the ``h^2, h^4, ...`` terms of their error expansion (Romberg's tableau). It uses steps far
larger than the production steps, so its round-off is far smaller, and its truncation error is of high order; its
own error is estimated from the last two columns of the tableau and from a second reference at another base step.
(A complex-step derivative would be exact to round-off but needs model code that accepts complex numbers; the
nonlinear model converts to float.)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from analysis.numerics.linearize import default_steps, jacobian

__all__ = ["richardson_jacobian", "RichardsonResult", "StepStudy", "step_study", "relative_error"]


@dataclass
class RichardsonResult:
    """A Richardson-extrapolated Jacobian.

    Attributes
    ----------
    J : ndarray, shape (m, n)
        The extrapolated Jacobian [unit of y_i per unit of x_j].
    error : ndarray, shape (m, n)
        ``|T[k, k] - T[k, k-1]|``: the change made by the last extrapolation, an estimate of the error [unit of J].
    n_evals : int
        Evaluations of ``f`` made (``2 n levels``).
    steps : ndarray, shape (n,)
        Base step per variable [unit of the variable].
    levels : int
        Number of central differences combined.
    """

    J: np.ndarray
    error: np.ndarray
    n_evals: int
    steps: np.ndarray
    levels: int


def richardson_jacobian(f: Callable[[np.ndarray], np.ndarray], x0, steps, *, levels: int = 4,
                        ratio: float = 2.0) -> RichardsonResult:
    """Jacobian by Richardson extrapolation of central differences.

    Parameters
    ----------
    f : callable
        ``f(x) -> y``.
    x0 : array_like, shape (n,)
        Point of linearization [unit of each variable].
    steps : array_like, shape (n,)
        Base step per variable [unit of x_i]; the differences use ``steps / ratio^k``, ``k = 0..levels-1``.
    levels : int
        Number of central differences combined; the truncation error is ``O(h^(2 levels))``.
    ratio : float
        Step reduction per level [-].

    Returns
    -------
    RichardsonResult
        The Jacobian, its error estimate, the evaluation count, the base steps and the levels.

    Raises
    ------
    ValueError
        When a step is not positive, the steps do not match ``x0``, or ``levels`` is below 2.
    """
    x0 = np.asarray(x0, float)
    h = np.asarray(steps, float)
    if h.shape != x0.shape or np.any(h <= 0):
        raise ValueError("steps must be positive, one per variable")
    if levels < 2:
        raise ValueError("levels must be at least 2")
    cols, errs, n = [], [], 0
    for i in range(x0.size):
        T = []
        for k in range(levels):
            hk = h[i] / ratio ** k
            xp, xm = x0.copy(), x0.copy()
            xp[i] += hk
            xm[i] -= hk
            row = [(np.asarray(f(xp), float) - np.asarray(f(xm), float)) / (2 * hk)]
            n += 2
            for j in range(1, k + 1):
                fac = ratio ** (2 * j)
                row.append(row[j - 1] + (row[j - 1] - T[k - 1][j - 1]) / (fac - 1.0))
            T.append(row)
        cols.append(T[-1][-1])
        errs.append(np.abs(T[-1][-1] - T[-1][-2]))
    return RichardsonResult(J=np.column_stack(cols), error=np.column_stack(errs), n_evals=n, steps=h,
                            levels=levels)


def relative_error(J, J_ref) -> tuple[float, np.ndarray]:
    """Error of ``J`` against ``J_ref`` relative to the size of each row of ``J_ref``.

    Rows of a state matrix have different units (m/s^2, rad/s^2, rad/s), so each row is scaled by its largest
    reference entry: ``e_ij = |J_ij - Jref_ij| / max_k |Jref_ik|`` [-] (a zero row of ``J_ref`` is not scaled).

    Parameters
    ----------
    J : array_like, shape (m, n)
        The Jacobian judged [unit of row i per unit of column j].
    J_ref : array_like, shape (m, n)
        The reference, in the same units.

    Returns
    -------
    worst : float
        ``max_ij e_ij``.
    per_column : ndarray, shape (n,)
        ``max_i e_ij`` (which variable's perturbation is least accurate).
    """
    J, J_ref = np.asarray(J, float), np.asarray(J_ref, float)
    scale = np.max(np.abs(J_ref), axis=1, keepdims=True)
    scale[scale == 0] = 1.0
    e = np.abs(J - J_ref) / scale
    return float(e.max()), e.max(axis=0)


@dataclass
class StepStudy:
    """Errors of forward and central differences against a reference, over a range of steps.

    Attributes
    ----------
    rel_steps : ndarray
        Step parameter ``s``: the step of variable i is ``max(s, s |x_i|)`` [unit of x_i] (the rule of
        :func:`analysis.numerics.linearize.default_steps` with ``rel_step = abs_step = s``).
    errors : dict
        ``{"forward": ndarray, "central": ndarray}``: worst relative error per step (:func:`relative_error`).
    column_errors : dict
        Same, per variable: arrays of shape (len(rel_steps), n).
    n_evals : dict
        Evaluations per Jacobian for each scheme.
    """

    rel_steps: np.ndarray
    errors: dict
    column_errors: dict
    n_evals: dict

    def best(self, scheme: str) -> tuple[float, float]:
        """Step with the smallest error and that error.

        Parameters
        ----------
        scheme : {"forward", "central"}
            The difference scheme.

        Returns
        -------
        step, error : float, float
            The step parameter ``s`` [-] and its worst relative error [-].
        """
        k = int(np.argmin(self.errors[scheme]))
        return float(self.rel_steps[k]), float(self.errors[scheme][k])

    def error_at(self, scheme: str, s: float) -> float:
        """Error at the step of the study nearest to ``s`` (log scale).

        Parameters
        ----------
        scheme : {"forward", "central"}
            The difference scheme.
        s : float
            Step parameter [-].

        Returns
        -------
        float
            Worst relative error there [-].
        """
        k = int(np.argmin(np.abs(np.log(self.rel_steps) - np.log(s))))
        return float(self.errors[scheme][k])

    def slope(self, scheme: str, lo: float, hi: float) -> float:
        """Least-squares slope of log error against log step for steps in ``[lo, hi]`` [-].

        About 1 (forward) or 2 (central) where truncation dominates, about -1 where round-off does.

        Parameters
        ----------
        scheme : {"forward", "central"}
            The difference scheme.
        lo, hi : float
            Range of the step parameter [-], inclusive.

        Returns
        -------
        float
            The slope of ``log10(error)`` against ``log10(step)`` [-].
        """
        sel = (self.rel_steps >= lo) & (self.rel_steps <= hi)
        return float(np.polyfit(np.log10(self.rel_steps[sel]), np.log10(self.errors[scheme][sel]), 1)[0])

    def slope_spread(self, scheme: str, lo: float, hi: float, roundoff_below: float = 1e-9,
                     floor: float = 0.0) -> float:
        """How far :meth:`slope` can move between machines: a bound from its conditioning [-].

        Another processor (another BLAS kernel, another libm) changes the rounding errors of the differences, not
        their truncation errors. Rounding contributes ``e_r(s) = C / s`` to the error at step ``s``; ``C`` is read
        off the round-off range of this study (the largest ``e(t) t`` over the steps ``t <= roundoff_below``). A
        change of the rounding errors by up to their size on each of two machines moves ``log10 e(s)`` by at most
        ``log10(1 + 2 min(1, e_r / e))``, and the least-squares slope by the sum of those moves weighted by
        ``|x_i - mean(x)| / sum((x_j - mean(x))^2)``, ``x = log10 s``. The reference's own error ``floor``, itself
        computed with rounding, is added to ``e_r``.

        Parameters
        ----------
        scheme : {"forward", "central"}
            The difference scheme.
        lo, hi : float
            Range of the step parameter [-] of the slope, inclusive.
        roundoff_below : float
            Steps at or below this [-] are round-off dominated (they estimate ``C``).
        floor : float
            The reference's own relative error [-] (e.g. two references against each other).

        Returns
        -------
        float
            The bound on the slope's movement [-].
        """
        e, s = self.errors[scheme], self.rel_steps
        low = s <= roundoff_below
        if not low.any():
            raise ValueError(f"no step at or below {roundoff_below:g}: the round-off level cannot be estimated")
        c = float(np.max(e[low] * s[low]))
        sel = (s >= lo) & (s <= hi)
        x = np.log10(s[sel])
        w = np.abs(x - x.mean()) / np.sum((x - x.mean()) ** 2)
        rho = np.minimum(1.0, (c / s[sel] + floor) / e[sel])
        return float(np.sum(w * np.log10(1.0 + 2.0 * rho)))


def step_study(f: Callable[[np.ndarray], np.ndarray], x0, J_ref, rel_steps: Sequence[float]) -> StepStudy:
    """Error of forward and central difference Jacobians of ``f`` at ``x0`` against ``J_ref``, per step.

    Parameters
    ----------
    f : callable
        ``f(x) -> y``.
    x0 : array_like, shape (n,)
        Point of linearization [unit of each variable].
    J_ref : array_like, shape (m, n)
        Reference Jacobian (e.g. :func:`richardson_jacobian`) [unit of y_i per unit of x_j].
    rel_steps : sequence of float
        Step parameters ``s`` [-]: variable i is perturbed by ``max(s, s |x_i|)`` [unit of x_i].

    Returns
    -------
    StepStudy
        Worst and per-variable relative errors of each scheme at each step, and the evaluations per Jacobian.
    """
    x0 = np.asarray(x0, float)
    rel_steps = np.asarray(rel_steps, float)
    errors, colerr, nev = {}, {}, {}
    f0 = np.asarray(f(x0), float)
    for scheme in ("forward", "central"):
        e, ce = [], []
        for s in rel_steps:
            J, n = jacobian(f, x0, default_steps(x0, scheme, rel_step=s, abs_step=s), scheme=scheme,
                            f0=f0 if scheme == "forward" else None)
            w, c = relative_error(J, J_ref)
            e.append(w)
            ce.append(c)
        errors[scheme], colerr[scheme] = np.array(e), np.array(ce)
        nev[scheme] = n + (1 if scheme == "forward" else 0)
    return StepStudy(rel_steps=rel_steps, errors=errors, column_errors=colerr, n_evals=nev)
