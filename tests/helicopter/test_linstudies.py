"""Tests of the linearization chapter's study records (analysis.helicopter.linstudies): worked cases and parts."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.dimensional import STATES8, Inertia
from analysis.helicopter.linmodel import linearize_trim, signatures
from analysis.helicopter.linstudies import (SLOPE_RANGES, TURN_SANITY, DerivativeChecks, ReductionStudy, ab_error,
                                            changed_kinematic_entries, derivative_checks, derivative_sweep,
                                            dominated_from, heave_of, holding, inertia_study, jacobian_study,
                                            kinematic_rows_max, log_rank_checks, log_sanity_checks, log_turn_sanity,
                                            model_sanity, pitch_rate_remainders, rank_tests, reduction_study,
                                            roll_yaw, small_perturbation, straight_flight_derivatives,
                                            turn_body_rates, turn_linearization, turn_modes, turn_sanity)
from analysis.numerics.heave import heave_response
from analysis.numerics.stepstudy import relative_error
from analysis.helicopter.sanity import expected_terms, sanity_check
from analysis.helicopter.trim import coordinated_turn, level_flight, trim
from analysis.helicopter.xcell import INPUTS, Helicopter


@pytest.fixture(scope="module")
def heli():
    return Helicopter()


@pytest.fixture(scope="module")
def lin(heli):
    return {V: linearize_trim(trim(level_flight(V), heli), heli) for V in (0.0, 10.0)}


def test_jacobian_study_reference_far_better_than_the_best_difference(heli):
    t = trim(level_flight(10.0), heli)
    js = jacobian_study(heli.rigid_body_f, {10.0: tuple(t)}, np.logspace(-9, -2, 8), (1e-3, 4e-4))
    assert list(js.studies) == [10.0] and len(js.references[10.0]) == 2
    assert js.references[10.0][0].J.shape == (8, 12)
    assert js.reference_floor < 1e-9 and js.reference_estimate < 1e-9
    best = js.studies[10.0].best("central")[1]
    assert max(js.reference_floor, js.reference_estimate) < 0.1 * best
    err = js.error_at("central", 1e-5)
    assert list(err) == [10.0] and err[10.0] == js.studies[10.0].error_at("central", 1e-5)


def test_jacobian_study_slopes_spreads_and_best_error_over_the_declared_ranges(heli):
    t = trim(level_flight(0.0), heli)
    js = jacobian_study(heli.rigid_body_f, {0.0: tuple(t)}, np.logspace(-12, -1, 23), (1e-3, 4e-4))
    st = js.studies[0.0]
    assert list(SLOPE_RANGES) == ["f", "c", "rc"]
    slopes = js.slopes(0.0)
    assert slopes == (st.slope("forward", 1e-6, 1e-3), st.slope("central", 1e-5, 1e-2),
                      st.slope("central", 1e-12, 1e-9))
    assert abs(slopes[0] - 1) < 0.2 and abs(slopes[1] - 2) < 0.2 and slopes[2] < 0   # O(h), O(h^2), O(eps/h)
    spreads = js.slope_spreads(0.0)
    assert list(spreads) == ["f", "c", "rc"]
    assert spreads["c"] == st.slope_spread("central", 1e-5, 1e-2, floor=js.reference_floor) >= 0
    assert js.best_error("central") == st.best("central")[1] < js.best_error("forward")


def test_small_perturbation_of_a_quadratic_model_worked_case():
    # f(x, u) = A x + B u + c x0^2 e0: the remainder is c eps^2 d0^2, exactly quadratic
    A, B = np.diag([-1.0, -2.0]), np.array([[1.0], [0.0]])

    def f(x, u):
        return A @ x + B @ u + np.array([0.5 * x[0] ** 2, 0.0])

    model = SimpleNamespace(x0=np.zeros(2), u0=np.zeros(1), A=A, B=B, V=5.0)
    d = np.array([1.0, 0.0, 0.0])
    pr = small_perturbation(f, model, d, (0.2, 0.1))
    assert pr.absolute == pytest.approx((0.5 * 0.04, 0.5 * 0.01))
    assert pr.ratios == pytest.approx([4.0])
    assert pr.relative[0] == pytest.approx(0.02 / np.linalg.norm([-0.2 + 0.02, 0.0]))
    assert pr.rows()[1] == ["5", 0.1, pr.absolute[1], pr.relative[1]]


def test_small_perturbation_of_the_helicopter_is_second_order(heli, lin):
    d = np.random.default_rng(34).uniform(-1.0, 1.0, 12)
    pr = small_perturbation(heli.rigid_body_f, lin[10.0], d, (1e-2, 5e-3, 2.5e-3))
    assert all(3.0 < r < 5.0 for r in pr.ratios) and max(pr.relative) < 0.05


def test_rank_tests_rows_and_the_logged_checks(lin):
    sensors = {"AHRS (p, q, r, θ, φ)": ("p", "q", "r", "theta", "phi"), "rate gyros (p, q, r)": ("p", "q", "r")}
    t = rank_tests(lin[10.0], sensors)
    assert t.V == 10.0 and t.ctrb[0].rank == 8 and t.ctrb[1].controllable
    assert [r[1] for r in t.rows()] == ["controllability (4 inputs)", "observability, AHRS (p, q, r, θ, φ)",
                                        "observability, rate gyros (p, q, r)"]
    assert t.rows()[1][2] == t.obsv["AHRS (p, q, r, θ, φ)"][0].rank == 8
    pbh = t.pbh_rows("rate gyros (p, q, r)")
    assert len(pbh) == len(t.obsv["rate gyros (p, q, r)"][1].modes) and pbh[0][0] == "10"
    log = CheckLog("t")
    log_rank_checks(log, {10.0: t}, "AHRS (p, q, r, θ, φ)")
    assert [c.id for c in log.checks] == ["t.ctrb_10", "t.obsv_ahrs_10"]
    assert all(c.verdict == "pass" and c.computed == 8 for c in log.checks)


def test_rank_tests_see_an_unobservable_state():
    A = np.diag([-1.0, -2.0])
    model = SimpleNamespace(A=A, B=np.array([[1.0], [1.0]]), V=0.0)
    t = rank_tests(model, {"first": ("a",)}, states=("a", "b"))
    assert t.ctrb[0].rank == 2 and t.obsv["first"][0].rank == 1 and not t.obsv["first"][1].observable


def test_model_sanity_is_the_sanity_check_at_the_models_trim(lin):
    m = lin[10.0]
    a = model_sanity(m, atol=1e-6, include_zeros=True, include_velocity=False)
    b = sanity_check(m.A, STATES8, m.theta0, m.phi0, m.U0, m.V0, m.W0, m.g, atol=1e-6, include_zeros=True,
                     include_velocity=False)
    assert a.rows() == b.rows() and a.all_hold
    assert holding(a) == f"{len(a)} of {len(a)}"
    log = CheckLog("t")
    log_sanity_checks(log, {0.0: a, 10.0: a}, [10.0])
    assert [c.id for c in log.checks] == ["t.sanity_exact_10", "t.sanity_zeros_10"]
    assert log.checks[1].computed == holding(a.select("zero"))


def test_holding_counts_failures():
    table = [SimpleNamespace(holds=True), SimpleNamespace(holds=False), SimpleNamespace(holds=True)]
    assert holding(table) == "2 of 3"


def test_log_turn_sanity_one_check_per_kind(heli):
    lt = linearize_trim(trim(coordinated_turn(10.0, 0.3), heli), heli, allow_rates=True)
    san = model_sanity(lt, atol=1e-6, include_zeros=True, include_velocity=False, inertia=lt.inertia.moments(),
                       **lt.rates())
    log = CheckLog("t")
    log_turn_sanity(log, san)
    assert [c.id for c in log.checks] == [f"t.{cid}" for _, cid, _ in TURN_SANITY]
    assert log.checks[2].computed == "0 of 0"            # no velocity terms asked for


def test_pitch_rate_remainders_and_where_the_velocity_dominates():
    ms = [SimpleNamespace(U0=0.0, W0=0.0, entry=lambda r, c: 1.0),
          SimpleNamespace(U0=10.0, W0=-2.0, entry=lambda r, c: {("w", "q"): 11.0, ("u", "q"): 3.0}[(r, c)])]
    rz, rx = pitch_rate_remainders(ms)
    assert np.isnan(rz[0]) and np.isnan(rx[0])
    assert rz[1] == pytest.approx(0.1) and rx[1] == pytest.approx(0.5)
    V = np.array([0.0, 5.0, 10.0, 15.0])
    assert dominated_from(V, [True, False, True, True]) == 10.0
    assert dominated_from(V, [True, True, True, True]) == 0.0
    assert math.isnan(dominated_from(V, [True, True, True, False]))


def test_turn_body_rates_worked_case():
    p, q, r = turn_body_rates(0.3, math.radians(-5.0), math.radians(20.0))
    assert p == pytest.approx(0.3 * math.sin(math.radians(5.0)))
    assert q ** 2 + r ** 2 + p ** 2 == pytest.approx(0.09)
    assert q / r == pytest.approx(math.tan(math.radians(20.0)))


def test_roll_yaw_solves_the_coupled_equations():
    I = Inertia(8.0, 0.2, 0.3, 0.4, 0.05)
    L, N = 1.5, -0.7
    p, r = roll_yaw(I, L, N)
    assert I.Ixx * p - I.Ixz * r == pytest.approx(L) and I.Izz * r - I.Ixz * p == pytest.approx(N)
    p0, r0 = roll_yaw(Inertia(8.0, 0.2, 0.3, 0.4, 0.0), L, N)
    assert (p0, r0) == pytest.approx((L / 0.2, N / 0.4))


def test_ab_error_takes_the_worse_of_the_two_and_the_rows_asked_for():
    A_ref, B_ref = np.array([[1.0, 2.0], [10.0, 0.0]]), np.array([[4.0], [1.0]])
    A = A_ref + np.array([[0.0, 0.2], [0.0, 0.0]])       # row 0: 0.2 / 2
    B = B_ref + np.array([[0.0], [0.5]])                  # row 1: 0.5 / 1
    assert ab_error(A, B, A_ref, B_ref) == pytest.approx(0.5)
    assert ab_error(A, B, A_ref, B_ref, rows=[0]) == pytest.approx(0.1)


def test_kinematic_rows_max_reads_rows_4_and_8():
    M = np.zeros((8, 3))
    M[3, 1], M[7, 2], M[0, 0] = -0.4, 0.3, 9.0
    assert kinematic_rows_max(M) == 0.4


@pytest.fixture(scope="module")
def turn_model(heli):
    return linearize_trim(trim(coordinated_turn(10.0, 0.3), heli), heli, allow_rates=True)


def test_straight_flight_reading_of_a_turn_puts_the_rates_into_the_derivatives(turn_model):
    lt = turn_model
    D = straight_flight_derivatives(lt)
    assert D.shape == (8, 8)
    assert kinematic_rows_max(D) > 0.1 * 0.3               # (4,8), (8,4) carry psi'
    assert kinematic_rows_max(lt.derivatives().D) < 1e-9  # the turn's own K removes them


def test_changed_kinematic_entries_of_the_turn_are_the_attitude_couplings(turn_model):
    lt = turn_model
    terms = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g, inertia=lt.inertia.moments(), **lt.rates())
    straight = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g)
    assert changed_kinematic_entries(terms, straight, 1e-8) == [(4, 8), (8, 4)]
    assert changed_kinematic_entries(terms, terms, 1e-8) == []


def test_turn_linearization_one_equilibrium_for_both_governors(heli):
    tl = turn_linearization(heli, 10.0, 0.3)
    assert tl.trim.turn_rate == pytest.approx(0.3) and tl.model.A.shape == (8, 8)
    assert len(tl.full.states) > 8 and tl.reduced.A.shape == (8, 8)
    assert tl.residual < 1e-8
    d_x, d_u = tl.governor_difference
    assert d_x == float(np.abs(tl.trim.X[:8] - tl.trim_ideal.X[:8]).max()) and max(d_x, d_u) < 1e-9
    assert tl.reduction_error == ab_error(tl.reduced.A, tl.reduced.B, tl.model.A, tl.model.B) < 1e-7


def test_reduction_study_reproduces_the_quasi_static_model_and_pairs_the_modes(heli, lin):
    trims = {V: trim(level_flight(V), heli) for V in (0.0, 10.0)}
    red = reduction_study(heli, trims, lin, (0.0,), signatures(), signatures(full=True))
    assert list(red.full) == [0.0, 10.0] and list(red.pairs) == [0.0]
    assert red.full[0.0].A.shape[0] > 8 and red.reduced[0.0].A.shape == (8, 8)
    assert red.error == max(ab_error(red.reduced[V].A, red.reduced[V].B, lin[V].A, lin[V].B) for V in (0.0, 10.0))
    assert red.error < 1e-7
    assert len(red.rows()) == len(red.pairs[0.0])
    pr, pf = red.mode(0.0, "pitch")
    assert pr.imag == 0 and pf.imag > 1.0                    # the reduced pitch root real, the full one a pair
    slow = red.slow(-0.5)
    assert slow and all(red.compared[k][1].real > -0.5 for k in slow)
    assert red.slow_names(-0.5) == ", ".join(sorted({k[1] for k in slow}))
    assert 0 < red.slow_error(-0.5) < 0.1


def test_reduction_study_slow_modes_worked_case():
    pairs = {0.0: [SimpleNamespace(reduced_name="phugoid", reduced=0.1 + 0.5j, full=0.1 + 0.4j, row=lambda: ["a"]),
                   SimpleNamespace(reduced_name="pitch", reduced=-9.0 + 0j, full=-4.0 + 8j, row=lambda: ["b"]),
                   SimpleNamespace(reduced_name="–", reduced=0j, full=-30.0 + 0j, row=lambda: ["c"])]}
    red = ReductionStudy({0.0: None}, {}, {}, pairs)
    assert set(red.compared) == {(0.0, "phugoid"), (0.0, "pitch")}
    assert red.slow(-0.5) == [(0.0, "phugoid")] and red.slow_names(-0.5) == "phugoid"
    assert red.slow_error(-0.5) == pytest.approx(0.1 / abs(0.1 + 0.4j))
    assert red.rows() == [["a"], ["b"], ["c"]]


def test_inertia_study_general_form_holds_and_the_printed_rows_do_not(heli, lin):
    inr = inertia_study(heli, lin[10.0], 10.0, 0.05)
    ip, iq, ir = (STATES8.index(s) for s in "pqr")
    p_row, r_row = inr.rows
    assert np.allclose(p_row, inr.coupled.A[ip], rtol=0, atol=1e-7 * inr.scale("p"))
    assert np.allclose(r_row, inr.coupled.A[ir], rtol=0, atol=1e-7 * inr.scale("r"))
    assert inr.naive_error > 1e-3                           # Ixz ignored: wrong
    B, itc = lin[10.0].B, INPUTS.index("theta_c")
    assert inr.corrected_31 == pytest.approx(B[iq, itc], rel=1e-6)
    assert inr.printed_31 / inr.corrected_31 == pytest.approx(inr.model.inertia.Iyy / inr.model.inertia.m)
    assert inr.M_theta_c == inr.DB[iq, itc]
    assert np.allclose(inr.corrected_r, B[ir], rtol=1e-6, atol=1e-9)
    assert not np.allclose(inr.printed_r, B[ir], rtol=1e-3, atol=1e-6)
    assert np.allclose(inr.printed_p, B[ip], rtol=1e-6, atol=1e-9)    # holds only because Ixz = 0
    assert np.allclose(inr.corrected_p_coupled, inr.coupled.B[ip], rtol=1e-6, atol=1e-9)
    assert not np.allclose(inr.printed_p_coupled, inr.coupled.B[ip], rtol=1e-3, atol=1e-6)


def test_derivative_sweep_series_and_estimates(heli):
    hover = trim(level_flight(0.0), heli)
    ds = derivative_sweep(heli, [0.0, 5.0, 10.0], hover)
    assert list(ds.V) == [0.0, 5.0, 10.0] and len(ds.derivatives) == 3
    Xu = ds.series("Xu")
    assert list(Xu) == [d["Xu"] for d in ds.derivatives] and np.all(Xu < 0)
    P = heli.params
    share = ds.fuselage_share(5.0)
    assert share.shape == (2,)
    assert share[1] == pytest.approx(-P.rho * 10.0 * P.S_fus_x / P.m / (Xu[2] / P.m))
    assert ds.Mq_estimate == pytest.approx(-(P.K_beta + hover.outputs["T_mr"] * P.h_mr) * P.tau_e)
    assert 0.8 < ds.series("Mq")[0] / ds.Mq_estimate < 1.25
    Mw = ds.series("Mw")
    assert ds.Mw_ratio == pytest.approx(abs(Mw[0]) / np.abs(Mw).max()) and ds.Mw_ratio <= 1.0


@pytest.fixture(scope="module")
def turn(heli):
    return turn_linearization(heli, 10.0, 0.3)


def test_turn_sanity_extended_forms_hold_and_the_straight_ones_fail_where_expected(heli, turn):
    ts = turn_sanity(heli, turn, 1e-6)
    assert ts.model is turn.model and ts.atol == 1e-6
    assert ts.extended.all_hold and ts.alone.all_hold and ts.reduced.all_hold
    assert len(ts.reduced.select("velocity", "rate")) > 0
    assert ts.direct_error < 1e-7 and ts.kinematic < 1e-9
    assert ts.printed_failures == ts.expected_failures == [(4, 8), (8, 4)]
    assert abs(ts.terms[("phi", "phi")].value) < 1e-12
    assert np.array_equal(ts.straight_derivatives, straight_flight_derivatives(turn.model))
    assert ts.straight_error > 1e-3 and ts.straight_kinematic > 0.1 * 0.3


def test_turn_modes_pair_the_spiral_and_name_both_tables(lin, turn):
    tm = turn_modes(lin[10.0], turn.model, 10.0, signatures())
    assert len(tm.turn_of) == len(tm.level.modes)
    lvl, trn = tm.pair("spiral")
    assert lvl is tm.level["spiral"] and trn in tm.turn.modes
    assert trn is tm.turn_of[tm.level.modes.index(lvl)]
    assert abs(tm.turn["phugoid"].wn - tm.level["phugoid"].wn) > 0   # the turn changes the slow modes


def test_heave_of_the_hover_model_is_a_first_order_climb_response(lin):
    fit = heave_of(lin[0.0])
    assert fit is not None
    x0 = dict(zip(lin[0.0].states, map(float, lin[0.0].x0)))
    ref = heave_response(lin[0.0].A, lin[0.0].B, lin[0.0].states, lin[0.0].inputs, unit="m/s per rad",
                         trim={"theta0": x0["theta"], "phi0": x0["phi"], "U0": x0["u"], "V0": x0["v"],
                               "W0": x0["w"]})
    assert (fit.K, fit.T, fit.tau, fit.r2) == (ref.K, ref.T, ref.tau, ref.r2)
    assert fit.unit == "m/s per rad" and fit.K > 0 and fit.T > 0 and fit.r2 > 0.99   # collective up climbs


def test_derivative_checks_both_routes_agree_and_the_columns_are_named(heli, lin):
    dc = derivative_checks(heli, lin)
    assert list(dc.derivatives) == list(lin) == list(dc.direct)
    assert dc.normalisation_error < 1e-13 and dc.kinematic < 1e-9 and dc.direct_error < 1e-7
    a, b = INPUTS.index("theta_cr"), INPUTS.index("theta_c")
    expect = min(relative_error(lin[V].B[:, [a]], lin[V].B[:, [b]])[0] for V in lin)
    assert dc.column_difference("theta_cr", "theta_c") == expect > 0.01
    assert dc.column_difference("theta_c", "theta_c") == 0.0


def test_derivative_checks_kinematic_rows_worked_case():
    D = np.zeros((8, 8))
    D[STATES8.index("theta"), 2] = 0.25
    ders = SimpleNamespace(D=D)
    dc = DerivativeChecks({0.0: None, 5.0: None}, {0.0: SimpleNamespace(D=np.zeros((8, 8))), 5.0: ders}, {})
    assert dc.kinematic == 0.25
