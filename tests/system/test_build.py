"""The build, on tiny chapters made for it (each executed once): a failing check fails the build after the report
is written; bad cross references and cell errors stop it; the same sources give the same bytes; make redoes only
what an edit touches. The textbook chapters are executed by `make report`, and tests/system/test_built.py reads them."""

import json
import re
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from analysis.pipeline.assemble import ReportError, assemble
from analysis.pipeline.execute import chapter_id, execute_chapter
from analysis.pipeline.verdict import summarize

ROOT = Path(__file__).resolve().parents[2]
# one worker runs this module: its fixtures execute each chapter once in the session
pytestmark = pytest.mark.xdist_group("build")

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


def _tiny(tmp_path, text=TINY):
    src = tmp_path / "chapters" / "01_tiny.py"
    src.parent.mkdir()
    src.write_text(text)
    return src


def test_failing_check_fails_build_after_writing_report(tmp_path):
    src = _tiny(tmp_path, TINY.replace("See <a href=\"#fig-none\"></a> and", "See"))
    nb = tmp_path / "build" / "01_tiny.ipynb"
    counts = execute_chapter(src, nb)
    assert counts == {"pass": 1, "query": 0, "erratum": 0, "fail": 1}
    results = assemble([nb], tmp_path / "report")
    for name in ("index.html", "report.pdf", "results.json"):
        assert (tmp_path / "report" / name).stat().st_size > 0
    html = (tmp_path / "report" / "index.html").read_text()
    assert 'id="check-tiny.two"' in html and "(1.1)" in html and "Validation matrix" in html
    assert "anchor-link" not in html
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids)), "ids repeat in the page (inline SVGs must prefix theirs)"
    # (that the same inputs give the same bytes, PDF included: test_same_sources_give_same_bytes_end_to_end)
    text, status = summarize(results)
    assert status == 1 and "FAIL tiny.two" in text
    r = subprocess.run([sys.executable, "-m", "analysis.pipeline.verdict", str(tmp_path / "report" / "results.json")],
                       capture_output=True, text=True)
    assert r.returncode == 1


def test_unresolved_reference_stops_assembly(two, tmp_path):
    """The executed tiny chapter with a reference to a figure no chapter has: the assembly stops, naming it."""
    import shutil

    nb = tmp_path / "chapters" / "01_tiny.ipynb"
    shutil.copytree(two.nbs[0].parent, nb.parent)
    doc = json.loads(nb.read_text())
    cell = next(c for c in doc["cells"] if c["cell_type"] == "markdown")
    text = "".join(cell["source"])
    assert "See $x = 1$" in text
    cell["source"] = text.replace("See $x = 1$", 'See <a href="#fig-none"></a> and $x = 1$')
    nb.write_text(json.dumps(doc))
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


def _write_two(src_dir: Path) -> list[Path]:
    """The tiny chapter (its failing check made an erratum) and a second one that refers to it, as sources."""
    src_dir.mkdir(parents=True, exist_ok=True)
    one = src_dir / "01_tiny.py"
    one.write_text(TINY.replace("See <a href=\"#fig-none\"></a> and", "See").replace(
        'source="a misprint", atol=1e-12)', 'source="a misprint", atol=1e-12, erratum="misprinted: 3 for 2")'))
    two = src_dir / "02_second.py"
    two.write_text(TWO)
    return [one, two]


REPORT_FILES = ("index.html", "report.pdf", "results.json")


@pytest.fixture(scope="module")
def two(tmp_path_factory):
    """The two chapters executed once for this module, in process, and their report (build/report)."""
    tmp = tmp_path_factory.mktemp("two")
    nbs = []
    for src in _write_two(tmp / "chapters"):
        nb = tmp / "build" / "chapters" / (src.stem + ".ipynb")
        execute_chapter(src, nb)
        nbs.append(nb)
    results = assemble(nbs, tmp / "build" / "report")
    return SimpleNamespace(root=tmp, nbs=nbs, report=tmp / "build" / "report", results=results,
                           published={n: (tmp / "build" / "report" / n).read_bytes() for n in REPORT_FILES})


def _make_report(ch: Path, b: Path, empty: Path) -> list[str]:
    """`make report` of the chapters in ``ch`` alone into ``b``: no model file and no criteria file of the working
    tree (``MODELS`` and ``CRITERIA`` an empty folder; the proof models are the verification manual's)."""
    return ["make", "-C", str(ROOT), f"CH={ch}", f"B={b}", f"MODELS={empty}", f"CRITERIA={empty}", "report"]


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """The same two chapters built once through the Makefile (executed by `python -m analysis execute`, numbered,
    rendered and assembled by its rules), from sources of their own (test_make_redoes_only_what_an_edit_touches
    edits them): the make command, the first build's output and its published bytes."""
    import shutil

    if shutil.which("make") is None:
        pytest.fail("GNU make not found: the build is made by make")
    tmp = tmp_path_factory.mktemp("made")
    (tmp / "empty").mkdir()
    _write_two(tmp / "chapters")
    make = _make_report(tmp / "chapters", tmp / "b", tmp / "empty")
    r = subprocess.run(make, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return SimpleNamespace(root=tmp, make=make, first=r.stdout,
                           published={n: (tmp / "b" / "report" / n).read_bytes() for n in REPORT_FILES})


def test_same_sources_give_same_bytes_end_to_end(two, made):
    """Executed, rendered and assembled twice from the same sources, once in process and once through make: the
    three published files are identical."""
    assert two.results["summary"] == {"pass": 2, "query": 0, "erratum": 1, "fail": 0}
    for name in REPORT_FILES:
        assert two.published[name] == made.published[name], name
    html = two.published["index.html"].decode()
    assert "Figure 2.1" in html and ">(1.1)<" in html  # numbers and the cross-chapter reference resolved
    ids = re.findall(r'\bid="([^"]+)"', html)
    assert len(ids) == len(set(ids))


def test_pdf_outline_page_labels_and_links(two):
    from pypdf import PdfReader

    r = PdfReader(two.report / "report.pdf")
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


def test_report_html_folds_code_pdf_has_none(two):
    """A chapter's code is in the HTML, every cell folded; the PDF has none of it; checks.xml is published with
    the report."""
    import xml.etree.ElementTree as ET

    from bs4 import BeautifulSoup
    from pypdf import PdfReader

    soup = BeautifulSoup(two.published["index.html"].decode(), "html.parser")
    cells = soup.select("section.chapter details.code-cell")
    assert len(cells) == 3 and not any(c.has_attr("open") for c in cells)  # the chapters' three code cells
    code = "".join(c.pre.get_text() for c in cells)
    assert "np.arange(5.0)" in code and 'log = CheckLog("second")' in code
    assert soup.select_one('tr#check-second\\.three a.permalink')["href"] == "#check-second.three"
    assert soup.find("nav", id="sidebar") is not None and soup.find("main") is not None
    pdf_text = "".join(p.extract_text() for p in PdfReader(two.report / "report.pdf").pages)
    assert "Second chapter" in pdf_text and "np.arange" not in pdf_text and "CheckLog" not in pdf_text
    root = ET.parse(two.report / "checks.xml").getroot()
    assert root.get("tests") == "3"
    assert [t.get("name") for t in root.iter("testcase")] == ["tiny.one", "tiny.two", "second.three"]


def test_publish_replaces_all_files_or_none(two, tmp_path, monkeypatch):
    """A build interrupted while writing the PDF leaves the previous complete set, and no temporary folder."""
    import shutil

    from analysis.pipeline import assemble as asm

    shutil.copytree(two.root / "build", tmp_path / "build")  # a build of its own: this test rewrites it
    out = tmp_path / "build"
    nbs = [out / "chapters" / nb.name for nb in two.nbs]
    report = out / "report"
    before = {n: (report / n).read_bytes() for n in REPORT_FILES}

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


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    """One chapter, executed once, whose checks carry markup in their text and non-finite values, and its report:
    the page and results.json."""
    tmp = tmp_path_factory.mktemp("hostile")
    src = tmp / "chapters" / "01_hostile.py"
    src.parent.mkdir()
    src.write_text(f'''# %% [markdown]
# # Hostile values

# %%
from analysis.base.checks import CheckLog
log = CheckLog("hostile")
log.compare("x", {("q " + NASTY + " <b>bold</b>")!r}, 1.0, 2.0, source={("s " + NASTY)!r},
          unit={("u" + NASTY)!r}, atol=1e-9, erratum={("n " + NASTY + " <b>bold</b>")!r})
log.compare("diverged", "a trim that diverged [-]", float("nan"), 1.0, source="by definition", atol=1e-9,
          erratum="the iteration diverges: no value")
log.property("unbounded", "an unbounded ratio [-]", [float("inf"), -float("inf")], True, "infinite",
             source="by definition")
log.save()
''')
    nb = tmp / "build" / "01_hostile.ipynb"
    execute_chapter(src, nb)
    assemble([nb], tmp / "report", pdf=False)  # the tests read the page and results.json
    return SimpleNamespace(page=(tmp / "report" / "index.html").read_text(),
                           results_text=(tmp / "report" / "results.json").read_text())


def test_text_from_checks_is_escaped_everywhere(hostile):
    """Quantity, source, note and unit with markup in them reach the page as text, never as markup; a check id
    with such characters is refused (it is an HTML id, a URL fragment and a PDF destination)."""
    from html.parser import HTMLParser

    from analysis.base.checks import CheckError, CheckLog

    with pytest.raises(CheckError, match="check id"):
        CheckLog("nasty").compare("x" + NASTY.replace(" ", ""), "q [-]", 1.0, 1.0, source="s", atol=1)
    page = hostile.page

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


def test_results_json_is_strict(hostile):
    """Non-finite values are written as strings; the file parses with NaN and Infinity constants refused."""
    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    results = json.loads(hostile.results_text, parse_constant=refuse)
    by_id = {c["id"]: c for c in results["checks"]}
    assert by_id["hostile.diverged"]["computed"] == "NaN"
    assert by_id["hostile.unbounded"]["computed"] == ["Infinity", "-Infinity"]


def test_cited_items_expand_ranges_and_kinds():
    from analysis.pipeline.assemble import cited_items, traceability

    assert cited_items("eqs. (3.10)-(3.12), Fig. 3.1 and Sect. 3.5 text") == [
        ("equations", "3.10"), ("equations", "3.11"), ("equations", "3.12"), ("figures", "3.1"),
        ("sections", "3.5")]
    assert cited_items("independent cross-check") == []
    rows = traceability([{"id": "a.x", "source": "eq. (3.2)", "verdict": "erratum"}],
                        {"equations": [["3.1", "one"], ["3.2", "two"]]})
    assert [r["checks"] for r in rows] == [[], ["a.x"]]
    assert rows[1]["counts"] == {"pass": 0, "query": 0, "erratum": 1, "fail": 0}


def test_a_report_without_its_pdf_holds_the_same_checks(two, tmp_path):
    """assemble(pdf=False): the page, results.json and checks.xml, no report.pdf and no PDF part, the same checks
    and no page numbers; parts rendered with their PDF are not assembled without it (nor the reverse)."""
    results = assemble(two.nbs, tmp_path / "report", pdf=False)
    assert sorted(p.name for p in (tmp_path / "report").iterdir()) == ["checks.xml", "index.html", "results.json"]
    assert not list((tmp_path / "report.parts").glob("*.pdf"))
    assert results["checks"] == two.results["checks"] and results["summary"] == two.results["summary"]
    assert all(s["page"] is None for ch in results["chapters"] for s in ch["sections"])
    assert all(s["page"] for ch in two.results["chapters"] for s in ch["sections"])
    with_pdf = sorted(Path(str(two.report) + ".parts").glob("*.part.json"))
    assert len(with_pdf) == 2
    with pytest.raises(ReportError, match="rendered with their PDF"):
        assemble(with_pdf, tmp_path / "again", pdf=False)


def test_make_redoes_only_what_an_edit_touches(made):
    """Through the Makefile: switching to a draft without the PDF (PDF=no) renders the parts again and executes
    nothing; in it, a narrative edit re-executes and re-renders that chapter alone; a change of its labels also
    re-renders the chapter that refers to them; nothing changed, nothing runs. Only the two chapters are built (no
    proof model, no model file: MODELS and CRITERIA empty)."""
    ch, b = made.root / "chapters", made.root / "b"

    def build():
        r = subprocess.run(made.make + ["PDF=no"], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        return r.stdout

    out = made.first
    assert "[tiny] executed" in out and "[second] rendered 1 PDF pages" in out
    assert sorted(p.name for p in (b / "chapters").glob("*.ipynb")) == ["01_tiny.ipynb", "02_second.ipynb"]
    assert not (b / "models").exists()  # the proof models were not exported
    out = build()  # the draft: every part rendered again without its PDF, no chapter executed, no report.pdf left
    assert "executed" not in out and "[tiny] rendered without its PDF" in out and "[second] rendered" in out
    assert sorted(p.name for p in (b / "report").iterdir()) == ["checks.xml", "index.html", "results.json"]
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
    page = (b / "report" / "index.html").read_text()
    assert "first chapter's equation <a href=\"#eq-tiny\" class=\"xref\">(1.2)</a>" in page
