# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # What the stability and control derivatives mean
#
# Sect. 3.4 of the source describes the key stability and control derivatives of a helicopter: their names,
# contributing sources, physical interpretation and typical signs. This chapter turns each statement into a check
# on three helicopters: the project's nonlinear X-Cell 60 model (linearized with `analysis.helicopter.linmodel`, as in
# the
# linearization chapter) at hover and in forward flight, the published Yamaha R50 hover model (eq. 3.25) and the
# published Copterworks AF25B model at 40 kt (eq. 3.28). The contributing-sources claims are checked by building
# the X-Cell's derivatives up component by component; eq. (3.20) is compared with the model's fuselage across
# speed; and eqs. (3.21)-(3.24) with the model's flapping response to body rates, for both rotation directions.
#
# Units: the X-Cell is in SI (m, kg, N), the R50 and AF25B in feet and slugs. A published A matrix holds
# *normalised* derivatives (divided by mass or inertia, e.g. $X_u/m$ [1/s], $M_u/I_{yy}$ [rad/(ft s)]); to compare
# values, the X-Cell's normalised derivatives are converted to feet where their unit contains a length. Signs are
# compared across all three.

# %%
import numpy as np

from analysis.present import display
from analysis.present.derivfigures import plot_contributions, plot_drag_damping
from analysis.present.derivtables import (CLAIM_COLUMNS, CONTRIBUTION_ROWS, FLAP_COLUMNS, RATE_COLUMNS,
                                          ROTATION_COLUMNS, ROTATION_KEYS, buildup_columns, buildup_rows, claim_rows,
                                          contribution_rows, dimensional_columns, dimensional_rows, flap_rows,
                                          rate_rows, rotation_rows, value_columns, value_rows)
from analysis.base.checks import CheckLog
from analysis.io import load_linear_model, load_toml
from analysis.helicopter.derivatives import load_claims, near_zero_fraction, sign_holds
from analysis.helicopter.derivsources import (cyclic_tilt, flybar_lag, lateral_shares, log_mu_rotor_checks,
                                              sign_summary, tail_load)
from analysis.helicopter.derivstudies import (blow_back_variant, claim_keys, component_buildup, condition_derivatives,
                                              hover_mw, log_flap_checks, log_lateral_checks, log_rate_checks,
                                              log_rotation_checks, log_sign_checks, normalised_table,
                                              published_af25b, published_table)
from analysis.helicopter.dragdamping import drag_damping_sweep
from analysis.helicopter.flapstudy import FLAP_EQUATIONS as EQ, ROTATION_NAMES as ROT, flap_studies
from analysis.helicopter.linmodel import linearize_sweep
from analysis.helicopter.trim import KNOT, level_flight, trim
from analysis.base.units import FT
from analysis.helicopter.xcell import Helicopter, load_params

log = CheckLog("derivatives")
claims = load_claims()
FRAC, FRAC_REASON = near_zero_fraction()
P = load_params("xcell60")
heli = Helicopter(P)
V_F = 20.0  # [m/s] forward-flight condition of the X-Cell (close to the AF25B's 40 kt)
trims = {"hover": trim(level_flight(0.0), heli), "forward": trim(level_flight(V_F), heli)}
der = condition_derivatives(trims, heli)   # condition -> dimensional derivatives of the linear model [SI]
r50 = load_linear_model("r50_hover")
af = load_toml("af25b_40kt")
SRC_R50, SRC_AF = "eq. (3.25)", "eq. (3.28)"   # the published R50 and AF25B models
KEYS, STAB, CONTROLS, by_key = claim_keys(claims)   # all keys, the stability and the control derivatives' keys

# %% [markdown]
# ## The derivatives of Sect. 3.4 and the signs the text argues
#
# <a href="#tab-der-claims"></a> lists every derivative the section discusses with its name and the sign the text
# argues at hover and in forward flight (the data file `analysis/data/derivatives_sect3_4.toml` gives each
# argument and its place in the text). Three readings are needed. The text states no sign for the heave damping
# $Z_w$ in Sect. 3.4; it calls it a damping and Sect. 3.6 (item 4) gives a negative value, so $Z_w < 0$ is expected.
# The signs of $M_p$ and $L_q$ are argued for a counter-clockwise rotor (seen from above) and reverse with the
# rotation direction (last section). The forward-flight sign of $M_w$ is argued for the
# rotor; a horizontal stabilizer and a forward c.g. add negative parts. The control powers are only named: their
# sign depends on each model's input convention. "Close to zero" ($M_w$ at hover) is read as: below a fraction of
# $|M_u|$, the derivative of the same row with respect to the other velocity.

# %%
display.md(f"Criterion for 'close to zero': {FRAC_REASON}; fraction {FRAC:g}.")

# %%
display.table(claim_rows(claims), CLAIM_COLUMNS, "tab-der-claims",
              "The key derivatives of Sect. 3.4: name and expected sign as the text argues (signs for a "
              "counter-clockwise rotor; '~0': close to zero).")

# %% [markdown]
# ## Values and signs on three helicopters
#
# The X-Cell's derivatives come from the linear model of the linearization chapter (`linearize_trim`: the
# rotor's flapping eliminated quasi-statically, rotor speed held), trimmed in level flight at hover and at the
# forward speed $V_F$ set in the first code cell. The X-Cell rotor turns clockwise (`rotation` = −1 in the parameter
# file, an assumption
# documented there), so the expected signs of $M_p$ and $L_q$ are the reverse of the text's. The control powers
# of the X-Cell are checked against the model's documented input convention ($\theta_c > 0$ raises thrust,
# $\theta_{1s} > 0$ tilts the disc aft, nose up, $\theta_{1c} > 0$ to starboard, $\theta_{cr} > 0$ opposes the
# main rotor torque, i.e. nose right for a clockwise rotor): the text states none. The R50 model has only the
# longitudinal states, and inputs $\delta$ (longitudinal cyclic, sign convention not stated) and $\delta_\Omega$
# (rotor speed), so it has none of the four control powers; its pitch-control entry is compared by a
# convention-free property instead (below). The AF25B has no published B matrix.

# %%
MODEL_CONVENTION = {"Z_theta_c": "<0", "M_theta_1s": ">0", "L_theta_1c": ">0",
                    "N_theta_cr": ">0" if P.rotation < 0 else "<0"}
SRC_CONV = "input sign convention of analysis.helicopter.xcell.Helicopter (Sect. 3.4 names the control powers only)"


xc_norm, xc_norm_ft = normalised_table(der, KEYS), normalised_table(der, KEYS, to_ft=True)  # [SI], [ft-based]
r50_vals = published_table(r50, KEYS, STAB)   # the stability derivatives eq. (3.25) has
af_vals = published_af25b(af, STAB)           # eq. (3.28) has A only

# %% [markdown]
# For $M_w$ at hover the criterion is applied to the helicopter. The main rotor alone and the horizontal tail are
# also computed here, so that a miss can be explained by its source.

# %%
mw_hover = hover_mw(trims["hover"], heli, der["hover"], FRAC)   # Mw of the helicopter, the rotor, the tail [N s]
verdicts = log_sign_checks(log, claims, xc_norm, r50_vals, af_vals, convention=MODEL_CONVENTION,
                           convention_source=SRC_CONV, rotation=P.rotation, V_F=V_F, fraction=FRAC,
                           mw_hover_erratum=mw_hover.erratum(P.l_ht, P.R_mr), source_r50=SRC_R50, source_af=SRC_AF)

values = {"hover": xc_norm_ft["hover"], "forward": xc_norm_ft["forward"], "r50": r50_vals, "af25b": af_vals}
display.table(value_rows(claims, values, verdicts), value_columns(V_F), "tab-der-values",
              f"Normalised derivatives (A and B entries without rigid-body terms) in feet-based units, with the "
              f"sign verdict against <a href=\"#tab-der-claims\"></a> (X-Cell: clockwise rotor, control powers "
              f"against the model's input convention; X-Cell {V_F:g} m/s = {V_F / KNOT:.1f} kt). The X-Cell's "
              f"SI values are converted with 1 ft = {FT} m.",
              spec=["", "", ".4g", "", ".4g", "", ".4g", "", ".4g", "", ""])

# %%
log.table()

# %% [markdown]
# The dimensional X-Cell derivatives (force or moment per unit state or input, SI) are in
# <a href="#tab-der-dimensional"></a>.

# %%
display.table(dimensional_rows(KEYS, by_key, der), dimensional_columns(V_F), "tab-der-dimensional",
              "Dimensional derivatives of the X-Cell model, from <code>analysis.helicopter.linmodel</code>.",
              spec=["", "", ".4g", ".4g", ""])

# %% [markdown]
# The R50's longitudinal cyclic $\delta$ has no stated sign convention, but any cyclic that tilts the disc gives a
# longitudinal force and a pitching moment of opposite signs (aft tilt: force aft, nose up). The X-Cell's
# $\theta_{1s}$ and the R50's $\delta$ are both checked for that.

# %%
tilt = cyclic_tilt(r50, der["hover"])   # the R50's X_delta/m, M_delta/Iyy; the X-Cell's ratio of the two
log.property("r50_cyclic_tilt", "R50 longitudinal cyclic: X_delta/M_delta, entries (1,1)/(3,1) of B [ft]",
             tilt.X_d / tilt.M_d, tilt.X_d * tilt.M_d < 0,
             "< 0 (force and pitching moment of opposite signs: a disc tilt)", source=SRC_R50, unit="ft")
log.property("xcell_cyclic_tilt", "X-Cell hover: (X_theta_1s/m)/(M_theta_1s/Iyy) [m]", tilt.xcell, tilt.xcell < 0,
             "< 0 (a disc tilt)", source=SRC_CONV, unit="m")
display.md(f"""The R50's $\\delta > 0$ accelerates forward ({tilt.X_d:.4g} ft/s² per unit) and pitches nose down
({tilt.M_d:.4g} 1/s² per unit): it is a forward-stick convention, opposite in sign to the X-Cell's $\\theta_{{1s}}$.
Its "pitch control power" is therefore negative only by convention.""")

# %%
log.table()

# %% [markdown]
# ## Contributing sources: the build-up
#
# The text names the components that make each derivative. The model's components can be switched off or moved
# one at a time (configuration parameters of `analysis/data/xcell60.toml`, all assumed and neutral by default):
# fuselage, horizontal tail, vertical fin and tail rotor removed; the fin moved from its height above the c.g.
# (at the tail rotor) to the same distance below it; the c.g. moved ahead of or behind the rotor shaft (the
# distances are given with <a href="#tab-der-buildup"></a>). Each
# configuration is linearized at the operating point of the complete helicopter's trim (same flow, same
# controls), so that the difference to the complete helicopter is the component's own contribution; a helicopter
# without tail rotor could not trim at all. The main rotor's contribution is the main rotor alone.

# %%
DX_CG = 0.02                 # [m] c.g. shift ahead of / behind the shaft
H_FIN = P.h_tr               # [m] fin height above the c.g. as modelled (at the tail rotor)
BKEYS = ["Xu", "Zw", "Mu", "Mw", "Mq", "Lv", "Lp", "Nv"]
build = component_buildup(trims, heli, BKEYS, DX_CG, H_FIN)
CONFIGS, bu, contrib = build.configs, build.tables, build.contrib
units_b = {k: der["hover"].unit(k) for k in BKEYS}

# %%
display.table(buildup_rows(bu["forward"], CONFIGS, BKEYS), buildup_columns("configuration", BKEYS, units_b),
              "tab-der-buildup",
              f"Dimensional X-Cell derivatives at {V_F:g} m/s with one component removed or changed "
              f"(fin below c.g.: {H_FIN:g} m below instead of above; c.g. {DX_CG * 100:g} cm ahead of or behind "
              f"the shaft).")

# %%
display.table(contribution_rows(contrib, CONTRIBUTION_ROWS, BKEYS, V_F),
              buildup_columns("contribution", BKEYS, units_b), "tab-der-contrib",
              "Contribution of each component: main rotor alone; complete minus without the component; fin below "
              "the c.g. minus no fin; c.g. moved minus complete.")

# %%
fig = display.drawn(plot_contributions, contrib, units_b, V_F, nrows=1, ncols=3, figsize=(7.2, 3.0))
display.figure(fig, "fig-der-contrib", "Contributions of the X-Cell's components to the angle-of-attack stability "
               "M<sub>w</sub>, the dihedral effect L<sub>v</sub> and the weathercock stability N<sub>v</sub>.")

# %% [markdown]
# ### Drag damping, speed and angle-of-attack stability
#
# The text: $X_u$ comes "mainly from fuselage parasite drag and main rotor H-force"; the rotor gives $M_u > 0$;
# a horizontal stabilizer under download from the rotor wash enhances $M_u$; a stabilizer makes $M_w$ less
# destabilizing and a forward c.g. is stabilizing.

# %%
cf, ch = contrib["forward"], contrib["hover"]
xu_share = build.share("forward", ["fuselage", "main rotor"], "Xu")
log.property("xu_sources", f"share of Xu at {V_F:g} m/s from fuselage and main rotor [-]", xu_share,
             xu_share > 0.9 and cf["fuselage"]["Xu"] < 0 and cf["main rotor"]["Xu"] < 0,
             "> 0.9, both parts negative", source="Sect. 3.4, Xu bullet", unit="-")
log_mu_rotor_checks(log, contrib, list(trims))   # mu_rotor_<condition>: the rotor alone's Mu > 0
tail = tail_load(trims["forward"], cf)          # Z_ht (positive down) and the tail's Mu at V_F
log.property("mu_tail_download", f"horizontal tail's contribution to Mu at {V_F:g} m/s, tail in {tail.load} "
             f"(Z_ht = {tail.Z_ht:.3g} N, positive down) [N s]", tail.mu, tail.holds,
             "> 0 under download, < 0 under upload",
             source="Sect. 3.4, Mu bullet", unit="N s")
log.property("mw_rotor_hover", "Mw of the main rotor alone at hover [N s]", ch["main rotor"]["Mw"],
             sign_holds(ch["main rotor"]["Mw"], "~0", ch["main rotor"]["Mu"], FRAC),
             f"|Mw| < {FRAC:g} |Mu| = {FRAC * abs(ch['main rotor']['Mu']):.4g}", source="Sect. 3.4, Mw bullet",
             unit="N s")
log.property("mw_tail", f"horizontal tail's contribution to Mw at {V_F:g} m/s [N s]", cf["horizontal tail"]["Mw"],
             cf["horizontal tail"]["Mw"] < 0, "< 0 (stabilizing)", source="Sect. 3.4, Mw bullet", unit="N s")
log.property("mw_cg_forward", f"change of Mw at {V_F:g} m/s with the c.g. {DX_CG * 100:g} cm ahead of the shaft "
             "[N s]", cf["c.g. forward"]["Mw"], cf["c.g. forward"]["Mw"] < 0, "< 0 (stabilizing)",
             source="Sect. 3.4, Mw bullet; Sect. 3.6 last paragraph", unit="N s")
log.property("mw_cg_aft", f"change of Mw at {V_F:g} m/s with the c.g. {DX_CG * 100:g} cm behind the shaft [N s]",
             cf["c.g. aft"]["Mw"], cf["c.g. aft"]["Mw"] > 0, "> 0 (destabilizing: reverse of the forward c.g.)",
             source="Sect. 3.4, Mw bullet", unit="N s")
log.compare("mw_cg_is_offset_times_zw", f"change of Mw per c.g. shift vs the rotor's Zw at {V_F:g} m/s [N s/m]",
          cf["c.g. forward"]["Mw"] / DX_CG, cf["main rotor"]["Zw"], source="moment of the rotor's heave force "
          "about a c.g. ahead of the shaft (statics)", unit="N s/m", rtol=0.05)
log.table()

# %% [markdown]
# ### Rotor contribution to Mw in forward flight: a model limitation
#
# The text argues that in forward flight an increase of angle of attack tilts the rotor back, so the rotor's
# $M_w$ is positive. The X-Cell's main rotor alone has a *negative* $M_w$ at $V_F$. The reason is in the model,
# not in the statement. The model's quasi-static longitudinal flapping with speed (the blow-back of Gavrilets et
# al.) is $2K_\mu(\tfrac43\theta_c - \lambda_0)\,\mu$ with $\lambda_0$ the *induced* inflow alone. A downward
# velocity $w$ raises the thrust, hence $\lambda_0$, so the disc tilts *forward*. Classical flapping theory uses
# the total inflow $\lambda_0 - \mu_z$, which falls as the upflow $\mu_z$ grows, so the disc tilts back. The model
# variant `k_blow_total = 1` (blow-back on the total inflow) shows this. What is left of the rotor's $M_w$ is the
# thrust change acting on the forward-tilted disc, whose hub is $h_{mr}$ above the c.g.: a nose-down moment.

# %%
bb = blow_back_variant(trims["forward"], heli, V_F)   # the published blow-back and one on the total inflow
g_pub, g_tot, k_tilt_tot, mw_rotor_tot = bb.gain_published, bb.gain_total, bb.k_tilt, bb.mw_rotor
mw_rotor_F = cf["main rotor"]["Mw"]
log.property("mw_flap_published", f"X-Cell published model: quasi-static aft flap a1 per w at {V_F:g} m/s "
             "[rad s/m]", g_pub, g_pub < 0, "< 0: model limitation (blow-back on the induced inflow only); "
             "Sect. 3.4 argues flap-back, > 0", source="Sect. 3.4, Mw bullet; blow-back term of analysis.helicopter.xcell",
             unit="rad s/m")
log.property("mw_flap_total_inflow", f"X-Cell with blow-back on the total inflow: a1 per w at {V_F:g} m/s [rad s/m]",
             g_tot, g_tot > 0, "> 0 (the rotor tilts back, as Sect. 3.4 argues)", source="Sect. 3.4, Mw bullet",
             unit="rad s/m")
log.property("mw_flap_moment_total_inflow", f"flap-back part of the rotor's Mw, (K_beta + T h) a1_w, total-inflow "
             f"variant at {V_F:g} m/s [N s]", bb.flap_part, bb.flap_part > 0, "> 0 (destabilizing)",
             source="Sect. 3.4, Mw bullet", unit="N s")
display.md(f"""At {V_F:g} m/s the published model's disc tilts {g_pub:.3g} rad per m/s of $w$ (forward), the
total-inflow variant's {g_tot:.3g} rad per m/s (back). With the hub moment per tilt $K_\\beta + T h_{{mr}}$ =
{k_tilt_tot:.4g} N m/rad the flap-back part of the variant's $M_w$ is {bb.flap_part:.4g} N s, destabilizing as the text
says. It is small because the flybar scales the blow-back ($K_\\mu$ = {P.K_mu:g}). The thrust change on the
forward-tilted disc outweighs it, so the rotor's total $M_w$ stays negative: {mw_rotor_F:.4g} N s in the published
model and {mw_rotor_tot:.4g} N s in the variant. The text's sign for the rotor therefore holds for its flap-back mechanism.
The X-Cell model cannot reproduce it because its blow-back leaves out the angle of attack: a model limitation. The
published AF25B, which has no stabilizer, has the positive $M_w$ the text expects (<a href="#tab-der-values"></a>).
The horizontal tail adds {cf['horizontal tail']['Mw']:.4g} N s and a {DX_CG * 100:g} cm forward c.g.
{cf['c.g. forward']['Mw']:.4g} N s, both stabilizing as stated.""")

# %%
log.table()

# %% [markdown]
# ### Dihedral effect and weathercock stability
#
# The text: for a right sideslip the rotor rolls left ($L_v < 0$). Tail rotor and fin are stabilizing above the
# c.g. and destabilizing below it. Tail rotor and fin are the main sources of $N_v > 0$.

# %%
log_lateral_checks(log, build, P.h_tr, V_F)     # per condition: the Lv and Nv contributions' signs, Nv's sources

lat = lateral_shares(build)   # shares of Nv from the tail rotor and the fin
display.md(f"""At {V_F:g} m/s the fin contributes {cf['vertical fin']['Lv']:.3g} N s to $L_v$ above the c.g. and
{cf['fin below c.g.']['Lv']:.3g} N s below it. The tail rotor and fin together give
{100 * lat.tail_and_fin:.1f} % of $N_v$
({lat.nv_forward:.4g} N s). The fin's share grows with speed (hover:
{100 * lat.fin_hover:.1f} %, {V_F:g} m/s:
{100 * lat.fin_forward:.1f} %).""")

# %%
log.table()

# %% [markdown]
# ## Eq. (3.20): the fuselage's drag damping across speed
#
# Eq. (3.20) estimates the fuselage part of the drag damping as $X_u/m \approx -\rho U_0 S_{ref}/m$. The X-Cell's
# fuselage drag is $-\tfrac12\rho S_x V_f u$ with $V_f$ the speed of the flow at the fuselage, which includes the
# rotor downwash $v_i$. So its derivative tends to $-\rho S_x u/m$ once $u \gg v_i$, and to
# $-\rho S_x v_i/(2m)$ at hover, where eq. (3.20) gives zero. The fuselage contribution is complete minus without
# fuselage at each trim of a speed sweep, with $S_{ref}$ the model's frontal drag area $S_{fus,x}$.

# %%
sweep_models, sweep_cont = linearize_sweep(heli, np.arange(0.0, 22.6, 2.5))
dd = drag_damping_sweep(heli, sweep_models)   # X_u/m: complete, fuselage part, eq. (3.20) [1/s]
Vs, xu_tot, xu_fus, xu_est = dd.V, dd.total, dd.fuselage, dd.estimate
display.md(f"Sweep: {len(Vs)} trims from {Vs[0]:g} to {Vs[-1]:g} m/s; $S_{{ref}} = S_{{fus,x}}$ = {P.S_fus_x:g} m².")

# %%
fig = display.drawn(plot_drag_damping, dd)
display.figure(fig, "fig-der-eq320", "Drag damping of the X-Cell across speed: complete, fuselage part, eq. (3.20) "
               "and the fuselage's hover value in the rotor downwash.")

# %%
fast = dd.fast(5.0)
log.compare("eq320_forward", "fuselage part of Xu/m vs eq. (3.20), trims at V >= 5 m/s [1/s]", xu_fus[fast],
          xu_est[fast], source="eq. (3.20)", unit="1/s", rtol=0.05)
log.compare("eq320_hover_downwash", "fuselage part of Xu/m at hover vs -rho S_ref v_i/(2m) [1/s]", xu_fus[0],
          dd.downwash[0], source="fuselage drag in the downwash (model's own formula); "
          "eq. (3.20) gives 0 at hover", unit="1/s", rtol=1e-4)
log.property("xu_grows", "Xu/m across the sweep: magnitude increasing with speed [1/s]", xu_tot,
             bool(np.all(np.diff(xu_tot) < 0)), "strictly decreasing (|Xu| grows)", source="Sect. 3.4, Xu bullet",
             unit="1/s")
display.md(f"""Above 5 m/s the fuselage part agrees with eq. (3.20) to within
{100 * dd.estimate_deviation(5.0):.1f} %. The rest comes from the downwash in the flow at the
fuselage, which falls off as $(v_i/U_0)^2$. At hover the model keeps a fuselage damping of {xu_fus[0]:.4g} 1/s
from the downwash, which eq. (3.20), written for forward flight, leaves out. At {V_F:g} m/s the fuselage gives
{100 * dd.fuselage_share(V_F):.0f} % of $X_u$; the rest is the main rotor's H-force ({cf['main rotor']['Xu']:.3g} N s/m).""")

# %%
log.table()

# %% [markdown]
# ## Eqs. (3.21)-(3.24): the rotor's response to body rates
#
# **How the equations are read.** As extracted, (3.21) and (3.22) give the same lag $16/(\gamma\Omega)$ for the
# pitch and roll axes, and (3.23)-(3.24) pair $\beta_{1s}$ with $q$ and $\beta_{1c}$ with $p$. Neither is a
# transcription error once the symbols are read consistently. For a hovering rotor both axes are aerodynamically
# alike, so the direct lag is the same on both. The cross terms are by nature the tilt about one axis due to the
# rate about the other. The one consistent reading that gives the text's conclusions ($M_q, L_p < 0$; $M_p > 0$,
# $L_q < 0$ for a counter-clockwise rotor) is: $\beta_{1c}$ is the longitudinal tilt of the tip-path plane,
# positive aft (the model's $a_1$), and $\beta_{1s}$ the lateral tilt, positive to starboard (the model's $b_1$):
#
# $$ a_1 = -\frac{16}{\gamma\Omega}\,q + \frac{p}{\Omega}, \qquad b_1 = -\frac{16}{\gamma\Omega}\,p -
# \frac{q}{\Omega} \quad\text{(counter-clockwise; a clockwise rotor reverses the } 1/\Omega \text{ terms)}.
# \label{eq-der-flap} $$
#
# The formulas referred to, eq. (2.16), are in a chapter not available here, so this reading rests on the signs
# the text concludes. The X-Cell's flapping is that of its Bell-Hiller stabilizer bar. Its time constant is
# $16/(\gamma_{fb}\Omega)$ with the bar's Lock number $\gamma_{fb}$, not the blades'. The model's response is
# taken from its full linear model (rotor states kept, `linearize_full`), with the flapping rows set steady:
# $\partial(a_1, b_1)/\partial(q, p) = -A_{ff}^{-1}A_{f,(q,p)}$.

# %%
flap = flap_studies(heli, CONTROLS, hover_trim=trims["hover"])   # the X-Cell's rotation, then the reverse
display.table(flap_rows(flap, EQ, ROT), FLAP_COLUMNS, "tab-der-flap",
              "Quasi-static tip-path-plane tilt per body rate at hover [rad/(rad/s) = s]: the X-Cell model against "
              "eqs. (3.21)-(3.24) as read in <a href=\"#eq-der-flap\"></a>, for both rotation directions.",
              spec=["", "", "", ".5g", ".5g"])

# %%
log_flap_checks(log, flap, EQ, ROT)             # the model's tilt per rate against eqs. (3.21)-(3.24)
lag = flybar_lag(flap[P.rotation], P)   # -a1/q against 16/(gamma Omega), flybar's and blades' Lock numbers
log.compare("lag_time", "time lag of the X-Cell rotor behind a constant pitch rate, -a1/q [s]", lag.model, lag.flybar,
          source="Sect. 3.4 text after eq. (3.21), 16/(gamma Omega) with the flybar's Lock number", unit="s",
          rtol=0.01)
display.md(f"""The lag behind a constant pitch rate is {lag.model:.4f} s in the model. $16/(\\gamma\\Omega)$ gives
{lag.flybar:.4f} s with the flybar's Lock number $\\gamma_{{fb}}$ = {P.gamma_fb:g} and would give {lag.blade:.4f} s with the
blades' Lock number ({P.lock_number_mr:.2f}) at $\\Omega$ = {P.Omega_nom:g} rad/s. The flybar slows the X-Cell's
rotor about {lag.slowdown:.1f} times: the "contribution from the fly bar" to $M_q$ that Sect. 3.5 mentions.
The cross terms are {lag.cross * 100:.1f} % of the direct ones
($\\gamma_{{fb}}/16$).""")

# %% [markdown]
# **The resulting signs.** A tilt $a_1$ gives the pitching moment $(K_\beta + T h_{mr})\,a_1$ about the c.g. (hub
# spring plus tilted thrust), and $b_1$ the rolling moment $(K_\beta + T h_{mr})\,b_1$. The flapping response
# alone therefore predicts $M_q$, $L_p$, $M_p$, $L_q$. This is compared with the main rotor alone's derivatives
# from the linear model, and the signs with the text's.

# %%
log_rate_checks(log, flap, ("Mq", "Lp", "Mp", "Lq"), by_key, ROT)   # flapping prediction vs linear model, signs
display.table(rate_rows(flap, ("Mq", "Lp", "Mp", "Lq"), by_key, ROT), RATE_COLUMNS, "tab-der-rate",
              f"Rate derivatives at hover implied by the flapping response (hub moment per tilt "
              f"{flap[P.rotation].k_tilt:.4g} N m/rad) and from the linear model.",
              spec=["", "", ".4g", ".4g", ".4g", ""])

# %%
log.table()

# %% [markdown]
# ## When the rotor turns the other way
#
# The text assumes a counter-clockwise rotor (seen from above), as on most full-size helicopters designed in the
# US; the X-Cell's is clockwise. Reversing the rotation mirrors everything that comes from the rotor's
# gyroscopic coupling and from the torque reaction. The direct damping and the speed derivatives stay. The
# cross-coupling $M_p$, $L_q$ and the yaw control power change sign. Both models are trimmed at hover and
# linearized.

# %%
cw, ccw = flap[-1.0].rb["complete"], flap[1.0].rb["complete"]
display.table(rotation_rows(ROTATION_KEYS, cw, ccw, der["hover"]), ROTATION_COLUMNS, "tab-der-rotation",
              "X-Cell derivatives at hover for both rotation directions (units as in "
              "<a href=\"#tab-der-dimensional\"></a>).", spec=["", ".4g", ".4g", "", ""])

# %%
log_rotation_checks(log, ccw, cw, der["hover"], by_key)   # mirrored cross terms, unchanged direct ones, signs
af_mp, af_lq = af_vals["Mp"], af_vals["Lq"]
display.md(f"""With the rotor turned counter-clockwise the X-Cell has $M_p$ = {ccw['Mp']:.4g} and $L_q$ =
{ccw['Lq']:.4g} N m s/rad, the text's signs; the clockwise X-Cell has the reverse. The AF25B's $M_p/I_{{yy}}$ =
{af_mp:.4g} 1/s and $L_q/I_{{xx}}$ = {af_lq:.4g} 1/s have the counter-clockwise signs. By the reading above this
says its rotor turns counter-clockwise; the text does not state it.""")

# %%
log.table()

# %% [markdown]
# ## Findings

# %%
signs = sign_summary(log)   # the sign checks on the published models that pass; the errata
display.md(f"""* **Source.** Of the {signs.published} sign checks on the published R50 and AF25B models, {signs.passed} pass
  (<a href="#tab-der-values"></a>). {len(signs.errata)} statement(s) do not hold as printed:
  {"; ".join(f"<code>{e}</code>" for e in signs.errata) or "none"}. In particular, "at hover $M_w$ is close to zero"
  holds for the rotor but not for a helicopter whose horizontal tail sits in the hover downwash. Eqs. (3.21)-(3.24)
  are consistent once $\\beta_{{1c}}$ is read as the longitudinal tilt (aft positive) and $\\beta_{{1s}}$ as the
  lateral tilt (starboard positive). The $\\gamma$ of the lag $16/(\\gamma\\Omega)$ is the Lock number of whatever sets
  the flapping time constant: for a flybar rotor, the bar's. The cross-coupling signs hold for a counter-clockwise
  rotor only.
* **Model.** The blow-back uses the induced inflow alone, so the rotor does not flap back with angle of attack, and
  the rotor's $M_w$ in forward flight ({mw_rotor_F:.3g} N s) lacks the mechanism the text describes. This is a model
  limitation, shown by the total-inflow variant. With its component layout the model reproduces the other
  contributing-sources claims. Its flapping response to body rates is eqs. (3.21)-(3.24) by construction, so those
  checks confirm the implementation and the sign reading, not independent physics.
* **Build-up method.** Components are removed at a fixed operating point, not re-trimmed. A c.g. offset moves
  only the rotor relative to the c.g.; the tail arms stay measured from the c.g.""")

# %%
counts = log.counts()
display.md(f"Checks in this chapter: {sum(counts.values())} ({', '.join(f'{n} {v}' for v, n in counts.items())}).")

# %%
log.save()
