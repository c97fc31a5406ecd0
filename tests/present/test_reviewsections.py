"""The review chapter's sections (analysis.present.reviewsections): one small model's tables, notes and escaping."""

from pathlib import Path
from types import SimpleNamespace as NS

import pytest

from analysis.base.checks import CheckLog
from analysis.io import load_model
from analysis.present import reviewsections as show
from analysis.review import ReviewRun
from analysis.review.sections.responses import review_responses

R50 = Path(__file__).resolve().parents[2] / "analysis" / "data" / "r50_hover.toml"
HOSTILE = "<script>alert(1)</script> $x$ & **b**"


def html(block) -> str:
    return block._repr_html_()


@pytest.fixture(scope="module")
def r50():
    """The R50 at hover reviewed section by section, as the chapter does."""
    model = load_model(R50)
    run = ReviewRun(model, CheckLog("t"), full=True)
    out = NS(model=model, run=run, rv=run.review, st=run.structure(), est=run.trim(), sanity=run.sanity(),
             signs=run.signs(), cdr=run.controls(), modes=run.modes(), cpl=run.coupling(),
             ctl=run.controllability())
    out.resp = review_responses(run.review, run.log)
    return out


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    text = R50.read_text()
    old = 'title = "Yamaha R50 at hover, longitudinal model"'
    assert old in text
    p = tmp_path_factory.mktemp("hostile") / "hostile.toml"
    p.write_text(text.replace(old, f'title = "{HOSTILE}"', 1))
    return load_model(p)


def test_the_title_is_escaped_in_the_heading_and_the_file_table(hostile):
    for h in (html(show.heading(hostile, "a<b>.toml")), html(show.file_table(hostile, "a<b>.toml", "x"))):
        assert "<script>" not in h and "&lt;script&gt;alert(1)&lt;/script&gt;" in h
        assert '<samp class="dollar">$</samp>x<samp class="dollar">$</samp>' in h and "&amp; **b**" in h
        assert "a&lt;b&gt;.toml" in h and "<b>" not in h
    assert html(show.heading(hostile, "f.toml")).startswith("<h1>Review of the model file f.toml</h1>")


def test_state_labels_and_column_blocks(r50):
    rows, cols = show.state_labels(r50.model, r50.model.state_units)
    assert [str(r) for r in rows] == ["du/dt [ft/s^2]", "dw/dt [ft/s^2]", "dq/dt [rad/s^2]", "dtheta/dt [rad/s]"]
    assert [str(c) for c in cols] == ["u [ft/s]", "w [ft/s]", "q [rad/s]", "theta [rad]"]
    assert show.column_blocks(4) == [[0, 1, 2, 3]]
    assert show.column_blocks(13) == [list(range(6)), list(range(6, 12)), [12]]


def test_the_file_section_of_a_small_model(r50):
    m = r50.model
    f = html(show.file_table(m, "r50_hover.toml", "x"))
    assert 'id="tab-x-file"' in f and "<td class=\"num\">4</td>" in f and "What the model file declares." in f
    a = html(show.matrix_a(m, "x"))
    assert a.count("<table") == 1 and 'id="tab-x-A"' in a and ", columns" not in a
    assert html(show.matrix_b(m, "x")).count('id="tab-x-B"') == 1
    assert show.conversion(m, "x") is None  # the file declares the review's own units
    s = html(show.states_table(m, r50.st, "x"))
    assert "States of the model: 4 rigid-body, 0 extra." in s


def test_the_trim_section_rows_and_captions(r50):
    rows = show.trim_rows(r50.rv, r50.est)
    assert [r[0] for r in rows] == ["theta0", "phi0", "g", "U0", "V0", "W0"]
    assert all(len(r) == len(show.TRIM_COLUMNS) for r in rows)
    assert [r[1] for r in rows] == ["deg", "deg", "ft/s^2", "ft/s", "ft/s", "ft/s"]
    assert rows[2][4] == pytest.approx(32.174, rel=1e-4) and rows[3][2] != rows[3][2]  # U0: no fit (nan)
    t = html(show.trim_table(r50.rv, r50.est, "x"))
    assert 'id="tab-x-trim"' in t and "Read as a hover model" in t
    fit = html(show.fit_table(r50.est, r50.rv, "x"))
    assert f"{len(r50.est.at_fault)} at fault, {len(r50.est.ambiguous)} ambiguous." in fit
    assert "Accuracy of the entries of A:" in html(show.accuracy_note(r50.model, r50.rv))


def test_signs_controls_and_modes_of_a_model_without_extra_states(r50):
    assert "(reduced)" not in "".join(show.sign_columns(r50.rv)) and len(show.sign_columns(r50.rv)) == 8
    assert "for a hover model." in html(show.signs_table(r50.signs, r50.rv, "x"))
    assert html(show.reduction_note(r50.rv)) == "<p>No extra states: the signs are those of the file's entries.</p>"
    assert 'id="tab-x-controls"' in html(show.controls_table(r50.cdr, "x"))
    assert html(show.dominance_table(r50.cdr, "x")).startswith("<p>No dominance ratios")  # longitudinal model
    assert "inputs enter the rigid-body rows directly" in html(show.paths_note(r50.cdr))
    s = html(show.modes_summary(r50.modes))
    assert s.startswith(f"<p>{len(r50.modes)} modes; 1 unstable: pitch-surge oscillation.") and "defective" not in s
    assert 'id="fig-x-eig"' in html(show.modes_figure(r50.modes, "x"))
    assert html(show.modes_table(r50.modes, "x")).count("<tr>") == len(r50.modes) + 1


def test_coupling_controllability_and_responses(r50):
    assert r50.cpl is None and "no coupling blocks" in html(show.coupling_table(None, "x"))
    ctl = html(show.controllability_table(r50.ctl, "x", 4))
    assert 'id="tab-x-pbh"' in ctl
    # the ranks come first (this paragraph was built but never shown until the review's display code moved here)
    rk = r50.ctl["controllability"]
    assert ctl.startswith(f"<p>Controllability matrix: numerical rank {rk.rank} of 4 (SVD, rows equilibrated, "
                          f"tolerance {rk.tol:.2e}")
    assert html(show.controllability_table({}, "x", 4)) == "<p>No B and no C in the file: nothing to test.</p>"
    note = html(show.responses_note(r50.resp))
    assert note.startswith(f"<p>Response time {r50.resp.responses.T:g} s:") and "delta [-]" in note
    figs = html(show.response_figures(r50.resp, "x"))
    assert figs.count("<figure") == len(r50.model.inputs) and 'id="fig-x-response-2"' in figs
    tables = html(show.response_tables(r50.resp, "x"))
    assert 'id="tab-x-responses"' in tables and 'id="tab-x-doubling"' in tables  # the unstable pitch-surge mode
    assert show.heave_figure(r50.resp, "x") is None  # no collective input
    for f in (show.response_figures, show.response_tables, show.on_axis_tables, show.heave_figure):
        assert f(None, "x") is None
    assert "no response to the controls" in html(show.responses_note(None))
    assert "no on-axis response" in html(show.bode_figure(None, "x"))


def test_the_power_notes_count_and_escape():
    model = NS(states=["u", "w<"], A=[[1.0, 0.0], [2.0, 3.0]], published=[NS(key="a")], values={"a": 1, "b&": 2})
    power = NS(baseline_fail=["review.x<y"], uncovered=[(1, 0)], sampled={"sign": (40, 10)},
               detectors={"sign": {"review.a": 1, "review.b": 3, "review.c": 2, "review.d": 0}, "rows swapped": {}})
    assert html(show.false_alarms(power)).startswith("<p>False alarms on the model as given: 1 (review.x&lt;y:")
    assert html(show.false_alarms(NS(baseline_fail=[]))) == "<p>False alarms on the model as given: 0.</p>"
    u = html(show.uncovered_note(model, power))
    assert "(1 of 3 non-zero entries): (2,1) dw&lt;/du." in u and "sign: b (3), c (2), a (1)." in u
    assert "rows swapped" not in u  # a class no check detected is left out
    assert show.power_note(model, None, power).data.endswith("every error of each class is planted in A.")
    assert "(of 40 sign)" in show.power_note(model, 10, power).data
    p = html(show.published_note(model))
    assert p == "<p>1 published values asserted. Values in the file without a kind, not asserted by the generic " \
                "review: b&amp;.</p>"
