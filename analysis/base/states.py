"""State names of the rigid-body equations (eq. 3.8) and the entries of A that carry the trim (eqs. 3.10-3.13).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.3: the state
   vector of eq. (3.8), its partition in eq. (3.9) and the general forms of A, eqs. (3.10)-(3.13).
"""

from __future__ import annotations

from typing import Sequence

__all__ = ["RIGID_BODY_STATES", "LONGITUDINAL", "LATERAL", "GRAVITY_ENTRIES", "KINEMATIC_ENTRIES",
           "VELOCITY_ENTRIES", "TRIM_TERM_ENTRIES", "rigid_and_extra"]

#: Rigid-body states of eq. (3.8), in the book's order; a model file's states are recognised by these names in
#: any order.
RIGID_BODY_STATES = ("u", "w", "q", "theta", "v", "p", "r", "phi")
#: Longitudinal and lateral states (the partition of eq. 3.9).
LONGITUDINAL = ("u", "w", "q", "theta")
LATERAL = ("v", "p", "r", "phi")
#: Gravity entries of eqs. (3.10)-(3.13) (row, column) that carry theta0, phi0 and g.
GRAVITY_ENTRIES = (("u", "theta"), ("w", "theta"), ("w", "phi"), ("v", "theta"), ("v", "phi"))
#: Kinematic entries that carry theta0 and phi0 ((phi, p) = 1 carries nothing and is left out of the fit).
KINEMATIC_ENTRIES = (("theta", "q"), ("theta", "r"), ("phi", "q"), ("phi", "r"))
#: Velocity entries and the trim velocity each carries, with its sign (eqs. 3.10-3.13): (u, q) = Xq/m - W0 ...
VELOCITY_ENTRIES = {("u", "q"): ("W0", -1.0), ("u", "r"): ("V0", 1.0), ("w", "q"): ("U0", 1.0),
                    ("w", "p"): ("V0", -1.0), ("v", "p"): ("W0", 1.0), ("v", "r"): ("U0", -1.0)}
#: Every trim-term entry a model file may publish: the gravity entries, the kinematic entries with (phi, p), and
#: the velocity entries last (a file whose convention excludes velocity terms may not publish those).
TRIM_TERM_ENTRIES = (GRAVITY_ENTRIES + (("theta", "q"), ("theta", "r"), ("phi", "p"), ("phi", "q"), ("phi", "r"))
                     + tuple(VELOCITY_ENTRIES))


def rigid_and_extra(states: Sequence[str]) -> tuple[list, list]:
    """The rigid-body states of eq. (3.8) present and the other (extra) states.

    Parameters
    ----------
    states : sequence of str
        State names of a model, in its order.

    Returns
    -------
    rigid, extra : list of str
        The names of :data:`RIGID_BODY_STATES` present, in the model's order, and the others.
    """
    rigid = [s for s in states if s in RIGID_BODY_STATES]
    return rigid, [s for s in states if s not in RIGID_BODY_STATES]
