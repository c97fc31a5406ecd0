# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Linearization of the trimmed helicopter
#
# Sect. 3.3 of the source turns the trimmed nonlinear model into the linear model $\dot x = Ax + Bu$ of eq. (3.8)
# by numerical perturbation (eq. 3.7), with states $x = [u, w, q, \theta, v, p, r, \phi]$ and inputs
# $u = [\theta_c, \theta_{1s}, \theta_{1c}, \theta_{cr}]$, and prints the general form of each block of $A$ and of
# $B$ (eqs. 3.9-3.14). This chapter linearizes the project's X-Cell 60 model (trimmed in the trim chapter) at hover
# and in forward flight. It shows how the perturbation step is chosen, how the rotor's own states are brought to
# the 8-state form, the matrices in the block layout of eq. (3.9), the dimensional derivatives and the
# mass/inertia normalisation, the printed general forms with their errors, the derivatives and modes against
# speed, controllability and observability for a stated sensor set, and finally the sanity check of every
# gravity and kinematic entry. All quantities are SI: m/s, rad/s, rad, N, N m, kg, kg m².

# %%

import numpy as np

from analysis.present import display
from analysis.base.checks import CheckLog
from analysis.base.config import flight_regime
from analysis.numerics.linearize import DEFAULTS
from analysis.helicopter.dimensional import FORCE_ROWS, KEY_DERIVATIVES, STATES8, STATE_UNITS8
from analysis.helicopter.linmodel import linearize_trim, signatures
from analysis.present.figures import TrackedModes
from analysis.present.linfigures import plot_key_derivatives, plot_step_study, plot_turn_modes, plot_velocity_dominance
from analysis.helicopter.matrixterms import term_mask
from analysis.helicopter.linstudies import (derivative_checks, derivative_sweep, dominated_from, heave_of, holding,
                                            inertia_study, jacobian_study, kinematic_rows_max, log_rank_checks,
                                            log_sanity_checks, log_turn_sanity, model_sanity, pitch_rate_remainders,
                                            rank_tests, reduction_study, small_perturbation, turn_body_rates,
                                            turn_linearization, turn_modes, turn_sanity)
from analysis.helicopter.modepairs import PAIR_COLUMNS
from analysis.present.lintables import (DEFAULT_STEP_COLUMNS, INERTIA_COLUMNS, PBH_COLUMNS, PERTURBATION_COLUMNS,
                                        RANK_COLUMNS, STEP_COLUMNS, TURN_MODE_COLUMNS, default_step_rows,
                                        derivative_columns, derivative_rows, inertia_rows, step_rows, turn_mode_rows)
from analysis.numerics.modes import modal_analysis
from analysis.helicopter.trim import KNOT, level_flight, trim
from analysis.present.trimtables import trim_caption
from analysis.helicopter.turnterms import MISSED_COLUMNS, largest_share, missed_terms
from analysis.helicopter.xcell import INPUTS, Helicopter, load_params

log = CheckLog("linearization")
P = load_params("xcell60")
heli = Helicopter(P)
EPS = np.finfo(float).eps
ix = {s: k for k, s in enumerate(STATES8)}
iu_ = {s: k for k, s in enumerate(INPUTS)}
SHOW = (0.0, 10.0, 20.0)  # [m/s] conditions shown in full
trims = {V: trim(level_flight(V), heli) for V in SHOW}
lin = {V: linearize_trim(trims[V], heli) for V in SHOW}

# %% [markdown]
# ## The perturbation scheme
#
# The linearization routine (`analysis.numerics.linearize.jacobian`, used by every chapter) perturbs one variable at a
# time
# about the trim $(x_0, u_0)$. Eq. (3.7) is the forward difference; the project also has the central difference:
#
# $$ \frac{\partial f}{\partial x_i} \approx \frac{f(x_0 + h_i e_i) - f(x_0)}{h_i} \;(n+1 \text{ evaluations}),
# \qquad \frac{\partial f}{\partial x_i} \approx \frac{f(x_0 + h_i e_i) - f(x_0 - h_i e_i)}{2 h_i}
# \;(2n \text{ evaluations}) . \label{eq-lin-schemes} $$
#
# The step is chosen per variable and scaled to it, $h_i = \max(h_{abs}, h_{rel}|x_{0,i}|)$, so that a speed of
# 20 m/s and an attitude of 0.01 rad are perturbed by comparable fractions. The truncation error of the forward
# difference is $O(h)$ and that of the central difference $O(h^2)$, while round-off in $f$ (relative size
# $\epsilon$) contributes $O(\epsilon/h)$; the two balance at $h \sim \epsilon^{1/2}$ and $h \sim \epsilon^{1/3}$.

# %%
display.table(default_step_rows(DEFAULTS, EPS), DEFAULT_STEP_COLUMNS, "tab-lin-defaults",
              f"Project defaults of the perturbation steps (<code>analysis.numerics.linearize.DEFAULTS</code>); "
              f"the default scheme is <code>{DEFAULTS['scheme']}</code>.", spec=["", ".2g", ".2g", "", ".2g"])

# %% [markdown]
# ## Step-size study

# %%
REF_STEPS = (1e-3, 4e-4)  # base steps of the two Richardson references [-]
display.md(rf"""The error of a difference Jacobian can only be measured against a reference from an independent method.
A complex-step derivative needs model code that accepts complex numbers, which the float-only model does not, so the
reference is a Richardson extrapolation of central differences (`analysis.numerics.stepstudy.richardson_jacobian`):
central differences at $h, h/2, h/4, h/8$ combined to cancel the $h^2, h^4, h^6$ terms, with a base step of
$10^{{-3}}$, {REF_STEPS[0] / DEFAULTS['central']['rel_step']:.0f} times larger than the production step so that
round-off is negligible. Its own error is estimated twice: from the change made by the last extrapolation, and from a
second reference with base step $4\times10^{{-4}}$. The Jacobian compared is that of the quasi-static rigid-body model
with respect to states and inputs together, $[A\;B]$. Each row has its own unit, so the error is measured relative to
the size of its row: $e = \max_{{ij}} |J_{{ij}} - J^{{ref}}_{{ij}}| / \max_k |J^{{ref}}_{{ik}}|$.""")

# %%
s_grid = np.logspace(-12, -1, 45)
js = jacobian_study(heli.rigid_body_f, {V: tuple(trims[V]) for V in (0.0, 10.0)}, s_grid, REF_STEPS)
study, ref_floor = js.studies, js.reference_floor
fig, axes = display.new_figure(1, 2, figsize=(7.2, 3.4))
plot_step_study(axes, s_grid, study, ref_floor, list(STATES8) + list(INPUTS))
display.figure(fig, "fig-lin-steps", "Error of the perturbation Jacobian against the Richardson reference. Left: "
               "forward and central differences at hover and at 10 m/s (dotted: the project's default steps). "
               "Right: central differences at hover, error of each variable's column.")

# %%
sf, ef = study[0.0].best("forward")
sc, ec = study[0.0].best("central")
e_def, ef_def = (js.error_at(sch, DEFAULTS[sch]["rel_step"]) for sch in ("central", "forward"))
slope_f, slope_c, slope_rc = js.slopes(0.0)
display.table(step_rows(study, DEFAULTS), STEP_COLUMNS, "tab-lin-steps", "Step-size study: best step and the error "
              "of the project's default step.", spec=["", "", ".0f", ".2g", ".2g", ".2g"])

# %% [markdown]
# The slopes are estimated from differences of small errors, so their last digits depend on the processor's
# rounding. Each check states how far they may move between machines: the rounding level read off the round-off
# range (the error there times the step), plus the reference's own error, propagated through the least-squares
# fit of the slope (`StepStudy.slope_spread`).

# %%
BASIS = ("bound from conditioning: rounding C/s (C from the round-off range) plus the reference's own error, "
         "changed by up to twice its size, through the least-squares weights of the slope")
spread = js.slope_spreads(0.0)
log.property("trunc_order_forward", "slope of log error vs log step, forward, truncation range [-]", slope_f,
             abs(slope_f - 1) < 0.15, "1 ± 0.15 (O(h))", source="eq. (3.7), Taylor expansion", unit="-",
             spread=(0.0, spread["f"]), spread_basis=BASIS)
log.property("trunc_order_central", "slope of log error vs log step, central, truncation range [-]", slope_c,
             abs(slope_c - 2) < 0.15, "2 ± 0.15 (O(h^2))", source="central difference, Taylor expansion", unit="-",
             spread=(0.0, spread["c"]), spread_basis=BASIS)
log.property("roundoff_slope", "slope of log error vs log step, central, round-off range [-]", slope_rc,
             -1.4 < slope_rc < -0.6, "about -1 (O(eps/h))", source="round-off of a difference quotient", unit="-",
             spread=(0.0, spread["rc"]), spread_basis=BASIS)
ec_all = js.best_error("central")
ref_est = js.reference_estimate
log.property("reference_accuracy", "reference error: worst of the two-reference difference and the Richardson "
             "estimate, over both conditions [-]", max(ref_floor, ref_est), max(ref_floor, ref_est) < 0.1 * ec_all,
             f"< 10 % of the smallest central-difference error of the study ({ec_all:.2g})", source="Richardson extrapolation",
             unit="-")
log.property("default_step_central", "error of the default central step at hover and 10 m/s [-]",
             max(e_def.values()), max(e_def.values()) < 1e-8, "< 1e-8",
             source="eq. (3.7), central difference at the step the linearization uses", unit="-")
log.property("best_step_rule", "best central step over the eps^(1/3) rule [-]", sc / EPS ** (1 / 3),
             0.1 < sc / EPS ** (1 / 3) < 10, "within a decade of 1", source="balance of truncation and round-off",
             unit="-")
log.table()

# %%
display.md(f"""The errors follow the textbook picture (<a href="#fig-lin-steps"></a>): a truncation branch of slope
{slope_f:.2f} (forward) and {slope_c:.2f} (central), a round-off branch of slope about {slope_rc:.2f}, and a
minimum at $s$ = {sf:.1g} (forward, error {ef:.1g}) and {sc:.1g} (central, error {ec:.1g}) at hover. The reference
is at least {ec / max(ref_floor, ref_est):.0f} times more accurate than the best difference. The project's default,
central differences with $s$ = {DEFAULTS['central']['rel_step']:g}, gives errors of {e_def[0.0]:.1g} (hover) and
{e_def[10.0]:.1g} (10 m/s) relative to each row: on the truncation side of the optimum, which keeps it away from the
noisy round-off branch, and some {1e-3 / max(e_def.values()):.0e} times below the 0.1 % to which any derivative of
this chapter is discussed. It is the step used below. Forward differences at their default step are
{ef_def[0.0] / e_def[0.0]:.0f} times less accurate for {study[0.0].n_evals['forward']} instead of
{study[0.0].n_evals['central']} evaluations. The right panel shows that the same step suits every variable: the
scaling $h_i = \\max(s, s|x_i|)$ leaves no column with a much higher error.""")

# %% [markdown]
# ### Small perturbations about the trim
#
# The linear model describes small perturbations: each variable is its trim value plus an increment,
# $x = x_0 + \Delta x$ and $u = u_0 + \Delta u$ (eq. 3.4, written there for one variable), and
# $\Delta\dot x \approx A\,\Delta x + B\,\Delta u$ with a remainder of second order in the increments. The
# check below perturbs every state and input of the hover and 10 m/s trims at once, by a fixed random direction
# scaled to the size $\epsilon$ (in SI units, each component at most $\epsilon$), evaluates the nonlinear
# quasi-static model, and compares with the linear prediction. Halving $\epsilon$ must divide the remainder by
# about four.

# %%
dir_pert = np.random.default_rng(34).uniform(-1.0, 1.0, 12)
pert_eps = (1e-2, 5e-3, 2.5e-3)       # [SI units of x and u] perturbation sizes
pert = [small_perturbation(heli.rigid_body_f, lin[V], dir_pert, pert_eps) for V in (0.0, 10.0)]
pert_ratio = [r_ for pr in pert for r_ in pr.ratios]
display.table([row for pr in pert for row in pr.rows()], PERTURBATION_COLUMNS, "tab-lin-small-pert",
              "Linear prediction of the quasi-static model's response to a perturbation x = x0 + Δx, u = u0 + Δu "
              "(eq. 3.4) in a fixed random direction of size ε.", spec=["", ".3g", ".3g", ".3g"])
log.property("small_perturbation_second_order", "ratio of the remainder of the linear prediction at "
             "perturbation size ε and ε/2, hover and 10 m/s [-]", pert_ratio,
             all(3.0 < r_ < 5.0 for r_ in pert_ratio) and max(max(pr.relative) for pr in pert) < 0.05,
             "between 3 and 5 (remainder O(Δ²)), and the remainder below 5 %",
             source="eq. (3.4) (x = x0 + Δx), eqs. (3.5)-(3.6)", unit="-")
log.table()

# %% [markdown]
# ## Rotor states: kept or eliminated
#
# The nonlinear model has, besides the eight rigid-body states and the heading, four rotor states: the tilts of
# the tip-path plane $a_1$ (aft) and $b_1$ (starboard), the rotor speed $\Omega$ and the governor's integral
# $\omega_i$. Eq. (3.8) has none of them, so they are **eliminated by quasi-static reduction**: the 8-state model
# used in this chapter and the rest of the report comes from `Helicopter.rigid_body_f`, in which flapping sits at
# its steady value ($\dot a_1 = \dot b_1 = 0$) and an ideal governor holds $\Omega$, adding the drive train's
# inertia $I_{rot}$ to the yaw inertia. We check this by a second route: linearize the full model with the rotor
# states kept (12 states, the heading dropped since nothing depends on it), then eliminate the rotor states from
# the *linear* model by setting their derivatives to zero,
#
# $$ \begin{bmatrix}\dot x\\ 0\end{bmatrix} = \begin{bmatrix}A_{11} & A_{12}\\ A_{21} & A_{22}\end{bmatrix}
# \begin{bmatrix}x\\ z\end{bmatrix} + \begin{bmatrix}B_1\\ B_2\end{bmatrix}u \;\Rightarrow\;
# A_{red} = A_{11} - A_{12}A_{22}^{-1}A_{21},\quad B_{red} = B_1 - A_{12}A_{22}^{-1}B_2 . \label{eq-lin-schur} $$
#
# With the PI governor, $\dot\omega_i = \Omega_{nom} - \Omega = 0$ holds the rotor speed and $\dot\Omega = 0$ makes
# the engine torque follow the rotor's demand, so the two routes must give the same matrices.

# %%
sig8, sig12 = signatures(), signatures(full=True)
red = reduction_study(heli, trims, lin, (0.0, 20.0), sig8, sig12)
err_schur = red.error
log.property("schur_equals_quasi_static", "row-relative difference, [A B] of the reduced full model vs the "
             "quasi-static model, at 0, 10, 20 m/s [-]", err_schur, err_schur < 1e-7,
             "< 1e-7 (same model; differences of truncation size)", source="eq. (3.8) (8-state form)", unit="-")

display.table(red.rows(), PAIR_COLUMNS, "tab-lin-full",
              "Modes of the quasi-static 8-state model and of the full model with rotor states, side by side "
              "(paired by their participation in the rigid-body states; a pair stands for its conjugate).",
              spec=["", "", ".4g", "", ".4g", "", ".2f", ".2g"])

# %%
slow_names, slow_err = red.slow_names(-0.5), red.slow_error(-0.5)  # the slow modes: real part above -0.5 1/s
log.property("slow_modes_agree", "largest relative eigenvalue difference, reduced vs full, slow modes (real part "
             f"above -0.5 1/s: {slow_names}) [-]", slow_err, slow_err < 0.1, "< 0.1 (quasi-static flapping adequate)",
             source="eq. (3.8) (8-state form)", unit="-")
pr_red, pr_full = red.mode(0.0, "pitch")
log.property("fast_modes_differ", "pitch mode at hover: reduced (real) vs full (body-flap pair) [1/s]",
             [pr_red, pr_full], pr_red.imag == 0 and pr_full.imag > 1.0,
             "reduced real, full oscillatory: the quasi-static reduction does not represent the fast modes",
             source="eq. (3.8) (8-state form)", unit="1/s")
log.table()

# %%
display.md(f"""The two routes agree to {err_schur:.1g} (row-relative), so the rotor states are eliminated exactly
as intended. The eliminated states do not all act quickly, though (<a href="#tab-lin-full"></a>). The slow modes
({slow_names}) move by at most {100 * slow_err:.1f} % when flapping and rotor speed are kept. The fast
pitch and roll subsidences of the 8-state model are not the fast modes of the helicopter: with the flapping lag
$\\tau_e = 16/(\\gamma_{{fb}}\\Omega)$ = {P.tau_e:.3f} s kept, pitch and roll couple with the tip-path plane into
oscillations (pitch: {pr_full.real:.2f} ± {pr_full.imag:.2f}j 1/s at hover, against
{pr_red.real:.2f} 1/s reduced), because the body modes, at about $1/\\tau_e$ and faster, are not slow
compared with the flapping. Rotor speed and governor add modes of their own coupled with yaw and heave.
The 8-state model is therefore sound for the slow dynamics the source analyses (phugoid, spiral, Dutch roll,
heave), and its pitch and roll roots are not to be read as the aircraft's; the full model is available from
`analysis.helicopter.linmodel.linearize_full` where they matter (e.g. for attitude control design).""")

# %% [markdown]
# ## A and B in the block layout of eq. (3.9)
#
# $$ A = \begin{bmatrix} A_{long} & A_{long/lat} \\ A_{lat/long} & A_{lat} \end{bmatrix} \label{eq-lin-blocks} $$
#
# The tables below show $A$ and $B$ of the 8-state model at hover, 10 m/s and 20 m/s, partitioned after the fourth
# row and column. Entries with a gravity, kinematic or velocity term of eqs. (3.10)-(3.13) are highlighted. Entry
# $(i, j)$ has the unit of $\dot x_i$ over that of $x_j$.

# %%
out = [display.matrix(lin[V].A, *lin[V].labels()[:2], f"tab-lin-A-{V:g}",
                      f"State matrix A at {trim_caption(lin[V])}.", spec=".4g", blocks=(4, 4),
                      highlight=term_mask(lin[V], ix)) for V in SHOW]
out[0]

# %%
out[1]

# %%
out[2]

# %%
outB = [display.matrix(lin[V].B, lin[V].labels()[0], lin[V].labels()[2], f"tab-lin-B-{V:g}",
                       f"Input matrix B at V = {V:g} m/s.", spec=".4g", blocks=(4, 0)) for V in SHOW]
outB[0]

# %%
outB[1]

# %%
outB[2]

# %%
log.property("B_kinematic_rows_zero", "largest |B| entry in the theta' and phi' rows, all shown conditions [rad/s per "
             "rad]", max(kinematic_rows_max(lin[V].B) for V in SHOW),
             all(np.all(lin[V].B[[ix["theta"], ix["phi"]]] == 0) for V in SHOW), "exactly 0 (rows 4 and 8 of B)",
             source="eq. (3.14)", unit="rad/s per rad")
log.table()

# %% [markdown]
# ## Dimensional derivatives and the mass/inertia normalisation
#
# In eqs. (3.10)-(3.14) every entry is a dimensional derivative divided by mass or inertia, plus, for some entries,
# a gravity, kinematic or velocity term. The force equations are divided by $m$, the pitching equation by $I_{yy}$,
# and the rolling and yawing equations, coupled by the product of inertia $I_{xz}$,
#
# $$ I_{xx}\dot p - I_{xz}\dot r = L, \qquad I_{zz}\dot r - I_{xz}\dot p = N \quad\Rightarrow\quad
# \dot p = \frac{I_{zz}L + I_{xz}N}{\Gamma},\; \dot r = \frac{I_{xz}L + I_{xx}N}{\Gamma},\;
# \Gamma = I_{xx}I_{zz} - I_{xz}^2 . \label{eq-lin-gamma} $$
#
# All of it is one invertible matrix: with $D$ the dimensional derivatives (rows $X, Z, M, -, Y, L, N, -$), $K$ the
# gravity, kinematic and velocity terms and
# $J = \mathrm{diag}\big(m, m, I_{yy}, 1, m, \big[\begin{smallmatrix} I_{xx} & -I_{xz}\\ -I_{xz} & I_{zz}
# \end{smallmatrix}\big], 1\big)$,
#
# $$ A = K + J^{-1}D, \qquad B = J^{-1}D_B, \qquad D = J(A - K), \quad D_B = JB . \label{eq-lin-norm} $$
#
# For the 8-state model the yaw inertia is $I_{zz} + I_{rot}$ (the ideal governor's reaction torque). The
# derivatives are checked against a second, independent route: the applied forces and moments of the model
# (`Helicopter.outputs`, flapping at its steady value) differentiated directly, with no division by mass or
# inertia and no gravity or kinematics to remove.

# %%
inert = lin[0.0].inertia
display.table(inertia_rows(inert, P.Izz, P.I_rot), INERTIA_COLUMNS, "tab-lin-inertia",
              "Mass and inertia that normalise the rows of A and B (from <code>analysis/data/xcell60.toml</code>).",
              spec=["", ".5g", ""])

# %%
dc = derivative_checks(heli, lin)
ders = dc.derivatives
display.table(derivative_rows(ders, FORCE_ROWS), derivative_columns(SHOW), "tab-lin-derivs",
              "Dimensional stability and control derivatives D = J (A − K), D_B = J B (entries that are zero at all "
              "three conditions omitted).", spec=["", "", ".4g", ".4g", ".4g"])

# %%
rt, kin, dd = dc.normalisation_error, dc.kinematic, dc.direct_error
log.property("normalisation_invertible", "row-relative error of (A, B) rebuilt from D = J(A−K) [-]", rt, rt < 1e-13,
             "< 1e-13 (exact up to round-off)", source="eqs. (3.10)-(3.14)", unit="-")
log.property("kinematic_rows_no_derivatives", "largest |A − K| entry in the theta' and phi' rows [1/s or -]", kin,
             kin < 1e-9, "< 1e-9 (these rows are pure kinematics)", source="eqs. (3.10)-(3.13), rows 4 and 8", unit="-")
log.property("derivatives_direct_route", "row-relative difference, J(A−K) vs derivatives of the applied forces and "
             "moments, force and moment rows [-]", dd, dd < 1e-7, "< 1e-7", source="eqs. (3.5)-(3.6)", unit="-")
log.table()

# %% [markdown]
# ### The products of inertia in the lateral rows

# %%
IXZ_WHAT_IF = 0.05  # [kg m^2]
display.md(f"""The X-Cell's data file assumes $I_{{xz}} = 0$, which makes $\\Gamma = I_{{xx}}I_{{zz}}$ and hides the
coupling of <a href="#eq-lin-gamma"></a>. To exercise it, the same airframe is trimmed and linearized with
$I_{{xz}}$ = {IXZ_WHAT_IF:g} kg m² (a what-if value, about {100 * IXZ_WHAT_IF / P.Ixx:.0f} % of $I_{{xx}}$ =
{P.Ixx:g} kg m²), and the $\\dot p$ and $\\dot r$ rows of the perturbation $A$ and $B$ are compared with the
general form evaluated from the directly differentiated moments.""")

# %%
inr = inertia_study(heli, lin[10.0], 10.0, IXZ_WHAT_IF)
lin_xz, (p_form, r_form), ip, iq, ir = inr.coupled, inr.rows, ix["p"], ix["q"], ix["r"]
log.compare("gamma_p_row", "p' row of A, (Izz L + Ixz N)/Gamma (Ixz = 0.05 kg m^2) vs perturbation [rad/s^2 per unit]",
          p_form, lin_xz.A[ip], source="eqs. (3.12)-(3.13)", unit="rad/s^2 per unit of x_j", atol=1e-7 * inr.scale("p"))
log.compare("gamma_r_row", "r' row of A, (Ixz L + Ixx N)/Gamma (Ixz = 0.05 kg m^2) vs perturbation [rad/s^2 per unit]",
          r_form, lin_xz.A[ir], source="eqs. (3.12)-(3.13)", unit="rad/s^2 per unit of x_j", atol=1e-7 * inr.scale("r"))
log.property("gamma_needed", "row-relative error of p' = L/Ixx (Ixz ignored) at Ixz = 0.05 kg m^2 [-]",
             inr.naive_error, inr.naive_error > 1e-3, "> 1e-3 (the products of inertia matter)",
             source="eqs. (3.12)-(3.13)", unit="-")
log.table()

# %% [markdown]
# ## Errata in the printed general forms
#
# Each entry of eqs. (3.10)-(3.14) was derived from the rigid-body equations about a straight-flight trim
# ($p_0 = q_0 = r_0 = 0$),
#
# $$ \dot u = \tfrac{X}{m} - g\sin\theta + rv - qw,\quad \dot v = \tfrac{Y}{m} + g\sin\phi\cos\theta + pw - ru,\quad
# \dot w = \tfrac{Z}{m} + g\cos\phi\cos\theta + qu - pv, $$
# $$ \dot\theta = q\cos\phi - r\sin\phi,\quad \dot\phi = p + (q\sin\phi + r\cos\phi)\tan\theta,\quad
# \dot q = \tfrac{M}{I_{yy}}, $$
#
# with <a href="#eq-lin-gamma"></a> for $\dot p, \dot r$ (the gyroscopic terms are quadratic in the rates and drop
# out), and compared with the text. The $A$ blocks, eqs. (3.10)-(3.13), agree with the derivation entry by entry
# (verified numerically in the last section). Eq. (3.14) for $B$ has two genuine errors. **(i)** Entry (3,1) is
# printed $M_{\theta_c}/m$: the pitching equation is divided by $I_{yy}$, as in the other three entries of the row,
# and $M_{\theta_c}/m$ does not even have the unit of the row (m²/(s² rad) instead of rad/(s² rad)). **(ii)** Rows 6
# and 7 are printed $(I_{zz}L_\delta + I_{xz}M_\delta)/\Gamma$ and $(I_{xz}L_\delta + I_{xx}M_\delta)/\Gamma$, with
# the pitching moment $M$ where the yawing moment $N$ belongs (the solution of <a href="#eq-lin-gamma"></a>, and the
# form the same text prints in the $A$ blocks). We evaluate each printed form from the directly differentiated
# moments and compare it with the perturbation result.

# %%
Bx, B2, itc = lin[10.0].B, lin_xz.B, iu_["theta_c"]
log.compare("eq3_14_B31", "B(3,1) at 10 m/s: printed M_theta_c/m vs perturbation B[q, theta_c] [rad/s^2 per rad]",
          inr.printed_31, Bx[iq, itc], source="eq. (3.14), entry (3,1)", unit="rad/s^2 per rad", rtol=1e-3,
          erratum=f"printed M_theta_c/m = {inr.M_theta_c:.4g} N m/rad / {inr.model.inertia.m:.4g} kg = "
                  f"{inr.printed_31:.4g}; the pitching "
                  f"equation Iyy q' = M gives M_theta_c/Iyy = {inr.corrected_31:.4g} rad/s^2 per rad, which is "
                  f"what the perturbation gives ({Bx[iq, itc]:.4g}); the divisor must be Iyy, as in the rest of row 3")
log.compare("eq3_14_B31_corrected", "B(3,1) at 10 m/s: corrected M_theta_c/Iyy vs perturbation [rad/s^2 per rad]",
          inr.corrected_31, Bx[iq, itc], source="eq. (3.14), entry (3,1), corrected", unit="rad/s^2 per rad",
          rtol=1e-6)
log.compare("eq3_14_B7", "B row 7 (r') at 10 m/s: printed (Ixz L + Ixx M)/Gamma vs perturbation [rad/s^2 per rad]",
          inr.printed_r, Bx[ir], source="eq. (3.14), row 7", unit="rad/s^2 per rad", rtol=1e-3, atol=1e-6,
          erratum=f"with M_delta the printed row gives {np.array2string(inr.printed_r, precision=4)}, the perturbation "
                  f"{np.array2string(Bx[ir], precision=4)}: the yawing equation Izz r' - Ixz p' = N gives "
                  f"r' = (Ixz L + Ixx N)/Gamma, so N must replace M (for Ixz = 0 the printed row is M_delta/Izz, the "
                  f"pitching moment over the yaw inertia)")
log.compare("eq3_14_B7_corrected", "B row 7 at 10 m/s: corrected (Ixz L + Ixx N)/Gamma vs perturbation "
          "[rad/s^2 per rad]", inr.corrected_r, Bx[ir],
          source="eq. (3.14), row 7, corrected", unit="rad/s^2 per rad", rtol=1e-6, atol=1e-9)
# Row 6 with M: for Ixz = 0 the M term vanishes, so the error only shows with a product of inertia.
log.compare("eq3_14_B6_Ixz0", "B row 6 (p') at 10 m/s, X-Cell (Ixz = 0): printed (Izz L + Ixz M)/Gamma vs "
          "perturbation [rad/s^2 per rad]", inr.printed_p, Bx[ip],
          source="eq. (3.14), row 6 (holds only because Ixz = 0)", unit="rad/s^2 per rad", rtol=1e-6, atol=1e-9)
log.compare("eq3_14_B6", "B row 6 (p') at 10 m/s, Ixz = 0.05 kg m^2: printed (Izz L + Ixz M)/Gamma vs perturbation "
          "[rad/s^2 per rad]", inr.printed_p_coupled, B2[ip], source="eq. (3.14), row 6", unit="rad/s^2 per rad",
          rtol=1e-3, atol=1e-6,
          erratum=f"with a product of inertia Ixz = {lin_xz.inertia.Ixz:g} kg m^2 the printed row gives "
                  f"{np.array2string(inr.printed_p_coupled, precision=4)}, the perturbation "
                  f"{np.array2string(B2[ip], precision=4)}: Ixx p' - Ixz r' = L and Izz r' - Ixz p' = N give "
                  f"p' = (Izz L + Ixz N)/Gamma, so N must replace M; with Ixz = 0 the term vanishes and the error "
                  f"is hidden")
log.compare("eq3_14_B6_corrected", "B row 6 at 10 m/s, Ixz = 0.05 kg m^2: corrected (Izz L + Ixz N)/Gamma vs "
          "perturbation [rad/s^2 per rad]", inr.corrected_p_coupled, B2[ip],
          source="eq. (3.14), row 6, corrected", unit="rad/s^2 per rad", rtol=1e-6, atol=1e-9)
log.table()

# %% [markdown]
# Other defects of the printed forms in the available text are taken to be artefacts of its extraction from the
# PDF rather than errors of the book, because they break the structure of the matrix rather than its mathematics;
# each is read as the derivation requires and checked in that reading (the lead may confirm against the printed
# page):
#
# | where | as extracted | read as | checked by |
# |---|---|---|---|
# | eq. (3.10), row 2 | $\frac{Z_q}{m} + U_0 - g\cos\phi_0\sin\theta_0$ as one entry, row of three | (2,3) $= Z_q/m +
# U_0$, (2,4) $= -g\cos\phi_0\sin\theta_0$ | sanity check, last section |
# | eq. (3.13), entry (3,2) | $I_{xs}N_p$ | $I_{xx}N_p$ | `gamma_r_row` |
# | eq. (3.14), column 4 | $X_{\theta_c}$, $M_{\theta_{0r}}$, ... (subscript $r$ lost) | $X_{\theta_{cr}}$, ... |
# `B_columns_distinct` |
# | eq. (3.14), rows 4 and 8 | five zeros in a four-column matrix | four zeros | `B_kinematic_rows_zero` |

# %%
col_diff = dc.column_difference("theta_cr", "theta_c")
log.property("B_columns_distinct", "smallest row-relative difference between B columns theta_cr and theta_c [-]",
             col_diff, col_diff > 0.01, "> 0.01 (column 4 holds the theta_cr derivatives, not a copy of column 1)",
             source="eq. (3.14), column 4", unit="-")
log.table()

# %% [markdown]
# ## Derivatives and modes against speed
#
# The trim is continued from hover in steps of 1 m/s until it fails at the power-limited top speed (trim chapter),
# and the quasi-static model is linearized at each speed. <a href="#fig-lin-derivs"></a> shows the key dimensional
# derivatives of Sect. 3.4.

# %%
ds = derivative_sweep(heli, np.arange(0.0, 30.0 + 1e-9, 1.0), trims[0.0])
sweep, cont, Vs, dsw = ds.models, ds.continuation, ds.V, ds.derivatives
fig, axes = display.new_figure(3, 3, figsize=(7.2, 6.0), sharex=True)
plot_key_derivatives(axes, Vs, dsw, KEY_DERIVATIVES)
display.figure(fig, "fig-lin-derivs", f"Key dimensional derivatives of the X-Cell (quasi-static 8-state model) from "
               f"hover to {Vs[-1]:g} m/s.")

# %%
D = {nm: ds.series(nm) for nm in KEY_DERIVATIVES}
fwd = Vs >= 5.0
log.property("Xu_negative_growing", "Xu over the sweep [N s/m]", [D["Xu"][0], D["Xu"][-1]],
             bool(np.all(D["Xu"] < 0) and np.all(np.diff(D["Xu"][fwd]) < 0)),
             "< 0 everywhere, magnitude growing with speed in forward flight", source="Sect. 3.4 (Xu)", unit="N s/m")
shr = ds.fuselage_share(5.0)
log.property("Xu_fuselage_share", "fuselage share of Xu, eq. (3.20) estimate over Xu/m, V >= 5 m/s [-]",
             [float(shr.min()), float(shr.max())], bool(np.all((shr > 0.5) & (shr < 1.5))),
             "0.5 to 1.5 (fuselage parasite drag the main contribution)", source="Sect. 3.4, eq. (3.20)", unit="-")
log.property("Zw_negative", "Zw over the sweep [N s/m]", [D["Zw"][0], D["Zw"][-1]],
             bool(np.all(D["Zw"] < 0) and D["Zw"][-1] < D["Zw"][0]), "< 0 (heave damping), larger at speed",
             source="Sect. 3.4 (Zw), Sect. 3.6 item 4", unit="N s/m")
log.property("Mu_positive_hover", "Mu at hover [N s]", D["Mu"][0], D["Mu"][0] > 0, "> 0 (speed stability)",
             source="Sect. 3.4 (Mu)", unit="N s")
log.property("Mw_small_hover", "|Mw| at hover over its largest |Mw| in the sweep [-]", ds.Mw_ratio, ds.Mw_ratio < 0.1,
             "< 0.1 (close to zero at hover)", source="Sect. 3.4 (Mw)", unit="-")
log.property("Mq_Lp_negative", "largest Mq and Lp over the sweep [N m s/rad]", [D["Mq"].max(), D["Lp"].max()],
             bool(D["Mq"].max() < 0 and D["Lp"].max() < 0), "< 0 (pitch and roll damping)",
             source="Sect. 3.4 (Mq, Lp)", unit="N m s/rad")
Mq_est = ds.Mq_estimate
log.property("Mq_flapping_lag", "hover Mq over the flapping-lag estimate -(K_beta + T h_mr) 16/(gamma Omega) [-]",
             D["Mq"][0] / Mq_est, 0.8 < D["Mq"][0] / Mq_est < 1.25, "0.8 to 1.25 (the lag of eq. (3.21) dominates)",
             source="Sect. 3.4, eq. (3.21)", unit="-")
log.property("Lp_counterpart", "hover Lp over hover Mq [-]", D["Lp"][0] / D["Mq"][0],
             0.8 < D["Lp"][0] / D["Mq"][0] < 1.25, "about 1 (Lp the lateral counterpart of Mq, eq. (3.22))",
             source="Sect. 3.4 (Lp), eq. (3.22)", unit="-")
log.property("Lv_negative", "largest Lv over the sweep [N s]", D["Lv"].max(), D["Lv"].max() < 0,
             "< 0 (positive dihedral effect)", source="Sect. 3.4 (Lv)", unit="N s")
log.property("Nv_positive", "smallest Nv over the sweep [N s]", D["Nv"].min(), D["Nv"].min() > 0,
             "> 0 (weathercock stability)", source="Sect. 3.4 (Nv)", unit="N s")
log.table()

# %%
display.md(f"""The sweep covers {len(sweep)} trims from hover to {Vs[-1]:g} m/s ({Vs[-1] / KNOT:.0f} kt; the next
speed, {cont.failed_speed:g} m/s, does not trim; its cost is measured by `make bench`, not here). $X_u$ grows from
{D['Xu'][0]:.3g} to {D['Xu'][-1]:.3g} N s/m; the fuselage estimate of eq. (3.20) gives
{100 * shr.min():.0f} to {100 * shr.max():.0f} % of it from 5 m/s on, so the rotor's share (H-force and disc tilt) is
small, and at the highest speeds slightly destabilising. The pitch
damping at hover is {D['Mq'][0] / Mq_est:.2f} times the flapping-lag estimate
$-(K_\\beta + T h_{{mr}})\\,16/(\\gamma\\Omega)$ = {Mq_est:.3g} N m s/rad, the mechanism of eq. (3.21). $M_w$ is
{D['Mw'][0]:.3g} N s at hover and becomes more negative with speed ({D['Mw'][-1]:.3g} N s at {Vs[-1]:g} m/s). $M_u$
rises with speed, from {D['Mu'][0]:.3g} to {D['Mu'][-1]:.3g} N s, unlike the decrease the source reports for the
AF25B and the Lynx (Sect. 3.6, item 6), which the source does not state for helicopters in general.""")

# %% [markdown]
# The eigenvalues are tracked along the sweep (`track_eigenvalues`: each speed's roots matched to the previous
# speed's) and each branch is named from its eigenvectors' participation factors (`modal_analysis`) at every speed;
# a branch takes the name it has at most speeds. The pitch and roll subsidences of the quasi-static model lie far to
# the left and are drawn in the inset panel.

# %%
roots = TrackedModes.run([m.A for m in sweep], STATES8, sig8, [flight_regime(m.V) for m in sweep])
lam, branch_names = roots.tracks, roots.names
fig, axes = display.new_figure(1, 2, figsize=(7.2, 3.6), gridspec_kw={"width_ratios": [3, 1]})
roots.plot(axes)
display.figure(fig, "fig-lin-roots", f"Eigenvalues of the 8-state model from hover (circles) to {Vs[-1]:g} m/s "
               "(squares), tracked along the sweep and named from their eigenvectors. Right: the fast pitch and roll "
               "subsidences.")

# %%
jumps = np.abs(np.diff(lam, axis=0)).max()
scale_l = np.abs(lam).max()
log.property("tracking_continuous", "largest change of a tracked eigenvalue between 1 m/s steps over the largest "
             "|eigenvalue| [-]", jumps / scale_l, jumps / scale_l < 0.1, "< 0.1 (no branch jumps)",
             source="track_eigenvalues (root locus against speed)", unit="-")
log.property("branches_named", "names of the tracked branches", ", ".join(sorted(set(branch_names))),
             "unnamed" not in branch_names, "every branch named from its eigenvectors",
             source="modal_analysis (participation factors)")
mt_h, mt_f = (modal_analysis(m.A, STATES8, sig8, flight=flight_regime(m.V)) for m in (sweep[0], sweep[-1]))
display.table([[f"{m.V:g}", *row] for m, mt in ((sweep[0], mt_h), (sweep[-1], mt_f)) for row in mt.rows()],
              ["V [m/s]"] + list(mt_h.COLUMNS), "tab-lin-modes", "Modes of the 8-state model at hover and at the top "
              "speed of the sweep.", spec=["", "", "", ".4f", ".4f", ".4f", ".3f", ".3f", "", ""])

# %%
log.table()

# %% [markdown]
# ## Controllability and observability
#
# Eq. (3.15) needs a sensor set. We take the one of a small autonomous helicopter's attitude and heading
# reference system: three rate gyros and the attitude estimate, $y = [p, q, r, \theta, \phi]$, and, as a weaker
# set, the rate gyros alone, $y = [p, q, r]$. Rank decisions use the tools of the hover case chapter
# (`analysis.numerics.controllability`): the singular values of $M = [B, AB, \ldots, A^7B]$ and
# $O = [C; CA; \ldots; CA^7]$ with the tolerance $\max(\text{shape})\,\epsilon\,\sigma_{max}$ after equilibrating
# columns (rows) to unit norm, and the PBH test mode by mode.

# %%
SENSORS = {"AHRS (p, q, r, θ, φ)": ("p", "q", "r", "theta", "phi"), "rate gyros (p, q, r)": ("p", "q", "r")}
ranks = {V: rank_tests(lin[V], SENSORS) for V in SHOW}
display.table([row for V in SHOW for row in ranks[V].rows()], RANK_COLUMNS, "tab-lin-ctrb",
              "Controllability and observability of the 8-state model (rank of the equilibrated matrices, margin of "
              "the smallest counted singular value, and the PBH test).", spec=["", "", ".0f", ".3g", ""])

# %%
log_rank_checks(log, ranks, "AHRS (p, q, r, θ, φ)")
log.table()

# %%
gyro = {V: ranks[V].obsv["rate gyros (p, q, r)"] for V in SHOW}
display.md(f"""With all four inputs the model is controllable at every condition shown, the smallest counted
singular value of the equilibrated $M$ being at least {min(ranks[V].ctrb[0].kept_margin for V in SHOW):.2g}
times the tolerance. The AHRS set makes it observable, with a margin of at least
{min(ranks[V].obsv['AHRS (p, q, r, θ, φ)'][0].kept_margin for V in SHOW):.2g}. The rate gyros alone give rank
{', '.join(str(gyro[V][0].rank) for V in SHOW)} at {', '.join(f'{V:g}' for V in SHOW)} m/s: velocities and
attitudes reach the rates only through the velocity derivatives and gravity, so the decision is less robust: the
smallest margin is {min(gyro[V][0].kept_margin for V in SHOW):.2g}, and the PBH test (<a href="#tab-lin-pbh"></a>)
shows which modes the gyros see least.""")

# %%
pb_rows = [row for V in SHOW for row in ranks[V].pbh_rows("rate gyros (p, q, r)")]
display.table(pb_rows, PBH_COLUMNS, "tab-lin-pbh",
              "PBH test of observability with rate gyros only: rank and margin of the smallest singular value of "
              "[A−λI; C] for each mode.", spec=["", ".4g", ".0f", "", ".3g"])

# %%
log.property("obsv_gyros", "rank of the observability matrix, rate gyros only, at 0, 10, 20 m/s [-]",
             [gyro[V][0].rank for V in SHOW], all(gyro[V][0].rank == 8 and gyro[V][1].observable for V in SHOW),
             "8 at each, every mode passes PBH", source="Sect. 3.3, text after eq. (3.15)", unit="-")
log.table()

# %% [markdown]
# ## Sanity check of the gravity and kinematic entries
#
# Sect. 3.3 proposes a sanity check of the perturbation result: the gravity and kinematic entries of $A$ follow
# from the trim attitude and velocity alone. The project's general check (`analysis.helicopter.sanity.sanity_check`, the
# same
# function the AF25B chapter uses) compares, at each condition, the ten gravity and kinematic entries of
# eqs. (3.10)-(3.13), the structural zeros of the attitude columns and kinematic rows, and the velocity terms
# ($Z_q/m + U_0$, $X_q/m - W_0$, $Y_r/m - U_0$, ...) which must be dominated by the velocity. The tolerance of the
# exact entries is ten times the worst error of the default step in the step-size study, times the size of the row
# (in m/s² for the force rows).

# %%
sc_atol = 10 * max(e_def.values()) * P.g
tables = {m.V: model_sanity(m, atol=sc_atol, include_zeros=True, include_velocity=False, state_units=STATE_UNITS8)
          for m in sweep}
display.table(tables[10.0].rows(), tables[10.0].COLUMNS, "tab-lin-sanity",
              f"Gravity and kinematic entries and structural zeros at 10 m/s: from the trim attitude and velocity "
              f"against the perturbation result (tolerance {sc_atol:.1g} in the unit of the entry).",
              spec=["", "", "", "", ".6g", ".6g", ".2g", ".2g", "", ""])

# %%
log_sanity_checks(log, tables, SHOW)
all_hold = all(tables[V].all_hold for V in tables)
worst = max(abs(e.difference) for V in tables for e in tables[V])
log.property("sanity_sweep", f"gravity, kinematic and zero entries at all {len(tables)} speeds of the sweep: "
             "largest |difference| [unit of entry]", worst, all_hold, f"every entry within {sc_atol:.1g}",
             source="Sect. 3.3 text, eqs. (3.10)-(3.13)", unit="unit of entry")
log.table()

# %% [markdown]
# ### Dominant terms
#
# The text states that in forward flight entry (2,3), $Z_q/m + U_0$, is dominated by $U_0$; the same holds for
# (1,3), $X_q/m - W_0$, once $|W_0|$ is large. "Dominated" is taken to mean that the velocity is at least twice the
# aerodynamic remainder, $|a_{ij} - \text{velocity term}| \le 0.5\,|\text{velocity term}|$ (the `dominance` of
# `sanity_check`).

# %%
dom = {m.V: model_sanity(m, include_velocity=True, dominance=0.5).select("velocity") for m in sweep}
ratio_Z, ratio_X = pitch_rate_remainders(sweep)
fig, ax = display.new_figure()
plot_velocity_dominance(ax, Vs, ratio_Z, ratio_X)
display.figure(fig, "fig-lin-dominant", "How strongly the velocity terms dominate entries (2,3) and (1,3).")

# %%
display.table(dom[Vs[-1]].rows(), dom[Vs[-1]].COLUMNS, "tab-lin-velocity", f"Velocity terms at {Vs[-1]:g} m/s: the "
              "entry against its velocity part (holds: the velocity is at least twice the aerodynamic remainder). "
              "Only (2,3) is claimed dominated by the source.", spec=["", "", "", "", ".4g", ".4g", ".3g", ".3g", "",
                                                                     ""])

# %%
fwdZ = Vs >= 2.0
okZ = bool(np.all(ratio_Z[fwdZ] <= 0.5))
log.property("Zq_U0_dominated", "largest |Zq/m| / |U0| for V >= 2 m/s [-]", float(np.nanmax(ratio_Z[fwdZ])), okZ,
             "<= 0.5 (entry (2,3) dominated by U0 in forward flight)", source="Sect. 3.3 text; Sect. 3.6 item 5",
             unit="-")
V_X = dominated_from(Vs, ratio_X <= 0.5)
log.property("Xq_W0_dominated", "speed from which |Xq/m| / |W0| <= 0.5 holds up to the top speed [m/s]", V_X,
             bool(np.isfinite(V_X) and V_X < Vs[-1]), "exists below the top speed (dominated at high speed)",
             source="Sect. 3.6 item 2: entry (1,3) Xq - W0 dominated by -W0", unit="m/s")
log.table()

# %%
display.md(f"""Every gravity and kinematic entry and every structural zero matches its value from the trim at all
{len(tables)} speeds, to within {worst:.1g}. Entry (2,3) is dominated by $U_0$ from 2 m/s on: at the top speed
$Z_q/m$ is {100 * ratio_Z[-1]:.0f} % of $U_0$. Entry (1,3) is dominated by $-W_0$ only from {V_X:g} m/s on. At
moderate speed $W_0$ is small (at 10 m/s $W_0$ = {lin[10.0].W0:.2f} m/s, $\\theta_0$ =
{np.degrees(lin[10.0].theta0):.2f}°) while $X_q/m$ = {ders[10.0]['Xq'] / P.m:.2f} m/s/rad, the thrust tilted by the
flapping lag under a pitch rate, is close to $g\\tau_e$ = {P.g * P.tau_e:.2f} m/s/rad.""")

# %% [markdown]
# ## Linearization in a coordinated turn
#
# The general forms of eqs. (3.10)-(3.13) are stated for the source's straight-flight examples, $p_0 = q_0 = r_0 = 0$.
# About a steady coordinated turn (Table 3.1, row 4) the trim has body rates, and differentiating the same
# rigid-body equations (the errata section above, with the gyroscopic terms of Euler's equations kept) gives more
# entries. The gravity and velocity terms are unchanged; in addition
#
# $$ \frac{\partial\dot\theta}{\partial\phi} = -q_0\sin\phi_0 - r_0\cos\phi_0, \quad
# \frac{\partial\dot\phi}{\partial\theta} = \frac{q_0\sin\phi_0 + r_0\cos\phi_0}{\cos^2\theta_0}, \quad
# \frac{\partial\dot\phi}{\partial\phi} = (q_0\cos\phi_0 - r_0\sin\phi_0)\tan\theta_0 \label{eq-lin-turn-kin} $$
#
# are exact kinematic entries (they replace three structural zeros), and the Coriolis terms of the force rows and the
# inertia coupling of the moment rows are added to aerodynamic derivatives ("rate" terms):
#
# $$ \frac{\partial\dot u}{\partial v} = \frac{X_v}{m} + r_0,\;
# \frac{\partial\dot u}{\partial w} = \frac{X_w}{m} - q_0,\;
# \frac{\partial\dot v}{\partial u} = \frac{Y_u}{m} - r_0,\; \frac{\partial\dot v}{\partial w} = \frac{Y_w}{m} + p_0,\;
# \frac{\partial\dot w}{\partial u} = \frac{Z_u}{m} + q_0,\; \frac{\partial\dot w}{\partial v} = \frac{Z_v}{m} - p_0,
# \label{eq-lin-turn-coriolis} $$
# $$ \frac{\partial\dot q}{\partial p} = \frac{M_p + (I_{zz} - I_{xx})r_0 - 2I_{xz}p_0}{I_{yy}},\quad
# \frac{\partial\dot q}{\partial r} = \frac{M_r + (I_{zz} - I_{xx})p_0 + 2I_{xz}r_0}{I_{yy}}, $$
# $$ \begin{bmatrix}\partial\dot p/\partial x_j \\ \partial\dot r/\partial x_j\end{bmatrix} = \frac{1}{\Gamma}
# \begin{bmatrix} I_{zz} & I_{xz} \\ I_{xz} & I_{xx}\end{bmatrix}
# \begin{bmatrix} L_{x_j} + \partial L_g/\partial x_j \\ N_{x_j} + \partial N_g/\partial x_j\end{bmatrix},\;
# x_j \in \{p, q, r\},\; L_g = (I_{yy} - I_{zz})qr + I_{xz}pq,\; N_g = (I_{xx} - I_{yy})pq - I_{xz}qr .
# \label{eq-lin-turn-inertia} $$
#
# `analysis.helicopter.sanity.expected_terms` and `sanity_check` take the trim rates (and the inertias for the moment
# rows);
# `linearize_trim(..., allow_rates=True)` accepts a turning trim and its derivative extraction removes these terms.
# A rate term shares its entry with an aerodynamic derivative, so it is checked exactly once the aerodynamic part,
# $J^{-1}D$ with $D$ from the directly differentiated forces and moments, is removed from the entry.

# %% [markdown]
# **Rotor angular momentum in a turn.** The spinning rotor and drive train (polar inertia $I_{rot}$ about the
# shaft, the body $z$ axis) turn at $\Omega$ relative to the fuselage, so their angular momentum about the shaft is
# $I_{rot}(r - d\,\Omega)$, with $d = \pm 1$ the sense of rotation; in a turn the body rates tilt it, which takes
# the moment $I_{rot}(r - d\Omega)\,(q, -p, 0)$. The part $-d I_{rot}\Omega$ is the rotor's own spin: its
# gyroscopic moment is what the flapping equations carry (the $\pm d\,p/\Omega$, $\mp d\,q/\Omega$ terms of the
# tip-path-plane response, transmitted to the fuselage by the hub moment and the thrust tilt), so it must not
# appear again in Euler's equations. The part $I_{rot}\,r$ turns with the body; the flapping equations, written
# with the rotor speed relative to the hub, do not hold it, so it belongs to the rigid body: $I_{rot}$ is added to
# $I_{zz}$ in the gyroscopic terms $(I_{yy} - I_{zz})qr$ and $(I_{zz} - I_{xx})pr$. In the yaw balance
# ($I_{zz}\dot r$) the drive train appears through its reaction torque when the rotor speed is a state (PI
# governor, autorotation) and as $I_{rot}$ added to $I_{zz}$ when an ideal governor ties the rotor to the body. The
# model does this in every governor variant (`analysis.helicopter.xcell.Helicopter`), so a PI-governor turn trim is an
# equilibrium of the quasi-static 8-state model as well, and the full model with rotor states can be linearized
# about it. (The non-rotor parts of the drive train spin faster than the rotor and their own gyroscopic moment would
# belong to the rigid body; their inertia is not published, so it is not modelled.)

# %%
V_T, PSI_DOT = 10.0, 0.3  # [m/s], [rad/s] turn condition (to starboard)
tl = turn_linearization(heli, V_T, PSI_DOT)  # the model's own PI governor, and the ideal one of the 8-state model
lt, lf_T, lv_T = tl.model, tl.full, lin[V_T]  # lv_T: level flight at the same speed
log.compare("turn_body_rates", "trim body rates (p0, q0, r0) against psi' (-sin theta0, sin phi0 cos theta0, cos phi0 "
            "cos theta0) [rad/s]", [lt.p0, lt.q0, lt.r0], turn_body_rates(PSI_DOT, lt.theta0, lt.phi0),
            source="Table 3.1 row 4; Euler-angle kinematics", unit="rad/s", atol=1e-12)
res_T = tl.residual
log.property("turn_equilibrium", "largest |x'| of the quasi-static model at the PI-governor turn trim (psi' "
             "excluded) [SI units of x']", res_T, res_T < 1e-8, "< 1e-8 (an equilibrium of the reduced model too)",
             source="eq. (3.7); rotor angular momentum as derived above", unit="SI")
d_gov, d_gov_u = tl.governor_difference
log.property("turn_trim_governor_independent", "largest difference of the rigid-body states and of the inputs, PI "
             "against ideal-governor turn trim [SI]", [d_gov, d_gov_u], max(d_gov, d_gov_u) < 1e-9,
             "< 1e-9 (the same equilibrium)", source="rotor angular momentum as derived above", unit="SI")
err_T = tl.reduction_error
log.property("turn_full_schur_equals_quasi_static", "row-relative difference, [A B] of the reduced full model "
             "(rotor states kept, then eliminated) vs the quasi-static model, in the turn [-]", err_T, err_T < 1e-7,
             "< 1e-7 (same model; differences of truncation size)", source="eq. (3.8) (8-state form) about Table "
             "3.1 row 4", unit="-")
display.md(f"""The turn: V = {V_T:g} m/s, $\\dot\\psi$ = {PSI_DOT:g} rad/s ({np.degrees(PSI_DOT):.1f} °/s, to
starboard), trimmed with the model's PI governor at $\\phi_0$ = {np.degrees(lt.phi0):.2f}° (level flight at this
speed: {np.degrees(lv_T.phi0):.2f}°) and $\\theta_0$ = {np.degrees(lt.theta0):.2f}°, with body rates $p_0$ =
{lt.p0:.4f}, $q_0$ = {lt.q0:.4f} and $r_0$ = {lt.r0:.4f} rad/s. The quasi-static model's largest derivative at this
trim is {res_T:.1g} (SI), the ideal-governor trim of the same turn differs from it by {max(d_gov, d_gov_u):.1g}, and
the full model with its {len(lf_T.states)} states, linearized about the turn and reduced, reproduces the
quasi-static model to {err_T:.1g} (row-relative). The drive-train inertia $I_{{rot}}$ = {P.I_rot:g} kg m² enters
the gyroscopic terms, so the inertia of the rate terms below is $I_{{zz}} + I_{{rot}}$ = {lt.inertia.Izz:.3g} kg m².""")

# %%
log.table()

# %%
rl, cl, il = lt.labels()
display.matrix(lt.A, rl, cl, "tab-lin-A-turn", f"State matrix A in the coordinated turn, {trim_caption(lt)}, "
               f"ψ' = {PSI_DOT:g} rad/s, p0 = {lt.p0:.4f} rad/s, q0 = {lt.q0:.4f} rad/s, r0 = {lt.r0:.4f} rad/s. "
               "Highlighted: entries with a gravity, kinematic, velocity or rate term of the turn.", spec=".4g",
               blocks=(4, 4), highlight=term_mask(lt, ix, turn=True))

# %% [markdown]
# ### Extended sanity check in the turn

# %%
tsan = turn_sanity(heli, tl, sc_atol)
san_T, san_T_alone, san_fT = tsan.extended, tsan.alone, tsan.reduced
display.table(san_T.rows(), san_T.COLUMNS, "tab-lin-sanity-turn",
              f"Extended sanity check in the turn ({V_T:g} m/s, ψ' = {PSI_DOT:g} rad/s): gravity and kinematic "
              "entries "
              "and zeros against A; velocity and rate terms against A minus its aerodynamic part J⁻¹D (D from the "
              f"directly differentiated forces and moments); tolerance {sc_atol:.1g} in the unit of the entry.",
              spec=["", "", "", "", ".6g", ".6g", ".2g", ".2g", "", ""])

# %%
log_turn_sanity(log, san_T)
sel = san_fT.select("velocity", "rate")
log.property("turn_full_sanity_rate", "velocity and rate terms (aerodynamic part removed) holding on the reduced "
             "full model in the turn, inertia Izz + I_rot [-]", holding(sel),
             san_fT.all_hold and len(sel) > 0, "all, and every other sanity entry too",
             source="eqs. (3.10)-(3.13) re-derived with trim rates (eq. lin-turn-inertia)", unit="-")
sel = san_T_alone.select("gravity", "kinematic", "zero")
log.property("turn_sanity_A_alone", "gravity, kinematic and zero entries holding in the turn, from A alone [-]",
             holding(sel), san_T_alone.all_hold, "all",
             source="eqs. (3.10)-(3.13) re-derived with trim rates", unit="-")
dd_T = tsan.direct_error
log.property("turn_derivatives_direct_route", "row-relative difference, J(A−K_turn) vs derivatives of the applied "
             "forces and moments, force and moment rows [-]", dd_T, dd_T < 1e-7, "< 1e-7",
             source="eqs. (3.5)-(3.6)", unit="-")
kin_T = tsan.kinematic
log.property("turn_kinematic_rows_no_derivatives", "largest |A − K_turn| entry in the theta' and phi' rows "
             "[1/s or -]", kin_T, kin_T < 1e-9, "< 1e-9 (pure kinematics in a turn too)",
             source="eqs. (3.10)-(3.13), rows 4 and 8, with trim rates", unit="-")
log.table()

# %% [markdown]
# ### What the straight-flight forms miss in a turn
#
# The table lists every entry whose rigid-body term in the turn differs from the straight-flight form of
# eqs. (3.10)-(3.13), with the derivative that a straight-flight $K$ would wrongly absorb it into,
# $\Delta D = J(K_{turn} - K_{straight})$. This is a statement about the scope of the printed forms, not an
# erratum: the source states them for straight flight.

# %%
missed = missed_terms(lt, tsan.derivatives)
display.table([m.row() for m in missed], MISSED_COLUMNS, "tab-lin-turn-missed",
              f"Entries of A whose rigid-body term in the turn ({V_T:g} m/s, ψ' = {PSI_DOT:g} rad/s) is not the "
              "straight-flight form of eqs. (3.10)-(3.13) (a ratio is left blank where the derivative is below "
              "1e-9).", spec=["", "", "", "", ".4g", "", "", ".4g", "", ".4g", ".4g", "", ".3g"])

# %%
fail_pos = tsan.printed_failures
log.property("turn_printed_forms_miss", "entries where the straight-flight forms (zeros, kinematic rows) fail in "
             "the turn [(row, column)]", fail_pos, fail_pos == tsan.expected_failures and len(fail_pos) > 0,
             "exactly the non-zero rate-dependent kinematic entries of eq. lin-turn-kin",
             source="scope of eqs. (3.10)-(3.13) (straight flight)", unit="-")
a88 = lt.entry("phi", "phi")
log.property("turn_dphidot_dphi_zero", "A(8,8) = (q0 cos phi0 − r0 sin phi0) tan theta0 = theta'0 tan theta0 in the "
             "steady turn [1/s]", a88, abs(a88) < sc_atol and abs(tsan.terms[("phi", "phi")].value) < 1e-12,
             "0 (the general term vanishes because theta' = 0 at a steady trim)",
             source="eq. lin-turn-kin; Euler-angle kinematics", unit="1/s")
err_straight, kin_straight = tsan.straight_error, tsan.straight_kinematic
log.property("turn_straight_K_misattributes", "row-relative error of J(A − K_straight) against the direct "
             "derivatives in the turn, and its largest theta'/phi'-row entry [-, 1/s]", [err_straight, kin_straight],
             err_straight > 1e-3 and kin_straight > 0.1 * PSI_DOT,
             "> 1e-3 and > 0.1 psi' (the straight-flight K puts the rate terms into the derivatives)",
             source="eqs. (3.10)-(3.14) applied outside their scope", unit="-")
log.table()

# %%
big = largest_share(missed)
display.md(f"""The straight-flight forms miss {len(missed)} entries in this turn. Of the three kinematic entries
of <a href="#eq-lin-turn-kin"></a>, (4,8) = {lt.entry('theta', 'phi'):.4f} 1/s $= -\\dot\\psi\\cos\\theta_0$ and
(8,4) = {lt.entry('phi', 'theta'):.4f} 1/s $= \\dot\\psi/\\cos\\theta_0$ are where the printed zeros fail
(<a href="#check-linearization.turn_printed_forms_miss"></a>); (8,8) vanishes in a *steady* turn because
$q_0\\cos\\phi_0 - r_0\\sin\\phi_0 = \\dot\\theta_0 = 0$, so the printed zero holds there by the trim condition, not
by the form. The Coriolis and inertia-coupling terms cannot be seen in $A$ alone, but a straight-flight $K$ puts them
into the derivatives: the largest relative effect is on {big.absorbed}, off by {big.delta:.4g} {big.delta_unit}
({100 * big.share:.0f} % of its value {big.derivative:.4g} {big.delta_unit}). In general $X_v$ and $Y_u$ are off by $\\pm m r_0$
({P.m * lt.r0:.4g} N s/m here), $X_w$ and $Z_u$ by $\\mp m q_0$ ({P.m * lt.q0:.4g} N s/m).
Entries (6,6) and (7,7) carry $I_{{xz}}q_0$ terms, zero
here because the X-Cell's $I_{{xz}}$ is 0.""")

# %% [markdown]
# ### Modes in the turn and in level flight

# %%
# each level-flight mode beside the turn's mode of most similar participation (the turn couples the slow modes, so
# a mode's name may change: the spiral takes u with phi)
tm = turn_modes(lv_T, lt, V_T, sig8)
mt_lvl, mt_turn = tm.level, tm.turn
display.table(turn_mode_rows(mt_lvl, tm.turn_of), TURN_MODE_COLUMNS, "tab-lin-turn-modes",
              f"Modes at {V_T:g} m/s, level flight and coordinated turn (ψ' = {PSI_DOT:g} rad/s), named from their "
              "participation factors and paired by it.", spec=["", "", ".4f", ".4f", ".4g", ".4g", ".3f", ".3f", ""])
spiral_l, spiral_t = tm.pair("spiral")

# %%
fig, ax = display.new_figure()
plot_turn_modes(ax, mt_lvl, mt_turn, PSI_DOT)
display.figure(fig, "fig-lin-turn-eigs", f"Eigenvalues at {V_T:g} m/s with |λ| < 10 1/s (pitch and roll "
               "subsidences omitted): level flight and the coordinated turn.")

# %%
ph_l, ph_t = mt_lvl["phugoid"], mt_turn["phugoid"]
log.property("turn_stable", "largest real part of the eigenvalues in the turn [1/s]",
             float(np.max(lt.eigenvalues.real)), bool(np.all(lt.eigenvalues.real < 0)), "< 0 (stable, as in level "
             "flight at this speed)", source="Sect. 3.3 (eq. 3.8) about Table 3.1 row 4", unit="1/s")
log.table()

# %%
display.md(f"""The turn changes the fast modes little (Dutch roll {mt_lvl['Dutch roll'].wn:.3f} → 
{mt_turn['Dutch roll'].wn:.3f} rad/s, heave {mt_lvl['heave'].eigenvalue.real:.3f} →
{mt_turn['heave'].eigenvalue.real:.3f} 1/s) but couples the slow ones: the phugoid's natural frequency goes from
{ph_l.wn:.3f} to {ph_t.wn:.3f} rad/s and its damping ratio from {ph_l.zeta:.3f} to {ph_t.zeta:.3f}, and the mode
now involves the roll attitude ({', '.join(ph_t.dominant())}), through the attitude coupling (4,8) and (8,4) of
magnitude close to $\\dot\\psi$ = {PSI_DOT:g} rad/s; the spiral goes from {spiral_l.eigenvalue.real:.4f} to
{spiral_t.eigenvalue.real:.4f} 1/s (in the turn its mode is the {spiral_t.name}).""")

# %% [markdown]
# ## Stability requirements at hover and at the top speed
#
# The modes of the 8-state X-Cell model at the two ends of the sweep held against the shipped certification and
# handling-qualities criteria (`analysis/data/criteria/`, and the user's `CRITERIA` folder). A requirement that is
# not met is a finding about the aircraft, not a failed check of this chapter.

# %%
from analysis.present import compliance

# the first-order equivalent climb-rate response to collective at hover (the heave requirements), about its trim
_heave = heave_of(sweep[0])
_assume = ["Controls fixed: the linear model's inputs are held (no control system); the 8-state model, rotor "
           "states eliminated."]
compliance.chapter_section(log, mt_h, flight="hover", speed=float(sweep[0].V), model="xcell60", condition="hover",
                           label="lin-requirements-hover", assumptions=_assume + [f"Hover, V = {sweep[0].V:g} m/s."],
                           heave=_heave if _heave is not None else "no collective input among the model's inputs")

# %%
compliance.chapter_section(log, mt_f, flight="forward", speed=float(sweep[-1].V), model="xcell60",
                           condition=f"V{sweep[-1].V:g}", label="lin-requirements-top",
                           assumptions=_assume + [f"Level flight at the top speed of the sweep, V = {sweep[-1].V:g} "
                                                  "m/s."])

# %%
log.save()
