"""Trim results as table records (analysis.present.trimtables): named columns, the problem, hover and Table 3.1."""

import math

import pytest

from analysis.helicopter.trim import TABLE_3_1, climb_descent, level_flight, table_3_1_published, trim
from analysis.helicopter.xcell import Helicopter
from analysis.present.trimtables import (CLIMB_QUANTITIES, CONVERGENCE_COLUMNS, EDGE_COLUMNS, HOVER_COLUMNS,
                                         LATERAL_QUANTITIES, LONGITUDINAL_QUANTITIES, METHOD_COLUMNS, PROBLEM_COLUMNS,
                                         QUANTITIES, TABLE31_COLUMNS, VARIANT_COLUMNS, edge_rows, hover_rows,
                                         method_rows, problem_rows, table31_rows, trim_columns, trim_rows, variant_rows)


@pytest.fixture(scope="module")
def heli():
    return Helicopter()


@pytest.fixture(scope="module")
def hover(heli):
    return trim(level_flight(0.0), heli)


def test_trim_rows_take_named_quantities_in_their_units(heli, hover):
    climb = trim(climb_descent(10.0, hover.values["theta_c"] + 0.01), heli)
    names = ("theta_c", "gamma_v", "climb_rate", "P_req", "beta")
    (row,) = trim_rows([climb], names)
    assert trim_columns(names) == ["θc [deg]", "γv [deg]", "V_c [m/s]", "P [W]", "β [deg]", *CONVERGENCE_COLUMNS]
    assert row[0] == climb.value("theta_c") * (180 / math.pi)
    assert row[1] == pytest.approx(math.degrees(climb.gamma_v))
    assert row[2] == climb.climb_rate > 0 and row[3] == climb.outputs["P_req"]
    assert row[-2:] == [climb.iterations, climb.residual_norm]
    assert all(h.endswith("]") for h, _ in QUANTITIES.values())          # every header carries its unit
    with pytest.raises(KeyError):
        trim_rows([climb], ["not a quantity"])


def test_problem_rows_mark_the_model_closure(heli):
    rows = problem_rows(level_flight(0.0), heli)
    assert all(len(r) == len(PROBLEM_COLUMNS) for r in rows)
    assert [r[0] for r in rows[-3:]] == ["a1", "b1", "omega_i"] and {r[1] for r in rows[-3:]} == {"model closure"}
    assert {r[1] for r in rows[:-3]} == {"Table 3.1"} and len(rows) == 9


def test_hover_rows_are_the_trim_in_degrees_and_its_outputs(hover):
    rows = {r[0]: r for r in hover_rows(hover)}
    assert all(len(r) == len(HOVER_COLUMNS) for r in rows.values())
    assert rows["theta_c"][1:] == [hover.values["theta_c"] * (180 / math.pi), "deg"]
    assert rows["main rotor thrust T"][1:] == [hover.outputs["T_mr"], "N"]


def test_method_rows_measure_the_order_of_newton_and_chord(heli, hover):
    chord = trim(level_flight(0.0), heli, method="chord")
    broy = trim(level_flight(0.0), heli, method="broyden")
    rows = method_rows(hover, chord, broy, hover)
    assert [r[0] for r in rows] == ["Newton", "chord", "Broyden", "scipy root (hybr)"]
    assert all(len(r) == len(METHOD_COLUMNS) for r in rows)
    assert rows[0][3] > 1.6 and abs(rows[1][3] - 1) < 0.15 and math.isnan(rows[2][3])


def test_table31_rows_differ_only_where_explained(heli):
    rows = table31_rows(heli, {"lateral": "why"})
    assert [r.key for r in rows] == list(TABLE_3_1)
    assert all(len(r.row()) == len(TABLE31_COLUMNS) for r in rows)
    differing = {r.key: r for r in rows if r.differ}
    assert list(differing) == ["lateral"]
    lat = differing["lateral"]
    assert lat.row()[-1] == "γv, γh: why" and lat.to_record()["differ"] == ["gamma_v", "gamma_h"]
    assert table31_rows(heli, {})[-1].row()[-1].endswith(": unexplained")
    assert all(r.row()[-1] == "none" for r in rows if r.key != "lateral")


def test_turn_and_bank_rows_have_their_columns_and_the_level_turn_relations(heli):
    from analysis.helicopter.trim import coordinated_turn, coordinated_turn_bank, turn_force
    from analysis.present.trimtables import BANK_COLUMNS, TURN_COLUMNS, bank_rows, turn_rows

    ref = trim(level_flight(10.0), heli)
    g, phi0 = heli.params.g, ref.values["phi"]
    turn = trim(coordinated_turn(10.0, 0.2), heli, x0=ref)
    (row,) = turn_rows([turn], [turn_force(turn, heli)], phi0, g)
    assert len(row) == len(TURN_COLUMNS) and row[0] == 0.2
    assert row[3] == pytest.approx(math.degrees(math.atan(2.0 / g))) and row[4] == pytest.approx(row[5], rel=1e-7)
    bank = trim(coordinated_turn_bank(10.0, phi0 + 0.1), heli, x0=ref)
    (brow,) = bank_rows([bank], [bank.turn_rate], [0.1], [1.0], phi0, g)
    assert len(brow) == len(BANK_COLUMNS) and brow[0] == pytest.approx(math.degrees(0.1))
    assert brow[3] == pytest.approx(g * math.tan(0.1) / 10.0)


def test_autorotation_rows_name_their_columns(heli):
    from analysis.helicopter.trim import autorotation, autorotation_state
    from analysis.present.trimtables import (AUTOROTATION_COLUMNS, FREE_ROTOR_COLUMNS, autorotation_rows,
                                             free_rotor_rows)

    r = trim(autorotation(15.0), heli, x0=trim(level_flight(15.0), heli).values)
    a = autorotation_state(r, heli.params)
    (row,) = autorotation_rows([a], [1.5])
    assert len(row) == len(AUTOROTATION_COLUMNS) and row[0] == 15.0 and row[4] == 1.5 and row[9] == a.wake["state"]
    (frow,) = free_rotor_rows([a])
    assert len(frow) == len(FREE_ROTOR_COLUMNS) and frow[2] == pytest.approx(a.Omega * 60 / (2 * math.pi))


def test_edge_rows_pick_the_columns_by_name():
    rec = {c: i for i, c in enumerate(reversed(EDGE_COLUMNS))}
    (row,) = edge_rows([rec])
    assert row == [rec[c] for c in EDGE_COLUMNS] and row[0] == len(EDGE_COLUMNS) - 1
    assert edge_rows([rec], ["P_req [W]", "V [kt]"]) == [[rec["P_req [W]"], rec["V [kt]"]]]


def test_variant_rows_have_the_variant_columns(heli):
    for key in ("autorotation_free_rotor", "turn_bank"):
        rows = variant_rows(key, heli, table_3_1_published())
        assert len(rows) == 2 and all(len(r) == len(VARIANT_COLUMNS) for r in rows)
        assert rows[0][0].endswith("(Table 3.1)") and rows[1][0].endswith("(variant)")


def test_row_tables_name_known_quantities_and_their_headers(heli, hover):
    for names in (CLIMB_QUANTITIES, LONGITUDINAL_QUANTITIES, LATERAL_QUANTITIES):
        assert set(names) <= set(QUANTITIES)
        cols = trim_columns(names)
        assert cols[:len(names)] == [QUANTITIES[n][0] for n in names]
        assert cols[len(names):] == list(CONVERGENCE_COLUMNS)
    assert CLIMB_QUANTITIES[:2] == ("theta_c", "gamma_v") and LONGITUDINAL_QUANTITIES[0] == "V"
    assert LATERAL_QUANTITIES[0] == "gamma_h"
