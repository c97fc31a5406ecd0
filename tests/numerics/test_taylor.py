"""The first-order Taylor remainder (analysis.numerics.taylor): second order, its coefficient, where it grows."""

import numpy as np
import pytest

from analysis.numerics.taylor import taylor_remainder


def test_a_quadratic_has_a_second_order_remainder_with_its_hessian_coefficient():
    A = np.array([[1.0, 2.0], [0.0, 3.0]])

    def f(z):
        return A @ z + np.array([z[0] ** 2, 0.5 * z[0] * z[1]])

    dirs = np.array([[1.0, 0.0], [0.6, 0.8]])
    eps = np.logspace(-6, -1, 11)
    t = taylor_remainder(f, np.zeros(2), A, dirs, eps)
    assert t.remainder.shape == (2, 11) and np.allclose(t.slopes, 2.0, atol=1e-3)
    # exactly quadratic: R(eps) = eps^2 norm(d0^2, d0 d1 / 2) = the central difference's estimate
    expect = [np.linalg.norm([d[0] ** 2, 0.5 * d[0] * d[1]]) for d in dirs]
    assert t.second == pytest.approx(expect, rel=1e-6) and t.coefficient == pytest.approx(expect, rel=1e-3)
    assert np.allclose(t.slopes_high, 2.0, atol=1e-2) and len(t.eps_1pct) == 2
    assert t.eps_at_1pct == [10 ** e for e in t.eps_1pct]
    # the relative remainder eps norm(D^2 f[d, d]) / 2 / norm(A d) reaches 1 % at eps = 0.02 norm(A d) / norm(...)
    for d, e, s in zip(dirs, t.eps_at_1pct, expect):
        assert e == pytest.approx(0.01 * np.linalg.norm(A @ d) / s, rel=0.05)


def test_a_cubic_term_bends_the_slope_at_large_eps():
    def f(z):
        return np.array([z[0] + z[0] ** 2 + 10 * z[0] ** 3])

    t = taylor_remainder(f, np.zeros(1), np.array([[1.0]]), np.array([[1.0]]), np.logspace(-6, -1, 11))
    assert t.slopes[0] == pytest.approx(2.0, abs=0.01) and t.slopes_high[0] > 2.2
