"""Tests of the trim chapter's study records (analysis.helicopter.trim.studies): worked cases and their parts."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.trim import (KNOT, autorotation, climb_descent, coordinated_turn, lateral_static_stability,
                                      level_flight, trim, trim_sequence, turn_force)
from analysis.helicopter.trim.studies import (EnvelopeEnd, autorotation_sweep, central_gradient, climb_sweep,
                                              compare_methods, hover_balance, largest_difference, static_derivatives,
                                              sweep_agreement, tally, trim_outward, turn_sweep)
from analysis.helicopter.xcell import STATES
from analysis.helicopter.xcell.limits import ThrustLimits


@pytest.fixture(scope="module")
def ref(heli):
    return trim(level_flight(10.0), heli)


def test_trim_outward_runs_both_ways_from_the_start_and_keeps_the_order(heli, ref):
    rates = np.array([-0.2, 0.0, 0.2])
    problems = [coordinated_turn(10.0, w) for w in rates]
    out = trim_outward(problems, rates < 0, heli, x0=ref)
    assert [r.problem for r in out] == problems
    down = trim_sequence(problems[:1], heli, x0=ref)
    up = trim_sequence(problems[1:], heli, x0=ref)
    for a, b in zip(out, down + up):
        assert np.array_equal(a.x, b.x) and a.iterations == b.iterations
    assert out[0].turn_rate < 0 < out[2].turn_rate


def test_trim_outward_wants_one_mark_per_problem(heli, ref):
    with pytest.raises(ValueError, match="2 marks for 1 problems"):
        trim_outward([level_flight(10.0)], [True, False], heli, x0=ref)


def test_hover_balance_against_momentum_theory_and_the_mirror(heli, hover):
    P = heli.params
    mirror = trim(level_flight(0.0), heli.with_params(rotation=-P.rotation))
    hb = hover_balance(hover, mirror, P)
    o = hover.outputs
    assert hb.v_momentum == pytest.approx(math.sqrt(o["T_mr"] / (2 * P.rho * P.A_mr)), rel=1e-15)
    profile = P.rho * P.A_mr * (P.Omega_nom * P.R_mr) ** 3 * P.sigma_mr * P.C_D0_mr / 8
    assert hb.power_momentum - hb.thrust * hb.v_momentum == pytest.approx(profile, rel=1e-12)
    assert hb.v_i == pytest.approx(hb.v_momentum, rel=1e-9)
    assert hb.weight_and_download == pytest.approx(P.weight + o["Z_fus"] + o["Z_ht"])
    assert hb.vertical_thrust == pytest.approx(hb.weight_and_download, rel=0.01)
    assert hb.tail_moment == pytest.approx(hb.torque, rel=0.01)
    assert hb.mirror_holds and hb.mirror_deviation < 2e-9
    assert hb.to_record()["weight_and_download"] == hb.weight_and_download


def test_hover_balance_sees_a_trim_that_is_not_a_mirror(heli, hover):
    other = trim(level_flight(2.0), heli.with_params(rotation=-heli.params.rotation))
    hb = hover_balance(hover, other, heli.params)
    assert not hb.mirror_holds and hb.mirror_deviation > 1e-6


def test_compare_methods_newton_quadratic_chord_linear(heli):
    mc = compare_methods(level_flight(0.0), heli)
    assert [r.method for r in (mc.newton, mc.chord, mc.broyden)] == ["newton", "chord", "broyden"]
    e = mc.chord.residual_norms
    assert np.allclose(mc.chord_ratios, e[2:] / e[1:-1]) and len(mc.chord_ratios) == len(e) - 2
    assert 0.05 < mc.chord_settled < 0.9                  # linear: a steady ratio below one
    assert mc.broyden_ratios[-1] < 0.1 * mc.chord_settled  # superlinear
    assert mc.difference("broyden") < 1e-8 and mc.difference("scipy") < 1e-8
    assert mc.difference("chord") == float(np.max(np.abs(mc.chord.x - mc.newton.x)))


def test_compare_methods_takes_the_newton_solution_it_is_given(heli, hover):
    """The hover trim the caller has is Newton's from the declared guess: taken as it is, and the same as solving."""
    mc = compare_methods(level_flight(0.0), heli, newton=hover)
    assert mc.newton is hover
    again = compare_methods(level_flight(0.0), heli).newton
    assert np.array_equal(again.x, hover.x) and np.array_equal(again.residual_norms, hover.residual_norms)


def test_climb_sweep_power_against_weight_times_climb_rate(heli, ref):
    tc = ref.values["theta_c"]
    offsets = np.array([-0.01, 0.0, 0.01])
    climbs = trim_outward([climb_descent(10.0, tc + d) for d in offsets], offsets < 0, heli, x0=ref)
    cs = climb_sweep(climbs, ref, heli.params.weight)
    assert cs.dP[1] == pytest.approx(0.0, abs=1e-6) and cs.climb_rate[1] == pytest.approx(0.0, abs=1e-7)
    assert cs.climb_rate[0] < 0 < cs.climb_rate[2] and np.all(np.diff(cs.gamma_v) > 0)
    k = [0, 2]
    assert np.allclose(cs.power_ratio(k), cs.dP[k] / (heli.params.weight * cs.climb_rate[k]))
    assert np.all(np.abs(cs.power_ratio(k) - 1) < 0.15)
    assert np.allclose(cs.tail_share(k), 1 - cs.dP_mr[k] / cs.dP[k])
    assert np.all(cs.main_rotor_ratio(k) > 0)
    assert np.allclose(cs.theta_c, tc + offsets)
    assert cs.download.shape == (3,) and np.all(cs.thrust > 0)


def test_static_derivatives_signs_and_the_quasi_static_solve(heli, ref):
    sd = static_derivatives(ref, heli)
    assert sd.A.shape == (8, 8) and sd.B.shape == (8, 4)
    assert sd.Mu > 0 and sd.Lv < 0 and sd.Nv > 0
    assert sd.Mu == sd.A[STATES.index("q"), STATES.index("u")]
    assert sd.M_theta1s == sd.B[STATES.index("q"), 1]
    assert np.allclose(sd.lateral_controls @ sd.lateral_gradients, [-sd.Lv, -sd.Nv], rtol=1e-12, atol=0)


def test_static_derivatives_match_the_sideslip_trims(heli, ref):
    tc = ref.values["theta_c"]
    near = trim_sequence([lateral_static_stability(10.0, s * 0.5 * math.pi / 180, tc) for s in (-1, 1)], heli,
                         x0=ref)
    sd = static_derivatives(ref, heli)
    g = [central_gradient(near, "theta_1c", "v"), central_gradient(near, "theta_cr", "v")]
    assert np.allclose(g, sd.lateral_gradients, rtol=0.05)


def test_central_gradient_worked_case():
    X0, X1 = np.zeros(13), np.zeros(13)
    X0[STATES.index("v")], X1[STATES.index("v")] = -0.5, 1.5
    lo = SimpleNamespace(values={"theta_1c": 0.1}, X=X0)
    hi = SimpleNamespace(values={"theta_1c": 0.5}, X=X1)
    assert central_gradient([lo, hi], "theta_1c", "v") == pytest.approx(0.2)


def _fake(V, K_ht=1.0, iters=(3, 4)):
    return SimpleNamespace(problem=SimpleNamespace(condition=SimpleNamespace(V=V)), names=["a", "theta_cr"],
                           outputs={"K_ht": K_ht, "inflow_iterations": iters})


def test_envelope_end_record_reads_its_stop():
    kt = KNOT  # [m/s]
    results = [_fake(0.0, 0.5, (9, 2)), _fake(30 * kt, 0.99), _fake(38 * kt, 1.0005), _fake(40 * kt, 1.0)]
    J = np.array([[1.0, 3.0], [2.0, 4.0]])
    end = EnvelopeEnd(np.arange(3.0), SimpleNamespace(results=results), {"jacobian": J}, {}, {}, 0.0,
                      ThrustLimits(1.0, 1.0, 0.1, 0.0))
    assert end.last is results[-1] and end.V_stop == 40 * kt
    assert end.last10 == results[1:]                      # 30 kt and on: within 10 kt of the stop
    assert end.K_ht_deviation == pytest.approx(0.01)
    assert end.inflow_iterations == 9
    assert np.array_equal(end.column("theta_cr"), [3.0, 4.0])
    assert np.allclose(end.column_norms, [math.sqrt(5), 5.0])


def test_envelope_end_column_terms_null_direction_spread_and_shown_trims():
    results = [_fake(k * KNOT) for k in (0.0, 1.0, 2.0, 2.5, 2.75)]
    for r in results:
        r.targets = ["v'", "r'"]
    J = np.array([[1.0, 3.0], [2.0, 4e-4]])
    end = EnvelopeEnd(np.arange(3.0), SimpleNamespace(results=results),
                      {"jacobian": J, "variables": {"a": 0.01, "theta_cr": -0.9999, "b": -0.02}},
                      {}, {0.5: 2.75 * KNOT + 0.1, 2.0: 2.75 * KNOT - 0.3}, 0.0, ThrustLimits(1.0, 1.0, 0.1, 0.0))
    assert end.column_norm("theta_cr") == pytest.approx(3.0, rel=1e-7)
    assert end.other_column_norm("theta_cr") == pytest.approx(math.sqrt(5))
    assert end.column_terms("theta_cr") == [("v'", 3.0)]          # 4e-4 is below 1e-3 of the largest
    assert end.column_terms("theta_cr", rel=1e-4) == [("v'", 3.0), ("r'", 4e-4)]
    assert end.null_others("theta_cr") == 0.02
    assert end.smooth_spread == pytest.approx(0.3)
    shown = end.shown((0.0, 2.0), refined=2)
    assert shown == [results[0], results[2], results[3], results[4]]


def test_trim_outward_puts_the_centre_between_the_two_sides(heli, ref):
    rates = np.array([-0.2, 0.2])
    out = trim_outward([coordinated_turn(10.0, w) for w in rates], rates < 0, heli, x0=ref, centre=ref)
    assert len(out) == 3 and out[1] is ref and out[0].turn_rate < 0 < out[2].turn_rate


@pytest.fixture(scope="module")
def autos(heli):
    start = trim(autorotation(15.0), heli, x0=trim(level_flight(15.0), heli).values)
    return trim_outward([autorotation(14.0), autorotation(17.0)], [True, False], heli, x0=start, centre=start)


def test_autorotation_sweep_descends_on_zero_net_torque_outside_the_vortex_ring(heli, autos):
    au = autorotation_sweep(autos, heli.params)
    assert len(au.states) == 3 and np.allclose(au.V, [14.0, 15.0, 17.0])
    assert np.max(np.abs(au.net_torque)) < 1e-7
    assert np.all(au.descent_rate > 0)
    assert np.allclose(au.V_horizontal ** 2 + au.descent_rate ** 2, au.V ** 2)
    assert np.allclose(au.Omega, heli.params.Omega_nom) and np.all(au.theta_c < 0.2)
    lo, hi = au.descent_ratios
    assert 2 < lo <= hi and au.clear_of_vortex_ring
    assert lo == min(w["descent_ratio"] for w in au.wakes)
    assert np.all(au.gamma_v < 0) and np.allclose(au.descent_rate, -au.V * np.sin(au.gamma_v))


def test_autorotation_sweep_sees_the_vortex_ring():
    au = autorotation_sweep([], None)
    au.states.extend([SimpleNamespace(wake={"descent_ratio": 1.0, "state": "vortex ring"}),
                      SimpleNamespace(wake={"descent_ratio": 3.0, "state": "windmill brake"})])
    assert not au.clear_of_vortex_ring and au.descent_ratios == (1.0, 3.0)


def test_turn_sweep_forces_of_a_level_turn(heli, ref):
    turns = trim_sequence([coordinated_turn(10.0, w) for w in (0.2, 0.4)], heli, x0=ref)
    ts = turn_sweep(turns, heli)
    assert ts.forces[1] == turn_force(turns[1], heli)
    expect = np.arctan(10.0 * np.array([0.2, 0.4]) / heli.params.g)
    assert np.allclose(ts.tilt, expect, atol=1e-8)
    assert np.allclose(ts.load_factor, 1 / np.cos(expect), rtol=1e-7)
    assert max(ts.euler_rate_error) < 1e-12 and len(ts.lean) == 2
    assert np.allclose(ts.turn_rate, [0.2, 0.4])
    phi0 = ref.values["phi"]
    assert np.array_equal(ts.bank_change(phi0), [turns[0].values["phi"] - phi0, turns[1].values["phi"] - phi0])
    assert np.all(ts.bank_change(phi0) > 0)               # a turn to starboard banks to starboard
    log = CheckLog("t")
    ts.log_level_turn(log, "turn", "turn rate", expect)
    assert [c.id for c in log.checks] == ["t.turn_load_factor", "t.turn_force_tilt"]
    assert log.checks[0].quantity == "load factor |F_aero|/W per turn rate [-]"
    assert all(c.verdict == "pass" for c in log.checks)
    ts.log_level_turn(log, "wrong", "turn rate", expect + 0.01)
    assert [c.verdict for c in log.checks[2:]] == ["fail", "fail"]


def test_largest_difference_pairs_the_trims():
    a = [SimpleNamespace(values={"x": 1.0, "y": 2.0}), SimpleNamespace(values={"x": 0.0, "y": 0.0})]
    b = [SimpleNamespace(values={"x": 1.5, "y": 2.0}), SimpleNamespace(values={"x": 0.0, "y": -0.7})]
    assert largest_difference(a, b, ("x", "y")) == pytest.approx(0.7)
    assert largest_difference(a, b, ("x",)) == pytest.approx(0.5)


def test_tally_counts_and_sees_an_unconverged_trim():
    prob = SimpleNamespace(tol=1e-9)
    ok = SimpleNamespace(iterations=4, residual_norm=1e-12, problem=prob, n_evals=30, converged=True)
    slow = SimpleNamespace(iterations=7, residual_norm=5e-10, problem=SimpleNamespace(tol=1e-8), n_evals=50,
                           converged=True)
    t = tally([ok, slow])
    assert (t.n, t.iterations, t.residual, t.tol, t.evaluations, t.converged) == (2, 7, 5e-10, 1e-9, 80, True)
    bad = SimpleNamespace(iterations=4, residual_norm=2e-9, problem=prob, n_evals=30, converged=True)
    assert not tally([ok, bad]).converged and tally([ok]).to_record()["n"] == 1


def test_sweep_agreement_over_the_common_trims():
    def res(x, n):
        return SimpleNamespace(x=np.array(x), n_evals=n)

    other = SimpleNamespace(results=[res([0.0, 1.0], 5), res([0.1, 2.0], 5)])
    reference = SimpleNamespace(results=[res([0.0, 1.0], 20), res([0.1, 2.5], 30), res([0.2, 3.0], 40)])
    a = sweep_agreement(other, reference)
    assert (a.n_common, a.difference, a.reference_evaluations) == (2, 0.5, 50)
