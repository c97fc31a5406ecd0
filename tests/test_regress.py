"""Regression against the reviewed baseline: each kind of change is caught and reported, a value may move by its
check's own tolerance and no more, the baseline is written deterministically, and the committed baseline is
well formed."""

import copy
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from analysis.pipeline.regress import (FORMAT, PROPERTY_RTOL, BaselineError, baseline_of, compare, dumps_baseline,
                                       parse_tolerance)

ROOT = Path(__file__).resolve().parents[1]


def _c(cid, computed, published, tolerance, verdict="pass"):
    return {"id": cid, "chapter": cid.split(".")[0], "source": "eq. (3.25)", "quantity": "q [1/s]",
            "computed": computed, "published": published, "tolerance": tolerance, "verdict": verdict}


@pytest.fixture
def results():
    return {"versions": {"numpy": "2.0", "python": "3.11"}, "checks": [
        _c("r50.heave", -0.5727, -0.573, "rel 0.01"),
        _c("r50.abs", 1.0, 1.0, "abs 0.001"),
        _c("r50.both", 10.0, 10.0, "rel 0.001 + abs 0.5"),
        _c("r50.prop", {"re": 0.0714, "im": 1.03}, "real part > 0", "property"),
        _c("r50.vec", [1.0, 2.0], [1.0, 2.0], "rel 1e-06"),
        _c("r50.word", "10 of 10", "all", "property"),
        _c("r50.nan", float("nan"), 1.0, "rel 0.01", verdict="erratum"),
    ]}


def _moved(results, cid, value):
    new = copy.deepcopy(results)
    next(c for c in new["checks"] if c["id"] == cid)["computed"] = value
    return new


def test_parse_tolerance():
    assert parse_tolerance("rel 0.01") == (0.01, 0.0)
    assert parse_tolerance("abs 5e-05") == (0.0, 5e-05)
    assert parse_tolerance("rel 0.001 + abs 1e-06") == (0.001, 1e-06)
    assert parse_tolerance("property") is None
    with pytest.raises(ValueError, match="'within reason'"):
        parse_tolerance("within reason")


def test_unchanged_build_agrees(results):
    base = baseline_of(results)
    assert compare(base, copy.deepcopy(results)) == []
    assert compare(json.loads(dumps_baseline(base)), results) == []  # NaN survives the strict-JSON round trip


@pytest.mark.parametrize("cid, inside, outside", [
    ("r50.heave", -0.5727 * (1 + 0.0099), -0.5727 * (1 + 0.0101)),  # rel 0.01 of the accepted value
    ("r50.abs", 1.0009, 1.0011),  # abs 0.001
    ("r50.both", 10.509, 10.511),  # 0.001 * 10 + 0.5 = 0.51
    ("r50.vec", [1.0, 2.0 * (1 + 0.9e-6)], [1.0, 2.0 * (1 + 1.1e-6)]),
    ("r50.prop", {"re": 0.0714 * (1 + 0.5 * PROPERTY_RTOL), "im": 1.03}, {"re": 0.0715, "im": 1.03}),
])
def test_value_may_move_within_its_own_tolerance_only(results, cid, inside, outside):
    base = baseline_of(results)
    assert compare(base, _moved(results, cid, inside)) == []
    changes = compare(base, _moved(results, cid, outside))
    assert [(c.kind, c.id) for c in changes] == [("value", cid)]
    assert "tolerance allows" in changes[0].detail


def test_non_numeric_and_non_finite_values(results):
    base = baseline_of(results)
    assert [c.kind for c in compare(base, _moved(results, "r50.word", "9 of 10"))] == ["value"]
    ch = compare(base, _moved(results, "r50.nan", 1.0))
    assert [c.kind for c in ch] == ["value"] and ch[0].old == '"NaN"' and "non-finite" in ch[0].detail
    assert [c.kind for c in compare(base, _moved(results, "r50.vec", [1.0, 2.0, 3.0]))] == ["value"]


def test_verdict_added_removed_and_source_changes_reported(results):
    base = baseline_of(results)
    new = copy.deepcopy(results)
    new["checks"][0]["verdict"] = "fail"
    new["checks"][1]["tolerance"] = "abs 0.01"
    new["checks"][2]["published"] = 11.0
    del new["checks"][4]
    new["checks"].append(_c("r50.new", 1.0, 1.0, "rel 0.1"))
    lines = [c.line() for c in compare(base, new)]
    assert lines == [
        "tolerance r50.abs: abs 0.001 -> abs 0.01",
        "published r50.both: 10.0 -> 11.0",
        "verdict   r50.heave: pass -> fail",
        "added     r50.new (pass)",
        "removed   r50.vec (was pass)",
    ]


def test_baseline_text_is_sorted_stable_and_strict(results):
    shuffled = copy.deepcopy(results)
    shuffled["checks"].reverse()
    text = dumps_baseline(baseline_of(results))
    assert text == dumps_baseline(baseline_of(shuffled))
    json.loads(text, parse_constant=lambda name: pytest.fail(f"non-finite constant {name} in the baseline"))
    rows = [ln for ln in text.splitlines() if ln.startswith('  {"id"')]
    assert len(rows) == len(results["checks"])  # one check per line: a changed check is a one-line diff
    assert [json.loads(r.rstrip(","))["id"] for r in rows] == sorted(c["id"] for c in results["checks"])


def test_cli_regress_and_accept(results, tmp_path):
    res, base = tmp_path / "results.json", tmp_path / "validation" / "baseline.json"
    res.write_text(json.dumps(results))
    run = lambda *a: subprocess.run([sys.executable, "-m", "analysis.pipeline.regress", "--results", str(res),
                                     "--baseline", str(base), *a], capture_output=True, text=True)
    r = run()
    assert r.returncode == 2 and "make accept" in r.stderr and str(base) in r.stderr
    assert run("--accept").returncode == 0 and base.exists()
    first = base.read_bytes()
    r = run()
    assert r.returncode == 0 and "7 checks agree" in r.stdout
    res.write_text(json.dumps(_moved(results, "r50.heave", -0.6)))
    r = run()
    assert r.returncode == 1
    assert "value     r50.heave: -0.5727 -> -0.6" in r.stdout and "rel 0.01" in r.stdout
    r = run("--accept")
    assert r.returncode == 0 and "accepted 1 changes" in r.stdout
    assert run().returncode == 0 and base.read_bytes() != first
    base.write_text('{"format": "something else", "checks": []}')
    r = run()
    assert r.returncode == 2 and FORMAT in r.stderr


def test_malformed_baseline_named():
    with pytest.raises(BaselineError, match=r"b.json: checks\[0\] must have"):
        compare({"format": FORMAT, "checks": [{"id": "x"}]}, {"checks": []}, where="b.json")


def test_committed_baseline_is_well_formed():
    path = ROOT / "validation" / "baseline.json"
    text = path.read_text()
    base = json.loads(text, parse_constant=lambda name: pytest.fail(f"{name} in {path}"))
    assert base["format"] == FORMAT
    ids = [c["id"] for c in base["checks"]]
    assert ids == sorted(set(ids)) and len(ids) > 0
    for c in base["checks"]:
        assert c["verdict"] in ("pass", "erratum", "fail"), c["id"]
        parse_tolerance(c["tolerance"])
    assert text == dumps_baseline(base), "baseline not in its canonical form: rewrite it with `make accept`"
    assert not any(isinstance(v, float) and not math.isfinite(v) for c in base["checks"] for v in [c["value"]])
