"""Tests of analysis.helicopter.derivatives (Sect. 3.4): estimates, claims data, sign verdicts, build-up, flapping formulas,
and the configuration parameters the build-up adds to the X-Cell model."""

import math

import numpy as np
import pytest

from analysis.io import DataError
from analysis.helicopter.derivatives import (BUILDUP, COMPONENT_OFF, buildup, contributions, drag_damping_estimate,
                                             expected_sign, flapping_gains, fuselage_drag, hub_moment_per_tilt,
                                             lag_time, load_claims, mass_for_drag_damping, model_normalised,
                                             near_zero_fraction, normalised_unit, published_derivative,
                                             rate_derivatives_from_flapping, rate_flapping_formulas, share, sign_holds,
                                             sign_word)
from analysis.helicopter.linmodel import linearize_full, linearize_trim
from analysis.helicopter.trim import level_flight, trim
from analysis.base.units import FT


@pytest.fixture(scope="module")
def forward(heli):
    return trim(level_flight(15.0), heli)


# ---------------------------------------------------------------- eq. (3.20) helpers
def test_drag_damping_is_derivative_of_fuselage_drag():
    rho, U0, S, m = 0.0023769, 66.0, 2.0, 2.0
    h = 1e-4
    dX = (fuselage_drag(rho, U0 + h, S) - fuselage_drag(rho, U0 - h, S)) / (2 * h)
    assert drag_damping_estimate(rho, U0, S, m) == pytest.approx(dX / m, rel=1e-8)
    assert mass_for_drag_damping(drag_damping_estimate(rho, U0, S, m), rho, U0, S) == pytest.approx(m)
    assert share(1.0, 4.0) == 0.25
    with pytest.raises(ValueError):
        drag_damping_estimate(rho, U0, S, 0.0)


# ---------------------------------------------------------------- claims data and sign verdicts
def test_claims_cover_the_section():
    keys = [c.key for c in load_claims()]
    assert keys == ["Xu", "Zw", "Mu", "Mw", "Mq", "Lv", "Lp", "Nv", "Mp", "Lq", "Z_theta_c", "M_theta_1s",
                    "L_theta_1c", "N_theta_cr"]
    by = {c.key: c for c in load_claims()}
    assert by["Mw"].hover == "~0" and by["Mw"].near_zero_reference == "Mu"
    assert by["Mp"].rotation_dependent and not by["Mq"].rotation_dependent
    assert by["Z_theta_c"].is_control and by["Z_theta_c"].hover == ""
    frac, reason = near_zero_fraction()
    assert 0 < frac < 1 and reason


def test_claims_file_is_validated(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[derivative.Xu]\nname = "x"\nrow = "X"\ncolumn = "u"\nhover = "negative"\nforward = ""\n'
                   'argument = "a"\nsource = "s"\n')
    with pytest.raises(DataError, match="hover"):
        load_claims(bad)


def test_expected_sign_reverses_with_rotation():
    by = {c.key: c for c in load_claims()}
    assert expected_sign(by["Mp"], "hover", +1.0) == ">0"
    assert expected_sign(by["Mp"], "hover", -1.0) == "<0"
    assert expected_sign(by["Lq"], "forward", -1.0) == ">0"
    assert expected_sign(by["Mq"], "hover", -1.0) == "<0"
    assert expected_sign(by["Mw"], "hover", -1.0) == "~0"


def test_sign_holds():
    assert sign_holds(-1.0, "<0") and not sign_holds(1.0, "<0") and sign_holds(2.0, ">0")
    assert sign_holds(0.01, "~0", reference=1.0, fraction=0.1)
    assert not sign_holds(0.2, "~0", reference=-1.0, fraction=0.1)
    with pytest.raises(ValueError):
        sign_holds(0.0, "~0")
    with pytest.raises(ValueError):
        sign_holds(0.0, "")
    assert (sign_word(-2.0), sign_word(3.0), sign_word(0.0)) == ("−", "+", "0")


def test_normalised_units():
    assert normalised_unit("Xu") == "1/s"
    assert normalised_unit("Mu", "ft") == "rad/(ft s)"
    assert normalised_unit("Mq") == "1/s"
    assert normalised_unit("Z_theta_c", "ft") == "ft/s^2/rad"
    assert normalised_unit("M_theta_1s") == "1/s^2"


def test_published_derivative_r50(r50_eq3_25):
    assert published_derivative(r50_eq3_25, "Mu") == pytest.approx(0.2373)
    assert published_derivative(r50_eq3_25, "Mq") == pytest.approx(-6.9424)
    assert published_derivative(r50_eq3_25, "Lv") is None          # no lateral states
    assert published_derivative(r50_eq3_25, "Z_theta_c") is None   # inputs are delta, delta_Omega


# ---------------------------------------------------------------- normalisation and build-up on the model
def test_model_normalised_matches_A_and_converts_to_feet(heli, hover):
    lm = linearize_trim(hover, heli)
    d = lm.derivatives()
    assert model_normalised(d, "Mq") == pytest.approx(lm.entry("q", "q"), rel=1e-9)
    assert model_normalised(d, "Mu") == pytest.approx(lm.entry("q", "u"), rel=1e-9)
    assert model_normalised(d, "Mu", to_ft=True) == pytest.approx(lm.entry("q", "u") * FT, rel=1e-9)
    assert model_normalised(d, "Xu", to_ft=True) == pytest.approx(lm.entry("u", "u"), rel=1e-9)
    assert model_normalised(d, "Z_theta_c", to_ft=True) == pytest.approx(lm.B[1, 0] / FT, rel=1e-9)


def test_buildup_contributions_add_up(heli, forward):
    keys = ["Xu", "Mw", "Lv", "Nv"]
    bu = buildup(forward, heli, BUILDUP, keys)
    c = contributions(bu, keys)
    for k in keys:   # the components are additive at a fixed operating point (the fin/tail-rotor wake aside)
        total = sum(c[n][k] for n in ("main rotor", "fuselage", "horizontal tail", "vertical fin", "tail rotor"))
        assert total == pytest.approx(bu["complete"][k], rel=0.02, abs=1e-6)
    assert c["horizontal tail"]["Mw"] < 0 and c["tail rotor"]["Nv"] > 0 and c["fuselage"]["Xu"] < 0


def test_fin_below_cg_reverses_its_dihedral_contribution(heli, forward):
    configs = {"no fin": COMPONENT_OFF["vertical fin"], "above": {}, "below": {"dh_vf": -2 * heli.params.h_tr}}
    bu = buildup(forward, heli, configs, ["Lv"])
    above = bu["above"]["Lv"] - bu["no fin"]["Lv"]
    below = bu["below"]["Lv"] - bu["no fin"]["Lv"]
    assert above < 0 < below
    assert below == pytest.approx(-above, rel=1e-3)


def test_cg_offset_moment_is_offset_times_heave_force(heli, forward):
    dx = 0.02
    bu = buildup(forward, heli, {"rotor": BUILDUP["main rotor alone"],
                                 "rotor fwd": {**BUILDUP["main rotor alone"], "x_cg": dx}}, ["Mw", "Zw"])
    assert (bu["rotor fwd"]["Mw"] - bu["rotor"]["Mw"]) / dx == pytest.approx(bu["rotor"]["Zw"], rel=0.02)


def test_configuration_defaults_leave_model_unchanged(heli):
    rng = np.random.default_rng(3)
    same = heli.with_params(x_cg=0.0, dh_vf=0.0, k_fus=1.0, k_ht=1.0, k_vf=1.0, k_tr=1.0, k_blow_total=0.0)
    for _ in range(5):
        X = heli.default_state() + rng.normal(size=13) * 0.1
        U = rng.normal(size=4) * 0.05
        assert np.array_equal(heli.f(X, U), same.f(X, U))
    P = heli.params
    assert (P.x_cg, P.dh_vf, P.k_fus, P.k_ht, P.k_vf, P.k_tr, P.k_blow_total) == (0, 0, 1, 1, 1, 1, 0)
    assert all(P.meta[k]["assumed"] for k in ("x_cg", "dh_vf", "k_fus", "k_ht", "k_vf", "k_tr", "k_blow_total"))


def test_components_switch_off(heli, forward):
    X, U = forward.X, forward.U
    out = heli.with_params(k_fus=0.0, k_ht=0.0, k_vf=0.0, k_tr=0.0).outputs(X, U)
    assert out["X_fus"] == 0.0 and out["Z_ht"] == 0.0 and out["Y_vf"] == 0.0 and out["T_tr"] == 0.0


# ---------------------------------------------------------------- eqs. (3.21)-(3.24)
def test_rate_flapping_formulas_and_lag():
    f = rate_flapping_formulas(0.8, 167.0, +1.0)
    assert f[("a1", "q")] == f[("b1", "p")] == pytest.approx(-lag_time(0.8, 167.0))
    assert lag_time(0.8, 167.0) == pytest.approx(16 / (0.8 * 167))
    assert f[("a1", "p")] == pytest.approx(1 / 167.0) and f[("b1", "q")] == pytest.approx(-1 / 167.0)
    g = rate_flapping_formulas(0.8, 167.0, -1.0)
    assert g[("a1", "p")] == -f[("a1", "p")] and g[("a1", "q")] == f[("a1", "q")]
    assert hub_moment_per_tilt(54.0, 80.0, 0.25) == pytest.approx(74.0)
    r = rate_derivatives_from_flapping(f, 10.0)
    assert r["Mq"] == pytest.approx(10.0 * f[("a1", "q")]) and r["Lq"] == pytest.approx(10.0 * f[("b1", "q")])


@pytest.mark.parametrize("rotation", [-1.0, 1.0])
def test_model_flapping_follows_eqs_3_21_to_3_24(heli, rotation):
    h = heli.with_params(rotation=rotation)
    t = trim(level_flight(0.0), h)
    g = flapping_gains(linearize_full(t, h), ("q", "p"))
    f = rate_flapping_formulas(h.params.gamma_fb, h.params.Omega_nom, rotation)
    for key in f:
        assert g[key] == pytest.approx(f[key], rel=0.01), key
    assert math.copysign(1.0, g[("a1", "p")]) == rotation
