"""Render one executed chapter into its cached parts: numbered HTML fragment, labels, PDF part.

Two steps, each its own make rule, so that ``make -j2`` renders chapters in parallel and an edit re-renders only
the chapter edited:

``number``
    ``build/chapters/NN_id.ipynb`` -> ``build/parts/NN_id.a.json`` (the chapter's HTML with code folded, math
    rendered to SVG, sections, figures, tables, equations numbered ``K.n``; its checks) and
    ``build/parts/NN_id.labels.json`` (every label of the chapter with its text, e.g. ``fig-x: Figure 5.2``).
    The labels file is rewritten only when its content changes, so that a narrative edit leaves the other
    chapters' parts alone.
``part``
    ``NN_id.a.json`` + the labels of the chapters -> ``NN_id.part.json`` (cross references resolved, the page
    of every anchor), ``NN_id.pdf`` (the chapter alone, pages numbered ``K-1``, ``K-2``...; every internal
    link written as a placeholder URI that :mod:`analysis.pipeline.assemble` turns into a link into the
    combined PDF) and ``NN_id.refs.d`` (a make fragment: the labels files this chapter's references used).

Usage::

    python -m analysis.pipeline.render number build/chapters/07_r50_hover.ipynb --number 5 --out build/parts
    python -m analysis.pipeline.render part build/parts/07_r50_hover.a.json --labels build/parts/*.labels.json
"""

from __future__ import annotations

import argparse
import base64
import copy
import functools
import hashlib
import html
import json
import os
import re
import sys
import time
from pathlib import Path

from analysis.base.checks import VERDICTS, CheckError, load_checks
from analysis.base.config import PDF_VARIANT
from analysis.base.resources import TEMPLATES
from analysis.pipeline.execute import chapter_id
from analysis.pipeline.slimsvg import SVG_ELEMENT
from analysis.present.page import add_permalinks, fold_code_cells, quote_code_text

__all__ = ["ReportError", "LINK_SCHEME", "render_chapter_body", "number_chapter", "render_part", "main",
           "write_if_changed", "svg_to_img", "math_to_svg", "pdf_css", "write_pdf"]

#: Internal links in a PDF part: ``href="#x"`` is written as ``rotorstab-link:x``; the assembler resolves them.
LINK_SCHEME = "rotorstab-link:"

_SKIP_MATH = {"code", "pre", "svg", "math", "style", "script", "kbd", "samp"}
_DISPLAY = re.compile(r"\$\$(.+?)\$\$", re.S)
_INLINE = re.compile(r"(?<![\\$])\$([^$]+?)(?<!\\)\$")  # may span a line break, never a "$"
_LABEL = re.compile(r"\\label\{([^}]*)\}")


class ReportError(RuntimeError):
    """The report cannot be assembled (unresolved cross reference, duplicate label, missing checks)."""


def write_if_changed(path: Path, text: str) -> bool:
    """Write ``text`` to ``path`` unless it already holds exactly that (its time stamp then stays); True if written."""
    path = Path(path)
    try:
        if path.read_text() == text:
            return False
    except OSError:
        pass
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
    return True


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


# ------------------------------------------------------------------------------------------------------- math
def _math_cache_dir() -> Path | None:
    d = os.environ.get("ROTORSTAB_MATH_CACHE")
    return Path(d) if d else None


@functools.lru_cache(maxsize=None)
def _latex_svg(tex: str, inline: bool) -> str:
    """SVG of a LaTeX formula, cached in memory and (with ``ROTORSTAB_MATH_CACHE``) on disk across builds."""
    import ziamath

    cache = _math_cache_dir()
    # glyphs as plain paths, not SVG 2 symbols: no ids (the same formula is the same picture everywhere, which the
    # PDF renderer then parses once) and no <use> indirection to draw
    ziamath.config.svg2 = False
    key = hashlib.sha256(f"{ziamath.__version__}|svg1|{inline}|{tex.strip()}".encode()).hexdigest()
    if cache is not None:
        hit = cache / f"{key}.svg"
        if hit.exists():
            return hit.read_text()
    try:
        svg = ziamath.Latex(tex.strip(), size=13 if inline else 15, inline=inline).svg()
    except Exception as exc:  # ziamath raises various errors on unsupported LaTeX
        raise ReportError(f"cannot render LaTeX {tex!r}: {exc}") from None
    if cache is not None:
        cache.mkdir(parents=True, exist_ok=True)
        _write_atomic(cache / f"{key}.svg", svg)
    return svg


_ENTITY = re.compile(r"&#x([0-9A-Fa-f]+);")
_MATHML_NS = ' xmlns="http://www.w3.org/1998/Math/MathML"'


@functools.lru_cache(maxsize=None)
def _latex_mathml(tex: str, inline: bool) -> str:
    """MathML of a LaTeX formula for the HTML page: the MathML ziamath itself draws (``ziamath.tex.tex2mml``),
    so the page's formula and the PDF's SVG are one reading of the LaTeX. Character references become the
    characters (the same text, fewer bytes); the namespace is implied in HTML."""
    from ziamath.tex import tex2mml

    try:
        mml = tex2mml(tex.strip(), inline=inline)
    except Exception as exc:  # latex2mathml raises various errors on unsupported LaTeX
        raise ReportError(f"cannot render LaTeX {tex!r}: {exc}") from None

    def char(m):
        c = chr(int(m.group(1), 16))
        return m.group(0) if c in "<>&\"'" or not c.isprintable() else c

    mml = _ENTITY.sub(char, mml.replace(_MATHML_NS, "", 1))
    for a, b in _MATHML_FIXES:
        mml = mml.replace(a, b)
    mml = _MTD_ALIGN.sub(lambda m: f'<mtd style="text-align: {m.group(1)}; padding-{_PAD[m.group(1)]}: 0">', mml)
    mml = _UNARY.sub(lambda m: f'{m.group(1)}<mo form="prefix">{m.group(2)}</mo>', mml)
    return _FUNC.sub(_func_space, mml)


# a browser implements MathML Core: no columnalign on table cells (CSS text-align instead, as TeX's aligned
# columns: right, then left, with no gap between), and no space around function names where TeX puts a thin one
# (between a function name and an ordinary symbol: "g sin θ", but "tan(θ)")
_MTD_ALIGN = re.compile(r'<mtd columnalign="(right|left|center)">')
_PAD = {"right": "right", "left": "left", "center": "left"}
_FUNC = re.compile(r"(</m(?:i|n|sub|sup|subsup|over|under)>)?(<mi>(?:sin|cos|tan|cot|sec|csc|sinh|cosh|tanh|arcsin|"
                   r"arccos|arctan|exp|log|ln|det|arg|max|min|sup|inf|lim|rank|dim|ker)</mi>)(<mo\b[^>]*>[(\[|]</mo>)?")
_THIN = '<mspace width="0.1667em"></mspace>'
# a sign right after another operator ("= −g", "(−1") is unary: no binary space (a browser would take it as infix)
_UNARY = re.compile(r"(<mo\b[^>]*>(?![)\]|}\u2016\u27e9])[^<]*</mo>)<mo>([\u2212+\u00b1])</mo>")


def _func_space(m) -> str:
    if m.group(1) is None and m.string[:m.start()].endswith(("<msup>", "<msub>", "<msubsup>", "<munder>")):
        return m.group(0)  # the base of a script (sin^2): one child, no room for a space
    return (m.group(1) + _THIN if m.group(1) else "") + m.group(2) + (m.group(3) or _THIN)


# MathML that ziamath's renderer spaces as TeX does but a browser's operator dictionary would not: function names
# written as operators (a browser puts operator space around them), the solidus and bars of |x| (spaced as infix
# operators), and the tilde of \sim written as an identifier
_MATHML_FIXES = [(f"<mo>{f}</mo>", f"<mi>{f}</mi>") for f in ("max", "min", "sup", "inf", "det", "arg", "exp", "log")] + [
    ("<mo>/</mo>", '<mo lspace="0" rspace="0">/</mo>'),
    ('<mo stretchy="false">|</mo>', '<mo stretchy="false" lspace="0" rspace="0">|</mo>'),
    ("<mi>~</mi>", "<mo>\u223c</mo>"), ("<mo>\u2202</mo>", "<mi>\u2202</mi>")]
_OPEN_BEFORE = re.compile(r"[(\[\u2018\u201c]+$")
_CLOSE_AFTER = re.compile(r"[)\].,;:!?%\u2019\u201d]+")


def render_chapter_body(nb, code: bool = True) -> str:
    """HTML of one executed notebook: markdown, outputs and (with ``code``) each code cell's source.

    The sources are folded into ``<details class="code-cell">`` by :func:`number_chapter`; the PDF part leaves
    them out (:func:`_for_pdf`).
    """
    ex = _exporter()(template_name="basic", exclude_input=not code, exclude_input_prompt=True,
                     exclude_output_prompt=True, anchor_link_text="")
    body, _ = ex.from_notebook_node(nb)
    return body


@functools.lru_cache(maxsize=1)
def _exporter():
    """nbconvert's HTML exporter without its last pass (a BeautifulSoup parse and re-serialisation of the whole
    page, to add ``tabindex`` and placeholder ``alt`` texts): the chapter is parsed once, by :func:`number_chapter`,
    and its figures carry their captions as text alternatives."""
    from nbconvert import HTMLExporter
    from nbconvert.exporters.templateexporter import TemplateExporter
    from nbconvert.filters.highlight import Highlight2HTML
    from nbconvert.filters.widgetsdatatypefilter import WidgetsDataTypeFilter

    class ChapterExporter(HTMLExporter):
        def from_notebook_node(self, nb, resources=None, **kw):
            langinfo = nb.metadata.get("language_info", {})
            lexer = langinfo.get("pygments_lexer", langinfo.get("name", None))
            self.register_filter("highlight_code", self.filters.get(
                "highlight_code", Highlight2HTML(pygments_lexer=lexer, parent=self)))
            resources = self._init_resources(resources)
            self.register_filter("filter_data_type", WidgetsDataTypeFilter(
                notebook_metadata=self._nb_metadata, parent=self, resources=resources))
            return TemplateExporter.from_notebook_node(self, nb, resources, **kw)

    return ChapterExporter


_CODE_CELL = re.compile(r'<details class="code-cell">.*?</details>', re.S)
_PERMALINK = re.compile(r'<a\b[^>]*\bclass="permalink"[^>]*>[^<]*</a>')


# a formula of the page: its wrapper (inline "math", display "eq-body") with the LaTeX source, then its MathML
_MATH_SPAN = re.compile(r'(<span class="(math|eq-body)" data-tex=(?:"([^"]*)"|\'([^\']*)\')[^>]*>)\s*<math\b.*?</math>',
                        re.S)


def math_to_svg(fragment: str) -> str:
    """The formulas of a page fragment as SVG instead of MathML (for WeasyPrint, which has no MathML): each
    drawn by ziamath from the LaTeX source its wrapper keeps in ``data-tex``."""
    def svg(m):
        tex = m.group(3) if m.group(3) is not None else m.group(4)
        return m.group(1) + _latex_svg(html.unescape(tex), m.group(2) == "math")

    return _MATH_SPAN.sub(svg, fragment)


# the page's no-break wrapper of an inline formula and the punctuation beside it (text, formula, text)
_NOBR = re.compile(r'<span class="math-nobr">([^<]*<span class="math" [^>]*>.*?</span>[^<]*)</span>', re.S)


def _for_pdf(fragment: str) -> str:
    """A chapter's HTML for print: without its folded code cells and check permalinks (the PDF has no code),
    formulas as SVG, set exactly as before the page had MathML (no no-break wrappers)."""
    return math_to_svg(_NOBR.sub(r"\1", _PERMALINK.sub("", _CODE_CELL.sub("", fragment))))


_CODE_PRE = re.compile(r'(<details class="code-cell">(?:(?!</details>).)*?<pre>)(.*?)(</pre>)', re.S)
_SPAN_TAG = re.compile(r"</?span\b[^>]*>")


def _plain_code(fragment: str) -> str:
    """The folded code cells' source without pygments' token spans: no style of the report colours them, and
    they were a third of the page (the text inside, escaped, is unchanged)."""
    return _CODE_PRE.sub(lambda m: m.group(1) + _SPAN_TAG.sub("", m.group(2)) + m.group(3), fragment)


def _math_to_mathml(soup, chap_no: int, labels: dict, chap_id: str) -> None:
    """LaTeX in the chapter's text as MathML (numbered display equations, inline formulas), each formula's
    wrapper keeping its LaTeX in ``data-tex`` (for the contents, and for the PDF's SVG: :func:`math_to_svg`).
    The SVG is drawn here too, so unsupported LaTeX stops the build at this step (it is cached on disk)."""
    from bs4 import BeautifulSoup

    inline_no = [0]
    eq_no = 0
    for node in list(soup.find_all(string=True)):
        if any(p.name in _SKIP_MATH for p in node.parents):
            continue
        if node.find_parent(class_="checks") is not None:
            continue
        text = str(node)
        if "$" not in text:
            continue
        pieces, pos = [], 0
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
                eq_no += 1
                num = f"{chap_no}.{eq_no}"
                eid = lab.group(1) if lab else f"eq-{chap_id}-{eq_no}"
                if eid in labels:
                    raise ReportError(f"chapter {chap_id}: duplicate label {eid!r}")
                labels[eid] = f"({num})"
                _latex_svg(tex, False)
                out.append(f'<span class="equation" id="{html.escape(eid)}"><span class="eq-body" '
                           f'data-tex="{html.escape(tex.strip(), quote=True)}">'
                           f'{_latex_mathml(tex, False)}</span><span class="eq-num">({num})</span></span>')
            else:
                last = 0
                for m in _INLINE.finditer(chunk):
                    before = chunk[last:m.start()]
                    # brackets and punctuation next to a formula stay on its line ("(x_0, u_0)." is not broken
                    # after the formula): a browser may break on either side of an inline <math>
                    pre = _OPEN_BEFORE.search(before)
                    pre = pre.group(0) if pre else ""
                    post = _CLOSE_AFTER.match(chunk, m.end())
                    post = post.group(0) if post else ""
                    out.append(html.escape(before[:len(before) - len(pre)]))
                    inline_no[0] += 1
                    _latex_svg(m.group(1), True)
                    tex = html.escape(m.group(1), quote=True)
                    span = f'<span class="math" data-tex="{tex}">{_latex_mathml(m.group(1), True)}</span>'
                    if pre or post:
                        span = f'<span class="math-nobr">{html.escape(pre)}{span}{html.escape(post)}</span>'
                    out.append(span)
                    last = m.end() + len(post)
                out.append(html.escape(chunk[last:]))
        node.replace_with(BeautifulSoup("".join(out), "html.parser"))


def _plain_text(el) -> str:
    """Text of an element with inline math given as its LaTeX source (for contents and labels)."""
    el = copy.copy(el)
    for m in el.find_all("span", class_="math", attrs={"data-tex": True}):
        m.replace_with(re.sub(r"[{}\\]", "", m["data-tex"]))  # A_{long} -> A_long, \theta -> theta
    return " ".join(el.get_text().split())


def _number(soup, chap_no: int, chap_id: str, labels: dict, sections: list) -> str:
    """Number headings, figures, tables and check anchors of one chapter in place; return its title.

    ``sections`` receives ``(number, title, id, level)`` of every ``##`` and ``###`` heading (the contents and
    the PDF outline).
    """
    title = None
    sec = [0, 0]
    headings = ("h1", "h2", "h3", "h4", "h5", "h6")
    for a in [a for a in soup.find_all("a", class_="anchor-link") if a.find_parent(headings) is not None]:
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
        if h.name != "h1":
            sections.append((num, text, hid, 2 if h.name == "h2" else 3))
        span = soup.new_tag("span", attrs={"class": "secnum"})
        span.string = num
        h.insert(0, span)
    if title is None:
        raise ReportError(f"chapter {chap_id}: no '#' title")
    for kind, sel, cap_tag, word in (("fig", "figure.numbered", "figcaption", "Figure"),
                                     ("tab", "table.numbered", "caption", "Table")):
        tag, cls = sel.split(".")
        for k, el in enumerate(soup.find_all(tag, class_=cls), start=1):
            num = f"{chap_no}.{k}"
            lid = el.get("id") or f"{kind}-{chap_id}-{k}"
            el["id"] = lid
            if lid in labels:
                raise ReportError(f"chapter {chap_id}: duplicate label {lid!r}")
            labels[lid] = f"{word} {num}"
            cap = el.find(cap_tag)
            if cap is not None:
                lead = soup.new_tag("span", attrs={"class": "capnum"})
                lead.string = f"{word} {num}. "
                cap.insert(0, lead)
            if kind == "fig":  # text alternative: the caption
                body = el.find(class_="fig-body")
                if body is not None and cap is not None:
                    body["role"] = "img"
                    body["aria-label"] = _plain_text(cap)
    for row in soup.find_all("tr", class_="check", id=True):
        if row["id"] in labels:
            raise ReportError(f"chapter {chap_id}: check row {row['id']!r} is shown twice with its anchor")
        labels[row["id"]] = row["id"].removeprefix("check-")
    return title


def number_chapter(notebook: Path, number: int, out_dir: Path, chapter: str | None = None) -> dict:
    """Step ``number``: write ``<stem>.a.json`` and (if changed) ``<stem>.labels.json`` in ``out_dir``.

    Parameters
    ----------
    notebook : Path
        Executed chapter (``<stem>.ipynb``, with ``<stem>.checks.json`` beside it).
    number : int
        The chapter's number in the report (its position).
    chapter : str, optional
        Chapter id; by default from the notebook's metadata, else from its file name.
    """
    import nbformat
    from bs4 import BeautifulSoup

    notebook, out_dir = Path(notebook), Path(out_dir)
    stem = notebook.name.removesuffix(".ipynb")
    try:
        data = load_checks(notebook.with_name(stem + ".checks.json"))
    except CheckError as exc:
        raise ReportError(str(exc)) from None
    nb = nbformat.read(notebook, as_version=4)
    cid = chapter or nb.metadata.get("chapter", {}).get("id") or chapter_id(Path(stem))
    soup = BeautifulSoup(render_chapter_body(nb), "html.parser")
    fold_code_cells(soup)
    labels: dict[str, str] = {}
    _math_to_mathml(soup, number, labels, cid)
    sections: list = []
    title = _number(soup, number, cid, labels, sections)
    add_permalinks(soup)
    labels[f"sec-{cid}"] = f"Chapter {number}"
    counts = {v: sum(c["verdict"] == v for c in data["checks"]) for v in VERDICTS}
    a = {"stem": stem, "id": cid, "number": number, "title": title, "notebook": notebook.name,
         "counts": counts, "n_checks": len(data["checks"]),
         "sections": [{"number": n, "title": t, "id": i, "level": lv} for n, t, i, lv in sections],
         "checks": [{**c, "chapter_number": number} for c in data["checks"]], "meta": data.get("meta") or {},
         "requirements": data.get("requirements", []),
         "sets": data.get("sets", []), "inputs": data.get("inputs", []),
         "responses": data.get("responses", []),
         "html": _plain_code(quote_code_text(str(soup)))}
    out_dir.mkdir(parents=True, exist_ok=True)
    _write_atomic(out_dir / f"{stem}.a.json", json.dumps(a, indent=0, allow_nan=False, sort_keys=True))
    write_if_changed(out_dir / f"{stem}.labels.json",
                     json.dumps({"chapter": cid, "stem": stem, "number": number, "labels": labels},
                                indent=1, sort_keys=True) + "\n")
    return a


# ------------------------------------------------------------------------------------------------ references
_EMPTY_LINK = re.compile(r'<a\b([^>]*?)\shref="#([^"]+)"([^>]*)>\s*</a>')


def _resolve(html_text: str, labels: dict) -> tuple[str, list[str]]:
    """Fill the empty links ``<a href="#x"></a>`` with the label of ``x``; return the HTML and what is missing."""
    missing = []

    def fill(m):
        before, target, after = m.group(1), html.unescape(m.group(2)), m.group(3)
        if target not in labels:
            missing.append(target)
            return m.group(0)
        attrs = before + after
        cls = "" if "class=" in attrs else ' class="xref"'
        return f'<a{before} href="#{m.group(2)}"{after}{cls}>{html.escape(labels[target])}</a>'

    return _EMPTY_LINK.sub(fill, html_text), missing


# An HTML parser lower-cases SVG's camel-case names; inside the page that is harmless (HTML restores them), but an
# SVG file read on its own is XML and case-sensitive: a symbol's "viewbox" would be ignored.
_SVG_CASE = {n.lower(): n for n in (
    "viewBox", "preserveAspectRatio", "clipPathUnits", "gradientUnits", "gradientTransform", "patternUnits",
    "patternTransform", "patternContentUnits", "markerWidth", "markerHeight", "markerUnits", "refX", "refY",
    "textLength", "lengthAdjust", "stdDeviation", "maskUnits", "maskContentUnits", "spreadMethod", "startOffset",
    "baseProfile")}
_SVG_TAGS = {n.lower(): n for n in ("clipPath", "linearGradient", "radialGradient", "textPath", "foreignObject")}
_SVG_ATTR_RE = re.compile(r"\s(" + "|".join(_SVG_CASE) + r")=")
_SVG_TAG_RE = re.compile(r"<(/?)(" + "|".join(_SVG_TAGS) + r")\b")


def _svg_case(svg: str) -> str:
    svg = _SVG_ATTR_RE.sub(lambda m: f" {_SVG_CASE[m.group(1)]}=", svg)
    return _SVG_TAG_RE.sub(lambda m: f"<{m.group(1)}{_SVG_TAGS[m.group(2)]}", svg)


_FIGURE_RE = re.compile(r"<figure\b.*?</figure>", re.S)
_CAPTION_RE = re.compile(r"<figcaption\b[^>]*>(.*?)</figcaption>", re.S)


def svg_to_img(fragment: str) -> str:
    """Inline SVG (figures, equations) as ``<img>`` with a data URI: for WeasyPrint, which then parses each
    distinct picture once and keeps its thousands of nodes out of the page's style cascade. A picture's alternative
    text (the tagged PDF's ``/Alt``, which PDF/UA requires of every figure) is its caption's text for a figure and
    its LaTeX source for an equation (kept in its wrapper's ``data-tex``)."""
    def img(m, alt=""):
        svg = _svg_case(m.group(0))
        if "xmlns=" not in svg[:200]:
            svg = svg.replace("<svg", '<svg xmlns="http://www.w3.org/2000/svg"', 1)
        data = base64.b64encode(svg.encode()).decode()
        return f'<img class="svg" alt="{html.escape(alt, quote=True)}" src="data:image/svg+xml;base64,{data}">'

    def figure(m):
        cap = _CAPTION_RE.search(m.group(0))
        text = " ".join(html.unescape(re.sub(r"<[^>]+>", " ", cap.group(1))).split()) if cap else ""
        return SVG_ELEMENT.sub(lambda s: img(s, text[:1000]), m.group(0))

    def formula(m):
        tex = html.unescape(m.group(2) if m.group(2) is not None else m.group(3))
        return m.group(1) + SVG_ELEMENT.sub(lambda e: img(e, " ".join(tex.split())[:1000]), m.group(4), count=1)

    return SVG_ELEMENT.sub(img, _FORMULA_SVG.sub(formula, _FIGURE_RE.sub(figure, fragment)))


# a formula drawn as SVG (math_to_svg): its wrapper with the LaTeX source, then the picture
_FORMULA_SVG = re.compile(r'(<span class="(?:math|eq-body)" data-tex=(?:"([^"]*)"|\'([^\']*)\')[^>]*>)\s*(<svg\b.*?</svg>)',
                          re.S)


def _pdf_links(fragment: str) -> str:
    """Internal links as placeholder URIs: the assembler points them into the combined PDF."""
    return re.sub(r'href="#([^"]+)"', lambda m: f'href="{LINK_SCHEME}{m.group(1)}"', fragment)


def pdf_css(page_prefix: str, counter_style: str = "decimal") -> str:
    """The report's CSS for one PDF part, its page numbers written ``<prefix><n>`` (e.g. ``5-12``)."""
    css = (TEMPLATES / "report.css").read_text()
    prefix = json.dumps(page_prefix)
    return css + ("\n@page { @bottom-center { content: %s counter(page, %s); } }\n" % (prefix, counter_style))


def write_pdf(page_html: str, out: Path) -> dict:
    """Render ``page_html`` with WeasyPrint into ``out``; return the page size and the page of every anchor.

    Returns
    -------
    dict
        ``pages`` (count), ``size`` ([width, height] in pt) and ``anchors`` ({id: [page index, x, y]}, positions
        in pt from the page's top left corner).
    """
    import logging

    import weasyprint

    logging.getLogger("weasyprint").setLevel(logging.ERROR)
    logging.getLogger("fontTools").setLevel(logging.ERROR)
    # fontTools stamps subset fonts with the time unless SOURCE_DATE_EPOCH is set: set for this call only (the
    # document's own date reads the user's SOURCE_DATE_EPOCH, analysis.io.document.document_date)
    given = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")
    try:
        doc = weasyprint.HTML(string=page_html, base_url=str(TEMPLATES)).render()
        anchors = {}
        for k, page in enumerate(doc.pages):
            for name, (x, y, *_rest) in page.anchors.items():
                anchors.setdefault(name, [k, round(x * 0.75, 2), round(y * 0.75, 2)])
        tmp = Path(out).with_name(Path(out).name + ".tmp")
        doc.write_pdf(tmp, pdf_variant=PDF_VARIANT)
        tmp.replace(out)
    finally:
        if given is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
    size = [round(doc.pages[0].width * 0.75, 3), round(doc.pages[0].height * 0.75, 3)] if doc.pages else [0, 0]
    return {"pages": len(doc.pages), "size": size, "anchors": dict(sorted(anchors.items()))}


def render_part(a_json: Path, labels_files: list[Path], out_dir: Path | None = None, *, pdf: bool = True) -> dict:
    """Step ``part``: resolve the chapter's cross references, write its PDF part and ``<stem>.part.json``.

    With ``pdf=False`` no PDF part is written (an HTML-only report: :func:`analysis.pipeline.assemble.assemble`);
    the part then has no pages and no anchor positions.
    """
    a_json = Path(a_json)
    out_dir = Path(out_dir) if out_dir else a_json.parent
    a = json.loads(a_json.read_text())
    stem, cid = a["stem"], a["id"]
    all_labels, owner, used = {}, {}, set()
    for lf in labels_files:
        lab = json.loads(Path(lf).read_text())
        for k, v in lab["labels"].items():
            if k in all_labels and owner[k] != lab["stem"]:
                raise ReportError(f"label {k!r} is defined in two chapters: {owner[k]} and {lab['stem']}")
            all_labels[k], owner[k] = v, lab["stem"]
    body, missing = _resolve(a["html"], all_labels)
    if missing:
        raise ReportError(f"chapter {cid}: unresolved cross references: " + ", ".join(f"#{m}" for m in missing))
    for target in re.findall(r'href="#([^"]+)"', body):
        if target in owner:
            used.add(owner[target])
    page = ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><style>"
            + pdf_css(f"{a['number']}-") + "</style></head><body>"
            + f'<section class="chapter" id="chapter-{html.escape(cid)}">' + _pdf_links(svg_to_img(_for_pdf(body)))
            + "</section></body></html>")
    pdf_file = out_dir / f"{stem}.pdf"
    layout = write_pdf(page, pdf_file) if pdf else {"pages": 0, "size": [0, 0], "anchors": {}}
    part = {**{k: v for k, v in a.items() if k != "html"}, "html": body, "pdf": pdf_file.name if pdf else None,
            **layout,
            "labels": {k: v for k, v in all_labels.items() if owner[k] == stem}}
    _write_atomic(out_dir / f"{stem}.part.json", json.dumps(part, indent=0, allow_nan=False, sort_keys=True))
    deps = " ".join(sorted(str(out_dir / f"{s}.labels.json") for s in used - {stem}))
    write_if_changed(out_dir / f"{stem}.refs.d", f"{out_dir / (stem + '.part.json')}: {deps}\n")
    return part


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="step", required=True)
    n = sub.add_parser("number", help="number one executed chapter; write its labels")
    n.add_argument("notebook", type=Path)
    n.add_argument("--number", type=int, required=True)
    n.add_argument("--out", type=Path, required=True, help="parts directory")
    p = sub.add_parser("part", help="resolve references, write the chapter's PDF part")
    p.add_argument("a_json", type=Path)
    p.add_argument("--labels", type=Path, nargs="+", required=True)
    p.add_argument("--no-pdf", dest="pdf", action="store_false",
                   help="the part without its PDF (for an HTML-only report: assemble --no-pdf)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        if args.step == "number":
            a = number_chapter(args.notebook, args.number, args.out)
            print(f"[{a['id']}] numbered as chapter {a['number']} in {time.perf_counter() - t0:.1f} s", flush=True)
        else:
            part = render_part(args.a_json, args.labels, pdf=args.pdf)
            what = f"{part['pages']} PDF pages" if args.pdf else "without its PDF"
            print(f"[{part['id']}] rendered {what} in {time.perf_counter() - t0:.1f} s", flush=True)
    except ReportError as exc:
        print(f"[render] ERROR: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
