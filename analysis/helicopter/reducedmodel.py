"""The longitudinal model without heave, eq. (3.26): its characteristic polynomial from the derivatives, eq. (3.27)."""

from __future__ import annotations

import numpy as np

__all__ = ["characteristic_coefficients"]


def characteristic_coefficients(Xu: float, Xq: float, Mu: float, Mq: float, g: float) -> np.ndarray:
    """Coefficients of the characteristic polynomial of the reduced longitudinal model in ``[u, q, theta]``, eq. (3.27).

    ``s^3 - (Xu/m + Mq/Iyy) s^2 + (Xu/m Mq/Iyy - Mu/Iyy Xq/m) s + Mu/Iyy g = 0`` for
    ``A = [[Xu/m, Xq/m, -g], [Mu/Iyy, Mq/Iyy, 0], [0, 1, 0]]``, eq. (3.26).

    Parameters
    ----------
    Xu, Xq : float
        Normalised drag damping ``X_u/m`` [1/s] and ``X_q/m`` [ft/(s rad)].
    Mu, Mq : float
        Normalised speed stability ``M_u/I_yy`` [rad/(ft s)] and pitch damping ``M_q/I_yy`` [1/s].
    g : float
        Gravity [ft/s²] (the matrix's own: minus its entry (1,3)).

    Returns
    -------
    ndarray, shape (4,)
        ``[1, c2, c1, c0]``, highest power first (as ``numpy.poly``) [1, 1/s, 1/s², 1/s³].
    """
    return np.array([1.0, -(Xu + Mq), Xu * Mq - Mu * Xq, Mu * g])
