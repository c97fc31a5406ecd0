"""The R50 hover chapter's figures: full and heave-decoupled eigenvalues, the Mu root locus, the Mq cases, responses."""

from __future__ import annotations

from typing import Sequence

from analysis.present import display
from analysis.present.figures import EntrySweep

__all__ = ["plot_decoupled", "plot_mu_locus", "plot_damping_cases", "response_figures"]


def plot_decoupled(ax, study) -> None:
    """The full model's eigenvalues (circles, named) and the heave-decoupled approximation's (crosses).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    study : analysis.helicopter.r50studies.HeaveDecoupling
        The eigenvalues [1/s] and the full model's modes.
    """
    ax.plot(study.full.real, study.full.imag, "o", mfc="none", ms=9, label="full model, eq. (3.25)")
    ax.plot(study.approx.real, study.approx.imag, "x", ms=7, label="heave decoupled")
    for m in study.modes:
        ax.annotate(m.name, (m.eigenvalue.real, m.eigenvalue.imag), textcoords="offset points", xytext=(4, 6))
    display.s_plane(ax)


def plot_mu_locus(ax, locus, Mu: float) -> None:
    """The root locus of the reduced model in ``Mu/Iyy``, its ends marked.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    locus : analysis.helicopter.r50studies.MuLocus
        The sweep.
    Mu : float
        The published ``Mu/Iyy``, in the end marker's label [rad/(ft s)].
    """
    EntrySweep(locus.A, locus.entry, locus.grid, locus.tracks).plot(
        ax, start_label="$M_u = 0$", end_label=f"$M_u/I_{{yy}}$ = {Mu:.4f} rad/(ft s)")


def plot_damping_cases(ax, factors: Sequence[float], cases) -> None:
    """The eigenvalues of each pitch-damping case, one marker per factor.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    factors : sequence of float
        The factors of ``Mq`` [-] (three: circles, squares, triangles).
    cases : sequence of analysis.numerics.modes.ModalAnalysis
        Their modal analyses.
    """
    for f, mt, mk in zip(factors, cases, ["o", "s", "^"]):
        ev = mt.eigenvalues
        ax.plot(ev.real, ev.imag, mk, mfc="none", label=f"{f:g} × $M_q$")
    display.s_plane(ax)


def response_figures(responses, label: str = "fig-r50-response"):
    """One numbered figure per input of the step and doublet responses, all in one HTML block.

    Parameters
    ----------
    responses : analysis.numerics.responses.Responses
        The responses (each input's :meth:`~analysis.numerics.responses.InputResponse.plot` draws its rows of axes).
    label : str
        The figures' labels are ``<label>-1``, ``<label>-2``, ... in the order of the inputs.

    Returns
    -------
    object
        A displayable block (:func:`analysis.present.display.html_block`) holding the figures.
    """
    figs = []
    for j, r in enumerate(responses):
        n = len(r.groups())
        fig, axes = display.new_figure(n, 2, figsize=(7.0, 0.6 + 1.9 * n), squeeze=False)
        r.plot(axes)
        figs.append(display.figure(fig, f"{label}-{j + 1}", f"Response of the R50 at hover to a unit step "
                                   f"(left) and a unit doublet (right) of {r.input}, per unit input; "
                                   f"{responses.rule}."))
    return display.html_block("".join(f._repr_html_() for f in figs))
