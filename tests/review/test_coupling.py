"""The coupling of the longitudinal and lateral blocks (analysis.review.sections.coupling): rows by root order."""

import numpy as np

from analysis.review.sections.coupling import Coupling, coupling


def test_rows_go_by_the_coupled_roots_real_part():
    cpl = Coupling(coupled=np.array([-1.0 + 0j, -3.0 + 0j, -2.0 + 0j]), decoupled=np.array([-1.5, -3.0, -2.0]),
                   shift=np.array([0.5, 0.0, 0.0]))
    assert list(cpl.order()) == [1, 2, 0]
    assert cpl.rows() == [[-3.0, -3.0, 0.0], [-2.0, -2.0, 0.0], [-1.0, -1.5, 0.5]]


def test_decoupled_model_keeps_its_roots():
    A = np.diag([-1.0, -2.0, -3.0, -4.0])
    cpl = coupling(A, ["u", "w", "v", "p"], steps=11)
    rows = cpl.rows()
    assert [r[0].real for r in rows] == [-4.0, -3.0, -2.0, -1.0] and cpl.max_shift == 0.0
