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
from analysis.base.checks import CheckLog
log = CheckLog("tiny")
log.compare("one", "one [-]", 1.0, 1.0, source="by definition", atol=1e-12)
log.compare("two", "two [-]", 2.0, 3.0, source="a misprint", atol=1e-12)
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
    assert "analysis/base/checks.py" in deps  # the modules it imported are recorded as its dependencies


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


TWO = '''# %% [markdown]
# # Second chapter
# ## Results
# The figure <a href="#fig-two"></a> and the first chapter's equation <a href="#eq-tiny"></a>.

# %%
import numpy as np
from analysis.present import display
from analysis.base.checks import CheckLog
log = CheckLog("second")
fig, ax = display.new_figure()
ax.plot(np.arange(5.0), np.arange(5.0) ** 2, label="y = x^2")
ax.set_xlabel("x [-]"); ax.set_ylabel("y [-]")
display.figure(fig, "fig-two", "A parabola [-].")

# %%
log.compare("three", "three [-]", 3.0, 3.0, source="by definition", atol=1e-12)
log.save()
'''


def _two_chapters(tmp_path, run: str):
    """Execute the tiny chapter (its failing check made an erratum) and a second one into build-<run>/."""
    src_dir = tmp_path / "chapters"
    src_dir.mkdir(exist_ok=True)
    one = src_dir / "01_tiny.py"
    one.write_text(TINY.replace("See <a href=\"#fig-none\"></a> and", "See").replace(
        'source="a misprint", atol=1e-12)', 'source="a misprint", atol=1e-12, erratum="misprinted: 3 for 2")'))
    two = src_dir / "02_second.py"
    two.write_text(TWO)
    out = tmp_path / f"build-{run}"
    nbs = []
    for src in (one, two):
        nb = out / "chapters" / (src.stem + ".ipynb")
        execute_chapter(src, nb)
        nbs.append(nb)
    return nbs, out


def test_same_sources_give_same_bytes_end_to_end(tmp_path):
    """Execute, render and assemble twice from the same sources: the three published files are identical."""
    outs = []
    for run in ("a", "b"):
        nbs, out = _two_chapters(tmp_path, run)
        results = assemble(nbs, out / "report")
        outs.append(out / "report")
    assert results["summary"] == {"pass": 2, "erratum": 1, "fail": 0}
    for name in ("index.html", "report.pdf", "results.json"):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name
    html = (outs[0] / "index.html").read_text()
    assert "Figure 2.1" in html and ">(1.1)<" in html  # numbers and the cross-chapter reference resolved
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids))


def test_pdf_outline_page_labels_and_links(tmp_path):
    from pypdf import PdfReader

    nbs, out = _two_chapters(tmp_path, "a")
    assemble(nbs, out / "report")
    r = PdfReader(out / "report" / "report.pdf")
    labels = list(r.page_labels)
    assert labels[0] == "i" and "1-1" in labels and "2-1" in labels
    titles = [o.title for o in r.outline if not isinstance(o, list)]
    assert titles[:4] == ["Summary", "Validation matrix", "1 Tiny chapter", "2 Second chapter"]
    dests = r.named_destinations
    assert "check-tiny.two" in dests and "fig-two" in dests
    # every link is internal, and lands on the page of its target (the erratum list links to the check)
    gotos = []
    for k, page in enumerate(r.pages):
        for a in page.get("/Annots", []) or []:
            act = a.get_object()["/A"].get_object()
            assert act["/S"] == "/GoTo", act
            gotos.append(r.get_page_number(act["/D"][0].get_object()))
    assert gotos and r.get_destination_page_number(dests["check-tiny.two"]) in gotos
    text = "".join(page.extract_text() for page in r.pages)
    assert "tiny.two" in text and "tiny.two#" not in text  # the HTML's check permalinks are not printed


def test_publish_replaces_all_files_or_none(tmp_path, monkeypatch):
    """A build interrupted while writing the PDF leaves the previous complete set, and no temporary folder."""
    from analysis.pipeline import assemble as asm

    nbs, out = _two_chapters(tmp_path, "a")
    report = out / "report"
    assemble(nbs, report)
    before = {n: (report / n).read_bytes() for n in ("index.html", "report.pdf", "results.json")}

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt  # Ctrl-C while the PDF is being combined

    monkeypatch.setattr(asm, "_combine_pdf", interrupted)
    (out / "chapters" / "01_tiny.checks.json").write_text(
        (out / "chapters" / "01_tiny.checks.json").read_text().replace("one [-]", "one, changed [-]"))
    with pytest.raises(KeyboardInterrupt):
        assemble(nbs, report)
    assert {n: (report / n).read_bytes() for n in before} == before
    assert sorted(p.name for p in report.parent.iterdir() if p.name.startswith(".")) == []

    def failing(tmp):
        (tmp / "index.html").write_text("new")
        raise ReportError("boom")

    with pytest.raises(ReportError):
        asm.publish(report, failing)
    assert (report / "index.html").read_bytes() == before["index.html"]
    asm.publish(report, lambda tmp: (tmp / "index.html").write_text("new"))
    assert sorted(p.name for p in report.iterdir()) == ["index.html"]  # the new set alone, nothing old mixed in


NASTY = '<script>alert(1)</script>&"\'</td>'


def test_text_from_checks_is_escaped_everywhere(tmp_path):
    """Quantity, source, note and unit with markup in them reach the page as text, never as markup; a check id
    with such characters is refused (it is an HTML id, a URL fragment and a PDF destination)."""
    from html.parser import HTMLParser

    from analysis.base.checks import CheckError, CheckLog

    with pytest.raises(CheckError, match="check id"):
        CheckLog("nasty").compare("x" + NASTY.replace(" ", ""), "q [-]", 1.0, 1.0, source="s", atol=1)
    src = tmp_path / "chapters" / "01_nasty.py"
    src.parent.mkdir()
    src.write_text(f'''# %% [markdown]
# # Nasty chapter

# %%
from analysis.base.checks import CheckLog
log = CheckLog("nasty")
log.compare("x", {("q " + NASTY + " <b>bold</b>")!r}, 1.0, 2.0, source={("s " + NASTY)!r},
          unit={("u" + NASTY)!r}, atol=1e-9, erratum={("n " + NASTY + " <b>bold</b>")!r})
log.save()
''')
    nb = tmp_path / "build" / "01_nasty.ipynb"
    execute_chapter(src, nb)
    assemble([nb], tmp_path / "report")
    page = (tmp_path / "report" / "index.html").read_text()

    class Tags(HTMLParser):
        def __init__(self):
            super().__init__()
            self.tags, self.text = [], []

        def handle_starttag(self, tag, attrs):
            self.tags.append(tag)

        def handle_data(self, data):
            self.text.append(data)

    p = Tags()
    p.feed(page)
    # the one script is the report's own (templates/report.js); user text never becomes a tag
    from analysis.present.page import assets

    assert p.tags.count("script") == 1 and "b" not in p.tags
    assert page.count("<script>") == 1 and f"<script>{assets()['js']}</script>" in page
    text = "".join(p.text)
    assert text.count("alert(1)") >= 6  # as text, in the chapter's check table and in the errata list
    assert "<b>bold</b>" in text and "</td>" in text


def test_results_json_is_strict(tmp_path):
    """Non-finite values are written as strings; the file parses with NaN and Infinity constants refused."""
    src = tmp_path / "chapters" / "01_nan.py"
    src.parent.mkdir()
    src.write_text('''# %% [markdown]
# # Non-finite values

# %%
from analysis.base.checks import CheckLog
log = CheckLog("nan")
log.compare("diverged", "a trim that diverged [-]", float("nan"), 1.0, source="by definition", atol=1e-9,
          erratum="the iteration diverges: no value")
log.property("unbounded", "an unbounded ratio [-]", [float("inf"), -float("inf")], True, "infinite",
             source="by definition")
log.save()
''')
    nb = tmp_path / "build" / "01_nan.ipynb"
    execute_chapter(src, nb)
    assemble([nb], tmp_path / "report")

    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    results = json.loads((tmp_path / "report" / "results.json").read_text(), parse_constant=refuse)
    by_id = {c["id"]: c for c in results["checks"]}
    assert by_id["nan.diverged"]["computed"] == "NaN"
    assert by_id["nan.unbounded"]["computed"] == ["Infinity", "-Infinity"]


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


def test_make_redoes_only_what_an_edit_touches(tmp_path):
    """Through the Makefile: a narrative edit re-executes and re-renders that chapter alone; a change of its labels
    also re-renders the chapter that refers to them; nothing changed, nothing runs."""
    import shutil

    if shutil.which("make") is None:
        pytest.skip("GNU make not found")
    _two_chapters(tmp_path, "unused")
    ch = tmp_path / "chapters"
    make = ["make", "-C", str(ROOT), f"CH={ch}", f"B={tmp_path / 'b'}", "report"]

    def build():
        r = subprocess.run(make, capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        return r.stdout

    out = build()
    assert "[tiny] executed" in out and "[second] rendered" in out
    out = build()
    assert "executed" not in out and "rendered" not in out and "assembled" not in out
    one = ch / "01_tiny.py"
    one.write_text(one.read_text() + "\n# %% [markdown]\n# One more sentence.\n")
    out = build()
    assert "[tiny] executed" in out and "[tiny] rendered" in out and "assembled" in out
    assert "[second]" not in out  # its labels did not change: not re-rendered
    text = one.read_text()
    assert "# See $x = 1$:" in text
    one.write_text(text.replace("# See $x = 1$:", "# $$ z = 0 $$\n# See $x = 1$:"))  # eq-tiny becomes (1.2)
    out = build()
    assert "[tiny] rendered" in out and "[second] rendered" in out and "[second] executed" not in out
    page = (tmp_path / "b" / "report" / "index.html").read_text()
    assert "first chapter's equation <a href=\"#eq-tiny\" class=\"xref\">(1.2)</a>" in page
