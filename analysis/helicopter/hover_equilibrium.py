"""Equilibria of the hover case study (eq. 3.17): input held, positions fixed, where Newton's method goes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.hover_case import STATES
from analysis.numerics.newton import ConvergenceError, solve

__all__ = ["FREE_STATES", "REDUCED_NAMES", "FixedInput", "ReducedEquilibrium", "Basin"]

#: The states left free when the positions x1 and x3 are fixed at 0 (a choice of origin).
FREE_STATES = ("x2", "x4", "theta", "q")
#: The unknowns of the square equilibrium problem: the free states and the two inputs.
REDUCED_NAMES = ["x2", "x4", "theta", "q", "B1", "theta_o"]


class FixedInput:
    """``f(x, u0)``: the equilibrium equations of a hover case model with the input held at ``u0``.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).
    u0 : array_like
        The input ``(B1, theta_o)`` held [unstated units, ref. [9]].
    """

    def __init__(self, model, u0):
        self.model = model
        self.u0 = u0

    def __call__(self, x) -> np.ndarray:
        """The state derivative with the input held.

        Parameters
        ----------
        x : array_like
            The six states [unstated units, ref. [9]].

        Returns
        -------
        numpy.ndarray
            ``f(x, u0)``, six entries [unstated units].
        """
        return self.model.f(x, self.u0)


@dataclass(frozen=True)
class Basin:
    """Where Newton's method goes from random starts in a box around the origin.

    Attributes
    ----------
    box : float
        Half-width of the box, the same in every unknown [unstated units].
    counts : list of int
        Starts that reached each known equilibrium, in the order given [-].
    elsewhere : int
        Starts that reached another point or did not converge [-].
    """

    box: float
    counts: list
    elsewhere: int


class ReducedEquilibrium:
    """``f`` with the positions ``x1 = x3 = 0`` fixed, as a function of ``w = (x2, x4, theta, q, B1, theta_o)``.

    A square problem (6 equations, 6 unknowns) whose Jacobian is nonsingular at the text's equilibrium.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model of eq. (3.16).
    """

    def __init__(self, model):
        self.model = model
        self.free = [STATES.index(s) for s in FREE_STATES]

    def __call__(self, w) -> np.ndarray:
        """The state derivative with the positions fixed at 0.

        Parameters
        ----------
        w : array_like
            ``(x2, x4, theta, q, B1, theta_o)`` [unstated units, ref. [9]].

        Returns
        -------
        numpy.ndarray
            ``f(x, u)``, six entries [unstated units].
        """
        x = np.zeros(6)
        x[self.free] = w[:4]
        return self.model.f(x, w[4:])

    def solve(self, guess, **kwargs):
        """Newton's method (central-difference Jacobian) from ``guess``.

        Parameters
        ----------
        guess : array_like
            Initial ``w`` [unstated units].
        **kwargs
            Further options of :func:`analysis.numerics.newton.solve`.

        Returns
        -------
        analysis.numerics.newton.SolveResult
            The solution and its iteration history.
        """
        return solve(self, guess, names=REDUCED_NAMES, scheme="central", **kwargs)

    def reached(self, start, known: Sequence[float], x_tol: float) -> int:
        """Which known equilibrium on the collective axis Newton's method reaches from ``start``.

        Parameters
        ----------
        start : array_like
            Initial ``w`` [unstated units].
        known : sequence of float
            ``theta_o`` of the known equilibria (all other unknowns 0) [unstated units].
        x_tol : float
            How close the solution must be to count as that equilibrium, in every unknown [unstated units].

        Returns
        -------
        int
            Index into ``known``, or -1 for another point or no convergence.
        """
        known = np.asarray(known)
        try:
            w = self.solve(start).x
        except ConvergenceError:
            return -1
        k = int(np.argmin(np.abs(known - w[5])))
        return k if np.abs(w[:5]).max() < x_tol and abs(w[5] - known[k]) < x_tol else -1

    def collective_axis(self, guess) -> tuple[np.ndarray, np.ndarray]:
        """The other equilibria on the collective axis: the roots of the z_theta_o polynomial, and Newton's solutions.

        With ``x = 0`` and ``B1 = 0`` row 4 of f is ``z_theta_o(theta_o) theta_o``, which also vanishes at the roots
        of the polynomial; Newton's method is started from ``guess`` with ``theta_o`` at 1.3 times each root.

        Parameters
        ----------
        guess : array_like
            Initial ``w`` but for ``theta_o`` [unstated units].

        Returns
        -------
        roots : numpy.ndarray
            The real parts of the two roots, ascending [unstated units].
        solutions : numpy.ndarray, shape (2, 6)
            Newton's solution ``w`` from near each [unstated units].
        """
        roots = np.sort(np.roots(self.model.parameters["z_theta_o"].coefficients).real)
        other = []
        for r in roots:
            wg = np.array(guess, dtype=float)
            wg[5] = r * 1.3
            other.append(self.solve(wg).x)
        return roots, np.array(other)

    def basin(self, rng, box: float, n_starts: int, known: Sequence[float], x_tol: float) -> Basin:
        """Newton's method from ``n_starts`` starts drawn uniformly in ``[-box, box]^6`` (:meth:`reached` for each).

        Parameters
        ----------
        rng : numpy.random.Generator
            The source of the starts (drawn as one ``(n_starts, 6)`` array).
        box : float
            Half-width of the box [unstated units].
        n_starts : int
            How many starts [-].
        known : sequence of float
            ``theta_o`` of the known equilibria [unstated units].
        x_tol : float
            How close counts as reaching one [unstated units].

        Returns
        -------
        Basin
            The counts per known equilibrium and elsewhere.
        """
        hits = [self.reached(s, known, x_tol) for s in rng.uniform(-box, box, size=(n_starts, 6))]
        return Basin(box, [hits.count(k) for k in range(len(known))], hits.count(-1))
