"""Every equation that a chapter exercises is cited by a check, so the traceability table shows it covered."""

import ast
from pathlib import Path

import pytest

from analysis.pipeline.assemble import cited_items

CHAPTERS = Path(__file__).resolve().parents[1] / "chapters"


def check_sources(path: Path) -> list[str]:
    """The literal ``source=`` strings of the ``log.close`` / ``log.property`` calls of a chapter."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Call) and getattr(node.func, "attr", None) in ("close", "property"):
            for kw in node.keywords:
                if kw.arg == "source" and isinstance(kw.value, ast.Constant) and isinstance(kw.value.value, str):
                    out.append(kw.value.value)
    return out


@pytest.mark.parametrize("chapter, item", [
    ("04_linearization.py", ("equations", "3.4")),     # the small-perturbation variable, x = x0 + dx
    ("05_hover_case_study.py", ("equations", "3.17")),  # the equilibrium condition, minimum-norm trim
])
def test_equation_is_cited_by_a_check(chapter, item):
    sources = check_sources(CHAPTERS / chapter)
    assert sources, chapter
    assert any(item in cited_items(s) for s in sources), f"{chapter}: no check cites {item}"


def test_small_perturbation_check_cites_eq_3_4_literally():
    src = [s for s in check_sources(CHAPTERS / "04_linearization.py") if "eq. (3.4)" in s]
    assert src and cited_items(src[0])[0] == ("equations", "3.4")
