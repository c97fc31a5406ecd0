"""The trim chapter's figures: convergence, the envelope's edge, climb, autorotation, turns, static stability."""

from __future__ import annotations

import numpy as np

from analysis.base.units import KNOT
from analysis.present.figures import rpm_axis

__all__ = ["plot_convergence", "plot_ideal_edge", "plot_climb", "plot_autorotation", "plot_free_rotor", "plot_turns",
           "plot_turn_bank", "plot_longitudinal", "plot_lateral"]

_DEG = 180 / np.pi  # [deg per rad]


def plot_convergence(ax, newt, chord, broy, sci, tol: float) -> None:
    """Residual norm per iteration of one trim by Newton's, the chord and Broyden's method, and scipy's per evaluation.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    newt, chord, broy : analysis.helicopter.trim.TrimResult
        The trim by each method (``residual_norms`` [m/s², rad/s²], ``n_evals``).
    sci : analysis.helicopter.trim.TrimResult
        The same by :func:`analysis.helicopter.trim.trim_scipy` (``history``).
    tol : float
        The tolerance, drawn dotted [m/s², rad/s²].
    """
    for r, mk in ((newt, "o-"), (chord, "s-"), (broy, "^-")):
        ax.semilogy(range(len(r.residual_norms)), r.residual_norms, mk, label=f"{r.method} ({r.n_evals} evaluations)")
    ax.semilogy(range(len(sci.history)), [h["residual_norm"] for h in sci.history], ".", ms=4,
                label=f"scipy hybr, per evaluation ({sci.n_evals})")
    ax.axhline(tol, color="k", lw=0.8, ls=":")
    ax.set_xlabel("iteration (scipy: evaluation) [-]")
    ax.set_ylabel("residual norm ||Y|| [m/s², rad/s²]")
    ax.legend()


def plot_ideal_edge(axs, beyond, sweep, P, V_edge: float) -> None:
    """Trims without power limit to their edge: thrust coefficients over their limits, wake switch and cond(J).

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    beyond : analysis.helicopter.trim.Continuation
        The ideal-governor continuation (``V`` [m/s], outputs ``C_T_mr``, ``C_T_tr``, ``K_ht`` [-]).
    sweep : analysis.helicopter.trim.Continuation
        The PI-governor continuation, its condition numbers beside.
    P : analysis.helicopter.xcell.Params
        The parameters (``C_T_max_mr``, ``C_T_max_tr`` [-], ``V_ne`` [m/s]).
    V_edge : float
        The power-limited edge, drawn dashed [m/s].
    """
    Vb, Vkt = beyond.V / KNOT, sweep.V / KNOT
    axs[0].plot(Vb, beyond.output("C_T_mr") / P.C_T_max_mr, label="main rotor C_T / C_T,max")
    axs[0].plot(Vb, beyond.output("C_T_tr") / P.C_T_max_tr, label="tail rotor C_T,tr / C_T,max,tr")
    axs[0].plot(Vb, beyond.output("K_ht"), ":", label="wake switch K_ht")
    axs[0].set_ylabel("ratio [-]")
    axs[0].legend(fontsize=8)
    axs[1].semilogy(Vb, [r.cond for r in beyond.results], ".", label="ideal governor")
    axs[1].semilogy(Vkt, [r.cond for r in sweep.results], ".", label="PI governor")
    axs[1].set_ylabel("cond(J) of the last Newton iteration [-]")
    axs[1].legend(fontsize=8)
    for a in axs:
        a.axvline(V_edge / KNOT, color="0.6", ls="--")
        a.axvline(P.V_ne / KNOT, color="0.6", ls=":")
        a.set_xlabel("airspeed [kt]")


def plot_climb(axs, tc_arr, gv, tc_ref: float, dP, dPmr, Vc, W: float) -> None:
    """Climb and descent: flight-path angle against collective; climb rate against the change of power, with W V_c.

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    tc_arr, gv : numpy.ndarray
        Collective and flight-path angle of each trim [rad].
    tc_ref : float
        The level trim's collective [rad].
    dP, dPmr : numpy.ndarray
        Change of shaft power and of main rotor power from level flight [W].
    Vc : numpy.ndarray
        Climb rate [m/s].
    W : float
        Weight [N] (the momentum estimate ``V_c = dP / W``).
    """
    deg = _DEG
    axs[0].plot(tc_arr * deg, gv * deg, "o-")
    axs[0].plot([tc_ref * deg], [0], "k*", ms=10, label="level trim")
    axs[0].set_xlabel("collective θc [deg]")
    axs[0].set_ylabel("flight-path angle γv [deg]")
    axs[0].legend()
    axs[1].plot(dP, Vc, "o-", label="trim: total shaft power")
    axs[1].plot(dPmr, Vc, "s-", ms=3, label="trim: main rotor power only")
    axs[1].plot(dP, dP / W, "k--", label="momentum estimate V_c = ΔP / W")
    axs[1].set_xlabel("power change from level flight ΔP [W]")
    axs[1].set_ylabel("climb rate V_c [m/s]")
    axs[1].legend()


def plot_autorotation(ax, autos, Vh, Vd, Vd_energy) -> None:
    """Autorotative descent rate against horizontal speed, each trim labelled, with the energy estimate.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    autos : sequence of analysis.helicopter.trim.TrimResult
        The autorotation trims (their airspeed [m/s] and flight-path angle [rad] label the points).
    Vh, Vd, Vd_energy : numpy.ndarray
        Horizontal speed, descent rate and the energy estimate of the descent rate [m/s].
    """
    deg = _DEG
    ax.plot(Vh, Vd, "o-", label="autorotation trim")
    ax.plot(Vh, Vd_energy, "s--", label="energy estimate P_level(V cos γv) / W")
    for r, x, y in zip(autos, Vh, Vd):
        ax.annotate(f"{r.problem.condition.V:g} m/s, {r.gamma_v * deg:.0f}°", (x, y), fontsize=7,
                    textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel("horizontal speed V cos γv [m/s]")
    ax.set_ylabel("descent rate [m/s]")
    ax.legend()


def plot_free_rotor(axs, tc_fr, Om_fr, V_fr, tc_free: float, P, a15) -> None:
    """Free-rotor autorotation: rotor speed and airspeed against the held collective, the nominal-speed trim starred.

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    tc_fr, Om_fr, V_fr : numpy.ndarray
        Collective [rad], rotor speed [rad/s] and airspeed [m/s] of each free-rotor trim.
    tc_free : float
        Collective of the nominal-speed trim [rad].
    P : analysis.helicopter.xcell.Params
        The parameters (``Omega_nom`` [rad/s]).
    a15 : analysis.helicopter.trim.TrimResult
        The nominal-speed trim (its airspeed ``V`` [m/s]).
    """
    deg = _DEG
    axs[0].plot(tc_fr * deg, Om_fr, "o-", label="free-rotor trim")
    axs[0].plot([tc_free * deg], [P.Omega_nom], "k*", ms=10, label="nominal-speed trim (Table 3.1 row)")
    axs[0].set_xlabel("collective θc [deg]")
    axs[0].set_ylabel("rotor speed Ω [rad/s]")
    rpm_axis(axs[0])
    axs[0].legend()
    axs[1].plot(tc_fr * deg, V_fr, "o-")
    axs[1].plot([tc_free * deg], [a15.V], "k*", ms=10)
    axs[1].set_xlabel("collective θc [deg]")
    axs[1].set_ylabel("airspeed along the path V [m/s]")


def plot_turns(axs, rates, turns, phi0: float, expect, n_load) -> None:
    """Coordinated turns: bank angle and load factor against turn rate, with the level-turn relations.

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    rates : numpy.ndarray
        Turn rates [rad/s].
    turns : sequence of analysis.helicopter.trim.TrimResult
        The turn trims (``values["phi"]`` [rad]).
    phi0 : float
        Roll angle of the wings-level trim [rad].
    expect : numpy.ndarray
        ``atan(V psi' / g)`` [rad].
    n_load : numpy.ndarray
        Load factor of each trim [-].
    """
    deg = _DEG
    axs[0].plot(rates, [r.values["phi"] * deg for r in turns], "o-", label="trim φ")
    axs[0].plot(rates, (phi0 + expect) * deg, "k--", label="φ_level + atan(Vψ'/g)")
    axs[0].set_xlabel("turn rate ψ' [rad/s]")
    axs[0].set_ylabel("bank angle φ [deg]")
    axs[0].legend()
    axs[1].plot(rates, n_load, "o", label="trim: |aerodynamic force| / W")
    axs[1].plot(rates, 1 / np.cos(expect), "k--", label="1 / cos(atan(Vψ'/g))")
    axs[1].set_xlabel("turn rate ψ' [rad/s]")
    axs[1].set_ylabel("load factor n [-]")
    axs[1].legend()


def plot_turn_bank(axs, bank_deg, b_rate, g: float, V_ref: float, turns, phi0: float, rates, b_n, b_expect) -> None:
    """Turns with the bank prescribed: turn rate and load factor against bank, with the level-turn relations.

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    bank_deg : numpy.ndarray
        Bank from the wings-level trim [deg].
    b_rate : numpy.ndarray
        Turn rate found [rad/s].
    g, V_ref : float
        Gravity [m/s²] and airspeed [m/s] (``g tan(bank) / V``).
    turns : sequence of analysis.helicopter.trim.TrimResult
        The turn-rate trims, drawn hollow.
    phi0 : float
        Roll angle of the wings-level trim [rad].
    rates : numpy.ndarray
        Their turn rates [rad/s].
    b_n : numpy.ndarray
        Load factor [-].
    b_expect : numpy.ndarray
        ``atan(V psi' / g)`` [rad].
    """
    deg = _DEG
    axs[0].plot(bank_deg, b_rate, "o-", label="trim ψ'")
    axs[0].plot(bank_deg, g * np.tan(bank_deg / deg) / V_ref, "k--", label="g tan(φ − φ_level) / V")
    axs[0].plot([(r.values["phi"] - phi0) * deg for r in turns], rates, "s", mfc="none", label="turn-rate trims above")
    axs[0].set_xlabel("bank from the wings-level trim φ − φ_level [deg]")
    axs[0].set_ylabel("turn rate ψ' [rad/s]")
    axs[0].legend()
    axs[1].plot(bank_deg, b_n, "o", label="trim: |aerodynamic force| / W")
    axs[1].plot(bank_deg, 1 / np.cos(b_expect), "k--", label="1 / cos(atan(Vψ'/g))")
    axs[1].set_xlabel("bank from the wings-level trim φ − φ_level [deg]")
    axs[1].set_ylabel("load factor n [-]")
    axs[1].legend()


def plot_longitudinal(axs, lon_V, t1s, gvl) -> None:
    """Longitudinal static stability: longitudinal cyclic and flight-path angle against airspeed.

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    lon_V : numpy.ndarray
        Airspeeds [m/s].
    t1s, gvl : numpy.ndarray
        Longitudinal cyclic and flight-path angle [rad].
    """
    deg = _DEG
    axs[0].plot(lon_V, t1s * deg, "o-")
    axs[0].set_xlabel("airspeed V [m/s]")
    axs[0].set_ylabel("longitudinal cyclic θ1s [deg]")
    axs[1].plot(lon_V, gvl * deg, "o-")
    axs[1].set_xlabel("airspeed V [m/s]")
    axs[1].set_ylabel("flight-path angle γv [deg]")


def plot_lateral(axs, beta, lats) -> None:
    """Lateral static stability: lateral cyclic and tail rotor collective against sideslip.

    Parameters
    ----------
    axs : sequence of matplotlib.axes.Axes
        Two axes.
    beta : numpy.ndarray
        Sideslip ``asin(v/V)`` [rad].
    lats : sequence of analysis.helicopter.trim.TrimResult
        The trims (``values["theta_1c"]``, ``values["theta_cr"]`` [rad]).
    """
    deg = _DEG
    axs[0].plot(beta * deg, [r.values["theta_1c"] * deg for r in lats], "o-")
    axs[0].set_xlabel("sideslip β = asin(v/V) [deg]")
    axs[0].set_ylabel("lateral cyclic θ1c [deg]")
    axs[1].plot(beta * deg, [r.values["theta_cr"] * deg for r in lats], "o-")
    axs[1].set_xlabel("sideslip β = asin(v/V) [deg]")
    axs[1].set_ylabel("tail rotor collective θcr [deg]")
