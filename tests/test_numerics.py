"""Perturbation Jacobians and the Newton/chord solver on functions with known answers."""

import numpy as np
import pytest

from analysis.linearize import default_steps, jacobian, linearize
from analysis.newton import ConvergenceError, convergence_order, solve


def f_poly(x):
    return np.array([x[0] ** 2 * x[1], np.sin(x[0]) + 3 * x[1] ** 3])


def J_poly(x):
    return np.array([[2 * x[0] * x[1], x[0] ** 2], [np.cos(x[0]), 9 * x[1] ** 2]])


@pytest.mark.parametrize("scheme, tol", [("central", 1e-8), ("forward", 1e-6)])
def test_jacobian_against_analytic(scheme, tol):
    x0 = np.array([0.7, -1.3])
    J, n = jacobian(f_poly, x0, scheme=scheme)
    assert np.allclose(J, J_poly(x0), atol=tol)
    assert n == (4 if scheme == "central" else 3)


def test_steps_scale_with_variable():
    h = default_steps([0.0, 1000.0], "central")
    assert h[0] == pytest.approx(6e-6) and h[1] == pytest.approx(6e-3)


def test_linearize_linear_system_exact():
    A0 = np.array([[0.0, 1.0], [-4.0, -0.4]])
    B0 = np.array([[0.0], [2.0]])
    A, B, n = linearize(lambda x, u: A0 @ x + B0 @ u, [0.1, 0.2], [0.3])
    assert np.allclose(A, A0, atol=1e-9) and np.allclose(B, B0, atol=1e-9) and n == 6


def test_jacobian_rejects_bad_input():
    with pytest.raises(ValueError, match="non-finite"):
        jacobian(f_poly, [np.nan, 1.0])
    with pytest.raises(ValueError, match="positive"):
        jacobian(f_poly, [1.0, 1.0], steps=[0.0, 1e-6])


def residual(x):
    return np.array([x[0] ** 2 + x[1] ** 2 - 4.0, np.exp(x[0]) + x[1] - 1.0])


def test_newton_quadratic_chord_linear():
    x0 = [-1.5, 1.5]
    rn = solve(residual, x0, method="newton", tol=1e-12)
    rc = solve(residual, x0, method="chord", tol=1e-12, max_iter=200)
    assert np.allclose(rn.x, rc.x, atol=1e-10)
    assert np.linalg.norm(residual(rn.x)) < 1e-12
    x, res = rn  # unpacks like a tuple
    assert np.allclose(x, rn.x) and np.allclose(res, rn.residual)
    qn = convergence_order(rn.residual_norms[rn.residual_norms > 1e-13])
    qc = convergence_order(rc.residual_norms[rc.residual_norms > 1e-13])
    assert qn[-1] > 1.6          # quadratic
    assert abs(np.median(qc) - 1.0) < 0.2   # linear
    assert rc.n_jacobians == 1 and rn.n_jacobians == rn.iterations
    assert rc.iterations > rn.iterations


def test_nonconvergence_raises_with_history():
    with pytest.raises(ConvergenceError) as err:
        solve(lambda x: np.array([x[0] ** 2 + 1.0]), [0.5], method="newton", max_iter=8)
    assert len(err.value.result.history) >= 2 and not err.value.result.converged


def test_bad_guess_names_variable():
    with pytest.raises(ValueError, match="theta"):
        solve(residual, [np.nan, 0.0], names=["theta", "phi"])


def test_linearize_forward_shares_operating_point():
    calls = []

    def f(x, u):
        calls.append(1)
        return np.array([x[0] * u[0]])

    A, B, n = linearize(f, [2.0], [3.0], scheme="forward")
    assert n == len(calls) == 3  # f(x0, u0) once, one perturbation of x, one of u
    assert A[0, 0] == pytest.approx(3.0) and B[0, 0] == pytest.approx(2.0)


def test_non_finite_jacobian_is_a_convergence_error():
    # the residual is finite at the guess but not beside it: the Jacobian cannot be formed
    def f(x):
        return np.array([x[0] - 1.0 if x[0] <= 0.5 else np.nan])

    with pytest.raises(ConvergenceError, match="Jacobian at iteration 0 failed") as err:
        solve(f, [0.5], steps=[1e-3])
    assert not err.value.result.converged
