"""The set chapter's sections (analysis.present.setsections): a small planted sweep's tables, figures and escaping."""

import re
from types import SimpleNamespace as NS

import numpy as np
import pytest

from analysis.base.checks import CheckLog
from analysis.present import setsections as show
from analysis.requirements import evaluate_review
from analysis.review import run_checks
from analysis.review.sections.heave import heave_of
from analysis.review.sets import load_set, member_id, review_set
from test_sets import write_set

TITLE = "<script>alert(1)</script> $x$ & **b**"


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """Five members; member 2 with Xu's sign flipped; reviewed as the set chapter does."""
    d = tmp_path_factory.mktemp("sweep")
    p = write_set(d, np.linspace(0, 20, 5), plant={2: ((0, 0), -1)})
    p.write_text(p.read_text().replace('title = "a test sweep"', f'title = "{TITLE}"'))
    ms = load_set(p)
    logs, comps = [], []
    for m in ms.members:
        rv, ml = run_checks(m.model, CheckLog(f"member_{member_id(m)}"))
        logs.append(ml)
        comps.append(evaluate_review(rv, "set_t", aircraft=ms.aircraft, heave=heave_of(rv)))
    res = review_set(ms, CheckLog("set_t"), member_checks=False, member_logs=logs)
    return NS(ms=ms, logs=logs, comps=comps, res=res)


def html(block) -> str:
    return block._repr_html_()


def test_the_title_is_escaped(sweep):
    h = html(show.heading(sweep.ms, "a<b>.set.toml"))
    assert h.startswith("<h1>&lt;script&gt;alert(1)&lt;/script&gt; <samp class=\"dollar\">$</samp>x")
    assert "<script>" not in h and "&amp; **b**</h1>" in h and "Model set a&lt;b&gt;.set.toml; source: " in h


def test_failed_checks_link_the_members_table_to_their_rows(sweep):
    failed, ids = show.member_failures(sweep.ms.members, sweep.logs, "t")
    assert failed and {m.label for m, _c in failed} == {"m2.toml"}
    assert sorted(ids.values()) == [f"t-member-fail-{k + 1}" for k in range(len(failed))]
    members = html(show.members_table(sweep.ms, sweep.logs, "t"))
    assert "The 5 members in order of speed" in members and 'href="#t-member-fail-1"' in members
    fails = html(show.member_fails(sweep.ms, sweep.logs, "t"))
    assert fails.startswith(f'<details class="member-fails"><summary>{len(failed)} failed check')
    assert re.findall(r'<tr id="([^"]+)">', fails) == [ids[id(c)] for _m, c in failed]


def test_trends_tracks_and_margins(sweep):
    res = sweep.res
    assert "leave-one-out lines with" in html(show.trend_test_table(res["trend_tests"], "t"))
    out = html(show.outliers_table(res["outliers"], "t"))
    assert 'id="tab-t-outliers"' in out
    assert show.trend_keys(sweep.ms) == [("u", "u", "Xu"), ("w", "w", "Zw"), ("q", "u", "Mu"), ("q", "w", "Mw"),
                                         ("q", "q", "Mq")]  # a longitudinal set: no lateral derivative
    assert 'id="fig-t-trends"' in html(show.trends_figure(sweep.ms, res["outliers"], "t"))
    assert 'id="tab-t-signs"' in html(show.sign_changes_table(res["sign_changes"], "t"))
    assert html(show.tracks_table(res["tracks"], "t")).count("<tr>") == len(res["tracks"]) + 1
    assert 'id="fig-t-tracks"' in html(show.tracks_figure(res["tracks"], sweep.ms, "t"))
    by_req, evaluated = show.evaluated_margins(sweep.ms, sweep.comps)
    assert set(evaluated) <= set(by_req) and all(e["margin"] for e in evaluated.values())
    table = html(show.margins_table(sweep.ms, sweep.comps, "t"))
    assert 'id="tab-t-margins"' in table and table.count("<tr>") == max(len(evaluated), 1) + 1
    fig = show.margins_figure(sweep.ms, sweep.comps, "t")
    assert ('id="fig-t-margins"' in html(fig)) if evaluated else fig.data.startswith("No requirement")


def test_no_evaluated_requirement_is_said():
    ms = NS(members=[NS(label="m0", speed=0.0)])
    fig = show.margins_figure(ms, [NS(rows=[])], "t")
    assert fig.data == "No requirement was evaluated on any member (none applies, or their limits were not read)."
