"""The review's first sections: the file, its matrices in its own units and converted, the states, the trim."""

from __future__ import annotations

import numpy as np

from analysis.base.config import HOVER_SPEED
from analysis.present import display
from analysis.present.display import user_text as T
from analysis.present.display import user_text_columns
from analysis.present.reviewtables import FIT_COLUMNS, fit_rows

__all__ = ["state_labels", "column_blocks", "heading", "file_table", "matrix_a", "matrix_b", "conversion",
           "states_table", "fit_table", "accuracy_note", "trim_rows", "TRIM_COLUMNS", "trim_table", "sanity_table"]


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
