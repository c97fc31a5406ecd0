"""Rows of the set chapter's tables (analysis.present.settables)."""

from types import SimpleNamespace as NS

import math

from analysis.present.settables import cell_value, entry_unit, margin_row, requirement_margins


def test_cell_value_keeps_numbers_and_escapes_text():
    assert cell_value(1.5) == 1.5 and str(cell_value("<b>")) == "&lt;b&gt;" and str(cell_value(True)) == "True"


def test_entry_unit():
    units = {"u": "m/s", "q": "rad/s", "w": "m/s"}
    assert entry_unit(units, "u", "w") == "1/s" and entry_unit(units, "q", "u") == "(rad/s)/s per m/s"


def test_margins_keep_each_members_smallest_and_the_binding_member():
    row = lambda v, m, mode: NS(requirement="r1", citation="c", quantity="sigma", unit="1/s", verdict=v, margin=m,
                                mode=mode)
    members = [NS(label="m0", speed=0.0), NS(label="m1", speed=5.0)]
    comps = [NS(rows=[row("meets", 0.3, "heave"), row("meets", 0.1, "roll")]),
             NS(rows=[row("does not meet", -0.2, "phugoid"), row("not applicable", math.nan, "")])]
    e = requirement_margins(members, comps)["r1"]
    assert e["margin"] == {"m0": (0.1, True, "roll"), "m1": (-0.2, False, "phugoid")}
    assert e["verdicts"] == {"meets": 2, "does not meet": 1, "not applicable": 1}
    r = margin_row("r1", e, {"m0": 0.0, "m1": 5.0})
    assert r[2:5] == [2, 1, 1] and r[5] == -0.2 and r[6] == 5.0 and str(r[7]) == "phugoid"


def test_set_tables_have_their_columns_escape_user_text_and_say_none():
    from analysis.present.settables import (MARGIN_COLUMNS, MEMBER_COLUMNS, MEMBER_FAIL_COLUMNS, OUTLIER_COLUMNS,
                                            SIGN_CHANGE_COLUMNS, TRACK_COLUMNS, TREND_TEST_COLUMNS, local_name,
                                            margin_rows, member_fail_rows, member_rows, outlier_rows,
                                            sign_change_rows, track_rows, trend_test_rows)

    check = NS(id="member_a.sanity.u.theta", verdict="fail", quantity="<q>", computed=1.0, implied=None,
               published=2.0, tolerance="0.1", entries=[("u", "theta")], error_class=None)
    log = NS(checks=[check], counts=lambda: {"pass": 3, "erratum": 0, "fail": 1})
    member = NS(label="a<b", condition={"as_given": {"speed": (20, "kt")}}, speed=10.3, model=NS(n_states=8))
    assert local_name(check) == "sanity.u.theta"
    (row,) = member_rows([member], [log], {id(check): "x-1"})
    assert len(row) == len(MEMBER_COLUMNS) and str(row[0]) == "a&lt;b" and row[1] == "20 kt"
    assert str(row[-1]) == '<a href="#x-1">sanity.u.theta</a>' and row[4:7] == [3, 0, 1]
    (frow,) = member_fail_rows([(member, check)])
    assert len(frow) == len(MEMBER_FAIL_COLUMNS) and frow[5] == 2.0 and str(frow[7]) == "du/dtheta"
    assert member_fail_rows([]) == [["none"] + [""] * (len(MEMBER_FAIL_COLUMNS) - 1)]
    for rows, cols in ((outlier_rows([]), OUTLIER_COLUMNS), (sign_change_rows([]), SIGN_CHANGE_COLUMNS),
                       (margin_rows({}, {}), MARGIN_COLUMNS)):
        assert rows == [["none"] + [""] * (len(cols) - 1)]
    (t,) = trend_test_rows([NS(condition={}, members=[1, 2], test="jump", reason="few")])
    assert len(t) == len(TREND_TEST_COLUMNS) and str(t[0]) == "speed only" and t[1] == 2
    (k,) = track_rows([NS(name="phugoid", renamed=True, names=["a", None, "b", "b"], values=[1, None, 2, 3])])
    assert len(k) == len(TRACK_COLUMNS) and str(k[2]) == "a → b" and k[3] == 3 and k[1] == "yes"
    (o,) = outlier_rows([NS(member="m", entry=("q", "u"), value=1.0, expected=2.0, allowance=0.1, ratio=10.0,
                            error_class=None, test="loo")])
    assert len(o) == len(OUTLIER_COLUMNS) and o[1] == "(q,u)" and str(o[6]) == "–"
