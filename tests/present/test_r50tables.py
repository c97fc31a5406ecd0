"""The R50 hover chapter's tables (analysis.present.r50tables): rows by name, in the headers' order."""

from types import SimpleNamespace

import numpy as np

from analysis.present.r50tables import (DAMPING_COLUMNS, ELASTICITY_COLUMNS, POLYNOMIAL_COLUMNS, damping_rows,
                                        elasticity_rows, polynomial_rows)


def test_elasticity_rows_name_the_entry_one_based():
    A = np.array([[1.0, 2.0], [3.0, 4.0]])
    rows = elasticity_rows(A, {"Xw": (0, 1), "Zu": (1, 0)}, {"Xw": 0.1, "Zu": 0.2}, ["Zu"])
    assert rows == [["Xw", "(1,2)", 2.0, 0.1, ""], ["Zu", "(2,1)", 3.0, 0.2, "weak (text)"]]
    assert len(rows[0]) == len(ELASTICITY_COLUMNS)


def test_polynomial_rows_drop_the_leading_coefficient():
    rows = polynomial_rows({"a": np.array([1.0, 2.0, 3.0, 4.0]), "b": [1.0, 5.0, 6.0, 7.0]})
    assert rows == [["a", 2.0, 3.0, 4.0], ["b", 5.0, 6.0, 7.0]] and len(rows[0]) == len(POLYNOMIAL_COLUMNS)


def test_damping_rows_take_the_named_modes():
    def case(ph, pitch):
        return {"phugoid": SimpleNamespace(eigenvalue=ph, zeta=-0.1), "pitch": SimpleNamespace(eigenvalue=pitch)}

    rows = damping_rows([0.5, 2.0], [case(0.1 + 1j, -2.0 + 0j), case(-0.1 + 1j, -4.0 + 0j)], -2.0, "phugoid")
    assert rows == [["0.5 × Mq", -1.0, 0.1 + 1j, -0.1, -2.0], ["2 × Mq", -4.0, -0.1 + 1j, -0.1, -4.0]]
    assert len(rows[0]) == len(DAMPING_COLUMNS)
