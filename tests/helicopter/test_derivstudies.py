"""Tests of analysis.helicopter.derivstudies: the derivatives chapter's sign checks, build-up and blow-back variant."""

from types import SimpleNamespace

import pytest

from analysis.base.checks import CheckLog
from analysis.helicopter.derivatives import load_claims
from analysis.helicopter.derivatives import model_normalised
from analysis.helicopter.derivstudies import (BlowBackVariant, ComponentBuildup, HoverMw, blow_back_variant,
                                              claim_keys, component_buildup, condition_derivatives, hover_mw,
                                              log_flap_checks, log_lateral_checks, log_rate_checks, log_rotation_checks,
                                              log_sign_checks, normalised_table, published_af25b, published_table)
from analysis.io import load_linear_model
from analysis.helicopter.linmodel import linearize_trim
from analysis.helicopter.trim import level_flight, trim


def test_hover_mw_erratum_only_when_not_near_zero():
    near = HoverMw(total=0.05, rotor=0.01, tail=0.04, mu=1.0, fraction=0.1)
    assert near.near_zero and near.erratum(0.5, 0.8) is None
    far = HoverMw(total=-0.5, rotor=-0.01, tail=-0.4, mu=1.0, fraction=0.1)
    text = far.erratum(0.5, 0.8)
    assert not far.near_zero
    assert "(|Mw|/|Mu| = 0.010)" in text and "(0.500)" in text and "contributes -0.4 N s of the -0.5 N s (80 %)" in text


def test_hover_mw_parts(heli, hover):
    d = linearize_trim(hover, heli).derivatives()
    m = hover_mw(hover, heli, d, 0.1)
    assert m.total == d["Mw"] and m.mu == d["Mu"]
    assert m.tail < 0 and abs(m.rotor) < abs(m.total)     # the tail in the downwash carries most of Mw


def test_buildup_share_by_hand():
    b = ComponentBuildup({}, {"f": {"complete": {"Nv": 4.0}}}, {"f": {"a": {"Nv": 1.0}, "b": {"Nv": 2.0}}}, 0.02, 0.1)
    assert b.share("f", ["a", "b"], "Nv") == 0.75 and b.share("f", ["a"], "Nv") == 0.25


def test_component_buildup_at_hover(heli, hover):
    b = component_buildup({"hover": hover}, heli, ["Mw", "Lv", "Nv"], 0.02, 0.1)
    assert {"complete", "fin below c.g.", "c.g. forward", "c.g. aft"} <= set(b.configs)
    assert b.configs["fin below c.g."] == {"dh_vf": -0.2} and b.configs["c.g. aft"] == {"x_cg": -0.02}
    t, c = b.tables["hover"], b.contrib["hover"]
    assert c["c.g. forward"]["Mw"] == t["c.g. forward"]["Mw"] - t["complete"]["Mw"]
    assert c["fin below c.g."]["Lv"] == t["fin below c.g."]["Lv"] - t["without vertical fin"]["Lv"]
    assert c["vertical fin"]["Lv"] < 0 < c["fin below c.g."]["Lv"]          # the fin's dihedral flips below the c.g.


def test_log_lateral_checks_order_and_verdicts():
    parts = {"main rotor": {"Lv": -1.0}, "vertical fin": {"Lv": -0.2, "Nv": 3.0}, "fin below c.g.": {"Lv": 0.2},
             "tail rotor": {"Lv": -0.1, "Nv": 6.0}}
    b = ComponentBuildup({}, {"hover": {"complete": {"Nv": 10.0}}}, {"hover": parts}, 0.02, 0.1)
    log = CheckLog("t")
    log_lateral_checks(log, b, 0.2, 20.0)
    assert [c.id for c in log.checks] == ["t.lv_rotor_hover", "t.lv_fin_above_hover", "t.lv_fin_below_hover",
                                          "t.lv_tail_rotor_hover", "t.nv_tail_rotor_hover", "t.nv_fin_hover",
                                          "t.nv_sources_hover"]
    assert [c.holds for c in log.checks] == [True] * 6 + [False]          # 0.9 of Nv is not reached
    assert log.checks[-1].computed == pytest.approx(0.9)


def test_blow_back_variant(heli):
    bb = blow_back_variant(trim(level_flight(20.0), heli), heli, 20.0)
    assert bb.gain_published < 0 < bb.gain_total               # the variant flaps back with w
    assert bb.flap_part == bb.k_tilt * bb.gain_total > 0
    assert BlowBackVariant(1.0, 2.0, 3.0, 0.0).flap_part == 6.0


def test_flap_rate_and_rotation_checks_by_hand():
    claims = {c.key: c for c in load_claims()}
    fs = SimpleNamespace(gains={("a1", "q"): -0.1}, formula={("a1", "q"): -0.1005},
                         pred={"Mq": -2.0}, rb={"main rotor alone": {"Mq": -2.02}})
    log = CheckLog("t")
    log_flap_checks(log, {1.0: fs, -1.0: fs}, {("a1", "q"): "(3.21)"}, {1.0: "ccw", -1.0: "cw"})
    log_rate_checks(log, {1.0: fs}, ["Mq"], claims, {1.0: "ccw"})
    assert [c.id for c in log.checks] == ["t.flap_a1_q_ccw", "t.flap_a1_q_cw", "t.flap_Mq_ccw", "t.flap_sign_Mq_ccw"]
    assert all(c.holds for c in log.checks)
    units = SimpleNamespace(unit=lambda k: "SI")
    ccw = {"Mp": 1.0, "Lq": -1.0, "N_theta_cr": 2.0, "Mq": -3.0, "Lp": -4.0, "Mu": 0.5, "Zw": -1.0}
    cw = {k: (-v if k in ("Mp", "Lq", "N_theta_cr") else v) for k, v in ccw.items()}
    log = CheckLog("t")
    log_rotation_checks(log, ccw, cw, units, claims)
    assert [c.id for c in log.checks] == ["t.mirror_Mp", "t.mirror_Lq", "t.mirror_N_theta_cr", "t.same_Mq",
                                          "t.same_Lp", "t.same_Mu", "t.same_Zw", "t.text_sign_Mp_ccw",
                                          "t.text_sign_Lq_ccw"]
    assert all(c.holds for c in log.checks[:7])


def test_log_sign_checks_ids_and_the_build_up_verdict():
    claims = load_claims()
    keys = [c.key for c in claims]
    xcell = {"hover": {k: -1.0 for k in keys}, "forward": {k: -1.0 for k in keys}}
    log = CheckLog("t")
    v = log_sign_checks(log, claims, xcell, {"Xu": -0.1}, {}, convention={k: "<0" for k in keys},
                        convention_source="conv", rotation=-1.0, V_F=20.0, fraction=0.1, mw_hover_erratum="E",
                        source_r50="eq. (3.25)", source_af="eq. (3.28)")
    assert v[("Mw", "forward")] == "build-up" and "t.sign_Mw_xcell_forward" not in {c.id for c in log.checks}
    assert ("Xu", "r50") in v and ("Zw", "r50") not in v
    ids = [c.id for c in log.checks]
    assert ids[:2] == [f"t.sign_{keys[0]}_xcell_hover", f"t.sign_{keys[0]}_xcell_forward"]
    assert ids.index("t.sign_Xu_r50") == ids.index("t.sign_Xu_xcell_forward") + 1
    assert len(ids) == 2 * len(keys) - 1 + 1


def test_normalised_and_published_tables(heli, hover):
    d = {"hover": linearize_trim(hover, heli).derivatives()}
    si, ft = normalised_table(d, ["Xu", "Mu"]), normalised_table(d, ["Xu", "Mu"], to_ft=True)
    assert si["hover"]["Mu"] == model_normalised(d["hover"], "Mu")
    assert ft["hover"]["Xu"] == pytest.approx(si["hover"]["Xu"])              # 1/s in either unit system
    assert ft["hover"]["Mu"] != pytest.approx(si["hover"]["Mu"])              # rad/(m s) against rad/(ft s)
    r50 = load_linear_model("r50_hover")
    pub = published_table(r50, ["Xu", "Lv", "Mu", "M_theta_1s"], ["Xu", "Lv", "Mu"])
    assert list(pub) == ["Xu", "Mu"]                    # no lateral states, no such control: left out
    assert pub["Xu"] == r50.A[r50.index("u"), r50.index("u")]


def test_claim_keys_split_the_control_powers():
    claims = [SimpleNamespace(key="Xu", is_control=False), SimpleNamespace(key="Z_theta_c", is_control=True),
              SimpleNamespace(key="Mq", is_control=False)]
    keys, stab, controls, by_key = claim_keys(claims)
    assert keys == ["Xu", "Z_theta_c", "Mq"] and stab == ["Xu", "Mq"] and controls == ["Z_theta_c"]
    assert by_key["Z_theta_c"] is claims[1]


def test_published_af25b_reads_the_A_entries():
    from analysis.io import load_toml, matrix_field
    af = load_toml("af25b_40kt")
    A = matrix_field(af["model"]["A"], af["__file__"], "model.A.", (8, 8))
    st = list(af["model"]["states"])
    vals = published_af25b(af, ["Xu", "Mq", "Lp"])
    assert list(vals) == ["Xu", "Mq", "Lp"]
    assert vals["Xu"] == A[st.index("u"), st.index("u")] and vals["Mq"] == A[st.index("q"), st.index("q")]


def test_condition_derivatives_per_trim(heli, hover):
    d = condition_derivatives({"hover": hover}, heli)
    assert list(d) == ["hover"] and d["hover"]["Mq"] == linearize_trim(hover, heli).derivatives()["Mq"]
