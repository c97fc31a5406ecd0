"""The gravity and kinematic terms of eqs. (3.10)-(3.13), written once: their entries, forms, values and slopes.

In straight flight (no trim rates) the rigid-body equations put ten entries in the state matrix that depend only on
the trim attitudes and gravity: five gravity terms in the force rows (u, v, w against theta and phi) and five
kinematic terms in the Euler-angle rows (theta, phi against p, q, r). The sanity check
(:func:`analysis.helicopter.sanity.expected_terms`) compares them with a model's entries; the review's trim fit
(:mod:`analysis.review.trimfit`) solves them for theta0, phi0 and g. Both take them from here, for one trim or for
many at once (every argument may be an array; the values broadcast).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.3: the general
   forms of the state-matrix entries, eqs. (3.10)-(3.13).
"""

from __future__ import annotations

import numpy as np

__all__ = ["STRAIGHT_TERMS", "EULER_KINEMATICS", "EULER_COEFFICIENTS", "straight_terms", "straight_jacobian"]

#: The gravity and kinematic entries of eqs. (3.10)-(3.13) in straight flight, in order:
#: ``(row, column, kind, printed form)`` with the state names of eq. (3.8).
STRAIGHT_TERMS = (
    ("u", "theta", "gravity", "-g cos(theta0)"),
    ("w", "theta", "gravity", "-g cos(phi0) sin(theta0)"),
    ("w", "phi", "gravity", "-g sin(phi0) cos(theta0)"),
    ("v", "theta", "gravity", "-g sin(phi0) sin(theta0)"),
    ("v", "phi", "gravity", "g cos(phi0) cos(theta0)"),
    ("theta", "q", "kinematic", "cos(phi0)"),
    ("theta", "r", "kinematic", "-sin(phi0)"),
    ("phi", "p", "kinematic", "1"),
    ("phi", "q", "kinematic", "sin(phi0) tan(theta0)"),
    ("phi", "r", "kinematic", "cos(phi0) tan(theta0)"),
)


#: The body-axis Euler-angle kinematics behind the kinematic rows of eqs. (3.12)-(3.13), per attitude state: the
#: equation and the states it contains. Linearized about any trim, the row of A of that attitude has entries in
#: these columns only; the attitude columns carry the trim rates alone (zero in straight flight, where the row is
#: that of eqs. (3.10)-(3.13)). psi is not a state of eq. (3.8); its row is checked when a model carries it.
EULER_KINEMATICS = {
    "theta": ("theta' = q cos(phi) - r sin(phi)", ("q", "r", "phi")),
    "phi": ("phi' = p + (q sin(phi) + r cos(phi)) tan(theta)", ("p", "q", "r", "theta", "phi")),
    "psi": ("psi' = (q sin(phi) + r cos(phi)) / cos(theta)", ("q", "r", "theta", "phi")),
}
#: Kinematic coefficients the Euler-angle equations bound whatever the trim: ``(row, col) -> (kind, form)``,
#: ``kind`` ``"unit"`` for a cosine or sine (magnitude at most 1; the theta row's two lie on the unit circle,
#: cos^2 + sin^2 = 1) and ``"one"`` for the constant 1.
EULER_COEFFICIENTS = {
    ("theta", "q"): ("unit", "cos(phi0)"),
    ("theta", "r"): ("unit", "-sin(phi0)"),
    ("phi", "p"): ("one", "1"),
}

def straight_terms(theta0, phi0, g) -> tuple:
    """Values of the ten terms of :data:`STRAIGHT_TERMS`, eqs. (3.10)-(3.13).

    Parameters
    ----------
    theta0, phi0 : float or ndarray
        Trim pitch and roll attitudes [rad].
    g : float or ndarray
        Acceleration of gravity [length/s^2 of the model].

    Returns
    -------
    tuple
        Ten values (floats, or arrays of the arguments' broadcast shape) in the order of :data:`STRAIGHT_TERMS`:
        the gravity terms [length/s^2/rad], the kinematic terms [-]; (phi, p) is the constant 1.
    """
    ct, st, cp, sp = np.cos(theta0), np.sin(theta0), np.cos(phi0), np.sin(phi0)
    tt = st / ct
    return (-g * ct, -g * cp * st, -g * sp * ct, -g * sp * st, g * cp * ct, cp, -sp, 1.0, sp * tt, cp * tt)


def straight_jacobian(theta0, phi0, g) -> tuple:
    """Slopes of the ten terms of :data:`STRAIGHT_TERMS` with respect to ``(theta0, phi0, g)``.

    Parameters
    ----------
    theta0, phi0 : float or ndarray
        Trim pitch and roll attitudes [rad].
    g : float or ndarray
        Acceleration of gravity [length/s^2 of the model].

    Returns
    -------
    tuple
        Ten triples ``(d/dtheta0, d/dphi0, d/dg)`` in the order of :data:`STRAIGHT_TERMS` [unit of the term per
        rad, per rad, per length/s^2]; a constant slope is the float 0.0 or 1.0.
    """
    ct, st, cp, sp = np.cos(theta0), np.sin(theta0), np.cos(phi0), np.sin(phi0)
    tt, sec2 = st / ct, 1.0 / ct ** 2
    return ((g * st, 0.0, -ct), (-g * cp * ct, g * sp * st, -cp * st), (g * sp * st, -g * cp * ct, -sp * ct),
            (-g * sp * ct, -g * cp * st, -sp * st), (-g * cp * st, -g * sp * ct, cp * ct), (0.0, -sp, 0.0),
            (0.0, -cp, 0.0), (0.0, 0.0, 0.0), (sp * sec2, cp * tt, 0.0), (cp * sec2, -sp * tt, 0.0))
