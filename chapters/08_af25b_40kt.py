# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Copterworks AF25B in forward flight at 40 knots
#
# Sect. 3.6 of the source chapter analyses a coupled linear model of the Copterworks AF25B, a radio-controlled
# helicopter with a hingeless rotor, trimmed in straight and level flight at 40 kt with a gross mass of 30 kg. The
# model, eq. (3.28), has the eight rigid-body states of eq. (3.8), $x = [u, w, q, \theta, v, p, r, \phi]$, in feet,
# seconds and radians; only the state matrix $A$ is published. This chapter re-reads the matrix from the PDF
# extraction, derives the entries that follow from rigid-body mechanics alone and compares them with the matrix and
# with the values the text quotes, goes through the text's twelve-point sanity check, computes the eigenvalues and
# names the modes (Fig. 3.5), and sweeps the angle-of-attack derivative $M_w$ (Fig. 3.6). As in the R50 chapter,
# a matrix entry stands for the normalised derivative: "$X_u$" is $X_u/m$, "$M_w$" is $M_w/I_{yy}$, "$L_p$" the
# combination $(I_{zz}L_p + I_{xz}N_p)/\Gamma$ of eq. (3.13).

# %%
import numpy as np

from analysis.present import display

from analysis.base import units
from analysis.base.checks import CheckLog
from analysis.helicopter.af25bstudies import (af25b_derivatives, af25b_trim, extraction_readings, fuselage_estimate,
                                              load_af25b, log_gravity_checks, log_kinematic_checks,
                                              log_lateral_velocity_checks, log_velocity_items, mode_layout,
                                              phugoid_sweep, quoted_sanity)
from analysis.helicopter.derivatives import share
from analysis.present.af25bfigures import plot_af25b_modes, plot_phugoid_sweep
from analysis.helicopter.matrixterms import kinematic_structure, printed_forms_deviation, term_mask
from analysis.numerics.modes import modal_analysis
from analysis.review import coupling, entry_tolerance, zeros_shift

log = CheckLog("af25b_40kt")
af = load_af25b("af25b_40kt")   # the A-only model through the shared loader (as the review reads it), checked
model, A, E, V, states, state_units, idx = af.model, af.A, af.E, af.values, af.states, af.state_units, af.index
d = af25b_derivatives(A, idx)   # Xu, Zw, Mu, Mw, Mq, Lp, Mp, Lq, Lv, Nv: entries of eq. (3.28)
deriv_labels, state_labels, _ = display.matrix_labels(model)

# half a unit in the 4th decimal printed in eq. (3.28) and in the text's lists [unit of entry] (shared reading of the
# printed precision: analysis.review.entry_tolerance)
HALF_ULP = float(entry_tolerance(model)[0, 0])
assert HALF_ULP == 0.5e-4
# Trim (Sect. 3.6 text). V0 is not published: straight flight without sideslip is taken, V0 = 0. Rounding of the
# printed trim attitudes: half a unit in the last printed digit (-10.2 deg, 1.43 deg).
tr = af25b_trim(V, 0.05, 0.005, HALF_ULP)
U0, V0, W0, g_book = tr.U0, tr.V0, tr.W0, tr.g

# %% [markdown]
# ## The trim condition
#
# The text gives the trim attitudes $\phi_0 = 1.43°$, $\theta_0 = -10.2°$ (nose down) and the body velocities
# $U_0 = 66.4915$ and $W_0 = -11.9628$ (no unit printed; feet per second, like the matrix). The side velocity $V_0$
# is not given; we take $V_0 = 0$. Two facts must follow from these numbers if they describe the stated condition:
# the airspeed $\sqrt{U_0^2 + V_0^2 + W_0^2}$ must be 40 kt, and the flight must be level, i.e. the vertical
# velocity in earth axes, $\dot h = U_0\sin\theta_0 - V_0\sin\phi_0\cos\theta_0 - W_0\cos\phi_0\cos\theta_0$, must
# vanish. The tolerance of the first is the rounding of "40 knots" to two digits ($\pm 0.5$ kt); that of the second
# is what the rounding of $\theta_0$ and $\phi_0$ alone allows,
# $|\partial\dot h/\partial\theta_0|\,\delta\theta_0 + |\partial\dot h/\partial\phi_0|\,\delta\phi_0$.

# %%
airspeed, hdot, tol_hdot = tr.airspeed, tr.climb_rate, tr.climb_rate_tolerance  # [ft/s]
log.compare("airspeed", "airspeed from U0, V0 = 0, W0 [kt]", units.ft_s_to_knots(airspeed), V["airspeed"].value,
          source=V["airspeed"].source, unit="kt", atol=0.5)
log.compare("level_flight", "vertical speed in earth axes from U0, W0 and the trim attitudes [ft/s]",
          hdot, 0.0, source="Sect. 3.6 text (straight level flight)", unit="ft/s",
          atol=tol_hdot)
log.table()

# %%
display.md(f"""The body velocities add up to {airspeed:.4f} ft/s = {units.ft_s_to_knots(airspeed):.3f} kt, and the
velocity vector is horizontal to within {abs(hdot):.4f} ft/s (the attitude rounding allows
{tol_hdot:.3f} ft/s): the angle of attack $\\arctan(W_0/U_0)$ = {tr.alpha_deg:.3f}° equals the
pitch attitude, as it must in level flight with a small bank angle. The trim data are consistent.""")

# %% [markdown]
# ## The published state matrix
#
# ### How the extraction is read
#
# The PDF extraction of eq. (3.28) is a single bracket of 16 rows of 4 numbers, kept verbatim in the data file
# `analysis/data/af25b_40kt.toml` (table `extraction`). A matrix of 8 rows and 8 columns typeset across a page
# break or in two column blocks gives exactly this: we read extraction rows 1-8 as columns 1-4 ($u, w, q, \theta$)
# of matrix rows 1-8, and extraction rows 9-16 as columns 5-8 ($v, p, r, \phi$) of the same rows. Three
# observations confirm the reading, and rule out the other candidate (extraction rows $2k-1$ and $2k$ forming
# matrix row $k$):
#
# 1. the entries the text quotes from the matrix sit where the text says they are: $X_u = -0.1634$ at (1,1) and
#    $M_u = 0.0208$ at (3,1);
# 2. rows 4 ($\dot\theta$) and 8 ($\dot\phi$) have the structure every kinematic row must have (eqs. 3.10-3.13):
#    zeros in the velocity columns $u, w, v$, and $\partial\dot\phi/\partial p = 1$;
# 3. the gravity and kinematic entries agree with their values from the trim attitudes (next section).

# %%
A_read, A_alt = extraction_readings(E)  # column-block and row-pair readings
log.property("reading_is_file", "data-file matrix equals the column-block reading of the 16x4 extraction",
             bool(np.array_equal(A, A_read)), bool(np.array_equal(A, A_read)), "identical",
             source="eq. (3.28) extraction", unit="-")
log.compare("reading_Xu", "entry (1,1), drag damping Xu [1/s]", A[idx["u"], idx["u"]], V["Xu_linearized"].value,
          source=V["Xu_linearized"].source, unit="1/s", atol=HALF_ULP)
log.compare("reading_Mu", "entry (3,1), speed stability Mu [rad/(ft s)]", A[idx["q"], idx["u"]], V["Mu_40kt"].value,
          source=V["Mu_40kt"].source, unit="rad/(ft s)", atol=HALF_ULP)
kin_file, kin_alt = kinematic_structure(A, idx, HALF_ULP), kinematic_structure(A_alt, idx, HALF_ULP)
log.property("reading_kinematic_rows", "kinematic rows 4 and 8 have the structure of eqs. (3.10)-(3.13)",
             kin_file, kin_file, "zeros in u, w, v columns; (8,6) = 1", source="eqs. (3.10)-(3.13)", unit="-")
log.property("reading_alternative_rejected", "row-pair reading violates the kinematic-row structure",
             not kin_alt, not kin_alt, "structure violated",
             source="eqs. (3.10)-(3.13)", unit="-")
log.table()

# %% [markdown]
# <a href="#tab-af25b-A"></a> shows the matrix in the partition of eq. (3.9): the upper-left block is
# $A_{long}$, upper right $A_{long/lat}$ (longitudinal rows, lateral columns), lower left $A_{lat/long}$ and lower
# right $A_{lat}$. The entry in row $i$, column $j$ has the unit of $\dot x_i$ divided by that of $x_j$.
# Highlighted are the entries with a gravity, kinematic or velocity term (derived below).

# %%
highlight = term_mask(tr, idx)   # where a gravity, kinematic or velocity term sits
display.matrix(A, deriv_labels, state_labels, "tab-af25b-A",
               "State matrix A of the AF25B at 40 kt (eq. 3.28), in the blocks of eq. (3.9): "
               "A<sub>long</sub> (rows and columns 1-4), A<sub>long/lat</sub> (rows 1-4, columns 5-8), "
               "A<sub>lat/long</sub> (rows 5-8, columns 1-4), A<sub>lat</sub> (rows and columns 5-8). "
               "Highlighted: gravity, kinematic and velocity terms.",
               blocks=(4, 4), highlight=highlight)

# %% [markdown]
# ### How strongly the blocks couple
#
# Sect. 3.6 opens with the remark that, unlike a fixed-wing aircraft, a helicopter in forward flight may not have
# its longitudinal and lateral dynamics sufficiently decoupled. With the partition of eq. (3.9) this is testable:
# set the coupling blocks $A_{long/lat}$ and $A_{lat/long}$ to zero and compare the eigenvalues. To pair each root
# of the full model with its decoupled counterpart, the coupling is removed gradually (the matrix
# $A_{diag} + (1 - t)(A - A_{diag})$ for $t$ from 0 to 1) and the roots are tracked along the way.

# %%
cpl = coupling(A, states)  # the same computation as the generic review's (analysis.review.coupling)
lam_c, lam_d, shift, order_c = cpl.coupled, cpl.decoupled, cpl.shift, cpl.order()
display.table(cpl.rows(),
              ["coupled, eq. (3.28) [1/s]", "blocks A_long/lat, A_lat/long removed [1/s]", "relative change [-]"],
              "tab-af25b-decoupled", "Eigenvalues of the AF25B model with and without the coupling blocks of "
              "eq. (3.9), paired by tracking the roots while the coupling is removed.", spec=[".4f", ".4f", ".3f"])

# %%
fast = order_c[:2]
log.property("coupling_matters", "largest relative eigenvalue change when the coupling blocks are removed [-]",
             float(shift.max()), float(shift.max()) > 0.1,
             "> 0.1 (longitudinal and lateral dynamics not sufficiently decoupled)",
             source="Sect. 3.6 text (opening), eq. (3.9)", unit="-")
log.property("roll_pitch_from_coupling", "fastest pair without coupling blocks [1/s]", np.sort_complex(lam_d[fast]),
             bool(np.all(np.abs(lam_c[fast].imag) > 0) and np.all(np.abs(lam_d[fast].imag) < 1e-9)),
             "the coupled roll/pitch oscillation becomes two real roots (pitch and roll) when decoupled",
             source="Sect. 3.6 text (roll/pitch oscillation, Fig. 3.5), eq. (3.9)", unit="1/s", unordered=True)
log.table()

# %%
slow = order_c[-2:]
display.md(f"""Without the coupling blocks the fast pair {lam_c[fast[0]].real:.1f} ± {abs(lam_c[fast[0]].imag):.1f}j 1/s
splits into two real roots, {lam_d[fast[0]].real:.1f} and {lam_d[fast[1]].real:.1f} 1/s: the roll/pitch
oscillation is itself a product of the coupling (the hub moment of the hingeless rotor couples roll and pitch
through the gyroscopic terms $M_p$ and $L_q$). The slowest pair, the phugoid, moves by up to
{100 * shift[slow].max():.0f} % and the largest change of any root is {100 * shift.max():.0f} %, so for this
helicopter at 40 kt a decoupled analysis would be misleading, as Sect. 3.6 warns.""")

# %% [markdown]
# ## Gravity and kinematic terms from the rigid-body equations
#
# ### Derivation
#
# In body axes, with Euler angles and the aerodynamic and rotor forces $X, Y, Z$ per unit mass written
# separately, the translational equations and the Euler-angle kinematics are
#
# $$
# \begin{aligned}
# \dot u &= X/m - g\sin\theta + r v - q w, \\
# \dot v &= Y/m + g\sin\phi\cos\theta + p w - r u, \\
# \dot w &= Z/m + g\cos\phi\cos\theta + q u - p v, \\
# \dot\theta &= q\cos\phi - r\sin\phi, \qquad \dot\phi = p + (q\sin\phi + r\cos\phi)\tan\theta .
# \end{aligned}
# \label{eq-af25b-rigid}
# $$
#
# Linearising about a straight-flight trim ($p_0 = q_0 = r_0 = 0$) and differentiating term by term gives, besides
# the aerodynamic derivatives: gravity terms $\partial\dot u/\partial\theta = -g\cos\theta_0$,
# $\partial\dot w/\partial\theta = -g\cos\phi_0\sin\theta_0$, $\partial\dot w/\partial\phi = -g\sin\phi_0\cos\theta_0$,
# $\partial\dot v/\partial\theta = -g\sin\phi_0\sin\theta_0$, $\partial\dot v/\partial\phi = g\cos\phi_0\cos\theta_0$
# (and $\partial\dot u/\partial\phi = 0$); kinematic terms $\partial\dot\theta/\partial q = \cos\phi_0$,
# $\partial\dot\theta/\partial r = -\sin\phi_0$, $\partial\dot\phi/\partial p = 1$,
# $\partial\dot\phi/\partial q = \sin\phi_0\tan\theta_0$, $\partial\dot\phi/\partial r = \cos\phi_0\tan\theta_0$;
# velocity terms $-W_0$ at (1,3), $+V_0$ at (1,7), $+U_0$ at (2,3), $-V_0$ at (2,6), $+W_0$ at (5,6) and $-U_0$
# at (5,7). The derivatives with respect to $\theta$ and $\phi$ in the moment rows vanish (gravity acts at the
# c.g.), and the rotational equations contribute nothing at a trim without rotation because their inertial terms
# are products of rates. `analysis.helicopter.sanity.expected_terms` implements these forms. To guard against slips in
# the
# algebra, we also differentiate the nonlinear equations (`analysis.helicopter.sanity.rigid_body_rates`, no
# aerodynamics)
# numerically with the project's central-difference Jacobian at the AF25B trim and compare.

# %%
# Arbitrary inertias: the gyroscopic terms are products of rates and vanish at this trim whatever their values.
derived, numeric = tr.closed_forms(idx, inertia=(1.0, 3.0, 3.5, 0.1))
log.compare("derivation_numeric", "closed-form gravity/kinematic/velocity terms vs numerical Jacobian of the "
          "rigid-body equations, all entries [unit of entry]", derived, numeric,
          source="eq. (3.8) rigid-body equations (this chapter's derivation)", unit="mixed", atol=1e-6)

# %% [markdown]
# ### Comparison with the printed general forms
#
# The printed forms of eqs. (3.10)-(3.13) agree with this derivation at every gravity, kinematic and velocity
# position, with one exception in the extraction: row 2 of eq. (3.10) has only three cells,
# "$Z_u/m$ & $Z_w/m$ & $Z_q/m + U_0 - g\cos\phi_0\sin\theta_0$". Read literally it would put the gravity term into
# entry (2,3) and leave (2,4) empty. The derivation places $Z_q/m + U_0$ at (2,3) and $-g\cos\phi_0\sin\theta_0$
# at (2,4), and the matrix agrees: its (2,4) entry is the gravity term (checked below), while (2,3) minus $U_0$ is a
# modest aerodynamic remainder. We take the lost column separator to be an artefact of the PDF extraction, not an
# error of the book, and check the four-cell reading. (Eq. (3.13) also has $I_{xs}$ for $I_{xx}$ in its third row,
# also read as an extraction artefact; it does not affect the terms checked here.)
# We evaluate each printed form, transcribed as an expression, at several random trims and compare it with the
# derived one.

# %%
# Row 2 of eq. (3.10) as extracted: three cells. Read literally, cell 3 holds both the velocity and the gravity term.
EQ310_ROW2 = [r"\frac{Z_u}{m}", r"\frac{Z_w}{m}", r"\frac{Z_q}{m} + U_0 - g\cos\phi_0\sin\theta_0"]

worst = printed_forms_deviation(np.random.default_rng(3), 20)  # PRINTED_FORMS: the 14 positions
log.compare("printed_forms_agree", "largest difference between printed and derived general forms at 14 positions "
          "over 20 random trims [unit of entry]", worst, 0.0, source="eqs. (3.10)-(3.13)", unit="mixed",
          atol=1e-12)
literal_24, expected_24 = tr.row2_reading()   # literal: all of cell 3 in entry (2,3); (2,4) as four cells
log.property("eq310_row2_cells", "row 2 of eq. (3.10) read as four cells: entry (2,4) of eq. (3.28) vs "
             "-g cos(phi0) sin(theta0) [ft/s^2]", A[idx["w"], idx["theta"]],
             len(EQ310_ROW2) == 3 and abs(A[idx["w"], idx["theta"]] - expected_24) < 0.05 * abs(expected_24),
             f"the extraction shows {len(EQ310_ROW2)} cells; read as 4 (a lost separator), (2,4) = "
             f"{expected_24:.4f} within 5 %; read literally, (2,3) would be Z_q/m + {literal_24:.4f} and (2,4) empty",
             source="eq. (3.10), row 2 (PDF extraction)", unit="ft/s^2")
log.table()

# %% [markdown]
# ## The sanity check of Sect. 3.6, item by item
#
# The text checks twelve groups of entries. Tolerances used below: a matrix entry is printed with four decimals,
# so it carries half a unit in the last place, $5\times10^{-5}$; a value computed from the trim attitudes inherits
# their rounding ($\delta\theta_0 = 0.05°$, $\delta\phi_0 = 0.005°$), propagated to first order by
# `analysis.helicopter.sanity.sanity_check`. Sect. 3.6 does not state $g$. The book works with $g = 32.2$ ft/s² (Sect.
# 3.5
# estimates $-g\cos\theta_0$ by $-32.2$ ft/s² at small $\theta_0$), and the matrix agrees: entry (1,4) implies
# $g = -a_{14}/\cos\theta_0$, checked first. The gravity terms are then computed with the book's value.

# %%
g_implied, tol_g = tr.implied_gravity(A[idx["u"], idx["theta"]])  # tolerance from d(theta0) and printing
log.compare("g_implied", "acceleration of gravity implied by entry (1,4) and theta0 [ft/s^2]", g_implied, g_book,
          source=V["g_text"].source, unit="ft/s^2", atol=tol_g)
log.property("g_not_standard", "implied g is closer to the book's 32.2 ft/s^2 than to standard gravity "
             f"{units.G0_FT:.4f} ft/s^2", g_implied, abs(g_implied - g_book) < abs(g_implied - units.G0_FT),
             "closer to 32.2", source="Sect. 3.5 text; standard gravity (ISO 80000-3)", unit="ft/s^2")

sanity = tr.sanity(A, states, state_units=state_units)
sanity_std = tr.sanity(A, states, g=units.G0_FT, state_units=state_units)
log.table()

# %%
display.table(sanity.rows(), sanity.COLUMNS, "tab-af25b-sanity",
              "Gravity, kinematic and velocity terms of eq. (3.28): expected from the trim "
              f"(θ0 = {display.fmt(V['theta0'].value, 'g')}°, φ0 = {display.fmt(V['phi0'].value, 'g')}°, "
              f"U0 = {display.fmt(U0, 'g')} ft/s, V0 = {display.fmt(V0, 'g')}, W0 = {display.fmt(W0, 'g')} ft/s, "
              f"g = {display.fmt(g_book, 'g')} ft/s²) against the matrix. "
              "Tolerance of a gravity or kinematic term: print rounding plus the propagated rounding of the trim "
              "attitudes; a velocity term must account for at least two thirds of its entry.",
              spec=["", "", "", "", ".5f", ".5f", ".2e", ".2e", "", ""])

# %%
e14_std = sanity_std[("u", "theta")]
display.md(f"""With standard gravity ({units.G0_FT:.4f} ft/s²) instead, entry (1,4) would be expected at
{e14_std.expected:.4f} ft/s², {abs(e14_std.difference):.4f} ft/s² from the matrix against a tolerance of
{e14_std.tolerance:.4f} ft/s²; the model behind eq. (3.28) was evidently built with the rounded
g = 32.2 ft/s².""")

# %% [markdown]
# ### Item 1: drag damping $X_u$, entry (1,1)

# %%
rtol_mass = 0.5 / V["mass"].value  # "30 kg" given to two digits: ±0.5 kg, relative [-]
display.md(f"""Eq. (3.20) estimates the fuselage share of the drag damping as $X_u/m \\approx -\\rho U_0 S_{{ref}}/m$.
With ISA sea-level density, $S_{{ref}} = 2$ ft² and $m = 30$ kg converted to slugs, we recompute the text's estimate
$-0.1577$ 1/s. The tolerance is set by the least precise input: "30 kg" is given to two digits, $\\pm 0.5$ kg, i.e.
$\\pm {100 * rtol_mass:.1f}$ % of the estimate. The text then calls the estimate close to the linearization's
$-0.1634$; since eq. (3.20) leaves out the rotor H-force (Sect. 3.4), the fuselage estimate should explain most, but
not all, of $X_u$: we check that its share lies between one half and one.""")

# %%
fe = fuselage_estimate(U0, airspeed, V["S_ref"].value, V["mass"].value, V["Xu_estimate"].value)  # eq. (3.20)
rho, m_slug, S_ref, Xu_est = fe.rho, fe.m_slug, fe.S_ref, fe.Xu    # [slug/ft^3], [slug], [ft^2], [1/s]
log.compare("item1_Xu_estimate", "fuselage drag damping Xu/m from eq. (3.20) [1/s]", Xu_est, V["Xu_estimate"].value,
          source=V["Xu_estimate"].source, unit="1/s", rtol=rtol_mass,
          erratum=(f"Eq. (3.20) with rho = {rho:.7f} slug/ft^3, U0 = {U0} ft/s, S_ref = {S_ref} ft^2 and "
                   f"m = 30 kg = {m_slug:.5f} slug gives -{rho:.7f} * {U0} * {S_ref} / {m_slug:.5f} = "
                   f"{Xu_est:.5f} 1/s, not {V['Xu_estimate'].value} "
                   f"({100 * (V['Xu_estimate'].value / Xu_est - 1):.1f} % off, tolerance "
                   f"{100 * rtol_mass:.1f} %). Using the airspeed {airspeed:.2f} ft/s instead of U0 gives "
                   f"{fe.Xu_airspeed:.5f} 1/s, still short. The printed value would need m = {fe.m_needed:.2f} kg or "
                   f"U0 = {fe.U_needed:.2f} ft/s."))
fus_share = share(Xu_est, A[idx["u"], idx["u"]])
log.property("item1_Xu_share", "share of Xu (entry (1,1)) explained by the fuselage estimate of eq. (3.20) [-]",
             fus_share, 0.5 < fus_share < 1.0, "between 0.5 and 1 (fuselage dominant, rotor H-force adds)",
             source="Sect. 3.6 item 1; Sect. 3.4 (Xu from fuselage drag and rotor H-force)", unit="-")
log.property("item1_Xu_negative", "drag damping Xu, entry (1,1) [1/s]", A[idx["u"], idx["u"]],
             A[idx["u"], idx["u"]] < 0, "< 0", source="Sect. 3.4 (Xu is negative)", unit="1/s")
log.table()

# %% [markdown]
# ### Items 2 and 5: the velocity terms $X_q - W_0$ at (1,3) and $Z_q + U_0$ at (2,3)
#
# "Dominated by" is read as: the velocity term is larger than the aerodynamic remainder; we report the share and
# require at least two thirds (remainder at most half of the velocity term, the `dominance` of
# `analysis.helicopter.sanity.sanity_check`).

# %%
log_velocity_items(log, sanity, ((2, ("u", "q"), "-W0"), (5, ("w", "q"), "U0")))   # shares of -W0 and U0
log.table()

# %% [markdown]
# ### Item 3: gravity terms at (1,4), (2,4), (2,8), (5,4), (5,8)
#
# Each entry is compared with the general form of eqs. (3.10)-(3.13) evaluated at the trim, and so is the value
# the text quotes as "calculated". The text lists six numbers for five entries, $-0.7908$ twice; we take it once
# for (2,8) and record the duplicate.

# %%
GRAV = [("u", "theta", "gravity_1_4"), ("w", "theta", "gravity_2_4"), ("w", "phi", "gravity_2_8"),
        ("v", "theta", "gravity_5_4"), ("v", "phi", "gravity_5_8")]
# The text's quoted values, compared with the same expected values and tolerances (print rounding + trim rounding).
quoted = quoted_sanity(tr, states, idx, V, GRAV)
log_gravity_checks(log, sanity, quoted, V, GRAV, tr, A[idx['u'], idx['theta']])   # the matrix's, then the text's
n_printed = int(V["gravity_values_printed"].value)
log.compare("item3_text_count", "number of calculated gravity values listed for the five entries [-]", n_printed,
          len(GRAV), source=V["gravity_values_printed"].source, unit="-", atol=0.5,
          erratum=(f"The list has {n_printed} values for {len(GRAV)} entries: -0.7908 appears twice in a row "
                   f"(at a line break of the text). -g sin(phi0) cos(theta0) = "
                   f"{sanity[('w', 'phi')].expected:.4f} ft/s^2 matches it, so it belongs to (2,8) once; the "
                   f"duplicate is a repetition, not a sixth value."))
log.table()

# %% [markdown]
# ### Item 4: heave damping $Z_w$, entry (2,2)
#
# The text gives $Z_w = -0.4$ 1/s at hover for the AF25B and says its magnitude grows with speed.

# %%
log.property("item4_Zw_negative", "heave damping Zw at 40 kt, entry (2,2) [1/s]", d.Zw, d.Zw < 0, "< 0",
             source="Sect. 3.6 item 4", unit="1/s")
log.property("item4_Zw_grows", "|Zw| at 40 kt over |Zw| at hover [-]", abs(d.Zw) / abs(V["Zw_hover"].value),
             abs(d.Zw) > abs(V["Zw_hover"].value), "> 1 (magnitude grows with speed)", source=V["Zw_hover"].source,
             unit="-")
log.table()

# %% [markdown]
# ### Item 6: speed stability $M_u$, entry (3,1)
#
# Positive (statically stable, Sect. 3.4) and smaller at 40 kt than at hover, like the Lynx's hingeless rotor.

# %%
log.property("item6_Mu_positive", "speed stability Mu at 40 kt, entry (3,1) [rad/(ft s)]", d.Mu, d.Mu > 0, "> 0",
             source="Sect. 3.4 (Mu positive)", unit="rad/(ft s)")
log.property("item6_Mu_decreases", "Mu at 40 kt over Mu at hover [-]", d.Mu / V["Mu_hover"].value,
             0 < d.Mu < V["Mu_hover"].value, "between 0 and 1 (reduced with speed)", source=V["Mu_hover"].source,
             unit="-")
log.table()

# %% [markdown]
# ### Item 7: angle-of-attack stability $M_w$, entry (3,2)

# %%
Mw0 = d.Mw   # the published Mw, the sweep's reference below
log.property("item7_Mw_positive", "angle-of-attack stability Mw, entry (3,2) [rad/(ft s)]", Mw0, Mw0 > 0,
             "> 0 (destabilizing, no horizontal stabilizer)", source="Sect. 3.6 item 7; Sect. 3.4", unit="rad/(ft s)")
log.table()

# %% [markdown]
# ### Item 8: pitch damping $M_q$ (3,3) and roll damping $L_p$ (6,6)
#
# Both must be negative, and the text says $|L_p|$ is almost three times $|M_q|$ because $I_{xx}$ is about a third
# of $I_{yy}$: the hub moments of a hingeless rotor resist roll and pitch rates about equally, and dividing by the
# smaller roll inertia makes the normalised roll damping larger. We read "almost three times" as within 10 % of 3.
# (The inertias themselves are not published, so the explanation cannot be checked, only what it implies.)

# %%
ratio = d.lp_over_mq
log.property("item8_Mq_Lp_negative", "pitch and roll damping Mq (3,3), Lp (6,6) [1/s]", [d.Mq, d.Lp],
             d.Mq < 0 and d.Lp < 0, "both < 0", source="Sect. 3.6 item 8", unit="1/s")
log.compare("item8_Lp_Mq_ratio", "|Lp| / |Mq| [-]", ratio, V["Lp_over_Mq"].value, source=V["Lp_over_Mq"].source,
          unit="-", rtol=0.1)
log.table()

# %%
display.md(f"""The ratio is {ratio:.3f}. If the dimensional damping moments were equal in roll and pitch, an
inertia ratio $I_{{yy}}/I_{{xx}} = 3$ would give exactly 3; the matrix therefore implies a dimensional roll damping
about {100 * ratio / 3:.0f} % of the pitch damping, consistent with the text's qualitative explanation.""")

# %% [markdown]
# ### Item 9: cross-coupling $M_p$ (3,6) and $L_q$ (6,3)
#
# Sect. 3.4 (eqs. 3.23-3.24, counter-clockwise rotor) predicts $M_p > 0$ and $L_q < 0$.

# %%
log.property("item9_Mp_positive", "cross-coupling Mp, entry (3,6) [1/s]", d.Mp, d.Mp > 0, "> 0",
             source="Sect. 3.6 item 9; Sect. 3.4 eqs. (3.23)-(3.24)", unit="1/s")
log.property("item9_Lq_negative", "cross-coupling Lq, entry (6,3) [1/s]", d.Lq, d.Lq < 0, "< 0",
             source="Sect. 3.6 item 9; Sect. 3.4 eqs. (3.23)-(3.24)", unit="1/s")
log.table()

# %% [markdown]
# ### Item 10: kinematic terms at (4,3), (4,7), (8,3), (8,7)
#
# As for the gravity terms: the matrix entries and the text's calculated values against the derived forms.

# %%
KIN = [("theta", "q", "kinematic_4_3"), ("theta", "r", "kinematic_4_7"), ("phi", "q", "kinematic_8_3"),
       ("phi", "r", "kinematic_8_7")]
log_kinematic_checks(log, sanity, quoted_sanity(tr, states, idx, V, KIN), V, KIN)   # matrix and text, then (8,6)
log.table()

# %% [markdown]
# ### Items 11 and 12: dihedral effect $L_v$ (6,5) and weathercock stability $N_v$ (7,5)

# %%
log.property("item11_Lv_negative", "dihedral effect Lv, entry (6,5) [rad/(ft s)]", d.Lv, d.Lv < 0,
             "< 0 (stabilizing)", source="Sect. 3.6 item 11; Sect. 3.4", unit="rad/(ft s)")
log.property("item12_Nv_positive", "weathercock stability Nv, entry (7,5) [rad/(ft s)]", d.Nv, d.Nv > 0, "> 0",
             source="Sect. 3.6 item 12; Sect. 3.4", unit="rad/(ft s)")
log.table()

# %% [markdown]
# ### Beyond the twelve items: the other velocity terms and the structural zeros
#
# The lateral row has velocity terms too, $Y_p/m + W_0$ at (5,6) and $Y_r/m - U_0$ at (5,7) (in
# <a href="#tab-af25b-sanity"></a>). The general forms also have zeros: the moment rows in the attitude columns and
# the kinematic rows outside the terms above. The published matrix has small non-zero values at some of them
# (<a href="#tab-af25b-zeros"></a>), e.g. $-0.0127$ at (3,8), most likely residue of the numerical perturbation
# (a trim not exactly free of rotation, or truncation error). Their units differ, so we judge them by a unit-free
# measure: setting all of them to zero must move no eigenvalue by more than 1 % of its magnitude.

# %%
zeros = tr.sanity(A, states, rounding=False, include_zeros=True, include_velocity=False,
                  state_units=state_units).select("zero")
shift = zeros_shift(A, [(e.i, e.j) for e in zeros])  # shared with the generic review (analysis.review)
log_lateral_velocity_checks(log, sanity, (("v", "p"), ("v", "r")))   # velocity_<row><col>_dominated: >= 2/3
log.property("zeros_negligible", "largest relative eigenvalue shift when the structural zeros of eq. (3.28) are "
             "set to zero [-]", shift, shift < 0.01, "< 0.01", source="eqs. (3.10)-(3.13) (structural zeros)",
             unit="-")
log.table()

# %%
ZERO_COLUMNS = ["entry", "block", "kind", "actual [unit]", "unit"]
display.table(zeros.named_rows(ZERO_COLUMNS),
              ["entry", "block", "kind", "value in eq. (3.28)", "unit"], "tab-af25b-zeros",
              f"Entries of eq. (3.28) where eqs. (3.10)-(3.13) have a structural zero. Setting them all to zero "
              f"moves the eigenvalues by at most {100 * shift:.2f} % of their magnitude.",
              spec=["", "", "", ".4f", ""])

# %% [markdown]
# ## Eigenvalues and modes (Fig. 3.5)
#
# The modes are named from their eigenvectors with the participation factors of `analysis.numerics.modes` (unit-free),
# as
# in the R50 chapter: each mode takes the name whose characteristic states carry the largest share of it.

# %%
modes = modal_analysis(A, states, flight="forward")
display.table(modes.rows(), modes.COLUMNS, "tab-af25b-modes",
              "Modes of the AF25B at 40 kt (eq. 3.28), named from their participation factors.",
              spec=["", "", ".4f", ".4f", ".3f", ".3f", ".3f", "", ""])

# %%
fig = display.drawn(plot_af25b_modes, modes, nrows=1, ncols=2, figsize=(7.0, 3.4))
display.figure(fig, "fig-af25b-eig", "Eigenvalues of the AF25B at 40 kt (cf. Fig. 3.5): left, the whole "
               "plane with the fast roll/pitch oscillation; right, enlarged near the imaginary axis.")

# %%
EXPECTED_MODES = {"roll/pitch oscillation", "heave", "spiral", "Dutch roll", "phugoid"}
lay = mode_layout(modes, "roll/pitch oscillation")   # how far left it lies; the mode closest to the axis
rp, others, far, closest = lay.fast, lay.others, lay.far, lay.closest
log.property("modes_named", "modes found from the eigenvectors", ", ".join(sorted(modes.names)),
             set(modes.names) == EXPECTED_MODES and len(modes) == 5,
             "roll/pitch oscillation, heave, spiral, Dutch roll, phugoid", source="Sect. 3.6 text (Fig. 3.5)",
             unit="-")
log.property("rp_participation", "participation of p and q in the roll/pitch oscillation [-]",
             rp.participation["p"] + rp.participation["q"], rp.participation["p"] + rp.participation["q"] > 0.9,
             "> 0.9", source="Sect. 3.6 text (roll/pitch oscillation)", unit="-")
log.property("rp_far_left", "|Re| of the roll/pitch oscillation over the largest |Re| of the other modes [-]",
             far, rp.eigenvalue.real < 0 and far > 10, "stable and > 10 (far into the left half-plane)",
             source="Sect. 3.6 text (Fig. 3.5)", unit="-")
log.property("others_stable", "real parts of heave, spiral, Dutch roll and phugoid [1/s]",
             [m.eigenvalue.real for m in others], all(m.stable for m in others), "all < 0",
             source="Sect. 3.6 text (Fig. 3.5)", unit="1/s")
log.property("phugoid_closest", "mode closest to the imaginary axis", closest.name, closest.name == "phugoid",
             "phugoid (smallest stability margin)", source="Sect. 3.6 text (Fig. 3.5)", unit="-")
log.table()

# %% [markdown]
# ## Effect of $M_w$ on the eigenvalues (Fig. 3.6)
#
# We vary entry (3,2) from zero through the published value to two and a half times it, keeping every other entry,
# and follow each eigenvalue continuously across the sweep (`analysis.numerics.modes.track_eigenvalues`, which matches
# each
# step's eigenvalues to the previous step's). As a check on the tracking, the eigenvalue tracked from the phugoid of
# the published model must be the mode named phugoid from its eigenvector at every step.

# %%
# Entry (3,2) of eq. (3.28) from 0 to 2.5 times its value [rad/(ft s)], the phugoid tracked and named per step.
mw_sweep = phugoid_sweep(A, states, (idx["q"], idx["w"]), modes["phugoid"].eigenvalue, factor=2.5, n=51)
k0, tracks, ph_track, Mw_crit = mw_sweep.k0, mw_sweep.tracks, mw_sweep.track, mw_sweep.critical
track_ok, margin = mw_sweep.tracking_ok, mw_sweep.margin   # margin: phugoid stability margin -Re(s) [1/s]
log.property("sweep_tracking", "eigenvalue tracked from the published phugoid = mode named phugoid, every step",
             track_ok, track_ok, "same at all 52 steps", source="Fig. 3.6 (this chapter's sweep)", unit="-")
log.property("Mw_reduction_improves", "phugoid margin -Re(s) at Mw = 0 and at the published Mw [1/s]",
             [margin[0], margin[k0]], margin[0] > margin[k0], "larger at Mw = 0", source="Sect. 3.6 text (Fig. 3.6)",
             unit="1/s")
log.property("Mw_margin_monotonic", "phugoid margin decreases monotonically as Mw grows (largest step change) "
             "[1/s]", float(np.max(np.diff(margin))), bool(np.all(np.diff(margin) < 0)), "every step < 0",
             source="Sect. 3.6 text (Fig. 3.6)", unit="1/s")
log.property("Mw_published_stable", "Mw at which the phugoid becomes neutrally stable [rad/(ft s)]", Mw_crit,
             Mw_crit > Mw0, f"> published Mw = {Mw0}", source="Sect. 3.6 text (all modes stable, Fig. 3.5)",
             unit="rad/(ft s)")
log.table()

# %%
fig = display.drawn(plot_phugoid_sweep, mw_sweep, modes.eigenvalues, nrows=1, ncols=2, figsize=(7.0, 3.4))
display.figure(fig, "fig-af25b-Mw", "Variation of M<sub>w</sub> (cf. Fig. 3.6): left, eigenvalues near the "
               "imaginary axis tracked across the sweep from 0 to 2.5 times the published value (colour: "
               "M<sub>w</sub>); right, the real part of the phugoid pair against M<sub>w</sub>.")

# %%
j_hv = mw_sweep.branch(modes["heave"].eigenvalue)
lat_shift = mw_sweep.lateral_shift(modes)   # the Dutch roll and spiral branches' largest move [1/s]
display.md(f"""Across the sweep the phugoid's real part goes from {ph_track.real[0]:.4f} 1/s at $M_w = 0$ to
{ph_track.real[k0]:.4f} 1/s at the published {Mw0} and crosses zero at $M_w$ = {Mw_crit:.3f} rad/(ft s),
{Mw_crit / Mw0:.2f} times the published value. The heave root also moves towards the imaginary axis, further
in absolute terms (from {tracks[0, j_hv].real:.3f} to {tracks[k0, j_hv].real:.3f} 1/s), but even at the end of
the sweep its real part is {tracks[-1, j_hv].real:.3f} 1/s,
{tracks[-1, j_hv].real / ph_track.real[k0]:.0f} times the published phugoid's; the Dutch roll and spiral roots
move by at most {lat_shift:.4f} 1/s from their published values over the whole sweep. A smaller $M_w$, through a
horizontal stabilizer or a more forward centre of gravity (Sect. 3.4), therefore widens the phugoid's stability
margin, which is the smallest of all modes, as the text says.""")

# %% [markdown]
# ## Stability requirements
#
# The modes of eq. (3.28) held against the shipped certification and handling-qualities criteria
# (`analysis/data/criteria/`, and the user's `CRITERIA` folder): a forward-flight model at the trim airspeed
# above. A requirement that is not met is a finding about the aircraft, not a failed check of this chapter.

# %%
from analysis.present import compliance

compliance.chapter_section(log, modes, flight="forward", speed=units.ft_to_m(airspeed), model="af25b_40kt",
                           label="af25b-requirements",
                           assumptions=["Controls fixed: eq. (3.28) has no control system (an A-only model).",
                                        f"Forward flight at {units.ft_s_to_knots(airspeed):.1f} kt, the trim of "
                                        "eq. (3.28)."])

# %% [markdown]
# ## Summary
#
# The column-block reading of the 16x4 extraction is confirmed by the positions of the quoted entries and by the
# structure of the kinematic rows. All gravity and kinematic entries of eq. (3.28) agree with the rigid-body
# derivation at the printed trim once the book's $g = 32.2$ ft/s² is used, and all qualitative claims of the
# twelve-point check, of Fig. 3.5 and of Fig. 3.6 hold. The errata concern the text, not the model: the $X_u$
# estimate from eq. (3.20), the quoted $-g\cos\theta_0$ and a duplicated value in the quoted list. The lost column
# separator in row 2 of eq. (3.10) is read as an extraction artefact.

# %%
log.save()
