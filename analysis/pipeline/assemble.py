"""Assemble executed chapters into the report: numbered HTML, PDF and results.json with every check.

Usage::

    python -m analysis.pipeline.assemble --out build/report build/chapters/*.ipynb

The notebooks are taken in the order given (the Makefile sorts them by their number prefix). Each must have its
``<stem>.checks.json`` beside it (written by :mod:`analysis.pipeline.execute`).
"""

from __future__ import annotations

import argparse
import functools
import html
import json
import os
import platform
import re
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path

__all__ = ["ReportError", "cited_items", "traceability", "render_chapter_body", "assemble", "main"]

TEMPLATES = Path(__file__).resolve().parents[2] / "templates"
KEY_PACKAGES = ("rotorstab-report", "numpy", "scipy", "control", "matplotlib", "jinja2", "nbconvert", "nbclient",
                "jupytext", "weasyprint", "ziamath")
_SKIP_MATH = {"code", "pre", "svg", "style", "script", "kbd", "samp"}
_DISPLAY = re.compile(r"\$\$(.+?)\$\$", re.S)
_INLINE = re.compile(r"(?<![\\$])\$([^$]+?)(?<!\\)\$")  # may span a line break, never a "$"
_LABEL = re.compile(r"\\label\{([^}]*)\}")


_REF = re.compile(r"\b(eqs?|Figs?|Tables?|Sects?)\.?\s*\(?(\d+\.\d+)\)?(?:\s*[-\u2013]\s*\(?(\d+\.\d+)\)?)?")
_KIND = {"eq": "equations", "eqs": "equations", "Fig": "figures", "Figs": "figures", "Table": "tables",
         "Tables": "tables", "Sect": "sections", "Sects": "sections"}


class ReportError(RuntimeError):
    """The report cannot be assembled (unresolved cross reference, duplicate label, missing checks)."""


def _versions() -> dict:
    out = {"python": platform.python_version()}
    for name in KEY_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def _git_commit() -> str | None:
    try:
        r = subprocess.run(["git", "describe", "--always", "--dirty", "--abbrev=12"], capture_output=True,
                           text=True, timeout=10, cwd=TEMPLATES.parent)
        return r.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _source_date_epoch() -> str:
    """Time stamp for the PDF's embedded fonts: the last commit's time, so that the same sources give the same bytes."""
    try:
        r = subprocess.run(["git", "log", "-1", "--format=%ct"], capture_output=True, text=True, timeout=10,
                           cwd=TEMPLATES.parent)
        return r.stdout.strip() or "0"
    except (OSError, subprocess.SubprocessError):
        return "0"


@functools.lru_cache(maxsize=None)
def _latex_svg(tex: str, inline: bool) -> str:
    """SVG of a LaTeX formula (cached: the same symbol recurs hundreds of times in a report)."""
    import ziamath

    try:
        svg = ziamath.Latex(tex.strip(), size=13 if inline else 15, inline=inline).svg()
    except Exception as exc:  # ziamath raises various errors on unsupported LaTeX
        raise ReportError(f"cannot render LaTeX {tex!r}: {exc}") from None
    return svg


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
                         "counts": {v: sum(c["verdict"] == v for c in cites) for v in ("pass", "erratum", "fail")}})
    return rows


def render_chapter_body(nb) -> str:
    """HTML of one executed notebook: outputs and markdown, code cells hidden."""
    from nbconvert import HTMLExporter

    ex = HTMLExporter(template_name="basic", exclude_input=True, exclude_input_prompt=True,
                      exclude_output_prompt=True, anchor_link_text="")
    body, _ = ex.from_notebook_node(nb)
    return body


def _math_to_svg(soup, chap_no: int, eq_counter: list, labels: dict, chap_id: str) -> None:
    from bs4 import BeautifulSoup

    from analysis.display import prefix_svg_ids

    inline_no = [0]
    for node in list(soup.find_all(string=True)):
        if any(p.name in _SKIP_MATH for p in node.parents):
            continue
        if node.find_parent(class_="checks") is not None:
            continue
        text = str(node)
        if "$" not in text:
            continue
        pieces = []
        pos = 0
        for m in _DISPLAY.finditer(text):
            pieces.append(("text", text[pos:m.start()]))
            pieces.append(("display", m.group(1)))
            pos = m.end()
        pieces.append(("text", text[pos:]))
        out = []
        for kind, chunk in pieces:
            if kind == "display":
                lab = _LABEL.search(chunk)
                tex = _LABEL.sub("", chunk)
                eq_counter[0] += 1
                num = f"{chap_no}.{eq_counter[0]}"
                eid = lab.group(1) if lab else f"eq-{chap_id}-{eq_counter[0]}"
                if eid in labels:
                    raise ReportError(f"duplicate label {eid!r}")
                labels[eid] = f"({num})"
                svg = prefix_svg_ids(_latex_svg(tex, False), f"m{chap_id}-{len(labels)}")
                out.append(f'<span class="equation" id="{html.escape(eid)}"><span class="eq-body">'
                           f'{svg}</span><span class="eq-num">({num})</span></span>')
            else:
                last = 0
                for m in _INLINE.finditer(chunk):
                    out.append(html.escape(chunk[last:m.start()]))
                    inline_no[0] += 1
                    svg = prefix_svg_ids(_latex_svg(m.group(1), True), f"i{chap_id}-{inline_no[0]}")
                    out.append(f'<span class="math" data-tex="{html.escape(m.group(1), quote=True)}">{svg}</span>')
                    last = m.end()
                out.append(html.escape(chunk[last:]))
        node.replace_with(BeautifulSoup("".join(out), "html.parser"))


def _plain_text(el) -> str:
    """Text of an element with inline math given as its LaTeX source (for contents and labels)."""
    import copy

    el = copy.copy(el)
    for m in el.select("span.math[data-tex]"):
        m.replace_with(re.sub(r"[{}\\]", "", m["data-tex"]))  # A_{long} -> A_long, \theta -> theta
    return " ".join(el.get_text().split())


def _number(soup, chap_no: int, chap_id: str, labels: dict, sections: list | None = None) -> str:
    """Number headings, figures, tables and equations of one chapter in place; return its title.

    ``sections`` (if given) receives ``(number, title, id)`` of every ``##`` section, for the contents.
    """
    title = None
    sec = [0, 0]
    for a in soup.select("h1 a.anchor-link, h2 a.anchor-link, h3 a.anchor-link, h4 a.anchor-link, "
                         "h5 a.anchor-link, h6 a.anchor-link"):
        a.decompose()  # nbconvert's self-links; headings get the report's own ids below
    for h in soup.find_all(["h1", "h2", "h3"]):
        text = _plain_text(h)
        if h.name == "h1":
            if title is not None:
                raise ReportError(f"chapter {chap_id}: more than one '#' title ({title!r}, {text!r})")
            title = text
            num = f"{chap_no}"
            sec = [0, 0]
        elif h.name == "h2":
            sec = [sec[0] + 1, 0]
            num = f"{chap_no}.{sec[0]}"
        else:
            sec[1] += 1
            num = f"{chap_no}.{sec[0]}.{sec[1]}"
        slug = re.sub(r"[^A-Za-z0-9_.]+", "-", text).strip("-")  # ids safe in URLs, HTML and PDF
        hid = f"sec-{chap_id}-{slug}" if h.name != "h1" else f"sec-{chap_id}"
        if hid in labels:  # two sections with the same title: the number tells them apart
            hid = f"{hid}-{num}"
        h["id"] = hid
        labels[hid] = f"Section {num}" if h.name != "h1" else f"Chapter {num}"
        if h.name == "h2" and sections is not None:
            sections.append((num, text, hid))
        span = soup.new_tag("span", attrs={"class": "secnum"})
        span.string = num
        h.insert(0, span)
    if title is None:
        raise ReportError(f"chapter {chap_id}: no '#' title")
    for kind, sel, cap_tag, word in (("fig", "figure.numbered", "figcaption", "Figure"),
                                     ("tab", "table.numbered", "caption", "Table")):
        for k, el in enumerate(soup.select(sel), start=1):
            num = f"{chap_no}.{k}"
            lid = el.get("id") or f"{kind}-{chap_id}-{k}"
            if lid in labels:
                raise ReportError(f"duplicate label {lid!r} (chapter {chap_id})")
            labels[lid] = f"{word} {num}"
            cap = el.find(cap_tag)
            if cap is not None:
                lead = soup.new_tag("span", attrs={"class": "capnum"})
                lead.string = f"{word} {num}. "
                cap.insert(0, lead)
    for row in soup.select("tr.check[id]"):
        if row["id"] in labels:
            raise ReportError(f"chapter {chap_id}: check row {row['id']!r} is shown twice with its anchor")
        labels[row["id"]] = row["id"].removeprefix("check-")
    return title


def _resolve_refs(soup, labels: dict) -> list[str]:
    missing = []
    for a in soup.find_all("a", href=True):
        href = a["href"]
        if not href.startswith("#") or a.get_text().strip():
            continue
        target = href[1:]
        if target in labels:
            a.string = labels[target]
            a["class"] = a.get("class", []) + ["xref"]
        else:
            missing.append(target)
    return missing


def assemble(notebooks: list[Path], out_dir: Path) -> dict:
    """Build ``index.html``, ``report.pdf`` and ``results.json`` in ``out_dir``; return the results.

    Raises
    ------
    ReportError
        On an unresolved cross reference, a duplicate label or a missing/malformed checks file.
    """
    import jinja2
    import nbformat
    from bs4 import BeautifulSoup

    from analysis.checks import CheckError, VERDICTS, load_checks
    from analysis.pipeline.execute import chapter_id
    from analysis.data import load_toml

    out_dir.mkdir(parents=True, exist_ok=True)
    chapters, all_checks, labels = [], [], {}
    soups = []
    for k, nb_path in enumerate(notebooks, start=1):
        nb_path = Path(nb_path)
        cid = chapter_id(Path(nb_path.name.removesuffix(".ipynb")))
        try:
            data = load_checks(nb_path.with_name(nb_path.name.removesuffix(".ipynb") + ".checks.json"))
        except CheckError as exc:
            raise ReportError(str(exc)) from None
        nb = nbformat.read(nb_path, as_version=4)
        soup = BeautifulSoup(render_chapter_body(nb), "html.parser")
        eq_counter = [0]
        _math_to_svg(soup, k, eq_counter, labels, cid)
        sections = []
        title = _number(soup, k, cid, labels, sections)
        counts = {v: sum(c["verdict"] == v for c in data["checks"]) for v in VERDICTS}
        chapters.append({"number": k, "id": cid, "title": title, "counts": counts, "notebook": nb_path.name,
                         "n_checks": len(data["checks"]),
                         "sections": [{"number": n, "title": t, "id": i} for n, t, i in sections]})
        for c in data["checks"]:
            all_checks.append({**c, "chapter_number": k})
        soups.append(soup)
    missing = []
    for soup, ch in zip(soups, chapters):
        missing += [f"{ch['id']}: #{m}" for m in _resolve_refs(soup, labels)]
        ch["html"] = str(soup)
    if missing:
        raise ReportError("unresolved cross references: " + ", ".join(missing))
    unanchored = [c["id"] for c in all_checks if f"check-{c['id']}" not in labels]
    if unanchored:
        raise ReportError("checks not shown in their chapter (no log.table() or log.save() shows them): "
                          + ", ".join(unanchored))
    summary = {v: sum(c["verdict"] == v for c in all_checks) for v in VERDICTS}
    trace = traceability(all_checks, load_toml("source_chapter"))
    results = {
        "project": {"name": "rotorstab-report", "version": _versions()["rotorstab-report"],
                    "commit": _git_commit()},
        "versions": _versions(),
        "summary": summary,
        "chapters": [{k: v for k, v in ch.items() if k != "html"} for ch in chapters],
        "traceability": [{k: v for k, v in t.items()} for t in trace],
        "checks": all_checks,
    }
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=jinja2.select_autoescape(),
                             undefined=jinja2.StrictUndefined)
    css = (TEMPLATES / "report.css").read_text()
    page = env.get_template("report.html.j2").render(
        chapters=chapters, checks=all_checks, summary=summary, results=results, css=css,
        errata=[c for c in all_checks if c["verdict"] == "erratum"],
        fails=[c for c in all_checks if c["verdict"] == "fail"], verdicts=VERDICTS, trace=trace,
        uncited=[c for c in all_checks if not cited_items(c["source"])])
    ids = set(re.findall(r'\bid="([^"]+)"', page))
    dangling = sorted({h for h in re.findall(r'href="#([^"]+)"', page) if h not in ids})
    if dangling:
        raise ReportError("links to nothing in the page: " + ", ".join(dangling[:10]))
    (out_dir / "results.json").write_text(json.dumps(results, indent=1, allow_nan=True) + "\n")
    (out_dir / "index.html").write_text(page)
    import logging

    import weasyprint

    # fontTools stamps subset fonts with the current time unless SOURCE_DATE_EPOCH is set
    os.environ.setdefault("SOURCE_DATE_EPOCH", _source_date_epoch())
    logging.getLogger("weasyprint").setLevel(logging.ERROR)
    logging.getLogger("fontTools").setLevel(logging.ERROR)
    weasyprint.HTML(string=page, base_url=str(out_dir)).write_pdf(out_dir / "report.pdf")
    return results


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="output directory")
    ap.add_argument("notebooks", type=Path, nargs="+")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        results = assemble(args.notebooks, args.out)
    except ReportError as exc:
        print(f"[report] ERROR: {exc}", file=sys.stderr)
        return 1
    s = results["summary"]
    print(f"[report] assembled {len(results['chapters'])} chapters in {time.perf_counter() - t0:.1f} s: "
          f"{sum(s.values())} checks, {s['pass']} pass, {s['erratum']} erratum, {s['fail']} fail -> {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
