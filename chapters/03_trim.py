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
# miniature helicopter (`analysis/xcell.py`, parameters in `analysis/data/xcell60.toml`), a small flybar machine
# like the chapter's R50 and AF25B. It shows the model, the hover trim and its physical checks, Newton against the
# chord method of the text's step list, a continuation from hover towards $V_{ne}$, what happens at the edge of the
# envelope, and trims started far from the solution.

# %%
import math

import numpy as np

from analysis import display
from analysis.checks import CheckLog
from analysis.newton import convergence_order
from analysis.trim import KNOT, TrimError, assemble, continuation, level_flight, trim, trim_scipy
from analysis.xcell import INPUTS, STATES, Helicopter, load_params, parameter_rows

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
from analysis.trim import residual_function  # noqa: E402

_, all_names, all_steps, all_guess, all_targets = residual_function(prob0, heli)
rows = [[n, "Table 3.1" if i < len(prob0.variables) else "model closure", h, g0, t]
        for i, (n, h, g0, t) in enumerate(zip(all_names, all_steps, all_guess, all_targets))]
display.table(rows, ["trim variable", "origin", "step Δh [rad or rad/s]", "initial guess", "trim target"],
              "tab-problem", f"The declared problem “{prob0.row}” with the model's closure; tolerance "
              f"{prob0.tol:g} on the 2-norm of the targets [m/s², rad/s²].", spec=".3g")

# %% [markdown]
# ## Hover trim

# %%
hov = trim(prob0, heli, method="newton")
o = hov.outputs
W = P.weight
rows = [[k, hov.values[k] * deg, "deg"] for k in ("theta_c", "theta_1s", "theta_1c", "theta_cr", "phi", "theta",
                                                   "a1", "b1")]
rows += [["throttle", o["throttle"], "-"], ["main rotor thrust T", o["T_mr"], "N"],
         ["thrust coefficient C_T", o["C_T_mr"], "-"], ["induced inflow λ0", o["lambda0_mr"], "-"],
         ["induced velocity v_i", o["v_i_mr"], "m/s"], ["main rotor power", o["P_mr"], "W"],
         ["tail rotor thrust", o["T_tr"], "N"], ["tail rotor power", o["P_tr"], "W"],
         ["total shaft power", o["P_req"], "W"]]
display.table(rows, ["quantity", "value", "unit"], "tab-hover-trim",
              f"Hover trim of the {P.name} (Newton, {hov.iterations} iterations, residual "
              f"{np.linalg.norm(hov.residual):.1e}).", spec=".5g")

# %% [markdown]
# Physical checks of the hover trim: thrust against weight (the difference is the download of fuselage and tail
# in the downwash), induced velocity and power against momentum theory, tail-rotor moment against main-rotor
# torque, and the attitude signs the clockwise rotor implies: its torque reaction yaws the nose left, the tail
# rotor pushes the tail to port, and the helicopter hovers rolled to starboard so that the disc's side force
# cancels the tail rotor's.

# %%
v_mom = math.sqrt(o["T_mr"] / (2 * P.rho * P.A_mr))
P_mom = o["T_mr"] * v_mom + P.rho * P.A_mr * (P.Omega_nom * P.R_mr) ** 3 * P.sigma_mr * P.C_D0_mr / 8
download = o["Z_fus"] + o["Z_ht"]
log.close("hover_thrust_weight", "vertical thrust component against weight plus download [N]",
          -o["F_mr"][2] * math.cos(hov.values["phi"]) * math.cos(hov.values["theta"]), W + download,
          source="force balance (Sect. 3.2 trim targets w' = 0)", unit="N", rtol=0.01)
log.close("hover_thrust_weight_only", "main rotor thrust against weight [N]", o["T_mr"], W,
          source="momentum balance, thrust = weight at hover", unit="N", rtol=0.03)
log.close("hover_vi", "induced velocity against sqrt(T/(2 rho A)) [m/s]", o["v_i_mr"], v_mom,
          source="momentum theory", unit="m/s", rtol=1e-9)
log.close("hover_power", "main rotor power against ideal induced + profile power [W]", o["P_mr"], P_mom,
          source="momentum theory + blade-element profile power sigma C_D0/8", unit="W", rtol=1e-6)
log.close("hover_tail_moment", "tail rotor + fin side force times l_tr against main rotor torque [N m]",
          P.l_tr * abs(o["Y_tr"] + o["Y_vf"]), o["Q_mr"], source="yaw moment balance r' = 0", unit="N m",
          rtol=0.01)
log.property("hover_phi_sign", "roll attitude at hover [deg]", hov.values["phi"] * deg,
             (hov.values["phi"] > 0) == (P.rotation < 0) and abs(hov.values["phi"]) < 0.15,
             "> 0 (starboard) for a clockwise rotor, small", source="lateral force balance with tail rotor thrust",
             unit="deg")
log.property("hover_theta_small", "pitch attitude at hover [deg]", hov.values["theta"] * deg,
             abs(hov.values["theta"]) < 0.02, "|theta| < 1.2 deg (hub above c.g., no x offset)",
             source="longitudinal moment balance", unit="deg")
mir = trim(prob0, heli.with_params(rotation=-P.rotation))
log.property("mirror", "lateral trim with the rotation reversed: max |change| of theta_c, theta_1s, theta_cr, "
             "theta, and of phi, theta_1c + mirror [rad]",
             max(abs(mir.values[k] - hov.values[k]) for k in ("theta_c", "theta_1s", "theta_cr", "theta"))
             + max(abs(mir.values[k] + hov.values[k]) for k in ("phi", "theta_1c")),
             all(abs(mir.values[k] - hov.values[k]) < 1e-9 for k in ("theta_c", "theta_1s", "theta_cr", "theta"))
             and all(abs(mir.values[k] + hov.values[k]) < 1e-9 for k in ("phi", "theta_1c")),
             "< 1e-9: the lateral trim mirrors", source="symmetry of the model in the rotation direction")
log.table()

# %% [markdown]
# ## Newton against the chord method
#
# The text's step list (steps 4-10) forms the Jacobian once and reuses it: the chord method, which converges
# linearly, while Newton's method, re-forming it at every iterate, converges quadratically. Both start from the
# declared initial guess; scipy's `root` (MINPACK hybrid, its own finite-difference Jacobian and Broyden
# updates) solves the same residual function for comparison.

# %%
newt = trim(prob0, heli, method="newton")
chord = trim(prob0, heli, method="chord")
sci = trim_scipy(prob0, heli)
fig, ax = display.new_figure()
for r, mk in ((newt, "o-"), (chord, "s-")):
    ax.semilogy(range(len(r.residual_norms)), r.residual_norms, mk, label=f"{r.method} ({r.n_evals} evaluations)")
ax.semilogy(range(len(sci.history)), [h["residual_norm"] for h in sci.history], ".", ms=4,
            label=f"scipy hybr, per evaluation ({sci.n_evals})")
ax.axhline(prob0.tol, color="k", lw=0.8, ls=":")
ax.set_xlabel("iteration (scipy: evaluation) [-]")
ax.set_ylabel("residual norm ||Y|| [m/s², rad/s²]")
ax.legend()
display.figure(fig, "fig-convergence", "Residual norm per iteration of the hover trim from the same initial "
               "guess; dotted: tolerance.")

# %%
def measured_order(r):
    e = r.residual_norms[r.residual_norms > 1e-12]
    return convergence_order(e)


q_newton, q_chord = measured_order(newt), measured_order(chord)
rate_chord = chord.residual_norms[2:] / chord.residual_norms[1:-1]
display.table([["Newton", newt.iterations, newt.n_evals, q_newton[-1], newt.cond],
               ["chord", chord.iterations, chord.n_evals, float(np.median(q_chord)), chord.cond],
               ["scipy root (hybr)", "–", sci.n_evals, float("nan"), float("nan")]],
              ["method", "iterations", "model evaluations", "measured order [-]", "cond(J) [-]"], "tab-convergence",
              "Convergence of the hover trim. Order q_k = log(e_{k+1}/e_k)/log(e_k/e_{k-1}): last value for Newton, "
              f"median for chord (whose residual ratio settles at {np.median(rate_chord[3:]):.3f}).", spec=".3g")

# %%
log.property("newton_order", "measured order of Newton's method [-]", q_newton[-1], q_newton[-1] > 1.6,
             "about 2 (quadratic)", source="Sect. 3.2: 'the Newton method can guarantee quadratic convergence'")
log.property("chord_order", "measured order of the chord method [-]", float(np.median(q_chord)),
             abs(float(np.median(q_chord)) - 1) < 0.15, "about 1 (linear)",
             source="Sect. 3.2: 'the Chord method can only achieve linear convergence'")
log.property("chord_cheaper", "model evaluations, chord / Newton [-]", chord.n_evals / newt.n_evals,
             chord.n_evals < newt.n_evals, "< 1 here", source="Sect. 3.2: chord 'saving considerable "
             "computational cost'")
log.close("scipy_agrees", "max |difference| of the trim variables, scipy against Newton [rad]",
          float(np.max(np.abs(sci.x - newt.x))), 0.0, source="cross-check on the same residual", unit="rad",
          atol=1e-8)
log.table()

# %% [markdown]
# ## Continuation from hover towards $V_{ne}$
#
# "One can always start with hover condition and increase flight speed in a comfortably small step": each trim
# below starts from the previous one, in 1 kt steps up to the assumed $V_{ne}$, and when a trim fails the step is
# halved towards the failing speed to locate the edge.

# %%
speeds = np.arange(0.0, P.V_ne / KNOT + 1e-9, 1.0) * KNOT
sweep = continuation(level_flight(), heli, speeds, refine=14)
ideal = continuation(level_flight(), heli.with_governor("ideal"), speeds)
Vkt = sweep.V / KNOT
fig, axs = display.new_figure(2, 2, figsize=(9, 6.5))
for k in ("theta_c", "theta_1s", "theta_1c", "theta_cr"):
    axs[0, 0].plot(Vkt, sweep.value(k) * deg, label=k)
axs[0, 0].set_ylabel("control [deg]")
axs[0, 0].legend()
for k in ("theta", "phi"):
    axs[0, 1].plot(Vkt, sweep.value(k) * deg, label=k)
axs[0, 1].set_ylabel("attitude [deg]")
axs[0, 1].legend()
axs[1, 0].plot(ideal.V / KNOT, ideal.output("P_req"), "--", color="0.5", label="without power limit")
axs[1, 0].plot(Vkt, sweep.output("P_req"), label="shaft power required")
axs[1, 0].axhline(P.P_eng_max, color="k", ls=":", label="P_eng_max")
axs[1, 0].set_ylabel("power [W]")
axs[1, 0].legend()
axs[1, 1].semilogy(Vkt, [r.cond for r in sweep.results])
axs[1, 1].set_ylabel("cond(J) [-]")
for a in axs[1]:
    a.set_xlabel("airspeed [kt]")
display.figure(fig, "fig-sweep", f"Level-flight trim from hover to {sweep.V[-1] / KNOT:.2f} kt "
               f"({len(sweep.results)} trims, {sweep.n_evals} model evaluations): controls, attitudes, power "
               "(dashed: the same trims with an ideal governor, no power limit) and the condition number of the "
               "last Newton Jacobian.")

# %%
Preq = sweep.output("P_req")
i_min = int(np.argmin(Preq))
log.property("power_bucket", "speed of minimum power [kt]", Vkt[i_min], 0 < i_min < len(Preq) - 1
             and Preq[i_min] < 0.95 * Preq[0], "interior minimum, at least 5 % below hover power",
             source="issue 5: the power bucket should appear", unit="kt")
log.property("forward_tilt", "pitch attitude at the last trim [deg]", sweep.value("theta")[-1] * deg,
             sweep.value("theta")[-1] < sweep.value("theta")[0], "nose down, increasing with speed",
             source="propulsive force from the forward-tilted rotor", unit="deg")
log.table()

# %% [markdown]
# ## The edge of the envelope
#
# The continuation stops short of the assumed $V_{ne}$. The text asks for "professional judgement" on whether
# such a failure is numerical or physical; here the evidence is the following.

# %%
last = sweep.results[-1]
err = sweep.failure
V_edge = last.problem.condition.V
display.md(
    f"* The last converged trim is at {V_edge:.6f} m/s ({V_edge / KNOT:.3f} kt); the first failure, at "
    f"{sweep.failed_speed:.6f} m/s, reports: *{str(err).split(' failed: ')[-1] if err else 'none'}*.\n"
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
# ## Starting far from the solution
#
# Without continuation, Newton is started at 30 kt from guesses further and further from the solution, every
# variable of Table 3.1 offset by the same factor of a typical size (10 deg for the angles, 0.1 rad for
# collective); which starts converge, and why the others fail, is in <a href="#tab-far"></a>.

# %%
V_far = 30 * KNOT
ref = trim(level_flight(V_far), heli, x0=sweep.results[30])
rows = []
rng = np.random.default_rng(3)
for scale in (0.0, 0.5, 1.0, 2.0, 3.0, 5.0):
    for rep in range(2):
        x0 = dict(ref.values)
        for k in ("theta_c", "theta_1c", "theta_1s", "theta_cr", "phi", "theta"):
            x0[k] = ref.values[k] + scale * (10 / deg) * rng.choice([-1, 1]) * (1 if k != "theta_c" else 0.5)
        for k in ("a1", "b1"):
            x0[k] = 0.0
        try:
            r = trim(level_flight(V_far), heli, x0=x0)
            same = float(np.max(np.abs(r.x - ref.x)))
            rows.append([scale, rep + 1, "converged", r.iterations, r.n_evals,
                         "same trim" if same < 1e-7 else f"another solution (Δ = {same:.3g})"])
        except TrimError as exc:
            xl = exc.result.history[-1]["x"]
            Xl, Ul = assemble(level_flight(V_far), heli, xl)
            ol = heli.outputs(Xl, Ul)
            rows.append([scale, rep + 1, "failed", len(exc.result.history) - 1, "–",
                         str(exc).split(": ")[-1][:60] + f"; last iterate: throttle {ol['throttle']:.3f}, "
                         f"C_T/C_T,max {ol['C_T_mr'] / P.C_T_max_mr:.2f}"])
display.table(rows, ["offset [×10 deg]", "draw", "outcome", "iterations", "evaluations", "remark"], "tab-far",
              "Newton trims at 30 kt from far initial guesses, without continuation (random signs per variable).",
              spec=".3g")

# %% [markdown]
# Small and moderate offsets converge to the same trim; large offsets put the iterate where the linearised step
# is poor: the last iterate of each failed start (remark column) has the main rotor thrust coefficient at its
# smooth limit $\pm C_{T,max}$ (collective far off) or the throttle saturated at 0 or 1, where a column of the
# Jacobian (collective or governor state) vanishes and the Jacobian is singular. The failure is numerical (a bad start, not a
# missing trim: the same condition trims from nearby), triggered by a physical saturation. This is the text's point about "closeness of the initial
# guess": continuation from hover is the robust way in.

# %%
log.property("far_small_converge", "starts within 5 deg of the solution that converge [-]",
             sum(1 for r in rows if r[0] <= 0.5 and r[2] == "converged"),
             all(r[2] == "converged" for r in rows if r[0] <= 0.5), "all", source="Newton's local convergence")
log.save()
