"""Newton and chord iterations for f(x) = 0 with a Jacobian by perturbation, eqs. (3.2)-(3.3)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from .linearize import jacobian

__all__ = ["DEFAULTS", "SolveResult", "ConvergenceError", "solve", "convergence_order"]

#: Solver defaults, in one place.
DEFAULTS = {"method": "newton", "tol": 1e-10, "max_iter": 50}


@dataclass
class SolveResult:
    """Solution of ``f(x) = 0`` with its history.

    Unpacks like a tuple: ``x, residual = result``.

    Attributes
    ----------
    x : ndarray
        Solution (the trim variables).
    residual : ndarray
        ``f(x)`` at the solution.
    converged : bool
        Whether ``||f(x)|| < tol`` was reached.
    iterations : int
        Number of updates (eq. 3.3) made.
    history : list of dict
        Per iterate: ``x``, ``residual_norm``, ``step_norm`` (0 for the initial guess).
    jacobian : ndarray
        The last Jacobian used (the only one for the chord method).
    cond : float
        2-norm condition number of ``jacobian``.
    n_evals : int
        Evaluations of ``f`` in all (Jacobians included).
    n_jacobians : int
        Number of Jacobians formed.
    method : str
        ``"newton"`` or ``"chord"``.
    names : list of str
        Names of the variables, if given.
    """

    x: np.ndarray
    residual: np.ndarray
    converged: bool
    iterations: int
    history: list = field(repr=False)
    jacobian: np.ndarray = field(repr=False)
    cond: float = np.nan
    n_evals: int = 0
    n_jacobians: int = 0
    method: str = "newton"
    names: list = field(default_factory=list)

    def __iter__(self):
        yield self.x
        yield self.residual

    @property
    def residual_norms(self) -> np.ndarray:
        """``||f(x_k)||`` for every iterate k (initial guess first)."""
        return np.array([h["residual_norm"] for h in self.history])


class ConvergenceError(RuntimeError):
    """The iteration did not converge; ``.result`` carries the history for diagnosis."""

    def __init__(self, message: str, result: SolveResult):
        super().__init__(message)
        self.result = result


def solve(residual: Callable[[np.ndarray], np.ndarray], x0, steps: Sequence[float] | None = None, *,
          method: str | None = None, tol: float | None = None, max_iter: int | None = None,
          names: Sequence[str] | None = None, scheme: str = "forward") -> SolveResult:
    """Solve ``residual(x) = 0`` by Newton's method or the chord method (Sect. 3.2 steps 4-10).

    Parameters
    ----------
    residual : callable
        ``residual(x) -> Y - Y_target``, as many outputs as variables.
    x0 : array_like, shape (n,)
        Initial guess of the trim variables (step 4).
    steps : array_like, shape (n,), optional
        Perturbation ``dh(i)`` per variable for the Jacobian, eq. (3.2) (step 3) [unit of x_i].
    method : {"newton", "chord"}
        ``newton`` forms the Jacobian at every iterate (quadratic convergence); ``chord`` forms it once at the
        initial guess and reuses it (the text's step list; linear convergence).
    tol : float
        Convergence when ``||residual|| < tol`` (step 10), in the unit of the residual.
    max_iter : int
        Maximum number of updates (eq. 3.3).
    names : sequence of str, optional
        Variable names, used in error messages.
    scheme : {"forward", "central"}
        Difference scheme of the Jacobian (eq. 3.2 is forward).

    Returns
    -------
    SolveResult

    Raises
    ------
    ConvergenceError
        No convergence in ``max_iter`` updates, a singular Jacobian or a non-finite residual; carries the history.
    ValueError
        On malformed input (non-finite guess, wrong sizes, unknown method).
    """
    method = method or DEFAULTS["method"]
    tol = DEFAULTS["tol"] if tol is None else tol
    max_iter = DEFAULTS["max_iter"] if max_iter is None else max_iter
    if method not in ("newton", "chord"):
        raise ValueError(f"method must be 'newton' or 'chord', got {method!r}")
    x = np.array(x0, dtype=float)
    names = list(names) if names is not None else [f"x{i}" for i in range(x.size)]
    if x.ndim != 1 or len(names) != x.size:
        raise ValueError(f"x0 must be a vector with one name per entry, got shape {x.shape} and {len(names)} names")
    if not np.all(np.isfinite(x)):
        bad = [names[i] for i in np.flatnonzero(~np.isfinite(x))]
        raise ValueError(f"initial guess is not finite for {bad}")

    y = np.asarray(residual(x), dtype=float)
    n_evals = 1
    if y.shape != x.shape:
        raise ValueError(f"residual has shape {y.shape}, expected {x.shape} (one target per trim variable)")
    history = [{"x": x.copy(), "residual_norm": float(np.linalg.norm(y)), "step_norm": 0.0}]
    J = np.full((x.size, x.size), np.nan)
    cond = np.nan
    n_jac = 0

    def result(converged: bool, k: int) -> SolveResult:
        return SolveResult(x=x.copy(), residual=y.copy(), converged=converged, iterations=k, history=history,
                           jacobian=J, cond=cond, n_evals=n_evals, n_jacobians=n_jac, method=method, names=names)

    for k in range(max_iter + 1):
        if not np.all(np.isfinite(y)):
            raise ConvergenceError(f"{method}: non-finite residual at iteration {k} (x = {x.tolist()})",
                                   result(False, k))
        if history[-1]["residual_norm"] < tol:
            return result(True, k)
        if k == max_iter:
            break
        if method == "newton" or n_jac == 0:
            try:
                J, ne = jacobian(residual, x, steps, scheme=scheme, f0=y)
            except ValueError as exc:  # a non-finite derivative: the iterate left the model's valid domain
                raise ConvergenceError(f"{method}: Jacobian at iteration {k} failed: {exc} (x = {x.tolist()})",
                                       result(False, k)) from None
            n_evals += ne
            n_jac += 1
            cond = float(np.linalg.cond(J))
            if not np.isfinite(cond) or cond > 1e14:
                raise ConvergenceError(f"{method}: Jacobian singular at iteration {k} (cond = {cond:.3g})",
                                       result(False, k))
        dx = np.linalg.solve(J, y)
        x = x - dx                                     # eq. (3.3)
        y = np.asarray(residual(x), dtype=float)
        n_evals += 1
        history.append({"x": x.copy(), "residual_norm": float(np.linalg.norm(y)),
                        "step_norm": float(np.linalg.norm(dx))})
    norms = ", ".join(f"{h['residual_norm']:.3g}" for h in history[-4:])
    raise ConvergenceError(f"{method}: no convergence to {tol:g} in {max_iter} iterations "
                           f"(last residual norms {norms})", result(False, max_iter))


def convergence_order(residual_norms) -> np.ndarray:
    """Measured order of convergence from successive residual norms.

    ``q_k = log(e_{k+1} / e_k) / log(e_k / e_{k-1})``: about 2 for Newton, about 1 for the chord method.

    Parameters
    ----------
    residual_norms : array_like
        ``||f(x_k)||`` per iterate; values at or below round-off should be dropped by the caller.
    """
    e = np.asarray(residual_norms, dtype=float)
    if e.size < 3:
        return np.array([])
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.log(e[2:] / e[1:-1]) / np.log(e[1:-1] / e[:-2])
