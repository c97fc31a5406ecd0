"""The hover case study's figures: the equilibria on the collective axis, the Taylor remainder, singular values."""

from __future__ import annotations

import numpy as np

__all__ = ["plot_collective_axis", "plot_taylor_remainder", "plot_singular_values"]


def plot_collective_axis(ax, model, roots) -> None:
    """Row 4 of f at x = 0, B1 = 0 against the collective, ``f_4 = z_theta_o(theta_o) theta_o``, with its zeros.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model (``f``).
    roots : sequence of float
        The two roots of the z_theta_o polynomial [unstated], drawn with theta_o = 0.
    """
    th = np.linspace(-0.1, 0.7, 801)
    ax.plot(th, [model.f(np.zeros(6), np.array([0.0, t]))[3] for t in th], label=r"$f_4(0; B_1 = 0, \theta_o)$")
    ax.axhline(0, color="k", lw=0.6)
    ax.plot([0.0, *roots], [0.0] * 3, "o", label="equilibria on the collective axis")
    ax.set_xlabel(r"$\theta_o$ [unstated]")
    ax.set_ylabel(r"$\dot x_4$ [unstated]")
    ax.legend()


def plot_taylor_remainder(ax, eps_grid, rem, slopes, second) -> None:
    """The remainder ``R(eps) = norm(f(z0 + eps d) - J eps d)`` along each direction, log-log, with ``eps^2``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    eps_grid : numpy.ndarray
        Distances eps [unstated].
    rem : numpy.ndarray, shape (directions, len(eps_grid))
        The remainders [unstated].
    slopes : sequence of float
        Their fitted log-log slopes [-], in the legend.
    second : numpy.ndarray
        ``norm(D^2 f[d, d]) / 2`` per direction [unstated]; the largest scales the dashed ``eps^2``.
    """
    for k, r in enumerate(rem):
        ax.loglog(eps_grid, r, "o-", ms=3, label=f"d{k + 1}: slope {slopes[k]:.3f}")
    ax.loglog(eps_grid, second.max() * eps_grid**2, "k--", lw=0.8, label=r"$\propto\varepsilon^2$")
    ax.set_xlabel(r"$\varepsilon$ (distance from $(x_0, u_0)$) [unstated]")
    ax.set_ylabel(r"$\|f(z_0+\varepsilon d) - J\varepsilon d\|$ [unstated]")
    ax.legend()


def plot_singular_values(ax, rM: dict, rO: dict) -> None:
    """Singular values of the controllability (M) and observability (O) matrices per scaling, with the tolerances.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    rM, rO : dict
        Scaling -> :class:`~analysis.numerics.controllability.RankResult` of M and of O (each with ``"raw"``);
        an exact zero is drawn at 1e-20 [-].
    """
    for k, (how, r) in enumerate(rM.items()):
        ax.semilogy(np.arange(1, 7) + 0.08 * k, r.singular_values, "o", label=f"M, {how}")
    for k, (how, r) in enumerate(rO.items()):
        s = np.where(r.singular_values > 0, r.singular_values, 1e-20)
        ax.semilogy(np.arange(1, 7) + 0.08 * k, s, "s", mfc="none", label=f"O, {how}")
    ax.axhline(rO["raw"].tol, color="r", lw=0.8, ls="--", label="tol of O (raw)")
    ax.axhline(rM["raw"].tol, color="b", lw=0.8, ls=":", label="tol of M (raw)")
    ax.set_xlabel("index i [-]")
    ax.set_ylabel(r"$\sigma_i$ [-]")
    ax.legend(ncols=2)
