# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %%
# Review of one model file; one source for every reviewed model. The model file comes from the environment
# variable ROTORSTAB_MODEL, the chapter id from ROTORSTAB_CHAPTER_ID (default review_<file stem>). Everything read
# from the file is user input and reaches the page through analysis.present.display.user_text (escaped, no markdown, no
# math).
import os
from pathlib import Path

import numpy as np

from analysis.present import display
from analysis.base.checks import CheckLog
from analysis.present.display import user_text as T
from analysis.present.display import user_text_columns
from analysis.present.figures import near_axis_limit, plot_modes
from analysis.numerics.matrixstudy import closest_to_axis
from analysis.io import load_model
from analysis.numerics.modes import DEFECTIVE_CONDITION
from analysis.base.checks import safe_id
from analysis.base.config import HOVER_SPEED, POWER_FULL_MAX_STATES
from analysis.review import LocalizationRow, check_power, control_power, power_samples, ReviewRun
from analysis.present.reviewtables import FIT_COLUMNS, fit_rows, top_detectors

MODEL = os.environ.get("ROTORSTAB_MODEL")
if not MODEL:
    raise RuntimeError("set ROTORSTAB_MODEL to the model file to review (a .toml or .mat file)")
model = load_model(MODEL)
CHAPTER = os.environ.get("ROTORSTAB_CHAPTER_ID") or f"review_{safe_id(model.name)}"
L = safe_id(CHAPTER).replace("_", "-")  # label prefix of this chapter's tables and figures
log = CheckLog(CHAPTER)
run = ReviewRun(model, log, full=True)  # the review's sections in order, with coupling and controllability
rv = run.review
N = model.n_states
rows_lbl = [T(f"d{s}/dt [{u[:-2] + '/s^2' if u.endswith('/s') else u + '/s'}]")
            for s, u in zip(model.states, model.state_units)]
cols_lbl = [T(f"{s} [{u}]") for s, u in zip(model.states, model.state_units)]
# the file's own units, for the matrices as the file gives them (the same as the above unless it declares deg ...)
file_rows_lbl = [T(f"d{s}/dt [{u[:-2] + '/s^2' if u.endswith('/s') else u + '/s'}]")
                 for s, u in zip(model.states, model.file_units("states"))]
file_cols_lbl = [T(f"{s} [{u}]") for s, u in zip(model.states, model.file_units("states"))]
display.html_block(f"<h1>Review of the model file {T(Path(MODEL).name)}</h1>"
                   f'<p class="review-title">{T(model.title)}</p>')

# %% [markdown]
# This chapter is generated from the model file alone by the project's generic review (`analysis.review`, source
# `chapters/model_review.py`): the same checks for every model, with the file's own published values asserted at
# the end. How to read it: a **pass** holds within the stated tolerance; an **erratum** does not hold and the
# file records why (a known finding); a **fail** does not hold and nothing explains it. The last section says how
# much a pass is worth: which planted transcription errors these checks catch.
#
# ## The model file

# %%
meta_rows = [["file", T(Path(MODEL).name)], ["title", T(model.title)], ["source", T(model.source)],
             ["unit system", T(model.units)], ["velocity terms in Xq, Zq, Yr ...", T(model.velocity_terms)],
             ["rotor direction (seen from above)", T(model.rotor_rotation or "not declared")],
             ["states", N], ["inputs", len(model.inputs)], ["outputs (rows of C)", len(model.outputs)],
             ["published values asserted", len(model.published)]]
if model.meta.get("inputs_without_B"):
    meta_rows.append(["inputs named without B", T(", ".join(s for s, _ in model.meta["inputs_without_B"]))])
display.table(meta_rows, ["field", "value"], f"tab-{L}-file", "What the model file declares.")

# %%
# A in column blocks of at most six states, so that a wide model fits the page
blocks = [list(range(k, min(k + 6, N))) for k in range(0, N, 6)]
out = [display.matrix(model.file_matrix("A")[:, cols], file_rows_lbl, [file_cols_lbl[j] for j in cols],
                      f"tab-{L}-A" + (f"-{b + 1}" if b else ""),
                      f"State matrix A as read from the file, in its own units ({T(model.sources.get('A', ''))})"
                      + (f", columns {cols[0] + 1}-{cols[-1] + 1}" if len(blocks) > 1 else "") +
                      ". The entry in row i, column j has the unit of the derivative of state i per unit of state j.",
                      spec=".5g") for b, cols in enumerate(blocks)]
display.html_block("".join(t._repr_html_() for t in out))

# %%
if model.B.size:
    out = display.matrix(model.file_matrix("B"), file_rows_lbl,
                         [T(f"{s} [{u}]") for s, u in zip(model.inputs, model.file_units("inputs"))],
                         f"tab-{L}-B", f"Input matrix B, in the file's units ({T(model.sources.get('B', ''))}).",
                         spec=".5g")
else:
    out = display.html_block("<p>The file gives no input matrix B (an A-only model): controllability is not "
                             "reviewed.</p>")
out

# %%
# declared units the review converts (analysis.io.conversion): said, with the scaled A the checks judge
conv_out = []
if model.conversion is not None:
    conv_out = [display.html_block(f"<p>The file declares units other than those the review works in (rad, rad/s and "
                              f"the {T(model.units)} velocity and length units): {T(model.conversion.summary())}, "
                              "with S, T the diagonal factors from each file unit to the review's. The review judges "
                              "the scaled entries below; each entry's accuracy is scaled with it by |S_i/S_j|. The "
                              "tables of the file above keep its own values and units.</p>")]
    conv_out += [display.matrix(model.A[:, cols], rows_lbl, [cols_lbl[j] for j in cols],
                                f"tab-{L}-A-converted" + (f"-{b + 1}" if b else ""),
                                "State matrix A converted to the review's units, A' = S A S^-1"
                                + (f", columns {cols[0] + 1}-{cols[-1] + 1}" if len(blocks) > 1 else "") + ".",
                                spec=".5g") for b, cols in enumerate(blocks)]
display.html_block("".join(t._repr_html_() for t in conv_out)) if conv_out else None

# %% [markdown]
# ## Structure
#
# The rigid-body states of eq. (3.8), $u, w, q, \theta, v, p, r, \phi$, are recognised by name, in any order;
# every other state is an extra state (flapping, stabilizer bar, inflow, rotor speed, governor ...). The gravity
# and kinematic sanity check concerns the rigid-body entries only; extra states enter the modes, the coupling and
# the controllability analysis. Before any trim is inferred, the kinematic rows are held against the form of
# body-axis Euler angles, eqs. (3.12)-(3.13) (`analysis.review.eulerform`): $\dot\theta$ carries $q$ and $r$ with
# coefficients of magnitude at most 1, $\dot\phi$ carries $p$ with the coefficient 1, $q$ and $r$, the attitude
# columns enter only through trim rates, every other column is zero, each within the entry's accuracy. Two or more
# entries off that form, not each undone by one known transcription error, say that the states are not Euler
# angles: the gravity and kinematic checks and the trim inference then do not apply, and no entry is blamed.

# %%
st = run.structure()
display.table([[T(s), T(u), k] for s, u, k in st.rows(model)], ["state", "unit", "kind"], f"tab-{L}-states",
              f"States of the model: {len(st.rigid)} rigid-body, {len(st.extra)} extra.")

# %%
log.table()

# %% [markdown]
# ## Trim
#
# The gravity and kinematic entries of eqs. (3.10)-(3.13) depend only on the trim attitudes and on $g$:
# $-g\cos\theta_0$ at $(\dot u, \theta)$, $-g\cos\phi_0\sin\theta_0$ at $(\dot w, \theta)$,
# $-g\sin\phi_0\cos\theta_0$ at $(\dot w, \phi)$, $-g\sin\phi_0\sin\theta_0$ at $(\dot v, \theta)$,
# $g\cos\phi_0\cos\theta_0$ at $(\dot v, \phi)$, $\cos\phi_0$ and $-\sin\phi_0$ in the $\dot\theta$ row,
# $\sin\phi_0\tan\theta_0$ and $\cos\phi_0\tan\theta_0$ in the $\dot\phi$ row. Up to nine numbers, and the
# declared trim values where the file gives them, carry three unknowns, so one mistyped number can be told from
# the rest. The review looks for the largest set of these observations that a single trim reproduces, each within
# its own accuracy plus what the fit's uncertainty propagates to it (leaving out one observation, then two, then
# three, and fitting every such subset), and refits on that set (`analysis.review.trimfit.robust_trim`). An observation
# outside every largest set is at fault: its check fails with the value the consistent trim implies and the
# transcription error that value matches (sign, decimal shift, swapped digits, truncation, the other unit
# system's $g$). One outside only some of them is ambiguous. A kept set must hold more than half of the
# observations and at least one beyond the unknowns; where none does, the review says so and names no single
# entry. The fitted $g$ must be standard gravity of the unit system within a relative tolerance that accepts
# every honest value (gravity varies by 0.5 % over the earth, sources round it) and rejects the other system's.
# The velocities $U_0, V_0, W_0$ sit in the velocity terms ($-W_0$ in $X_q/m$, $+U_0$ in $Z_q/m$, $-U_0$ in
# $Y_r/m$ ...) beside an aerodynamic derivative of unknown size, so where the file does not declare them they are
# only estimated (the aerodynamic part neglected, the median where several terms carry one).

# %%
est = run.trim()
display.table(fit_rows(est, rv.declared), FIT_COLUMNS, f"tab-{L}-fit",
              "Gravity and kinematic entries (and the declared trim) against the trim the largest consistent set "
              "implies; the allowance is the observation's accuracy plus the propagated uncertainty of the fit. " + (f"Not inferred: {T(est.reason)}." if st.not_euler else f"No consistent majority: {T(est.reason)}." if not est.majority else
                                f"{len(est.at_fault)} at fault, {len(est.ambiguous)} ambiguous."),
              spec=["", "", ".6g", ".6g", ".2e", ".1e", ".2f", "", ""])

# %%
display.html_block(f"<p>Accuracy of the entries of A: {T(model.accuracy_rule.get('A', 'not recorded'))}. "
                   "Each entry's check uses its own accuracy.</p>"
                   + "".join(f"<p>Not applicable: {T(k)}: {T(v)}.</p>" for k, v in rv.not_applicable.items()))

# %%
sysu = {"velocity": st.velocity, "accel": st.accel}
trim_rows = []
for k in ("theta0", "phi0", "g", "U0", "V0", "W0"):
    unit = "deg" if k in ("theta0", "phi0") else (st.accel if k == "g" else st.velocity)
    val = np.degrees(rv.trim[k]) if unit == "deg" else rv.trim[k]
    fit = (np.degrees(getattr(est, k)) if unit == "deg" else getattr(est, k)) if k in ("theta0", "phi0", "g") \
        else float("nan")
    sig = est.sigma.get(k, float("nan"))
    sig = np.degrees(sig) if unit == "deg" else sig
    trim_rows.append([k, unit, fit, sig, val, T(rv.trim_source[k])])
display.table(trim_rows, ["quantity", "unit", "fit of the consistent set", "1σ of the fit", "used below", "from"],
              f"tab-{L}-trim", f"The trim: fitted to the matrix, and the values the review uses (declared where "
              f"the file gives them). Read as a {rv.flight} model (trim speed below {HOVER_SPEED:g} m/s is "
              "hover, unless the file declares it).", spec=["", "", ".6g", ".2e", ".6g", ""])

# %%
log.table()

# %% [markdown]
# ## Sanity check of the rigid-body entries
#
# With the trim above, every gravity and kinematic entry must equal its general form within the entry's accuracy
# plus what the trim's own uncertainty propagates to it (`analysis.helicopter.sanity.sanity_check`). A velocity term is
# required to dominate its entry (at least two thirds of it) only where its velocity is declared and is at least
# a tenth of the trim speed. The structural zeros (moment rows in the attitude columns, the kinematic rows outside
# their terms) are judged together by a unit-free measure: setting every non-zero one to zero must move no
# eigenvalue by more than 1 %. Entries of extra states are not part of this table.

# %%
table = run.sanity()
display.table(user_text_columns(table.rows(), table.COLUMNS, ["entry", "general form", "unit"]), table.COLUMNS,
              f"tab-{L}-sanity", "Gravity, kinematic, velocity terms and structural zeros of the rigid-body "
              "entries: expected from the trim against the file.",
              spec=["", "", "", "", ".5g", ".5g", ".2e", ".2e", "", ""])

# %%
log.table()

# %% [markdown]
# ## Signs of the stability derivatives (Sect. 3.4)
#
# Sect. 3.4 argues a sign for each key stability derivative at hover and in forward flight
# (`analysis/data/derivatives_sect3_4.toml`). A matrix entry is the normalised derivative ($M_u/I_{yy}$; in the
# roll and yaw rows the $\Gamma$-combination of eq. (3.13), whose sign is that of $L_v$, $L_p$ ... when $I_{xz}$
# is small). Signs that depend on the rotor's direction are checked only when the file declares it.

# %%
signs = run.signs()
red = rv.reduction
sign_columns = ["derivative", "name", "entry", "value judged" + (" (reduced)" if red is not None else ""),
                "file's entry", "expected", "", "the text's argument, or why not checked"]
display.table(user_text_columns(signs, sign_columns, ["the text's argument, or why not checked"]), sign_columns,
              f"tab-{L}-signs",
              f"Derivative signs of Sect. 3.4 for a {rv.flight} model"
              + (", judged on the quasi-static reduction of the extra states." if red is not None else "."),
              spec=["", "", "", ".4g", ".4g", "", "", ""])

# %%
if red is None:
    out = display.html_block("<p>No extra states: the signs are those of the file's entries.</p>")
else:
    out = display.html_block(
        f"<p>With extra states, part of a rigid-body derivative can sit in the coupling to them (the rotor's pitch "
        f"and roll damping through the flap states, for example), so the signs are judged on the quasi-static "
        f"reduction A_rr - A_re A_ee<sup>-1</sup> A_er: {T(red.why())}.</p>")
out

# %%
log.table()

# %% [markdown]
# ## Control derivatives
#
# The linearized model's fourth category are the control derivatives (eq. (3.6): $X_{\theta_c}$, $X_{\theta_{1s}}$
# ...); Sect. 3.4 names the control powers $Z_{\theta_c}$, $M_{\theta_{1s}}$, $L_{\theta_{1c}}$ and
# $N_{\theta_{cr}}$. Their signs depend on each input's sign convention, which varies from house to house (stick
# forward or aft positive; $\theta_{1s}$ or $\delta_{lon}$; degrees, percent or inches of stick), so the review
# reads what each input is from the file's declaration (`[inputs.<name>]`: kind, positive sense, swashplate angle,
# unit), or its kind alone from a usual name (`delta_col`, `theta_1s`, `delta_ped` ...). The checks: the kinematic
# rows carry no control (eqs. (3.12)-(3.13)); the on-axis control power has the sign of the declared positive sense
# (collective up: an upward force, $Z < 0$ in body axes; stick forward: nose down, $M < 0$; right pedal: nose
# right, $N > 0$); a cyclic's force and moment are those of one disc tilt; and an entry of B against a
# control derivative the file publishes beside it is not off by the degree-radian factor 57.3. With extra states
# the control powers are judged on the quasi-static reduction $B_r - A_{re} A_{ee}^{-1} B_e$, as the stability
# derivatives are. Without a declared sense the table shows the sense the model implies and gives no verdict; an
# input of unknown kind is reviewed for structure only.

# %%
cdr = run.controls()
if not cdr.rows:
    out = display.html_block(f"<p>{T(cdr.note)}.</p>")
else:
    out = display.table([[T(x) if isinstance(x, str) else x for x in r] for r in cdr.table_rows()],
                        ["input", "unit", "kind", "known", "positive sense", "on-axis row",
                         "control power judged" + (" (reduced)" if cdr.reduced else "") + " [row unit/s per unit]",
                         "file's entry", "what a positive input does", "expected", "verdict or why none"],
                        f"tab-{L}-controls",
                        "Inputs of the model and their on-axis control powers"
                        + (", judged on the quasi-static reduction of the extra states." if cdr.reduced else "."),
                        spec=["", "", "", "", "", "", ".4g", ".4g", "", "", ""])
out

# %%
rat = cdr.ratio_rows()
if rat:
    ratio_columns = ["input", "on-axis row", "on-axis entry", "q row / on-axis [-]", "p row / on-axis [-]",
                     "r row / on-axis [-]"]
    out = display.table(user_text_columns(rat, ratio_columns, ["input"]), ratio_columns, f"tab-{L}-dominance",
                        "On-axis dominance of the cyclic and tail-rotor inputs: each off-axis moment entry over the "
                        "on-axis one (same unit: rad/s² per unit input). No verdict: the source cites no limit; they "
                        "are what a reviewer compares between models.", spec=["", "", ".4g", ".3g", ".3g", ".3g"])
else:
    out = display.html_block("<p>No dominance ratios: no cyclic or tail-rotor input of known kind has an off-axis "
                             "moment row in this model (a longitudinal model has no roll or yaw row).</p>")
out

# %%
out = display.html_block(f"<p>Where the inputs enter: {T(cdr.path_text())} The control powers above are those "
                         "of the quasi-static reduction, which adds the paths through the extra states.</p>"
                         if cdr.paths else "<p>No extra states: the inputs enter the rigid-body rows directly.</p>")
out

# %%
log.table()

# %% [markdown]
# ## Modes
#
# Modes are named from their participation factors (unit-free, `analysis.numerics.modes`) and the flight regime the
# trim section read: a rigid-body mode takes a name only when the model has every state the name speaks of and
# those states carry at least half of the mode (a short period needs w and q; at hover the oscillation of u and
# theta is the pitch-surge oscillation, which the source calls the phugoid by analogy); otherwise it is named by the
# states that carry it. A mode carried by the extra states for more than a third of its participation is named
# after them (and the rigid-body state it moves most), never after a rigid-body mode: a regressing flapping mode is
# not a phugoid. When the file's derivatives exclude the velocity terms
# (`velocity_terms = "excluded"`), $-W_0$, $+U_0$, $-U_0$ ... are added from the trim velocities first: the modes,
# the coupling and the controllability are those of the state matrix, not of the derivative table.

# %%
modes = run.modes()
display.table(user_text_columns(modes.rows(), modes.COLUMNS, ["mode", "dominant states"]), modes.COLUMNS,
              f"tab-{L}-modes",
              "Modes of the model, least stable first.",
              spec=["", "", ".4g", ".4f", ".4g", ".4g", ".4g", "", ""])

# %%
fig, axes = display.new_figure(1, 2, figsize=(7.0, 3.4))
plot_modes(axes, modes, label=display.mpl_text)
lim = near_axis_limit(list(modes))
axes[0].set_title("all modes")
axes[1].set_xlim(-lim, 0.25 * lim)
axes[1].set_title("near the imaginary axis")
axes[1].legend(loc="best", fontsize=6)
display.figure(fig, f"fig-{L}-eig", "Eigenvalues of the model (s-plane): left, all; right, enlarged near the "
               "imaginary axis.")

# %%
unstable = [md for md in modes if not md.stable and not md.neutral]
neutral = [md for md in modes if md.neutral]
closest = closest_to_axis(modes)
words = ("all stable" if not unstable and not neutral else
         "; ".join(f"{len(g)} {w}: " + ", ".join(T(md.name) for md in g)
                   for g, w in ((unstable, "unstable"), (neutral, "neutrally stable (zero real part, neither halving "
                                                                   "nor doubling)")) if g))
doubt = ""
if modes.uncertain:
    doubt = (f"<p><strong>The state matrix is defective or nearly so</strong>: {len(modes.uncertain)} of its "
             "eigenvalues have condition numbers of at least "
             f"{display.fmt(DEFECTIVE_CONDITION, '.2g')} (largest {display.fmt(max(md.condition for md in modes.uncertain), '.2g')}): "
             "their eigenvectors are not independent (a Jordan block, or close to one), so the participation "
             "factors and the names drawn from them are uncertain, and so are the eigenvalues themselves (to "
             "about the square root of the entries' accuracy). Modes marked uncertain: "
             + ", ".join(T(md.name) for md in modes.uncertain) + ".</p>")
display.html_block(
    f"<p>{len(modes)} modes; {words}. "
    f"Closest to the imaginary axis: {T(closest.name)} (real part {display.fmt(closest.eigenvalue.real)} 1/s).</p>"
    + doubt)

# %%
log.table()

# %% [markdown]
# ## Stability requirements
#
# The modes above are held against the certification and handling-qualities requirements of the shipped criteria
# (`analysis/data/criteria/`) and of the user's criteria folder (`CRITERIA` in the Makefile). A requirement applies
# by its flight regime, speed range and mode kind; the margin is how far the mode is inside its limit, in the
# limit's unit. A requirement that is not met is a finding about the aircraft, not a failed check of this review;
# a requirement whose limit could not be read from its document is listed, never evaluated. The chart shows the
# s-plane near the origin with the boundary of every requirement evaluated here: a mode meets a damping or
# time-to-double requirement when it lies left of its line.

# %%
from analysis.present import compliance as cview
from analysis.requirements import assert_claims, evaluate_review
from analysis.review.sections.heave import heave_of

comp = evaluate_review(rv, CHAPTER, heave=heave_of(rv))  # shipped criteria + $ROTORSTAB_CRITERIA; required: the file's + $ROTORSTAB_REQUIRE
reqs = comp.requirements
cview.log_rows(log, comp)
cview.compliance_table(comp, f"tab-{L}-requirements", "Compliance of the modes with the stability requirements "
                       "(margin: positive inside the limit, in the limit's unit).")

# %%
display.html_block(cview.summary_html(comp))

# %%
cview.chart(comp, modes, f"fig-{L}-requirements", "The modes of the model and the boundaries of the requirements "
            "evaluated on it (s-plane near the origin, upper half; each line labelled with its requirement id).")

# %%
assert_claims(model.published, comp, log)
cview.requirements_table(comp.evaluated_requirements(), f"tab-{L}-criteria", "The requirements evaluated on this "
                         "model, with their citations, the quality of their reading, where they apply and the project's "
                         "reading of their text (those that do not apply: the table of reasons above; every shipped "
                         "requirement: docs/requirements.md).")

# %%
log.table()

# %% [markdown]
# ## Coupling of the longitudinal and lateral blocks
#
# Eq. (3.9) partitions the rigid-body part of A into $A_{long}$, $A_{lat}$ and the coupling blocks
# $A_{long/lat}$, $A_{lat/long}$. Removing the coupling blocks gradually, $A_{diag} + (1-t)(A - A_{diag})$ for
# $t$ from 0 to 1, and tracking the roots pairs each root with its decoupled counterpart; a large change means a
# decoupled analysis would mislead. Extra states keep all their entries.

# %%
cpl = run.coupling()
if cpl is None:
    out = display.html_block("<p>The model has only longitudinal or only lateral rigid-body states: no coupling "
                             "blocks.</p>")
else:
    order = np.argsort(cpl.coupled.real)
    out = display.table([[cpl.coupled[k], cpl.decoupled[k], cpl.shift[k]] for k in order],
                        ["coupled [1/s]", "coupling blocks removed [1/s]", "relative change [-]"],
                        f"tab-{L}-coupling", f"Eigenvalues with and without the coupling blocks of eq. (3.9); "
                        f"largest relative change {cpl.max_shift:.3f}.", spec=[".4f", ".4f", ".3f"])
out

# %%
log.table()

# %% [markdown]
# ## Controllability and observability
#
# When the file gives B (or C), the rank of the controllability (observability) matrix is computed from its
# singular values, and the PBH test ($\mathrm{rank}[A - \lambda I, B] = n$ for every eigenvalue) names any
# deficient mode. The rank of the controllability matrix is unreliable for stiff models (its singular values span
# many decades); the PBH test is the one to read.

# %%
ctl = run.controllability()
if not ctl:
    out = display.html_block("<p>No B and no C in the file: nothing to test.</p>")
else:
    pbh = ctl["pbh"]
    parts = []
    for name in ("controllability", "observability"):
        if name in ctl:
            rk = ctl[name]
            parts.append(f"{name} matrix: numerical rank {rk.rank} of {N} (SVD, rows equilibrated, "
                         f"tolerance {rk.tol:.2e}, singular values from {rk.singular_values.max():.3g} to "
                         f"{rk.singular_values.min():.3g})")
    parts += [f"{name} matrix: {why}" for name, why in ctl.get("not_formed", {}).items()]
    display.html_block("<p>" + "; ".join(parts) + ".</p>")
    out = display.table(user_text_columns(pbh.rows(), pbh.COLUMNS, ["deficient directions (dominant states)"]),
                        pbh.COLUMNS,
                        f"tab-{L}-pbh", "PBH test, eigenvalue by eigenvalue.",
                        spec=[".4f", ".0f", ".0f", "", ".0f", "", ""])
out

# %%
log.table()

# %% [markdown]
# ## Responses to the controls
#
# What a reviewer looks at first: the response of the rigid-body states to a unit step and to a unit doublet of
# each input (python-control `forced_response`, exact for a constant input, the doublet by superposition of
# shifted steps; every state of the model takes part, the rigid-body ones are shown), over a time set by the
# slowest stable mode (`analysis.base.config.RESPONSE_TIME_CONSTANTS`, within `RESPONSE_TIME_MIN` and
# `RESPONSE_TIME_MAX`). The initial acceleration of each state is its entry of B, the control power; the table
# reads it back off the step response, and gives the response after 1 s and 3 s. An unstable mode's time to
# double is $\ln 2/\mathrm{Re}\,\lambda$.
#
# The on-axis frequency responses are those of pitch attitude to longitudinal cyclic, roll attitude to lateral
# cyclic, yaw rate to the pedals and climb rate to collective, for inputs whose kind the file declares or its
# name says (`analysis.numerics.responses.input_kind`); an input of no known kind has its time responses only. Each
# is taken in the sense in which the input moves the aircraft the positive way (nose up, right wing down, nose
# right, up), as handling-qualities criteria read it: where the model's positive input does the opposite, the
# response is negated, which moves its phase by 180° and leaves its gain. The phase is that of the factored
# transfer function, each pole and zero continuous in frequency, so that it tends to $-90°$ per order of the
# relative degree at high frequency. From these curves come the quantities ADS-33E-PRF defines
# (`analysis/data/ads33e_definitions.toml`): the phase-limited bandwidth (phase $-135°$), the gain-limited one
# (gain 6 dB above that at $\omega_{180}$, where the phase is $-180°$), their lesser, and the phase delay
# $\tau_p = -(\varphi(2\omega_{180}) + 180°)/(2\omega_{180})$, for the attitudes and the heading (the yaw rate
# integrated, $\dot\psi = r$ at hover); and the first-order equivalent climb-rate response to collective,
# $\dot h/\delta_{col} = K e^{-\tau s}/(T s + 1)$, fitted to the step response over its first 5 s. The climb
# rate is linearized about the review's trim from the Euler angles' body-to-earth rotation,
# $\dot h = u\sin\theta_0 - v\sin\phi_0\cos\theta_0 - w\cos\phi_0\cos\theta_0 + U_0\cos\theta_0\,\theta + \ldots$,
# which is $-w$ at hover. These are computed quantities: no verdict is given here (they are in `results.json`,
# `responses`, with their units).

# %%
from analysis.review.sections.responses import BANDWIDTH_COLUMNS, DOUBLING_COLUMNS, HEAVE_COLUMNS, review_responses

resp = review_responses(rv, log)
if resp is None:
    out = display.html_block("<p>The file gives no input matrix B: no response to the controls.</p>")
else:
    out = display.html_block(
        f"<p>Response time {resp.responses.T:g} s: {T(resp.responses.rule)}. Inputs: "
        + ", ".join(f"{T(r.input)} [{T(r.input_unit)}] ({T(r.kind)})" for r in resp.responses) + ".</p>")
out

# %%
figs = []
for j, r in enumerate(resp.responses if resp is not None else []):
    fig, axes = display.new_figure(len(r.groups()), 2, figsize=(7.0, 0.6 + 1.9 * len(r.groups())), squeeze=False)
    r.plot(axes, label=display.mpl_text)
    figs.append(display.figure(fig, f"fig-{L}-response-{j + 1}",
                               f"Response of the rigid-body states to a unit step (left) and a unit doublet "
                               f"(right) of {T(r.input)} [{T(r.input_unit)}], per unit input."))
display.html_block("".join(f._repr_html_() for f in figs)) if figs else None

# %%
if resp is not None:
    out = display.table(user_text_columns(resp.responses.rows(), resp.responses.COLUMNS,
                                          ["input", "state", "unit of the response"]),
                        resp.responses.COLUMNS, f"tab-{L}-responses",
                        "What the step responses show, per input and state: the control power (the entry of B), "
                        "the initial slope read off the step response (equal to it but for the difference "
                        "formula's error, a few hundredths of the step squared), and the response after 1 s and "
                        "3 s (units per unit input).", spec=["", "", "", ".4g", ".4g", ".4g", ".4g"])
    if resp.responses.doubling:
        out = display.html_block(out._repr_html_() + display.table(
            user_text_columns(resp.doubling_rows(), DOUBLING_COLUMNS, ["mode"]), DOUBLING_COLUMNS, f"tab-{L}-doubling",
            "Unstable modes and their times to double, ln 2 / Re λ: the divergence the responses show.",
            spec=["", ".4g", ".3g"])._repr_html_())
out if resp is not None else None

# %%
oa = resp.on_axis if resp is not None else []
if oa:
    fig, axes = display.new_figure(2, len(oa), figsize=(7.0, 4.4), squeeze=False)
    for k, o in enumerate(oa):
        o.plot(axes[0, k], axes[1, k], label=display.mpl_text)
    out = display.figure(fig, f"fig-{L}-bode", "Bode plots of the on-axis responses, in the sense in which each input "
                         "moves the aircraft the positive way (a leading minus: the model's response negated); "
                         "markers: the bandwidth frequencies of the attitude responses.")
else:
    out = display.html_block("<p>No input of a known kind (collective, longitudinal or lateral cyclic, pedals): no "
                             "on-axis response. A declared kind of input would give one.</p>")
out

# %%
if resp is not None and (resp.bandwidth_rows() or resp.heave_rows()):
    parts = []
    if resp.bandwidth_rows():
        parts.append(display.table(user_text_columns(resp.bandwidth_rows(), BANDWIDTH_COLUMNS, ["response", "note"]),
                                   BANDWIDTH_COLUMNS,
                                   f"tab-{L}-bandwidth", "Bandwidth and phase delay of the attitude and heading "
                                   "responses by the definitions of ADS-33E-PRF (analysis/data/ads33e_definitions.toml); "
                                   "a dash: not defined by the curve (note).",
                                   spec=["", "", ".4g", ".4g", ".4g", ".4g", ".4g", ".3g", ""]))
    if resp.heave_rows():
        parts.append(display.table(user_text_columns(resp.heave_rows(), HEAVE_COLUMNS, ["response"]),
                                   [c.replace("[unit]", f"[{T(resp.heave.unit)}]") for c in HEAVE_COLUMNS],
                                   f"tab-{L}-heave", "First-order equivalent climb-rate response to collective, "
                                   "fitted to the step response (ADS-33E-PRF's height response).",
                                   spec=["", "", ".4g", ".4g", ".3g", ".4f", ".3g"]))
    out = display.html_block("".join(t._repr_html_() for t in parts))
else:
    out = None
out

# %%
if resp is not None and resp.heave is not None:
    fig, ax = display.new_figure(figsize=(5.0, 2.6))
    resp.heave.plot(ax, label=display.mpl_text)
    out = display.figure(fig, f"fig-{L}-heave", "Climb-rate response to a unit collective step and its first-order "
                         "equivalent, over the fit's window.")
else:
    out = None
out

# %% [markdown]
# ## Published values
#
# Every value the file publishes with its source (eigenvalues, frequencies, damping ratios, mode names, stability
# claims, derivative values, calculated trim terms) is compared with the review's own result. The default
# tolerance is half a unit in the last digit the file gives; a recorded `erratum` beside a value turns a mismatch
# into a known finding (and is itself checked: an erratum on a value that holds is stale).

# %%
run.published()
plain = [k for k in model.values if k not in {p.key for p in model.published}]
display.html_block(f"<p>{len(model.published)} published values asserted."
                   + (f" Values in the file without a kind, not asserted by the generic review: "
                      f"{T(', '.join(plain))}.</p>" if plain else "</p>"))

# %%
log.table()

# %% [markdown]
# ## What a pass is worth: the power of the checks
#
# The review's checks are only as good as the errors they catch. Each class of transcription error a reviewer
# fears is planted into A, one error at a time, at every place it can occur: a sign flipped, a decimal shifted
# (x10 and /10), two adjacent digits swapped (among the first four significant digits), two rows or two columns
# swapped, the gravity entries computed with the other unit system's $g$. The review is re-run on each copy (all
# sections above except coupling and controllability, which carry no verdict about the entries); an error is
# detected when a check that held on the file fails. Three columns then say what the failing checks name: the
# planted entry only; the planted entry with other entries (correct ones the review could not tell from it,
# named ambiguous, or named at fault beside it); or only correct entries, the planted one not among them (the
# review blamed the wrong entry). The published values take part, so a file that publishes more is reviewed
# more strongly. Each copy keeps the accuracies of the file as printed. Errors in B are planted the same way, one
# at a time (the rows whose class begins with "B:"): each input's on-axis control power with its sign flipped,
# each column divided by 180/pi (printed per degree, read per radian), each entry of a kinematic row set to the
# largest magnitude of its column. What they can catch depends on what the file declares: a sign needs the input's
# positive sense (or the disc-tilt pair of a cyclic), a column in degrees a control derivative published beside B.

# %%
samples = power_samples(model)  # all the planted errors, or a seeded sample of each class for a large model
power = check_power(model, samples=samples)
power_b = control_power(model)  # B's error classes, planted in B (the rows after A's)

# %%
display.md(f"The model has {len(model.states)} states: "
           + ("every error of each class is planted in A." if samples is None else
              f"more than {POWER_FULL_MAX_STATES}, so a seeded sample of at most {samples} errors of each class is "
              "planted in A (of " + ", ".join(f"{n} {c}" for c, (n, _k) in power.sampled.items()) + "); the "
              "fractions below are estimates of the whole study's. B's classes are planted whole."))

# %%
display.table([[T(r.error_class), *r.counts()] for r in power.localization_rows() + power_b], LocalizationRow.COLUMNS,
              f"tab-{L}-power",
              "Planted transcription errors, per class: detected by the review's checks, and what the new failures "
              "name: the planted entry only (for a swap of rows or columns, entries within them), the planted "
              "entry with other entries (at fault or ambiguous), or only correct entries; the last column counts "
              "the correct entries named, in all.",
              spec=["", ".0f", ".0f", ".0f", ".3f", ".0f", ".0f", ".0f"])

# %%
fa = power.baseline_fail
display.html_block(f"<p>False alarms on the model as given: {len(fa)}"
                   + (f" ({T(', '.join(fa))}: a failed check on the file itself is either an error in the file or a "
                      "false alarm of the review; the failed checks above say which entries they name)" if fa else "")
                   + ".</p>")

# %%
unc = [f"({i + 1},{j + 1}) d{model.states[i]}/d{model.states[j]}" for i, j in power.uncovered]
top = top_detectors(power.detectors, 3)
display.html_block(
    f"<p>Entries where no planted sign flip, decimal shift or digit swap was detected ({len(unc)} of "
    f"{int(np.count_nonzero(model.A))} non-zero entries): {T(', '.join(unc)) if unc else 'none'}. A reviewer must "
    "check these by other means (the source's own derivation, an independent model).</p>"
    "<p>Checks that detect most, per class: "
    + "; ".join(f"{T(c)}: " + ", ".join(f"{T(k.removeprefix('review.'))} ({n})" for k, n in v)
                for c, v in top.items() if v) + ".</p>")

# %%
# the front matter's record of this review (title page, one-screen summary, traceability): analysis.present.docmeta
from analysis.present.docmeta import review_meta

log.save(meta=review_meta(model, Path(MODEL).name, log.checks, modes=modes, power_rows=power.rows()))
