# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Trim of the nonlinear helicopter model
#
# Sect. 3.2 of the source chapter trims a nonlinear model $\dot X = f(X, U)$ (eq. 3.1) by perturbing the trim
# variables one at a time to form a Jacobian (eq. 3.2) and updating them by eq. (3.3). The source's own model
# (its Chapter 2) is not available, so this chapter trims the project's documented model of the X-Cell 60
# miniature helicopter (`analysis/helicopter/xcell/`, parameters in `analysis/data/xcell60.toml`), a small flybar
# machine
# like the chapter's R50 and AF25B. It shows the model, the hover trim and its physical checks, Newton against the
# chord method of the text's step list, a continuation from hover towards $V_{ne}$, what happens at the edge of the
# envelope, and trims started far from the solution.

# %%
import math

import numpy as np

from analysis.present import display
from analysis.base.checks import CheckLog
from analysis.present.figures import plot_level_sweep
from analysis.present.trimfigures import (plot_autorotation, plot_climb, plot_convergence, plot_free_rotor,
                                          plot_ideal_edge, plot_lateral, plot_longitudinal, plot_turn_bank,
                                          plot_turns)
from analysis.helicopter.trim import KNOT, START_COLUMNS, TABLE_3_1, far_starts, level_flight, table_3_1_published, trim
from analysis.helicopter.trim.studies import compare_methods, envelope_end, hover_balance, static_derivatives, tally
from analysis.helicopter.trim.rowstudies import (autorotation_study, bank_turn_study, climb_study, free_rotor_study,
                                                 lateral_study, level_sweeps, longitudinal_study, turn_study)
from analysis.present.trimtables import (AUTOROTATION_COLUMNS, BANK_COLUMNS, CLIMB_QUANTITIES, EDGE_COLUMNS,
                                         FREE_ROTOR_COLUMNS, HOVER_COLUMNS, LATERAL_QUANTITIES, LONGITUDINAL_QUANTITIES,
                                         METHOD_COLUMNS, PROBLEM_COLUMNS, TABLE31_COLUMNS, TURN_COLUMNS,
                                         VARIANT_COLUMNS, autorotation_rows, bank_rows, edge_record, edge_rows,
                                         free_rotor_rows, hover_rows, largest_components, method_rows,
                                         problem_rows, table31_rows, trim_columns, trim_rows, turn_rows, variant_rows)
from analysis.helicopter.xcell import Helicopter, load_params, parameter_rows

log = CheckLog("trim")
P = load_params("xcell60")
heli = Helicopter(P)
deg = 180 / math.pi

# %% [markdown]
# ## The model
#
# The helicopter is a rigid body with body axes $x$ forward, $y$ starboard, $z$ down, Euler angles
# $\phi, \theta, \psi$ and state
# $X = [u, w, q, \theta, v, p, r, \phi, \psi, a_1, b_1, \Omega, \omega_i]$: the eight rigid-body states in the order
# of eq. (3.8), the heading, the tip-path-plane tilts aft ($a_1$) and to starboard ($b_1$), the rotor speed and the
# integral of the governor's speed error. The inputs are $U = [\theta_c, \theta_{1s}, \theta_{1c}, \theta_{cr}]$.
#
# **Main rotor.** Blade-element thrust with uniform induced inflow $\lambda_0$ from Glauert's momentum theory,
# both relative to the tip-path plane, whose normal $n$ is the thrust direction:
# $$C_T = \mathrm{sat}\Big(\frac{a\sigma}{2}\Big[\theta_c\Big(\frac13 + \frac{\mu^2}{2}\Big)
#   + \frac{\mu_z - \lambda_0}{2}\Big]\Big), \qquad
#   \lambda_0 = \frac{C_T}{2\sqrt{\mu^2 + (\lambda_0 - \mu_z)^2}},$$
# where $\mu$ is the in-plane and $\mu_z = -V_{hub}\cdot n/(\Omega R)$ the through-plane (upflow) hub velocity
# over tip speed. The pair is solved by Newton's method on $\lambda_0$ to $10^{-15}$, far below the Jacobian
# perturbation steps ($10^{-7}$). $\mathrm{sat}$ is a softplus saturation at $\pm C_{T,max}$ (Sect. 3.2's
# advice to smooth the lift limit). Torque $C_Q = C_T(\lambda_0 - \mu_z) + \frac{\sigma C_{D0}}{8}(1+\mu^2)$ and
# an in-plane H-force $\frac{\sigma C_{D0}}{4}\mu$; together they give the classical profile power
# $\frac{\sigma C_{D0}}{8}(1 + 3\mu^2)$, and the forward tilt of the disc brings the fuselage's parasite power in
# through $\mu_z$.
#
# **Flapping.** First-order tip-path plane with the flybar time constant $\tau_e = 16/(\gamma_{fb}\Omega)$:
# $$\tau_e \dot a_1 = -a_1 + A_{lon}\theta_{1s} + 2K_\mu\big(\tfrac43\theta_c - \lambda_0\big)\mu_x - \tau_e q
#   + s\,\frac{p}{\Omega}, \qquad
#   \tau_e \dot b_1 = -b_1 + B_{lat}\theta_{1c} - 2K_\mu\big(\tfrac43\theta_c - \lambda_0\big)\mu_y - \tau_e p
#   - s\,\frac{q}{\Omega},$$
# with $s = +1$ for a rotor turning counter-clockwise seen from above and $-1$ clockwise. The $\pm p/\Omega$,
# $\mp q/\Omega$ gyroscopic cross terms come from harmonic balance of the flap equation; for $s = +1$ a nose-up
# pitch rate tilts the disc to port, the "left roll tendency" the source invokes for the sign of $X_q$. The hub
# force is $T n$ at $(0, 0, -h_{mr})$ and the hub spring adds $K_\beta a_1$ (pitch) and $K_\beta b_1$ (roll),
# i.e. a hub moment $(K_\beta + T h_{mr})$ per radian of tilt.
#
# **Tail rotor, fin, tail, fuselage.** The tail rotor uses the same inflow theory with its thrust along
# $s\,y$ for $\theta_{cr} > 0$ (anti-torque); the vertical fin and horizontal tail are flat plates with lift
# slope and quadratic drag, the tail in the main-rotor downwash while the wake skew reaches it (smooth switch);
# the fuselage has drag areas $S_x, S_y, S_z$ and sits in the downwash.
#
# **Rotor speed.** $I_{rot}\,(\dot\Omega - s\dot r) = Q_e - Q_{mr} - n_{tr}Q_{tr}$ with engine torque
# $Q_e = P_{max}\,\mathrm{sat}_{[0,1]}(K_p(\Omega_{nom} - \Omega) + K_i\omega_i)/\Omega$, $\dot\omega_i =
# \Omega_{nom} - \Omega$, or $Q_e = 0$ in autorotation. The shaft torque reacts on the fuselage in yaw.
# Gravity and the rigid-body equations complete $f$; $I_{xz}$ enters through $\Gamma = I_{xx}I_{zz} - I_{xz}^2$.
# In Euler's gyroscopic terms the yaw inertia is $I_{zz} + I_{rot}$: the drive train's angular momentum
# $I_{rot}r$ turns with the body, while that of its spin, $I_{rot}\Omega$, is carried by the flapping equations'
# $p/\Omega$, $q/\Omega$ terms (derived in the linearization chapter, same in every governor variant).
#
# Sign conventions that do not depend on the rotation direction: $\theta_{1s} > 0$ tilts the disc aft,
# $\theta_{1c} > 0$ to starboard. The parameters are in <a href="#tab-xcell-params"></a>; the ones the paper does
# not give are marked as assumed, with the reason.

# %%
display.table(parameter_rows(P), ["symbol", "value", "unit", "meaning", "source"], "tab-xcell-params",
              f"Parameters of the {P.name} read from <code>analysis/data/xcell60.toml</code>. Source keys: "
              + "; ".join(sorted({f"{m['source']}: {m['citation']}" for m in P.meta.values()})) + ".",
              spec=".4g")

# %% [markdown]
# ## The trim problem
#
# Following steps 1-3 of Sect. 3.2, a trim problem is data: the flight condition, the trim variables with their
# perturbation steps and the trim targets. Table 3.1's first row, steady level flight or hover, has the variables
# $\theta_c, \theta_{1c}, \theta_{1s}, \theta_{cr}, \phi, \theta$ and the targets
# $\dot u, \dot v, \dot w, \dot p, \dot q, \dot r$. The model's rotor states must be steady too, so the model adds
# its closure: $a_1, b_1$ with $\dot a_1, \dot b_1$, and the governor integral $\omega_i$ (the throttle) with
# $\dot\Omega$, the rotor being held at $\Omega_{nom}$. <a href="#tab-problem"></a> is generated from the
# declaration the code uses.

# %%
prob0 = level_flight(0.0)
display.table(problem_rows(prob0, heli), PROBLEM_COLUMNS, "tab-problem",
              f"The declared problem “{prob0.row}” with the model's closure; tolerance "
              f"{prob0.tol:g} on the 2-norm of the targets [m/s², rad/s²].", spec=".3g")

# %% [markdown]
# ## Hover trim

# %%
hov = trim(prob0, heli, method="newton")
display.table(hover_rows(hov), HOVER_COLUMNS, "tab-hover-trim",
              f"Hover trim of the {P.name} (Newton, {hov.iterations} iterations, residual "
              f"{np.linalg.norm(hov.residual):.1e}).", spec=".5g")

# %% [markdown]
# Physical checks of the hover trim: thrust against weight (the difference is the download of fuselage and tail
# in the downwash), induced velocity and power against momentum theory, tail-rotor moment against main-rotor
# torque, and the attitude signs the clockwise rotor implies: its torque reaction yaws the nose left, the tail
# rotor pushes the tail to port, and the helicopter hovers rolled to starboard so that the disc's side force
# cancels the tail rotor's.

# %%
hb = hover_balance(hov, trim(prob0, heli.with_params(rotation=-P.rotation)), P)
log.compare("hover_thrust_weight", "vertical thrust component against weight plus download [N]", hb.vertical_thrust,
            hb.weight_and_download, source="force balance (Sect. 3.2 trim targets w' = 0)", unit="N", rtol=0.01)
log.compare("hover_thrust_weight_only", "main rotor thrust against weight [N]", hb.thrust, hb.weight,
            source="momentum balance, thrust = weight at hover", unit="N", rtol=0.03)
log.compare("hover_vi", "induced velocity against sqrt(T/(2 rho A)) [m/s]", hb.v_i, hb.v_momentum,
            source="momentum theory", unit="m/s", rtol=1e-9)
log.compare("hover_power", "main rotor power against ideal induced + profile power [W]", hb.power,
            hb.power_momentum, source="momentum theory + blade-element profile power sigma C_D0/8", unit="W", rtol=1e-6)
log.compare("hover_tail_moment", "tail rotor + fin side force times l_tr against main rotor torque [N m]",
            hb.tail_moment, hb.torque, source="yaw moment balance r' = 0", unit="N m", rtol=0.01)
log.property("hover_phi_sign", "roll attitude at hover [deg]", hov.values["phi"] * deg,
             (hov.values["phi"] > 0) == (P.rotation < 0) and abs(hov.values["phi"]) < 0.15,
             "> 0 (starboard) for a clockwise rotor, small", source="lateral force balance with tail rotor thrust",
             unit="deg")
log.property("hover_theta_small", "pitch attitude at hover [deg]", hov.values["theta"] * deg,
             abs(hov.values["theta"]) < 0.02, "|theta| < 1.2 deg (hub above c.g., no x offset)",
             source="longitudinal moment balance", unit="deg")
log.property("mirror", "lateral trim with the rotation reversed: max |change| of theta_c, theta_1s, theta_cr, "
             "theta, and of phi, theta_1c + mirror [rad]", hb.mirror_deviation, hb.mirror_holds,
             "< 1e-9: the lateral trim mirrors", source="symmetry of the model in the rotation direction")
log.table()

# %% [markdown]
# ## Newton against the chord method
#
# The text's step list (steps 4-10) forms the Jacobian once and reuses it: the chord method, which converges
# linearly, while Newton's method, re-forming it at every iterate, converges quadratically. Both start from the
# declared initial guess; scipy's `root` (MINPACK hybrid, its own finite-difference Jacobian and Broyden
# updates) solves the same residual function for comparison. Between the two lies Broyden's method
# (`method="broyden"`): the Jacobian is formed once, as in the chord method, and after every step corrected by the
# rank-one update $J \leftarrow J + (\Delta Y - J\,\Delta x)\,\Delta x^T/(\Delta x^T\Delta x)$, which makes
# it agree with the last step's change of the residual; it converges superlinearly at one evaluation per
# iteration.

# %%
mc = compare_methods(prob0, heli, newton=hov)  # the hover trim above is Newton's
newt, chord, broy, sci = mc.newton, mc.chord, mc.broyden, mc.scipy
fig, ax = display.new_figure()
plot_convergence(ax, newt, chord, broy, sci, prob0.tol)
display.figure(fig, "fig-convergence", "Residual norm per iteration of the hover trim from the same initial "
               "guess; dotted: tolerance.")

# %%
q_newton, q_chord = newt.measured_order, chord.measured_order
display.table(method_rows(newt, chord, broy, sci), METHOD_COLUMNS, "tab-convergence",
              "Convergence of the hover trim. Order q_k = log(e_{k+1}/e_k)/log(e_k/e_{k-1}): last value for Newton, "
              f"median for chord (whose residual ratio settles at {mc.chord_settled:.3f}); Broyden's residual "
              f"ratio falls to {mc.broyden_ratios[-1]:.1e} in its last step (superlinear); cond(J) of Broyden: its one "
              "difference Jacobian.", spec=".3g")

# %%
log.property("newton_order", "measured order of Newton's method [-]", q_newton[-1], q_newton[-1] > 1.6,
             "about 2 (quadratic)", source="Sect. 3.2, eqs. (3.1)-(3.3): Newton's convergence is quadratic")
log.property("chord_order", "measured order of the chord method [-]", float(np.median(q_chord)),
             abs(float(np.median(q_chord)) - 1) < 0.15, "about 1 (linear)",
             source="Sect. 3.2, eqs. (3.2)-(3.3), steps 4-10: the chord method's is linear")
log.property("chord_cheaper", "model evaluations, chord / Newton [-]", chord.n_evals / newt.n_evals,
             chord.n_evals < newt.n_evals, "< 1 here", source="Sect. 3.2: chord 'saving considerable "
             "computational cost'")
log.property("broyden_superlinear", "Broyden: residual ratio of the last two steps against the chord method's "
             "settled ratio [-]", mc.broyden_ratios[-2:].tolist(),
             bool(np.all(mc.broyden_ratios[-2:] < 0.1 * mc.chord_settled)),
             "each < a tenth of the chord method's (superlinear)", source="Sect. 3.2 (between Newton and chord)")
log.property("broyden_fewest_evaluations", "model evaluations of the hover trim, Broyden against chord and Newton [-]",
             [broy.n_evals, chord.n_evals, newt.n_evals], broy.n_evals < chord.n_evals < newt.n_evals,
             "Broyden < chord < Newton", source="Sect. 3.2 (between Newton and chord)")
log.compare("broyden_agrees", "max |difference| of the trim variables, Broyden against Newton [rad]",
            mc.difference("broyden"), 0.0, source="Sect. 3.2, eq. (3.3)", unit="rad", atol=1e-8)
log.compare("scipy_agrees", "max |difference| of the trim variables, scipy against Newton [rad]",
            mc.difference("scipy"), 0.0, source="cross-check on the same residual", unit="rad", atol=1e-8)
log.table()

# %% [markdown]
# ## Continuation from hover towards $V_{ne}$
#
# "One can always start with hover condition and increase flight speed in a comfortably small step": each trim
# below starts from the previous one, in 1 kt steps up to the assumed $V_{ne}$, and when a trim fails the step is
# halved towards the failing speed to locate the edge.

# %%
lv = level_sweeps(heli, P.V_ne)   # 1 kt steps; the Broyden sweep of the next section too
speeds, sweep, ideal, sweep_b = lv.speeds, lv.newton, lv.ideal, lv.broyden
fig, axs = display.new_figure(2, 2, figsize=(9, 6.5))
plot_level_sweep(axs, sweep, ideal, P.P_eng_max)
display.figure(fig, "fig-sweep", f"Level-flight trim from hover to {sweep.V[-1] / KNOT:.2f} kt "
               f"({len(sweep.results)} trims, {sweep.n_evals} model evaluations): controls, attitudes, power "
               "(dashed: the same trims with an ideal governor, no power limit) and the condition number of the "
               "last Newton Jacobian.")

# %%
Preq, i_min = lv.power, lv.minimum_power
log.property("power_bucket", "speed of minimum power [kt]", sweep.V[i_min] / KNOT, 0 < i_min < len(Preq) - 1
             and Preq[i_min] < 0.95 * Preq[0], "interior minimum, at least 5 % below hover power",
             source="physical argument: power required has a minimum (the bucket) between hover and high speed, "
             "induced power falling and parasite power rising with speed", unit="kt")
log.property("forward_tilt", "pitch attitude at the last trim [deg]", sweep.value("theta")[-1] * deg,
             sweep.value("theta")[-1] < sweep.value("theta")[0], "nose down, increasing with speed",
             source="propulsive force from the forward-tilted rotor", unit="deg")
log.table()

# %% [markdown]
# Along a continuation the Jacobian changes little from one speed to the next, so Broyden's method can start each
# trim from the last (updated) Jacobian of the previous one and form none by differences, and the initial guess
# can be extrapolated through the two previous trims (a secant predictor). The same 1 kt sweep that way:

# %%
n_common, d_b, n_newton_grid = lv.agreement.n_common, lv.agreement.difference, lv.agreement.reference_evaluations
display.md(f"""Broyden with the Jacobian reused: {len(sweep_b.results)} trims, {sweep_b.n_evals} model evaluations
({sweep_b.n_evals / len(sweep_b.results):.1f} per trim), against {n_newton_grid} for Newton's on the same speeds
({n_newton_grid / n_common:.1f} per trim); the trims agree to {d_b:.1g} and the first speed that does not trim is
{sweep_b.failed_speed / KNOT:.0f} kt for both.""")
log.property("broyden_sweep", "1 kt sweep, Broyden with Jacobian reuse and secant predictor against Newton: "
             "trims, model evaluations, largest difference of the trim variables [-, -, rad]",
             [len(sweep_b.results), sweep_b.n_evals, n_newton_grid, d_b],
             len(sweep_b.results) == n_common and sweep_b.failed_speed == speeds[n_common]
             and sweep_b.n_evals < 0.5 * n_newton_grid and d_b < 1e-7,
             "same trims (to 1e-7) and the same first failing speed, with fewer than half the evaluations",
             source="Sect. 3.2 (continuation from hover)")
log.table()

# %% [markdown]
# ## The edge of the envelope
#
# The continuation stops short of the assumed $V_{ne}$. The text asks for "professional judgement" on whether
# such a failure is numerical or physical; here the evidence is the following.

# %%
last, err, V_edge = lv.last, sweep.failure, lv.V_edge
display.md(
    f"* The last converged trim is at {V_edge:.6f} m/s ({V_edge / KNOT:.3f} kt); the first failure, at "
    f"{sweep.failed_speed:.6f} m/s, reports: *{err.detail if err else 'none'}*.\n"
    f"* There the shaft power required is {last.outputs['P_req']:.1f} W against $P_{{eng,max}}$ = "
    f"{P.P_eng_max:g} W, the throttle is {last.outputs['throttle']:.6f}, and the Jacobian's condition number has "
    f"grown from {sweep.results[0].cond:.3g} at hover to {last.cond:.3g}: the column of the throttle state "
    f"$\\omega_i$ vanishes as the smooth throttle saturation flattens, so the Jacobian becomes singular.\n"
    f"* With an ideal governor (no power limit) the same problem trims on to {ideal.V[-1] / KNOT:.0f} kt "
    f"(power {ideal.output('P_req')[-1]:.0f} W), with thrust coefficient at most "
    f"{max(ideal.output('C_T_mr')):.4f} against $C_{{T,max}}$ = {P.C_T_max_mr}: neither thrust limit nor "
    "numerics stop the trim first.\n"
    "* Verdict: the failure is physical, the engine's power limit; the level-flight top speed of this model is "
    "where power required meets power available, below the assumed $V_{ne}$.")

# %%
log.property("edge_power_limit", "power required at the last converged trim / P_eng_max [-]",
             last.outputs["P_req"] / P.P_eng_max, last.outputs["P_req"] > 0.99 * P.P_eng_max,
             "> 0.99: the edge is the power limit", source="Sect. 3.2: failure near V_ne, numerical or physical")
log.property("edge_not_numerical", "ideal-governor trims beyond the edge [kt]", ideal.V[-1] / KNOT,
             ideal.V[-1] > V_edge, "> edge speed", source="Sect. 3.2: failure near V_ne, numerical or physical",
             unit="kt")
log.table()

# %% [markdown]
# ### Where the trims without power limit end
#
# The ideal-governor sweep above is not stopped by a failure: it ends where its list of speeds ends, the last
# 1 kt step below the assumed $V_{ne}$. To find its own edge it is continued here to twice $V_{ne}$ with the same
# refinement, and along it are tracked the quantities that could end a trim: the main and tail rotor thrust
# coefficients against their smooth limits, the inflow iterations, the advance ratio, the flapping, the disc angle
# of attack (the flow through the tip-path plane, $\arctan(\mu_z/\mu)$, negative with the disc tilted forward)
# and the horizontal tail's wake switch $K_{ht}$ (<a href="#tab-ideal-edge"></a>, <a href="#fig-ideal-edge"></a>).
# The Jacobian is recomputed by central differences at each trim and its smallest singular value and singular
# vectors give the direction in which it becomes singular.

# %%
heli_ideal = heli.with_governor("ideal")
end = envelope_end(heli_ideal, ideal)
beyond, b_last, V_stop, null_stop, null_end = end.beyond, end.last, end.V_stop, end.null_stop, end.null_end
edge = [edge_record(r, heli_ideal, P)
        for r in end.shown((0.0, 20.0, 40.0, float(round(ideal.V[-1] / KNOT)), 65.0, 69.0))]
display.table(edge_rows(edge), EDGE_COLUMNS,
              "tab-ideal-edge",
              "Ideal-governor level-flight trims continued beyond $V_{ne}$ (the last three rows: the refinement "
              "towards the failing speed); Jacobian by central differences at each trim.",
              spec=[".6g", ".3f", ".3f", ".3f", ".3f", ".3f", ".4f", ".2f", ".4f", ".9f", "", ".4f", ".0f", ".3g",
                    ".3g"])

# %%
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_ideal_edge(axs, beyond, sweep, P, V_edge)
display.figure(fig, "fig-ideal-edge", f"Ideal-governor level-flight trims from hover to {V_stop / KNOT:.3f} kt "
               "(beyond the assumed V_ne, dotted; dashed: the power-limited edge with the PI governor): thrust "
               "coefficients against their limits, wake switch, and the Jacobian's condition number.")

# %%
smooth_stop, V_stop_wider, lim = end.smooth_stop, end.V_stop_wider, end.limits
nv, nt = null_stop["variables"], null_stop["targets"]
top_t = largest_components(nt, 3)
o_s = b_last.outputs
display.md(
    f"* The chapter's ideal-governor sweep converged at all {len(ideal.results)} of its {len(speeds)} requested "
    f"speeds; at its last, {ideal.V[-1] / KNOT:.0f} kt, the condition number of the central-difference Jacobian "
    f"is {null_end['cond']:.3g} (smallest singular value {null_end['singular_values'][-1]:.3g}): nothing is "
    "singular there, the sweep simply ends.\n"
    f"* Continued, the trims stop at {V_stop:.6f} m/s ({V_stop / KNOT:.3f} kt); the first failure, at "
    f"{beyond.failed_speed:.6f} m/s, reports *{beyond.failure.detail}*.\n"
    f"* At the last converged trim the tail rotor thrust is {o_s['T_tr']:.4f} N against "
    f"$C_{{T,max,tr}}\\,\\rho A_{{tr}} (\\Omega_{{tr}} R_{{tr}})^2$ = {lim.T_tr_max:.4f} N "
    f"(ratio {lim.tail_ratio:.9f}), needed to balance a main rotor torque of {o_s['Q_mr']:.2f} N m "
    f"(power {o_s['P_req']:.0f} W) at the tail arm {P.l_tr} m; the tail rotor collective is "
    f"{b_last.values['theta_cr'] * deg:.1f} deg and still rising without effect.\n"
    f"* The smallest singular value is {null_stop['singular_values'][-1]:.3g} against "
    f"{null_stop['singular_values'][-2]:.3g} for the next (cond {null_stop['cond']:.3g}); its variable direction is "
    f"theta_cr {nv['theta_cr']:+.6f}, every other component below "
    f"{end.null_others('theta_cr'):.1g} in magnitude: the tail rotor collective alone. Its column has norm "
    f"{end.column_norm('theta_cr'):.3g} against {end.other_column_norm('theta_cr'):.3g} and more for the other "
    "variables, and acts mostly on " + ", ".join(f"{t} {c:+.3g}" for t, c in end.column_terms("theta_cr"))
    + " (per rad): yaw, with the side force and the roll moment the tail rotor also produces. The target direction "
    "the Jacobian can no longer reach is the part of that column the other seven variables cannot replace, "
    + ", ".join(f"{k} {nt[k]:+.3f}" for k in top_t) + ".\n"
    f"* Nothing else is at a limit: the main rotor is at {o_s['C_T_mr'] / P.C_T_max_mr:.3f} of $C_{{T,max}}$ "
    f"(slope of its smooth saturation {lim.slope_mr:.7f}, against {lim.slope_tr:.3g} for the tail rotor's), advance "
    f"ratio {o_s['mu']:.3f}, "
    f"flapping $a_1$ = {b_last.values['a1'] * deg:.2f} deg, $b_1$ = {b_last.values['b1'] * deg:.2f} deg, "
    f"the inflow iterations take {o_s['inflow_iterations'][0]} and {o_s['inflow_iterations'][1]} steps, and the wake "
    f"switch $K_{{ht}}$ differs from 1 by at most {end.K_ht_deviation:.1g} over the "
    "last 10 kt.\n"
    f"* The smoothing width does not set the edge: with $s_{{CT}}$ halved and doubled the stop is at "
    + " and ".join(f"{v:.6f}" for v in smooth_stop.values())
    + f" m/s ({end.smooth_spread:.1g} m/s from the nominal). The limit does: with $C_{{T,max,tr}}$ 10 % higher the "
    f"trims go on to {V_stop_wider / KNOT:.3f} kt.\n"
    "* Verdict: the ideal-governor trims end at a physical limit of the model, the tail rotor's thrust limit (the "
    "yaw control runs out: the pedal cannot balance the torque of the power the rotor then absorbs). The "
    "smooth saturation only decides how the Jacobian becomes singular (the tail rotor collective's column fades "
    "instead of vanishing at a kink). The speed lies beyond the power-limited edge and the assumed $V_{ne}$; "
    "it has no operational meaning for this engine.")

# %%
src_edge = "Sect. 3.2: failure near V_ne, numerical or physical"
log.property("ideal_sweep_complete", "ideal-governor sweep to V_ne: cond(J) at its last trim [-]",
             null_end["cond"], ideal.failure is None and len(ideal.results) == len(speeds)
             and null_end["cond"] < 1e3, "every requested speed trims, cond < 1e3 at the last: the sweep ends, "
             "it does not fail", source=src_edge)
log.compare("ideal_stop_tail_thrust", "tail rotor thrust at the last ideal-governor trim / thrust at C_T,max,tr [-]",
          lim.tail_ratio, 1.0, source=src_edge, atol=1e-6)
log.property("ideal_stop_null_direction", "|theta_cr component| of the Jacobian's near-null vector [-]",
             abs(nv["theta_cr"]), abs(nv["theta_cr"]) > 0.999 and null_stop["cond"] > 1e6,
             "> 0.999 with cond > 1e6: the tail rotor collective has lost its effect", source=src_edge)
log.property("ideal_stop_main_rotor_clear", "main rotor C_T / C_T,max at the last ideal-governor trim [-]",
             o_s["C_T_mr"] / P.C_T_max_mr, o_s["C_T_mr"] / P.C_T_max_mr < 0.9 and end.inflow_iterations <= 10
             and end.K_ht_deviation < 1e-3,
             "< 0.9, every inflow iteration within 10 steps, K_ht settled: no other saturation, inner iteration or "
             "switch at the stop", source=src_edge)
log.compare("ideal_stop_not_smoothing", "stop speed with s_CT halved and doubled [m/s]",
          np.array(list(smooth_stop.values())), np.full(len(smooth_stop), V_stop), source=src_edge, unit="m/s",
          rtol=1e-4)
log.property("ideal_stop_moves_with_limit", "stop speed with C_T,max,tr 10 % higher [kt]", V_stop_wider / KNOT,
             V_stop_wider > V_stop + 1 * KNOT, "> 1 kt above the nominal stop: the tail rotor limit sets it",
             source=src_edge, unit="kt")
log.table()

# %% [markdown]
# ## Starting far from the solution
#
# Without continuation, Newton is started at 30 kt from guesses further and further from the solution, every
# variable of Table 3.1 offset by the same factor of a typical size (10 deg for the angles, 5 deg for the
# collective); which starts converge, and why the others fail, is in <a href="#tab-far"></a>.

# %%
V_far = 30 * KNOT
ref = trim(level_flight(V_far), heli, x0=sweep.results[30])
starts = far_starts(level_flight(V_far), heli, ref, (0.0, 0.5, 1.0, 2.0, 3.0, 5.0))
display.table([s.row() for s in starts], START_COLUMNS, "tab-far",
              "Newton trims at 30 kt from far initial guesses, without continuation (random signs per variable).",
              spec=".3g")

# %% [markdown]
# Small and moderate offsets converge to the same trim; large offsets put the iterate where the linearised step
# is poor: the last iterate of each failed start (remark column) has the main rotor thrust coefficient at its
# smooth limit $\pm C_{T,max}$ (collective far off) or the throttle saturated at 0 or 1, where a column of the
# Jacobian (collective or governor state) vanishes and the Jacobian is singular. The failure is numerical (a bad start,
# not a
# missing trim: the same condition trims from nearby), triggered by a physical saturation. This is the text's point
# about "closeness of the initial
# guess": continuation from hover is the robust way in.

# %%
log.property("far_small_converge", "starts within 5 deg of the solution that converge [-]",
             sum(1 for s in starts if s.scale <= 0.5 and s.converged),
             all(s.converged for s in starts if s.scale <= 0.5), "all", source="Newton's local convergence")
log.table()


# %% [markdown]
# ## Every flight condition of Table 3.1
#
# Table 3.1 of the source lists, for six trimmed flight conditions, the trim variables and the trim targets. Each
# row is declared in `analysis/helicopter/trim/problems.py` as a trim problem for the same engine (the registry `TABLE_3_1`), and
# <a href="#tab-table31"></a> is generated from those declarations, the model's closure included.
#
# **How the published table was read.** The PDF extraction of Table 3.1 is garbled in three places. The rows
# "climb or descent" and "autorotation" are merged into one line, with two variable lists and two target lists
# run together; the first list (no collective, $\gamma_v$ last) belongs to climb or descent, the second, with a
# seventh variable printed as a garbled "$\mathcal{V}_v$" and a seventh target "$\Omega_{rotor}$", to
# autorotation: we read the seventh variable as $\gamma_v$ and the seventh target as the rotor-speed equation
# $\dot\Omega$, which is what a steady autorotation needs (no engine torque, so the rotor speed must be balanced by
# the airflow). The coordinated turn lists "$\theta_c$" twice; the second, in the place where every other row has
# the tail rotor collective, is read as $\theta_{cr}$. The lateral row's "$\theta_{c_x}$" is likewise read as
# $\theta_{cr}$. The text under the table says that in some rows the collective is "set by a predefined value":
# those are the rows without $\theta_c$ among the variables.

# %%

EXPLAIN = {
    "lateral": "published γh replaced by γv: γh is prescribed (varied), γv takes up the vertical balance; "
               "the literal reading is solved below",
}
published = table_3_1_published()
rows31 = table31_rows(heli, EXPLAIN)
display.table([r.row() for r in rows31], TABLE31_COLUMNS, "tab-table31",
              "Table 3.1 generated from the declared problems of <code>analysis.helicopter.trim.TABLE_3_1</code>, "
              "beside the published variables as the PDF extraction prints them. Targets: ' is d/dt.")

# %%
log.property("table31_rows", "rows of Table 3.1 declared [-]", len(TABLE_3_1),
             list(TABLE_3_1) == list(published), "all six, in the published order",
             source="Table 3.1")
log.property("table31_agree", "rows whose declared variables and targets differ from the published reading [-]",
             sorted(r.key for r in rows31 if r.differ), all(not r.differ for r in rows31 if r.key != "lateral"),
             "only the lateral row (explained)", source="Table 3.1")
log.table()

# %% [markdown]
# Every trim below is solved by Newton's method and reports its iterations and final residual; a trim that does
# not converge raises `TrimError`, which stops the chapter and so the build. The reference condition of the
# rows with a held collective is the level trim at $V_{ref}$ = 10 m/s, close to the bottom of the power bucket,
# where the collective is held at its level-flight value.

# %%
V_ref = 10.0
ref = trim(level_flight(V_ref), heli)
tc_ref = ref.values["theta_c"]


display.md(f"Reference: level flight at {V_ref:g} m/s ({V_ref / KNOT:.1f} kt), collective "
           f"{tc_ref * deg:.3f} deg, shaft power {ref.outputs['P_req']:.0f} W; Newton converged in "
           f"{ref.iterations} iterations to a residual of {ref.residual_norm:.1e}.")

# %% [markdown]
# ## Climb and descent
#
# The collective is set to a predefined value and the flight-path angle $\gamma_v$ is a trim variable
# (Table 3.1, second row). At $V_{ref}$ the collective is stepped around its level-flight value, each trim started
# from the last. In forward flight momentum theory gives a simple estimate: the induced velocity hardly changes
# when the climb rate is small against the airspeed, so the extra power is the rate of work against gravity,
# $\Delta P \approx W V_c$.

# %%
climb = climb_study(heli, ref, V_ref, np.linspace(-0.03, 0.03, 13), P.weight)
offsets, cs, climbs = climb.offsets, climb.sweep, climb.sweep.trims
tc_arr, gv, Vc = cs.theta_c, cs.gamma_v, cs.climb_rate
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_climb(axs, tc_arr, gv, tc_ref, cs.dP, cs.dP_mr, Vc, P.weight)
display.figure(fig, "fig-climb", f"Climb and descent at {V_ref:g} m/s with the collective held at predefined "
               "values around the level trim: flight-path angle against collective, and climb rate against the "
               "change of shaft power, with the momentum-theory estimate.")

# %%
display.table(trim_rows(climbs, CLIMB_QUANTITIES), trim_columns(CLIMB_QUANTITIES), "tab-climb",
              f"Climb and descent trims at {V_ref:g} m/s (Newton; residual 2-norm in m/s², rad/s²).",
              spec=[".3f", ".3f", ".3f", ".1f", ".2f", ".2f", ".0f", ".1e"])

# %%
i_lvl, k1 = climb.level, climb.near             # k1: about ±1 m/s of climb rate
ratio, ratio_mr, tr_share, dl = cs.power_ratio(k1), cs.main_rotor_ratio(k1), cs.tail_share(k1), cs.download
log.compare("climb_level", "flight-path angle at the level-flight collective [rad]", gv[i_lvl], 0.0,
          source="Table 3.1 row 2 with theta_c at the row 1 value", unit="rad", atol=1e-7)
log.property("climb_monotonic", "smallest slope d gamma_v / d theta_c over the sweep [-]",
             float(np.min(np.diff(gv) / np.diff(tc_arr))), bool(np.all(np.diff(gv) > 0)),
             "> 0: more collective climbs", source="Sect. 3.2: collective set by a predefined value")
log.compare("climb_power", "extra power over weight times climb rate, at about ±1 m/s [-]", ratio, np.ones(2),
          source="momentum theory in forward flight: ΔP ≈ W V_c", unit="-", rtol=0.15)
log.table()

# %%
display.md(
    f"The trims climb at {Vc[k1[1]]:.2f} m/s and descend at {-Vc[k1[0]]:.2f} m/s for a change of collective of "
    f"±{abs(offsets[k1[1]]) * deg:.2f} deg. The extra power is {ratio[1]:.3f} (climb) and {ratio[0]:.3f} "
    f"(descent) times $W V_c$. Two effects make up the excess. The tail rotor's power follows the main rotor "
    f"torque and is {100 * tr_share[1]:.1f} % of the change in the climb. The thrust itself changes, by "
    f"{climb.thrust_change[1]:+.2f} N in the climb and {climb.thrust_change[0]:+.2f} N in the "
    f"descent, because the download of fuselage and tail in the downwash goes from {dl[i_lvl]:.2f} N in level "
    f"flight to {dl[k1[1]]:.2f} N and {dl[k1[0]]:.2f} N: the main rotor alone gives "
    f"$\\Delta P_{{mr}}/(T V_c)$ = {ratio_mr[1]:.3f} and {ratio_mr[0]:.3f}, closer to one.")

# %% [markdown]
# ## Autorotation
#
# With the engine off the rotor-speed equation $\dot\Omega = 0$ joins the targets and $\gamma_v$ the variables
# (Table 3.1, third row). The rotor speed is held at its nominal value $\Omega_{nom}$ and is not a variable: the
# collective is the one that makes the net torque of main and tail rotors zero at that speed, and $\gamma_v$ is
# the steady descent angle that supplies the power. The airspeed $V$ of the declaration is along the flight path;
# the horizontal speed is $V\cos\gamma_v$.
#
# **Where the inflow model is valid.** Glauert's momentum inflow is a good model in climb, in edgewise flight and
# in descent faster than twice the hover induced velocity $v_h$ (the windmill-brake state). For slower axial
# descent the wake is not carried away from the disc: in the vortex-ring and turbulent-wake states momentum
# theory has no valid solution and the model's thrust and torque are unreliable. `analysis.helicopter.xcell.wake_state`
# flags the approximate region $0 < V_d/v_h < 2$ with edgewise speed below $v_h$ ($V_d$ the descent velocity
# through the disc, $v_h$ at the current thrust); every trim below is checked to lie outside it.

# %%
# the lowest airspeed with an autorotation: continued downwards from the lowest trim until Newton fails (these
# trims are not part of the Table 3.1 sections' count)
auto = autorotation_study(heli, P, [13.0, 14.0, 15.0, 17.0, 19.0, 21.0])
autos, au, Vd_energy = auto.trims, auto.sweep, auto.energy_rate
Vd, Vh = au.descent_rate, au.V_horizontal
display.md(f"The airspeeds are chosen where an autorotation exists on this model: below about "
           f"{auto.lowest_speed:.0f} m/s there is none, because the descent rate the rotor needs is larger than the "
           "airspeed itself (the flight path would have to be steeper than vertical).")

# %%
display.table(autorotation_rows(au.states, Vd_energy), AUTOROTATION_COLUMNS, "tab-autorotation",
              "Steady autorotation at several airspeeds (engine off, rotor at its nominal speed). "
              "P_level/W: power of level flight at the same horizontal speed over the weight, the energy estimate "
              "of the descent rate.", spec=[".1f", ".2f", ".2f", ".2f", ".2f", ".2f", ".1f", ".1e", ".2f", "s", ".0f",
                                          ".1e"])

# %%
fig, ax = display.new_figure()
plot_autorotation(ax, autos, Vh, Vd, Vd_energy)
display.figure(fig, "fig-autorotation", "Autorotative descent rate against horizontal speed, labelled with the "
               "airspeed along the path and the descent angle; dashed: power of powered level flight at the same "
               "horizontal speed over the weight.")

# %%
log.compare("auto_torque", "largest net rotor torque Q_mr + n_tr Q_tr in autorotation [N m]",
          float(np.max(np.abs(au.net_torque))), 0.0, source="Table 3.1 row 3: rotor-speed target, no engine torque",
          unit="N m", atol=1e-7)
log.property("auto_rotor_speed", "largest |Omega - Omega_nom| over the autorotation trims [rad/s]",
             max(abs(r.X[11] - P.Omega_nom) for r in autos),
             all(r.X[11] == P.Omega_nom and r.outputs["Q_e"] == 0.0 for r in autos),
             "0, with zero engine torque", source="Table 3.1 row 3: rotor speed a trim target, held at nominal", unit="rad/s")
log.property("auto_descends", "largest flight-path angle in autorotation [deg]", float(np.max(au.gamma_v)) * deg,
             bool(np.all(au.gamma_v < 0)), "< 0 (descent)",
             source="energy: with no engine the rotor's power comes from the descent", unit="deg")
log.property("auto_valid_inflow", "smallest V_d / v_h over the autorotation trims [-]",
             au.descent_ratios[0], au.clear_of_vortex_ring,
             "outside the vortex-ring region (windmill brake, > 2)",
             source="momentum theory: no valid solution for 0 < V_d/v_h < 2")
log.table()

# %%
i15 = auto.index(15.0)
display.md(
    f"On this model the autorotation is steep: at {auto.V[i15]:g} m/s along the path the helicopter descends at "
    f"{-autos[i15].gamma_v * deg:.0f} deg and {Vd[i15]:.1f} m/s, with {Vh[i15]:.1f} m/s of horizontal speed and "
    f"the collective at {autos[i15].values['theta_c'] * deg:.1f} deg. The reason is the large profile power of "
    f"the small, fast-turning rotor: in hover it is "
    f"{hov.outputs['P_mr'] - hov.outputs['T_mr'] * hov.outputs['v_i_mr']:.0f} W of the {hov.outputs['P_mr']:.0f} W "
    f"main rotor power, and level flight at the horizontal speeds of these trims needs at least "
    f"{Vd_energy.min():.1f} m/s times the weight. That energy estimate of the descent rate (column P_level/W) "
    f"is within {100 * auto.energy_error[0]:.0f} % at {auto.V[0]:g} m/s but "
    f"{100 * auto.energy_error[-1]:.0f} % off at {auto.V[-1]:g} m/s: it assumes the thrust carries the "
    f"weight, while in the steep descents the fuselage's vertical drag carries part of it and the rotor works in "
    f"a very different flow. The horizontal speed of the autorotation "
    f"peaks at {Vh.max():.1f} m/s; at higher airspeed along the path the descent steepens again "
    f"({-autos[-1].gamma_v * deg:.0f} deg at {auto.V[-1]:g} m/s), the fuselage's vertical drag carrying part of "
    f"the weight (thrust {autos[-1].outputs['T_mr']:.1f} N against a weight of {P.weight:.1f} N). All points are "
    f"in the windmill-brake state, $V_d/v_h$ between {au.descent_ratios[0]:.2f} and "
    f"{au.descent_ratios[1]:.2f}: the descent is fast enough that the momentum inflow stays valid, "
    "and the vortex-ring region is never approached. A trim at a lower, free rotor speed (less profile power) "
    "would descend more slowly but is not a row of Table 3.1; the variant below frees the rotor speed.")

# %% [markdown]
# ### Free rotor speed
#
# The published row holds the rotor at $\Omega_{nom}$ and finds the collective that balances its torque there. In
# flight the pilot holds the collective and the rotor speed settles where the net torque is zero: the variant
# `autorotation_free_rotor` (registered in `analysis.helicopter.trim.VARIANTS`, not a row of `TABLE_3_1`) prescribes the
# descent angle $\gamma_v$ and the collective and finds $\Omega$. Holding $\theta_c$ and prescribing $\gamma_v$ takes
# two variables out and puts one ($\Omega$) in, so one more is needed for a square problem: the airspeed $V$ along
# the path is found too. <a href="#tab-auto-free-decl"></a> is generated from the declaration. The first trim
# below is at the descent angle and collective of the nominal-speed trim at 15 m/s, started away from it (from
# the level trim's attitudes, $V$ = 12 m/s and $0.9\,\Omega_{nom}$): it must return $\Omega_{nom}$ and 15 m/s.
# The collective is then stepped around that value, each trim started from the last, on the same glide angle.

# %%
display.table(variant_rows("autorotation_free_rotor", heli, published), VARIANT_COLUMNS, "tab-auto-free-decl",
              "The free-rotor autorotation declared in <code>analysis.helicopter.trim.VARIANTS</code>, beside the Table 3.1 row "
              "(default arguments shown; the trims below set γv and θc).")

# %%
a15 = autos[i15]
gv_free, tc_free = a15.gamma_v, a15.values["theta_c"]
free = free_rotor_study(heli, P, a15, np.arange(-1.5, 2.01, 0.5) / deg, V_guess=12.0, Omega_fraction=0.9)
free0, frees, fr = free.start, free.trims, free.sweep
tc_fr, Om_fr, V_fr = fr.theta_c, fr.Omega, fr.V
rpm = 60 / (2 * math.pi)
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_free_rotor(axs, tc_fr, Om_fr, V_fr, tc_free, P, a15)
display.figure(fig, "fig-auto-free", f"Autorotation with a free rotor speed on the glide angle γv = "
               f"{gv_free * deg:.2f} deg of the nominal-speed trim at {a15.V:g} m/s: the rotor speed and the airspeed "
               "at which the helicopter settles against the held collective.")

# %%
display.table(free_rotor_rows(fr.states), FREE_ROTOR_COLUMNS, "tab-auto-free",
              f"Free-rotor autorotation trims at γv = {gv_free * deg:.2f} deg (engine off, "
              "collective held, Ω and V found).",
              spec=[".3f", ".2f", ".0f", ".3f", ".3f", ".2f", ".1e", ".2f", "s", ".0f", ".1e"])

# %%
log.compare("auto_free_nominal", "free-rotor trim at the nominal trim's gamma_v and collective: rotor speed [rad/s]",
          free0.values["Omega"], P.Omega_nom, source="Table 3.1 row 3 (Omega held at Omega_nom) read backwards",
          unit="rad/s", atol=1e-6)
log.compare("auto_free_nominal_speed", "free-rotor trim at the nominal trim's gamma_v and collective: airspeed [m/s]",
          free0.V, a15.V, source="Table 3.1 row 3 read backwards", unit="m/s", atol=1e-6)
log.property("auto_free_collective", "largest slope d Omega / d theta_c over the free-rotor sweep [(rad/s)/rad]",
             float(np.max(free.slopes)), bool(np.all(free.slopes < 0)),
             "< 0: lower collective, higher rotor speed", source="autorotation: rotor-speed control by collective",
             unit="(rad/s)/rad")
log.compare("auto_free_torque", "largest net rotor torque Q_mr + n_tr Q_tr over the free-rotor trims [N m]",
          float(np.max(np.abs(fr.net_torque))), 0.0, source="rotor-speed target, no engine torque", unit="N m", atol=1e-7)
log.property("auto_free_valid_inflow", "smallest V_d / v_h over the free-rotor trims [-]",
             fr.descent_ratios[0], fr.clear_of_vortex_ring,
             "outside the vortex-ring region (windmill brake, > 2)",
             source="momentum theory: no valid solution for 0 < V_d/v_h < 2", unit="-")
log.table()

# %%
display.md(
    f"Started {free.Omega_offset:.1f} rad/s and {free.V_offset:.0f} m/s away, the free-rotor trim at "
    f"$\\gamma_v$ = {gv_free * deg:.2f} deg and $\\theta_c$ = {tc_free * deg:.3f} deg converged in "
    f"{free0.iterations} iterations to $\\Omega$ = {free0.values['Omega']:.6f} rad/s (nominal {P.Omega_nom:g}) "
    f"and V = {free0.V:.6f} m/s: the two declarations describe the same trim. Around it the rotor speed falls by "
    f"{-free.nominal_slope / deg:.2f} rad/s per degree of collective: at a lower blade pitch the upflow through the disc is "
    f"a larger part of the blades' angle of attack, their lift leans further forward against their drag, and the "
    f"rotor speeds up until its torque balances again with the thrust still carrying the weight. Over the sweep "
    f"from {tc_fr[0] * deg:.2f} to "
    f"{tc_fr[-1] * deg:.2f} deg the rotor settles between {Om_fr[-1]:.1f} and {Om_fr.max():.1f} rad/s "
    f"({Om_fr[-1] * rpm:.0f} to {Om_fr.max() * rpm:.0f} rpm). On a fixed glide angle the airspeed changes too, "
    f"from {V_fr[0]:.2f} to {V_fr[-1]:.2f} m/s (lower collective, faster, and so a higher descent rate), and "
    f"the gain in rotor speed flattens towards the lowest collective (slope "
    f"{free.slopes[0] / deg:.2f} rad/s per degree there against {free.slopes[-1] / deg:.2f} at the highest). All "
    f"trims are in the windmill-brake state, $V_d/v_h$ from {fr.descent_ratios[0]:.2f} to "
    f"{fr.descent_ratios[1]:.2f}.")

# %% [markdown]
# ## Coordinated turn
#
# A level turn at a given rate $\dot\psi$ with the velocity in the vertical plane of the heading ($\gamma_h = 0$),
# Table 3.1's fourth row. The body rates follow from the turn rate and the attitude,
# $$p = -\dot\psi\sin\theta, \qquad q = \dot\psi\sin\phi\cos\theta, \qquad r = \dot\psi\cos\phi\cos\theta,$$
# and a steady level turn needs a centripetal acceleration $V\dot\psi$; the resultant of the aerodynamic forces is
# tilted by $\arctan(V\dot\psi/g)$ from the vertical and has magnitude $nW$ with $n = 1/\cos$ of that angle.
# For a helicopter whose wings-level trim is already rolled (here by the tail rotor's side force) the relation
# $\tan\phi = V\dot\psi/g$ holds for the change of bank from the level trim, approximately.

# %%
g, phi0 = P.g, ref.values["phi"]
tu = turn_study(heli, ref, V_ref, [-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6], g)
rates, turns, ts, expect = tu.rates, tu.trims, tu.sweep, tu.expected
display.table(turn_rows(turns, ts.forces, phi0, g), TURN_COLUMNS, "tab-turn",
              f"Coordinated turns at {V_ref:g} m/s (positive ψ': to starboard). β = asin(v/V) is the body sideslip;"
              " with γh = 0 it is not exactly zero but V sinφ sinθ.",
              spec=[".2f", ".2f", ".2f", ".2f", ".4f", ".4f", ".4f", ".4f", ".4f", ".2f", ".0f", ".1e"])

# %%
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_turns(axs, rates, turns, phi0, expect, ts.load_factor)
display.figure(fig, "fig-turn", f"Coordinated turns at {V_ref:g} m/s: bank angle and load factor against the "
               "level-turn relations.")

# %%
ts.log_level_turn(log, "turn", "turn rate", expect)
log.compare("turn_bank", "bank angle change from the wings-level trim per turn rate [deg]",
          tu.bank_change * deg, expect * deg,
          source="level turn: tan(phi) = V Omega / g", unit="deg", atol=1.0)
log.compare("turn_euler_rates", "largest error of (phi', theta', psi') against (0, 0, turn rate) [rad/s]",
          max(ts.euler_rate_error), 0.0, source="body rates implied by the turn (kinematics)", unit="rad/s", atol=1e-12)
log.table()

# %%
i_max, lean = tu.fastest, ts.lean
display.md(
    f"The resultant force is tilted and sized exactly as the level-turn relations say (to "
    f"{tu.tilt_error:.1e} rad and {tu.load_error:.1e}): this "
    f"follows from the trim targets once the body rates of the turn are right. The body's bank differs from "
    f"$\\phi_{{level}} + \\arctan(V\\dot\\psi/g)$ by up to "
    f"{tu.bank_error * deg:.2f} deg, because the "
    f"resultant force is not along the body's $z$ axis and its direction in the body does not stay fixed: in "
    f"the body's $y$-$z$ plane it leans {lean[tu.wings_level] * deg:.2f} deg from $-z$ wings level, "
    f"{lean[i_max] * deg:.2f} deg in the fastest right turn and {lean[0] * deg:.2f} deg in the fastest left one. "
    f"The side forces that set that lean (tail rotor {ref.outputs['Y_tr']:.2f} N wings level, "
    f"{turns[i_max].outputs['Y_tr']:.2f} N and {turns[0].outputs['Y_tr']:.2f} N in those turns, fin and "
    f"fuselage) do not grow in proportion to the load factor, and the pitch attitude "
    f"({turns[i_max].values['theta'] * deg:.1f} deg) makes the Euler roll angle differ slightly from the bank "
    f"about the flight path. At "
    f"{rates[i_max]:g} rad/s the turn needs a bank of {turns[i_max].values['phi'] * deg:.1f} deg and the "
    f"collective rises by {tu.collective_rise * deg:.2f} deg to carry n = {ts.load_factor[i_max]:.3f}.")

# %% [markdown]
# ### Bank angle given
#
# A coordinated turn is set equally by its turn rate or by its bank angle. The variant `coordinated_turn_bank`
# (in `analysis.helicopter.trim.VARIANTS`, not a row of `TABLE_3_1`) prescribes the roll attitude $\phi$ and finds the
# turn
# rate $\dot\psi$ in its place among the variables, with zero sideslip of the flight path as above
# (<a href="#tab-turn-bank-decl"></a>). At the bank angles the turn-rate trims found it must return their turn
# rates; a sweep in round bank angles then checks the load factor and the bank against the level-turn
# relations with the turn rate it finds.

# %%
display.table(variant_rows("turn_bank", heli, published), VARIANT_COLUMNS, "tab-turn-bank-decl",
              "The bank-angle turn declared in <code>analysis.helicopter.trim.VARIANTS</code>, beside the Table 3.1 row "
              "(default arguments shown).")

# %%
# bank angles in the envelope of the turn-rate trims above (±0.6 rad/s)
bt = bank_turn_study(heli, ref, V_ref, turns, rates, np.arange(-30.0, 30.01, 5.0), g)
bank_deg, banks, bs, b_expect = bt.bank, bt.trims, bt.sweep, bt.expected
b_rate, b_n = bs.turn_rate, bs.load_factor
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_turn_bank(axs, bank_deg, b_rate, g, V_ref, turns, phi0, rates, b_n, b_expect)
display.figure(fig, "fig-turn-bank", f"Coordinated turns at {V_ref:g} m/s with the bank angle prescribed: the turn "
               "rate found and the load factor, against the level-turn relations.")

# %%
display.table(bank_rows(banks, b_rate, b_expect, b_n, phi0, g), BANK_COLUMNS, "tab-turn-bank",
              f"Coordinated turns at {V_ref:g} m/s with the bank angle prescribed (ψ' found).",
              spec=[".1f", ".2f", ".4f", ".4f", ".2f", ".4f", ".4f", ".3f", ".0f", ".1e"])

# %%
log.compare("turn_bank_rate", "turn rate of the bank-angle trim at the bank of each turn-rate trim [rad/s]",
          bt.back_rates, rates, source="Table 3.1 row 4 (coordinated turn), declared by bank angle instead of turn rate; same trim "
          "both ways",
          unit="rad/s", atol=1e-8)
log.compare("turn_bank_same_trim", "largest |difference| of theta_c, theta_1c, theta_1s, theta_cr, theta between "
          "the two declarations [rad]", bt.back_deviation, 0.0, source="same trim both ways", unit="rad", atol=1e-8)
bs.log_level_turn(log, "turn_bank", "prescribed bank angle", b_expect)
log.compare("turn_bank_bank", "prescribed bank change from the wings-level trim against atan(V psi'/g) of the trim "
          "[deg]", bank_deg, b_expect * deg, source="level turn: tan(phi) = V Omega / g", unit="deg", atol=1.0)
log.table()

# %%
j_max = bt.steepest
display.md(
    f"At the bank angles of the turn-rate trims the bank-angle trims return their turn rates to "
    f"{bt.rate_error:.1e} rad/s and the same controls to {bt.back_deviation:.1e} rad: the two "
    f"declarations are one trim seen from either side. With the bank prescribed, at "
    f"{bank_deg[j_max]:g} deg from the wings-level roll ({banks[j_max].value('phi') * deg:.1f} deg Euler roll) the "
    f"helicopter turns at {b_rate[j_max]:.4f} rad/s against {bt.level_turn_rate:.4f} rad/s "
    f"from $g\\tan(\\phi - \\phi_{{level}})/V$, carries n = {b_n[j_max]:.4f} and needs "
    f"{bt.collective_rise * deg:.2f} deg more collective. The resultant force tilts by "
    f"$\\arctan(V\\dot\\psi/g)$ to {bt.tilt_error:.1e} rad; the bank differs from it by up to "
    f"{bt.bank_error:.2f} deg, for the reasons given above for the turn-rate trims.")

# %% [markdown]
# ## Longitudinal static stability
#
# The collective is held at its reference value while the speed is varied around $V_{ref}$, with $\gamma_v$ free
# (Table 3.1, fifth row): the helicopter climbs or descends as the speed departs from the reference. The
# gradient of longitudinal cyclic with speed is the static speed stability seen by the pilot: with
# $\theta_{1s} > 0$ tilting the disc aft, a stable helicopter needs more forward cyclic ($\theta_{1s}$ decreasing)
# to fly faster, because the disc flaps back with speed. Sect. 3.4 calls $M_u$ the speed stability, positive for
# a statically stable rotorcraft; in a quasi-static moment balance $M_u\,\Delta u + M_{\theta_{1s}}\Delta\theta_{1s}
# \approx 0$, so the sign of $d\theta_{1s}/dV$ should be that of $-M_u/M_{\theta_{1s}}$. $M_u$ and $M_{\theta_{1s}}$
# come from a central-difference linearization of the rigid-body model at the reference trim.

# %%
sd = static_derivatives(ref, heli)
lon = longitudinal_study(heli, ref, V_ref, np.arange(7.0, 13.01, 0.5), sd)
lon_V, gvl, dt1s_dV, Mu, Mt1s = lon.V, lon.gamma_v, lon.gradient, sd.Mu, sd.M_theta1s
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_longitudinal(axs, lon_V, lon.theta_1s, gvl)
display.figure(fig, "fig-longitudinal", f"Longitudinal static stability: collective held at "
               f"{tc_ref * deg:.3f} deg (the level trim at {V_ref:g} m/s), speed varied: longitudinal cyclic and the "
               "flight-path angle the held collective gives.")

# %%
display.table(trim_rows(lon.trims, LONGITUDINAL_QUANTITIES), trim_columns(LONGITUDINAL_QUANTITIES), "tab-longitudinal",
              "Trims of the longitudinal static stability row (collective held).",
              spec=[".1f", ".4f", ".3f", ".2f", ".3f", ".0f", ".1e"])

# %%
log.property("lon_gradient", "d theta_1s / dV at V_ref, collective held [rad/(m/s)]", dt1s_dV, dt1s_dV < 0,
             "< 0: forward cyclic to fly faster (speed stable)", source="Sect. 3.4: M_u > 0, statically stable",
             unit="rad/(m/s)")
log.property("lon_Mu", "M_u at the reference trim [1/(m s)]", Mu, Mu > 0, "> 0 (speed stability)",
             source="Sect. 3.4: 'statically stable with M_u being positive'", unit="1/(m s)")
log.property("lon_sign_Mu", "d theta_1s/dV over -M_u/M_theta1s [-]", dt1s_dV / lon.estimate,
             np.sign(dt1s_dV) == np.sign(lon.estimate), "> 0: the gradient has the sign of -M_u/M_theta1s",
             source="quasi-static pitch moment balance")
log.compare("lon_reference", "flight-path angle at V_ref with the reference collective [rad]", gvl[lon.k_ref], 0.0,
          source="Table 3.1 row 5 reproduces row 1 at the reference", unit="rad", atol=1e-7)
log.table()

# %%
display.md(
    f"The gradient is {dt1s_dV * deg:.4f} deg per m/s: forward cyclic with speed, so the model is speed stable, "
    f"with $M_u$ = {Mu:.4f} 1/(m s) and $M_{{\\theta_{{1s}}}}$ = {Mt1s:.1f} rad/s² per rad. The estimate "
    f"$-M_u/M_{{\\theta_{{1s}}}}$ = {lon.estimate * deg:.4f} deg per m/s has the same sign and is "
    f"{lon.estimate_share * 100:.0f} % of the trim gradient; the rest comes from the other changes along "
    f"the held-collective trims (the flight path goes from {gvl[0] * deg:+.1f} deg at {lon_V[0]:g} m/s to "
    f"{gvl[-1] * deg:+.1f} deg at {lon_V[-1]:g} m/s, which changes $w$ and so, for instance, the $M_w$ moment). The "
    "gradient is small in degrees because the control power $M_{\\theta_{1s}}$ of the stiff hub is large.")

# %% [markdown]
# ## Lateral static stability
#
# The collective is held at its reference value and the sideslip of the flight path $\gamma_h$ (track minus
# heading; positive when the helicopter moves to starboard of its nose, $v > 0$) is varied. We prescribe $\gamma_h$
# and let $\gamma_v$ take up the vertical balance, as in the longitudinal row; the published row lists $\gamma_h$
# among the variables instead (the literal reading is solved at the end of this section). Sect. 3.4 calls
# $L_v$ the dihedral effect, negative when stable ("for a right sideslip, the rotor responds with a left roll"), and
# $N_v$ the weathercock stability, positive. Holding a sideslip then needs lateral cyclic into the sideslip,
# $d\theta_{1c}/dv$ of the sign of $-L_v/L_{\theta_{1c}}$, and tail rotor collective of the sign of
# $-N_v/N_{\theta_{cr}}$; with both moments coupled the quasi-static estimate solves
# $$\begin{bmatrix} L_{\theta_{1c}} & L_{\theta_{cr}} \\ N_{\theta_{1c}} & N_{\theta_{cr}}\end{bmatrix}
#   \frac{d}{dv}\begin{bmatrix}\theta_{1c}\\ \theta_{cr}\end{bmatrix} = -\begin{bmatrix}L_v \\ N_v\end{bmatrix}.$$

# %%
lat = lateral_study(heli, ref, V_ref, np.arange(-10.0, 10.01, 2.5) / deg)   # gradient at 0 over ±0.5 deg
dt1c_dv, dtcr_dv, literal, lit_dev = lat.cyclic_gradient, lat.pedal_gradient, lat.literal, lat.literal_deviation
Lv, Nv, Mctl, qs = sd.Lv, sd.Nv, sd.lateral_controls, sd.lateral_gradients
fig, axs = display.new_figure(1, 2, figsize=(9, 3.6))
plot_lateral(axs, lat.beta, lat.trims)
display.figure(fig, "fig-lateral", f"Lateral static stability at {V_ref:g} m/s, collective held: lateral cyclic and "
               "tail rotor collective against sideslip.")

# %%
display.table(trim_rows(lat.trims, LATERAL_QUANTITIES), trim_columns(LATERAL_QUANTITIES), "tab-lateral",
              "Trims of the lateral static stability row (collective held, γh prescribed).",
              spec=[".1f", ".2f", ".4f", ".3f", ".2f", ".3f", ".0f", ".1e"])

# %%
log.property("lat_Lv", "L_v at the reference trim [rad/(m s)]", Lv, Lv < 0, "< 0 (positive dihedral effect)",
             source="Sect. 3.4: 'a positive dihedral effect thus takes a negative value'", unit="rad/(m s)")
log.property("lat_Nv", "N_v at the reference trim [rad/(m s)]", Nv, Nv > 0, "> 0 (weathercock stability)",
             source="Sect. 3.4: 'N_v taking a positive value'", unit="rad/(m s)")
log.property("lat_cyclic_sign", "d theta_1c / dv at zero sideslip [rad/(m/s)]", dt1c_dv,
             np.sign(dt1c_dv) == np.sign(-Lv / Mctl[0, 0]) and dt1c_dv > 0,
             "> 0, sign of -L_v/L_theta1c: cyclic into the sideslip", source="Sect. 3.4: L_v, dihedral effect",
             unit="rad/(m/s)")
log.property("lat_pedal_sign", "d theta_cr / dv at zero sideslip [rad/(m/s)]", dtcr_dv,
             np.sign(dtcr_dv) == np.sign(-Nv / Mctl[1, 1]), "sign of -N_v/N_theta_cr",
             source="Sect. 3.4: N_v, weathercock stability", unit="rad/(m/s)")
log.compare("lat_quasi_static", "trim gradients (d theta_1c/dv, d theta_cr/dv) against the quasi-static estimate "
          "[rad/(m/s)]", np.array([dt1c_dv, dtcr_dv]), qs, source="moment balance with L_v, N_v and control powers",
          unit="rad/(m/s)", rtol=0.05)
log.property("lat_published_reading", "literal Table 3.1 lateral row at the reference collective: |gamma_h| [rad]",
             abs(literal.gamma_h), abs(literal.gamma_h) < 1e-7 and lit_dev < 1e-7,
             "0, the reference level trim (nothing left to vary)", source="Table 3.1 row 6 as printed", unit="rad")
log.table()

# %%
display.md(
    f"At zero sideslip the trims need {dt1c_dv * deg:.4f} deg of lateral cyclic and {dtcr_dv * deg:.3f} deg of "
    f"tail rotor collective per m/s of side velocity; the quasi-static estimate from $L_v$ = {Lv:.3f}, "
    f"$N_v$ = {Nv:.3f} and the control powers gives {qs[0] * deg:.4f} and {qs[1] * deg:.3f}. Cyclic to "
    f"{'starboard' if dt1c_dv > 0 else 'port'} in a sideslip to starboard: the disc is tilted against the roll "
    f"that the dihedral effect produces. A sideslip to starboard yaws the nose into it (the fin's side force and "
    f"the tail rotor's extra thrust from the side velocity, $N_v > 0$), so the tail rotor collective "
    f"{'falls' if dtcr_dv < 0 else 'rises'} with $v$. For this clockwise rotor the tail rotor pushes to port, "
    f"$N_{{\\theta_{{cr}}}}$ = "
    f"{Mctl[1, 1]:.1f} > 0. The literal reading of the published row, with $\\gamma_h$ a variable and the "
    f"collective held, converged from $\\gamma_h$ = 0.05 rad in {literal.iterations} iterations to "
    f"$\\gamma_h$ = {literal.gamma_h:.1e} rad and the reference trim (largest difference {lit_dev:.1e} rad): "
    "with the sideslip found rather than set there is nothing to vary, so the sideslip must be prescribed for "
    "this row to be the lateral static stability test.")

# %% [markdown]
# ## Convergence of every trim of the Table 3.1 rows

# %%
# every trim of the sections above (the reference, the rows' sweeps), and of the variants; not the autorotation edge
rows_t = tally([ref, *climbs, *autos, *turns, *lon.trims, *lat.trims, *lat.near, lat.literal])
var_t = tally([*frees, *bt.back, *bt.trims])
display.md(f"The sections above made {rows_t.n} trims of the Table 3.1 rows, all by Newton's method: at most "
           f"{rows_t.iterations} iterations, largest final residual {rows_t.residual:.1e} against tolerances of "
           f"{rows_t.tol:g}, {rows_t.evaluations} model evaluations in all.")
log.property("rows_converged", "trims of the Table 3.1 sections converged below their tolerance [-]", rows_t.n,
             rows_t.converged, "all (else TrimError stops the build)", source="Sect. 3.2 step 10")
display.md(f"The variants (bank angle given, free rotor speed) made {var_t.n} more trims: at most "
           f"{var_t.iterations} iterations, largest final residual {var_t.residual:.1e}.")
log.property("variants_converged", "trims of the Table 3.1 variants converged below their tolerance [-]",
             var_t.n, var_t.converged, "all (else TrimError stops the build)", source="Sect. 3.2 step 10")
log.save()
