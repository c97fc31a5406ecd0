"""The review chapter's sections as displayable blocks: tables, figures and notes of one model file's review."""

from __future__ import annotations

import numpy as np

from analysis.base.config import HOVER_SPEED, POWER_FULL_MAX_STATES
from analysis.numerics.matrixstudy import closest_to_axis
from analysis.numerics.modes import DEFECTIVE_CONDITION
from analysis.present import compliance as cview
from analysis.present import display
from analysis.present.display import user_text as T
from analysis.present.display import user_text_columns
from analysis.present.figures import near_axis_limit, plot_modes
from analysis.present.reviewtables import FIT_COLUMNS, fit_rows, top_detectors
from analysis.review import LocalizationRow
from analysis.review.sections.responses import BANDWIDTH_COLUMNS, DOUBLING_COLUMNS, HEAVE_COLUMNS

__all__ = ["state_labels", "column_blocks", "heading", "file_table", "matrix_a", "matrix_b", "conversion",
           "states_table", "fit_table", "accuracy_note", "trim_rows", "TRIM_COLUMNS", "trim_table", "sanity_table",
           "sign_columns", "signs_table", "reduction_note", "controls_table", "dominance_table", "paths_note",
           "modes_table", "modes_figure", "modes_summary", "compliance_table", "compliance_summary",
           "requirements_chart", "criteria_table", "coupling_table", "controllability_table", "responses_note",
           "response_figures", "response_tables", "bode_figure", "on_axis_tables", "heave_figure", "published_note",
           "power_note", "power_table", "false_alarms", "uncovered_note"]

#: Headers of :func:`trim_rows`.
TRIM_COLUMNS = ["quantity", "unit", "fit of the consistent set", "1σ of the fit", "used below", "from"]


def _joined(blocks) -> str:
    return "".join(b._repr_html_() for b in blocks)


def state_labels(model, units) -> tuple[list, list]:
    """Row and column labels of a matrix over the states: ``d<state>/dt [unit/s]`` and ``<state> [unit]``.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (its state names).
    units : sequence of str
        One unit per state (the review's, ``model.state_units``, or the file's, ``model.file_units("states")``).

    Returns
    -------
    (list of Markup, list of Markup)
        The row labels (a unit ending in ``/s`` becomes ``/s^2``, any other gains ``/s``) and the column labels,
        escaped (user text).
    """
    rows = [T(f"d{s}/dt [{u[:-2] + '/s^2' if u.endswith('/s') else u + '/s'}]") for s, u in zip(model.states, units)]
    cols = [T(f"{s} [{u}]") for s, u in zip(model.states, units)]
    return rows, cols


def column_blocks(n: int) -> list[list[int]]:
    """The columns of an n-state matrix in blocks of at most six, so that a wide model fits the page.

    Parameters
    ----------
    n : int
        Number of states [-].

    Returns
    -------
    list of list of int
        The column indices of each block, in order.
    """
    return [list(range(k, min(k + 6, n))) for k in range(0, n, 6)]


def heading(model, file_name: str):
    """The chapter's heading: the model file's name and its title (both user text, escaped).

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (its title).
    file_name : str
        The model file's name (without its folder).

    Returns
    -------
    object
        A displayable block: ``<h1>`` and the title paragraph.
    """
    return display.html_block(f"<h1>Review of the model file {T(file_name)}</h1>"
                              f'<p class="review-title">{T(model.title)}</p>')


def file_table(model, file_name: str, L: str):
    """What the model file declares: title, source, units, velocity terms, rotor direction, counts.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model.
    file_name : str
        The model file's name.
    L : str
        The chapter's label prefix (``tab-<L>-file``).

    Returns
    -------
    object
        The table (field, value).
    """
    meta_rows = [["file", T(file_name)], ["title", T(model.title)], ["source", T(model.source)],
                 ["unit system", T(model.units)], ["velocity terms in Xq, Zq, Yr ...", T(model.velocity_terms)],
                 ["rotor direction (seen from above)", T(model.rotor_rotation or "not declared")],
                 ["states", model.n_states], ["inputs", len(model.inputs)],
                 ["outputs (rows of C)", len(model.outputs)], ["published values asserted", len(model.published)]]
    if model.meta.get("inputs_without_B"):
        meta_rows.append(["inputs named without B", T(", ".join(s for s, _ in model.meta["inputs_without_B"]))])
    return display.table(meta_rows, ["field", "value"], f"tab-{L}-file", "What the model file declares.")


def matrix_a(model, L: str):
    """The state matrix A as the file gives it, in its own units, in column blocks of at most six states.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (``file_matrix("A")``, the file's units and the matrix's source).
    L : str
        The chapter's label prefix (``tab-<L>-A``, ``tab-<L>-A-2`` ...).

    Returns
    -------
    object
        One block holding the tables.
    """
    rows, cols_lbl = state_labels(model, model.file_units("states"))
    blocks = column_blocks(model.n_states)
    out = [display.matrix(model.file_matrix("A")[:, cols], rows, [cols_lbl[j] for j in cols],
                          f"tab-{L}-A" + (f"-{b + 1}" if b else ""),
                          f"State matrix A as read from the file, in its own units ({T(model.sources.get('A', ''))})"
                          + (f", columns {cols[0] + 1}-{cols[-1] + 1}" if len(blocks) > 1 else "") +
                          ". The entry in row i, column j has the unit of the derivative of state i per unit of "
                          "state j.", spec=".5g") for b, cols in enumerate(blocks)]
    return display.html_block(_joined(out))


def matrix_b(model, L: str):
    """The input matrix B in the file's units, or a note that the file gives none.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model.
    L : str
        The chapter's label prefix (``tab-<L>-B``).

    Returns
    -------
    object
        The table, or the note (an A-only model: controllability not reviewed).
    """
    if not model.B.size:
        return display.html_block("<p>The file gives no input matrix B (an A-only model): controllability is not "
                                  "reviewed.</p>")
    rows, _cols = state_labels(model, model.file_units("states"))
    return display.matrix(model.file_matrix("B"), rows,
                          [T(f"{s} [{u}]") for s, u in zip(model.inputs, model.file_units("inputs"))],
                          f"tab-{L}-B", f"Input matrix B, in the file's units ({T(model.sources.get('B', ''))}).",
                          spec=".5g")


def conversion(model, L: str):
    """The units the review converts (:mod:`analysis.io.conversion`): said, with A scaled to the review's units.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (``conversion``, the scaled ``A``).
    L : str
        The chapter's label prefix (``tab-<L>-A-converted`` ...).

    Returns
    -------
    object or None
        One block with the note and the tables; None when the file declares the review's own units.
    """
    if model.conversion is None:
        return None
    rows_lbl, cols_lbl = state_labels(model, model.state_units)
    blocks = column_blocks(model.n_states)
    out = [display.html_block(f"<p>The file declares units other than those the review works in (rad, rad/s and "
                              f"the {T(model.units)} velocity and length units): {T(model.conversion.summary())}, "
                              "with S, T the diagonal factors from each file unit to the review's. The review judges "
                              "the scaled entries below; each entry's accuracy is scaled with it by |S_i/S_j|. The "
                              "tables of the file above keep its own values and units.</p>")]
    out += [display.matrix(model.A[:, cols], rows_lbl, [cols_lbl[j] for j in cols],
                           f"tab-{L}-A-converted" + (f"-{b + 1}" if b else ""),
                           "State matrix A converted to the review's units, A' = S A S^-1"
                           + (f", columns {cols[0] + 1}-{cols[-1] + 1}" if len(blocks) > 1 else "") + ".",
                           spec=".5g") for b, cols in enumerate(blocks)]
    return display.html_block(_joined(out))


def states_table(model, st, L: str):
    """The states of the model, each with its unit and kind (rigid-body or extra).

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model.
    st : analysis.review.Structure
        The structure section's result (``ReviewRun.structure``).
    L : str
        The chapter's label prefix (``tab-<L>-states``).

    Returns
    -------
    object
        The table (state, unit, kind).
    """
    return display.table([[T(s), T(u), k] for s, u, k in st.rows(model)], ["state", "unit", "kind"],
                         f"tab-{L}-states", f"States of the model: {len(st.rigid)} rigid-body, {len(st.extra)} extra.")


def fit_table(est, rv, L: str):
    """The gravity and kinematic entries and the declared trim against the trim the largest consistent set implies.

    Parameters
    ----------
    est : analysis.review.TrimEstimate
        The trim section's result (``ReviewRun.trim``).
    rv : analysis.review.Review
        What the review found (the declared trim, the structure).
    L : str
        The chapter's label prefix (``tab-<L>-fit``).

    Returns
    -------
    object
        The table of :data:`analysis.present.reviewtables.FIT_COLUMNS` (values in each observation's unit); its
        caption says why no trim was inferred, or that no majority is consistent, or how many are at fault.
    """
    return display.table(
        fit_rows(est, rv.declared), FIT_COLUMNS, f"tab-{L}-fit",
        "Gravity and kinematic entries (and the declared trim) against the trim the largest consistent set "
        "implies; the allowance is the observation's accuracy plus the propagated uncertainty of the fit. "
        + (f"Not inferred: {T(est.reason)}." if rv.structure.not_euler else
           f"No consistent majority: {T(est.reason)}." if not est.majority else
           f"{len(est.at_fault)} at fault, {len(est.ambiguous)} ambiguous."),
        spec=["", "", ".6g", ".6g", ".2e", ".1e", ".2f", "", ""])


def accuracy_note(model, rv):
    """The accuracy rule of the entries of A, and the checks that do not apply with their reasons.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (``accuracy_rule``).
    rv : analysis.review.Review
        What the review found (``not_applicable``).

    Returns
    -------
    object
        The paragraphs.
    """
    return display.html_block(f"<p>Accuracy of the entries of A: {T(model.accuracy_rule.get('A', 'not recorded'))}. "
                              "Each entry's check uses its own accuracy.</p>"
                              + "".join(f"<p>Not applicable: {T(k)}: {T(v)}.</p>"
                                        for k, v in rv.not_applicable.items()))


def trim_rows(rv, est) -> list[list]:
    """The trim: per quantity the fit of the consistent set, its 1-sigma, the value used and where it comes from.

    Parameters
    ----------
    rv : analysis.review.Review
        What the review found (``trim``, ``trim_source``, the structure's velocity and acceleration units).
    est : analysis.review.TrimEstimate
        The trim section's result.

    Returns
    -------
    list of list
        Rows of :data:`TRIM_COLUMNS` for theta0, phi0 [deg], g [the system's acceleration unit] and U0, V0, W0 [its
        velocity unit]; the velocities have no fit (nan).
    """
    st = rv.structure
    rows = []
    for k in ("theta0", "phi0", "g", "U0", "V0", "W0"):
        unit = "deg" if k in ("theta0", "phi0") else (st.accel if k == "g" else st.velocity)
        val = np.degrees(rv.trim[k]) if unit == "deg" else rv.trim[k]
        fit = (np.degrees(getattr(est, k)) if unit == "deg" else getattr(est, k)) if k in ("theta0", "phi0", "g") \
            else float("nan")
        sig = est.sigma.get(k, float("nan"))
        sig = np.degrees(sig) if unit == "deg" else sig
        rows.append([k, unit, fit, sig, val, T(rv.trim_source[k])])
    return rows


def trim_table(rv, est, L: str):
    """The trim the review uses, fitted to the matrix and as declared (:func:`trim_rows`).

    Parameters
    ----------
    rv : analysis.review.Review
        What the review found (the trim, the flight regime).
    est : analysis.review.TrimEstimate
        The trim section's result.
    L : str
        The chapter's label prefix (``tab-<L>-trim``).

    Returns
    -------
    object
        The table; its caption says the regime the model is read in.
    """
    return display.table(trim_rows(rv, est), TRIM_COLUMNS, f"tab-{L}-trim",
                         f"The trim: fitted to the matrix, and the values the review uses (declared where the file "
                         f"gives them). Read as a {rv.flight} model (trim speed below {HOVER_SPEED:g} m/s is "
                         "hover, unless the file declares it).", spec=["", "", ".6g", ".2e", ".6g", ""])


def sanity_table(table, L: str):
    """Gravity, kinematic, velocity terms and structural zeros of the rigid-body entries, expected against the file.

    Parameters
    ----------
    table : analysis.helicopter.sanity.SanityTable
        The sanity section's result (``ReviewRun.sanity``).
    L : str
        The chapter's label prefix (``tab-<L>-sanity``).

    Returns
    -------
    object
        The table of ``table.COLUMNS``, the entry, form and unit escaped.
    """
    return display.table(user_text_columns(table.rows(), table.COLUMNS, ["entry", "general form", "unit"]),
                         table.COLUMNS, f"tab-{L}-sanity", "Gravity, kinematic, velocity terms and structural zeros "
                         "of the rigid-body entries: expected from the trim against the file.",
                         spec=["", "", "", "", ".5g", ".5g", ".2e", ".2e", "", ""])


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


def responses_note(resp):
    """The response time and the inputs whose responses follow, or that the file gives no B.

    Parameters
    ----------
    resp : analysis.review.sections.responses.ResponseReview or None
        The responses to the controls (None without B).

    Returns
    -------
    object
        The paragraph (response time [s], each input with its unit and kind).
    """
    if resp is None:
        return display.html_block("<p>The file gives no input matrix B: no response to the controls.</p>")
    return display.html_block(
        f"<p>Response time {resp.responses.T:g} s: {T(resp.responses.rule)}. Inputs: "
        + ", ".join(f"{T(r.input)} [{T(r.input_unit)}] ({T(r.kind)})" for r in resp.responses) + ".</p>")


def response_figures(resp, L: str):
    """Per input, the response of the rigid-body states to a unit step and to a unit doublet.

    Parameters
    ----------
    resp : analysis.review.sections.responses.ResponseReview or None
        The responses to the controls.
    L : str
        The chapter's label prefix (``fig-<L>-response-1`` ...).

    Returns
    -------
    object or None
        One block holding a figure per input (responses per unit input against time [s]); None without inputs.
    """
    figs = []
    for j, r in enumerate(resp.responses if resp is not None else []):
        fig, axes = display.new_figure(len(r.groups()), 2, figsize=(7.0, 0.6 + 1.9 * len(r.groups())),
                                       squeeze=False)
        r.plot(axes, label=display.mpl_text)
        figs.append(display.figure(fig, f"fig-{L}-response-{j + 1}",
                                   f"Response of the rigid-body states to a unit step (left) and a unit doublet "
                                   f"(right) of {T(r.input)} [{T(r.input_unit)}], per unit input."))
    return display.html_block(_joined(figs)) if figs else None


def response_tables(resp, L: str):
    """What the step responses show per input and state, and the unstable modes' times to double.

    Parameters
    ----------
    resp : analysis.review.sections.responses.ResponseReview or None
        The responses to the controls.
    L : str
        The chapter's label prefix (``tab-<L>-responses``, ``tab-<L>-doubling``).

    Returns
    -------
    object or None
        The table (control power, initial slope, response after 1 s and 3 s, per unit input), with the table of
        the times to double [s] when a mode is unstable; None without B.
    """
    if resp is None:
        return None
    out = display.table(user_text_columns(resp.responses.rows(), resp.responses.COLUMNS,
                                          ["input", "state", "unit of the response"]),
                        resp.responses.COLUMNS, f"tab-{L}-responses",
                        "What the step responses show, per input and state: the control power (the entry of B), "
                        "the initial slope read off the step response (equal to it but for the difference "
                        "formula's error, a few hundredths of the step squared), and the response after 1 s and "
                        "3 s (units per unit input).", spec=["", "", "", ".4g", ".4g", ".4g", ".4g"])
    if resp.responses.doubling:
        out = display.html_block(out._repr_html_() + display.table(
            user_text_columns(resp.doubling_rows(), DOUBLING_COLUMNS, ["mode"]), DOUBLING_COLUMNS,
            f"tab-{L}-doubling", "Unstable modes and their times to double, ln 2 / Re λ: the divergence the "
            "responses show.", spec=["", ".4g", ".3g"])._repr_html_())
    return out


def bode_figure(resp, L: str):
    """Bode plots of the on-axis responses, or a note that no input is of a known kind.

    Parameters
    ----------
    resp : analysis.review.sections.responses.ResponseReview or None
        The responses to the controls (``on_axis``).
    L : str
        The chapter's label prefix (``fig-<L>-bode``).

    Returns
    -------
    object
        The figure (gain [dB] and phase [deg] against frequency [rad/s]), or the note.
    """
    oa = resp.on_axis if resp is not None else []
    if not oa:
        return display.html_block("<p>No input of a known kind (collective, longitudinal or lateral cyclic, pedals): "
                                  "no on-axis response. A declared kind of input would give one.</p>")
    fig, axes = display.new_figure(2, len(oa), figsize=(7.0, 4.4), squeeze=False)
    for k, o in enumerate(oa):
        o.plot(axes[0, k], axes[1, k], label=display.mpl_text)
    return display.figure(fig, f"fig-{L}-bode", "Bode plots of the on-axis responses, in the sense in which each "
                          "input moves the aircraft the positive way (a leading minus: the model's response "
                          "negated); markers: the bandwidth frequencies of the attitude responses.")


def on_axis_tables(resp, L: str):
    """Bandwidth and phase delay of the attitude and heading responses, and the climb rate's first-order fit.

    Parameters
    ----------
    resp : analysis.review.sections.responses.ResponseReview or None
        The responses to the controls.
    L : str
        The chapter's label prefix (``tab-<L>-bandwidth``, ``tab-<L>-heave``).

    Returns
    -------
    object or None
        One block with the tables by the definitions of ADS-33E-PRF (frequencies [rad/s], delays [s]); None when
        neither has a row.
    """
    if resp is None or not (resp.bandwidth_rows() or resp.heave_rows()):
        return None
    parts = []
    if resp.bandwidth_rows():
        parts.append(display.table(user_text_columns(resp.bandwidth_rows(), BANDWIDTH_COLUMNS, ["response", "note"]),
                                   BANDWIDTH_COLUMNS,
                                   f"tab-{L}-bandwidth", "Bandwidth and phase delay of the attitude and heading "
                                   "responses by the definitions of ADS-33E-PRF "
                                   "(analysis/data/ads33e_definitions.toml); a dash: not defined by the curve (note).",
                                   spec=["", "", ".4g", ".4g", ".4g", ".4g", ".4g", ".3g", ""]))
    if resp.heave_rows():
        parts.append(display.table(user_text_columns(resp.heave_rows(), HEAVE_COLUMNS, ["response"]),
                                   [c.replace("[unit]", f"[{T(resp.heave.unit)}]") for c in HEAVE_COLUMNS],
                                   f"tab-{L}-heave", "First-order equivalent climb-rate response to collective, "
                                   "fitted to the step response (ADS-33E-PRF's height response).",
                                   spec=["", "", ".4g", ".4g", ".3g", ".4f", ".3g"]))
    return display.html_block(_joined(parts))


def heave_figure(resp, L: str):
    """The climb-rate response to a unit collective step and its first-order equivalent.

    Parameters
    ----------
    resp : analysis.review.sections.responses.ResponseReview or None
        The responses to the controls (``heave``).
    L : str
        The chapter's label prefix (``fig-<L>-heave``).

    Returns
    -------
    object or None
        The figure over the fit's window (time [s]); None without a collective input.
    """
    if resp is None or resp.heave is None:
        return None
    fig, ax = display.new_figure(figsize=(5.0, 2.6))
    resp.heave.plot(ax, label=display.mpl_text)
    return display.figure(fig, f"fig-{L}-heave", "Climb-rate response to a unit collective step and its first-order "
                          "equivalent, over the fit's window.")


def published_note(model):
    """How many published values are asserted, and the file's values without a kind (not asserted).

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (``published``, ``values``).

    Returns
    -------
    object
        The paragraph.
    """
    plain = [k for k in model.values if k not in {p.key for p in model.published}]
    return display.html_block(f"<p>{len(model.published)} published values asserted."
                              + (f" Values in the file without a kind, not asserted by the generic review: "
                                 f"{T(', '.join(plain))}.</p>" if plain else "</p>"))


def power_note(model, samples, power):
    """Whether every planted error of each class is planted in A, or a seeded sample of each (a large model).

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (its states).
    samples : int or None
        The sample size per class [-] (:func:`analysis.review.power_samples`); None: every error.
    power : analysis.review.PowerResult
        The check-power study (``sampled``: per class the number of errors and the number planted).

    Returns
    -------
    object
        The narrative (markdown).
    """
    return display.md(
        f"The model has {len(model.states)} states: "
        + ("every error of each class is planted in A." if samples is None else
           f"more than {POWER_FULL_MAX_STATES}, so a seeded sample of at most {samples} errors of each class is "
           "planted in A (of " + ", ".join(f"{n} {c}" for c, (n, _k) in power.sampled.items()) + "); the "
           "fractions below are estimates of the whole study's. B's classes are planted whole."))


def power_table(power, power_b, L: str):
    """Planted transcription errors per class: detected, and what the new failures name.

    Parameters
    ----------
    power : analysis.review.PowerResult
        The check-power study of A (``localization_rows``).
    power_b : list of analysis.review.LocalizationRow
        B's error classes (:func:`analysis.review.control_power`), the rows after A's.
    L : str
        The chapter's label prefix (``tab-<L>-power``).

    Returns
    -------
    object
        The table of ``LocalizationRow.COLUMNS`` (counts [-] and the detected fraction [-]).
    """
    return display.table([[T(r.error_class), *r.counts()] for r in power.localization_rows() + power_b],
                         LocalizationRow.COLUMNS, f"tab-{L}-power",
                         "Planted transcription errors, per class: detected by the review's checks, and what the new "
                         "failures name: the planted entry only (for a swap of rows or columns, entries within "
                         "them), the planted entry with other entries (at fault or ambiguous), or only correct "
                         "entries; the last column counts the correct entries named, in all.",
                         spec=["", ".0f", ".0f", ".0f", ".3f", ".0f", ".0f", ".0f"])


def false_alarms(power):
    """The checks that fail on the model as given (false alarms of the review, or errors in the file).

    Parameters
    ----------
    power : analysis.review.PowerResult
        The check-power study (``baseline_fail``).

    Returns
    -------
    object
        The paragraph.
    """
    fa = power.baseline_fail
    return display.html_block(f"<p>False alarms on the model as given: {len(fa)}"
                              + (f" ({T(', '.join(fa))}: a failed check on the file itself is either an error in "
                                 "the file or a false alarm of the review; the failed checks above say which "
                                 "entries they name)" if fa else "") + ".</p>")


def uncovered_note(model, power):
    """The entries where no planted error was detected, and the checks that detect most per class.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (its states and A).
    power : analysis.review.PowerResult
        The check-power study (``uncovered``, ``detectors``).

    Returns
    -------
    object
        The two paragraphs.
    """
    unc = [f"({i + 1},{j + 1}) d{model.states[i]}/d{model.states[j]}" for i, j in power.uncovered]
    top = top_detectors(power.detectors, 3)
    return display.html_block(
        f"<p>Entries where no planted sign flip, decimal shift or digit swap was detected ({len(unc)} of "
        f"{int(np.count_nonzero(model.A))} non-zero entries): {T(', '.join(unc)) if unc else 'none'}. A reviewer "
        "must check these by other means (the source's own derivation, an independent model).</p>"
        "<p>Checks that detect most, per class: "
        + "; ".join(f"{T(c)}: " + ", ".join(f"{T(k.removeprefix('review.'))} ({n})" for k, n in v)
                    for c, v in top.items() if v) + ".</p>")
