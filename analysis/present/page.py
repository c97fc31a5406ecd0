"""Reviewer aids in the report's HTML: contents sidebar with counts, folded code cells, inline script and styles.

The behaviour lives in ``templates/report.js`` and the look in ``templates/reviewer.css``; both are inlined into
the page (no network, works from ``file://``). The page reads in full without the script: the sidebar is a plain
contents list and code cells are ``<details>`` elements, folded by default.
"""

from __future__ import annotations

import html
import re

from analysis.base.resources import TEMPLATES

__all__ = ["TEMPLATES", "VERDICT_WORDS", "assets", "sidebar_html", "fold_code_cells", "add_permalinks",
           "quote_code_text", "filter_href"]


#: How each verdict is named in counts (the word always accompanies the colour).
VERDICT_WORDS = {"pass": ("pass", "pass"), "query": ("query", "queries"), "erratum": ("erratum", "errata"),
                 "fail": ("fail", "fails")}


def assets() -> dict:
    """The inline parts: ``{"css": reviewer.css, "js": report.js}`` (text, to be placed after report.css).

    Returns
    -------
    dict of str to str
        The two files' text.

    Raises
    ------
    ValueError
        When the script contains ``</script`` (it would end the inline script).
    """
    js = (TEMPLATES / "report.js").read_text()
    if "</script" in js.lower():
        raise ValueError(f"{TEMPLATES / 'report.js'}: contains '</script', which would end the inline script")
    return {"css": (TEMPLATES / "reviewer.css").read_text(), "js": js}


def filter_href(*terms: str) -> str:
    """The URL fragment of a filtered view, e.g. ``filter_href("chapter:r50_hover", "erratum")``.

    Parameters
    ----------
    *terms : str
        Filter terms: a verdict, or ``chapter:<id>``.

    Returns
    -------
    str
        ``#filter=<term>,<term>...``.
    """
    return "#filter=" + ",".join(terms)


def _counts_html(counts: dict) -> str:
    parts = []
    for v in ("query", "erratum", "fail"):
        n = int(counts.get(v, 0))
        if n:
            one, many = VERDICT_WORDS[v]
            parts.append(f'<span class="badge badge-{v}">{n} {one if n == 1 else many}</span>')
    return f' <span class="toc-counts">{" ".join(parts)}</span>' if parts else ""


def sidebar_html(chapters: list[dict], front: list[tuple[str, str]] | None = None) -> str:
    """The contents sidebar: front-matter entries, then each chapter with its errata/fail counts and sections.

    Every text is escaped.

    Parameters
    ----------
    chapters : list of dict
        As in ``results.json``: ``number``, ``id``, ``title``, ``counts`` (per verdict) and ``sections``
        (each ``number``, ``title``, ``id``). The chapter's heading id is ``sec-<id>``.
    front : list of (id, title), optional
        Entries before the chapters (e.g. ``("validation-matrix", "Validation matrix")``).

    Returns
    -------
    str
        The ``<nav class="sidebar">`` element.
    """
    e = html.escape
    items = [f'<li><a href="#{e(i)}">{e(t)}</a></li>' for i, t in (front or [])]
    for ch in chapters:
        secs = "".join(f'<li><a href="#{e(s["id"])}">{e(str(s["number"]))} {e(s["title"])}</a></li>'
                       for s in ch.get("sections", []))
        items.append(f'<li><a href="#sec-{e(ch["id"])}">{e(str(ch["number"]))} {e(ch["title"])}</a>'
                     f'{_counts_html(ch.get("counts", {}))}' + (f"<ol>{secs}</ol>" if secs else "") + "</li>")
    return ('<nav class="sidebar" id="sidebar" aria-label="Contents"><p class="sidebar-title">Contents</p><ol>'
            + "".join(items) + "</ol></nav>")


def fold_code_cells(soup, label: str = "Code") -> int:
    """Wrap the source of every code cell of an nbconvert ``basic`` rendering in a folded ``<details>``.

    The cell's ``div.input`` becomes ``<details class="code-cell"><summary>Code</summary>...</details>``; its
    outputs stay as they are. Returns the number of cells folded.

    A code cell whose source is empty loses its source element and is not counted.

    Parameters
    ----------
    soup : bs4.BeautifulSoup
        The chapter's HTML, changed in place.
    label : str
        Text of the ``<summary>``.

    Returns
    -------
    int
        Cells folded.
    """
    n = 0
    for cell in soup.find_all("div", class_=["code_cell", "jp-CodeCell"]):
        src = cell.select_one(":scope > div.input, :scope > div.jp-Cell-inputWrapper")
        if src is None or not src.get_text().strip():
            if src is not None:
                src.decompose()
            continue
        n += 1
        details = soup.new_tag("details", attrs={"class": "code-cell"})
        summary = soup.new_tag("summary")
        summary.string = label
        src.wrap(details)
        details.insert(0, summary)
    return n


def add_permalinks(soup) -> int:
    """Give every anchored check row (``tr.check[id]``) a permalink in its first cell; return how many.

    The link is plain HTML (works without the script); ``report.js`` adds a button that copies it.

    Parameters
    ----------
    soup : bs4.BeautifulSoup
        The page, changed in place (a row that has a permalink already is left alone).

    Returns
    -------
    int
        Permalinks added.
    """
    n = 0
    for row in soup.find_all("tr", class_="check", id=True):
        cell = row.find("td")
        if cell is None or cell.find("a", class_="permalink") is not None:
            continue
        a = soup.new_tag("a", attrs={"class": "permalink", "href": f"#{row['id']}",
                                     "aria-label": f"Permalink to check {row['id'].removeprefix('check-')}"})
        a.string = "#"
        cell.append(a)
        n += 1
    return n


_CODE_BLOCK = re.compile(r'<details class="code-cell">.*?</details>', re.S)
_TAG = re.compile(r"(<[^>]*>)")


def quote_code_text(page: str) -> str:
    """Quotes in the text of folded code cells written as ``&quot;``.

    A chapter's source holds HTML of its own (``'<a href="#check-x"></a>'`` in a ``display.md`` call); shown as
    code it is text, but with bare quotes it would look like an attribute to the checks that scan the page for
    ids and links. The browser shows the same characters.

    Parameters
    ----------
    page : str
        The HTML page.

    Returns
    -------
    str
        The page with the quotes of the code cells' text (not of their tags) escaped.
    """
    def block(m):
        return "".join(part if part.startswith("<") else part.replace('"', "&quot;")
                       for part in _TAG.split(m.group(0)))

    return _CODE_BLOCK.sub(block, page)
