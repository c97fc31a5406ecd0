"""The derivatives chapter's figures: the components' contributions to Mw, Lv, Nv, and the drag damping."""

from __future__ import annotations

import numpy as np

__all__ = ["CONTRIBUTORS", "plot_contributions", "plot_drag_damping"]

#: The components drawn for each derivative of :func:`plot_contributions`.
CONTRIBUTORS = {"Mw": ["main rotor", "fuselage", "horizontal tail", "c.g. forward", "c.g. aft"],
                "Lv": ["main rotor", "vertical fin", "fin below c.g.", "tail rotor"],
                "Nv": ["main rotor", "vertical fin", "tail rotor", "fuselage"]}


def plot_contributions(axes, contrib: dict, units: dict, V_F: float) -> None:
    """Each component's contribution to Mw, Lv and Nv at hover and in forward flight, as paired bars.

    Parameters
    ----------
    axes : sequence of matplotlib.axes.Axes
        Three axes (Mw, Lv, Nv).
    contrib : dict
        ``"hover"`` and ``"forward"`` -> component -> derivative -> contribution [the derivative's unit].
    units : dict
        Derivative -> its unit, for the axis label.
    V_F : float
        The forward-flight speed, in the legend [m/s].
    """
    for ax, (k, names) in zip(axes, CONTRIBUTORS.items()):
        y = np.arange(len(names))
        ax.barh(y - 0.2, [contrib["hover"][n][k] for n in names], 0.4, label="hover")
        ax.barh(y + 0.2, [contrib["forward"][n][k] for n in names], 0.4, label=f"{V_F:g} m/s")
        ax.set_yticks(y, names)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlabel(f"contribution to {k} [{units[k]}]")
    axes[0].legend()


def plot_drag_damping(ax, dd) -> None:
    """Drag damping ``X_u/m`` across speed: complete, the fuselage's part, eq. (3.20), and in the hover downwash.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    dd : analysis.helicopter.dragdamping.DragDampingSweep
        The sweep: airspeeds [m/s], ``X_u/m`` complete, of the fuselage, by eq. (3.20) ``-rho U_0 S_ref / m`` and
        in the downwash ``-rho S_ref v_i / (2 m)`` [1/s].
    """
    Vs = dd.V
    ax.plot(Vs, dd.total, "k-o", ms=3, label="X-Cell $X_u/m$, complete")
    ax.plot(Vs, dd.fuselage, "C0-s", ms=3, label="X-Cell fuselage part")
    ax.plot(Vs, dd.estimate, "C1--", label=r"eq. (3.20): $-\rho U_0 S_{ref}/m$")
    ax.plot(Vs, dd.downwash, "C2:", label=r"$-\rho S_{ref} v_i/(2m)$ (downwash)")
    ax.set_xlabel("airspeed V [m/s]")
    ax.set_ylabel("normalised drag damping $X_u/m$ [1/s]")
    ax.legend()
