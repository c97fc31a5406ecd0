"""Tests of the trim engine: hover physics, Newton vs chord, scipy cross-check, continuation, errors."""

import math

import numpy as np
import pytest

from analysis.numerics.newton import ConvergenceError, convergence_order
from analysis.helicopter.trim import (FlightCondition, TrimError, TrimProblem, TrimVariable, assemble, continuation,
                                      level_flight, residual_function, trim, trim_scipy)
from analysis.helicopter.xcell import STATES, Helicopter


@pytest.fixture(scope="module")
def heli():
    return Helicopter()


@pytest.fixture(scope="module")
def hover(heli):
    return trim(level_flight(0.0), heli)


def test_table_3_1_level_row_declared():
    p = level_flight()
    assert p.variable_names == ["theta_c", "theta_1c", "theta_1s", "theta_cr", "phi", "theta"]
    assert p.targets == ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")


def test_hover_trim_converges_and_whole_state_is_steady(heli, hover):
    assert hover.converged and np.linalg.norm(hover.residual) < 1e-9
    xd = heli.f(hover.X, hover.U)
    assert np.max(np.abs(xd[[STATES.index(s) for s in ("u", "w", "q", "v", "p", "r", "a1", "b1", "Omega")]])) < 1e-9
    X, U = hover                                           # unpacks like a tuple
    assert X is hover.X and U is hover.U


def test_hover_thrust_balances_weight_and_download(heli, hover):
    o = hover.outputs
    W = heli.params.weight
    Fz_other = o["Z_fus"] + o["Z_ht"]                       # download of fuselage and tail in the wake (> 0)
    assert Fz_other > 0
    vertical_thrust = -o["F_mr"][2]
    assert abs(vertical_thrust * math.cos(hover.values["phi"]) * math.cos(hover.values["theta"])
               - (W + Fz_other)) < 0.01 * W
    assert abs(o["T_mr"] - W) < 0.03 * W


def test_hover_power_against_momentum_theory(heli, hover):
    P = heli.params
    o = hover.outputs
    T = o["T_mr"]
    v_i = math.sqrt(T / (2 * P.rho * P.A_mr))
    assert abs(o["v_i_mr"] - v_i) < 1e-9 * v_i
    P_mom = T * v_i + P.rho * P.A_mr * (P.Omega_nom * P.R_mr) ** 3 * P.sigma_mr * P.C_D0_mr / 8
    assert abs(o["P_mr"] - P_mom) < 1e-6 * P_mom
    assert abs(o["P_req"] - o["P_eng"]) < 1e-6 * o["P_req"]   # governor supplies the demand


def test_tail_rotor_balances_main_rotor_torque(heli, hover):
    o = hover.outputs
    P = heli.params
    assert abs(P.l_tr * (abs(o["Y_tr"]) + np.sign(o["Y_tr"]) * o["Y_vf"]) - o["Q_mr"]) < 0.005 * o["Q_mr"]


def test_hover_attitude_signs(heli, hover):
    # clockwise rotor (rotation = -1): tail rotor thrust to port, balanced by a right roll
    assert heli.params.rotation == -1.0
    assert hover.outputs["Y_tr"] < 0
    assert 0.02 < hover.values["phi"] < 0.15
    assert abs(hover.values["theta"]) < 0.02


def test_rotation_flip_mirrors_lateral_trim(heli):
    for V in (0.0, 12.0):
        a = trim(level_flight(V), heli)
        b = trim(level_flight(V), heli.with_params(rotation=1.0))
        for k in ("theta_c", "theta_1s", "theta_cr", "theta", "a1", "omega_i"):
            assert abs(a.values[k] - b.values[k]) < 1e-9, k
        for k in ("theta_1c", "phi", "b1"):
            assert abs(a.values[k] + b.values[k]) < 1e-9, k


def test_newton_quadratic_chord_linear(heli):
    n = trim(level_flight(0.0), heli, method="newton")
    c = trim(level_flight(0.0), heli, method="chord")
    assert np.allclose(n.x, c.x, atol=1e-8)
    en = n.residual_norms[n.residual_norms > 1e-11]
    qn = convergence_order(en)
    assert qn[-1] > 1.6
    ec = c.residual_norms[c.residual_norms > 1e-11]
    rates = ec[2:] / ec[1:-1]
    assert np.all(rates[2:] < 0.5) and np.ptp(rates[3:]) < 0.05   # constant ratio: linear convergence
    assert abs(np.median(convergence_order(ec)) - 1) < 0.1
    assert c.iterations > n.iterations
    # Jacobians: Newton forms one per iteration, chord one in all
    assert n.n_evals > c.n_evals


def test_scipy_root_agrees(heli, hover):
    s = trim_scipy(level_flight(0.0), heli)
    assert np.max(np.abs(s.x - hover.x)) < 1e-8
    assert s.n_evals > 0


def test_non_convergence_raises_with_history(heli):
    with pytest.raises(TrimError) as ei:
        trim(level_flight(0.0), heli, method="chord", max_iter=3)
    assert isinstance(ei.value, ConvergenceError)
    assert len(ei.value.result.history) == 4 and "level" in str(ei.value)
    # the solver's own account, without the problem's description: the message ends with it, the reason names it
    assert ei.value.detail and "level" not in ei.value.detail and str(ei.value).endswith(ei.value.detail)
    assert ei.value.reason == "no convergence"


def test_power_limit_stops_continuation(heli):
    kt = 1852 / 3600
    c = continuation(level_flight(), heli, np.arange(40, 60) * kt, x0=trim(level_flight(40 * kt), heli),
                     refine=6)
    assert c.failure is not None and 40 * kt < c.failed_speed < 60 * kt
    last = c.results[-1]
    assert last.outputs["P_req"] > 0.99 * heli.params.P_eng_max
    # without the engine limit the same speed trims: the edge is physical (power), not numerical
    ideal = trim(level_flight(c.failed_speed), heli.with_governor("ideal"), x0=last)
    assert ideal.outputs["P_req"] > heli.params.P_eng_max


def test_bad_problem_declarations(heli):
    bad = TrimProblem("x", "x", FlightCondition(), (TrimVariable("theta_c"),), ("u_dot", "w_dot"))
    with pytest.raises(ValueError, match="variables"):
        residual_function(bad, heli)
    bad = TrimProblem("x", "x", FlightCondition(), (TrimVariable("nonsense"),), ("u_dot",))
    with pytest.raises(ValueError, match="unknown trim variable"):
        residual_function(bad, heli)
    with pytest.raises(ValueError, match="finite"):
        FlightCondition(V=float("nan"))


def test_assemble_sets_body_velocity_from_flight_path(heli):
    p = level_flight(20.0)
    X, U = assemble(p, heli, [0.1, 0, 0, 0.1, 0.0, -0.1, 0, 0, 25.0])
    assert abs(X[0] - 20 * math.cos(0.1)) < 1e-12 and abs(X[1] - 20 * math.sin(-0.1)) < 1e-12
    assert U[0] == 0.1


def test_trim_sequence_raises_and_earth_from_body_inverts():
    from analysis.helicopter.trim import climb_descent, earth_from_body, trim_sequence
    from analysis.helicopter.trim.assembly import _body_from_earth

    heli = Helicopter()
    seq = trim_sequence([level_flight(v) for v in (0.0, 2.0, 4.0)], heli)
    assert [r.problem.condition.V for r in seq] == [0.0, 2.0, 4.0] and all(r.converged for r in seq)
    with pytest.raises(TrimError, match="climb"):                      # V = 0: gamma_v has no effect
        trim_sequence([climb_descent(0.0, 0.09)], heli, x0=seq[0])
    b = _body_from_earth(0.3, -0.2, 1.1, (1.0, -2.0, 0.5))
    assert np.allclose(earth_from_body(0.3, -0.2, 1.1, b), (1.0, -2.0, 0.5), atol=1e-14)
    r = trim(climb_descent(10.0, 0.08), heli)
    assert r.value("theta_c") == 0.08 and r.value("gamma_v") == r.gamma_v
    assert abs(r.climb_rate - 10.0 * math.sin(r.gamma_v)) < 1e-15


def test_jacobian_null_direction_at_hover_and_at_the_tail_rotor_limit():
    from analysis.helicopter.trim import jacobian_null_direction
    ideal = Helicopter(governor="ideal")
    hov = trim(level_flight(0.0), ideal)
    d = jacobian_null_direction(hov, ideal)
    s = d["singular_values"]
    assert np.all(np.diff(s) <= 0) and d["cond"] == pytest.approx(s[0] / s[-1])
    assert d["cond"] == pytest.approx(hov.cond, rel=1e-3)          # central vs the solver's forward Jacobian
    assert sum(v * v for v in d["variables"].values()) == pytest.approx(1.0)
    assert sum(v * v for v in d["targets"].values()) == pytest.approx(1.0)
    assert set(d["variables"]) == set(hov.names) and set(d["targets"]) == set(hov.targets)
    # the ideal-governor level-flight trims end where the tail rotor thrust saturates: theta_cr loses its effect
    sweep = continuation(level_flight(), ideal, np.arange(60.0, 80.0, 2.0) * 1852 / 3600, x0=None, refine=12)
    assert sweep.failure is not None
    edge = jacobian_null_direction(sweep.results[-1], ideal)
    assert abs(edge["variables"]["theta_cr"]) > 0.99 and edge["cond"] > 1e4 > 100 * d["cond"]
    col = edge["jacobian"][:, sweep.results[-1].names.index("theta_cr")]
    assert sweep.results[-1].targets[int(np.argmax(np.abs(col)))] == "r_dot"   # what is left of the pedal: yaw


def test_broyden_trim_and_continuation_with_jacobian_reuse(heli):
    from analysis.helicopter.trim import KNOT, continuation

    rb = trim(level_flight(0.0), heli, method="broyden")
    rn = trim(level_flight(0.0), heli, method="newton")
    assert rb.converged and np.allclose(rb.x, rn.x, atol=1e-8)
    assert rb.n_evals < rn.n_evals
    speeds = np.arange(0.0, 10.0 + 1e-9, 2.0) * KNOT
    cn = continuation(level_flight(), heli, speeds, method="newton")
    cb = continuation(level_flight(), heli, speeds, method="broyden")
    cs = continuation(level_flight(), heli, speeds, method="broyden", predictor="secant")
    for c in (cb, cs):
        assert len(c.results) == len(cn.results) == len(speeds)
        assert max(np.abs(a.x - b.x).max() for a, b in zip(c.results, cn.results)) < 1e-7
        assert c.n_evals < cn.n_evals / 2
    # with the Jacobian reused, trims after the first form no Jacobian by differences (which would cost one
    # evaluation per variable): one evaluation per update, the guess, and a retried step at most per iteration
    assert all(r.n_evals < 2 * r.iterations + 1 < r.iterations + 1 + len(r.x) for r in cb.results[1:])
    assert cb.results[0].n_evals > cb.results[0].iterations + len(cb.results[0].x)
    with pytest.raises(ValueError, match="predictor"):
        continuation(level_flight(), heli, speeds, predictor="quadratic")


def test_far_starts_near_converge_to_the_reference_and_far_ones_fail_with_a_reason(heli):
    from analysis.helicopter.trim import START_COLUMNS, far_starts
    from analysis.numerics.newton import REASONS

    V = 30 * 1852 / 3600
    ref = trim(level_flight(V), heli)
    starts = far_starts(level_flight(V), heli, ref, (0.0, 5.0), draws=2)
    assert [(s.scale, s.draw) for s in starts] == [(0.0, 1), (0.0, 2), (5.0, 1), (5.0, 2)]
    assert all(s.same() and s.row()[2:3] == ["converged"] and s.row()[-1] == "same trim" for s in starts[:2])
    far = [s for s in starts if not s.converged]
    assert far and all(s.reason in REASONS and s.n_evals is None and s.row()[4] == "–" for s in far)
    assert all(len(s.row()) == len(START_COLUMNS) for s in starts)
    again = far_starts(level_flight(V), heli, ref, (0.0, 5.0), draws=2)   # seeded: the same draws each time
    assert [s.row() for s in again] == [s.row() for s in starts]


def test_turn_force_of_a_level_turn_tilts_by_atan_v_rate_over_g(heli):
    from analysis.helicopter.trim import coordinated_turn, turn_force

    ref = trim(level_flight(10.0), heli)
    level, turn = turn_force(ref, heli), turn_force(trim(coordinated_turn(10.0, 0.4), heli, x0=ref), heli)
    g = heli.params.g
    assert turn.tilt == pytest.approx(math.atan(10.0 * 0.4 / g), abs=1e-8)
    assert turn.load_factor == pytest.approx(1 / math.cos(turn.tilt), rel=1e-7) and level.load_factor < 1 + 1e-6
    assert turn.euler_rate_error < 1e-12 and abs(level.tilt) < 1e-8 and turn.lean != level.lean
    assert sorted(turn.to_record()) == ["euler_rate_error", "lean", "load_factor", "tilt"]


def test_autorotation_state_descends_with_no_net_torque(heli):
    from analysis.helicopter.trim import autorotation, autorotation_state

    r = trim(autorotation(15.0), heli, x0=trim(level_flight(15.0), heli).values)
    a = autorotation_state(r, heli.params)
    assert a.descent_rate > 0 and a.gamma_v < 0 and a.descent_rate == -a.climb_rate
    assert a.V_horizontal == pytest.approx(15.0 * math.cos(a.gamma_v)) and a.Omega == heli.params.Omega_nom
    assert abs(a.net_torque) < 1e-7 and a.wake["state"] == "windmill brake" and a.thrust == r.outputs["T_mr"]
