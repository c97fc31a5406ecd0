"""The model-set chapter's figures: derivative trends, mode tracks and requirement margins against speed."""

from __future__ import annotations

import numpy as np

from analysis.present import display
from analysis.present.settables import entry_unit

__all__ = ["plot_trends", "plot_tracks", "plot_margins"]


def plot_trends(axes, ms, keys, x, outliers, units: dict) -> None:
    """Each named matrix entry of the members against speed, a cross on a member off the trend of its neighbours.

    Parameters
    ----------
    axes : numpy.ndarray of matplotlib.axes.Axes
        One axes per key (the last row gets the speed label).
    ms : analysis.review.sets.ModelSet
        The set (``entry_series``, ``members``).
    keys : sequence of (str, str, str)
        Row state, column state and the derivative's name, e.g. ``("q", "u", "Mu")``.
    x : numpy.ndarray
        The members' speeds [m/s].
    outliers : sequence of analysis.review.sets.Outlier
        The entries off the trend.
    units : dict
        State -> its unit (for the entry's unit, :func:`~analysis.present.settables.entry_unit`).
    """
    for ax, (r, c, lab) in zip(np.ravel(axes), keys):
        y, _ = ms.entry_series(r, c)
        ax.plot(x, y, "-", lw=0.8)  # a line through the members (their speeds are in the members table)
        bad = [k for k, m in enumerate(ms.members) if any(o.member == m.label and o.entry == (r, c) for o in outliers)]
        if bad:
            ax.plot(x[bad], y[bad], "rx", ms=7, label="off the trend")
            ax.legend(fontsize=6)
        ax.set_ylabel(display.mpl_text(f"{lab} [{entry_unit(units, r, c)}]"), fontsize=7)
    for ax in np.ravel(axes)[-2:]:
        ax.set_xlabel("speed [m/s]")


def plot_tracks(axes, tracks, x) -> None:
    """Mode tracks against speed: natural frequency [rad/s], damping ratio [-] and the s-plane path [1/s].

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Three axes.
    tracks : sequence of analysis.review.sets.ModeTrack
        The tracks (:meth:`analysis.review.sets.ModeTrack.path`).
    x : numpy.ndarray
        The members' speeds [m/s].
    """
    for t in tracks:
        tp = t.path(x)  # speed [m/s], eigenvalue [1/s], wn [rad/s], zeta [-] where the track has a root
        if not len(tp["speed"]):
            continue
        lam = tp["eigenvalue"]
        axes[0].plot(tp["speed"], tp["wn"], "-", lw=0.8, label=display.mpl_text(t.name))
        axes[1].plot(tp["speed"], tp["zeta"], "-", lw=0.8)
        axes[2].plot(lam.real, lam.imag, "-", lw=0.8)
        axes[2].annotate(f"{tp['speed'][-1]:.3g} m/s", (lam.real[-1], lam.imag[-1]), fontsize=5)
    axes[0].set_xlabel("speed [m/s]")
    axes[0].set_ylabel("natural frequency [rad/s]")
    axes[0].set_yscale("log")
    axes[1].set_xlabel("speed [m/s]")
    axes[1].set_ylabel("damping ratio [-]")
    axes[2].set_xlabel("real part [1/s]")
    axes[2].set_ylabel("imaginary part [rad/s]")
    axes[2].axvline(0, color="k", lw=0.6)
    axes[0].legend(fontsize=5)


def plot_margins(axes, ms, evaluated: dict) -> None:
    """The smallest margin of each requirement evaluated, per member against speed, a cross where it is not met.

    A member the requirement does not apply to, or with an infinite margin, breaks the line (NaN) rather than
    being bridged.

    Parameters
    ----------
    axes : numpy.ndarray of matplotlib.axes.Axes
        At least one axes per requirement; the others are hidden.
    ms : analysis.review.sets.ModelSet
        The set (``speeds`` [m/s], ``members``).
    evaluated : dict
        Requirement id -> its entry of :func:`~analysis.present.settables.requirement_margins` [unit of the
        quantity].
    """
    n = len(evaluated)
    for ax, (k, e) in zip(np.ravel(axes), evaluated.items()):
        xs = ms.speeds
        ys = np.array([e["margin"][m.label][0] if m.label in e["margin"] else np.nan for m in ms.members])
        ys[~np.isfinite(ys)] = np.nan
        bad = [i for i, m in enumerate(ms.members) if m.label in e["margin"] and not e["margin"][m.label][1]]
        ax.axhline(0, color="k", lw=0.6)
        ax.plot(xs, ys, ".-", lw=0.8, ms=2)
        if bad:
            ax.plot(xs[bad], ys[bad], "rx", ms=6, label="does not meet")
            ax.legend(fontsize=6)
        ax.set_title(display.mpl_text(k), fontsize=7)
        ax.set_ylabel(display.mpl_text(f"margin [{e['unit'] or '-'}]"), fontsize=7)
    for ax in np.ravel(axes)[n:]:
        ax.set_visible(False)
    for ax in np.ravel(axes)[-2:]:
        ax.set_xlabel("speed [m/s]")
