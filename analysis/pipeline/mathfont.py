"""The math font of the HTML page: a subset of STIX Two Math (the font ziamath ships and draws the PDF's formulas
with; SIL Open Font License), embedded in the page as a WOFF2 data URI, so the MathML reads the same offline and
from an e-mail attachment, with no font installed.

The subset holds the characters the page's MathML uses, the mathematical italic forms a browser substitutes for
its letters in single-letter identifiers (MathML Core's ``text-transform: math-auto``), and what the font's MATH
table needs to stretch them (size variants and assembly parts of brackets, bars, radicals). It is
cached on disk beside the formula cache, keyed by its characters: the same page gives the same bytes.
"""

from __future__ import annotations

import base64
import hashlib
import html
import io
import re
from importlib import resources

__all__ = ["FONT_FAMILY", "math_chars", "subset_woff2", "font_face_css"]

FONT_FAMILY = "STIX Two Math (report subset)"
_MATH = re.compile(r"<math\b.*?</math>", re.S)
_TAG = re.compile(r"<[^>]*>")
# what a browser draws in place of a letter it sees alone in an <mi>: its mathematical italic form
_ITALIC_VARIANTS = {"\u2202": "\U0001d715", "\u03f5": "\U0001d716", "\u03d1": "\U0001d717", "\u03d5": "\U0001d719",
                    "\u03f1": "\U0001d71a", "\u03d6": "\U0001d71b", "\u0131": "\U0001d6a4", "\u0237": "\U0001d6a5"}
_ALWAYS = [" ", "\u2061", "\u2062", "\u2063", "\u2064", "\u2212"]


def _italic(c: str) -> str | None:
    o = ord(c)
    if "A" <= c <= "Z":
        return chr(0x1D434 + o - 65)
    if "a" <= c <= "z":
        return "\u210e" if c == "h" else chr(0x1D44E + o - 97)
    if "\u0391" <= c <= "\u03a9" and c != "\u03a2":
        return chr(0x1D6E2 + o - 0x391)
    if "\u03b1" <= c <= "\u03c9":
        return chr(0x1D6FC + o - 0x3B1)
    return _ITALIC_VARIANTS.get(c)


def _font_path():
    return resources.files("ziamath") / "fonts" / "STIXTwoMath-Regular.ttf"


def math_chars(page: str) -> str:
    """Every character of the text of the page's ``<math>`` elements and the italic forms a browser substitutes
    for its letters, sorted (the subset's key).

    Parameters
    ----------
    page : str
        The HTML page.

    Returns
    -------
    str
        The characters, each once, sorted; always including a few the layout needs.
    """
    chars = set(_ALWAYS)
    for m in _MATH.findall(page):
        chars.update(html.unescape(_TAG.sub("", m)))
    chars |= {_italic(c) for c in chars} - {None}
    return "".join(sorted(c for c in chars if c.isprintable() or c in "\u2061\u2062\u2063\u2064"))


def subset_woff2(chars: str, cache_dir=None) -> bytes:
    """STIX Two Math reduced to ``chars`` (and the glyphs its MATH table and layout features reach from them),
    as WOFF2; cached in ``cache_dir`` when given.

    Parameters
    ----------
    chars : str
        The characters to keep.
    cache_dir : Path, optional
        Folder of cached subsets (content-addressed by the characters); no caching without it.

    Returns
    -------
    bytes
        The WOFF2 font.
    """
    from fontTools import subset
    from fontTools.ttLib import TTFont

    key = hashlib.sha256(f"stix2math-subset-v2|{chars}".encode()).hexdigest()
    hit = cache_dir / f"{key}.woff2" if cache_dir is not None else None
    if hit is not None and hit.exists():
        return hit.read_bytes()
    opts = subset.Options()
    opts.layout_features = ["*"]  # ssty (script-size primes), flac, dtls ... and what MathML layout asks for
    opts.flavor = "woff2"
    opts.name_IDs = [0, 1, 2, 3, 4, 5, 6, 13, 14]  # keep the copyright and the licence with the font
    opts.notdef_outline = True
    with _font_path().open("rb") as fh:
        font = TTFont(io.BytesIO(fh.read()), recalcTimestamp=False)
    sub = subset.Subsetter(opts)
    sub.populate(text=chars)
    sub.subset(font)
    buf = io.BytesIO()
    font.flavor = "woff2"
    font.save(buf, reorderTables=True)
    data = buf.getvalue()
    if hit is not None:
        cache_dir.mkdir(parents=True, exist_ok=True)
        tmp = hit.with_name(hit.name + ".tmp")
        tmp.write_bytes(data)
        tmp.replace(hit)
    return data


def font_face_css(page: str, cache_dir=None) -> str:
    """CSS for the page's formulas: the embedded subset as ``@font-face`` and ``math`` set in it (falling
    back to the browser's own math font for anything outside the subset). Empty when the page has no MathML.

    Parameters
    ----------
    page : str
        The HTML page.
    cache_dir : Path, optional
        Folder of cached subsets (:func:`subset_woff2`).

    Returns
    -------
    str
        The CSS (the font as a base64 data URI), or ``""``.
    """
    if "<math" not in page:
        return ""
    data = base64.b64encode(subset_woff2(math_chars(page), cache_dir)).decode()
    return (f'@font-face {{ font-family: "{FONT_FAMILY}"; font-style: normal; font-weight: normal; '
            f'src: url(data:font/woff2;base64,{data}) format("woff2"); }}\n'
            f'math {{ font-family: "{FONT_FAMILY}", math; }}\n')
