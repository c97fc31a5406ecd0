"""Section 1 of a review: the matrix's shape, the state names and units, the rigid-body and extra states, the
Euler-angle form of the kinematic rows."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.states import LATERAL, LONGITUDINAL, rigid_and_extra
from analysis.base.units import UNIT_SYSTEMS
from analysis.io import LinearModel
from analysis.review.eulerform import EULER_SOURCE, EulerForm, euler_form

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
    euler : EulerForm
        The kinematic rows against the Euler-angle form of eqs. (3.12)-(3.13) (:func:`euler_form`).
    """

    n: int
    rigid: list
    extra: list
    longitudinal: list
    lateral: list
    units: str
    velocity: str
    accel: str
    euler: EulerForm = field(default_factory=EulerForm)

    @property
    def not_euler(self) -> bool:
        """Whether the kinematic rows break the Euler-angle form beyond one mistyped entry (a structural
        finding: the gravity and kinematic checks and the trim inference do not apply)."""
        return self.euler.structural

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
    """Sort the states; check that the attitude states have their rates (the kinematic rows need them), and that
    the kinematic rows have the Euler-angle form of eqs. (3.12)-(3.13) (:mod:`analysis.review.eulerform`).

    Parameters
    ----------
    model : LinearModel
        The model reviewed.
    log : CheckLog, optional
        Where the structure checks go (none without it).

    Returns
    -------
    Structure
        The rigid-body and extra states, each side of eq. (3.9), and the unit system's units.
    """
    rigid, extra = rigid_and_extra(model.states)
    sys = UNIT_SYSTEMS[model.units]
    st = Structure(n=model.n_states, rigid=rigid, extra=extra, longitudinal=[s for s in rigid if s in LONGITUDINAL],
                   lateral=[s for s in rigid if s in LATERAL], units=model.units, velocity=sys["velocity"],
                   accel=sys["accel"], euler=euler_form(model))
    if log is not None:
        ok = bool(np.all(np.isfinite(model.A))) and model.A.shape == (st.n, st.n)
        log.property("structure.A", f"state matrix: {st.n} x {st.n}, finite entries", f"{model.A.shape}", ok,
                     "square, one row per named state, finite", source="eq. (3.8) (state vector)")
        missing = [(a, r) for a, r in (("theta", "q"), ("phi", "p")) if a in rigid and r not in rigid]
        log.property("structure.rigid_states", "rigid-body states recognised by name", ", ".join(rigid) or "none",
                     bool(rigid) and not missing, "at least one; every attitude with its rate (theta with q, "
                     "phi with p)", source="eq. (3.8)")
        eu = st.euler
        if eu.rows:
            rows = ", ".join(f"{r}'" for r in eu.rows)
            log.property("structure.euler_kinematics",
                         f"entries of the kinematic rows ({rows}) off the form of body-axis Euler angles [-]"
                         + (f"; {eu.finding()}" if eu.off else ""), len(eu.off), not eu.structural,
                         "the form (theta' in q, r with coefficients of magnitude at most 1; phi' in p with "
                         "coefficient 1, q, r; the attitude columns only through trim rates; every other column 0), "
                         "but for one entry, or entries that each one transcription error explains",
                         source=EULER_SOURCE, unit="-", entries=eu.entries if eu.off else eu.judged)
    return st
