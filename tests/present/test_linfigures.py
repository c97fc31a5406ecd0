"""The linearization chapter's figures (analysis.present.linfigures): what each draws and its labels."""

from types import SimpleNamespace as NS

import numpy as np

from analysis.present import display
from analysis.present.linfigures import plot_key_derivatives, plot_turn_modes, plot_velocity_dominance

def test_key_derivatives_one_panel_each_in_its_unit():
    class D(dict):
        def unit(self, name):
            return "1/s"

    dsw = [D(Xu=-0.1, Zw=-1.0), D(Xu=-0.2, Zw=-1.1)]
    fig, axes = display.new_figure(1, 2, squeeze=False)
    plot_key_derivatives(axes, np.array([0.0, 10.0]), dsw, ("Xu", "Zw"))
    assert [a.get_title() for a in axes.flat] == ["Xu", "Zw"] and axes[0, 0].get_ylabel() == "[1/s]"
    assert np.allclose(axes[0, 1].get_lines()[0].get_ydata(), [-1.0, -1.1]) and "[m/s]" in axes[0, 0].get_xlabel()

def test_velocity_dominance_and_turn_modes():
    fig, ax = display.new_figure()
    plot_velocity_dominance(ax, np.array([5.0, 10.0]), np.array([0.1, 0.2]), np.array([0.3, 0.4]))
    assert ax.get_yscale() == "log" and ax.get_lines()[2].get_ydata()[0] == 0.5
    fig, ax = display.new_figure()
    plot_turn_modes(ax, NS(eigenvalues=np.array([-1 + 1j, -20.0])), NS(eigenvalues=np.array([-0.5])), 0.2)
    assert len(ax.get_lines()[0].get_xdata()) == 1                      # |lambda| >= 10 left out
    assert ax.get_legend_handles_labels()[1] == ["level flight", "turn, ψ' = 0.2 rad/s"]
