"""The hover case study's tables and figures (analysis.present.hovertables, hoverfigures)."""

import numpy as np
import pytest

from analysis.helicopter.hover_case import load_hover_case
from analysis.numerics.controllability import PBHResult, numerical_rank
from analysis.numerics.newton import solve
from analysis.present import display
from analysis.present.hoverfigures import plot_collective_axis, plot_singular_values, plot_taylor_remainder
from analysis.present.hovertables import (EIGENVALUE_COLUMNS, ITERATION_COLUMNS, PARAMETER_COLUMNS, RATIO_COLUMNS,
                                          SINGULAR_VALUE_COLUMNS, SINGULAR_VALUE_SPEC, diagonal_text, eigenvalue_rows,
                                          iteration_rows, parameter_rows, pbh_columns, rate_labels, ratio_rows,
                                          side_by_side_labels, singular_value_rows)


@pytest.fixture(scope="module")
def model():
    return load_hover_case()


def test_parameter_rows_give_the_polynomials_their_value_and_w_c(model):
    rows = parameter_rows(model, model.x0, model.u0)
    assert all(len(r) == len(PARAMETER_COLUMNS) for r in rows)
    assert [r[0] for r in rows] == [*model.parameters, "w_c"] and rows[-1][4] == rows[-1][5] == model.w_c
    by_name = {r[0]: r for r in rows}
    p = model.parameters["z_w"]
    assert by_name["z_w"][2:5] == list(p.coefficients)
    assert by_name["z_w"][5] == model.parameter_values(model.x0, model.u0)["z_w"]
    assert by_name["m_u"][6] == "yes"                                  # the garbled coefficient, interpreted


def test_iteration_rows_follow_the_history():
    sol = solve(lambda x: np.array([x[0] ** 2 - 2.0]), np.array([1.0]))
    rows = iteration_rows(sol)
    assert len(rows) == len(sol.history) and all(len(r) == len(ITERATION_COLUMNS) for r in rows)
    assert [r[0] for r in rows] == list(range(len(rows))) and rows[-1][1] < 1e-10


def test_singular_value_rows_count_what_the_rank_counts():
    r = numerical_rank(np.diag([1.0, 1e-3, 0.0]))
    rows = singular_value_rows({"M": {"raw": r}})
    assert all(len(x) == len(SINGULAR_VALUE_COLUMNS) for x in rows)
    assert [x[6] for x in rows] == [True, True, False] and [x[2] for x in rows] == [1, 2, 3]
    assert rows[1][5] == r.margins[1] and rows[0][4] == r.tol
    assert [x[3:6] + [x[6]] for x in rows] == [[s, r.tol, m, c] for _, s, m, _, c in r.rows()]


def test_pbh_columns_carry_units():
    cols = pbh_columns("unstated")
    assert cols[0] == "λ [unstated]" and len(cols) == len(PBHResult.COLUMNS)
    assert "multiplicity [-]" in cols and "observable" in cols


def test_figures_draw_and_label(model):
    fig, ax = display.new_figure()
    roots = np.sort(np.roots(model.parameters["z_theta_o"].coefficients).real)
    plot_collective_axis(ax, model, roots)
    assert len(ax.get_lines()[0].get_xdata()) == 801 and "[unstated]" in ax.get_ylabel()
    assert np.allclose(ax.get_lines()[-1].get_xdata(), [0.0, *roots])
    fig, ax = display.new_figure()
    eps = np.logspace(-4, -1, 4)
    plot_taylor_remainder(ax, eps, np.array([eps ** 2]), [2.0], np.array([1.0]))
    assert ax.get_legend().get_texts()[0].get_text() == "d1: slope 2.000"
    fig, ax = display.new_figure()
    r = {"raw": numerical_rank(np.eye(6))}
    plot_singular_values(ax, r, {"raw": numerical_rank(np.diag([1.0, 1, 1, 1, 0, 0]))})
    assert min(ax.get_lines()[1].get_ydata()) == 1e-20                 # an exact zero drawn at 1e-20


def test_ratio_rows():
    rows = ratio_rows({"a / b": np.array([2.0, 3.0, 4.0])})
    assert rows == [["a / b", 2.0, 3.0, 4.0]] and len(rows[0]) == len(RATIO_COLUMNS)


def test_eigenvalue_rows_sorted_side_by_side():
    rows = eigenvalue_rows(np.diag([-1.0, -3.0]), np.diag([2.0, -5.0]))
    assert len(rows[0]) == len(EIGENVALUE_COLUMNS)
    assert [[complex(a).real, complex(b).real] for a, b in rows] == [[-3.0, -5.0], [-1.0, 2.0]]


def test_side_by_side_labels():
    assert side_by_side_labels(["x", "y"], "u") == ["x (computed) [u]", "y (computed) [u]", "x (printed) [u]",
                                                    "y (printed) [u]"]


def test_rate_labels_and_diagonal_text():
    assert rate_labels(["x1", "q"], "unstated") == ["x1' [unstated]", "q' [unstated]"]
    assert diagonal_text(np.diag([1.0, 0.5, 2.0])) == "1, 0.5, 2"
    assert len(SINGULAR_VALUE_SPEC) == len(SINGULAR_VALUE_COLUMNS)
