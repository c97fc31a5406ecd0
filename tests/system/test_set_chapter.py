"""The set chapter (chapters/set_review.py): its title is the set file's, the members' failed checks are reachable
with their numbers, and each requirement's margin is shown against member speed."""

import html
import re
from pathlib import Path

import numpy as np
import pytest

from test_sets import write_set

ROOT = Path(__file__).resolve().parents[2]
# one worker runs this module: its fixture executes the set chapter once in the session
pytestmark = pytest.mark.xdist_group("set_chapter")
TITLE = 'Sweep <script>alert("x")</script> & $5 **b**'


@pytest.fixture(scope="module")
def set_page(tmp_path_factory):
    from analysis.pipeline.assemble import assemble
    from analysis.pipeline.execute import chapter_env, execute_chapter

    tmp = tmp_path_factory.mktemp("set")
    # member 3: Xu with its sign flipped; the set declares its aircraft single-pilot (held for every member)
    p = write_set(tmp, np.linspace(0, 20, 9), plant={3: ((0, 0), -1)}, extra_member='\n[aircraft]\ncrew = "single pilot"\n')
    p.write_text(p.read_text().replace('title = "a test sweep"', "title = " + _toml_str(TITLE)))
    nb = tmp / "01_set_s.ipynb"
    with chapter_env(p, "set_s"):
        execute_chapter(ROOT / "chapters" / "set_review.py", nb)
    results = assemble([nb], tmp / "report", pdf=False)  # the tests read the page and results.json
    return results, (tmp / "report" / "index.html").read_text()


def _toml_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def test_set_chapter_title_is_the_set_files_escaped(set_page):
    results, page = set_page
    chapter = page[page.index('<section class="chapter"'):]
    h1 = re.search(r"<h1 [^>]*>(.*?)</h1>", chapter, re.S).group(1)
    text = re.sub(r'<span class="secnum">[^<]*</span>', "", h1)
    assert "<script" not in text and '<samp class="dollar">$</samp>' in text  # escaped, its $ opens no formula
    assert html.unescape(re.sub(r"<[^>]+>", "", text)) == TITLE
    assert results["chapters"][0]["title"] == TITLE and "<script>alert" not in page
    assert "Review of the model set" not in chapter  # no template text in its place


def test_members_failed_checks_are_reachable_with_their_numbers(set_page):
    results, page = set_page
    members = re.search(r'<table class="numbered data" id="tab-set-s-members">.*?</table>', page, re.S).group(0)
    row = next(r for r in re.findall(r"<tr>.*?</tr>", members, re.S) if "m3.toml" in r)
    target = re.search(r'<a href="#([^"]+)">sign\.Xu</a>', row).group(1)
    # the link lands on a row of the failed-checks table, folded in a <details>, with the member's value
    fold = re.search(r'<details class="member-fails">(.*?)</details>', page, re.S).group(1)
    fail_row = re.search(rf'<tr id="{re.escape(target)}">(.*?)</tr>', fold, re.S).group(1)
    assert "m3.toml" in fail_row and "sign.Xu" in fail_row
    xu = -(0.02 + 0.004 * 7.5)  # member 3 of np.linspace(0, 20, 9): V = 7.5 m/s, Xu printed with its sign flipped
    assert f"{-xu:.6g}" in fail_row
    # every failed check of every member has its link and its row; the test models' Mw has the sign opposite the
    # rotor's in every member, a typical sign in forward flight: a query to the supplier, not a failure, so the
    # planted Xu (a law: negative by definition) is the only failure
    n_fail = sum(r.count("<a ") for r in re.findall(r"<tr>.*?</tr>", members, re.S))
    assert n_fail == fold.count("<tr id=") == 1


def test_requirement_margins_against_member_speed(set_page):
    results, page = set_page
    table = re.search(r'<table class="numbered data" id="tab-set-s-margins">.*?</table>', page, re.S).group(0)
    rows = re.findall(r"<tr><td>([^<]+)</td>", table)
    assert rows and all(r.startswith(("cfr", "ads", "mil")) for r in rows)  # one row per requirement evaluated
    # the set's [aircraft] reaches every member's rows: Part 27's two-pilot paragraphs do not apply, the
    # single-pilot ones are evaluated
    assert any(r.startswith("cfr27.appB.VI.a.") for r in rows) and not any(r.startswith("cfr27.appB.VI.b.") for r in rows)
    assert 'id="fig-set-s-margins"' in page and "speed [m/s]" in page
    assert "margin [" in page  # each panel's axis names the margin with its unit


def test_a_members_failed_check_is_a_failed_check_of_the_set(set_page):
    """Member 3's own review fails (its Xu's sign): the set carries it as its own failed check, in results.json."""
    results, _page = set_page
    checks = [c for ch in results["chapters"] for c in ch.get("checks", [])] or results.get("checks", [])
    mine = {c["id"]: c["verdict"] for c in checks if ".member." in c["id"]}
    assert mine["set_s.member.m3"] == "fail", mine
    assert sum(v == "fail" for v in mine.values()) == 1 and len(mine) == 9


def test_results_json_holds_the_set_record(set_page):
    """results.json's "sets": the package's record of the set (analysis.review.sets.set_record): every member with
    its condition, one track value per member, the planted member's outlier."""
    results, _page = set_page
    (rec,) = results["sets"]
    assert rec["id"] == "set_s" and rec["file"] == "s.set.toml" and len(rec["members"]) == 9
    assert rec["tracks"] and all(len(t["values"]) == 9 for t in rec["tracks"])
    assert any(o["member"] == "m3.toml" and o["entry"] == ["u", "u"] for o in rec["outliers"])
    assert all("allowance" in o for o in rec["outliers"])  # the outlier's own record, whole
