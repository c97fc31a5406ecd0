"""The derivatives chapter's figures (analysis.present.derivfigures): bars per component, drag damping curves."""

from types import SimpleNamespace as NS

import numpy as np

from analysis.present import display
from analysis.present.derivfigures import CONTRIBUTORS, plot_contributions, plot_drag_damping


def test_contributions_draw_a_bar_pair_per_component():
    names = {n for ns in CONTRIBUTORS.values() for n in ns}
    contrib = {c: {n: {"Mw": 1.0, "Lv": -2.0, "Nv": 3.0} for n in names} for c in ("hover", "forward")}
    fig, axes = display.new_figure(1, 3)
    plot_contributions(axes, contrib, {"Mw": "1/(m s)", "Lv": "1/(m s)", "Nv": "1/(m s)"}, 20.0)
    assert [len(a.patches) for a in axes] == [2 * len(v) for v in CONTRIBUTORS.values()]
    assert axes[1].get_xlabel() == "contribution to Lv [1/(m s)]" and axes[1].patches[0].get_width() == -2.0
    assert [t.get_text() for t in axes[0].get_legend().get_texts()] == ["hover", "20 m/s"]


def test_drag_damping_draws_the_downwash_value():
    fig, ax = display.new_figure()
    v = np.array([5.0, 4.0])
    dd = NS(V=np.array([0.0, 5.0]), total=-v, fuselage=-v, estimate=-v, downwash=-0.0375 * v)
    plot_drag_damping(ax, dd)
    assert np.array_equal(ax.get_lines()[3].get_ydata(), dd.downwash) and "[1/s]" in ax.get_ylabel()
