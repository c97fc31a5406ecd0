"""The AF25B chapter's figures: the modes on the whole s-plane and near the axis, the Mw sweep of the phugoid."""

from __future__ import annotations

from analysis.present.figures import EntrySweep, plot_modes

__all__ = ["plot_af25b_modes", "plot_phugoid_sweep"]


def plot_af25b_modes(axes, modes) -> None:
    """The modes on two s-planes: the whole plane, and ``Re`` in [-1, 0.1], ``Im`` in [-4, 4] [1/s].

    Parameters
    ----------
    axes : sequence of two matplotlib.axes.Axes
        Left the whole plane, right the enlargement (with the legend).
    modes : analysis.numerics.modes.ModalAnalysis
        The modes of eq. (3.28).
    """
    plot_modes(axes, modes)
    axes[0].set_title("all modes")
    axes[1].set_xlim(-1.0, 0.1)
    axes[1].set_ylim(-4.0, 4.0)
    axes[1].set_title("near the imaginary axis")
    axes[1].legend(loc="lower left")


def plot_phugoid_sweep(axes, sweep, reference) -> None:
    """Left the eigenvalues near the imaginary axis coloured by ``Mw``; right the phugoid's ``Re(s)`` against ``Mw``.

    Parameters
    ----------
    axes : sequence of two matplotlib.axes.Axes
        Where to draw.
    sweep : analysis.helicopter.af25bstudies.PhugoidSweep
        The sweep of entry (3,2), ``Mw`` [rad/(ft s)].
    reference : array_like
        The published eigenvalues, marked [1/s].
    """
    EntrySweep(sweep.A, sweep.entry, sweep.grid, sweep.tracks).plot_colored(
        axes[0], reference=reference, window=2.0, label="published Mw", colorbar_label="Mw [rad/(ft s)]",
        xlim=(-1.0, 0.1))
    ax = axes[1]
    ax.plot(sweep.grid, sweep.track.real, "-")
    ax.axvline(sweep.grid[sweep.k0], color="k", ls="--", lw=0.8, label="published Mw")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("Mw, entry (3,2) [rad/(ft s)]")
    ax.set_ylabel("phugoid Re(s) [1/s]")
    ax.legend()
