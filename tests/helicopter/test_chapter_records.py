"""Records and checks the chapters call: trim tables, term masks, kinematics, printed entries, signs, review rows."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.io import load_linear_model
from analysis.helicopter.derivatives import load_claims
from analysis.helicopter.flapstudy import flap_study
from analysis.helicopter.hover_case import A_LAYOUT, KINEMATIC, load_hover_case
from analysis.helicopter.hover_entries import EXACT_ZERO_TOL, entry_symbol, judge_entry, printed_decimals
from analysis.helicopter.hover_equilibrium import FixedInput, ReducedEquilibrium
from analysis.helicopter.kinematics import climb_rate, climb_rate_tolerance
from analysis.helicopter.dimensional import STATES8
from analysis.helicopter.linmodel import linearize_full, linearize_trim, signatures
from analysis.helicopter.modepairs import PAIR_COLUMNS, pair_modes
from analysis.numerics.modes import modal_analysis
from analysis.helicopter.matrixterms import (PRINTED_FORMS, kinematic_structure, printed_forms_deviation,
                                             rigid_body_jacobian, term_mask)
from analysis.review import ReviewRun, run_checks
from analysis.present.reviewtables import FIT_COLUMNS, fit_rows, observation_status, top_detectors
from analysis.helicopter.sanity import expected_terms, sanity_check
from analysis.helicopter.signchecks import log_sign, near_zero_reference, sign_expectation
from analysis.helicopter.trim import VARIANTS, coordinated_turn, level_flight, table_3_1_published, trim
from analysis.present.trimtables import (CONVERGENCE_COLUMNS, EDGE_COLUMNS, convergence, edge_record,
                                         largest_components, symbols, target_symbols, trim_caption,
                                         variant_rows)
from analysis.helicopter.turnterms import MISSED_COLUMNS, largest_share, missed_terms


def test_trim_symbols_and_convergence(hover):
    assert symbols(["theta_c", "phi", "turn_rate", "other"]) == "θc, φ, ψ', other"
    assert target_symbols(["u_dot", "Omega"]) == "u', Omega"
    assert convergence(hover) == [hover.iterations, hover.residual_norm] and len(CONVERGENCE_COLUMNS) == 2
    q = hover.measured_order
    assert len(q) >= 1 and q[-1] > 1.5                       # Newton: about quadratic


def test_edge_record_and_variants(heli, hover):
    rec = edge_record(hover, heli, heli.params)
    assert list(rec) == EDGE_COLUMNS
    assert rec["V [kt]"] == 0.0 and rec["cond(J) [-]"] >= 1.0
    assert rec["θ [deg]"] == pytest.approx(math.degrees(hover.values["theta"]))
    pub = table_3_1_published()
    for key in VARIANTS:
        rows = variant_rows(key, heli, pub)
        assert len(rows) == 2 and rows[0][0].endswith("(Table 3.1)") and rows[1][0].endswith("(variant)")


def test_term_mask_straight_and_turn(heli, hover):
    lm = linearize_trim(hover, heli)
    ix = {s: k for k, s in enumerate(STATES8)}
    M = term_mask(lm, ix)
    assert M[ix["u"], ix["theta"]] and M[ix["phi"], ix["p"]]
    assert not M[ix["q"], ix["q"]]                           # an aerodynamic derivative: no term
    assert M.sum() == len(expected_terms(lm.theta0, lm.phi0, lm.U0, lm.V0, lm.W0, lm.g, include_zeros=False))
    assert "θ0 =" in trim_caption(lm) and trim_caption(lm).startswith("V = 0 m/s (0.0 kt)")


def test_kinematic_structure_and_printed_forms():
    af = load_linear_model("af25b_40kt")
    ix = {s: k for k, s in enumerate(af.states)}
    assert kinematic_structure(af.A, ix, 0.5e-4)
    bad = af.A.copy()
    bad[ix["phi"], ix["p"]] = 0.9
    assert not kinematic_structure(bad, ix, 0.5e-4)
    assert len(PRINTED_FORMS) == 14
    assert printed_forms_deviation(np.random.default_rng(0), 5) < 1e-12


def test_rigid_body_jacobian_holds_the_terms():
    x = np.array([60.0, -10.0, 0.0, -0.17, 0.0, 0.0, 0.0, 0.025])
    J = rigid_body_jacobian(x, 32.2)
    t = expected_terms(x[3], x[7], x[0], x[4], x[1], 32.2)
    for (r, c), term in t.items():
        assert J[STATES8.index(r), STATES8.index(c)] == pytest.approx(term.value, abs=1e-6)


def test_climb_rate():
    assert climb_rate(100.0, 0.0, 0.0, 0.0, 0.0) == 0.0
    assert climb_rate(100.0, 0.0, 0.0, 0.1, 0.0) == pytest.approx(100 * math.sin(0.1))
    U, W = 66.49, -11.96
    th = math.atan2(W, U)                                    # velocity along the horizon
    assert climb_rate(U, 0.0, W, th, 0.0) == pytest.approx(0.0, abs=1e-12)
    t1 = climb_rate_tolerance(U, 0.0, W, th, 0.0, 1e-3, 0.0)
    assert t1 == pytest.approx(math.hypot(U, W) * 1e-3, rel=1e-6)
    assert climb_rate_tolerance(U, 0.0, W, th, 0.0, 2e-3, 0.0) == pytest.approx(2 * t1)


def test_judge_entry():
    v = judge_entry(-0.06321, -0.0632, "m_q", 1.0)
    assert v.holds and v.tolerance == 0.5e-4 and v.erratum is None
    v = judge_entry(0.0, 0.0, "0 (structural)", 1.0)
    assert v.holds and v.tolerance == EXACT_ZERO_TOL
    v = judge_entry(-0.5, 5.0, "-w_c", 0.5)
    assert not v.holds and "a factor of 10" in v.erratum and "sign is opposite" in v.erratum
    assert "10 w_c = 5" in v.erratum and v.erratum.endswith("Not tuned: the polynomial value is kept.")
    assert "exact zero" in judge_entry(0.0, 0.3, "0 (structural)", 1.0).erratum
    assert printed_decimals(-0.0632) == 4 and printed_decimals(1.5) == 1
    assert entry_symbol(A_LAYOUT, next(iter(KINEMATIC)), KINEMATIC) == "1 (kinematic)"
    assert entry_symbol({}, (0, 0)) == "0 (structural)"


def test_hover_equilibrium():
    model = load_hover_case()
    f = FixedInput(model, model.u0)
    assert np.array_equal(f(model.x0), model.f(model.x0, model.u0))
    g = ReducedEquilibrium(model)
    w0 = np.concatenate([model.x0[g.free], model.u0])
    assert np.linalg.norm(g(w0)) < 1e-12
    assert g.reached(w0 + 1e-4, [0.0], 1e-6) == 0
    assert g.reached(w0 + 1e-4, [1.0], 1e-6) == -1           # converges, but to no listed equilibrium


def test_sign_check_logs_a_property():
    claims = {c.key: c for c in load_claims()}
    mw = claims["Mw"]
    log = CheckLog("t")
    ref = near_zero_reference({"Mu": 2.0, "Mw": 0.1}, mw)
    assert ref == (2.0 if mw.near_zero_reference == "Mu" else None)
    c = log_sign(log, "s1", claims["Mq"], -1.0, "<0", "test", "1/s", "src")
    assert c.verdict == "pass" and c.id.endswith("s1")
    c = log_sign(log, "s2", claims["Mq"], 1.0, "<0", "test", "1/s", "src", erratum="known")
    assert c.verdict == "erratum"
    assert sign_expectation(mw, "~0", 2.0, 0.1) == f"|value| < 0.1 |{mw.near_zero_reference}| = 0.2"


def test_review_rows(r50_eq3_25):
    rv, log = run_checks(r50_eq3_25)
    rows = fit_rows(rv.estimate, rv.declared)
    assert rows and all(len(r) == len(FIT_COLUMNS) for r in rows)
    assert {r[7] for r in rows} <= {"at fault", "ambiguous", "consistent", "inconsistent"}
    assert observation_status(rv.estimate, ("u", "theta")) == "consistent"       # the published file is clean
    assert top_detectors({"a": {"x": 1, "y": 3, "z": 3}}, 2) == {"a": [("y", 3), ("z", 3)]}


def test_sanity_records_by_name():
    af = load_linear_model("af25b_40kt")
    t = sanity_check(af.A, af.states, -0.178, 0.025, 66.49, 0.0, -11.96, 32.2, atol=0.5e-4, include_zeros=True)
    recs = t.records(["entry", "unit"])
    assert len(recs) == len(t) and list(recs[0]) == ["entry", "unit"]
    assert [list(r.values()) for r in t.records()] == t.rows()
    assert t.named_rows(["unit", "entry"]) == [[r["unit"], r["entry"]] for r in t.records()]


def test_flap_study_both_rotations(heli, hover):
    P = heli.params
    same = flap_study(heli, P.rotation, hover_trim=hover)
    assert same.trim is hover
    for key, formula in same.formula.items():
        assert same.gains[key] == pytest.approx(formula, rel=0.01)
    other = flap_study(heli, -P.rotation)
    assert other.trim is not hover
    assert np.sign(other.gains[("b1", "q")]) == -np.sign(same.gains[("b1", "q")])   # cross terms reverse
    assert {"main rotor alone", "complete"} <= set(same.rb) and "Mq" in same.pred


def test_flap_studies_own_rotation_first_with_the_trim(monkeypatch):
    from analysis.helicopter import flapstudy
    calls = []
    monkeypatch.setattr(flapstudy, "flap_study", lambda h, r, keys, hover_trim=None: calls.append((r, hover_trim)) or r)
    h = SimpleNamespace(params=SimpleNamespace(rotation=-1.0))
    out = flapstudy.flap_studies(h, ["M_theta_1s"], hover_trim="trim")
    assert list(out) == [-1.0, 1.0] and calls == [(-1.0, "trim"), (1.0, None)]
    assert list(flapstudy.FLAP_EQUATIONS.values()) == ["(3.21)", "(3.22)", "(3.23)", "(3.24)"]
    assert set(flapstudy.ROTATION_NAMES) == {1.0, -1.0}


def test_missed_turn_terms_and_mode_pairs(heli):
    turn = trim(coordinated_turn(10.0, 0.3), heli)
    lt = linearize_trim(turn, heli, allow_rates=True)
    missed = missed_terms(lt, lt.derivatives())
    assert missed and all(len(m.row()) == len(MISSED_COLUMNS) for m in missed)
    kinds = {m.kind for m in missed}
    assert "kinematic" in kinds and "zero" not in kinds
    kin = [m for m in missed if m.kind == "kinematic"]
    assert all(m.absorbed.startswith("none") and math.isnan(m.share) for m in kin)
    big = largest_share(missed)
    assert all(not (m.share > big.share) for m in missed)
    level = trim(level_flight(20.0), heli)
    mr = modal_analysis(linearize_trim(level, heli).A, STATES8, signatures())
    full = linearize_full(level, heli)
    mf = modal_analysis(full.A, full.states, signatures(full=True))
    pairs = pair_modes("20", mr, mf)
    assert len(pairs) == len(mf.modes) and all(len(p.row()) == len(PAIR_COLUMNS) for p in pairs)
    paired = [p for p in pairs if p.reduced_name != "–"]
    assert len(paired) == len(mr.modes)
    assert [p.reduced.real for p in paired] == sorted((p.reduced.real for p in paired), reverse=True)


def test_largest_components():
    from_trim = {"u_dot": 0.1, "w_dot": -0.9, "q_dot": 0.5, "p_dot": -0.5}
    assert largest_components(from_trim, 3) == ["w_dot", "q_dot", "p_dot"]


def test_review_run_sections_one_by_one_equal_run_checks(r50_eq3_25):
    _, whole = run_checks(r50_eq3_25)
    run = ReviewRun(r50_eq3_25, CheckLog("review"))
    assert run.SECTIONS[0] == "structure" and run.SECTIONS[-1] == "published"
    for name in run.SECTIONS:
        out = getattr(run, name)()
        if name == "coupling":
            assert out is None                               # not full: no coupling section
    assert [c.id for c in run.base.checks] == [c.id for c in whole.checks]
    assert [c.verdict for c in run.base.checks] == [c.verdict for c in whole.checks]
    af = load_linear_model("af25b_40kt")
    rv, log = ReviewRun(af, CheckLog("review"), full=True).run()
    assert rv.coupling is not None                           # full: the coupling blocks of eq. (3.9) studied
    assert ReviewRun(af, CheckLog("review")).coupling() is None
    assert any(c.id.endswith("errata.all_used") for c in log.checks)   # the file records errata: none is stale
    _, log_r50 = ReviewRun(r50_eq3_25, CheckLog("review"), full=True).run()
    assert not any(c.id.endswith("errata.all_used") for c in log_r50.checks)   # no errata recorded, none checked
