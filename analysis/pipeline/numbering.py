"""Chapter numbers for the Makefile: each chapter's position in the report, rewritten only when it changes
(stdlib only: it runs while make reads the Makefile, before the virtual environment need exist).

Usage::

    python analysis/pipeline/numbering.py build/parts 03_trim 04_linearization ...

Writes ``<parts>/<chapter>.num`` (its position, 1-based) for each chapter whose number changed, and
``<parts>/chapters.list`` (the chapters in order) when the list changed: adding a chapter renumbers only the
chapters after it, and a removed chapter re-assembles the report without it. The chapter names are those the
Makefile built from safe file names (``modelnames.py``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["write_if_changed", "number_chapters", "main"]


def write_if_changed(path: Path, text: str) -> bool:
    """Write ``text`` to ``path`` unless the file already holds it (its time stamp then stays).

    Parameters
    ----------
    path : Path
        The file.
    text : str
        Its content.

    Returns
    -------
    bool
        Whether the file was written.
    """
    try:
        if path.read_text() == text:
            return False
    except OSError:
        pass
    path.write_text(text)
    return True


def number_chapters(parts: Path, stems: list[str]) -> list[str]:
    """Write each chapter's number and the list of chapters, where they changed.

    Parameters
    ----------
    parts : Path
        The build's parts folder (created if missing).
    stems : list of str
        The chapters in report order.

    Returns
    -------
    list of str
        The files written.
    """
    parts.mkdir(parents=True, exist_ok=True)
    written = [str(parts / f"{s}.num") for n, s in enumerate(stems, 1)
               if write_if_changed(parts / f"{s}.num", f"{n}\n")]
    if write_if_changed(parts / "chapters.list", " ".join(stems) + "\n"):
        written.append(str(parts / "chapters.list"))
    return written


def main(argv=None) -> int:
    """``numbering.py PARTS CHAPTER...``: number the chapters; print nothing (make reads no output)."""
    ap = argparse.ArgumentParser(description="write chapter numbers and the chapter list where they changed")
    ap.add_argument("parts", type=Path, help="the build's parts folder")
    ap.add_argument("stems", nargs="*", help="the chapters, in report order")
    args = ap.parse_args(sys.argv[1:] if argv is None else argv)
    number_chapters(args.parts, args.stems)
    return 0


if __name__ == "__main__":
    sys.exit(main())
