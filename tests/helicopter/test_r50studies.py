"""Tests of analysis.helicopter.r50studies: the R50 hover chapter's attitude, heave decoupling and Mu locus."""

from types import SimpleNamespace

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.r50studies import (damp_cross_check, derivative_entries, elasticities, entry_effect,
                                            gravity_attitude, heave_decoupling, implied_attitude, largest_real_parts,
                                            log_weak_checks, mu_locus, phase_falls, pitch_damping_cases,
                                            pitch_dominance, reduced_polynomial, step_slope)
from analysis.io import load_linear_model


@pytest.fixture(scope="module")
def model():
    return load_linear_model("r50_hover")


def test_implied_attitude_by_hand():
    th = np.radians(0.5)
    att = implied_attitude(-32.17 * np.cos(th), -32.17 * np.sin(th), 32.17, 0.5e-4)
    assert att.from_x == pytest.approx(th, rel=1e-6) and att.from_z == pytest.approx(th)
    assert att.tol == pytest.approx(0.5e-4 / (32.17 * np.sin(att.from_x)) + 0.5e-4 / 32.17)
    with np.errstate(divide="ignore"):                                   # sin(0) = 0: an infinite tolerance
        clipped = implied_attitude(-40.0, 0.0, 32.17, 0.5e-4)
    assert clipped.from_x == 0.0 and clipped.tol == np.inf              # clipped at cos = 1


def test_log_weak_checks():
    log = CheckLog("t")
    log_weak_checks(log, {"Xu": (0, 0), "Mw": (2, 1)}, {"Xu": 0.01, "Mw": 0.2}, ["Mw", "Xu"], 0.05)
    assert [c.id for c in log.checks] == ["t.weak_Mw", "t.weak_Xu"]
    assert [c.holds for c in log.checks] == [False, True] and "entry (3,2)" in log.checks[0].quantity


def test_heave_decoupling(model):
    A = model.A
    iu, iw, iq, ith = (model.index(s) for s in ("u", "w", "q", "theta"))
    hd = heave_decoupling(A, model.states, [iu, iq, ith], iw)
    assert hd.A_reduced.shape == (3, 3) and hd.A_reduced[0, 0] == A[iu, iu]
    assert A[iw, iw] in hd.approx and len(hd.full) == len(hd.approx) == 4
    assert hd.largest_difference < 1e-3 and set(hd.modes.names) >= {"heave", "pitch"}


def test_mu_locus(model):
    A = model.A
    keep = [model.index(s) for s in ("u", "q", "theta")]
    A_red = A[np.ix_(keep, keep)]
    Mu = A_red[1, 0]
    loc = mu_locus(A_red, (1, 0), Mu, n=101)
    assert loc.grid[0] == 0.0 and loc.grid[-1] == Mu and loc.tracks.shape == (101, 3)
    assert sorted(loc.tracks[0].real) == pytest.approx(sorted([0.0, A_red[0, 0], A_red[1, 1]]), abs=1e-12)
    assert loc.slow_branches == [k for k in range(3) if k != loc.pitch_branch]
    assert loc.pitch_shift < 0.05 and 0 < loc.meet < Mu and loc.pair_moves_right


def test_pitch_damping_cases(model):
    iq = model.index("q")
    cases = pitch_damping_cases(model.A, model.states, (iq, iq), [0.5, 2.0])
    trace = np.trace(model.A)
    # the trace (sum of eigenvalues) moves with the scaled diagonal entry
    assert np.sum(cases[0].eigenvalues).real == pytest.approx(trace - 0.5 * model.A[iq, iq])
    assert np.sum(cases[1].eigenvalues).real == pytest.approx(trace + model.A[iq, iq])


def test_phase_falls():
    assert phase_falls([-90.0, -170.0, -185.0, -175.0, -180.0, -200.0]) == 2
    assert phase_falls([-190.0, -170.0, -100.0]) == 0


def test_gravity_attitude_is_not_clipped():
    assert gravity_attitude(-32.2 * np.cos(0.1), 32.2) == pytest.approx(0.1)
    with np.errstate(invalid="ignore"):
        assert np.isnan(gravity_attitude(-33.0, 32.2))               # cos > 1: no attitude


def test_entry_effect_on_a_worked_matrix():
    # u, w, q, theta block with a known phugoid: zeroing Xu moves its real part by about Xu/2 (Xu small)
    model = load_linear_model("r50_hover")
    iu = model.index("u")
    eff = entry_effect(model.A, model.states, (iu, iu), "pitch-surge oscillation")
    assert eff.before > 0 and eff.after > eff.before                 # Xu < 0 damps the phugoid
    assert eff.after - eff.before == pytest.approx(-model.A[iu, iu] / 2, rel=0.3)


def test_pitch_dominance_by_hand():
    A = np.diag([-1.0, -10.0, 0.5])
    dom = pitch_dominance(A, 1)
    assert dom.damping == 10.0 and dom.others == 1.0 and dom.ratio == 10.0
    assert dom.dominates(5) and not dom.dominates(10)


def test_reduced_polynomial_matches_the_matrix(model):
    keep = [model.index(s) for s in ("u", "q", "theta")]
    A_red = model.A[np.ix_(keep, keep)]
    p = reduced_polynomial(model.A, A_red, *keep)
    assert p.Mu == model.A[keep[1], keep[0]] and p.g == -model.A[keep[0], keep[2]]
    assert p.formula == pytest.approx([1.0, -(p.Xu + p.Mq), p.Xu * p.Mq - p.Mu * p.Xq, p.Mu * p.g])
    assert p.formula == pytest.approx(p.matrix, rel=1e-10, abs=1e-12)


def test_step_slope_reads_the_named_state():
    r = SimpleNamespace(states=["u", "q"], initial_slope=np.array([7.0, 3.0]), t=np.array([0.0, 0.1, 0.2]))
    A, B = np.array([[0.0, 1.0], [2.0, 0.0]]), np.array([[1.0], [3.0]])
    s = step_slope(SimpleNamespace(inputs=[r]), A, B, "q", 1)
    assert s.read == 3.0 and s.expected == 3.0                       # A A = 2 I, so (A A B)[1, 0] = 2 * 3
    assert s.tol == pytest.approx(2 * 0.01 / 3 * 6.0)


def test_derivative_entries_row_of_the_force_column_of_the_state():
    idx = {"u": 0, "w": 1, "q": 2, "theta": 3}.__getitem__
    e = derivative_entries(idx)
    assert list(e) == ["Xu", "Xw", "Xq", "Zu", "Zw", "Zq", "Mu", "Mw", "Mq"]
    assert e["Xq"] == (0, 2) and e["Mu"] == (2, 0) and e["Zw"] == (1, 1)
    assert derivative_entries(idx, {"M": "q"}, ("u",)) == {"Mu": (2, 0)}


def test_elasticities_of_a_diagonal_matrix():
    # on a diagonal matrix each diagonal entry moves its own eigenvalue one for one: elasticity 1; off-diagonal 0
    el = elasticities(np.diag([-1.0, -3.0]), {"a": (0, 0), "b": (0, 1)})
    assert list(el) == ["a", "b"] and el["a"] == pytest.approx(1.0) and el["b"] == pytest.approx(0.0, abs=1e-12)


def test_largest_real_parts():
    cases = [SimpleNamespace(eigenvalues=np.array([-1 + 2j, -0.5, -3.0])), SimpleNamespace(eigenvalues=np.array([0.2, -1.0]))]
    assert largest_real_parts(cases) == [-0.5, 0.2]


def test_damp_cross_check_by_hand():
    A = np.array([[0.0, 1.0], [-4.0, -0.4]])                            # wn = 2 for the pair
    wn = damp_cross_check(A, np.array([[0.0], [1.0]]))
    assert wn.ours == pytest.approx([2.0, 2.0]) and wn.control == pytest.approx(wn.ours, rel=1e-12)
