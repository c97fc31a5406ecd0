"""The requirements chart in the browser: in every chapter that holds its modes against requirements the chart is
drawn with a non-zero size and every evaluated requirement's boundary is labelled with its id (a tiny report
built here through the real pipeline, and the full report when ``BROWSER_REPORT`` names one)."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

CHAPTER = '''# %% [markdown]
# # Requirements chapter
# ## Only section

# %%
from analysis.present import compliance
from analysis.base.checks import CheckLog
from analysis.io import load_linear_model
from analysis.numerics.modes import modal_analysis

log = CheckLog("reqs")
m = load_linear_model("af25b_40kt")
modes = modal_analysis(m.A, m.states)
compliance.chapter_section(log, modes, flight="forward", speed=20.6, model="af25b_40kt", label="reqs-requirements")

# %%
log.property("named", "modes named [-]", len(modes), len(modes) > 0, "> 0", source="by definition")
log.save()
'''


@pytest.fixture(scope="module")
def req_pages(browser_tmp):
    from analysis.pipeline.assemble import assemble
    from analysis.pipeline.execute import execute_chapter

    work = browser_tmp / "requirements"
    (work / "chapters").mkdir(parents=True, exist_ok=True)
    src = work / "chapters" / "01_reqs.py"
    src.write_text(CHAPTER)
    nb = work / "build" / "01_reqs.ipynb"
    execute_chapter(src, nb)
    assemble([nb], work / "report")
    out = {"tiny": work / "report" / "index.html"}
    if os.environ.get("BROWSER_REPORT"):
        out["full"] = Path(os.environ["BROWSER_REPORT"]).resolve()
    return out


def _charts(driver, path: Path) -> dict:
    driver.get(path.as_uri())
    return driver.execute_script("""
        const out = {};
        for (const sec of document.querySelectorAll('section.chapter')) {
          for (const f of sec.querySelectorAll('figure[id*="-requirements"]')) {
            const svg = f.querySelector('svg');
            const r = svg ? svg.getBoundingClientRect() : {width: 0, height: 0};
            const texts = Array.from(f.querySelectorAll('svg text')).map(t => t.textContent);
            (out[sec.id.slice(8)] = out[sec.id.slice(8)] || []).push(
              {id: f.id, width: r.width, height: r.height, texts: texts,
               lines: f.querySelectorAll('[id*="req-boundary-"]').length});
          }
        }
        return out;""")


@pytest.mark.parametrize("name", ["tiny", "full"])
def test_chart_in_each_chapter_sized_and_labelled(driver, req_pages, name):
    if name not in req_pages:
        pytest.skip("set BROWSER_REPORT=build/report/index.html to test the full report")
    path = req_pages[name]
    results = json.loads((path.parent / "results.json").read_text())
    evaluated: dict = {}
    for r in results["requirements"]:
        evaluated.setdefault(r["chapter"], set())
        if r["verdict"] in ("meets", "does not meet"):
            evaluated[r["chapter"]].add(r["requirement"])
    assert evaluated, "no requirement rows in the report"
    charts = _charts(driver, path)
    for chapter, reqs in evaluated.items():
        cs = charts.get(chapter, [])
        assert cs, f"chapter {chapter}: no requirements chart"
        for c in cs:
            assert c["width"] > 50 and c["height"] > 50, c
        text = " ".join(t for c in cs for t in c["texts"])
        missing = [q for q in reqs if q not in text]
        assert not missing, f"chapter {chapter}: boundaries not labelled: {missing}"
        if reqs:
            assert sum(c["lines"] for c in cs) > 0
    if name == "tiny":
        assert {"cfr29.181", "cfr29.appB.VI.d", "cfr29.appB.VI.e"} <= evaluated["reqs"]
