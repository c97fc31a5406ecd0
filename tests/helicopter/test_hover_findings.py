"""Tests of analysis.helicopter.hover_findings: the moment arm, the basin, the printed entries, the claimed ranks."""

from types import SimpleNamespace

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.hover_case import load_hover_case
from analysis.helicopter.hover_entries import log_printed_entries
from analysis.helicopter.hover_findings import (basin_study, claimed_rank, common_factor, entry_findings,
                                                largest_leading)
from analysis.helicopter.hover_studies import hover_linearization, moment_force_ratios, square_equilibrium


@pytest.fixture(scope="module")
def model():
    return load_hover_case()


def test_common_factor_leaves_out_the_constant_terms(model):
    assert common_factor({"a": np.array([2.0, 4.0, 100.0]), "b": np.array([6.0, 8.0, -1.0])}) == 5.0
    r = moment_force_ratios(model)
    assert common_factor(r) == pytest.approx(np.mean([r[k][:2] for k in r]))


def test_largest_leading():
    p = SimpleNamespace(coefficients=(-30.0, 12.0, 500.0))
    assert largest_leading(p) == 30.0 and largest_leading(p, 3) == 500.0 and largest_leading(p, 1) == 30.0


class _Reduced:
    """Counts the draws: each basin takes one (n, 6) array from the generator."""

    def __init__(self):
        self.calls = []

    def basin(self, rng, box, n, known, x_tol):
        self.calls.append((box, n, list(known), x_tol, rng.uniform(size=(n, 6)).sum()))
        return SimpleNamespace(box=box, counts=[n, 0, 0], elsewhere=0)


def test_basin_study_draws_small_then_large_from_one_seed():
    red = _Reduced()
    b = basin_study(red, [0.3, -0.2], 1e-6, seed=5, small=(0.1, 3), large=(0.4, 4))
    assert b.nearest == 0.2 and b.nearest_root == -0.2 and b.known.tolist() == [0.0, 0.3, -0.2]
    assert [c[:2] for c in red.calls] == [(pytest.approx(0.02), 3), (pytest.approx(0.08), 4)]
    rng = np.random.default_rng(5)                                    # the same draws in the same order
    assert red.calls[0][4] == rng.uniform(size=(3, 6)).sum() and red.calls[1][4] == rng.uniform(size=(4, 6)).sum()
    assert b.rng.uniform() == rng.uniform()                          # the generator continues where they stopped
    assert b.summary() == ("box half-width 0.08: 4 starts reach theta_o = 0, 0 reach 0.30000, 0 reach -0.2000, "
                           "0 elsewhere or not converged")


def test_basin_study_on_the_model(model):
    sq = square_equilibrium(model, model.x0, model.u0, np.array([0.01, -0.01, 0.005, 0.002, 0.003, 0.004]))
    roots, _ = sq.problem.collective_axis(np.array([0.01, -0.01, 0.005, 0.002, 0.003, 0.004]))
    b = basin_study(sq.problem, roots, sq.x_tol, small=(0.1, 5), large=(0.4, 5))
    assert b.small.counts[0] == 5 and sum(b.large.counts) + b.large.elsewhere == 5


def test_entry_findings_of_the_worked_case(model):
    lin = hover_linearization(model, model.x0, model.u0, [0.1, 0.2, -0.3, 0.05, 0.04, -0.02, 0.03, 0.07])
    status = log_printed_entries(CheckLog("t"), model, lin.Jx, lin.Ju, "u")
    ef = entry_findings(model, lin.Jx, status)
    assert ef.bad == [("(2,5)", "A_2_5")]
    assert ef.model_25 == pytest.approx(-model.w_c) and ef.print_25 == model.A_printed[1, 4]
    assert ef.ratio_25 == model.A_printed[1, 4] / model.w_c and ef.passes_66
    assert ef.print_66 == model.A_printed[5, 5] and ef.decimals_66 >= 1
    assert abs(ef.model_66 - ef.print_66) <= 0.5 * 10.0 ** -ef.decimals_66


def test_claimed_rank(model):
    assert claimed_rank(model, "controllability") == (6, model.sources["controllability_rank"])
    assert claimed_rank(model, "observability")[0] == 6
