"""The trim chapter's figures (analysis.present.trimfigures): each draws its data and labels its axes."""

import math

import numpy as np
import pytest

from analysis.helicopter.trim import climb_descent, level_flight, trim, trim_scipy
from analysis.helicopter.xcell import Helicopter
from analysis.present import display
from analysis.present.trimfigures import plot_climb, plot_convergence, plot_lateral, plot_longitudinal, plot_turns


@pytest.fixture(scope="module")
def heli():
    return Helicopter()


def _labelled(ax):
    return bool(ax.get_xlabel()) and bool(ax.get_ylabel()) and "[" in ax.get_ylabel()


def test_convergence_draws_each_method_and_the_tolerance(heli):
    prob = level_flight(0.0)
    runs = [trim(prob, heli, method=m) for m in ("newton", "chord", "broyden")]
    fig, ax = display.new_figure()
    plot_convergence(ax, *runs, trim_scipy(prob, heli), prob.tol)
    lines = ax.get_lines()
    assert len(lines) == 5 and _labelled(ax)
    assert np.array_equal(lines[0].get_ydata(), runs[0].residual_norms)
    assert lines[-1].get_ydata()[0] == prob.tol                   # the dotted tolerance line
    assert [t.get_text() for t in ax.get_legend().get_texts()][0].startswith("newton (")


def test_climb_draws_angles_in_degrees_and_the_momentum_estimate(heli):
    ref = trim(level_flight(10.0), heli)
    tc = ref.values["theta_c"]
    climbs = [trim(climb_descent(10.0, tc + d), heli, x0=ref) for d in (-0.01, 0.01)]
    tc_arr = np.array([r.value("theta_c") for r in climbs])
    gv = np.array([r.gamma_v for r in climbs])
    dP = np.array([r.outputs["P_req"] for r in climbs]) - ref.outputs["P_req"]
    Vc = np.array([r.climb_rate for r in climbs])
    fig, axs = display.new_figure(1, 2)
    plot_climb(axs, tc_arr, gv, tc, dP, dP, Vc, heli.params.weight)
    assert np.allclose(axs[0].get_lines()[0].get_xdata(), np.degrees(tc_arr))
    assert np.allclose(axs[1].get_lines()[2].get_ydata(), dP / heli.params.weight)
    assert all(_labelled(a) for a in axs)


def test_turns_longitudinal_and_lateral_label_their_axes(heli):
    ref = trim(level_flight(10.0), heli)
    fig, axs = display.new_figure(1, 2)
    plot_turns(axs, np.array([0.0]), [ref], 0.0, np.array([0.0]), np.array([1.0]))
    assert axs[0].get_lines()[0].get_ydata()[0] == ref.values["phi"] * (180 / math.pi) and all(map(_labelled, axs))
    fig, axs = display.new_figure(1, 2)
    plot_longitudinal(axs, np.array([10.0]), np.array([0.1]), np.array([0.0]))
    assert axs[0].get_lines()[0].get_ydata()[0] == pytest.approx(math.degrees(0.1)) and all(map(_labelled, axs))
    fig, axs = display.new_figure(1, 2)
    plot_lateral(axs, np.array([0.0]), [ref])
    assert "sideslip" in axs[1].get_xlabel() and all(map(_labelled, axs))
