"""Tests of analysis.helicopter.hover_case: the eq. (3.16) model, its polynomials and Jacobians."""

import numpy as np
import pytest

from analysis.io import DataError
from analysis.helicopter.hover_case import INPUTS, OUTPUTS, PARAMETERS, STATES, load_hover_case
from analysis.numerics.linearize import jacobian, linearize


@pytest.fixture(scope="module")
def model():
    return load_hover_case()


# Values at theta_o = 0, x = 0, u = 0: the constant coefficients, or 0 when the factor (-(theta - B1) or B1) is 0.
AT_ZERO = {"x_u": -0.004, "x_w": 0.0, "x_q": -0.0141, "x_theta_o": 0.0, "x_B1": -0.0035,
           "z_u": 0.0, "z_w": -0.0621, "z_q": 0.0, "z_theta_o": -0.0354, "z_B1": 0.0,
           "m_u": 0.4129, "m_w": 0.0, "m_q": -0.06324, "m_theta_o": 0.0, "m_B1": -11.4745}


def test_names_and_parameters(model):
    assert STATES == ("x1", "x2", "x3", "x4", "theta", "q")
    assert INPUTS == ("B1", "theta_o")
    assert OUTPUTS == ("theta", "x4")
    assert set(model.parameters) == set(PARAMETERS)
    assert model.w_c == -0.0856
    assert "INTERPRETATION" in model.parameters["m_u"].interpretation


@pytest.mark.parametrize("name", PARAMETERS)
def test_each_parameter_at_theta_o_zero(model, name):
    vals = model.parameter_values(np.zeros(6), np.zeros(2))
    assert vals[name] == AT_ZERO[name]
    assert vals["-w_c"] == pytest.approx(0.0856)


def test_polynomials_by_hand(model):
    # x_u(0.1) = -2.1268 * 0.01 + 0.0353 * 0.1 - 0.004
    assert model.parameters["x_u"].polynomial(0.1) == pytest.approx(-0.021268 + 0.00353 - 0.004)
    # x_w = -(theta - B1) * z_w polynomial: theta = 0.2, B1 = 0.05, theta_o = 0 -> -(0.15)(-0.0621)
    assert model.parameters["x_w"].value(0.2, 0.05, 0.0) == pytest.approx(0.15 * 0.0621)
    # m_w = B1 * (...): B1 = 0.1, theta_o = 0.1 -> 0.1 * (6.067919 - 30.258 - 6.7138)
    assert model.parameters["m_w"].value(0.0, 0.1, 0.1) == pytest.approx(0.1 * (6.067919 - 30.258 - 6.7138))
    # d(m_B1)/d(theta_o) = -88.5473
    assert model.parameters["m_B1"].polynomial_derivative(0.3) == pytest.approx(-88.5473)


def test_f_at_the_text_equilibrium_is_zero(model):
    np.testing.assert_array_equal(model.f(model.x0, model.u0), np.zeros(6))
    np.testing.assert_array_equal(model.x0, np.zeros(6))
    np.testing.assert_array_equal(model.u0, np.zeros(2))


def test_f_rows_by_hand(model):
    x = np.array([1.0, 0.2, -3.0, 0.1, 0.05, 0.02])
    u = np.array([0.01, 0.0])
    f = model.f(x, u)
    assert f[0] == 0.2 and f[2] == 0.1 and f[4] == 0.02           # kinematic rows
    x_w = -(0.05 - 0.01) * (-0.0621)
    f2 = -0.004 * 0.2 + x_w * 0.1 + 0.0856 * 0.05 - 0.0141 * 0.02 - 0.0035 * 0.01
    assert f[1] == pytest.approx(f2)
    assert f[3] == pytest.approx(-0.0621 * 0.1)
    f6 = 0.4129 * 0.2 + 0.01 * (-6.7138) * 0.1 - 0.06324 * 0.02 - 11.4745 * 0.01
    assert f[5] == pytest.approx(f6)
    # positions do not enter f
    x2 = x.copy()
    x2[[0, 2]] = [50.0, -7.0]
    np.testing.assert_array_equal(model.f(x2, u), f)


def test_C_from_the_text_definition(model):
    np.testing.assert_array_equal(model.C, [[0, 0, 0, 0, 1, 0], [0, 0, 0, 1, 0, 0]])
    np.testing.assert_array_equal(model.output(np.arange(1.0, 7.0)), [5.0, 4.0])


def test_jacobian_entries_at_the_operating_point(model):
    A, B, _ = linearize(model.f, model.x0, model.u0)
    assert A[1, 4] == pytest.approx(0.0856, abs=1e-12)      # -w_c, printed -0.856 in eq. (3.19)
    assert A[1, 1] == pytest.approx(-0.004, abs=1e-12)
    assert A[1, 5] == pytest.approx(-0.0141, abs=1e-12)
    assert A[3, 3] == pytest.approx(-0.0621, abs=1e-12)
    assert A[5, 1] == pytest.approx(0.4129, abs=1e-12)
    assert A[5, 5] == pytest.approx(-0.06324, abs=1e-12)
    assert A[1, 3] == pytest.approx(0.0, abs=1e-12)         # x_w(0) = 0
    np.testing.assert_allclose(A[:, [0, 2]], 0.0, atol=0)  # positions: zero columns
    assert B[1, 0] == pytest.approx(-0.0035, abs=1e-12)
    assert B[3, 1] == pytest.approx(-0.0354, abs=1e-9)      # cubic theta_o term: O(h^2) truncation
    assert B[5, 0] == pytest.approx(-11.4745, abs=1e-12)
    assert B[1, 1] == pytest.approx(0.0, abs=1e-12) and B[5, 1] == pytest.approx(0.0, abs=1e-12)
    Jx, Ju = model.exact_jacobian(model.x0, model.u0)
    np.testing.assert_allclose(A, Jx, atol=1e-9)
    np.testing.assert_allclose(B, Ju, atol=1e-9)
    assert np.linalg.matrix_rank(Jx) == 4


def test_exact_jacobian_away_from_the_operating_point(model):
    z = np.array([0.1, 0.2, -0.3, 0.05, 0.04, -0.02, 0.03, 0.07])
    J, _ = jacobian(model.f_xu, z)
    Jx, Ju = model.exact_jacobian(z[:6], z[6:])
    np.testing.assert_allclose(J, np.hstack([Jx, Ju]), atol=1e-8)
    # one product-rule entry by hand: df6/dB1 = m_B1(tho) + dm_w/dB1 x4 + dm_theta_o/dB1 tho
    tho, x4 = 0.07, 0.05
    expect = (-88.5473 * tho - 11.4745) + (606.7919 * tho**2 - 302.58 * tho - 6.7138) * x4 \
        + (469.8083 * tho**2 - 269.7760 * tho - 3.835) * tho
    assert Ju[5, 0] == pytest.approx(expect)


def test_m_u_reading_does_not_matter_at_hover(model):
    ref = np.hstack(model.exact_jacobian(model.x0, model.u0))
    for c2 in model.meta["m_u"]["alternatives"]:
        alt = model.with_coefficients("m_u", [c2, 24.7213, 0.4129])
        np.testing.assert_array_equal(np.hstack(alt.exact_jacobian(model.x0, model.u0)), ref)


def test_printed_matrices_read(model):
    assert model.A_printed.shape == (6, 6) and model.B_printed.shape == (6, 2)
    assert model.A_printed[1, 4] == -0.856
    assert model.B_printed[5, 0] == -11.4745


def test_missing_parameter_is_a_data_error(tmp_path, model):
    text = model.file.read_text()
    start = text.index("[parameters.z_q]")
    end = text.index("[parameters.z_theta_o]")
    bad = tmp_path / "bad.toml"
    bad.write_text(text[:start] + text[end:])
    with pytest.raises(DataError, match="parameters.z_q"):
        load_hover_case(bad)
    bad.write_text(text.replace('factor = "B1"', 'factor = "B1^2"', 1))
    with pytest.raises(DataError, match="factor"):
        load_hover_case(bad)


def test_gauss_newton_minimum_norm_equilibrium_and_null_directions():
    """The fixed-u problem (rank-4 Jacobian) by Gauss-Newton: minimum-norm solution x0 = 0, null span(e1, e3)."""
    from analysis.numerics.newton import ConvergenceError, solve

    m = load_hover_case()
    guess = np.full(6, 0.01)
    with pytest.raises(ConvergenceError, match="singular") as err:
        solve(lambda x: m.f(x, m.u0), guess, scheme="central")
    assert err.value.reason == "singular Jacobian"
    r = solve(lambda x: m.f(x, m.u0), guess, scheme="central", method="gauss-newton")
    assert r.converged and r.rank == 4
    assert np.abs(r.x - m.x0).max() < 1e-8
    P = np.zeros((6, 6))
    P[0, 0] = P[2, 2] = 1.0
    assert np.linalg.norm(r.null_space @ r.null_space.T - P) < 1e-12
    near = solve(lambda x: m.f(x, m.u0), guess, scheme="central", method="gauss-newton", minimum_norm=False)
    assert np.allclose(near.x[[0, 2]], guess[[0, 2]]) and np.abs(near.x[[1, 3, 4, 5]]).max() < 1e-8


def test_collective_axis_equilibria_and_the_basin_of_the_origin(model):
    from analysis.helicopter.hover_equilibrium import ReducedEquilibrium

    g = ReducedEquilibrium(model)
    guess = np.array([0.01, -0.01, 0.005, 0.002, 0.003, 0.004])
    roots, sols = g.collective_axis(guess)
    assert roots.shape == (2,) and np.all(np.diff(roots) > 0)
    assert np.allclose(sols[:, 5], roots, atol=1e-8) and np.abs(sols[:, :5]).max() < 1e-8
    assert np.abs(g(sols[0])).max() < 1e-9                        # an equilibrium of f indeed
    known = np.array([0.0, *roots])
    near = g.basin(np.random.default_rng(5), 0.1 * np.min(np.abs(roots)), 10, known, 1e-6)
    assert near.counts == [10, 0, 0] and near.elsewhere == 0 and near.box == 0.1 * np.min(np.abs(roots))
