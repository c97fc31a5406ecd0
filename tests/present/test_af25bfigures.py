"""The AF25B chapter's figures (analysis.present.af25bfigures)."""

import numpy as np

from analysis.helicopter.af25bstudies import phugoid_sweep
from analysis.io import load_linear_model, load_toml
from analysis.numerics.modes import modal_analysis
from analysis.present import display
from analysis.present.af25bfigures import plot_af25b_modes, plot_phugoid_sweep


def _model():
    A = load_linear_model("af25b_40kt").A
    states = load_toml("af25b_40kt")["model"]["states"]
    return A, states, modal_analysis(A, states, flight="forward")


def test_modes_on_two_planes():
    A, states, modes = _model()
    fig, axes = display.new_figure(1, 2)
    plot_af25b_modes(axes, modes)
    assert axes[0].get_title() == "all modes" and axes[1].get_xlim() == (-1.0, 0.1)
    assert axes[1].get_ylim() == (-4.0, 4.0) and axes[1].get_legend() is not None
    assert len(axes[0].get_lines()) >= len(modes)


def test_phugoid_sweep_figure_draws_the_track():
    A, states, modes = _model()
    ps = phugoid_sweep(A, states, (states.index("q"), states.index("w")), modes["phugoid"].eigenvalue, n=6)
    fig, axes = display.new_figure(1, 2)
    plot_phugoid_sweep(axes, ps, modes.eigenvalues)
    line = axes[1].get_lines()[0]
    assert np.allclose(line.get_xdata(), ps.grid) and np.allclose(line.get_ydata(), ps.track.real)
    assert axes[1].get_xlabel() == "Mw, entry (3,2) [rad/(ft s)]"
    assert axes[1].get_lines()[1].get_xdata()[0] == ps.grid[ps.k0]      # the published Mw marked
