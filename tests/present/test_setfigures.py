"""The set chapter's figures (analysis.present.setfigures): tracks and margins drawn and labelled."""

from types import SimpleNamespace as NS

import numpy as np

from analysis.present import display
from analysis.present.setfigures import plot_margins, plot_tracks


def test_tracks_skip_a_track_without_roots_and_label_the_panels():
    path = {"speed": np.array([1.0, 2.0]), "eigenvalue": np.array([-1 + 2j, -0.5 + 2j]), "wn": np.array([2.2, 2.1]),
            "zeta": np.array([0.4, 0.2])}
    empty = {"speed": np.array([]), "eigenvalue": np.array([]), "wn": np.array([]), "zeta": np.array([])}
    tracks = [NS(name="a", path=lambda x: path), NS(name="b", path=lambda x: empty)]
    fig, axes = display.new_figure(1, 3)
    plot_tracks(axes, tracks, np.array([1.0, 2.0]))
    assert len(axes[0].get_lines()) == 1 and axes[0].get_yscale() == "log"
    assert np.allclose(axes[2].get_lines()[0].get_xdata(), [-1.0, -0.5]) and "[1/s]" in axes[2].get_xlabel()


def test_margins_break_the_line_where_a_member_has_none_and_hide_spare_axes():
    ms = NS(speeds=np.array([0.0, 10.0, 20.0]), members=[NS(label="a"), NS(label="b"), NS(label="c")])
    evaluated = {"r1": {"margin": {"a": (1.0, True), "c": (-0.5, False)}, "unit": "1/s"}}
    fig, axes = display.new_figure(1, 2, squeeze=False)
    plot_margins(axes, ms, evaluated)
    line = axes[0, 0].get_lines()[1]
    assert np.isnan(line.get_ydata()[1]) and line.get_ydata()[2] == -0.5
    assert not axes[0, 1].get_visible() and axes[0, 0].get_ylabel() == "margin [1/s]"
