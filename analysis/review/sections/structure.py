"""Section 1 of a review: the matrix's shape, the state names and units, the rigid-body and extra states."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.states import LATERAL, LONGITUDINAL, rigid_and_extra
from analysis.base.units import UNIT_SYSTEMS
from analysis.io import LinearModel

__all__ = ["Structure", "review_structure"]


@dataclass
class Structure:
    """States of a model sorted into rigid-body (eq. 3.8, by name) and extra states.

    Attributes
    ----------
    n : int
        Number of states.
    rigid, extra : list of str
        Rigid-body states in the file's order, and the others.
    longitudinal, lateral : list of str
        Rigid-body states of each side of eq. (3.9) present.
    units : str
        The unit system, ``ft-slug`` or ``SI``.
    velocity, accel : str
        Velocity and acceleration units of the unit system.
    """

    n: int
    rigid: list
    extra: list
    longitudinal: list
    lateral: list
    units: str
    velocity: str
    accel: str

    def rows(self, model) -> list[list]:
        """Table rows: each state with its unit and kind.

        Parameters
        ----------
        model : LinearModel
            The model the structure was found for.

        Returns
        -------
        list of list
            ``[state, unit, "rigid body (eq. 3.8)" or "extra"]`` per state, in the model's order.
        """
        return [[s, u, "rigid body (eq. 3.8)" if s in self.rigid else "extra"]
                for s, u in zip(model.states, model.state_units)]


def review_structure(model: LinearModel, log: CheckLog | None = None) -> Structure:
    """Sort the states; check that the attitude states have their rates (the kinematic rows need them).

    Parameters
    ----------
    model : LinearModel
        The model reviewed.
    log : CheckLog, optional
        Where the two structure checks go (none without it).

    Returns
    -------
    Structure
        The rigid-body and extra states, each side of eq. (3.9), and the unit system's units.
    """
    rigid, extra = rigid_and_extra(model.states)
    sys = UNIT_SYSTEMS[model.units]
    st = Structure(n=model.n_states, rigid=rigid, extra=extra, longitudinal=[s for s in rigid if s in LONGITUDINAL],
                   lateral=[s for s in rigid if s in LATERAL], units=model.units, velocity=sys["velocity"],
                   accel=sys["accel"])
    if log is not None:
        ok = bool(np.all(np.isfinite(model.A))) and model.A.shape == (st.n, st.n)
        log.property("structure.A", f"state matrix: {st.n} x {st.n}, finite entries", f"{model.A.shape}", ok,
                     "square, one row per named state, finite", source="eq. (3.8) (state vector)")
        missing = [(a, r) for a, r in (("theta", "q"), ("phi", "p")) if a in rigid and r not in rigid]
        log.property("structure.rigid_states", "rigid-body states recognised by name", ", ".join(rigid) or "none",
                     bool(rigid) and not missing, "at least one; every attitude with its rate (theta with q, "
                     "phi with p)", source="eq. (3.8)")
    return st
