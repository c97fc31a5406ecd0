"""The remainder of a first-order Taylor expansion along directions: its order, its coefficient, its size."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

__all__ = ["TaylorRemainder", "taylor_remainder"]


@dataclass(frozen=True)
class TaylorRemainder:
    """The remainder ``R(eps) = norm(f(z0 + eps d) - J eps d)`` of a linearization along unit directions ``d``.

    Attributes
    ----------
    eps : numpy.ndarray
        The distances eps [unit of z].
    directions : numpy.ndarray, shape (k, n)
        The directions d, one per row [-].
    remainder : numpy.ndarray, shape (k, len(eps))
        ``R(eps)`` per direction [unit of f].
    slopes : list of float
        Log-log slope of ``R`` fitted over ``eps <= fit_max`` per direction [-]; 2 for a second-order remainder.
    second : numpy.ndarray, shape (k,)
        ``norm(D^2 f[d, d]) / 2`` by a second central difference of step ``h2`` per direction [unit of f].
    coefficient : numpy.ndarray, shape (k,)
        ``R(eps_0) / eps_0^2`` at the smallest eps per direction [unit of f]; equals ``second`` to second order.
    relative : numpy.ndarray, shape (k, len(eps))
        ``R(eps) / norm(J eps d)`` [-].
    eps_1pct : list of float
        log10 of the eps at which ``relative`` reaches 1 %, interpolated in log-log per direction [-].
    slopes_high : list of float
        Log-log slope over ``eps >= high_min`` per direction [-], where higher-order terms begin to count.
    """

    eps: np.ndarray
    directions: np.ndarray
    remainder: np.ndarray
    slopes: list
    second: np.ndarray
    coefficient: np.ndarray
    relative: np.ndarray
    eps_1pct: list
    slopes_high: list

    @property
    def eps_at_1pct(self) -> list:
        """The eps at which ``relative`` reaches 1 %, ``10**e`` of :attr:`eps_1pct` per direction [unit of z]."""
        return [10 ** e for e in self.eps_1pct]


def taylor_remainder(f: Callable, z0, J, directions, eps, *, fit_max: float = 1e-3, high_min: float = 1e-2,
                     h2: float = 1e-3) -> TaylorRemainder:
    """Evaluate the first-order Taylor remainder of ``f`` about ``z0`` along each direction (eq. 3.18's dropped terms).

    ``R(eps) = norm(f(z0 + eps d) - J (eps d))``, expected ``~ norm(D^2 f[d, d]) eps^2 / 2`` when
    ``f(z0) = 0``; the second derivative is estimated independently by
    ``(f(z0 + h2 d) - 2 f(z0) + f(z0 - h2 d)) / (2 h2^2)``.

    Parameters
    ----------
    f : callable
        ``f(z) -> ndarray`` [unit of f].
    z0 : array_like, shape (n,)
        The expansion point, ``f(z0) = 0`` [unit of z].
    J : array_like, shape (m, n)
        The Jacobian at ``z0`` [unit of f per unit of z].
    directions : array_like, shape (k, n)
        Unit directions, one per row [-].
    eps : array_like
        Distances, ascending [unit of z].
    fit_max, high_min : float
        The slopes are fitted over ``eps <= fit_max`` and, for ``slopes_high``, ``eps >= high_min`` [unit of z].
    h2 : float
        Step of the second central difference [unit of z].

    Returns
    -------
    TaylorRemainder
        The remainders and what they show.
    """
    eps_grid, dirs = np.asarray(eps), np.asarray(directions)
    rem = np.array([[np.linalg.norm(f(z0 + e * d) - J @ (e * d)) for e in eps_grid] for d in dirs])
    fit = eps_grid <= fit_max
    slopes = [np.polyfit(np.log10(eps_grid[fit]), np.log10(r[fit]), 1)[0] for r in rem]
    second = np.array([np.linalg.norm(0.5 * (f(z0 + h2 * d) - 2 * f(z0) + f(z0 - h2 * d)) / h2**2) for d in dirs])
    coef = rem[:, 0] / eps_grid[0] ** 2
    rel = rem / np.array([[np.linalg.norm(J @ (e * d)) for e in eps_grid] for d in dirs])
    eps_1pct = [float(np.interp(-2.0, np.log10(r), np.log10(eps_grid))) for r in rel]
    high = eps_grid >= high_min
    slopes_high = [np.polyfit(np.log10(eps_grid[high]), np.log10(r[high]), 1)[0] for r in rem]
    return TaylorRemainder(eps_grid, dirs, rem, slopes, second, coef, rel, eps_1pct, slopes_high)
