"""Trim solutions: Newton, chord, Broyden or Gauss-Newton (Sect. 3.2, steps 4-10), SciPy for comparison.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.2 (the steps of
   the numerical trim, the Jacobian by perturbation, eq. (3.2), and the update, eq. (3.3)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from analysis.helicopter.trim.assembly import _layout, _residual, assemble, residual_function
from analysis.helicopter.trim.problems import CONDITION_VARIABLES, TrimProblem
from analysis.numerics.linearize import jacobian
from analysis.numerics.newton import ConvergenceError, SolveResult, convergence_order, solve

__all__ = ["TrimResult", "TrimError", "trim", "trim_scipy", "jacobian_null_direction"]


@dataclass
class TrimResult:
    """A converged trim. Unpacks like a tuple: ``X, U = result`` (the trimmed state and inputs).

    Attributes
    ----------
    problem : TrimProblem
        The declaration solved.
    X, U : ndarray
        Trimmed state (model order) and inputs [SI].
    values : dict
        Trim-variable values by name [rad, rad/s, ...].
    names, targets : list of str
        All trim variables and targets (the problem's, then the closure's).
    residual : ndarray
        Target residual at the solution [m/s^2, rad/s^2].
    converged : bool
        Always True for a result returned (a failure raises :class:`TrimError`).
    iterations : int
        Updates made (eq. 3.3).
    history : list of dict
        Per iterate ``x``, ``residual_norm``, ``step_norm`` (initial guess first).
    jacobian : ndarray
        Last Jacobian (targets by variables) of the iteration [unit of target i per unit of variable j].
    cond : float
        Its 2-norm condition number [-].
    n_evals : int
        Model evaluations in all.
    method : str
        The iteration (``newton`` ...; ``scipy-hybr`` for :func:`trim_scipy`).
    outputs : dict
        The model's intermediate quantities at the trim (thrust, inflow, power, ...).
    """

    problem: TrimProblem
    X: np.ndarray
    U: np.ndarray
    values: dict
    names: list
    targets: list
    residual: np.ndarray
    converged: bool
    iterations: int
    history: list = field(repr=False)
    jacobian: np.ndarray = field(repr=False)
    cond: float
    n_evals: int
    method: str
    outputs: dict = field(repr=False, default_factory=dict)

    def __iter__(self):
        yield self.X
        yield self.U

    @property
    def residual_norms(self) -> np.ndarray:
        """Residual 2-norm per iterate, initial guess first."""
        return np.array([h["residual_norm"] for h in self.history])

    @property
    def measured_order(self) -> np.ndarray:
        """Measured order of convergence of the iterations, residuals below 1e-12 left out (orders ``q_k`` of
        :func:`analysis.numerics.newton.convergence_order`) [-]."""
        e = self.residual_norms
        return convergence_order(e[e > 1e-12])

    @property
    def x(self) -> np.ndarray:
        """Trim-variable vector in the order of ``names``."""
        return np.array([self.values[n] for n in self.names])

    @property
    def residual_norm(self) -> float:
        """2-norm of the target residual at the solution [m/s^2, rad/s^2]."""
        return float(np.linalg.norm(self.residual))

    @property
    def gamma_v(self) -> float:
        """Vertical flight-path angle of the trim, climb positive [rad] (the variable's value or the condition's)."""
        return self.values.get("gamma_v", self.problem.condition.gamma_v)

    @property
    def gamma_h(self) -> float:
        """Horizontal flight-path angle (track minus heading) of the trim [rad]."""
        return self.values.get("gamma_h", self.problem.condition.gamma_h)

    @property
    def V(self) -> float:
        """Airspeed along the flight path of the trim [m/s] (the variable's value or the condition's)."""
        return self.values.get("V", self.problem.condition.V)

    @property
    def turn_rate(self) -> float:
        """Rate of turn psi' of the trim [rad/s] (the variable's value or the condition's)."""
        return self.values.get("turn_rate", self.problem.condition.turn_rate)

    @property
    def climb_rate(self) -> float:
        """Rate of climb V sin(gamma_v) [m/s] (negative: descent)."""
        return self.V * math.sin(self.gamma_v)

    def value(self, name: str) -> float:
        """A trim variable, or a fixed value or a flight-path variable of the condition.

        Parameters
        ----------
        name : str
            A trim variable (``theta_c``), a fixed value of the condition, or one of :data:`CONDITION_VARIABLES`.

        Returns
        -------
        float
            Its value at the trim [rad, rad/s or m/s].

        Raises
        ------
        KeyError
            For any other name (a state or input that is neither a variable nor fixed is not looked up).
        """
        if name in self.values:
            return self.values[name]
        fixed = dict(self.problem.condition.fixed)
        if name in fixed:
            return float(fixed[name])
        if name in CONDITION_VARIABLES:
            return getattr(self, name)
        raise KeyError(f"{name!r} is neither a trim variable nor a fixed value of trim {self.problem.name!r}")


class TrimError(ConvergenceError):
    """A trim did not converge. ``.result`` is the solver's :class:`~analysis.numerics.newton.SolveResult` (history,
    Jacobian), ``.problem`` the trim problem.

    Parameters
    ----------
    message : str
        The problem, its condition, the method and why it failed.
    result : SolveResult or None
        The iteration when it stopped (None for :func:`trim_scipy`).
    problem : TrimProblem
        The declaration that did not trim.
    reason : str
        Why the solver stopped (:data:`~analysis.numerics.newton.REASONS`).
    detail : str
        The solver's own account of the failure, without the problem's description (``.detail``; for a report
        that quotes it, instead of parsing the message).
    """

    def __init__(self, message: str, result: SolveResult | None, problem: TrimProblem,
                 reason: str = "no convergence", detail: str = ""):
        super().__init__(message, result, reason)
        self.problem = problem
        self.detail = detail


def _describe(problem: TrimProblem) -> str:
    c = problem.condition
    fixed = "".join(f", {k} = {v:.4g}" for k, v in c.fixed)
    free = [n for n in problem.variable_names if n in CONDITION_VARIABLES]
    found = f" (found, not prescribed: {', '.join(free)})" if free else ""
    return (f"trim {problem.name!r} at V = {c.V:.4g} m/s, gamma_v = {c.gamma_v:.4g} rad, gamma_h = "
            f"{c.gamma_h:.4g} rad, turn rate {c.turn_rate:.4g} rad/s, engine {'on' if c.engine_on else 'off'}"
            f"{fixed}{found}")


def _result(problem, heli, sol_x, residual, converged, iterations, history, J, cond, n_evals, method, lay):
    X, U = assemble(problem, heli, sol_x, lay)
    return TrimResult(problem=problem, X=X, U=U, values=dict(zip(lay.names, map(float, sol_x))),
                      names=list(lay.names), targets=list(lay.targets), residual=np.asarray(residual),
                      converged=converged, iterations=iterations, history=history, jacobian=J, cond=cond,
                      n_evals=n_evals, method=method,
                      outputs=heli.outputs(X, U, problem.condition.engine_on))


def trim(problem: TrimProblem, heli, method: str = "newton", x0=None, *, max_iter: int | None = None,
         jacobian0=None) -> TrimResult:
    """Trim ``heli`` for ``problem`` by Newton (Jacobian every iteration), chord (Jacobian once), Broyden or
    Gauss-Newton, steps 4-10.

    Parameters
    ----------
    problem : TrimProblem
        The declaration.
    heli : object
        ``f(X, U, engine_on)``, ``states``, ``inputs``, ``default_state()``, ``closure(engine_on)``,
        ``outputs(X, U, engine_on)`` (e.g. :class:`analysis.helicopter.xcell.Helicopter`).
    method : {"newton", "chord", "broyden", "gauss-newton"}
        The iteration of :func:`analysis.numerics.newton.solve`; ``broyden`` forms one Jacobian and updates it by rank-one
        corrections (fewest model evaluations).
    x0 : array_like, dict or TrimResult, optional
        Initial guess [unit of each variable]: a vector in the order of all trim variables, a dict by name (missing
        names take the default guess), or a previous :class:`TrimResult` (continuation). Default: the declared
        guesses.
    max_iter : int, optional
        Overrides ``problem.max_iter``.
    jacobian0 : array_like, optional
        A Jacobian of the residual (targets by variables) to start ``chord`` or ``broyden`` from instead of
        forming one, e.g. ``previous.jacobian`` along a continuation (see :func:`~analysis.helicopter.trim.sweeps.continuation`) [unit of target i
        per unit of variable j].

    Returns
    -------
    TrimResult
        The trimmed state and inputs, the variables by name, the iteration history and the model's outputs there.

    Raises
    ------
    TrimError
        When the iteration does not converge, the Jacobian is singular or the model returns non-finite values;
        carries the iteration history.
    """
    lay = _layout(problem, heli)
    residual, names, steps, guess = _residual(problem, heli, lay), lay.names, lay.steps, lay.guess
    x_init = guess.copy()
    if isinstance(x0, TrimResult):
        x0 = x0.values
    if isinstance(x0, dict):
        for k, v in x0.items():
            if k in names:
                x_init[names.index(k)] = v
    elif x0 is not None:
        x_init = np.asarray(x0, dtype=float)
    try:
        sol = solve(residual, x_init, steps, method=method, tol=problem.tol,
                    max_iter=problem.max_iter if max_iter is None else max_iter, names=names, jacobian0=jacobian0)
    except ConvergenceError as exc:
        raise TrimError(f"{_describe(problem)} ({method}) failed: {exc}", exc.result, problem, exc.reason,
                        str(exc)) from None
    return _result(problem, heli, sol.x, sol.residual, sol.converged, sol.iterations, sol.history, sol.jacobian,
                   sol.cond, sol.n_evals, method, lay)


def trim_scipy(problem: TrimProblem, heli, x0=None, *, method: str = "hybr") -> TrimResult:
    """The same trim solved by :func:`scipy.optimize.root` on the same residual (cross-check).

    Parameters
    ----------
    problem : TrimProblem
        The declaration.
    heli : object
        The model, as for :func:`trim`.
    x0 : array_like, optional
        Initial guess in the order of all trim variables [unit of each] (default: the declared guesses).
    method : str
        scipy's root method (``hybr``: MINPACK's Powell hybrid with its own finite-difference Jacobian).

    Returns
    -------
    TrimResult
        With ``method = "scipy-<method>"``, ``cond`` nan, ``jacobian`` scipy's ``fjac`` (for ``hybr`` the orthogonal
        factor of its QR factorisation, not the Jacobian) or nan, and the evaluation count.

    Raises
    ------
    TrimError
        When scipy reports failure or the residual is above the problem's tolerance.
    """
    from scipy.optimize import root

    lay = _layout(problem, heli)
    residual, names, steps, guess = _residual(problem, heli, lay), lay.names, lay.steps, lay.guess
    x_init = guess.copy() if x0 is None else np.asarray(x0, dtype=float)
    history = []
    count = [0]

    def fun(x):
        count[0] += 1
        y = residual(x)
        history.append({"x": np.array(x, float), "residual_norm": float(np.linalg.norm(y)), "step_norm": np.nan})
        return y

    sol = root(fun, x_init, method=method, options={"xtol": 1e-13} if method == "hybr" else None)
    y = residual(sol.x)
    norm = float(np.linalg.norm(y))
    if not sol.success and norm >= problem.tol:
        raise TrimError(f"{_describe(problem)} (scipy {method}) failed: {sol.message}", None, problem,
                        detail=str(sol.message))
    if norm >= problem.tol:
        detail = f"residual {norm:.3g} above tol {problem.tol:g}"
        raise TrimError(f"{_describe(problem)} (scipy {method}): {detail}", None, problem, detail=detail)
    J = getattr(sol, "fjac", None)
    return _result(problem, heli, sol.x, y, True, int(getattr(sol, "nit", 0) or 0), history,
                   np.full((len(names), len(names)), np.nan) if J is None else J, float("nan"), count[0] + 1,
                   f"scipy-{method}", lay)




def jacobian_null_direction(result: TrimResult, heli, *, scheme: str = "central") -> dict:
    """Singular values of the trim Jacobian at a converged trim, and the directions of the smallest one.

    Near the edge of an envelope the Jacobian becomes singular; its right singular vector of the smallest
    singular value names the trim variables whose combination has lost its effect, the left one the targets that
    effect went to. The Jacobian is recomputed at ``result.x`` with the problem's declared steps (central
    differences by default: the forward-difference Jacobian of the last Newton iteration carries truncation and
    round-off noise of the size of a vanishing column).

    Parameters
    ----------
    result : TrimResult
        A converged trim.
    heli : object
        The model it was trimmed with.
    scheme : {"central", "forward"}
        Difference scheme of the recomputed Jacobian.


    Returns
    -------
    dict
        ``singular_values`` (descending) [mixed units], ``cond`` [-], ``variables`` and ``targets``: the right and
        left singular vectors of the smallest singular value by name (unit 2-norm, sign such that the largest
        variable component is positive), ``jacobian`` (targets by variables).
    """
    residual, names, steps, _, targets = residual_function(result.problem, heli)
    J, _ = jacobian(residual, result.x, steps, scheme=scheme)
    U, s, Vt = np.linalg.svd(J)
    v, u = Vt[-1], U[:, -1]
    sign = 1.0 if v[int(np.argmax(np.abs(v)))] >= 0 else -1.0
    return {"singular_values": s, "cond": float(s[0] / s[-1]) if s[-1] > 0 else float("inf"),
            "variables": dict(zip(names, map(float, sign * v))), "targets": dict(zip(targets, map(float, sign * u))),
            "jacobian": J}
