"""The chapters read: each chapter's code share (analysis.pipeline.codeshare) stays at or below its ceiling.

The ceilings are the shares measured when they were last lowered (issue 27, item 5: the goal is at most half);
a chapter that gains code without prose fails here, a chapter that sheds code lowers its ceiling.
"""

from pathlib import Path

import pytest

from analysis.pipeline.codeshare import code_share, combined

CHAPTERS = Path(__file__).resolve().parents[2] / "chapters"

#: Code share ceiling per chapter [-], and of all chapters together.
CEILING = {
    "03_trim.py": 0.74,
    "04_linearization.py": 0.73,
    "05_hover_case_study.py": 0.72,
    "06_derivatives.py": 0.69,
    "07_r50_hover.py": 0.70,
    "08_af25b_40kt.py": 0.66,
    "model_review.py": 0.38,  # (0.72 until its display code moved to analysis.present.reviewsections)
    "set_review.py": 0.54,  # (0.77 until its display code moved to analysis.present.setsections)
    "all": 0.69,
}


def _shares():
    shares = [code_share(p) for p in sorted(CHAPTERS.glob("*.py"))]
    return shares + [combined(shares)]


def test_every_chapter_has_a_ceiling():
    assert sorted(CEILING) == sorted(s.name for s in _shares())


@pytest.mark.parametrize("share", _shares(), ids=lambda s: s.name)
def test_code_share_at_most_its_ceiling(share):
    print(f"{share.name:28s} code {share.code:4d} prose {share.prose:4d} share {share.share:.0%}")
    assert round(share.share, 2) <= CEILING[share.name], share.to_record()
