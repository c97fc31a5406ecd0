"""The build: every chapter executes with no failed check; a failing check fails the build after the report
is written; bad cross references and cell errors stop it."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from analysis.pipeline.assemble import ReportError, assemble
from analysis.pipeline.execute import chapter_id, execute_chapter
from analysis.pipeline.verdict import summarize

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted((ROOT / "chapters").glob("[0-9]*.py"))

TINY = '''# %% [markdown]
# # Tiny chapter
# ## A section with $\\theta_0$ in its title
# #### A minor heading
# See <a href="#fig-none"></a> and $x = 1$:
# $$ y = x^2 \\label{eq-tiny} $$
# Equation <a href="#eq-tiny"></a>.

# %%
from analysis.checks import CheckLog
log = CheckLog("tiny")
log.close("one", "one [-]", 1.0, 1.0, source="by definition", atol=1e-12)
log.close("two", "two [-]", 2.0, 3.0, source="a misprint", atol=1e-12)
log.save()
'''


def test_chapter_id():
    assert chapter_id(Path("07_r50_hover.py")) == "r50_hover"
    assert chapter_id(Path("notes.py")) == "notes"


@pytest.mark.parametrize("src", CHAPTERS, ids=[c.stem for c in CHAPTERS])
def test_chapter_executes_and_no_check_fails(src, tmp_path):
    out = tmp_path / (src.stem + ".ipynb")
    counts = execute_chapter(src, out)
    checks = json.loads(out.with_name(src.stem + ".checks.json").read_text())["checks"]
    failed = [f"{c['id']}: {c['note']}" for c in checks if c["verdict"] == "fail"]
    assert not failed
    assert sum(counts.values()) == len(checks) > 0
    deps = (tmp_path / (src.stem + ".d")).read_text()
    assert "analysis/checks.py" in deps  # the modules it imported are recorded as its dependencies


def _tiny(tmp_path, text=TINY):
    src = tmp_path / "chapters" / "01_tiny.py"
    src.parent.mkdir()
    src.write_text(text)
    return src


def test_failing_check_fails_build_after_writing_report(tmp_path):
    src = _tiny(tmp_path, TINY.replace("See <a href=\"#fig-none\"></a> and", "See"))
    nb = tmp_path / "build" / "01_tiny.ipynb"
    counts = execute_chapter(src, nb)
    assert counts == {"pass": 1, "erratum": 0, "fail": 1}
    results = assemble([nb], tmp_path / "report")
    for name in ("index.html", "report.pdf", "results.json"):
        assert (tmp_path / "report" / name).stat().st_size > 0
    html = (tmp_path / "report" / "index.html").read_text()
    assert 'id="check-tiny.two"' in html and "(1.1)" in html and "Validation matrix" in html
    assert "anchor-link" not in html
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids)), "ids repeat in the page (inline SVGs must prefix theirs)"
    # the same inputs give the same bytes, PDF included
    assemble([nb], tmp_path / "again")
    for name in ("index.html", "report.pdf", "results.json"):
        assert (tmp_path / "report" / name).read_bytes() == (tmp_path / "again" / name).read_bytes(), name
    text, status = summarize(results)
    assert status == 1 and "FAIL tiny.two" in text
    r = subprocess.run([sys.executable, "-m", "analysis.pipeline.verdict", str(tmp_path / "report" / "results.json")],
                       capture_output=True, text=True)
    assert r.returncode == 1


def test_unresolved_reference_stops_assembly(tmp_path):
    src = _tiny(tmp_path)
    nb = tmp_path / "build" / "01_tiny.ipynb"
    execute_chapter(src, nb)
    with pytest.raises(ReportError, match="fig-none"):
        assemble([nb], tmp_path / "report")


def test_cell_error_keeps_failed_notebook(tmp_path):
    src = _tiny(tmp_path, "# %%\nraise ValueError('boom')\n")
    nb = tmp_path / "build" / "01_tiny.ipynb"
    with pytest.raises(RuntimeError, match="cell error"):
        execute_chapter(src, nb)
    assert not nb.exists() and (tmp_path / "build" / "01_tiny.failed.ipynb").exists()


def test_cited_items_expand_ranges_and_kinds():
    from analysis.pipeline.assemble import cited_items, traceability

    assert cited_items("eqs. (3.10)-(3.12), Fig. 3.1 and Sect. 3.5 text") == [
        ("equations", "3.10"), ("equations", "3.11"), ("equations", "3.12"), ("figures", "3.1"),
        ("sections", "3.5")]
    assert cited_items("independent cross-check") == []
    rows = traceability([{"id": "a.x", "source": "eq. (3.2)", "verdict": "erratum"}],
                        {"equations": [["3.1", "one"], ["3.2", "two"]]})
    assert [r["checks"] for r in rows] == [[], ["a.x"]]
    assert rows[1]["counts"] == {"pass": 0, "erratum": 1, "fail": 0}
