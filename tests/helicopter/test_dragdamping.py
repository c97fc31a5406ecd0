"""The drag damping across speed (analysis.helicopter.dragdamping): the fuselage's part against eq. (3.20)."""

import numpy as np
import pytest

from analysis.helicopter.derivatives import drag_damping_estimate
from analysis.helicopter.dragdamping import DragDampingSweep, drag_damping_sweep
from analysis.helicopter.linmodel import linearize_sweep
from analysis.helicopter.xcell import Helicopter


def test_fuselage_part_approaches_eq_3_20_at_speed():
    heli = Helicopter()
    P = heli.params
    models, _ = linearize_sweep(heli, np.array([0.0, 20.0]))
    dd = drag_damping_sweep(heli, models)
    assert list(dd.V) == [0.0, 20.0] and dd.total.shape == dd.fuselage.shape == (2,)
    assert np.all(dd.total < 0) and np.all(dd.fuselage < 0) and abs(dd.fuselage[0]) < abs(dd.fuselage[1])
    assert dd.estimate[1] == drag_damping_estimate(P.rho, dd.U0[1], P.S_fus_x, P.m)
    assert abs(dd.fuselage[1] / dd.estimate[1] - 1) < 0.05                     # u >> v_i: eq. (3.20)
    np.testing.assert_allclose(dd.fuselage[0], -P.rho * P.S_fus_x * dd.v_i[0] / (2 * P.m), rtol=1e-4)  # hover
    np.testing.assert_allclose(dd.downwash, -P.rho * P.S_fus_x * dd.v_i / (2 * P.m), rtol=1e-15)


def test_sweep_deviation_and_share_by_hand():
    a = np.array
    dd = DragDampingSweep(a([0.0, 5.0, 10.0]), a([0.0, 5.0, 10.0]), a([-0.1, -0.2, -0.4]), a([-0.05, -0.1, -0.3]),
                          a([0.0, -0.11, -0.25]), a([3.0, 2.0, 1.0]), a([-0.05, -0.03, -0.01]))
    assert list(dd.fast(5.0)) == [False, True, True]
    assert dd.estimate_deviation(5.0) == pytest.approx(0.2)          # 0.3/0.25 - 1 against 0.1/0.11 - 1
    assert dd.fuselage_share(9.0) == pytest.approx(0.75) and dd.fuselage_share(0.0) == 0.5
