"""Unique ids for SVG pictures inlined in one HTML page (no matplotlib here: the report pipeline uses it)."""

from __future__ import annotations

import re

__all__ = ["SVG_ID", "prefix_svg_ids"]

#: An id attribute of an SVG (or any) element.
SVG_ID = re.compile(r'\bid="([^"]+)"')


def prefix_svg_ids(svg: str, prefix: str) -> str:
    """Make the ids of an SVG unique in a page: ``id="x"`` becomes ``id="<prefix>-x"``, references follow.

    Several SVGs inlined in one HTML document (figures, equations) otherwise repeat ids such as ``figure_1`` or a
    glyph's id, which is invalid HTML and lets one SVG's reference resolve into another.

    Parameters
    ----------
    svg : str
        The SVG text.
    prefix : str
        The prefix (a figure's label or an equation's key), unique in the page.

    Returns
    -------
    str
        The SVG with every ``id`` prefixed and every ``href="#..."`` and ``url(#...)`` to one of them rewritten.
    """
    ids = set(SVG_ID.findall(svg))
    if not ids:
        return svg

    def ref(m):
        name = m.group(2)
        return f"{m.group(1)}#{prefix}-{name}" if name in ids else m.group(0)

    svg = SVG_ID.sub(lambda m: f'id="{prefix}-{m.group(1)}"', svg)
    return re.sub(r'((?:href="|url\())#([^")]+)', ref, svg)
