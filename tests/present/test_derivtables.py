"""The derivatives chapter's tables (analysis.present.derivtables): rows picked by name, in the headers' order."""

import math
from types import SimpleNamespace

from analysis.helicopter.derivatives import expected_sign, load_claims, normalised_unit
from analysis.present.derivtables import (CLAIM_COLUMNS, FLAP_COLUMNS, MISSING, RATE_COLUMNS, ROTATION_COLUMNS,
                                          buildup_columns, buildup_rows, claim_rows, contribution_rows,
                                          dimensional_columns, dimensional_rows, flap_rows, rate_rows, rotation_rows,
                                          value_columns, value_rows)


class _Derivs(dict):
    def unit(self, key):
        return f"unit of {key}"


def test_claim_rows_fill_the_unstated():
    claims = load_claims()
    rows = claim_rows(claims)
    assert all(len(r) == len(CLAIM_COLUMNS) for r in rows)
    power = rows[[c.key for c in claims].index("Z_theta_c")]
    assert power[0] == "Z_theta_c" and power[2:4] == ["not stated", "not stated"] and power[5] == "the helicopter"
    assert {r[4] for r in rows} == {"yes", "no"}


def test_value_rows_mark_what_a_published_model_lacks():
    claims = [c for c in load_claims() if c.key in ("Xu", "Mq")]
    values = {"hover": {"Xu": -1.0, "Mq": -2.0}, "forward": {"Xu": -3.0, "Mq": -4.0}, "r50": {"Mq": -5.0},
              "af25b": {"Xu": -6.0, "Mq": -7.0}}
    verdicts = {(k, m): f"{k}/{m}" for k in ("Xu", "Mq") for m in values if k in values[m]}
    xu, mq = value_rows(claims, values, verdicts)
    assert len(xu) == len(value_columns(20.0)) and value_columns(20.0)[4] == "X-Cell 20 m/s"
    assert xu[2:6] == [-1.0, "Xu/hover", -3.0, "Xu/forward"]
    assert math.isnan(xu[6]) and xu[7] == MISSING["r50"]
    assert xu[8:10] == [-6.0, "Xu/af25b"] and xu[-1] == normalised_unit("Xu", "ft")
    assert mq[6:8] == [-5.0, "Mq/r50"]


def test_dimensional_buildup_and_contribution_rows():
    by_key = {"Xu": SimpleNamespace(name="drag damping")}
    der = {"hover": _Derivs(Xu=-1.0), "forward": _Derivs(Xu=-2.0)}
    assert dimensional_rows(["Xu"], by_key, der) == [["Xu", "drag damping", -1.0, -2.0, "unit of Xu"]]
    assert dimensional_columns(5.0)[3] == "X-Cell 5 m/s"
    table = {"complete": {"Xu": 1.0, "Mu": 2.0}, "no fin": {"Xu": 3.0, "Mu": 4.0}}
    assert buildup_rows(table, ["no fin", "complete"], ["Mu", "Xu"]) == [["no fin", 4.0, 3.0], ["complete", 2.0, 1.0]]
    assert buildup_columns("configuration", ["Xu"], {"Xu": "N s/m"}) == ["configuration", "Xu [N s/m]"]
    contrib = {"hover": {"fin": {"Xu": 1.0}}, "forward": {"fin": {"Xu": 2.0}}}
    assert contribution_rows(contrib, ["fin"], ["Xu"], 20.0) == [["fin (hover)", 1.0], ["fin (20 m/s)", 2.0]]


def test_flap_rate_and_rotation_rows():
    claims = {c.key: c for c in load_claims()}
    fs = SimpleNamespace(gains={("a1", "q"): -0.1}, formula={("a1", "q"): -0.11}, pred={"Mp": 1.0},
                         rb={"main rotor alone": {"Mp": 2.0}, "complete": {"Mp": 3.0}})
    flap = {-1.0: fs, 1.0: fs}
    names = {1.0: "ccw", -1.0: "cw"}
    rows = flap_rows(flap, {("a1", "q"): "(3.21)"}, names)
    assert rows == [["cw", "a1 per q", "(3.21)", -0.1, -0.11], ["ccw", "a1 per q", "(3.21)", -0.1, -0.11]]
    assert len(rows[0]) == len(FLAP_COLUMNS)
    cw, ccw = rate_rows(flap, ["Mp"], claims, names)
    assert len(cw) == len(RATE_COLUMNS) and cw[:5] == ["cw", "Mp", 1.0, 2.0, 3.0]
    assert cw[5] == expected_sign(claims["Mp"], "hover", -1.0) != ccw[5] == claims["Mp"].hover
    rows = rotation_rows(["Mp", "Mq"], {"Mp": 1.0, "Mq": -1.0}, {"Mp": -1.0, "Mq": -1.0}, _Derivs())
    assert [r[3] for r in rows] == [True, False] and len(rows[0]) == len(ROTATION_COLUMNS)
