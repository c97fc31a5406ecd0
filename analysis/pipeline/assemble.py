"""Combine the rendered chapter parts into the report: HTML, PDF and results.json, published together.

Usage::

    python -m analysis.pipeline.assemble --out build/report build/parts/*.part.json

The parts are taken in the order given (the Makefile sorts them by their number prefix); each is written by
:mod:`analysis.pipeline.render`. This last step renders only the front matter (validation matrix, errata,
traceability, contents with page numbers), joins the chapters' HTML fragments into one page and their PDF parts
into one PDF (outline, page labels ``K-n``, every internal link pointed at its target page), and writes the three
files into a temporary folder beside ``--out`` that then replaces it: an interrupted or failed build leaves the
previous complete set, never a mix.

For tests and standalone reviews, :func:`assemble` also takes executed notebooks and renders them first.
"""

from __future__ import annotations

import argparse
import html
import io
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from importlib import metadata
from pathlib import Path
from urllib.parse import unquote

from analysis.base.checks import VERDICTS
from analysis.base.resources import PACKAGE_DIR, TEMPLATES
from analysis.io import load_toml
from analysis.io.document import DOCUMENT_ENV, load_document_control
from analysis.pipeline.junit import write_checks_xml
from analysis.pipeline.manifest import report_manifest, reviewed_files
from analysis.pipeline.mathfont import font_face_css
from analysis.pipeline.pdfmeta import Attachment, attach, compact_pdf, merge_structure, pdf_info, set_xmp
from analysis.pipeline.render import (LINK_SCHEME, ReportError, _math_cache_dir, number_chapter, pdf_css, render_part,
                                      svg_to_img, write_pdf)
from analysis.pipeline.slimsvg import FIGURE_TEXT_CSS, slim_svgs
from analysis.pipeline.summary import front_matter
from analysis.present.page import assets, sidebar_html
from analysis.requirements import VERDICTS as REQ_VERDICTS

__all__ = ["ReportError", "cited_items", "traceability", "assemble", "assemble_parts", "publish", "strict_json",
           "share_repeated_code", "share_repeated_tables", "REPEAT_MIN_CHARS", "main"]

KEY_PACKAGES = ("rotorstab-report", "numpy", "scipy", "control", "matplotlib", "jinja2", "nbconvert", "nbclient",
                "jupytext", "weasyprint", "ziamath", "pypdf")

_REF = re.compile(r"\b(eqs?|Figs?|Tables?|Sects?)\.?\s*\(?(\d+\.\d+)\)?(?:\s*[-\u2013]\s*\(?(\d+\.\d+)\)?)?")
_KIND = {"eq": "equations", "eqs": "equations", "Fig": "figures", "Figs": "figures", "Table": "tables",
         "Tables": "tables", "Sect": "sections", "Sects": "sections"}


def _versions() -> dict:
    out = {"python": platform.python_version()}
    for name in KEY_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def _platform() -> dict:
    """The machine the numbers were computed on: processor architecture and the BLAS kernel OpenBLAS chose (or
    ``OPENBLAS_CORETYPE`` forced). Context for a regression, never compared: regress promises the same verdicts and
    values within tolerance on any machine."""
    import scipy.linalg  # noqa: F401 (its OpenBLAS too, as in the kernels: the list must not depend on what
    from threadpoolctl import threadpool_info  # the assembling process happened to import before)

    blas = sorted({f"{i.get('internal_api')} {i.get('version')} {i.get('architecture')}"
                   for i in threadpool_info() if i.get("user_api") == "blas"})
    return {"machine": platform.machine(), "blas": blas}


def _git_commit() -> str | None:
    try:
        r = subprocess.run(["git", "describe", "--always", "--dirty", "--abbrev=12"], capture_output=True,
                           text=True, timeout=10, cwd=PACKAGE_DIR)
        return r.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def cited_items(source: str) -> list[tuple[str, str]]:
    """Numbered items of the source chapter a check's ``source`` cites, ranges expanded.

    >>> cited_items("eqs. (3.10)-(3.12), Fig. 3.1 and Sect. 3.5 text")
    [('equations', '3.10'), ('equations', '3.11'), ('equations', '3.12'), ('figures', '3.1'), ('sections', '3.5')]
    """
    out = []
    for kind, first, last in _REF.findall(source):
        chap, a = first.split(".")
        b = last.split(".")[1] if last else a
        for n in range(int(a), int(b) + 1):
            item = (_KIND[kind], f"{chap}.{n}")
            if item not in out:
                out.append(item)
    return out


def traceability(checks: list[dict], catalogue: dict) -> list[dict]:
    """For every numbered item of the source chapter, the checks that cite it (an empty list: not covered).

    Parameters
    ----------
    checks : list of dict
        The report's checks (``source`` and ``verdict`` are used).
    catalogue : dict
        The items of the source chapter: ``sections``, ``equations``, ``figures``, ``tables``, each a list of
        ``[number, title]`` (``analysis/data/source_chapter.toml``).
    """
    rows = []
    for kind, label in (("sections", "Sect."), ("equations", "eq."), ("tables", "Table"), ("figures", "Fig.")):
        for number, title in catalogue.get(kind, []):
            cites = [c for c in checks if (kind, number) in cited_items(c["source"])]
            rows.append({"item": f"{label} {'(' + number + ')' if kind == 'equations' else number}", "title": title,
                         "checks": [c["id"] for c in cites],
                         "counts": {v: sum(c["verdict"] == v for c in cites) for v in VERDICTS}})
    return rows


def strict_json(obj) -> str:
    """``obj`` as strict JSON (RFC 8259): a non-finite float anywhere is written as the string ``"NaN"``,
    ``"Infinity"`` or ``"-Infinity"``, never as a bare constant strict parsers refuse."""
    import math

    def clean(o):
        if isinstance(o, float) and not math.isfinite(o):
            return "NaN" if math.isnan(o) else ("Infinity" if o > 0 else "-Infinity")
        if isinstance(o, dict):
            return {k: clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        return o

    return json.dumps(clean(obj), indent=1, allow_nan=False) + "\n"


# ------------------------------------------------------------------------------------------------------ PDF
def _combine_pdf(parts: list[tuple[str, Path, dict]], outline: list[dict], out: Path, title: str,
                 control: dict | None = None, attachments: list | None = None) -> None:
    """Join PDF parts into one: page labels, outline, internal links resolved, named destinations, the document
    control in the metadata, and the evidence as associated files (:func:`analysis.pipeline.pdfmeta.attach`).

    Parameters
    ----------
    parts : list of (page label prefix, pdf path, layout)
        ``layout`` as returned by :func:`analysis.pipeline.render.write_pdf` (``anchors``, ``size``, ``pages``).
    outline : list of dict
        ``title``, ``anchor``, ``level`` (1 chapter, 2 section, 3 subsection), in document order.
    """
    from pypdf import PdfReader, PdfWriter
    from pypdf.generic import ArrayObject, DictionaryObject, Fit, FloatObject, NameObject, NullObject

    w = PdfWriter()
    anchors, starts, readers = {}, [], []
    for prefix, path, layout in parts:
        start = len(w.pages)
        starts.append(start)
        readers.append(PdfReader(path))
        w.append(readers[-1], import_outline=False)
        for name, (k, x, y) in layout["anchors"].items():
            if name in anchors:
                raise ReportError(f"anchor {name!r} appears in two PDF parts")
            anchors[name] = (start + k, x, layout["size"][1] - y)
        style = "/r" if prefix == "" else "/D"
        if len(w.pages) > start:
            w.set_page_label(start, len(w.pages) - 1, style=style, prefix=prefix or None, start=1)

    def goto(name):
        k, x, top = anchors[name]
        return ArrayObject([w.pages[k].indirect_reference, NameObject("/XYZ"), FloatObject(0),
                            FloatObject(round(top, 2)), NullObject()])

    dangling = set()
    for page in w.pages:
        for ref in page.get("/Annots", []) or []:
            annot = ref.get_object()
            action = annot.get("/A")
            if action is None:
                continue
            action = action.get_object()
            uri = action.get("/URI")
            if action.get("/S") != "/URI" or not isinstance(uri, str) or not uri.startswith(LINK_SCHEME):
                continue
            target = unquote(uri[len(LINK_SCHEME):])  # WeasyPrint percent-encodes what a URI may not hold
            if target not in anchors:
                dangling.add(target)
                continue
            annot[NameObject("/A")] = DictionaryObject({NameObject("/S"): NameObject("/GoTo"),
                                                        NameObject("/D"): goto(target)})
    if dangling:
        raise ReportError("PDF links to nothing: " + ", ".join(sorted(dangling)[:10]))
    parents = {}
    for item in outline:
        k, x, top = anchors[item["anchor"]]
        parent = parents.get(item["level"] - 1) if item["level"] > 1 else None
        for deeper in [lv for lv in parents if lv >= item["level"]]:
            del parents[deeper]
        parents[item["level"]] = w.add_outline_item(title=item["title"], page_number=k, parent=parent, fit=Fit.xyz(0, top, None),
                                                    is_open=item["level"] == 1)
    _add_named_destinations(w, {name: goto(name) for name in anchors})  # report.pdf#check-r50_hover.heave_tau
    merge_structure(w, readers, starts)
    w.add_metadata(pdf_info(title, control, attachments))
    set_xmp(w, title, control)
    attach(w, attachments or [])
    w._ID = None  # no file identifier: pypdf would derive one from the time
    tmp = out.with_name(out.name + ".tmp")
    buf = io.BytesIO()
    w.write(buf)
    compact_pdf(buf.getvalue(), tmp)
    tmp.replace(out)


def _named_dest(w, name, dest_array):
    from pypdf.generic import Destination, Fit, TextStringObject

    page, _, left, top, _zoom = dest_array
    return Destination(TextStringObject(name), page, Fit.xyz(left, top, None))


def _add_named_destinations(w, dests: dict) -> None:
    """The named destinations (name -> destination array) added to the document's name tree, in one pass: the
    array pypdf's ``add_named_destination_object`` builds one name at a time, in sorted order of the new names.

    pypdf puts each name before the first name already in the array that sorts after it (scanning from the start:
    quadratic, seconds for the verification manual's thousands of anchors). The parts bring names of their own (in
    the order they came), so the new names are placed the same way in one pass: a name goes before the first old
    name greater than it, which is where the running maximum of the old names first exceeds it; the names that go
    before one old name keep their sorted order. The objects are added in the same order, so the file is the same.
    """
    import bisect
    from itertools import accumulate

    from pypdf.generic import TextStringObject

    root = w.get_named_dest_root()
    old = [(root[k], root[k + 1]) for k in range(0, len(root), 2)]
    running_max = list(accumulate((name for name, _ in old), max))
    before: dict[int, list] = {}
    for name in sorted(dests):
        dest = _named_dest(w, name, dests[name])
        ref = w._add_object(dest.dest_array)
        before.setdefault(bisect.bisect_right(running_max, name), []).append((TextStringObject(name), ref))
    merged = []
    for k, pair in enumerate(old + [None]):
        for new_name, ref in before.get(k, []):
            merged.extend([new_name, ref])
        if pair is not None:
            merged.extend(pair)
    root[:] = merged


# ------------------------------------------------------------------------------------------- repeated code
_CODE_CELL = re.compile(r'<details class="code-cell">(.*?)</details>', re.S)
#: a code cell shorter than this (its HTML, in characters) is shown again where it repeats: a link would be as long
REPEAT_MIN_CHARS = 300


def share_repeated_code(bodies: list[tuple[str, int, str]]) -> list[str]:
    """The chapters' HTML with each repeated code cell shown once: later cells with the same source become a link.

    Every model review is executed from the same chapter source, so its code cells are the same in each review
    chapter. A folded code cell (``details.code-cell``) whose HTML is identical to one shown earlier in the page
    (and at least :data:`REPEAT_MIN_CHARS` long) is replaced by a one-line link to the first one; the first one
    gets the id ``code-<chapter id>-<k>`` (``k``: its position among the chapter's code cells, from 1). Only the
    HTML page is changed (the PDF has no code).

    Parameters
    ----------
    bodies : list of (chapter id, chapter number, HTML)
        In page order.
    """
    seen: dict[str, int] = {}
    for _cid, _n, body in bodies:
        for m in _CODE_CELL.finditer(body):
            seen[m.group(1)] = seen.get(m.group(1), 0) + 1
    first: dict[str, tuple[str, int]] = {}
    out = []
    for cid, number, body in bodies:
        k = [0]

        def cell(m, cid=cid, number=number, k=k):
            k[0] += 1
            if len(m.group(0)) < REPEAT_MIN_CHARS or seen[m.group(1)] < 2:
                return m.group(0)
            if m.group(1) in first:
                target, n = first[m.group(1)]
                return (f'<p class="code-repeat"><a href="#{html.escape(target)}">Code</a>: the same as in '
                        f'Chapter {n}</p>')
            target = f"code-{cid}-{k[0]}"
            first[m.group(1)] = (target, number)
            return f'<details class="code-cell" id="{html.escape(target)}">{m.group(1)}</details>'

        out.append(_CODE_CELL.sub(cell, body))
    return out


_NUMBERED_TABLE = re.compile(r'(<table class="numbered[^"]*" id="([^"]+)"><caption>(.*?)</caption>)(<thead>.*?</tbody>)'
                             r'(</table>)', re.S)
_CELL_ID = re.compile(r'\sid="cell-id=[^"]*"')
_CAPNUM = re.compile(r'<span class="capnum">([^<]*?)\.?\s*</span>')


def share_repeated_tables(page: str, min_chars: int = REPEAT_MIN_CHARS) -> str:
    """The page with each repeated numbered table's rows shown once: a later table whose header and rows are
    identical to an earlier one's (at least ``min_chars`` long) keeps its number and caption, and its rows become
    one line that links to the first (the requirements held are the same list in every model review; two model
    files with the same matrices give the same tables). Only the HTML page; the PDF shows every table."""
    first: dict[str, tuple[str, str]] = {}

    def table(m):
        head, tid, caption, rows, end = m.groups()
        if len(rows) < min_chars:
            return m.group(0)
        if rows not in first:
            num = _CAPNUM.search(caption)
            first[rows] = (tid, num.group(1) if num else "the first")
            return m.group(0)
        target, label = first[rows]
        head = head.replace('<table class="numbered', '<table class="shared-rows numbered', 1)
        return (f'{head}<tbody><tr><td class="same-rows">The same rows as <a href="#{target}">{label}</a>.</td>'
                f'</tr></tbody>{end}')

    return _NUMBERED_TABLE.sub(table, page)


# ----------------------------------------------------------------------------------------------- publishing
def publish(out_dir: Path, write) -> None:
    """Write a set of files and replace ``out_dir`` with them as one: the previous complete set or the new one.

    ``write(tmp_dir)`` writes the files into a temporary folder beside ``out_dir``; if it raises (or the build
    is interrupted), the folder is removed and ``out_dir`` is left as it was. Otherwise the old folder is moved
    aside, the new one takes its name, and the old one is deleted.
    """
    out_dir = Path(out_dir)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.new-", dir=out_dir.parent))
    try:
        write(tmp)
        os.chmod(tmp, 0o755)
        old = None
        if out_dir.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.old-", dir=out_dir.parent))
            os.rmdir(old)
            os.rename(out_dir, old)
        os.rename(tmp, out_dir)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


#: front matters kept in the cache, the most recently written first: the report's and the verification manual's,
#: which `make -j2 report verification` assembles at the same time, and a spare
FRONT_CACHE_KEEP = 4


def _front_pdf(page_html: str, out: Path) -> tuple[dict, bool]:
    """The front matter's PDF, reused from ``$ROTORSTAB_CACHE/front`` when its HTML is unchanged (a narrative
    edit in a chapter changes no count, no check and no page number of the front matter).

    Safe with two builds at once (the report and the verification manual assemble together under ``make -j2``):
    an entry is written under a name of its own and then renamed into place, its PDF before its layout, and an
    entry that another build removes while it is read is a miss, rendered again. The :data:`FRONT_CACHE_KEEP`
    newest entries are kept.
    """
    import hashlib

    math_cache = _math_cache_dir()
    cache = math_cache.parent / "front" if math_cache is not None else None
    key = hashlib.sha256(page_html.encode()).hexdigest()
    if cache is not None:
        try:
            layout = json.loads((cache / f"{key}.json").read_text())
            shutil.copyfile(cache / f"{key}.pdf", out)
            return layout, True
        except (OSError, ValueError):
            pass  # not cached, or removed by another build meanwhile
    layout = write_pdf(page_html, out)
    if cache is not None:
        _cache_front(cache, key, out, layout)
    return layout, False


def _cache_front(cache: Path, key: str, pdf: Path, layout: dict) -> None:
    """Put one front matter into the cache (its PDF first: a layout file names a complete PDF) and drop all but
    the :data:`FRONT_CACHE_KEEP` newest. A cache that cannot be written is no cache (the build goes on)."""
    try:
        cache.mkdir(parents=True, exist_ok=True)
        for name, write in ((f"{key}.pdf", lambda t: shutil.copyfile(pdf, t)),
                            (f"{key}.json", lambda t: t.write_text(json.dumps(layout)))):
            tmp = cache / f".{name}.{os.getpid()}.tmp"
            write(tmp)
            tmp.replace(cache / name)
        entries = sorted(cache.glob("*.json"), key=lambda p: p.stat().st_mtime_ns, reverse=True)
    except OSError:
        return
    for old in entries[FRONT_CACHE_KEEP:]:
        for p in (old, old.with_suffix(".pdf")):
            p.unlink(missing_ok=True)


# ------------------------------------------------------------------------------------------------- assembly
def _math_font_css(parts: list[dict]) -> str:
    """The HTML page's embedded math font (a subset for the chapters' MathML), cached beside the formulas."""
    cache = _math_cache_dir()
    return font_face_css("".join(p["html"] for p in parts), cache.parent / "font" if cache is not None else None)


def _env():
    import jinja2

    # autoescape for every template: text from checks, data files and model files is user input
    return jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=True,
                              undefined=jinja2.StrictUndefined, keep_trailing_newline=True)


def _log(msg: str, t0: float) -> None:
    print(f"[report] {msg} ({time.perf_counter() - t0:.1f} s)", flush=True)


def assemble_parts(part_files: list[Path], out_dir: Path, *, title: str | None = None,
                   catalogue: str = "source_chapter", verbose: bool = False, document: str = "report",
                   control: dict | None = None, pdf: bool = True) -> dict:
    """Build ``index.html``, ``report.pdf`` and ``results.json`` in ``out_dir`` from rendered parts.

    With ``pdf=False`` (parts rendered without their PDF), no ``report.pdf``: the page, ``results.json`` and
    ``checks.xml`` alone.

    ``document`` is ``"report"`` (the validation report, or a standalone review) or ``"verification"`` (the
    verification manual: its title page says so). ``control`` is the document control
    (:func:`analysis.io.document.document_control`); by default a standalone review's model file's ``[document]``,
    else the file ``$ROTORSTAB_DOCUMENT`` names (none when unset).

    Raises
    ------
    ReportError
        On a duplicate label, a check not shown with its anchor, or a link to nothing.
    """
    t0 = time.perf_counter()
    parts = [json.loads(Path(p).read_text()) for p in part_files]
    part_dirs = [Path(p).parent for p in part_files]
    labels, all_checks = {}, []
    for p in parts:
        for k, v in p["labels"].items():
            if k in labels:
                raise ReportError(f"label {k!r} is defined in two chapters")
            labels[k] = v
        all_checks += p["checks"]
    unanchored = [c["id"] for c in all_checks if f"check-{c['id']}" not in labels]
    if unanchored:
        raise ReportError("checks not shown in their chapter (no log.table() or log.save() shows them): "
                          + ", ".join(unanchored))
    chapters = [{**{k: p[k] for k in ("number", "id", "title", "counts", "notebook", "n_checks", "sections")},
                 "meta": p.get("meta") or {}} for p in parts]
    for ch, p in zip(chapters, parts):
        ch["first_page"] = f"{p['number']}-1"
        for s in ch["sections"]:  # its PDF page (none without a PDF)
            k = p["anchors"].get(s["id"], [0])[0]
            s["page"] = f"{p['number']}-{k + 1}" if p.get("pdf") else None
    summary = {v: sum(c["verdict"] == v for c in all_checks) for v in VERDICTS}
    # requirement rows (analysis.requirements): findings about the aircraft, counted beside the checks, not in
    # them
    all_reqs = [r for p in parts for r in p.get("requirements", [])]
    for ch, p in zip(chapters, parts):
        ch["requirements"] = {v: sum(r["verdict"] == v for r in p.get("requirements", [])) for v in REQ_VERDICTS}
    req_summary = {v: sum(r["verdict"] == v for r in all_reqs) for v in REQ_VERDICTS}
    source_doc = load_toml(catalogue)
    trace = traceability(all_checks, source_doc)
    if document not in ("report", "verification"):
        raise ReportError(f"document must be 'report' or 'verification', not {document!r}")
    front = front_matter(chapters, all_checks, trace, source_doc, title, document)
    if control is None:  # a standalone review: its model file's [document]; a report: $ROTORSTAB_DOCUMENT's
        metas = [ch.get("meta") or {} for ch in chapters]
        control = (metas[0].get("document_control") if front["doc"]["kind"] == "review" and len(metas) == 1
                   else load_document_control(os.environ.get(DOCUMENT_ENV)))
    front["doc"]["control"] = control
    versions = _versions()
    results = {
        "project": {"name": "rotorstab-report", "version": versions["rotorstab-report"], "commit": _git_commit()},
        "versions": versions,
        "platform": _platform(),
        "summary": summary,
        "document": {**{k: front["doc"][k] for k in ("kind", "title", "subtitle")}, "control": control},
        "chapters": [{k: v for k, v in ch.items() if k not in ("first_page", "meta")} for ch in chapters],
        "traceability": trace,
        "file_traceability": front["file_trace"],
        "checks": all_checks,
        "requirements_summary": req_summary,
        "requirements": all_reqs,
        "sets": [st for p in parts for st in p.get("sets", [])],
        "manifest": report_manifest(parts),
        "responses": [r for p in parts for r in p.get("responses", [])],
    }
    env = _env()
    css = (TEMPLATES / "report.css").read_text()
    common = dict(chapters=chapters, checks=all_checks, summary=summary, results=results, verdicts=VERDICTS,
                  trace=trace, errata=[c for c in all_checks if c["verdict"] == "erratum"],
                  fails=[c for c in all_checks if c["verdict"] == "fail"],
                  queries=[c for c in all_checks if c["verdict"] == "query"],
                  uncited=[c for c in all_checks if not cited_items(c["source"])],
                  title=front["doc"]["title"], front=front, req_verdicts=REQ_VERDICTS,
                  req_summary=req_summary, req_findings=[r for r in all_reqs if r["verdict"] == "does not meet"])
    from markupsafe import Markup

    extra = assets()
    extra["mathfont"] = _math_font_css(parts) + FIGURE_TEXT_CSS
    page = env.get_template("report.html.j2").render(
        **common, css=Markup(css), mode="html",
        bodies=[Markup(b) for b in share_repeated_code([(p["id"], p["number"], p["html"]) for p in parts])],
        sidebar=Markup(sidebar_html(chapters, [("summary", "Summary"), ("validation-matrix", "Validation matrix"),
                                               ("errata-list", "Errata")])),
        reviewer={"css": Markup(extra["css"]), "js": Markup(extra["js"]), "mathfont": Markup(extra["mathfont"])})
    page = slim_svgs(page)  # the HTML's figures without unused ids and repeated font lists (the PDF keeps them)
    # a text cell's class (no style sets it: left is the default), repeated tables' rows once, nbconvert's cell ids
    # (nothing links to them)
    page = _CELL_ID.sub("", share_repeated_tables(page.replace('<td class="txt">', "<td>")))
    ids = set(re.findall(r'\bid="([^"]+)"', page))
    dupes = len(re.findall(r'\bid="([^"]+)"', page)) - len(ids)
    if dupes:
        raise ReportError(f"{dupes} ids repeat in the page")
    dangling = sorted({html.unescape(h) for h in re.findall(r'href="#([^"]+)"', page)} - {html.unescape(i) for i in ids})
    if dangling:
        raise ReportError("links to nothing in the page: " + ", ".join(dangling[:10]))
    if verbose:
        _log(f"HTML page of {len(parts)} chapters, {len(page) / 1e6:.1f} MB", t0)

    if not pdf and any(p.get("pdf") for p in parts) or pdf and not all(p.get("pdf") for p in parts):
        raise ReportError("the parts were rendered " + ("with" if not pdf else "without") + " their PDF: render them "
                          "again " + ("without" if not pdf else "with") + " it")

    def write_html_only(tmp: Path) -> None:
        (tmp / "results.json").write_text(strict_json(results))
        write_checks_xml(results, tmp / "checks.xml")
        (tmp / "index.html").write_text(page)
        for hook in _EXTRA_OUTPUTS:
            hook(results, tmp)

    def write(tmp: Path) -> None:
        front_html = env.get_template("report.html.j2").render(
            **common, css=Markup(pdf_css("", "lower-roman")), mode="pdf", bodies=[], sidebar="", reviewer={})
        front_html = re.sub(r'href="#([^"]+)"', lambda m: f'href="{LINK_SCHEME}{m.group(1)}"',
                            svg_to_img(front_html))
        front_pdf = tmp / "front.pdf"
        front, cached = _front_pdf(front_html, front_pdf)
        if verbose:
            _log(f"front matter: {front['pages']} PDF pages{' (unchanged: cached)' if cached else ''}", t0)
        outline = [{"title": "Summary", "anchor": "summary", "level": 1},
                   {"title": "Validation matrix", "anchor": "validation-matrix", "level": 1}]
        for ch in chapters:
            outline.append({"title": f"{ch['number']} {ch['title']}", "anchor": f"sec-{ch['id']}", "level": 1})
            outline += [{"title": f"{s['number']} {s['title']}", "anchor": s["id"], "level": s.get("level", 2)}
                        for s in ch["sections"]]
        pdf_parts = [("", front_pdf, front)] + [(f"{p['number']}-", d / p["pdf"], p)
                                                 for p, d in zip(parts, part_dirs)]
        # the evidence the PDF carries: results.json, checks.xml and the reviewed files, byte for byte
        (tmp / "results.json").write_text(strict_json(results))
        write_checks_xml(results, tmp / "checks.xml")  # JUnit XML for CI dashboards, published with the rest
        evidence = [Attachment("results.json", (tmp / "results.json").read_bytes(), "application/json",
                               "Every check and requirement row of this document, machine-readable", "Data"),
                    Attachment("checks.xml", (tmp / "checks.xml").read_bytes(), "application/xml",
                               "The checks as JUnit XML", "Data")]
        evidence += [Attachment(f"inputs/{name}", data, "application/toml" if name.endswith(".toml") else
                                "application/octet-stream", f"{role} reviewed by this document", "Source")
                     for role, name, data in reviewed_files(parts)]
        _combine_pdf(pdf_parts, outline, tmp / "report.pdf", common["title"], control, evidence)
        front_pdf.unlink()
        if verbose:
            _log(f"PDF of {sum(x[2]['pages'] for x in pdf_parts)} pages combined", t0)
        (tmp / "index.html").write_text(page)
        for hook in _EXTRA_OUTPUTS:
            hook(results, tmp)

    publish(out_dir, write if pdf else write_html_only)
    if verbose:
        _log(f"published {out_dir}/ (index.html, {'report.pdf, ' if pdf else ''}results.json, checks.xml)", t0)
    return results


#: Functions ``f(results, folder)`` that write further files beside the report (before it is published).
_EXTRA_OUTPUTS: list = []


def assemble(inputs: list[Path], out_dir: Path, *, pdf: bool = True, **kwargs) -> dict:
    """Report from executed notebooks (rendered here, numbered by position) or from rendered parts.

    Executed notebooks are numbered and rendered in a folder ``<out_dir>.parts`` beside ``out_dir``. With
    ``pdf=False`` the report is the HTML page, ``results.json`` and ``checks.xml`` alone (no PDF is rendered: a
    quicker look, or a test that reads only the page); the filed document is the one with its PDF.
    """
    inputs = [Path(p) for p in inputs]
    if all(p.name.endswith(".part.json") for p in inputs):
        return assemble_parts(inputs, out_dir, pdf=pdf, **kwargs)
    parts_dir = Path(str(out_dir) + ".parts")
    stems = []
    for k, nb in enumerate(inputs, start=1):
        a = number_chapter(nb, k, parts_dir)
        stems.append(a["stem"])
    labels = [parts_dir / f"{s}.labels.json" for s in stems]
    parts = [parts_dir / f"{s}.part.json" for s in stems]
    for s in stems:
        render_part(parts_dir / f"{s}.a.json", labels, pdf=pdf)
    return assemble_parts(parts, out_dir, pdf=pdf, **kwargs)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="output directory")
    ap.add_argument("--title", default=None, help="report title")
    ap.add_argument("--document", choices=("report", "verification"), default="report",
                    help="the validation report (default) or the tool's verification manual")
    ap.add_argument("--no-pdf", dest="pdf", action="store_false",
                    help="the HTML page, results.json and checks.xml only (executed notebooks rendered without PDF "
                         "parts): a quicker look, not the filed document")
    ap.add_argument("inputs", type=Path, nargs="+", help="rendered parts (*.part.json) or executed notebooks")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        results = assemble(args.inputs, args.out, title=args.title, verbose=True, document=args.document,
                           pdf=args.pdf)
    except ReportError as exc:
        print(f"[report] ERROR: {exc}", file=sys.stderr)
        return 1
    s = results["summary"]
    print(f"[report] assembled {len(results['chapters'])} chapters in {time.perf_counter() - t0:.1f} s: "
          f"{sum(s.values())} checks, {s['pass']} pass, {s['query']} query, {s['erratum']} erratum, {s['fail']} fail "
          f"-> {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
