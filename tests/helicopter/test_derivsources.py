"""Tests of analysis.helicopter.derivsources: the derivatives chapter's cyclic tilt, tail load, shares and lag."""

from types import SimpleNamespace

import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.derivatives import lag_time, model_normalised
from analysis.helicopter.derivsources import (FlybarLag, TailLoad, cyclic_tilt, flybar_lag, lateral_shares,
                                              log_mu_rotor_checks, sign_summary, tail_load)
from analysis.helicopter.derivstudies import ComponentBuildup
from analysis.helicopter.linmodel import linearize_trim
from analysis.helicopter.trim import level_flight, trim
from analysis.helicopter.xcell import Helicopter, load_params
from analysis.io import load_linear_model


def test_cyclic_tilt_of_the_published_r50_and_the_xcell():
    r50 = load_linear_model("r50_hover")
    heli = Helicopter(load_params("xcell60"))
    d = linearize_trim(trim(level_flight(0.0), heli), heli).derivatives()
    t = cyclic_tilt(r50, d)
    assert t.X_d == r50.B[r50.index("u"), 0] and t.M_d == r50.B[r50.index("q"), 0]
    assert t.X_d * t.M_d < 0 and t.xcell < 0                           # both a disc tilt
    assert t.xcell == model_normalised(d, "X_theta_1s") / model_normalised(d, "M_theta_1s")


def test_log_mu_rotor_checks_in_the_given_order():
    log = CheckLog("t")
    contrib = {"hover": {"main rotor": {"Mu": 0.2}}, "forward": {"main rotor": {"Mu": -0.1}}}
    log_mu_rotor_checks(log, contrib, ["forward", "hover"])
    assert [c.id for c in log.checks] == ["t.mu_rotor_forward", "t.mu_rotor_hover"]
    assert [c.holds for c in log.checks] == [False, True] and log.checks[1].unit == "N s"


def test_tail_load_download_and_upload():
    down = tail_load(SimpleNamespace(outputs={"Z_ht": 3.0}), {"horizontal tail": {"Mu": 0.1}})
    assert down == TailLoad(3.0, 0.1) and down.load == "download" and down.holds
    up = TailLoad(-3.0, 0.1)
    assert up.load == "upload" and not up.holds and TailLoad(-3.0, -0.1).holds


def test_lateral_shares_by_hand():
    b = ComponentBuildup({}, {"hover": {"complete": {"Nv": 2.0}}, "forward": {"complete": {"Nv": 4.0}}},
                         {"hover": {"vertical fin": {"Nv": 0.5}, "tail rotor": {"Nv": 1.0}},
                          "forward": {"vertical fin": {"Nv": 1.0}, "tail rotor": {"Nv": 2.0}}}, 0.02, 0.1)
    s = lateral_shares(b)
    assert (s.tail_and_fin, s.fin_hover, s.fin_forward, s.nv_forward) == (0.75, 0.25, 0.25, 4.0)


def test_flybar_lag_by_hand():
    study = SimpleNamespace(gains={("a1", "q"): -0.2, ("a1", "p"): -0.05})
    P = SimpleNamespace(gamma_fb=0.8, lock_number_mr=4.0, Omega_nom=100.0)
    lag = flybar_lag(study, P)
    assert lag == FlybarLag(0.2, lag_time(0.8, 100.0), lag_time(4.0, 100.0), 0.25)
    assert lag.flybar == pytest.approx(0.2) and lag.slowdown == pytest.approx(5.0)


def test_sign_summary_counts_the_published_models_only():
    log = CheckLog("d")
    for cid, ok in [("sign_Xu_r50", True), ("sign_Mu_af25b", False), ("sign_Xu_xcell_hover", False),
                    ("other_r50", True)]:
        log.property(cid, "q", 1.0, ok, "x", source="s", unit="-")
    log.property("sign_Mw_xcell_hover", "q", 1.0, False, "x", source="s", unit="-", erratum="because")
    s = sign_summary(log)
    assert (s.published, s.passed) == (2, 1) and s.errata == ["d.sign_Mw_xcell_hover"]
