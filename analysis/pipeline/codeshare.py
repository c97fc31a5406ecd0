"""A chapter's code share: the lines its code cells' statements span against its prose lines, measured with the AST."""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

__all__ = ["CodeShare", "code_share", "cells", "combined"]


@dataclass(frozen=True)
class CodeShare:
    """The code and prose lines of one chapter.

    Attributes
    ----------
    name : str
        The chapter's file name (``03_trim.py``).
    code : int
        Non-blank, non-comment lines spanned by the top-level statements of the code cells [lines].
    prose : int
        Non-blank lines of the markdown cells, the comment marker ``#`` stripped [lines].
    """

    name: str
    code: int
    prose: int

    @property
    def share(self) -> float:
        """``code / (code + prose)`` [-], 0 for a chapter with neither."""
        total = self.code + self.prose
        return self.code / total if total else 0.0

    def row(self) -> list:
        """``[name, code, prose, share]``: the share [-] as a fraction."""
        return [self.name, self.code, self.prose, self.share]

    def to_record(self) -> dict:
        """The fields by name and ``share`` [-]."""
        return {"name": self.name, "code": self.code, "prose": self.prose, "share": self.share}


def cells(text: str) -> list[tuple[str, list[str]]]:
    """The cells of a jupytext percent-format text: ``(kind, lines)``, kind "markdown" or "code", header dropped.

    A line starting ``# %%`` opens a cell; ``# %% [markdown]`` a prose cell. Lines before the first marker (the
    jupytext header) belong to no cell.

    Parameters
    ----------
    text : str
        The chapter's source.

    Returns
    -------
    list of (str, list of str)
        Each cell's kind and its lines, the marker line excluded.
    """
    out: list[tuple[str, list[str]]] = []
    for line in text.splitlines():
        if line.startswith("# %%"):
            out.append(("markdown" if "[markdown]" in line else "code", []))
        elif out:
            out[-1][1].append(line)
    return out


def code_share(path: str | Path) -> CodeShare:
    """Measure one chapter: code lines spanned by top-level AST statements against non-blank prose lines.

    A code line counts when a top-level statement of its cell spans it (``lineno`` to ``end_lineno``) and it is
    neither blank nor a comment; a prose line counts when something other than ``#`` and spaces is on it.

    Parameters
    ----------
    path : str or Path
        A chapter in jupytext percent format (``chapters/*.py``).

    Returns
    -------
    CodeShare
        The counts [lines] and the share [-].
    """
    path = Path(path)
    code = prose = 0
    for kind, lines in cells(path.read_text(encoding="utf-8")):
        if kind == "markdown":
            prose += sum(1 for line in lines if line.strip("# ").strip())
            continue
        spanned: set[int] = set()
        for node in ast.parse("\n".join(lines)).body:
            spanned.update(range(node.lineno, node.end_lineno + 1))
        code += sum(1 for i in spanned if lines[i - 1].strip() and not lines[i - 1].strip().startswith("#"))
    return CodeShare(path.name, code, prose)


def combined(shares: list[CodeShare], name: str = "all") -> CodeShare:
    """The chapters together: the sums of their code and prose lines [lines].

    Parameters
    ----------
    shares : list of CodeShare
        The chapters' measurements (:func:`code_share`).
    name : str
        The name of the sum.

    Returns
    -------
    CodeShare
        ``code`` and ``prose`` summed; its share is the line-weighted share [-], not the mean of the shares.
    """
    return CodeShare(name, sum(s.code for s in shares), sum(s.prose for s in shares))
