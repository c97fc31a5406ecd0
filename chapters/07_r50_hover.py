# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Yamaha R50 at hover
#
# This chapter takes the published longitudinal hover model of the Yamaha R50 (Sect. 3.5, eq. (3.25) of the
# source chapter, which in turn takes it from its reference [54]) and re-derives everything the source says about
# it: the sanity check of its entries against the general form of $A_{long}$ (eq. (3.10)), its eigenvalues and
# modes (Fig. 3.1), the reduced model without heave (eqs. (3.26)-(3.27)), and the influence of speed stability
# $M_u$ (Fig. 3.2) and pitch damping $M_q$ (Fig. 3.3). The model is in feet, seconds and radians; the states are
# $x = [u, w, q, \theta]$ and the inputs $[\delta, \delta_\Omega]$ (longitudinal cyclic and rotor-speed variation).
# Matrix entries are normalised derivatives: $X_u$ in the tables stands for $X_u/m$, $M_q$ for $M_q/I_{yy}$, as in
# eq. (3.10).

# %%
import numpy as np

from analysis.present import display
from analysis.base.checks import CheckLog
from analysis.io import load_linear_model
from analysis.present.r50figures import plot_damping_cases, plot_decoupled, plot_mu_locus, response_figures
from analysis.present.r50tables import (BANDWIDTH_COLUMNS, DAMPING_COLUMNS, ELASTICITY_COLUMNS, POLYNOMIAL_COLUMNS,
                                        bandwidth_rows, damping_rows, elasticity_rows, polynomial_rows)
from analysis.helicopter.r50studies import (damp_cross_check, derivative_entries, elasticities, entry_effect,
                                            gravity_attitude, heave_decoupling, implied_attitude, largest_real_parts,
                                            log_weak_checks, mu_locus, phase_falls, pitch_damping_cases,
                                            pitch_dominance, reduced_polynomial, step_slope)
from analysis.review import entry_tolerance

log = CheckLog("r50_hover")
model = load_linear_model("r50_hover")
A, B = model.A, model.B
V = model.values
g = V["g"].value  # [ft/s^2]
iu, iw, iq, ith = (model.index(s) for s in ("u", "w", "q", "theta"))
deriv_labels, state_labels, input_labels = display.matrix_labels(model)

# %% [markdown]
# ## The published model
#
# <a href="#tab-r50-A"></a> and <a href="#tab-r50-B"></a> show the matrices exactly as read from the data file
# `analysis/data/r50_hover.toml`, which cites eq. (3.25). The entry in row $i$, column $j$ has the unit of
# $\dot x_i$ divided by that of $x_j$.

# %%
display.matrix(A, deriv_labels, state_labels, "tab-r50-A",
               f"State matrix A of the R50 at hover ({model.sources['A']}).")

# %%
display.matrix(B, deriv_labels, input_labels, "tab-r50-B",
               f"Input matrix B of the R50 at hover ({model.sources['B']}); δ is longitudinal cyclic, "
               "δ_Ω the main-rotor RPM variation.")

# %% [markdown]
# ## Sanity check against the general form of $A_{long}$
#
# Eq. (3.10) splits $A_{long}$ into gravity terms ($-g\cos\theta_0$ in row $\dot u$ and $-g\cos\phi_0\sin\theta_0$
# in row $\dot w$), kinematic terms ($\cos\phi_0$ in row $\dot\theta$, and $-W_0$, $+U_0$ added to $X_q/m$ and
# $Z_q/m$), structural zeros, and stability derivatives. At hover $U_0 = W_0 = 0$, so the $q$ column of the first
# two rows holds the bare derivatives $X_q/m$ and $Z_q/m$.
#
# ### Gravity and kinematic terms under the small-angle assumption
#
# The source does not give the trim attitudes; it assumes them small and estimates the gravity terms as
# $-32.2$ and $0$ ft/s² and the kinematic term as 1. We check these estimates against the matrix, and go one step
# further: each gravity term implies a trim pitch attitude, and the two must agree if the model is consistent.
# With $\phi_0 \approx 0$, row $\dot u$ gives $\theta_0 = \arccos(-a_{14}/g)$ (sign lost) and row $\dot w$ gives
# $\theta_0 = \arcsin(-a_{24}/g)$. The tolerance on the first follows from the four printed decimals of $a_{14}$:
# half a unit in the last place, $5\times10^{-5}$ ft/s², becomes $5\times10^{-5}/(g\sin\theta_0)$ rad, since
# $\arccos$ is ill-conditioned near zero.

# %%
half_ulp = float(entry_tolerance(model)[0, 0])  # [ft/s^2] half a unit in the 4th decimal printed in eq. (3.25)
assert half_ulp == 0.5e-4
log.compare("gravity_x", "gravity term -g cos(theta0), entry (1,4) [ft/s^2]", A[iu, ith],
          V["g_cos_theta0"].value, source=V["g_cos_theta0"].source, unit="ft/s^2", atol=0.05)
log.compare("gravity_z", "gravity term -g cos(phi0) sin(theta0), entry (2,4) [ft/s^2]", A[iw, ith],
          V["g_cosphi_sintheta0"].value, source=V["g_cosphi_sintheta0"].source, unit="ft/s^2",
          atol=g * np.sin(np.radians(1.0)))
log.compare("kinematic_theta", "kinematic term cos(phi0), entry (4,3) [-]", A[ith, iq], V["cos_phi0"].value,
          source=V["cos_phi0"].source, unit="-", atol=1e-4)
att = implied_attitude(A[iu, ith], A[iw, ith], g, half_ulp)   # eq. (3.10): -g cos(theta0), -g sin(theta0) [rad]
log.compare("theta0_consistent", "trim pitch attitude implied by entry (1,4) vs entry (2,4) [deg]",
          np.degrees(att.from_x), np.degrees(att.from_z), source="eq. (3.10) applied to eq. (3.25)",
          unit="deg", atol=np.degrees(att.tol))
log.property("theta0_small", "implied trim pitch attitude theta0 [deg]", np.degrees(att.from_z),
             abs(np.degrees(att.from_z)) < 2.0, "|theta0| < 2 deg (small-angle assumption)",
             source="Sect. 3.5 text", unit="deg")
log.table()

# %%
display.md(f"""Both gravity terms point to the same small nose-up trim attitude,
θ0 = {np.degrees(att.from_x):.3f}° from entry (1,4) and {np.degrees(att.from_z):.3f}° from entry (2,4), so the
published matrix is consistent with a trim at θ0 > 0, φ0 ≈ 0 and with g = {g} ft/s². Had the model been built with
g = 32.2 ft/s², entry (1,4) would imply θ0 = {np.degrees(gravity_attitude(A[iu, ith], 32.2)):.2f}°, far from what
entry (2,4) implies.""")

# %% [markdown]
# ### Weak derivatives at hover
#
# The source calls $X_u$, $X_w$, $Z_u$, $Z_q$ and $M_w$ weak at hover without saying against what. We make the
# statement testable with a unit-free measure: the first-order *eigenvalue elasticity* of entry $a_{ij}$,
# $\max_k |a_{ij}\, \partial\lambda_k/\partial a_{ij}| / |\lambda_k|$, with
# $\partial\lambda_k/\partial a_{ij} = l_{ki} r_{jk}$ from the left and right eigenvectors ($l_k r_k = 1$). An entry
# is called weak when removing it would move no eigenvalue by more than 5 % of its magnitude. The table gives the
# measure for every derivative so the reader can judge the threshold.

# %%
derivs = derivative_entries(model.index)   # Xu, Xw, Xq, Zu, ..., Mq -> (row, column) of A
weak_claimed = ["Xu", "Xw", "Zu", "Zq", "Mw"]
WEAK = 0.05
elasticity = elasticities(A, derivs)
display.table(elasticity_rows(A, derivs, elasticity, weak_claimed), ELASTICITY_COLUMNS, "tab-r50-weak",
              "Stability derivatives of eq. (3.25) and how much each one moves the eigenvalues.",
              spec=["", "", ".4f", ".4f", ""])

# %%
log_weak_checks(log, derivs, elasticity, weak_claimed, WEAK)   # weak_<name>: elasticity below WEAK
# the mode Sect. 3.5 calls the phugoid; at hover the review names it by its states (u, theta): the pitch-surge
# oscillation (analysis.numerics.modes.SIGNATURES)
PHUGOID = "pitch-surge oscillation"
no_xu = entry_effect(A, model.states, (iu, iu), PHUGOID)   # the phugoid's real part with Xu and without [1/s]
log.table()

# %%
display.md(f"""By this measure $X_q$ (elasticity {elasticity["Xq"]:.3f} in <a href="#tab-r50-weak"></a>) is about
as weak as $X_u$ ({elasticity["Xu"]:.3f}), although the text singles it out for its sign. A small elasticity
relative to $|\\lambda|$ does not mean a small effect on *damping*: the phugoid's real part is small, and removing
$X_u$ moves it from {no_xu.before:.4f} to {no_xu.after:.4f} 1/s.""")

# %% [markdown]
# ### Signs argued in the text
#
# At hover $W_0 = 0$, so entry (1,3) is $X_q/m$ itself; the text argues it is positive (the gyroscopic tilt of a
# counter-clockwise rotor under a nose-up rate tilts the disc forward), that $M_u > 0$ (speed stability, Sect. 3.4)
# and that $M_q < 0$ (pitch damping), large for a hingeless rotor with flybar. "Large" has no reference value in the
# source, so we check it against the other pitch-row terms: the pitch root sits at about $M_q/I_{yy}$ only if
# $|M_q/I_{yy}|$ dominates the rest of the dynamics.

# %%
log.property("sign_Xq", "Xq/m, entry (1,3) [ft/(s rad)]", A[iu, iq], A[iu, iq] > 0, "> 0",
             source="Sect. 3.5 text", unit="ft/(s rad)")
log.property("sign_Mu", "Mu/Iyy, entry (3,1) [rad/(ft s)]", A[iq, iu], A[iq, iu] > 0, "> 0",
             source="Sect. 3.4 (speed stability), Sect. 3.5 text", unit="rad/(ft s)")
log.property("sign_Mq", "Mq/Iyy, entry (3,3) [1/s]", A[iq, iq], A[iq, iq] < 0, "< 0",
             source="Sect. 3.4 (pitch damping), Sect. 3.5 text", unit="1/s")
dom = pitch_dominance(A, iq)   # |Mq/Iyy| against the eigenvalues of eq. (3.25) but the pitch root [1/s]
log.property("Mq_dominant", "|Mq/Iyy| / largest |eigenvalue| of the other modes [-]", dom.ratio, dom.dominates(5),
             "> 5 (pitch damping dominates, hingeless rotor)", source="Sect. 3.5 text", unit="-")
log.table()

# %% [markdown]
# ## Eigenvalues and modes
#
# The source plots the eigenvalues of the full model and of an approximation in which heave is decoupled
# (Fig. 3.1). Decoupling heave means dropping the coupling entries of row and column $w$: the heave root is then
# $Z_w/m$ alone and the other three come from the $[u, q, \theta]$ block. The modes are named from their
# participation factors ($|l_{ki} r_{ik}|$, which unlike raw eigenvector components do not depend on the units of
# the states): the real mode carried by $w$ is heave, the real mode carried by $q$ is the pitch subsidence, and the
# oscillatory pair carried by $u$ and $\theta$ is the one the source calls the phugoid. A phugoid proper trades
# speed for height in forward flight; at hover the same pair exchanges fore-aft velocity and pitch attitude, so
# the tables name it after those states, the pitch-surge oscillation, and keep the source's name beside it.

# %%
hd = heave_decoupling(A, model.states, [iu, iq, ith], iw)   # full model and [u, q, theta] with the root Zw
modes, A_red = hd.modes, hd.A_reduced
display.table(modes.rows(), modes.COLUMNS, "tab-r50-modes",
              "Modes of the full R50 hover model (eq. (3.25)), named from their participation factors.",
              spec=["", "", ".4f", ".4f", ".4f", ".3f", ".3f", "", ""])

# %%
fig = display.drawn(plot_decoupled, hd)
display.figure(fig, "fig-r50-eig", "Eigenvalues of the R50 at hover: full model and heave-decoupled "
               "approximation (cf. Fig. 3.1 of the source).")

# %%
heave, pitch, phugoid = modes["heave"], modes["pitch"], modes[PHUGOID]
log.property("modes_named", "modes found from participation factors", ", ".join(modes.names),
             sorted(modes.names) == sorted(["heave", "pitch", PHUGOID]) and phugoid.alias == "phugoid",
             "heave, pitch, and the source's phugoid as the pitch-surge oscillation (one each)",
             source="Sect. 3.5 text, Fig. 3.1")
log.property("heave_first_order", "heave eigenvalue [1/s]", heave.eigenvalue, not heave.oscillatory
             and heave.stable, "real and negative (first order, stable)", source="Sect. 3.5 text", unit="1/s")
tau = V["heave_time_constant"]
log.compare("heave_tau", "heave time constant [s]", heave.time_constant, tau.value, source=tau.source, unit="s",
          atol=0.005)
log.property("phugoid_unstable", "phugoid eigenvalue [1/s]", phugoid.eigenvalue,
             phugoid.oscillatory and 0 < phugoid.eigenvalue.real,
             "complex pair with real part > 0 (oscillatory, unstable)", source="Sect. 3.5 text", unit="1/s")
log.property("phugoid_mild", "phugoid damping ratio [-]", phugoid.zeta, -0.2 < phugoid.zeta < 0,
             "-0.2 < zeta < 0 (mildly unstable)", source="Sect. 3.5 text", unit="-")
log.property("pitch_aperiodic", "pitch eigenvalue [1/s]", pitch.eigenvalue,
             (not pitch.oscillatory) and pitch.stable, "real and negative (stable, aperiodic)",
             source="Sect. 3.5 text", unit="1/s")
log.property("approx_indiscernible", "max relative eigenvalue difference, full vs heave-decoupled [-]",
             hd.largest_difference, hd.largest_difference < 1e-3,
             "< 1e-3 (indiscernible in Fig. 3.1)", source="Sect. 3.5 text, Fig. 3.1", unit="-")
wn = damp_cross_check(A, B)
log.compare("damp_vs_control", "natural frequencies, analysis.numerics.modes.damp vs python-control damp [rad/s]",
          wn.ours, wn.control, source="python-control control.damp (independent implementation)",
          unit="rad/s", rtol=1e-10)
log.table()

# %% [markdown]
# python-control gives the poles, natural frequencies and damping ratios (and agrees with the project's own
# `damp`), but it prints its table by default, does not name modes and has no notion of tracking roots across a
# parameter sweep (its root locus is for a feedback gain), so the mode naming and tracking live in
# `analysis.numerics.modes`.

# %% [markdown]
# ## The reduced model and its characteristic equation
#
# Without heave the model reduces to eq. (3.26) in $[u, q, \theta]$:
#
# $$ A_{long,reduced} = \begin{bmatrix} X_u/m & X_q/m & -g \\ M_u/I_{yy} & M_q/I_{yy} & 0 \\ 0 & 1 & 0 \end{bmatrix}
# \label{eq-r50-reduced} $$
#
# whose characteristic polynomial, eq. (3.27), is
#
# $$ s^3 - \left(\frac{X_u}{m} + \frac{M_q}{I_{yy}}\right) s^2 + \left(\frac{X_u}{m}\frac{M_q}{I_{yy}} -
# \frac{M_u}{I_{yy}}\frac{X_q}{m}\right) s + \frac{M_u}{I_{yy}} g = 0 . \label{eq-r50-char} $$
#
# We evaluate <a href="#eq-r50-char"></a> from the derivatives and compare it with the characteristic polynomial
# of the matrix computed numerically. The formula holds for the matrix's own gravity term, so $g$ is taken as
# $-a_{14}$ here.

# %%
poly = reduced_polynomial(A, A_red, iu, iq, ith)   # eq. (3.27) from the entries and det(sI - A_red)
Xu, Mu, Mq, coef_formula, coef_matrix = poly.Xu, poly.Mu, poly.Mq, poly.formula, poly.matrix
display.table(polynomial_rows({"formula, eq. (3.27)": coef_formula, "np.poly of eq. (3.26)": coef_matrix}),
              POLYNOMIAL_COLUMNS, "tab-r50-char",
              "Coefficients of the characteristic polynomial of the reduced model.", spec=["", ".6f", ".6f", ".6f"])

# %%
log.compare("char_coefficients", "coefficients of eq. (3.27) vs characteristic polynomial of eq. (3.26) [-]",
          coef_formula, coef_matrix, source="eqs. (3.26)-(3.27)", unit="1/s^k", rtol=1e-10, atol=1e-12)
log.compare("Mu_in_text", "Mu/Iyy quoted for the root locus vs entry (3,1) [rad/(ft s)]", Mu,
          V["Mu_over_Iyy"].value, source=V["Mu_over_Iyy"].source, unit="rad/(ft s)", rtol=1e-12)
log.table()

# %% [markdown]
# ## Influence of speed stability $M_u$
#
# The source varies $M_u/I_{yy}$ from 0 to its published value in the reduced model (Fig. 3.2). We track the three
# roots continuously along the sweep (each step's roots matched to the previous step's), find where the two slow
# roots meet on the real axis, and check the statements of the text.

# %%
locus = mu_locus(A_red, (1, 0), Mu, n=401)   # entry (1, 0) of the reduced matrix: Mu/Iyy
roots, Mu_break = locus.tracks, locus.meet
fig = display.drawn(plot_mu_locus, locus, Mu)
display.figure(fig, "fig-r50-Mu", "Roots of the reduced R50 model as $M_u/I_{yy}$ goes from 0 to its published "
               "value (cf. Fig. 3.2 of the source); the pitch root on the left hardly moves.")

# %%
log.compare("Mu0_roots", "roots at Mu = 0 vs {0, Xu/m, Mq/Iyy} [1/s]", np.sort(roots[0].real),
          np.sort([0.0, Xu, Mq]), source="Sect. 3.5 text (root locus)", unit="1/s", atol=1e-12)
pitch_shift = locus.pitch_shift
log.property("pitch_root_still", "relative movement of the pitch root over the sweep [-]", pitch_shift,
             pitch_shift < 0.05, "< 0.05 (hardly moves)", source="Sect. 3.5 text", unit="-")
log.property("slow_roots_meet", "Mu/Iyy where the two slow roots meet on the real axis [rad/(ft s)]", Mu_break,
             0 < Mu_break < Mu, f"between 0 and {Mu:.4f}", source="Sect. 3.5 text", unit="rad/(ft s)")
log.property("pair_moves_right", "real part of the slow pair at the end of the sweep [1/s]",
             locus.after_meeting[-1].real, locus.pair_moves_right, "complex after meeting, real part increasing, ends > 0",
             source="Sect. 3.5 text, Fig. 3.2", unit="1/s")
log.table()

# %% [markdown]
# ## Influence of pitch damping $M_q$
#
# The source compares half, original and double $M_q$ (Fig. 3.3). We do this on the full four-state model, and
# measure stability by the largest real part of any eigenvalue (the phugoid's, since it is the unstable one).

# %%
factors = [0.5, 1.0, 2.0]
cases = pitch_damping_cases(A, model.states, (iq, iq), factors)
fig = display.drawn(plot_damping_cases, factors, cases)
display.figure(fig, "fig-r50-Mq", "Eigenvalues of the full R50 model with half, original and double pitch "
               "damping (cf. Fig. 3.3 of the source).")

# %%
display.table(damping_rows(factors, cases, Mq, PHUGOID), DAMPING_COLUMNS, "tab-r50-Mq",
              "Phugoid and pitch roots against pitch damping.", spec=["", ".4f", ".4f", ".4f", ".4f"])

# %%
max_re = largest_real_parts(cases)
log.property("more_Mq_more_stable", "largest real part at 0.5, 1, 2 x Mq [1/s]", max_re,
             bool(np.all(np.diff(max_re) < 0)), "decreasing as |Mq| grows (more damping helps)",
             source="Sect. 3.5 text, Fig. 3.3", unit="1/s")
log.table()

# %% [markdown]
# ## Responses to the controls
#
# The text reads B only as the input matrix of eq. (3.25); its first column is the control power of the
# longitudinal cyclic δ, the second that of the rotor-speed variation $\delta_\Omega$ (the data file's input
# notes). Their responses are those of `analysis.numerics.responses`, as in every model review: the rigid-body
# states after a unit step and a unit doublet of each input, over five time constants of the slowest stable mode
# (the heave, 1.75 s), and the pitch-attitude frequency response to δ with the bandwidth quantities of ADS-33E-PRF
# (`analysis/data/ads33e_definitions.toml`). The claims: the initial pitch acceleration of the step response is
# the control power $M_\delta/I_{yy}$ of eq. (3.25); and a four-state model with no rotor, actuator or delay lag
# has a phase that approaches but never falls through $-180°$, so only the phase-limited bandwidth is defined.

# %%
from analysis.numerics.responses import input_responses, on_axis_responses

kinds = {"delta": "longitudinal cyclic", "delta_Omega": "rotor speed"}  # Sect. 3.5 text, the file's input notes
resp = input_responses(A, B, model.states, model.state_units, model.inputs, model.input_units, kinds=kinds)
pitch_bode, = on_axis_responses(A, B, model.states, model.state_units, model.inputs, model.input_units, kinds=kinds)
response_figures(resp, "fig-r50-response")   # fig-r50-response-1, -2: one per input

# %%
display.table(resp.rows(), resp.COLUMNS, "tab-r50-responses",
              "The step responses read off (analysis.numerics.responses.Responses.rows): control power of "
              "eq. (3.25), initial slope of the simulated step response, response after 1 s and 3 s.",
              spec=["", "", "", ".4g", ".4g", ".4g", ".4g"])

# %%
# against M_delta/I_yy of eq. (3.25); the difference formula's error -dt^2/3 (A^2 B)_q, twice, is allowed
slope = step_slope(resp, A, B, "q", iq)
log.compare("step_pitch_acceleration", "initial pitch acceleration of the unit step in delta, read off the "
            "simulated response [rad/s^2]", slope.read, slope.expected,
            source="eq. (3.25) (B, entry (3,1)); python-control forced_response", unit="rad/s^2", atol=slope.tol)
bw = pitch_bode.bandwidth
ph = pitch_bode.phase_deg
falls = phase_falls(ph)  # frequencies where the phase falls through -180 deg
log.property("pitch_phase_no_180", "frequencies from 0.01 to 1000 rad/s where the phase of pitch attitude to "
             "delta falls through -180 deg [-]", falls, falls == 0 and not np.isfinite(bw.omega_180),
             "none: omega_180 not defined, the bandwidth phase-limited",
             source="physical argument: a rigid-body attitude response to a moment has relative degree 2, its "
             "phase tends to -180 deg from above without a rotor, actuator or delay lag", unit="-")
log.table()

# %%
fig, axes = display.new_figure(2, 1, figsize=(5.0, 4.0))
pitch_bode.plot(axes[0], axes[1])
display.figure(fig, "fig-r50-bode", "Pitch attitude to longitudinal cyclic δ of the R50 at hover, in the sense "
               "that pitches the nose up" + (" (δ negated: the model's positive δ pitches the nose down)"
                                             if pitch_bode.sign < 0 else "") + ", the phase-limited bandwidth marked.")

# %%
log.responses.append({"chapter": log.chapter, "model": model.name, "flight": "hover",
                      "responses": resp.to_record(), "on_axis": [pitch_bode.to_record()]})  # results.json
display.table(bandwidth_rows(pitch_bode.to_record()["bandwidth"]), BANDWIDTH_COLUMNS, "tab-r50-bandwidth",
              "The package record of the pitch bandwidth (OnAxisResponse.to_record): ADS-33E-PRF's quantities of "
              f"θ/δ; a dash: not defined ({bw.note}).", spec=["", ".4g", ""])

# %%
display.md(f"""The model's positive δ pitches the nose {'down' if B[iq, 0] < 0 else 'up'}
($M_\\delta/I_{{yy}}$ = {B[iq, 0]:.4f} rad/s² per unit δ), so the frequency response is taken with δ negated. Its
phase-limited bandwidth is {bw.omega_bw_phase:.3g} rad/s, close to the pitch damping $|M_q/I_{{yy}}|$ =
{abs(Mq):.3g} 1/s, as for the rate response $M_\\delta/(s(s - M_q))$ whose phase is $-135°$ at $\\omega = |M_q|$.
Below the phugoid's frequency the phase lies under $-180°$ ({ph[0]:.0f}° at {pitch_bode.omega[0]:g} rad/s): an
unstable pair adds $+180°$ across its natural frequency ({abs(phugoid.eigenvalue):.3g} rad/s) where a stable one
takes $180°$ away, so the phase rises through $-180°$ there and falls back towards it from above, never through
it. The phugoid's time to double, {resp.doubling[0][1]:.3g} s, is longer than the response shown, so the step
response over {resp.T:g} s shows the pitch subsidence and the first swing of the phugoid.""")

# %% [markdown]
# ## Stability requirements
#
# The modes of eq. (3.25) held against the shipped certification and handling-qualities criteria
# (`analysis/data/criteria/`, and the user's `CRITERIA` folder): a hover model, trim speed 0. A requirement that
# is not met is a finding about the aircraft, not a failed check of this chapter.

# %%
from analysis.present import compliance

compliance.chapter_section(log, modes, flight="hover", speed=0.0, model="r50_hover", label="r50-requirements",
                           heave="the model has no collective input (its inputs: delta, a longitudinal cyclic, "
                                 "and delta_Omega, a rotor-speed variation)",
                           assumptions=["Controls fixed: eq. (3.25) has no control system.",
                                        "Hover, trim speed 0 (Sect. 3.5 text)."])

# %%
log.save()
