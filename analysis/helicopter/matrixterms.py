"""Where the gravity, kinematic and velocity terms of eqs. (3.10)-(3.13) sit in a state matrix; their printed forms."""

from __future__ import annotations

from typing import Mapping

import numpy as np

from analysis.helicopter.sanity import expected_terms, rigid_body_rates
from analysis.numerics.linearize import jacobian

__all__ = ["PRINTED_FORMS", "term_mask", "kinematic_structure", "printed_forms_deviation", "rigid_body_jacobian"]

#: The printed general forms of eqs. (3.10)-(3.13) at the gravity, kinematic and velocity positions, as transcribed
#: from the source: ``(row, column) -> f(theta0, phi0, U0, V0, W0, g)`` [unit of the entry].
PRINTED_FORMS = {
    ("u", "theta"): lambda th, ph, U, Vv, W, g: -g * np.cos(th),
    ("w", "phi"): lambda th, ph, U, Vv, W, g: -g * np.sin(ph) * np.cos(th),
    ("v", "theta"): lambda th, ph, U, Vv, W, g: -g * np.sin(ph) * np.sin(th),
    ("v", "phi"): lambda th, ph, U, Vv, W, g: g * np.cos(ph) * np.cos(th),
    ("theta", "q"): lambda th, ph, U, Vv, W, g: np.cos(ph),
    ("theta", "r"): lambda th, ph, U, Vv, W, g: -np.sin(ph),
    ("phi", "p"): lambda th, ph, U, Vv, W, g: 1.0,
    ("phi", "q"): lambda th, ph, U, Vv, W, g: np.sin(ph) * np.tan(th),
    ("phi", "r"): lambda th, ph, U, Vv, W, g: np.cos(ph) * np.tan(th),
    ("u", "q"): lambda th, ph, U, Vv, W, g: -W,
    ("u", "r"): lambda th, ph, U, Vv, W, g: Vv,
    ("w", "p"): lambda th, ph, U, Vv, W, g: -Vv,
    ("v", "p"): lambda th, ph, U, Vv, W, g: W,
    ("v", "r"): lambda th, ph, U, Vv, W, g: -U,
}


def term_mask(model, index: Mapping[str, int], *, turn: bool = False) -> np.ndarray:
    """Which entries of an 8x8 state matrix hold a gravity, kinematic or velocity term (and rate terms in a turn).

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        A linear model with its trim (``theta0``, ``phi0`` [rad], ``U0``, ``V0``, ``W0`` [m/s], ``g`` [m/s^2]; for
        ``turn``, ``inertia`` and ``rates()`` [rad/s]).
    index : mapping
        State name -> row/column of the matrix [-].
    turn : bool
        Include the kinematic and rate terms of a trim with angular rates (the inertia-coupling terms with the
        model's inertia).

    Returns
    -------
    numpy.ndarray
        Boolean 8x8 mask, True where a term sits.
    """
    extra = dict(inertia=model.inertia.moments(), **model.rates()) if turn else {}
    terms = expected_terms(model.theta0, model.phi0, model.U0, model.V0, model.W0, model.g, include_zeros=False,
                           **extra)
    M = np.zeros((8, 8), bool)
    for (r, c) in terms:
        M[index[r], index[c]] = True
    return M


def kinematic_structure(M, index: Mapping[str, int], atol: float) -> bool:
    """Whether rows theta' and phi' of a state matrix have the structure every kinematic row must have.

    Zeros in the velocity columns ``u``, ``w``, ``v`` and ``d(phi')/dp = 1`` (eqs. 3.10-3.13), each within ``atol``.

    Parameters
    ----------
    M : array_like
        8x8 state matrix [unit of each entry].
    index : mapping
        State name -> row/column [-].
    atol : float
        Accuracy of the printed entries (e.g. half a unit in the fourth decimal) [unit of the entries].

    Returns
    -------
    bool
        True if the structure holds.
    """
    cols = [index["u"], index["w"], index["v"]]
    zeros = all(abs(M[index[r], c]) <= atol for r in ("theta", "phi") for c in cols)
    return bool(zeros and abs(M[index["phi"], index["p"]] - 1.0) <= atol)


def printed_forms_deviation(rng: np.random.Generator, n: int = 20) -> float:
    """Largest difference between :data:`PRINTED_FORMS` and :func:`analysis.helicopter.sanity.expected_terms` at random trims.

    Each trim draws theta0 in [-0.5, 0.5] rad, phi0 in [-0.8, 0.8] rad, U0 in [0, 150], V0 in [-10, 10], W0 in
    [-20, 20] [ft/s] and g in [31, 33] [ft/s^2], in that order.

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the random trims.
    n : int
        Number of trims [-].

    Returns
    -------
    float
        The largest absolute difference over all positions and trims [unit of the entry].
    """
    worst = 0.0
    for _ in range(n):
        trim = (rng.uniform(-0.5, 0.5), rng.uniform(-0.8, 0.8), rng.uniform(0, 150), rng.uniform(-10, 10),
                rng.uniform(-20, 20), rng.uniform(31, 33))
        t = expected_terms(*trim[:2], trim[2], trim[3], trim[4], trim[5])
        worst = max(worst, max(abs(f(*trim) - t[k].value) for k, f in PRINTED_FORMS.items()))
    return worst


def rigid_body_jacobian(x_trim, g: float, inertia: tuple = (1.0, 3.0, 3.5, 0.1)) -> np.ndarray:
    """Central-difference Jacobian of the rigid-body equations without aerodynamics at a trim.

    Parameters
    ----------
    x_trim : array_like
        The eq. (3.8) states ``u, w, q, theta, v, p, r, phi`` [ft/s, rad/s, rad].
    g : float
        Acceleration of gravity [ft/s^2].
    inertia : tuple
        ``(Ixx, Iyy, Izz, Ixz)`` [slug ft^2]; at a trim without rotation any values give the same Jacobian.

    Returns
    -------
    numpy.ndarray
        The 8x8 Jacobian [unit of each entry].
    """
    def f(x):
        return rigid_body_rates(x, g, inertia=inertia)
    J, _ = jacobian(f, np.asarray(x_trim))
    return J
