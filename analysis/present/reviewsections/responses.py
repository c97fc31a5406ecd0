"""The review's last sections: responses to the controls, published values, the check power."""

from __future__ import annotations

import numpy as np

from analysis.base.config import POWER_FULL_MAX_STATES
from analysis.present import display
from analysis.present.display import user_text as T
from analysis.present.display import user_text_columns
from analysis.present.reviewtables import top_detectors
from analysis.review import LocalizationRow
from analysis.review.sections.responses import BANDWIDTH_COLUMNS, DOUBLING_COLUMNS, HEAVE_COLUMNS
from analysis.present.reviewsections.file import (
    _joined,
)

__all__ = ["responses_note", "response_figures", "response_tables", "bode_figure", "on_axis_tables", "heave_figure",
           "published_note", "power_note", "power_table", "false_alarms", "uncovered_note"]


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
