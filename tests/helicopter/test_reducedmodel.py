"""The reduced longitudinal model (analysis.helicopter.reducedmodel): eq. (3.27) is eq. (3.26)'s polynomial."""

import numpy as np
import pytest

from analysis.helicopter.reducedmodel import characteristic_coefficients


@pytest.mark.parametrize("Xu, Xq, Mu, Mq, g", [(-0.05, 0.3, 0.02, -1.2, 32.17), (-0.2, -1.0, -0.01, -3.0, 9.81)])
def test_eq_3_27_is_the_characteristic_polynomial_of_eq_3_26(Xu, Xq, Mu, Mq, g):
    A = np.array([[Xu, Xq, -g], [Mu, Mq, 0.0], [0.0, 1.0, 0.0]])
    c = characteristic_coefficients(Xu, Xq, Mu, Mq, g)
    assert c[0] == 1.0 and c.shape == (4,)
    np.testing.assert_allclose(c, np.poly(A), rtol=1e-12, atol=1e-14)
    assert c[3] == Mu * g                  # the constant: speed stability times gravity
