"""Tests of the trim chapter's row studies (analysis.helicopter.trim.rowstudies): worked cases and their parts."""

import math

import numpy as np
import pytest

from analysis.helicopter.trim import (KNOT, autorotation, coordinated_turn, lateral_static_stability, level_flight,
                                      trim, trim_sequence)
from analysis.helicopter.trim.rowstudies import (ClimbStudy, FreeRotorStudy, LongitudinalStudy, autorotation_study,
                                                 bank_turn_study, climb_study, free_rotor_study, lateral_study,
                                                 level_sweeps, longitudinal_study, turn_study)
from analysis.helicopter.trim.studies import static_derivatives
from analysis.helicopter.xcell import STATES, Helicopter, load_params

DEG = 180 / math.pi


@pytest.fixture(scope="module")
def P():
    return load_params("xcell60")


@pytest.fixture(scope="module")
def heli(P):
    return Helicopter(P)


@pytest.fixture(scope="module")
def ref(heli):
    return trim(level_flight(10.0), heli)


@pytest.fixture(scope="module")
def sd(ref, heli):
    return static_derivatives(ref, heli)


def test_longitudinal_gradient_is_the_central_difference_at_the_reference(heli, ref, sd):
    lon = longitudinal_study(heli, ref, 10.0, [9.0, 10.0, 11.0], sd)
    assert [r.problem.condition.V for r in lon.trims] == [9.0, 10.0, 11.0]
    assert lon.k_ref == 1
    t1s = [r.values["theta_1s"] for r in lon.trims]
    assert lon.gradient == (t1s[2] - t1s[0]) / 2.0
    assert lon.gradient < 0                                   # speed stable: forward cyclic to fly faster
    assert abs(lon.gamma_v[1]) < 1e-7                         # the reference collective gives level flight
    assert lon.estimate == -sd.Mu / sd.M_theta1s
    assert lon.estimate_share == pytest.approx(abs(lon.estimate / lon.gradient), rel=1e-14)


def test_longitudinal_record_reads_its_trims():
    class R:
        def __init__(self, t1s):
            self.values = {"theta_1s": t1s}
            self.gamma_v = 0.0

    class D:
        Mu, M_theta1s = 0.02, 40.0

    lon = LongitudinalStudy(np.array([8.0, 10.0, 12.0]), 10.0, [R(0.03), R(0.02), R(0.0)], D())
    assert lon.gradient == pytest.approx(-0.03 / 4)
    assert lon.estimate == pytest.approx(-0.0005)
    assert lon.estimate_share == pytest.approx(0.0005 / 0.0075)


def test_lateral_study_gradients_literal_reading_and_sideslip(heli, ref):
    lat = lateral_study(heli, ref, 10.0, np.array([-2.5, 0.0, 2.5]) / DEG)
    assert [r.gamma_h for r in lat.trims] == pytest.approx([-2.5 / DEG, 0.0, 2.5 / DEG], abs=1e-15)
    lo, hi = trim_sequence([lateral_static_stability(10.0, s * 0.5 / DEG, ref.values["theta_c"]) for s in (-1, 1)],
                           heli, x0=ref)
    iv = STATES.index("v")
    assert lat.cyclic_gradient == (hi.values["theta_1c"] - lo.values["theta_1c"]) / (hi.X[iv] - lo.X[iv])
    assert lat.cyclic_gradient > 0                            # cyclic into the sideslip
    assert lat.beta[1] == pytest.approx(math.asin(lat.trims[1].X[iv] / 10.0))
    assert lat.beta[0] < 0 < lat.beta[2]
    assert abs(lat.literal.gamma_h) < 1e-7 and lat.literal_deviation < 1e-7   # the literal row: the reference


def test_bank_turn_returns_the_turn_rates_and_meets_the_level_turn_relations(heli, ref, P):
    rates = np.array([-0.2, 0.0, 0.2])
    turns = trim_sequence([coordinated_turn(10.0, w) for w in rates], heli, x0=ref)
    bt = bank_turn_study(heli, ref, 10.0, turns, rates, [-10.0, 0.0, 10.0], P.g)
    assert bt.back_rates == pytest.approx(rates, abs=1e-8)
    assert bt.rate_error < 1e-8 and bt.back_deviation < 1e-8
    assert [r.value("phi") for r in bt.trims] == pytest.approx(ref.values["phi"] + np.array([-10, 0, 10]) / DEG)
    assert bt.steepest == 2
    assert bt.level_turn_rate == pytest.approx(P.g * math.tan(10 / DEG) / 10.0)
    assert bt.sweep.turn_rate[0] < 0 < bt.sweep.turn_rate[2]
    assert bt.expected == pytest.approx(np.arctan(10.0 * bt.sweep.turn_rate / P.g))
    assert bt.tilt_error < 1e-8
    assert bt.collective_rise > 0                             # more collective to carry n > 1
    assert 0 < bt.bank_error < 1.0                            # about the level-turn bank, within a degree


@pytest.fixture(scope="module")
def nominal(heli):
    return trim(autorotation(15.0), heli, x0=trim(level_flight(15.0), heli).values)


def test_free_rotor_study_returns_the_nominal_trim_and_speeds_up_with_less_collective(heli, P, nominal):
    free = free_rotor_study(heli, P, nominal, np.array([-1.0, 0.0, 1.0]) / DEG)
    assert free.start.values["Omega"] == pytest.approx(P.Omega_nom, abs=1e-6)
    assert free.start.V == pytest.approx(15.0, abs=1e-6)
    assert len(free.trims) == 3 and free.trims[1] is free.start   # the zero step: the start, between the others
    assert free.Omega_offset == pytest.approx(0.1 * P.Omega_nom) and free.V_offset == 3.0
    assert free.sweep.theta_c == pytest.approx(nominal.values["theta_c"] + np.array([-1.0, 0.0, 1.0]) / DEG)
    assert np.all(free.slopes < 0)                                 # lower collective, higher rotor speed


def test_free_rotor_nominal_slope_is_between_the_third_and_fifth_trim():
    class S:
        Omega = np.array([5.0, 4.0, 3.0, 2.5, 2.0])
        theta_c = np.array([0.0, 0.1, 0.2, 0.3, 0.4])

    free = FreeRotorStudy(None, None, [], S(), 0.0, 0.0)
    assert free.nominal_slope == pytest.approx(-5.0)
    assert free.slopes == pytest.approx([-10.0, -10.0, -5.0, -5.0])


def test_autorotation_study_energy_estimate_and_lowest_speed(heli, P):
    auto = autorotation_study(heli, P, [14.0, 15.0, 17.0])
    assert [r.problem.condition.V for r in auto.trims] == [14.0, 15.0, 17.0]
    assert auto.index(15.0) == 1
    assert all(r.gamma_v < 0 for r in auto.trims)
    assert [r.problem.condition.V for r in auto.level] == pytest.approx(auto.sweep.V_horizontal)
    assert auto.energy_rate == pytest.approx([r.outputs["P_req"] / P.weight for r in auto.level])
    assert auto.energy_error == pytest.approx(np.abs(auto.sweep.descent_rate / auto.energy_rate - 1))
    assert 10.0 < auto.lowest_speed < 14.0
    assert auto.edge.failure is not None



def test_climb_study_steps_the_collective_and_the_level_step_flies_level(heli, ref, P):
    climb = climb_study(heli, ref, 10.0, np.linspace(-0.01, 0.01, 5), P.weight)
    tc = ref.values["theta_c"]
    assert [r.value("theta_c") for r in climb.sweep.trims] == pytest.approx(tc + np.linspace(-0.01, 0.01, 5))
    assert climb.level == 2 and climb.near == [0, 4]
    assert abs(climb.sweep.gamma_v[2]) < 1e-7
    assert climb.sweep.gamma_v[0] < 0 < climb.sweep.gamma_v[4]
    T = [r.outputs["T_mr"] for r in climb.sweep.trims]
    assert climb.thrust_change == pytest.approx([T[0] - ref.outputs["T_mr"], T[4] - ref.outputs["T_mr"]], abs=0)


def test_climb_study_indices_worked_case():
    class S:
        thrust = np.array([10.0, 11.0, 12.0, 13.0, 14.0, 15.0])
        reference = type("R", (), {"outputs": {"T_mr": 12.5}})()

    climb = ClimbStudy(np.array([-0.3, -0.2, -0.1, 0.0, 0.1, 0.2]), S())
    assert climb.level == 3 and climb.near == [1, 5]
    assert climb.thrust_change == pytest.approx([-1.5, 2.5])


def test_turn_study_meets_the_level_turn_relations(heli, ref, P):
    tu = turn_study(heli, ref, 10.0, [-0.2, 0.0, 0.2], P.g)
    assert tu.sweep.turn_rate == pytest.approx([-0.2, 0.0, 0.2], abs=1e-12)
    assert tu.expected == pytest.approx(np.arctan(10.0 * np.array([-0.2, 0.0, 0.2]) / P.g))
    assert tu.tilt_error < 1e-8 and tu.load_error < 1e-7
    assert tu.fastest == 2 and tu.wings_level == 1
    assert tu.bank_change[1] == pytest.approx(0.0, abs=1e-9)
    assert tu.bank_change[0] < 0 < tu.bank_change[2]
    assert 0 < tu.bank_error < 1.0 / DEG
    assert tu.collective_rise == tu.trims[2].values["theta_c"] - ref.values["theta_c"] > 0


def test_level_sweeps_three_ways_over_the_same_speeds(heli):
    lv = level_sweeps(heli, 4 * KNOT, step=2.0)
    assert lv.speeds == pytest.approx([0.0, 2 * KNOT, 4 * KNOT])
    for c in (lv.newton, lv.ideal, lv.broyden):
        assert [r.problem.condition.V for r in c.results] == pytest.approx(lv.speeds)
    assert lv.last is lv.newton.results[-1] and lv.V_edge == pytest.approx(4 * KNOT)
    assert lv.power == pytest.approx([r.outputs["P_req"] for r in lv.newton.results])
    assert lv.minimum_power == int(np.argmin(lv.power)) and lv.power[-1] < lv.power[0]   # power falls off hover
    agree = lv.agreement
    assert agree.n_common == 3 and agree.difference < 1e-7
    assert agree.reference_evaluations == sum(r.n_evals for r in lv.newton.results)
    assert lv.broyden.n_evals < agree.reference_evaluations
