# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Case study: longitudinal motion of a helicopter at hover
#
# Section 3.3 of the source closes with a worked example: a six-state longitudinal hover model, quoted from the
# chapter's ref. [9], whose coefficients are quadratic polynomials in the collective pitch. The text finds its
# equilibrium, linearizes it by a Taylor expansion (eq. 3.18) into the constant matrices of eq. (3.19), and states
# that the controllability and observability matrices both have full rank 6. This chapter rebuilds each of those
# steps from the published parameter polynomials, with the project's own solver and perturbation routine, and
# checks every printed number against them.
#
# The source gives no units for this model. The numbers are used exactly as printed; every check below carries the
# unit "unstated (ref. [9])" or "-" rather than an invented one.

# %%
import inspect

import numpy as np

from analysis.present import display
from analysis.base.checks import CheckLog
from analysis.numerics.controllability import SCALING_NOTES
from analysis.helicopter.hover_case import (A_LAYOUT, B_LAYOUT, INPUTS, KINEMATIC, STATES, HoverCaseModel,
                                            load_hover_case)
from analysis.helicopter.hover_entries import log_printed_entries
from analysis.helicopter.hover_findings import (basin_study, claimed_rank, common_factor, entry_findings,
                                                largest_leading)
from analysis.helicopter.hover_studies import (continuum_study, heave_subsidence, hover_linearization, hover_ranks,
                                               log_remainder_checks, moment_force_ratios, reading_spread,
                                               square_equilibrium, unit_directions)
from analysis.present.hoverfigures import plot_collective_axis, plot_singular_values, plot_taylor_remainder
from analysis.present.hovertables import (EIGENVALUE_COLUMNS, ITERATION_COLUMNS, PARAMETER_COLUMNS, RATIO_COLUMNS,
                                          SINGULAR_VALUE_COLUMNS, SINGULAR_VALUE_SPEC, diagonal_text, eigenvalue_rows,
                                          iteration_rows, parameter_rows, pbh_columns, rate_labels, ratio_rows,
                                          side_by_side_labels, singular_value_rows)
from analysis.numerics.taylor import taylor_remainder
from analysis.numerics.newton import DEFAULTS as NEWTON_DEFAULTS

log = CheckLog("hover_case_study")
model = load_hover_case()
U, SRC_EQ = "unstated (ref. [9])", model.sources["equilibrium"]   # the model's unit; the equilibrium's citation
x0, u0 = model.x0, model.u0

# %% [markdown]
# ## The model
# <a id="sec-hover-model"></a>
#
# The state is $x = [x_1, x_2, x_3, x_4, \theta, q]^T$ and the input $u = [B_1, \theta_o]^T$. From the structure
# of $A$, $x_1$ and $x_3$ are horizontal and vertical positions whose rates are $x_2$ and $x_4$, $\theta$ is the
# pitch attitude and $q$ the pitch rate; $B_1$ is the longitudinal cyclic and $\theta_o$ the collective. The model
# is written as a state-dependent linear form
#
# $$\dot x = f(x, u) = A(x, u)\,x + B(x, u)\,u, \qquad y = C x \label{eq-hover-model}$$
#
# in which rows 1, 3 and 5 are kinematic ($\dot x_1 = x_2$, $\dot x_3 = x_4$, $\dot\theta = q$) and rows 2, 4 and 6
# carry the force and moment parameters $x_u, \dots, m_{B_1}$ and the constant $w_c$. Each parameter is a quadratic
# in $\theta_o$, and four of them are also multiplied by a state or an input: $x_w$ and $x_{\theta_o}$ by
# $-(\theta - B_1)$, $m_w$ and $m_{\theta_o}$ by $B_1$. That product structure is what makes $f$ nonlinear.
# <a href="#tab-hover-parameters"></a> lists the polynomials as read from the source and their values at the
# operating point.
#
# **Interpretation of garbled extraction.** Two items of the source are damaged by the PDF extraction.
# (i) The $\theta_o^2$ coefficient of $m_u$ reads "233.3.64", which is not a number. We read it as 233.364 (the
# second decimal point taken as spurious) and keep 2333.64 and 233.64 as alternatives; the check
# <a href="#check-hover_case_study.m_u_reading_irrelevant"></a> shows the reading changes nothing at the operating
# point, because $m_u$ multiplies $x_2 = 0$ and its quadratic coefficient only enters third-order Taylor terms.
# (ii) The printed $C$ matrix has three rows of uneven length. We do not transcribe it; $C$ is built from the
# text's definition $y = [\theta, x_4]^T$ (rows $e_5^T$ and $e_4^T$).
#
# The model as code, written once in `analysis.helicopter.hover_case` (the layout of eq. (3.16), the polynomials from
# `analysis/data/hover_case_eq3_16.toml`):

# %%
print(inspect.getsource(HoverCaseModel.matrices), inspect.getsource(HoverCaseModel.f), sep="\n")
print(f"A layout (0-based): {A_LAYOUT} \nkinematic ones: {KINEMATIC}\nB layout (0-based): {B_LAYOUT}")

# %%
display.table(parameter_rows(model, x0, u0), PARAMETER_COLUMNS, "tab-hover-parameters",
              "Parameter polynomials of eq. (3.16), p = factor · (c2 θo² + c1 θo + c0), from the list after "
              "eq. (3.16), and their values at the text's operating point (x0, u0) = (0, 0). Units unstated in "
              "the source.", spec=".6g")

# %% [markdown]
# Two relations in the list are worth noting because they support the reading of the factors: the polynomial of
# $x_w$ is the polynomial of $z_w$ and that of $x_{\theta_o}$ is that of $z_{\theta_o}$ (a vertical-force term tilted
# by the disc angle $\theta - B_1$ gives a horizontal-force term), and the moment polynomials $m_w$, $m_{\theta_o}$
# are the same force polynomials scaled by a common factor (computed below), as a moment arm would do.

# %%
ratios = moment_force_ratios(model)
display.table(ratio_rows(ratios), RATIO_COLUMNS, "tab-hover-ratios",
              "Coefficient-by-coefficient ratios of the moment and force polynomials (the common factor, about "
              f"{common_factor(ratios):.1f}, is consistent across both pairs; the constant terms "
              "differ slightly, as rounding of c0 to 3-4 digits allows).", spec=".5g")

# %%
f0 = model.f(x0, u0)
log.compare("f_at_text_equilibrium", "norm of f(x0, u0) at the text's (x0, u0) = (0, 0)", float(np.linalg.norm(f0)),
          0.0, source=SRC_EQ, unit=U, atol=1e-15)
C = model.C
log.property("C_from_definition", "output matrix C built from y = [theta, x4]", C.tolist(),
             bool(np.array_equal(C @ np.arange(1.0, 7.0), [5.0, 4.0])), "C x = [x5, x4] = [theta, x4]",
             source="Sect. 3.3 text after eq. (3.16): y = [theta, x4]^T (printed C garbled)", unit="-")
# The garbled m_u: the Jacobians at the operating point for every reading of its theta_o^2 coefficient.
readings, spread = reading_spread(model, x0, u0)
log.property("m_u_reading_irrelevant",
             f"largest change of [df/dx, df/du] at (x0, u0) over the readings {readings} of the garbled m_u "
             "theta_o^2 coefficient", spread, spread == 0.0, "0 (reading does not matter at theta_o = 0)",
             source=model.sources["parameters"] + " (m_u printed '233.3.64 theta_o^2', interpreted)", unit=U)
log.table()

# %% [markdown]
# ## The equilibrium
# <a id="sec-hover-equilibrium"></a>
#
# The text poses $f(x, u) = 0$ (eq. 3.17) and reports $(x_0, u_0) = (0, 0)$. That is six equations in eight
# unknowns, so something must be fixed before a square solver can be used. The structure of $A$ decides what:
# $x_1$ and $x_3$ appear in no derivative (columns 1 and 3 of $A(x, u)$ are zero and no parameter depends on
# them). They are positions, and hovering is possible at any position.

# %%
guess_x = np.array([0.01, 0.01, 0.01, 0.01, 0.01, 0.01])
cs = continuum_study(model, x0, u0, guess_x, [guess_x, np.array([1.0, 0.1, -2.0, 0.1, 0.05, 0.01])])
rk_x, rk_full, (n_f, n_z) = cs.jac_x, cs.jac_xu, cs.jac_xu_shape
display.md(rf"""Hence:

1. **Fix $u = u_0$ and solve for all six states.** The Jacobian $\partial f/\partial x$ has rank {rk_x.rank}, with
   null space spanned by $e_1$ and $e_3$; Newton's method cannot proceed (the project's Newton solver reports a
   singular Jacobian), and a least-squares solver (scipy's Levenberg-Marquardt) converges, but to a point whose
   $x_1$ and $x_3$ are simply those of its initial guess: the equilibria form a continuum
   $\{{(x_1, 0, x_3, 0, 0, 0)\}}$. The project's Gauss-Newton mode (`solve(..., method="gauss-newton")`) steps by
   the pseudo-inverse of the Jacobian, so it converges on the singular problem too; it returns the null directions
   of the Jacobian with the solution, and by default the *minimum-norm* equilibrium (the one nearest the origin),
   which is the text's point.
2. **Fix the positions $x_1 = x_3 = 0$ (a choice of origin) and solve the six equations for the six remaining
   unknowns $(x_2, x_4, \theta, q, B_1, \theta_o)$.** This system is square with a nonsingular Jacobian at the
   solution, so the inverse function theorem makes the equilibrium isolated: unique in a neighbourhood. The
   project's Newton solver and scipy's `root` (MINPACK hybrid method) are run independently from the same guess.

Equivalently: the full Jacobian $[\partial f/\partial x,\ \partial f/\partial u]$ ({n_f} × {n_z}) has
rank {rk_full.rank}, so the solution set of $f = 0$ near the operating point is a smooth manifold of dimension
{n_z} − {rk_full.rank} = {n_z - rk_full.rank}, and the continuum of item 1 (the $x_1$-$x_3$ plane) accounts for both
dimensions.""")

# %%
log.property("jac_x_rank", "numerical rank of df/dx at (x0, u0) (6 x 6)", rk_x.rank, rk_x.rank == 4,
             "4 < 6: singular (x1 and x3 appear in no derivative)", source="structure of A(x, u) in eq. (3.16)",
             unit="-")
log.compare("jac_x_null_space", "distance of the null space of df/dx from span(e1, e3) (norm of projector difference)",
          cs.null_distance, 0.0, source="structure of A(x, u) in eq. (3.16)", unit="-", atol=1e-12)
log.property("newton_fixed_u_singular",
             f"analysis.numerics.newton.solve (newton) on f(x, u0) = 0 for x (6 unknowns): {cs.newton_reason}",
             cs.newton_refused, cs.newton_refused, "refuses: singular Jacobian",
             source="structure of A(x, u) in eq. (3.16)", unit="-")
# Gauss-Newton (pseudo-inverse steps) on the same singular problem: minimum-norm solution and null directions.
gn, gn_xtol, lm_pos = cs.gauss_newton, cs.gn_xtol, cs.lm_positions
log.property("gauss_newton_fixed_u_minimum_norm", "analysis.numerics.newton.solve (gauss-newton) on f(x, u0) = 0 for x "
             f"(6 unknowns, rank-4 Jacobian) from the guess: x = {np.round(gn.x, 12).tolist()}, "
             f"||f|| = {np.linalg.norm(gn.residual):.1e}", gn.x.tolist(),
             gn.converged and gn.rank == 4 and cs.gn_error < gn_xtol,
             f"converges to the minimum-norm equilibrium, the text's x0 = 0 (within {gn_xtol:.1e}), with rank 4",
             source="eq. (3.17); structure of A(x, u) in eq. (3.16)", unit=U)
log.compare("gauss_newton_null_directions", "distance of the null directions returned by Gauss-Newton from "
          "span(e1, e3) (norm of projector difference)", cs.gn_null_distance, 0.0,
          source="structure of A(x, u) in eq. (3.16)", unit="-", atol=1e-12)
log.property("gauss_newton_nearest_guess", "gauss-newton with minimum_norm=False: (x1, x3) of the solution against "
             "those of the guess, largest |x2, x4, theta, q|", [cs.nearest_positions, cs.nearest_rest],
             cs.nearest_keeps_guess,
             "positions = those of the guess (minimum-norm steps do not move along the null directions), the rest 0",
             source="structure of A(x, u) in eq. (3.16)", unit=U)
# All eight unknowns at once (6 equations, 8 unknowns): the non-square problem.
log.property("gauss_newton_nonsquare", "gauss-newton on f(x, u) = 0 for (x, u) (6 equations, 8 unknowns): "
             "largest |z - z0| and distance of the null directions from span(e1, e3)",
             [cs.full_error, cs.full_null_distance], cs.full_ok,
             f"rank 6; the minimum-norm solution is the text's (x0, u0) = 0 (within {cs.full_xtol:.1e}); null "
             "directions span(e1, e3)",
             source="eq. (3.17)", unit=U)
log.property("scipy_fixed_u_continuum",
             f"scipy.optimize.root (lm) on f(x, u0) = 0 from two starts: (x1, x3) = {lm_pos[0].round(6).tolist()} "
             f"and {lm_pos[1].round(6).tolist()}, largest |x2, x4, theta, q| = {cs.lm_rest:.1e}",
             [p.tolist() for p in lm_pos], cs.lm_continuum,
             "both residuals 0, velocities/attitude 0, positions = those of the start (a continuum)",
             source="structure of A(x, u) in eq. (3.16)", unit=U)
log.property("jac_xu_rank", "numerical rank of [df/dx, df/du] at (x0, u0) (6 x 8)", rk_full.rank,
             rk_full.rank == 6, "6: solution set of f = 0 is locally a 2-dimensional manifold (8 - 6)",
             source="eq. (3.17)", unit="-")
log.table()

# %% [markdown]
# Now the square problem of item 2. The guess is deliberately off in every unknown.

# %%
w_guess = np.array([0.01, -0.01, 0.005, 0.002, 0.003, 0.004])
sq = square_equilibrium(model, x0, u0, w_guess)   # f with x1 = x3 = 0 fixed, of w = (x2, x4, theta, q, B1, theta_o)
g_reduced, w_text, newton, rk_r, x_tol = sq.problem, sq.w_text, sq.newton, sq.jac, sq.x_tol
# The solver stops at ||f|| < tol; the unknowns are then known to about tol / sigma_min(J) (sigma_min small because
# x_B1 = -0.0035 and z_theta_o = -0.0354 are small). The comparison tolerance is ten times that bound.
display.table(iteration_rows(newton), ITERATION_COLUMNS, "tab-hover-newton",
              "Newton iterations (analysis.numerics.newton.solve, central-difference Jacobian) on the square equilibrium "
              f"problem with x1 = x3 = 0 fixed. Stopping rule ||f|| < {NEWTON_DEFAULTS['tol']:g}; smallest "
              f"singular value of the Jacobian {rk_r.singular_values[-1]:.3g}, so the unknowns are resolved to "
              f"about {x_tol / 10:.1e}.", spec=[".0f", ".3e", ".3e"])

# %%
log.compare("newton_equilibrium", "equilibrium (x2, x4, theta, q, B1, theta_o) by analysis.numerics.newton.solve, x1 = x3 = 0",
          newton.x, w_text, source=SRC_EQ, unit=U, atol=x_tol)
log.compare("scipy_equilibrium", "equilibrium (x2, x4, theta, q, B1, theta_o) by scipy.optimize.root (hybr)",
          sq.scipy.x, w_text, source=SRC_EQ, unit=U, atol=x_tol)
log.compare("newton_vs_scipy", "Newton solution minus scipy solution", newton.x - sq.scipy.x, np.zeros(6),
          source="independent cross-check (scipy.optimize.root)", unit=U, atol=x_tol)
log.property("reduced_jacobian_rank", f"rank of the 6 x 6 Jacobian of the square problem at the solution "
             f"(2-norm condition number {sq.cond:.3g})", rk_r.rank, rk_r.full,
             "6: nonsingular, so the equilibrium is isolated (inverse function theorem)", source=SRC_EQ, unit="-")
log.table()

# %% [markdown]
# How large is the neighbourhood? With $x = 0$ and $B_1 = 0$, row 4 of $f$ reduces to
# $z_{\theta_o}(\theta_o)\,\theta_o$, which vanishes at $\theta_o = 0$ and at both roots of the $z_{\theta_o}$
# polynomial; rows 2 and 6 then vanish too. So eq. (3.17) has two more equilibria on the collective axis, one of
# them close to the text's (<a href="#fig-hover-equilibria"></a>). Newton's method started near each finds it.
# Random starts in a box a tenth of that distance wide all return to the origin. In a box four tenths as wide the
# printout below counts where the starts end: any that reach the neighbouring equilibrium show that Newton's basin
# of attraction of the text's point is not large compared with the spacing of the roots.

# %%
roots_zt, other = g_reduced.collective_axis(w_guess)
log.compare("other_equilibria", "theta_o of the other equilibria found by Newton from guesses near them",
          other[:, 5], roots_zt, source="roots of the z_theta_o polynomial (parameter list after eq. (3.16))",
          unit=U, atol=x_tol)
# starts in boxes of 0.1 and 0.4 times the nearest root's distance, from one generator (seed 5; it goes on to draw
# the Taylor-remainder directions below, so the order of the draws decides the numbers)
basin = basin_study(g_reduced, roots_zt, x_tol, seed=5, small=(0.1, 30), large=(0.4, 100))
box_s, cnt_s = basin.small.box, basin.small.counts
box_l, cnt_l, bad_l = basin.large.box, basin.large.counts, basin.large.elsewhere
log.property("local_uniqueness", f"Newton from 30 random starts in a box of half-width {box_s:.4g} around the origin "
             f"(a tenth of the distance |theta_o| = {basin.nearest:.5g} to the nearest other equilibrium): number "
             "returning to (0, 0)", cnt_s[0], cnt_s[0] == 30, f"all 30 within {x_tol:.1e}", source=SRC_EQ, unit="-")
log.property("basin_larger_box", f"Newton from 100 random starts in a box of half-width {box_l:.4g}: starts reaching "
             f"theta_o = 0, {roots_zt[0]:.5f}, {roots_zt[1]:.4f} (and elsewhere/no convergence: {bad_l})", cnt_l,
             bad_l == 0, "every start reaches one of the three known equilibria", source=SRC_EQ, unit="-")
print(basin.summary())
log.table()

# %%
fig = display.drawn(plot_collective_axis, model, roots_zt)
display.figure(fig, "fig-hover-equilibria",
               "Row 4 of f at x = 0, B1 = 0 as a function of the collective θo: it vanishes at the text's θo = 0 "
               f"and at θo = {roots_zt[0]:.5f} and {roots_zt[1]:.4f}, the roots of the z_θo polynomial.")

# %% [markdown]
# ## Taylor expansion and the dropped terms
# <a id="sec-hover-taylor"></a>
#
# Eq. (3.18) expands $f$ about the operating point and keeps the first-order terms. Because $f(x_0, u_0) = 0$ the
# constant term drops out, and the linear terms are the Jacobians, obtained here with the project's general
# perturbation routine (`analysis.numerics.linearize.linearize`, central differences, step chosen per variable as
# $\max(h_{abs}, h_{rel}|z_i|)$). They are compared with an analytic differentiation of the polynomials
# (`HoverCaseModel.exact_jacobian`), at the operating point and, to exercise the nonlinear terms, at an arbitrary
# point away from it.
#
# To check that the dropped terms are really small, the remainder $R(\varepsilon) = \|f(z_0 + \varepsilon d) -
# J\,\varepsilon d\|$ is evaluated along random unit directions $d$ of the eight-dimensional $(x, u)$ space. It
# should shrink like $\varepsilon^2$, with coefficient $\|\tfrac12 D^2 f[d, d]\|$ (estimated independently by a
# second central difference). Units being unstated, the unweighted unit directions are a convention, not a
# physical scaling.

# %%
lz = hover_linearization(model, x0, u0, [0.1, 0.2, -0.3, 0.05, 0.04, -0.02, 0.03, 0.07])
log.compare("jacobian_vs_exact", "perturbation [A, B] minus analytic Jacobian at (x0, u0), elementwise",
          lz.AB, lz.exact, source="eq. (3.18) first-order terms", unit=U, atol=1e-9)
log.compare("jacobian_is_A_of_x0", "analytic Jacobian minus A(x0, u0), B(x0, u0) (the sums dA/dz x, dB/dz u vanish "
          "at 0)", lz.exact, lz.frozen, source="eq. (3.16) at (0, 0)", unit=U, atol=1e-15)
log.compare("jacobian_vs_exact_off_point", f"perturbation minus analytic Jacobian at z = {lz.z_off.tolist()}",
          lz.J_off, lz.J_off_exact, source="eq. (3.16) (product rule)", unit=U, atol=1e-8)
# Four random unit directions in (x, u) (the generator continues from the basin study above).
tay = taylor_remainder(model.f_xu, cs.z0, lz.AB, unit_directions(basin.rng, 4, 8), np.logspace(-6, -1, 26))
log_remainder_checks(log, tay, U)
log.table()

# %%
fig = display.drawn(plot_taylor_remainder, tay.eps, tay.remainder, tay.slopes, tay.second)
display.figure(fig, "fig-hover-taylor-remainder",
               "Remainder of the first-order Taylor expansion of eq. (3.18) along four random unit directions in "
               "(x, u): second order near the operating point (slopes fitted for ε ≤ 10⁻³ in the legend). Over "
               f"ε ∈ [10⁻², 10⁻¹] the fitted slopes are {display.joined(tay.slopes_high, '.2f')}: the cubic and "
               f"quartic terms (coefficients up to about {largest_leading(model.parameters['m_w'], 2):.0f} in m_w) "
               "begin to count. The relative remainder ‖R‖/‖Jεd‖ reaches 1 % at ε ≈ "
               f"{display.joined(tay.eps_at_1pct, '.2g')} along d1–d4.")

# %% [markdown]
# ## The linearized matrices against eq. (3.19)
# <a id="sec-hover-linear"></a>
#
# At $(x_0, u_0) = (0, 0)$ every product term of $f$ has a zero factor, so the Jacobian entries are simply the
# parameters evaluated at $\theta_o = 0$ (<a href="#check-hover_case_study.jacobian_is_A_of_x0"></a>): the constant
# coefficients $c_0$ of the "factor 1" parameters, zero for the four parameters multiplied by $-(\theta - B_1)$ or
# $B_1$, and $-w_c$ in entry (2,5). Each printed entry is checked against that value with a tolerance of half a unit
# in its last printed digit; printed zeros are checked as exact zeros. <a href="#tab-hover-A"></a> and
# <a href="#tab-hover-B"></a> show the computed and the printed matrices side by side.

# %%
status = log_printed_entries(log, model, lz.Jx, lz.Ju, U)    # checks A_i_j, B_i_j: half a unit in the last digit
log.table()

# %%
lbl_r = rate_labels(STATES, "unstated")
display.matrix(np.hstack([lz.A, model.A_printed]), lbl_r, side_by_side_labels(STATES, "unstated"),
               "tab-hover-A", "Linearized A at (x0, u0): computed by perturbation (left) beside eq. (3.19) as printed "
               "(right). Highlighted: printed entries that disagree with the parameter polynomials.", spec=".5g",
               blocks=(6, 6), highlight=np.hstack([~status["A"], ~status["A"]]))

# %%
display.matrix(np.hstack([lz.B, model.B_printed]), lbl_r, side_by_side_labels(INPUTS, "unstated"),
               "tab-hover-B", "Linearized B at (x0, u0): computed by perturbation (left) beside eq. (3.19) as printed "
               "(right).", spec=".5g", blocks=(6, 2), highlight=np.hstack([~status["B"], ~status["B"]]))

# %%
ef = entry_findings(model, lz.Jx, status)   # the disagreeing entries; (2,5) and (6,6) computed and printed
display.md(f"""Only entry {", ".join(e for e, _ in ef.bad)} disagrees
({", ".join(f'<a href="#check-hover_case_study.{c}"></a>' for _, c in ef.bad)}): the model's $-w_c$ is
${ef.model_25:+.4g}$, the print shows ${ef.print_25:g}$, {ef.ratio_25:.3g} times $w_c$ itself. Entry (6,6), printed
${ef.print_66:g}$, is $m_q(0) = {ef.model_66:.5g}$ rounded to {ef.decimals_66} decimals and
{"passes" if ef.passes_66 else "fails"}. The disagreement matters for the dynamics: (2,5) couples the pitch
attitude into the horizontal acceleration, and <a href="#tab-hover-eigs"></a> shows that the printed matrix has
quite different eigenvalues.""")

# %%
display.table(eigenvalue_rows(lz.A, model.A_printed), EIGENVALUE_COLUMNS, "tab-hover-eigs",
              "Eigenvalues of the computed and the printed linearized A (sorted by real part). The double zero is "
              f"the two positions; {display.fmt(heave_subsidence(lz.A), '.4f')} the heave subsidence.", spec=".4f")

# %% [markdown]
# ## Controllability and observability
# <a id="sec-hover-ctrb"></a>
#
# The text forms $M = [B\ AB\ \cdots\ A^5B]$ and $O = [C; CA; \dots; CA^5]$ and reports both of rank 6. The
# matrices are built with python-control (`ctrb`, `obsv`); the rank is decided by `analysis.numerics.controllability.
# numerical_rank` from the singular values against the tolerance $\max(\text{shape})\,\epsilon\,\sigma_{max}$, and
# every singular value is shown with its margin $\sigma_i/\text{tol}$. Scaling matters for such decisions:
#
# > Rank is invariant under state, input and output scaling, but the numerical rank is decided relative to the
# > largest singular value, and $M$ stacks powers $A^kB$ whose size changes like $\rho(A)^k$; its singular values
# > spread over decades. The decision is therefore repeated with the columns of $M$ (rows of $O$) scaled to unit
# > norm and with a power-of-two diagonal balancing of the state coordinates, and is accepted as robust when all
# > three agree with a wide gap.
#
# The PBH test, $\operatorname{rank}[A - \lambda I,\ B] = 6$ and $\operatorname{rank}[A - \lambda I;\ C] = 6$ for
# each eigenvalue $\lambda$, names the modes that fail and gives their directions.

# %%
print(SCALING_NOTES)
ranks = hover_ranks(lz.A, lz.B, C, model.A_printed, model.B_printed)
rM, rO, T, r_ob, pbh = ranks.ctrb, ranks.obsv, ranks.T, ranks.obsv["raw"], ranks.pbh
display.table(singular_value_rows({"M": rM, "O": rO}), SINGULAR_VALUE_COLUMNS, "tab-hover-sv",
              "Singular values of the controllability matrix M (6 × 12) and the observability matrix "
              f"O (12 × 6) of the computed linear model, with the tolerance and margins. Balancing scale "
              f"T = diag({diagonal_text(T)}).", spec=SINGULAR_VALUE_SPEC)

# %%
fig = display.drawn(plot_singular_values, rM, rO)
display.figure(fig, "fig-hover-sv", "Singular values of M and O under the three scalings, with the rank "
               f"tolerances; an exact zero is drawn at 10⁻²⁰. M has all {rM['raw'].rank} far above its tolerance; "
               f"O has {ranks.obsv_missing} at round-off level or zero.")

# %%
display.table(pbh.rows(), pbh_columns("unstated"), "tab-hover-pbh",
              "PBH test per distinct eigenvalue of the computed A. Deficient directions: the left null vectors of "
              "[A−λI, B] (uncontrollable) or the right null vectors of [A−λI; C] (unobservable), named by their "
              "dominant states.", spec=".4g")

# %%
(n_pub_c, src_c), (n_pub_o, src_o) = claimed_rank(model, "controllability"), claimed_rank(model, "observability")
log.property("ctrb_rank", f"rank of M = [B AB ... A^5 B] (raw SVD; smallest sigma {rM['raw'].smallest_kept:.3g}, "
             f"{rM['raw'].kept_margin:.2g} times the tolerance {rM['raw'].tol:.2g})", rM["raw"].rank,
             rM["raw"].rank == n_pub_c, f"{n_pub_c} (full): controllable", source=src_c, unit="-")
log.property("ctrb_rank_scaling", "rank of M raw, column-equilibrated and balanced", list(ranks.ctrb_ranks.values()),
             ranks.ctrb_robust, "the same, with margin > 1e6 in every case",
             source="numerical robustness (Sect. 3.3 claim)", unit="-")
log.property("obsv_rank", "rank of O = [C; CA; ...; CA^5] with y = [theta, x4]", r_ob.rank, r_ob.rank == n_pub_o,
             f"{n_pub_o} (full): observable", source=src_o, unit="-", erratum=ranks.observability_erratum())
log.property("obsv_rank_scaling", "rank of O raw, row-equilibrated and balanced", list(ranks.obsv_ranks.values()),
             ranks.obsv_robust, "the same, with a gap sigma_r/sigma_(r+1) > 1e10 in every case",
             source="numerical robustness (Sect. 3.3 claim)", unit="-")
# The same with the matrices exactly as printed.
r_Mp, r_Op, r_Opos, r_Ored = ranks.ctrb_printed, ranks.obsv_printed, ranks.obsv_positions, ranks.obsv_reduced
log.property("ctrb_rank_printed", "rank of M from the printed A, B of eq. (3.19)", r_Mp.rank, r_Mp.rank == n_pub_c,
             f"{n_pub_c}", source=src_c, unit="-")
log.property("obsv_rank_printed", "rank of O from the printed A of eq. (3.19) and y = [theta, x4]", r_Op.rank,
             r_Op.rank == n_pub_o, f"{n_pub_o}", source=src_o, unit="-",
             erratum=f"rank {r_Op.rank} also with the printed A (entry (2,5) is irrelevant): columns 1 and 3 of the "
                     f"printed A and of C are zero, so rank O <= 4; the claim of rank 6 cannot come from this C.")
log.table()

# %%
log.property("pbh_controllable", "eigenvalues failing rank [A - lambda I, B] = 6",
             [complex(m.eigenvalue) for m in pbh.uncontrollable], pbh.controllable is True,
             "none (consistent with rank M = 6)", source=src_c, unit="-")
log.property("pbh_unobservable_mode",
             "eigenvalues failing rank [A - lambda I; C] = 6, with the span of their null directions",
             [complex(m.eigenvalue) for m in pbh.unobservable], ranks.positions_unobservable,
             "lambda = 0 only, 2 directions spanning (x1, x3): the positions", source=src_o, unit="-",
             unordered=True)
defic = ranks.pbh_deficiency
log.property("pbh_consistent_with_O", "6 - rank O against the PBH deficiencies summed over eigenvalues",
             [6 - r_ob.rank, defic], 6 - r_ob.rank == defic, "equal", source="PBH test (Hautus)", unit="-")
# What the text's claim would need: position outputs, or dropping the positions.
log.property("obsv_with_positions", "rank of O with x1 and x3 added to the outputs (y = [theta, x4, x1, x3])",
             r_Opos.rank, r_Opos.rank == 6, "6: observable once the positions are measured",
             source="what the Sect. 3.3 claim would need", unit="-")
log.property("obsv_without_positions", "rank of O of the 4-state model (x2, x4, theta, q) with y = [theta, x4]",
             r_Ored.rank, r_Ored.rank == 4, "4 (full): velocities and attitude are observable",
             source="what the Sect. 3.3 claim would need", unit="-")
log.table()

# %% [markdown]
# Controllability holds, and physically so: the linear model splits into two chains. The collective $\theta_o$
# drives the vertical velocity $x_4$ through $z_{\theta_o}$ and hence the height $x_3$; the cyclic $B_1$ drives the
# pitch rate $q$ through $m_{B_1}$ (and $x_2$ through $x_{B_1}$), the pitch rate integrates into $\theta$, the
# attitude tilts the force into horizontal acceleration through $-w_c$, and that integrates into $x_1$. Each chain
# has its own input, so even the double eigenvalue at zero (the two positions) is reachable.
#
# Observability does not hold: with $y = [\theta, x_4]$ the two positions are invisible. They are integrators that
# act on nothing else, and neither is measured; the PBH test isolates exactly this, the eigenvalue $\lambda = 0$
# with null directions $e_1$ and $e_3$. The velocity-attitude part of the model is observable, and adding position
# measurements makes the whole model observable. The text's "both full rank 6" is therefore half right; the
# observability half is recorded as an erratum (<a href="#check-hover_case_study.obsv_rank"></a>). It does not
# depend on the erroneous entry (2,5), nor on the garbled $C$ being read differently, as long as the outputs are the
# attitude and the vertical velocity that the text defines.
#
# ## Summary of findings

# %%
display.md(f"""- Entry (2,5) of the printed $A$ in eq. (3.19) is ${ef.print_25:g}$; the parameter list gives
  $-w_c = {-model.w_c:+.4g}$ (sign and a factor of {abs(ef.ratio_25):.3g}).
- The printed observability conclusion (rank 6) cannot hold for outputs $\\theta$ and $x_4$: the rank
  is {r_ob.rank}, the positions being unobservable.
- The equilibrium $(0, 0)$ is confirmed, but as a member of a continuum (any position); with the positions
  fixed it is isolated, with two further equilibria on the collective axis, the nearest at
  $\\theta_o = {basin.nearest_root:.4f}$.
- The garbled $m_u$ coefficient does not affect any result of this chapter.""")

# %%
log.save()
