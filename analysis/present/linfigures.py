"""The linearization chapter's figures: the perturbation step study, key derivatives, velocity terms, turn modes."""

from __future__ import annotations

import numpy as np

from analysis.numerics.linearize import DEFAULTS
from analysis.present import display

__all__ = ["plot_step_study", "plot_key_derivatives", "plot_velocity_dominance", "plot_turn_modes"]


def plot_step_study(axes, s_grid, study: dict, ref_floor: float, names) -> None:
    """Error of the perturbation Jacobian against the Richardson reference, per step parameter s (log-log).

    Left: forward and central differences per flight condition, the default steps dotted and the reference's own
    error dash-dotted; right: central differences at hover, the error of each variable's column.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Two axes.
    s_grid : numpy.ndarray
        Step parameters s, ``h_i = max(s, s abs(x_i))`` [-].
    study : dict
        Airspeed [m/s] (0 and 10) -> :func:`analysis.numerics.stepstudy.step_study` (``errors``,
        ``column_errors`` [-]).
    ref_floor : float
        Row-relative error of one reference against the other [-].
    names : sequence of str
        The 12 variables (8 states, 4 inputs), in column order.
    """
    ax = axes[0]
    for V, ls in ((0.0, "-"), (10.0, "--")):
        for scheme, c in (("forward", "C0"), ("central", "C1")):
            ax.loglog(s_grid, study[V].errors[scheme], ls, color=c, label=f"{scheme}, V = {V:g} m/s")
    for scheme, c in (("forward", "C0"), ("central", "C1")):
        ax.axvline(DEFAULTS[scheme]["rel_step"], color=c, lw=0.8, ls=":")
    ax.axhline(ref_floor, color="k", lw=0.6, ls="-.", label="reference vs reference")
    ax.set_xlabel("step parameter s (h_i = max(s, s|x_i|)) [-]")
    ax.set_ylabel("row-relative error of [A B] [-]")
    ax.legend(fontsize=6)
    ax = axes[1]
    for k, nm in enumerate(names):
        ax.loglog(s_grid, study[0.0].column_errors["central"][:, k], lw=0.9, label=nm)
    ax.set_xlabel("step parameter s [-]")
    ax.set_ylabel("central-difference error per variable [-]")
    ax.legend(fontsize=5, ncol=2)


def plot_key_derivatives(axes, Vs, dsw, names) -> None:
    """Each named dimensional derivative against airspeed, one panel each, in its unit.

    Parameters
    ----------
    axes : numpy.ndarray of matplotlib.axes.Axes
        A grid with at least ``len(names)`` axes; the last row gets the airspeed label.
    Vs : numpy.ndarray
        Airspeeds [m/s].
    dsw : sequence of analysis.helicopter.dimensional.Derivatives
        The derivatives at each airspeed (``d[name]``, ``unit(name)``).
    names : sequence of str
        The derivatives to draw.
    """
    for ax, nm in zip(axes.flat, names):
        ax.plot(Vs, [d[nm] for d in dsw], "-", lw=1.2)
        ax.set_title(nm, fontsize=8)
        ax.set_ylabel(f"[{dsw[0].unit(nm)}]", fontsize=7)
        ax.axhline(0, color="k", lw=0.5)
    for ax in axes[-1]:
        ax.set_xlabel("airspeed V [m/s]")


def plot_velocity_dominance(ax, Vs, ratio_Z, ratio_X) -> None:
    """The aerodynamic remainder of entries (2,3) and (1,3) over their velocity terms, with the limit 0.5.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    Vs : numpy.ndarray
        Airspeeds [m/s].
    ratio_Z, ratio_X : numpy.ndarray
        ``abs(Z_q/m) / abs(U_0)`` and ``abs(X_q/m) / abs(W_0)`` [-].
    """
    ax.semilogy(Vs, ratio_Z, "-", label="(2,3): |Z_q/m| / |U_0|")
    ax.semilogy(Vs, ratio_X, "--", label="(1,3): |X_q/m| / |W_0|")
    ax.axhline(0.5, color="k", lw=0.6, ls=":", label="dominance limit 0.5")
    ax.set_xlabel("airspeed V [m/s]")
    ax.set_ylabel("aerodynamic remainder / velocity term [-]")
    ax.legend()


def plot_turn_modes(ax, level, turn, psi_dot: float) -> None:
    """Eigenvalues with modulus below 10 1/s in level flight and in a turn, on an s-plane.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    level, turn : object
        Modal analyses with ``eigenvalues`` [1/s] (level flight, the coordinated turn).
    psi_dot : float
        The turn rate, in the legend [rad/s].
    """
    for mt_, mk, lab in ((level, "o", "level flight"), (turn, "x", f"turn, ψ' = {psi_dot:g} rad/s")):
        ev = mt_.eigenvalues
        ev = ev[np.abs(ev) < 10.0]
        ax.plot(ev.real, ev.imag, mk, label=lab, mfc="none")
    display.s_plane(ax)
