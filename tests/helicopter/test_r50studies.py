"""Tests of analysis.helicopter.r50studies: the R50 hover chapter's attitude, heave decoupling and Mu locus."""

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.r50studies import (heave_decoupling, implied_attitude, log_weak_checks, mu_locus,
                                            phase_falls, pitch_damping_cases)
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
