"""The X-Cell's thrust limits at a trim (analysis.helicopter.xcell.limits): the tail thrust limit, the C_T slopes."""

import dataclasses
import math

import pytest

from analysis.helicopter.xcell import load_params, smooth_sat
from analysis.helicopter.xcell.limits import saturation_slope, tail_thrust_limit, thrust_limits


def test_saturation_slope_is_the_smooth_limits_own():
    hi, s = 0.01, 0.0005
    for x in (0.008, 0.0099, 0.0105, 0.012):
        y, dy = smooth_sat(x, -hi, hi, s)
        assert saturation_slope(y, hi, s) == pytest.approx(dy, rel=1e-6, abs=1e-12)
    assert saturation_slope(0.0, hi, s) == pytest.approx(1.0, abs=1e-8) and saturation_slope(hi, hi, s) == 0.0


def test_tail_thrust_limit_is_the_thrust_at_the_limit():
    P = load_params("xcell60")
    tip = P.n_tr * P.Omega_nom * P.R_tr
    assert tail_thrust_limit(P) == pytest.approx(P.C_T_max_tr * P.rho * math.pi * P.R_tr ** 2 * tip ** 2)
    doubled = dataclasses.replace(P, C_T_max_tr=2 * P.C_T_max_tr)
    assert tail_thrust_limit(doubled) == pytest.approx(2 * tail_thrust_limit(P))


def test_thrust_limits_record():
    P = load_params("xcell60")
    T_max = tail_thrust_limit(P)
    lim = thrust_limits({"T_tr": 0.5 * T_max, "C_T_mr": 0.5 * P.C_T_max_mr, "C_T_tr": P.C_T_max_tr}, P)
    rec = lim.to_record()
    assert rec["T_tr_max"] == T_max and rec["tail_ratio"] == pytest.approx(0.5) == lim.tail_ratio
    assert lim.slope_mr == pytest.approx(1.0, abs=1e-6) and lim.slope_tr == 0.0
