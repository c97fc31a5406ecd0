"""The R50 hover chapter's figures (analysis.present.r50figures) and the bandwidth rows (r50tables)."""

import numpy as np

from analysis.helicopter.r50studies import heave_decoupling, mu_locus, pitch_damping_cases
from analysis.io import load_linear_model
from analysis.present import display
from analysis.present.r50figures import plot_damping_cases, plot_decoupled, plot_mu_locus, response_figures
from analysis.present.r50tables import BANDWIDTH_COLUMNS, bandwidth_rows


def _model():
    m = load_linear_model("r50_hover")
    return m, [m.index(s) for s in ("u", "q", "theta")], m.index("w")


def test_plot_decoupled_draws_both_sets_and_names():
    m, keep, iw = _model()
    hd = heave_decoupling(m.A, m.states, keep, iw)
    fig, ax = display.new_figure()
    plot_decoupled(ax, hd)
    full, approx = ax.get_lines()[:2]
    assert np.allclose(full.get_xdata(), hd.full.real) and np.allclose(approx.get_ydata(), hd.approx.imag)
    assert [t.get_text() for t in ax.texts] == [md.name for md in hd.modes]


def test_plot_mu_locus_and_damping_cases():
    m, keep, iw = _model()
    A_red = m.A[np.ix_(keep, keep)]
    loc = mu_locus(A_red, (1, 0), A_red[1, 0], n=21)
    fig, ax = display.new_figure()
    plot_mu_locus(ax, loc, A_red[1, 0])
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert "$M_u = 0$" in labels and any(lb.startswith("$M_u/I_{yy}$ = ") for lb in labels)
    iq = m.index("q")
    cases = pitch_damping_cases(m.A, m.states, (iq, iq), [0.5, 1.0, 2.0])
    fig, ax = display.new_figure()
    plot_damping_cases(ax, [0.5, 1.0, 2.0], cases)
    assert [ln.get_label() for ln in ax.get_lines()[:3]] == ["0.5 × $M_q$", "1 × $M_q$", "2 × $M_q$"]


def test_bandwidth_rows_nan_when_undefined():
    rec = {"omega_bw_phase": 2.0, "omega_180": None, "omega_bw_gain": 3.0, "omega_bw": 2.0, "tau_p": None,
           "omega_unit": "rad/s", "tau_p_unit": "s"}
    rows = bandwidth_rows(rec)
    assert [r[0] for r in rows] == ["omega_bw_phase", "omega_180", "omega_bw_gain", "omega_bw", "tau_p"]
    assert np.isnan(rows[1][1]) and rows[0][1:] == [2.0, "rad/s"] and rows[4][2] == "s"
    assert len(rows[0]) == len(BANDWIDTH_COLUMNS)


def test_response_figures_one_per_input():
    from analysis.numerics.responses import input_responses
    m = load_linear_model("r50_hover")
    resp = input_responses(m.A, m.B, m.states, m.state_units, m.inputs, m.input_units,
                           kinds={"delta": "longitudinal cyclic", "delta_Omega": "rotor speed"})
    html = response_figures(resp, "fig-t")._repr_html_()
    assert html.count("<figure") == len(m.inputs) == 2
    assert 'id="fig-t-1"' in html and 'id="fig-t-2"' in html and resp.rule in html
