"""Display helpers (analysis.present.display): user text escaped by column name."""

from types import SimpleNamespace

import pytest

from analysis.present.display import Markup, drawn, joined, matrix_labels, table, user_text, user_text_columns


def test_user_text_columns_escape_the_named_columns_only():
    rows = [["<b>x</b>", 1.5, "$5"], ("y", 2.0, "z")]
    out = user_text_columns(rows, ["name", "value [-]", "note"], ["name", "note"])
    assert out[0] == [user_text("<b>x</b>"), 1.5, user_text("$5")] and isinstance(out[0][0], Markup)
    assert out[1][1] == 2.0 and not isinstance(out[1][1], Markup) and str(out[0][0]) == "&lt;b&gt;x&lt;/b&gt;"
    assert 'class="dollar"' in str(out[0][2])
    html = table(out, ["name", "value [-]", "note"], "tab-x", "caption")._repr_html_()
    assert "&lt;b&gt;" in html and "<b>x" not in html


def test_user_text_columns_refuse_an_unknown_column():
    with pytest.raises(ValueError):
        user_text_columns([["a"]], ["name"], ["nmae"])


def test_matrix_labels():
    m = SimpleNamespace(states=["u", "q"], state_units=["ft/s", "rad/s"], inputs=["delta"], input_units=["-"])
    assert matrix_labels(m) == (["du/dt [ft/s/s]", "dq/dt [rad/s/s]"], ["u [ft/s]", "q [rad/s]"], ["delta [-]"])


def test_drawn_calls_the_plot_on_the_new_axes():
    seen = []
    fig = drawn(lambda ax, a, b: seen.append((ax, a, b)), 1, "x")
    assert seen == [(fig.axes[0], 1, "x")]
    grid = drawn(lambda axes: seen.append(axes.shape), nrows=1, ncols=3, figsize=(7.0, 2.0))
    assert seen[-1] == (3,) and tuple(grid.get_size_inches()) == (7.0, 2.0)


def test_joined():
    assert joined([1.0, 2.5], ".2f") == "1.00, 2.50" and joined([0.012345]) == "0.01235" and joined([]) == ""
