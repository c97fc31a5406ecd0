"""The review's stability sections: signs, controls, modes, requirements, coupling, controllability."""

from __future__ import annotations

import numpy as np

from analysis.numerics.matrixstudy import closest_to_axis
from analysis.numerics.modes import DEFECTIVE_CONDITION
from analysis.present import compliance as cview
from analysis.present import display
from analysis.present.display import user_text as T
from analysis.present.display import user_text_columns
from analysis.present.figures import near_axis_limit, plot_modes

__all__ = ["sign_columns", "signs_table", "reduction_note", "controls_table", "dominance_table", "paths_note",
           "modes_table", "modes_figure", "modes_summary", "compliance_table", "compliance_summary",
           "requirements_chart", "criteria_table", "coupling_table", "controllability_table"]


def sign_columns(rv) -> list[str]:
    """Headers of the signs table: the value judged is marked reduced when the model has extra states.

    Parameters
    ----------
    rv : analysis.review.Review
        What the review found (``reduction``).

    Returns
    -------
    list of str
        The eight headers.
    """
    return ["derivative", "name", "entry", "value judged" + (" (reduced)" if rv.reduction is not None else ""),
            "file's entry", "expected", "", "the text's argument, or why not checked"]


def signs_table(signs, rv, L: str):
    """The derivative signs of Sect. 3.4 for the model's flight regime.

    Parameters
    ----------
    signs : list
        The signs section's rows (``ReviewRun.signs``).
    rv : analysis.review.Review
        What the review found (the regime, the reduction).
    L : str
        The chapter's label prefix (``tab-<L>-signs``).

    Returns
    -------
    object
        The table of :func:`sign_columns`, the argument column escaped.
    """
    cols = sign_columns(rv)
    return display.table(user_text_columns(signs, cols, ["the text's argument, or why not checked"]), cols,
                         f"tab-{L}-signs", f"Derivative signs of Sect. 3.4 for a {rv.flight} model"
                         + (", judged on the quasi-static reduction of the extra states." if rv.reduction is not None
                            else "."), spec=["", "", "", ".4g", ".4g", "", "", ""])


def reduction_note(rv):
    """Why the signs are judged on the quasi-static reduction of the extra states, or that there are none.

    Parameters
    ----------
    rv : analysis.review.Review
        What the review found (``reduction``).

    Returns
    -------
    object
        The paragraph.
    """
    red = rv.reduction
    if red is None:
        return display.html_block("<p>No extra states: the signs are those of the file's entries.</p>")
    return display.html_block(
        f"<p>With extra states, part of a rigid-body derivative can sit in the coupling to them (the rotor's pitch "
        f"and roll damping through the flap states, for example), so the signs are judged on the quasi-static "
        f"reduction A_rr - A_re A_ee<sup>-1</sup> A_er: {T(red.why())}.</p>")


def controls_table(cdr, L: str):
    """The inputs of the model and their on-axis control powers, or why there are none.

    Parameters
    ----------
    cdr : analysis.review.sections.controls.Controls
        The controls section's result (``ReviewRun.controls``).
    L : str
        The chapter's label prefix (``tab-<L>-controls``).

    Returns
    -------
    object
        The table (control power in the row's unit per second per unit input), or the section's note.
    """
    if not cdr.rows:
        return display.html_block(f"<p>{T(cdr.note)}.</p>")
    return display.table([[T(x) if isinstance(x, str) else x for x in r] for r in cdr.table_rows()],
                         ["input", "unit", "kind", "known", "positive sense", "on-axis row",
                          "control power judged" + (" (reduced)" if cdr.reduced else "") + " [row unit/s per unit]",
                          "file's entry", "what a positive input does", "expected", "verdict or why none"],
                         f"tab-{L}-controls", "Inputs of the model and their on-axis control powers"
                         + (", judged on the quasi-static reduction of the extra states." if cdr.reduced else "."),
                         spec=["", "", "", "", "", "", ".4g", ".4g", "", "", ""])


#: Headers of the dominance table (:func:`dominance_table`).
_RATIO_COLUMNS = ["input", "on-axis row", "on-axis entry", "q row / on-axis [-]", "p row / on-axis [-]",
                  "r row / on-axis [-]"]


def dominance_table(cdr, L: str):
    """On-axis dominance of the cyclic and tail-rotor inputs: each off-axis moment entry over the on-axis one.

    Parameters
    ----------
    cdr : analysis.review.sections.controls.Controls
        The controls section's result (``ratio_rows``).
    L : str
        The chapter's label prefix (``tab-<L>-dominance``).

    Returns
    -------
    object
        The table of the ratios [-], or a note that no input has an off-axis moment row.
    """
    rat = cdr.ratio_rows()
    if not rat:
        return display.html_block("<p>No dominance ratios: no cyclic or tail-rotor input of known kind has an "
                                  "off-axis moment row in this model (a longitudinal model has no roll or yaw "
                                  "row).</p>")
    return display.table(user_text_columns(rat, _RATIO_COLUMNS, ["input"]), _RATIO_COLUMNS, f"tab-{L}-dominance",
                         "On-axis dominance of the cyclic and tail-rotor inputs: each off-axis moment entry over the "
                         "on-axis one (same unit: rad/s² per unit input). No verdict: the source cites no limit; they "
                         "are what a reviewer compares between models.", spec=["", "", ".4g", ".3g", ".3g", ".3g"])


def paths_note(cdr):
    """Where the inputs enter: the paths through the extra states, or that the inputs enter directly.

    Parameters
    ----------
    cdr : analysis.review.sections.controls.Controls
        The controls section's result (``paths``, ``path_text``).

    Returns
    -------
    object
        The paragraph.
    """
    return display.html_block(f"<p>Where the inputs enter: {T(cdr.path_text())} The control powers above are those "
                              "of the quasi-static reduction, which adds the paths through the extra states.</p>"
                              if cdr.paths else "<p>No extra states: the inputs enter the rigid-body rows "
                              "directly.</p>")


def modes_table(modes, L: str):
    """The modes of the model, least stable first.

    Parameters
    ----------
    modes : analysis.numerics.modes.ModeTable
        The modes section's result (``ReviewRun.modes``).
    L : str
        The chapter's label prefix (``tab-<L>-modes``).

    Returns
    -------
    object
        The table of ``modes.COLUMNS``, names and dominant states escaped.
    """
    return display.table(user_text_columns(modes.rows(), modes.COLUMNS, ["mode", "dominant states"]), modes.COLUMNS,
                         f"tab-{L}-modes", "Modes of the model, least stable first.",
                         spec=["", "", ".4g", ".4f", ".4g", ".4g", ".4g", "", ""])


def modes_figure(modes, L: str):
    """The eigenvalues in the s-plane: all of them, and enlarged near the imaginary axis.

    Parameters
    ----------
    modes : analysis.numerics.modes.ModeTable
        The modes.
    L : str
        The chapter's label prefix (``fig-<L>-eig``).

    Returns
    -------
    object
        The figure (real part [1/s], imaginary part [rad/s]).
    """
    fig, axes = display.new_figure(1, 2, figsize=(7.0, 3.4))
    plot_modes(axes, modes, label=display.mpl_text)
    lim = near_axis_limit(list(modes))
    axes[0].set_title("all modes")
    axes[1].set_xlim(-lim, 0.25 * lim)
    axes[1].set_title("near the imaginary axis")
    axes[1].legend(loc="best", fontsize=6)
    return display.figure(fig, f"fig-{L}-eig", "Eigenvalues of the model (s-plane): left, all; right, enlarged near "
                          "the imaginary axis.")


def modes_summary(modes):
    """How many modes, which are unstable or neutral, the one closest to the imaginary axis, and any doubt.

    Parameters
    ----------
    modes : analysis.numerics.modes.ModeTable
        The modes (their stability, condition numbers and names).

    Returns
    -------
    object
        The paragraph, with a second one when the state matrix is defective or nearly so (eigenvalues whose
        condition number is at least :data:`analysis.numerics.modes.DEFECTIVE_CONDITION`).
    """
    unstable = [md for md in modes if not md.stable and not md.neutral]
    neutral = [md for md in modes if md.neutral]
    closest = closest_to_axis(modes)
    words = ("all stable" if not unstable and not neutral else
             "; ".join(f"{len(g)} {w}: " + ", ".join(T(md.name) for md in g)
                       for g, w in ((unstable, "unstable"), (neutral, "neutrally stable (zero real part, neither "
                                                                      "halving nor doubling)")) if g))
    doubt = ""
    if modes.uncertain:
        doubt = (f"<p><strong>The state matrix is defective or nearly so</strong>: {len(modes.uncertain)} of its "
                 "eigenvalues have condition numbers of at least "
                 f"{display.fmt(DEFECTIVE_CONDITION, '.2g')} "
                 f"(largest {display.fmt(max(md.condition for md in modes.uncertain), '.2g')}): "
                 "their eigenvectors are not independent (a Jordan block, or close to one), so the participation "
                 "factors and the names drawn from them are uncertain, and so are the eigenvalues themselves (to "
                 "about the square root of the entries' accuracy). Modes marked uncertain: "
                 + ", ".join(T(md.name) for md in modes.uncertain) + ".</p>")
    return display.html_block(
        f"<p>{len(modes)} modes; {words}. "
        f"Closest to the imaginary axis: {T(closest.name)} (real part {display.fmt(closest.eigenvalue.real)} 1/s).</p>"
        + doubt)


def compliance_table(comp, L: str):
    """The modes' compliance with the requirements: :func:`analysis.present.compliance.compliance_table`.

    Parameters
    ----------
    comp : analysis.requirements.Compliance
        The modes held against the requirements.
    L : str
        The chapter's label prefix (``tab-<L>-requirements``).

    Returns
    -------
    object
        The table (margin positive inside the limit, in the limit's unit).
    """
    return cview.compliance_table(comp, f"tab-{L}-requirements", "Compliance of the modes with the stability "
                                  "requirements (margin: positive inside the limit, in the limit's unit).")


def compliance_summary(comp):
    """The compliance in words, :func:`analysis.present.compliance.summary_html`: counts, findings, assumptions.

    Parameters
    ----------
    comp : analysis.requirements.Compliance
        The modes held against the requirements.

    Returns
    -------
    object
        The summary's block.
    """
    return display.html_block(cview.summary_html(comp))


def requirements_chart(comp, modes, L: str):
    """The modes and the boundaries of the requirements evaluated on them (:func:`analysis.present.compliance.chart`).

    Parameters
    ----------
    comp : analysis.requirements.Compliance
        The modes held against the requirements.
    modes : analysis.numerics.modes.ModeTable
        The modes.
    L : str
        The chapter's label prefix (``fig-<L>-requirements``).

    Returns
    -------
    object
        The figure (s-plane near the origin, upper half).
    """
    return cview.chart(comp, modes, f"fig-{L}-requirements", "The modes of the model and the boundaries of the "
                       "requirements evaluated on it (s-plane near the origin, upper half; each line labelled with "
                       "its requirement id).")


def criteria_table(comp, L: str):
    """The requirements evaluated on the model, with their citations and readings.

    Parameters
    ----------
    comp : analysis.requirements.Compliance
        The modes held against the requirements (``evaluated_requirements``).
    L : str
        The chapter's label prefix (``tab-<L>-criteria``).

    Returns
    -------
    object
        The table (:func:`analysis.present.compliance.requirements_table`).
    """
    return cview.requirements_table(comp.evaluated_requirements(), f"tab-{L}-criteria", "The requirements evaluated "
                                    "on this model, with their citations, the quality of their reading, where they "
                                    "apply and the project's reading of their text (those that do not apply: the "
                                    "table of reasons above; every shipped requirement: docs/requirements.md).")


def coupling_table(cpl, L: str):
    """The eigenvalues with and without the coupling blocks of eq. (3.9), or why there are none.

    Parameters
    ----------
    cpl : analysis.review.Coupling or None
        The coupling section's result (``ReviewRun.coupling``); None for a model with only longitudinal or only
        lateral rigid-body states.
    L : str
        The chapter's label prefix (``tab-<L>-coupling``).

    Returns
    -------
    object
        The table (eigenvalues [1/s], relative change [-]) in order of the coupled real parts, or the note.
    """
    if cpl is None:
        return display.html_block("<p>The model has only longitudinal or only lateral rigid-body states: no "
                                  "coupling blocks.</p>")
    order = np.argsort(cpl.coupled.real)
    return display.table([[cpl.coupled[k], cpl.decoupled[k], cpl.shift[k]] for k in order],
                         ["coupled [1/s]", "coupling blocks removed [1/s]", "relative change [-]"],
                         f"tab-{L}-coupling", f"Eigenvalues with and without the coupling blocks of eq. (3.9); "
                         f"largest relative change {cpl.max_shift:.3f}.", spec=[".4f", ".4f", ".3f"])


def controllability_table(ctl: dict, L: str, n_states: int):
    """The numerical ranks of the controllability and observability matrices, then the PBH test eigenvalue by
    eigenvalue; or a note that the file gives neither B nor C.

    Parameters
    ----------
    ctl : dict
        The controllability section's result (``ReviewRun.controllability``: ``pbh``, and ``controllability``,
        ``observability`` (rank records) or ``not_formed`` (why a matrix was not formed)).
    L : str
        The chapter's label prefix (``tab-<L>-pbh``).
    n_states : int
        The model's number of states (the full rank).

    Returns
    -------
    object
        The paragraph of ranks (tolerance and singular values in the matrix's units) and the table, the
        deficient directions escaped; or the note.
    """
    if not ctl:
        return display.html_block("<p>No B and no C in the file: nothing to test.</p>")
    parts = []
    for name in ("controllability", "observability"):
        if name in ctl:
            rk = ctl[name]
            parts.append(f"{name} matrix: numerical rank {rk.rank} of {n_states} (SVD, rows equilibrated, "
                         f"tolerance {rk.tol:.2e}, singular values from {rk.singular_values.max():.3g} to "
                         f"{rk.singular_values.min():.3g})")
    parts += [f"{name} matrix: {T(why)}" for name, why in ctl.get("not_formed", {}).items()]
    pbh = ctl["pbh"]
    table = display.table(user_text_columns(pbh.rows(), pbh.COLUMNS, ["deficient directions (dominant states)"]),
                          pbh.COLUMNS, f"tab-{L}-pbh", "PBH test, eigenvalue by eigenvalue.",
                          spec=[".4f", ".0f", ".0f", "", ".0f", "", ""])
    ranks = ("<p>" + "; ".join(parts)[:1].upper() + "; ".join(parts)[1:] + ".</p>") if parts else ""
    return display.html_block(ranks + table._repr_html_())
