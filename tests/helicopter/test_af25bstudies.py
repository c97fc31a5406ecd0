"""Tests of analysis.helicopter.af25bstudies: the AF25B chapter's trim, readings, quoted terms, estimate and sweep."""

import numpy as np
import pytest

from analysis.base import units
from analysis.base.checks import CheckLog
from analysis.helicopter.af25bstudies import (af25b_derivatives, af25b_trim, extraction_readings, fuselage_estimate,
                                              load_af25b, log_gravity_checks, log_kinematic_checks,
                                              log_lateral_velocity_checks, log_velocity_items, mode_layout,
                                              phugoid_sweep, quoted_sanity)
from analysis.io import load_linear_model, load_toml, matrix_field, published_values
from analysis.numerics.modes import modal_analysis

GRAV = [("u", "theta", "gravity_1_4"), ("w", "theta", "gravity_2_4"), ("w", "phi", "gravity_2_8"),
        ("v", "theta", "gravity_5_4"), ("v", "phi", "gravity_5_8")]
KIN = [("theta", "q", "kinematic_4_3"), ("theta", "r", "kinematic_4_7"), ("phi", "q", "kinematic_8_3"),
       ("phi", "r", "kinematic_8_7")]


@pytest.fixture(scope="module")
def data():
    return load_toml("af25b_40kt")


@pytest.fixture(scope="module")
def V(data):
    return published_values(data, data["__file__"])


@pytest.fixture(scope="module")
def A():
    return load_linear_model("af25b_40kt").A


@pytest.fixture(scope="module")
def states(data):
    return data["model"]["states"]


@pytest.fixture(scope="module")
def tr(V):
    return af25b_trim(V, 0.05, 0.005, 0.5e-4)


def test_trim_from_the_text(tr, V):
    assert tr.theta0 == pytest.approx(np.radians(V["theta0"].value)) and tr.V0 == 0.0 and tr.g == V["g_text"].value
    assert tr.d_theta0 == pytest.approx(np.radians(0.05))
    assert units.ft_s_to_knots(tr.airspeed) == pytest.approx(40.0, abs=0.5)
    assert abs(tr.climb_rate) < tr.climb_rate_tolerance            # level flight within the attitudes' rounding
    assert tr.alpha_deg == pytest.approx(np.degrees(tr.theta0), abs=0.1)


def test_implied_gravity_and_closed_forms(tr, A, states):
    g, tol = tr.implied_gravity(A[0, 3])
    assert g == pytest.approx(-A[0, 3] / np.cos(tr.theta0)) and abs(g - tr.g) < tol < 0.01  # the text's g
    derived, numeric = tr.closed_forms({s: k for k, s in enumerate(states)})
    assert derived.shape == numeric.shape and len(derived) > 10
    assert np.abs(derived - numeric).max() < 1e-6
    assert tr.U0 in derived and -tr.U0 in derived                   # the velocity terms +U0 (2,3) and -U0 (5,7)


def test_extraction_readings(data, A):
    E = matrix_field(data["extraction"], data["__file__"], "extraction.", (16, 4))
    col, pair = extraction_readings(E)
    assert np.array_equal(col, A)
    assert pair[0].tolist() == [*E[0], *E[1]] and pair[7].tolist() == [*E[14], *E[15]]


def test_sanity_with_and_without_rounding(tr, A, states):
    with_r = tr.sanity(A, states)
    without = tr.sanity(A, states, rounding=False)
    e, e0 = with_r[("u", "theta")], without[("u", "theta")]
    assert e.expected == pytest.approx(-tr.g * np.cos(tr.theta0))
    assert e.tolerance > e0.tolerance                                # the attitudes' rounding widens it
    std = tr.sanity(A, states, g=units.G0_FT)[("u", "theta")]
    assert std.expected == pytest.approx(-units.G0_FT * np.cos(tr.theta0))


def test_gravity_checks_and_the_quoted_slip(tr, A, states, V):
    sanity = tr.sanity(A, states)
    quoted = quoted_sanity(tr, states, {s: k for k, s in enumerate(states)}, V, GRAV)
    assert quoted[("u", "theta")].actual == V["gravity_1_4"].value
    log = CheckLog("t")
    log_gravity_checks(log, sanity, quoted, V, GRAV, tr, A[0, 3])
    ids = [c.id for c in log.checks]
    assert ids[:5] == ["t.item3_matrix_1_4", "t.item3_matrix_2_4", "t.item3_matrix_2_8", "t.item3_matrix_5_4",
                       "t.item3_matrix_5_8"] and ids[5] == "t.item3_text_1_4" and len(ids) == 10
    by_id = {c.id: c for c in log.checks}
    assert all(by_id[i].verdict == "pass" for i in ids[:5])
    assert by_id["t.item3_text_1_4"].verdict == "erratum" and "slip in the text" in by_id["t.item3_text_1_4"].note


def test_kinematic_and_velocity_items(tr, A, states, V):
    sanity = tr.sanity(A, states)
    log = CheckLog("t")
    log_kinematic_checks(log, sanity, quoted_sanity(tr, states, {s: k for k, s in enumerate(states)}, V, KIN), V, KIN)
    log_velocity_items(log, sanity, ((2, ("u", "q"), "-W0"), (5, ("w", "q"), "U0")))
    ids = [c.id for c in log.checks]
    assert ids[:2] == ["t.item10_matrix_4_3", "t.item10_text_4_3"] and ids[8] == "t.item10_matrix_8_6"
    assert ids[9:] == ["t.item2_uq_dominated", "t.item5_wq_dominated"]
    e = sanity[("w", "q")]
    assert log.checks[-1].computed == e.expected / e.actual and e.expected == tr.U0


def test_fuselage_estimate_by_hand():
    fe = fuselage_estimate(60.0, 67.0, 2.0, 30.0, -0.1577)
    m = units.kg_to_slug(30.0)
    assert fe.Xu == pytest.approx(-units.RHO0_SLUG_FT3 * 60.0 * 2.0 / m)
    assert fe.Xu_airspeed == pytest.approx(fe.Xu * 67.0 / 60.0)
    assert fe.U_needed == pytest.approx(60.0 * -0.1577 / fe.Xu)
    assert fe.m_needed == pytest.approx(30.0 * fe.Xu / -0.1577)


def test_phugoid_sweep(A, states):
    modes = modal_analysis(A, states, flight="forward")
    entry = (states.index("q"), states.index("w"))
    ps = phugoid_sweep(A, states, entry, modes["phugoid"].eigenvalue, factor=2.5, n=11)
    assert ps.grid[0] == 0.0 and ps.grid[ps.k0] == A[entry] and len(ps.grid) in (11, 12)
    assert ps.tracking_ok
    assert ps.track[ps.k0] == pytest.approx(modes["phugoid"].eigenvalue) or \
        ps.track[ps.k0] == pytest.approx(np.conj(modes["phugoid"].eigenvalue))
    assert np.all(np.diff(ps.margin) < 0)                          # the margin shrinks as Mw grows
    assert A[entry] < ps.critical < 2.5 * A[entry]
    assert ps.largest_shift([ps.tracks[ps.k0, 0]]) >= 0.0


def test_load_af25b_model_and_file_agree(data, A, V):
    af = load_af25b()
    assert np.array_equal(af.A, A) and af.A is af.model.A and af.E.shape == (16, 4)
    assert af.states == data["model"]["states"] and af.index["theta"] == 3 and af.index["phi"] == 7
    assert af.values["mass"].value == V["mass"].value


def test_row2_reading_by_hand(tr):
    lit, exp = tr.row2_reading()
    gsin = tr.g * np.cos(tr.phi0) * np.sin(tr.theta0)
    assert exp == pytest.approx(-gsin) and lit == pytest.approx(tr.U0 - gsin) and lit - exp == pytest.approx(tr.U0)


def test_af25b_derivatives_by_position():
    A = np.arange(64.0).reshape(8, 8) - 30.0
    idx = {s: k for k, s in enumerate(["u", "w", "q", "theta", "v", "p", "r", "phi"])}
    d = af25b_derivatives(A, idx)
    assert d.Xu == A[0, 0] and d.Zw == A[1, 1] and d.Mu == A[2, 0] and d.Mw == A[2, 1] and d.Mq == A[2, 2]
    assert d.Lp == A[5, 5] and d.Mp == A[2, 5] and d.Lq == A[5, 2] and d.Lv == A[5, 4] and d.Nv == A[6, 4]
    assert d.lp_over_mq == abs(A[5, 5]) / abs(A[2, 2])


def test_lateral_velocity_checks_in_table_order(tr, A, states):
    sanity = tr.sanity(A, states)
    log = CheckLog("t")
    log_lateral_velocity_checks(log, sanity)
    assert [c.id for c in log.checks] == ["t.velocity_vp_dominated", "t.velocity_vr_dominated"]
    e = sanity[("v", "r")]
    assert log.checks[1].computed == e.expected / e.actual and log.checks[1].quantity.startswith("share of entry (5,7)")
    only = CheckLog("t")
    log_lateral_velocity_checks(only, sanity, (("v", "r"),))
    assert [c.id for c in only.checks] == ["t.velocity_vr_dominated"]


def test_mode_layout_and_lateral_shift(A, states):
    modes = modal_analysis(A, states, flight="forward")
    lay = mode_layout(modes)
    assert lay.fast.name == "roll/pitch oscillation" and len(lay.others) == len(modes) - 1
    assert lay.far == abs(lay.fast.eigenvalue.real) / max(abs(m.eigenvalue.real) for m in lay.others) > 10
    assert lay.closest.name == "phugoid"
    entry = (states.index("q"), states.index("w"))
    ps = phugoid_sweep(A, states, entry, modes["phugoid"].eigenvalue, factor=2.5, n=11)
    dr, sp = modes["Dutch roll"].eigenvalue, modes["spiral"].eigenvalue
    assert ps.lateral_shift(modes) == ps.largest_shift((dr, dr.conjugate(), sp)) < 0.05
