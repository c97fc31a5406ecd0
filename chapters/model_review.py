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
# math); the tables, figures and notes of each section are built by analysis.present.reviewsections.
import os
from pathlib import Path

from analysis.base.checks import CheckLog, safe_id
from analysis.io import load_model
from analysis.present import compliance as cview
from analysis.present import reviewsections as show
from analysis.requirements import assert_claims, evaluate_review
from analysis.review import ReviewRun, check_power, control_power, power_samples
from analysis.review.sections.heave import heave_of
from analysis.review.sections.responses import review_responses

MODEL = os.environ.get("ROTORSTAB_MODEL")
if not MODEL:
    raise RuntimeError("set ROTORSTAB_MODEL to the model file to review (a .toml or .mat file)")
model = load_model(MODEL)
CHAPTER = os.environ.get("ROTORSTAB_CHAPTER_ID") or f"review_{safe_id(model.name)}"
L = safe_id(CHAPTER).replace("_", "-")  # label prefix of this chapter's tables and figures
log = CheckLog(CHAPTER)
run = ReviewRun(model, log, full=True)  # the review's sections in order, with coupling and controllability
rv = run.review
show.heading(model, Path(MODEL).name)

# %% [markdown]
# This chapter is generated from the model file alone by the project's generic review (`analysis.review`, source
# `chapters/model_review.py`): the same checks for every model, with the file's own published values asserted at
# the end. How to read it: a **pass** holds within the stated tolerance; an **erratum** does not hold and the
# file records why (a known finding); a **fail** does not hold and nothing explains it. The last section says how
# much a pass is worth: which planted transcription errors these checks catch.
#
# ## The model file

# %%
show.file_table(model, Path(MODEL).name, L)

# %%
# A in column blocks of at most six states, so that a wide model fits the page
show.matrix_a(model, L)

# %%
show.matrix_b(model, L)

# %%
# declared units the review converts (analysis.io.conversion): said, with the scaled A the checks judge
show.conversion(model, L)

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
show.states_table(model, st, L)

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
show.fit_table(est, rv, L)

# %%
show.accuracy_note(model, rv)

# %%
show.trim_table(rv, est, L)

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
show.sanity_table(table, L)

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
show.signs_table(signs, rv, L)

# %%
show.reduction_note(rv)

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
show.controls_table(cdr, L)

# %%
show.dominance_table(cdr, L)

# %%
show.paths_note(cdr)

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
show.modes_table(modes, L)

# %%
show.modes_figure(modes, L)

# %%
show.modes_summary(modes)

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
comp = evaluate_review(rv, CHAPTER, heave=heave_of(rv))  # shipped criteria + $ROTORSTAB_CRITERIA; required: the file's + $ROTORSTAB_REQUIRE
cview.log_rows(log, comp)
show.compliance_table(comp, L)

# %%
show.compliance_summary(comp)

# %%
show.requirements_chart(comp, modes, L)

# %%
assert_claims(model.published, comp, log)
show.criteria_table(comp, L)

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
show.coupling_table(cpl, L)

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
show.controllability_table(ctl, L, model.n_states)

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
resp = review_responses(rv, log)
show.responses_note(resp)

# %%
show.response_figures(resp, L)

# %%
show.response_tables(resp, L)

# %%
show.bode_figure(resp, L)

# %%
show.on_axis_tables(resp, L)

# %%
show.heave_figure(resp, L)

# %% [markdown]
# ## Published values
#
# Every value the file publishes with its source (eigenvalues, frequencies, damping ratios, mode names, stability
# claims, derivative values, calculated trim terms) is compared with the review's own result. The default
# tolerance is half a unit in the last digit the file gives; a recorded `erratum` beside a value turns a mismatch
# into a known finding (and is itself checked: an erratum on a value that holds is stale).

# %%
run.published()
show.published_note(model)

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
show.power_note(model, samples, power)

# %%
show.power_table(power, power_b, L)

# %%
show.false_alarms(power)

# %%
show.uncovered_note(model, power)

# %%
# the front matter's record of this review (title page, one-screen summary, traceability): analysis.present.docmeta
from analysis.present.docmeta import review_meta

log.save(meta=review_meta(model, Path(MODEL).name, log.checks, modes=modes, power_rows=power.rows()))
