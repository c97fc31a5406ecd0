"""The code share of a chapter: AST-spanned code lines against prose lines."""

from analysis.pipeline.codeshare import CodeShare, cells, code_share, combined

TEXT = '''# ---
# jupyter: header
# ---

# %% [markdown]
# # A title
#
# Two lines of
# prose.

# %%
# a comment is not code
x = [1,
     2]   # one statement over two lines

y = x  # trailing comment

# %% [markdown]
# One more.
'''


def test_cells_split_on_the_percent_markers_and_drop_the_header():
    kinds = [k for k, _ in cells(TEXT)]
    assert kinds == ["markdown", "code", "markdown"]
    assert cells(TEXT)[0][1][0] == "# # A title"


def test_code_lines_are_the_statements_span_without_comments_or_blanks(tmp_path):
    p = tmp_path / "ch.py"
    p.write_text(TEXT)
    r = code_share(p)
    assert (r.code, r.prose) == (3, 4)
    assert r.share == 3 / 7
    assert r.row() == ["ch.py", 3, 4, 3 / 7] and r.to_record()["share"] == 3 / 7


def test_combined_weights_by_lines_not_by_chapter():
    a, b = CodeShare("a", 9, 1), CodeShare("b", 1, 9)
    both = combined([a, b, CodeShare("c", 0, 10)])
    assert (both.code, both.prose) == (10, 20) and both.share == 1 / 3
    assert CodeShare("empty", 0, 0).share == 0.0
