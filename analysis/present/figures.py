"""Mode and sweep figures: result objects with a ``.plot()``, and the plotting functions they call (no physics here)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.units import KNOT
from analysis.numerics.matrixstudy import column_of, name_branches, with_entries
from analysis.numerics.modes import track_eigenvalues
from analysis.present import display

__all__ = ["EntrySweep", "TrackedModes", "plot_locus", "plot_colored_locus", "plot_branches", "plot_modes",
           "rpm_axis", "near_axis_limit", "plot_level_sweep"]


@dataclass
class EntrySweep:
    """Eigenvalues of a state matrix tracked while one entry varies over a grid (a root locus in that entry).

    Attributes
    ----------
    A : numpy.ndarray
        The matrix the sweep starts from [unit of each entry].
    entry : tuple
        0-based (row, column) of the entry varied [-].
    grid : numpy.ndarray
        Values of the entry, one per step [unit of the entry].
    tracks : numpy.ndarray
        Eigenvalues, one row per step, each column one continuous branch [1/s].
    """

    A: np.ndarray
    entry: tuple
    grid: np.ndarray
    tracks: np.ndarray

    @classmethod
    def run(cls, A, entry: tuple, grid) -> "EntrySweep":
        """Track the eigenvalues of ``A`` with ``entry`` set to each value of ``grid``.

        Parameters
        ----------
        A : array_like
            State matrix [unit of each entry].
        entry : tuple
            0-based (row, column) of the entry varied [-].
        grid : array_like
            Values of the entry [unit of the entry].

        Returns
        -------
        EntrySweep
            The sweep (:func:`analysis.numerics.modes.track_eigenvalues` matches each step's eigenvalues to the previous).
        """
        A = np.asarray(A)
        grid = np.asarray(grid)
        tracks = track_eigenvalues(with_entries(A, {entry: x}) for x in grid)
        return cls(A=A, entry=tuple(entry), grid=grid, tracks=tracks)

    def matrix(self, x: float) -> np.ndarray:
        """The matrix at one value of the entry.

        Parameters
        ----------
        x : float
            The entry's value [unit of the entry].

        Returns
        -------
        numpy.ndarray
            A new matrix, ``A`` with the entry set to ``x``.
        """
        return with_entries(self.A, {self.entry: x})

    def column_of(self, k: int, s: complex) -> int:
        """The branch that holds an eigenvalue at one step.

        Parameters
        ----------
        k : int
            Step of the sweep [-].
        s : complex
            The eigenvalue [1/s].

        Returns
        -------
        int
            Column of :attr:`tracks` nearest to ``s`` at step ``k`` [-].
        """
        return column_of(self.tracks, k, s)

    def plot(self, ax, *, start_label: str | None = None, end_label: str | None = None) -> None:
        """Each branch as a line, the first and last steps marked, on an s-plane (:func:`plot_locus`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes
            Where to draw.
        start_label, end_label : str, optional
            Legend entries of the first and last steps' markers.
        """
        plot_locus(ax, self.tracks, start_label=start_label, end_label=end_label)

    def plot_colored(self, ax, *, reference=None, window: float = 2.0, label: str = "", colorbar_label: str = "",
                     xlim: tuple | None = None):
        """The branches near the imaginary axis coloured by the entry's value (:func:`plot_colored_locus`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes
            Where to draw.
        reference : array_like, optional
            Eigenvalues marked with crosses (e.g. those of the published matrix) [1/s].
        window : float
            Branches and reference eigenvalues with ``|Re| < window`` are drawn [1/s].
        label : str
            Legend entry of the reference eigenvalues.
        colorbar_label : str
            Label of the colour bar (the entry and its unit).
        xlim : tuple, optional
            Limits of the real axis [1/s].

        Returns
        -------
        matplotlib.colorbar.Colorbar or None
            The colour bar, if any branch was drawn.
        """
        return plot_colored_locus(ax, self.tracks, self.grid, reference=reference, window=window, label=label,
                                  colorbar_label=colorbar_label, xlim=xlim)


@dataclass
class TrackedModes:
    """Eigenvalues tracked along a sequence of state matrices (e.g. a speed sweep), each branch named.

    Attributes
    ----------
    tracks : numpy.ndarray
        Eigenvalues, one row per matrix, each column one continuous branch [1/s].
    names : list of str
        The mode name each branch has at most steps (:func:`analysis.numerics.matrixstudy.name_branches`).
    """

    tracks: np.ndarray
    names: list

    @classmethod
    def run(cls, matrices: Sequence, states: Sequence[str], signatures: dict | None = None,
            flights: Sequence | None = None) -> "TrackedModes":
        """Track and name the eigenvalues of a sequence of state matrices.

        Parameters
        ----------
        matrices : sequence of array_like
            The state matrices, in sweep order [unit of each entry].
        states : sequence of str
            State names [-].
        signatures : dict, optional
            Mode signatures (:func:`analysis.numerics.modes.modal_analysis`).
        flights : sequence of {"hover", "forward"}, optional
            The flight regime of each matrix (:func:`analysis.numerics.matrixstudy.name_branches`).

        Returns
        -------
        TrackedModes
            The tracked, named branches.
        """
        matrices = list(matrices)
        tracks = track_eigenvalues(matrices)
        return cls(tracks=tracks, names=name_branches(tracks, matrices, states, signatures, flights))

    def plot(self, axes, fast: float = -10.0) -> None:
        """The branches on two s-planes, the fast ones (``max Re < fast`` [1/s]) on the second (:func:`plot_branches`).

        Parameters
        ----------
        axes : sequence of matplotlib.axes.Axes
            Two axes: slow branches, fast branches.
        fast : float
            Real part below which a whole branch counts as fast [1/s].
        """
        plot_branches(axes, self.tracks, self.names, fast=fast)


def plot_locus(ax, tracks, *, start_label: str | None = None, end_label: str | None = None) -> None:
    """Tracked eigenvalues as lines, first step a hollow square, last a triangle, on a labelled s-plane.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    tracks : numpy.ndarray
        Eigenvalues, one row per step [1/s].
    start_label, end_label : str, optional
        Legend entries of the first and last steps.
    """
    for k in range(tracks.shape[1]):
        ax.plot(tracks[:, k].real, tracks[:, k].imag, "-", lw=1.2)
    ax.plot(tracks[0].real, tracks[0].imag, "ks", mfc="none", label=start_label)
    ax.plot(tracks[-1].real, tracks[-1].imag, "k^", label=end_label)
    display.s_plane(ax)


def plot_colored_locus(ax, tracks, grid, *, reference=None, window: float = 2.0, label: str = "",
                       colorbar_label: str = "", xlim: tuple | None = None):
    """Tracked eigenvalues near the imaginary axis, each step's point coloured by the swept value.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    tracks : numpy.ndarray
        Eigenvalues, one row per step [1/s].
    grid : numpy.ndarray
        The swept value at each step [its unit].
    reference : array_like, optional
        Eigenvalues marked with black crosses [1/s].
    window : float
        Only branches (and reference eigenvalues) with ``|Re| < window`` throughout are drawn [1/s].
    label : str
        Legend entry of the reference eigenvalues.
    colorbar_label : str
        Label of the colour bar.
    xlim : tuple, optional
        Limits of the real axis [1/s].

    Returns
    -------
    matplotlib.colorbar.Colorbar or None
        The colour bar, if any branch was drawn.
    """
    sc = None
    for j in range(tracks.shape[1]):
        if np.all(np.abs(tracks[:, j].real) < window):
            ax.plot(tracks[:, j].real, tracks[:, j].imag, "-", color="0.6", lw=0.8)
            sc = ax.scatter(tracks[:, j].real, tracks[:, j].imag, c=grid, s=6, cmap="viridis")
    if reference is not None:
        lam = np.asarray(reference)
        near = np.abs(lam.real) < window
        ax.plot(lam.real[near], lam.imag[near], "kx", ms=7, label=label)
    display.s_plane(ax, legend=False)
    if xlim is not None:
        ax.set_xlim(*xlim)
    ax.legend(loc="lower left")
    return ax.figure.colorbar(sc, ax=ax, label=colorbar_label) if sc is not None else None


def plot_branches(axes, tracks, names: Sequence[str], fast: float = -10.0) -> None:
    """Named eigenvalue branches, one colour per name, circle at the first step and square at the last.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Two axes: the slow branches and those whose real part stays below ``fast``.
    tracks : numpy.ndarray
        Eigenvalues, one row per step [1/s].
    names : sequence of str
        Name of each branch (column of ``tracks``).
    fast : float
        Real part below which a whole branch is drawn on the second axes [1/s].
    """
    colors = {}
    for k, nm in enumerate(names):
        c = colors.setdefault(nm, f"C{len(colors) % 10}")
        ax = axes[1] if tracks[:, k].real.max() < fast else axes[0]
        ax.plot(tracks[:, k].real, tracks[:, k].imag, "-", color=c, lw=1.1,
                label=nm if nm not in list(names[:k]) else None)
        ax.plot(tracks[0, k].real, tracks[0, k].imag, "o", color=c, ms=3)
        ax.plot(tracks[-1, k].real, tracks[-1, k].imag, "s", color=c, ms=3)
    for ax in axes:
        display.s_plane(ax, legend=False)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6)


def plot_modes(axes, modes, *, label=str) -> None:
    """Each mode's eigenvalues (a pair for an oscillation) as crosses, on every axes given, s-planes labelled.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Where to draw (the same points on each, e.g. the whole plane and an enlargement).
    modes : iterable of analysis.numerics.modes.Mode
        The modes.
    label : callable
        Legend text of a mode name (e.g. :func:`analysis.present.display.mpl_text` for names from a user's file).
    """
    for m in modes:
        for ax in axes:
            ax.plot(m.eigenvalues.real, m.eigenvalues.imag, "x", ms=7, label=label(m.name))
    for ax in axes:
        display.s_plane(ax, legend=False)


def rpm_axis(ax, label: str = "rotor speed [rpm]"):
    """A secondary y axis on the right showing an angular speed in rad/s as revolutions per minute.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes whose y axis is an angular speed [rad/s].
    label : str
        Label of the secondary axis.

    Returns
    -------
    matplotlib.axes.Axes
        The secondary axis [rpm].
    """
    sec = ax.secondary_yaxis("right", functions=(_rad_s_to_rpm, _rpm_to_rad_s))
    sec.set_ylabel(label)
    return sec


_RPM = 60 / (2 * np.pi)  # [rpm per rad/s]


def _rad_s_to_rpm(x):
    return x * _RPM


def _rpm_to_rad_s(x):
    return x / _RPM


def near_axis_limit(modes) -> float:
    """Half-width of the real axis that shows the slow modes of an s-plane plot enlarged near the imaginary axis.

    The slow modes are those within a fifth of the largest ``|Re|`` or with ``|lambda| < 2``; the limit is 1.3
    times their largest ``|Re|`` (at least 0.13).

    Parameters
    ----------
    modes : sequence of analysis.numerics.modes.Mode
        The modes.

    Returns
    -------
    float
        The limit [1/s]: plot ``Re`` from ``-limit`` to ``0.25 limit``.
    """
    slow = [md for md in modes if abs(md.eigenvalue.real) <= 2.0 * max(abs(m.eigenvalue.real) for m in modes) / 10
            or abs(md.eigenvalue) < 2.0]
    return max([abs(md.eigenvalue.real) for md in slow] + [0.1]) * 1.3


def plot_level_sweep(axs, sweep, ideal=None, power_limit: float | None = None) -> None:
    """A level-flight continuation against airspeed: controls, attitudes, power required, Jacobian condition.

    Parameters
    ----------
    axs : numpy.ndarray of matplotlib.axes.Axes
        A 2 x 2 grid.
    sweep : analysis.helicopter.trim.Continuation
        The continuation (its ``V`` [m/s], ``value(name)`` [rad], ``output("P_req")`` [W], ``results``).
    ideal : analysis.helicopter.trim.Continuation, optional
        The same trims without a power limit, drawn dashed in the power panel.
    power_limit : float, optional
        The engine's power limit, drawn dotted [W].
    """
    Vkt = sweep.V / KNOT
    for k in ("theta_c", "theta_1s", "theta_1c", "theta_cr"):
        axs[0, 0].plot(Vkt, sweep.value(k) * _DEG, label=k)
    axs[0, 0].set_ylabel("control [deg]")
    axs[0, 0].legend()
    for k in ("theta", "phi"):
        axs[0, 1].plot(Vkt, sweep.value(k) * _DEG, label=k)
    axs[0, 1].set_ylabel("attitude [deg]")
    axs[0, 1].legend()
    if ideal is not None:
        axs[1, 0].plot(ideal.V / KNOT, ideal.output("P_req"), "--", color="0.5", label="without power limit")
    axs[1, 0].plot(Vkt, sweep.output("P_req"), label="shaft power required")
    if power_limit is not None:
        axs[1, 0].axhline(power_limit, color="k", ls=":", label="P_eng_max")
    axs[1, 0].set_ylabel("power [W]")
    axs[1, 0].legend()
    axs[1, 1].semilogy(Vkt, [r.cond for r in sweep.results])
    axs[1, 1].set_ylabel("cond(J) [-]")
    for a in axs[1]:
        a.set_xlabel("airspeed [kt]")


_DEG = 180 / np.pi  # [deg per rad]
