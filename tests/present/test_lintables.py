"""The linearization chapter's tables (analysis.present.lintables): the rows of worked cases."""

from types import SimpleNamespace

import numpy as np
import pytest

from analysis.helicopter.dimensional import FORCE_ROWS, Inertia
from analysis.helicopter.linmodel import linearize_trim
from analysis.helicopter.linstudies import rank_tests, small_perturbation
from analysis.helicopter.trim import level_flight, trim
from analysis.helicopter.xcell import Helicopter
from analysis.present.lintables import (DEFAULT_STEP_COLUMNS, INERTIA_COLUMNS, PBH_COLUMNS, PERTURBATION_COLUMNS,
                                        RANK_COLUMNS, STEP_COLUMNS, TURN_MODE_COLUMNS, default_step_rows,
                                        derivative_columns, derivative_rows, inertia_rows, step_rows, turn_mode_rows)


def test_default_step_rows_beside_the_balance_rules():
    eps = np.finfo(float).eps
    defaults = {"forward": {"rel_step": 1e-8, "abs_step": 1e-8}, "central": {"rel_step": 1e-5, "abs_step": 1e-6}}
    rows = default_step_rows(defaults, eps)
    assert [r[0] for r in rows] == ["forward", "central"] and all(len(r) == len(DEFAULT_STEP_COLUMNS) for r in rows)
    assert rows[0][1:4] == [1e-8, 1e-8, "ε^(1/2)"] and rows[0][4] == eps ** 0.5
    assert rows[1][3] == "ε^(1/3)" and rows[1][4] == pytest.approx(6.06e-6, rel=1e-3)


def test_step_rows_per_condition_and_scheme():
    class Study:
        n_evals = {"forward": 13, "central": 24}

        def best(self, sch):
            return (1e-8, 1e-7) if sch == "forward" else (1e-5, 1e-10)

        def error_at(self, sch, s):
            return s * 10

    rows = step_rows({0.0: Study(), 10.0: Study()}, {"forward": {"rel_step": 1e-8}, "central": {"rel_step": 1e-5}})
    assert len(rows) == 4 and all(len(r) == len(STEP_COLUMNS) for r in rows)
    assert rows[0] == ["V = 0 m/s", "forward", 13, 1e-8, 1e-7, 1e-7]
    assert rows[3] == ["V = 10 m/s", "central", 24, 1e-5, 1e-10, 1e-4]


def test_inertia_rows_with_the_drive_train():
    I = Inertia(8.0, 0.2, 0.3, 0.45, 0.05)
    rows = inertia_rows(I, 0.4, 0.05)
    assert all(len(r) == len(INERTIA_COLUMNS) for r in rows)
    named = {r[0]: r[1] for r in rows}
    assert named["Izz (airframe)"] + named["I_rot (drive train)"] == pytest.approx(named["Izz + I_rot (8-state model)"])
    assert named["Γ = Ixx Izz − Ixz²"] == pytest.approx(0.2 * 0.45 - 0.05 ** 2)
    assert named["m"] == 8.0 and rows[-1][2] == "kg² m⁴"


def test_derivative_rows_leave_out_kinematic_rows_and_zeros():
    class D(dict):
        def names(self):
            return [("Xu", 0, 0, False), ("Xq", 0, 2, False), ("th_u", 3, 0, False), ("Ztc", 1, 0, True)]

        def unit(self, name):
            return {"Xu": "N s/m", "Xq": "N s/rad", "Ztc": "N/rad"}[name]

    ders = {0.0: D(Xu=-0.1, Xq=0.0, th_u=1.0, Ztc=-50.0), 10.0: D(Xu=-0.3, Xq=0.0, th_u=1.0, Ztc=-55.0)}
    assert FORCE_ROWS[3] is None                          # row theta' is kinematic
    rows = derivative_rows(ders, FORCE_ROWS)
    assert rows == [["Xu", "N s/m", -0.1, -0.3], ["Ztc", "N/rad", -50.0, -55.0]]
    assert derivative_columns([0.0, 10.0]) == ["derivative", "unit", "V = 0 m/s", "V = 10 m/s"]


def test_turn_mode_rows_pair_level_and_turn():
    def mode(name, lam, wn, zeta, dom=("u",)):
        return SimpleNamespace(name=name, eigenvalue=lam, wn=wn, zeta=zeta, dominant=lambda: list(dom))

    level = [mode("phugoid", -0.1 + 0.5j, 0.51, 0.2), mode("spiral", -0.05, 0.05, 1.0)]
    turn = {0: mode("phugoid", -0.2 + 0.6j, 0.63, 0.3, ("u", "phi")), 1: mode("heave", -0.04, 0.04, 1.0)}
    rows = turn_mode_rows(level, turn)
    assert all(len(r) == len(TURN_MODE_COLUMNS) for r in rows)
    assert rows[0] == ["phugoid", "phugoid", -0.1 + 0.5j, -0.2 + 0.6j, 0.51, 0.63, 0.2, 0.3, "u, phi"]
    assert rows[1][:2] == ["spiral", "heave"]


def test_perturbation_rank_and_pbh_headers_match_the_rows_of_their_records():
    heli = Helicopter()
    lin = linearize_trim(trim(level_flight(10.0), heli), heli)
    pr = small_perturbation(heli.rigid_body_f, lin, np.linspace(-1, 1, 12), (1e-2, 5e-3))
    assert all(len(row) == len(PERTURBATION_COLUMNS) for row in pr.rows())
    rt = rank_tests(lin, {"rate gyros (p, q, r)": ("p", "q", "r")})
    assert all(len(row) == len(RANK_COLUMNS) for row in rt.rows())
    assert all(len(row) == len(PBH_COLUMNS) for row in rt.pbh_rows("rate gyros (p, q, r)"))
    assert PERTURBATION_COLUMNS[0] == RANK_COLUMNS[0] == PBH_COLUMNS[0] == "V [m/s]"
