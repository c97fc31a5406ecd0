"""What the report's HTML page is made of: bytes per component, overall and per chapter.

Usage::

    .venv/bin/python benchmarks/page_size.py [build/report/index.html] [--chapters]

Components are taken out of the page in this order, each counted once: folded code cells
(``details.code-cell``), figures (inline ``<svg>``), tables (``<table>``, with what they hold), formulas outside
tables (``<math>``), styles and the script; what remains is "text". A measurement, not a test: nothing is asserted.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

COMPONENTS = (
    ("code", re.compile(r'<details class="code-cell"[^>]*>.*?</details>|<p class="code-repeat">.*?</p>', re.S)),
    ("figures", re.compile(r"<svg\b.*?</svg>", re.S)),
    ("tables", re.compile(r"<table\b.*?</table>", re.S)),
    ("math", re.compile(r"<math\b.*?</math>", re.S)),
    ("style+script", re.compile(r"<style\b.*?</style>|<script\b.*?</script>", re.S)),
)
_CHAPTER = re.compile(r'<section class="chapter" id="chapter-([^"]+)">')


def composition(text: str) -> dict:
    """Bytes (UTF-8) per component of ``text``; ``text`` for what no component took."""
    out = {}
    for name, rx in COMPONENTS:
        out[name] = sum(len(m.group(0).encode()) for m in rx.finditer(text))
        text = rx.sub("", text)
    out["text"] = len(text.encode())
    return out


def chapters(page: str) -> list[tuple[str, str]]:
    """(chapter id, its HTML) in page order; the front matter as ``(front)``."""
    marks = list(_CHAPTER.finditer(page))
    out = [("(front)", page[:marks[0].start()] if marks else page)]
    for k, m in enumerate(marks):
        out.append((m.group(1), page[m.start():marks[k + 1].start() if k + 1 < len(marks) else len(page)]))
    return out


def _row(name: str, comp: dict) -> str:
    return f"{name:40s} {sum(comp.values()) / 1e6:7.3f} " + " ".join(f"{comp[k] / 1e6:7.3f}" for k in comp)


def main(argv: list[str]) -> int:
    args = [a for a in argv if not a.startswith("--")]
    path = Path(args[0] if args else "build/report/index.html")
    page = path.read_text()
    comp = composition(page)
    head = f"{'MB':40s} {'total':>7s} " + " ".join(f"{k[:7]:>7s}" for k in comp)
    print(f"{path}: {len(page.encode()) / 1e6:.3f} MB")
    print(head)
    print(_row("page", comp))
    if "--chapters" in argv:
        for cid, part in chapters(page):
            print(_row(cid, composition(part)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
