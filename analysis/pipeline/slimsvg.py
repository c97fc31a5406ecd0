"""Lighter figures for the HTML page, drawn the same: matplotlib's SVG less what nothing uses or repeats.

In each inline ``<svg>`` of the page: ids that nothing in the page refers to are dropped (matplotlib names every
group), the default font-family list of every text moves to one CSS rule (:data:`FIGURE_TEXT_CSS`, the same
list, so the same font is chosen), coordinates in the drawing attributes (``d``, ``x``, ``y``, ``transform``,
``points``) are written to 0.01 pt (a path across the figure to 0.1 pt), and the whitespace between elements and the metadata block go. Text content
(tick labels, legends) is never touched. Only the HTML page is slimmed; the PDF draws the SVG as rendered.

Repeats are written once:

- the ids a figure uses only inside itself (its markers and clip paths, named after the figure to be unique in
  the page) get short names unique in the page (``s1``, ``s2``, ...; an id a link or script outside the figure
  refers to, and the ids of :data:`KEEP_IDS`, keep their names); ``xlink:href`` is written ``href`` (SVG 2);
- a style shared by every marker of a group (matplotlib repeats it on each ``<use>``) is set once on the group
  (the properties are inherited, so each marker is drawn the same);
- a style attribute that recurs in the page's figures becomes a class with one CSS rule in the page
  (``svg .fs0 { ... }``: it outranks the figures' own ``*`` rule as the attribute did, and nothing else in the
  page's CSS styles a figure's elements); matplotlib's ``*`` rule, the same in every figure and global in an HTML
  page anyway, is kept once;
- empty elements are closed in their start tag (``<use ... />``); a group without attributes (it changes nothing
  of what it holds) is replaced by what it holds; a text's rotation by 0 degrees goes.
"""

from __future__ import annotations

import re
from collections import Counter

from analysis.present.svgids import SVG_ID

__all__ = ["MPL_FONT_FAMILY", "FIGURE_TEXT_CSS", "KEEP_IDS", "SVG_ELEMENT", "slim_svgs"]

#: matplotlib's default sans-serif list, as its SVG backend writes it in every text's style
MPL_FONT_FAMILY = ("font-family: 'DejaVu Sans', 'Bitstream Vera Sans', 'Computer Modern Sans Serif', "
                   "'Lucida Grande', 'Verdana', 'Geneva', 'Lucid', 'Arial', 'Helvetica', 'Avant Garde', sans-serif")
#: the rule that gives the slimmed texts their family back
FIGURE_TEXT_CSS = "svg text { " + MPL_FONT_FAMILY + "; }\n"

#: Ids the project gives figure elements itself (matplotlib's gid), kept although nothing in the page refers to
#: them: the requirement boundaries of analysis.present.compliance, which readers and tests find by id.
KEEP_IDS = ("req-boundary-",)
#: One inline SVG element of a page (the renderer and the slimmer find figures and formulas by it).
SVG_ELEMENT = re.compile(r"<svg\b.*?</svg>", re.S)
_ID = re.compile(r'\sid="([^"]+)"')
_REF = re.compile(r'(?:href="#|url\(#)([^")]+)')
_ATTR = re.compile(r'(\s(?:d|x|y|transform|points)=")([^"]*)(")')
_NUM = re.compile(r"(?<![\w.])(-?\d+\.\d{3,})")
_NUM_COARSE = re.compile(r"(?<![\w.])(-?\d+\.\d{2,})")
_ANY_NUM = re.compile(r"-?\d+(?:\.\d+)?")
#: a path with a coordinate beyond this [pt] (a marker is drawn around 0, a curve in the figure's frame) is written
#: to 0.1 pt
COARSE_SPAN = 20.0
_META = re.compile(r"<metadata>.*?</metadata>", re.S)
_BETWEEN = re.compile(r">[ \t]*\n\s*<")  # matplotlib's line breaks between elements (never a space in a text)
_PATH_BREAK = re.compile(r" ?\n(?=[MLCQSTAHVZmlcqstahvz])")
_NO_ROTATION = re.compile(r'\stransform="rotate\(-?0(?:\.0*)? [-\d.]+ [-\d.]+\)"')
_G_TAG = re.compile(r"<g\b[^>]*>|</g>")
_NAMES = re.compile(r'(\sid="|href="#|url\(#)([^")]+)')
_EMPTY = re.compile(r"<(use|path|rect|circle|ellipse|line|polyline|polygon|stop)\b([^>]*?)\s*></\1>")
_USE_GROUP = re.compile(r'<g((?:\s(?!style=)[\w:-]+="[^"]*")*)>((?:<use\b[^>]*/>)+)</g>')
_USE_STYLE = re.compile(r'\sstyle="([^"]*)"')
_STYLE = re.compile(r'(<(?!svg\b)\w+\b(?:(?!\sclass=)[^>])*?)\sstyle="([^"]*)"')
_MPL_STAR = '<style type="text/css">*{stroke-linejoin: round; stroke-linecap: butt}</style>'
#: properties a marker inherits from its group (and the figures' * rule does not set): only these are hoisted
_INHERITED = {"fill", "fill-opacity", "fill-rule", "stroke", "stroke-width", "stroke-opacity", "stroke-dasharray",
              "stroke-dashoffset", "stroke-miterlimit"}
_SHORT = re.compile(r"s[0-9a-f]+")
#: a style attribute recurring at least this often in the page's figures becomes a class
CLASS_MIN_COUNT = 3


def _round(m) -> str:
    return f"{float(m.group(1)):.2f}".rstrip("0").rstrip(".")


def _round_coarse(m) -> str:
    return f"{float(m.group(1)):.1f}".rstrip("0").rstrip(".")


def _coords(a) -> str:
    """A drawing attribute's numbers to 0.01 pt; a path spanning more than :data:`COARSE_SPAN` to 0.1 pt (a
    curve or a grid line across an axes: 0.1 pt is a seventh of a screen pixel; a marker's outline, a few pt
    wide, keeps its 0.01)."""
    text = _PATH_BREAK.sub(" ", a.group(2)).rstrip()
    if a.group(1) == ' d="':
        nums = [abs(float(x)) for x in _ANY_NUM.findall(text)]
        if nums and max(nums) > COARSE_SPAN:
            return a.group(1) + _NUM_COARSE.sub(_round_coarse, text) + a.group(3)
    return a.group(1) + _NUM.sub(_round, text) + a.group(3)


def _hoist(m) -> str:
    """A group of markers whose ``<use>`` elements all carry the same style: the style on the group, once."""
    uses = re.findall(r"<use\b[^>]*/>", m.group(2))
    styles = {tuple(_USE_STYLE.findall(u)) for u in uses}
    if len(styles) != 1 or len(next(iter(styles))) != 1 or len(uses) < 2:
        return m.group(0)
    (style,) = next(iter(styles))
    props = {d.split(":")[0].strip() for d in style.split(";") if d.strip()}
    if not props <= _INHERITED:
        return m.group(0)
    return (f'<g{m.group(1)} style="{style}">' + "".join(_USE_STYLE.sub("", u, count=1) for u in uses) + "</g>")


def _unwrap_plain_groups(svg: str) -> str:
    """``svg`` without its ``<g>`` elements that carry no attribute (their content stays in place)."""
    drop, stack = set(), []
    for m in _G_TAG.finditer(svg):
        if m.group(0) == "</g>":
            if stack:
                start = stack.pop()
                if start is not None:
                    drop.update((start, (m.start(), m.end())))
        else:
            stack.append((m.start(), m.end()) if m.group(0) == "<g>" else None)
    if not drop:
        return svg
    out, pos = [], 0
    for a, b in sorted(drop):
        out.append(svg[pos:a])
        pos = b
    out.append(svg[pos:])
    return "".join(out)


def slim_svgs(page: str) -> str:
    """``page`` with its inline SVGs slimmed (see the module docstring); the same page when it has none."""
    if "<svg" not in page:
        return page
    svgs = SVG_ELEMENT.findall(page)
    refs = set(_REF.findall(page))
    outside = set(_REF.findall(SVG_ELEMENT.sub("", page)))
    refs_by_svg = Counter(r for s in svgs for r in set(_REF.findall(s)))
    taken = set(SVG_ID.findall(page))
    counter = [0]

    def new_name() -> str:
        while True:
            counter[0] += 1
            name = f"s{counter[0]:x}"
            if name not in taken:
                taken.add(name)
                return name

    def slim(m) -> str:
        svg = _META.sub("", m.group(0))
        svg = _ID.sub(lambda i: i.group(0) if i.group(1) in refs or any(k in i.group(1) for k in KEEP_IDS) else "",
                      svg)
        own = set(_REF.findall(svg))
        short = {}
        for name in _ID.findall(svg):
            if (name in own and name not in outside and refs_by_svg[name] == 1
                    and not _SHORT.fullmatch(name) and not any(k in name for k in KEEP_IDS)):
                short[name] = new_name()
        if short:
            svg = _NAMES.sub(lambda n: n.group(1) + short.get(n.group(2), n.group(2)), svg)
        svg = svg.replace("xlink:href=", "href=")
        svg = svg.replace(MPL_FONT_FAMILY + "; ", "").replace("; " + MPL_FONT_FAMILY, "")
        svg = svg.replace(f' style="{MPL_FONT_FAMILY}"', "")
        svg = _ATTR.sub(_coords, svg)
        svg = _NO_ROTATION.sub("", svg)
        svg = _BETWEEN.sub("><", svg)
        svg = _EMPTY.sub(r"<\1\2/>", svg)
        return _unwrap_plain_groups(_USE_GROUP.sub(_hoist, svg))

    page = SVG_ELEMENT.sub(slim, page)
    # the figures' *-rule once (it is global in an HTML page: the same rule for every figure)
    first = page.find(_MPL_STAR)
    if first >= 0:
        cut = first + len(_MPL_STAR)
        page = page[:cut] + page[cut:].replace(_MPL_STAR, "")
    # recurring styles as classes, named in order of first appearance
    counts = Counter(st for s in SVG_ELEMENT.findall(page) for _tag, st in _STYLE.findall(s))
    classes = {}
    for s in SVG_ELEMENT.findall(page):
        for _tag, st in _STYLE.findall(s):
            if counts[st] >= CLASS_MIN_COUNT and st not in classes:
                classes[st] = f"fs{len(classes):x}"
    if not classes:
        return page
    page = SVG_ELEMENT.sub(lambda m: _STYLE.sub(lambda a: (f'{a.group(1)} class="{classes[a.group(2)]}"'
                                                    if a.group(2) in classes else a.group(0)), m.group(0)), page)
    rules = "".join(f"svg .{c} {{ {st} }}\n" for st, c in classes.items())
    css = f"<style>\n{rules}</style>"
    at = page.find("</head>")
    if at < 0:
        at = page.find("<svg")
    return page[:at] + css + page[at:]
