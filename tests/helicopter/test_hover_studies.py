"""Tests of analysis.helicopter.hover_studies: the hover case study's equilibrium problems, Jacobians and ranks."""

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.hover_case import load_hover_case
from analysis.helicopter.hover_entries import disagreeing_entries, log_printed_entries
from analysis.helicopter.hover_studies import (continuum_study, heave_subsidence, hover_linearization, hover_ranks,
                                               log_remainder_checks, moment_force_ratios, position_projector,
                                               reading_spread, square_equilibrium, unit_directions)
from analysis.numerics.taylor import taylor_remainder

GUESS = np.full(6, 0.01)


@pytest.fixture(scope="module")
def model():
    return load_hover_case()


@pytest.fixture(scope="module")
def lin(model):
    return hover_linearization(model, model.x0, model.u0, [0.1, 0.2, -0.3, 0.05, 0.04, -0.02, 0.03, 0.07])


def test_moment_force_ratios_share_a_factor(model):
    r = moment_force_ratios(model)
    assert list(r) == ["m_w / z_w", "m_theta_o / z_theta_o"]
    p = model.parameters
    assert r["m_w / z_w"][0] == p["m_w"].coefficients[0] / p["z_w"].coefficients[0]
    # the theta_o^2 and theta_o ratios of both pairs agree to a few per cent (a moment arm)
    firsts = np.concatenate([v[:2] for v in r.values()])
    assert np.ptp(firsts) < 0.05 * abs(firsts.mean())


def test_reading_spread_is_zero_at_hover_but_not_away(model):
    readings, spread = reading_spread(model, model.x0, model.u0)
    assert readings[0] == model.parameters["m_u"].coefficients[0] and len(readings) == 3
    assert spread == 0.0
    _, off = reading_spread(model, model.x0, np.array([0.0, 0.1]))
    assert off > 0.0                      # m_u's theta_o^2 coefficient counts at theta_o != 0


def test_position_projector():
    P = position_projector(8)
    assert P.shape == (8, 8) and P[0, 0] == P[2, 2] == 1.0 and P.sum() == 2.0


def test_continuum_study(model):
    starts = [GUESS, np.array([1.0, 0.1, -2.0, 0.1, 0.05, 0.01])]
    cs = continuum_study(model, model.x0, model.u0, GUESS, starts)
    assert cs.jac_x.rank == 4 and cs.jac_xu.rank == 6 and cs.jac_xu_shape == (6, 8)
    assert cs.null_distance < 1e-12 and cs.gn_null_distance < 1e-12
    assert cs.newton_refused and cs.newton_reason == "singular Jacobian"
    assert cs.gn_error < cs.gn_xtol < 1e-6
    assert cs.nearest_positions == pytest.approx([0.01, 0.01], abs=1e-12) and cs.nearest_keeps_guess
    assert cs.full_ok and cs.full_error < cs.full_xtol
    assert np.allclose(cs.lm_positions, [[0.01, 0.01], [1.0, -2.0]], atol=1e-8)
    assert cs.lm_continuum and cs.lm_rest < 1e-10


def test_square_equilibrium(model):
    sq = square_equilibrium(model, model.x0, model.u0, np.array([0.01, -0.01, 0.005, 0.002, 0.003, 0.004]))
    assert sq.w_text.tolist() == [0.0] * 6
    assert sq.jac.full and sq.cond > 1.0
    assert np.abs(sq.newton.x - sq.w_text).max() < sq.x_tol
    assert np.abs(sq.scipy.x - sq.w_text).max() < sq.x_tol


def test_hover_linearization(model, lin):
    assert lin.AB.shape == (6, 8) and lin.n_evals > 0
    assert np.abs(lin.AB - lin.exact).max() < 1e-9
    assert np.array_equal(lin.exact, lin.frozen)                 # every product term has a zero factor at 0
    assert lin.Jx[1, 4] == pytest.approx(-model.w_c)             # -w_c in entry (2,5)
    assert np.abs(lin.J_off - lin.J_off_exact).max() < 1e-8


def test_unit_directions_and_remainder_checks(model, lin):
    rng = np.random.default_rng(1)
    d = unit_directions(rng, 3, 8)
    assert d.shape == (3, 8) and np.allclose(np.linalg.norm(d, axis=1), 1.0)
    tay = taylor_remainder(model.f_xu, np.zeros(8), lin.AB, d, np.logspace(-6, -1, 26))
    log = CheckLog("t")
    log_remainder_checks(log, tay, "u")
    ids = [c.id for c in log.checks]
    assert ids == ["t.remainder_slope_d1", "t.remainder_coefficient_d1", "t.remainder_slope_d2",
                   "t.remainder_coefficient_d2", "t.remainder_slope_d3", "t.remainder_coefficient_d3"]
    assert all(c.holds for c in log.checks)


def test_heave_subsidence(lin):
    assert heave_subsidence(lin.A) == pytest.approx(lin.A[3, 3], abs=1e-6)
    assert heave_subsidence(np.diag([0.0, 0.0, 0.0, -2.0, 1.0, 3.0])) == -2.0


def test_hover_ranks(model, lin):
    r = hover_ranks(lin.A, lin.B, model.C, model.A_printed, model.B_printed)
    assert r.ctrb_ranks == {"raw": 6, "columns equilibrated": 6, "balanced states": 6}
    assert r.obsv_ranks == {"raw": 4, "rows equilibrated": 4, "balanced states": 4}
    assert r.ctrb_printed.rank == 6 and r.obsv_printed.rank == 4
    assert r.obsv_positions.rank == 6 and r.obsv_reduced.rank == 4
    assert r.unobservable_directions.shape == (6, 2) and r.unobservable_span_error < 1e-12
    assert r.pbh_deficiency == 2 and r.obsv_missing == 2                # 6 singular values, rank 4
    assert r.ctrb_robust and r.obsv_robust and r.positions_unobservable
    text = r.observability_erratum()
    assert text.startswith("The text states rank 6; the computed rank is 4: singular values 5-6 are ")
    assert f"against tol {r.obsv['raw'].tol:.1e}" in text


def test_printed_entries_logged_and_the_one_that_disagrees(model, lin):
    log = CheckLog("t")
    status = log_printed_entries(log, model, lin.Jx, lin.Ju, "u")
    assert [c.id for c in log.checks][:2] == ["t.A_1_1", "t.A_1_2"] and len(log.checks) == 36 + 12
    assert status["A"].shape == (6, 6) and status["B"].shape == (6, 2)
    assert disagreeing_entries(status) == [("(2,5)", "A_2_5")]
    by_id = {c.id: c for c in log.checks}
    assert by_id["t.A_1_2"].unit == "-" and by_id["t.A_2_5"].unit == "u"
