"""Nonlinear 6-DOF model of a small flybar helicopter (default airframe: X-Cell 60), x' = f(X, U), eq. (3.1).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook: the nonlinear system of
   eq. (3.1) and the trim conditions of Table 3.1 (Sect. 3.2), the state order of eq. (3.8) (Sect. 3.3).

Modules: :mod:`.params` (the parameters and their data file), :mod:`.rotor` (inflow, wake and the smooth
functions of the rotor aerodynamics), :mod:`.components` (one function per component: main rotor, flapping,
tail rotor, fin, horizontal tail, fuselage, drive, the loads' sum and the rigid body) and :mod:`.model`
(:class:`Helicopter`: the states, inputs and the state derivative that calls them).
"""

from analysis.helicopter.xcell.model import INPUTS, ROTOR_STATES, STATES, Helicopter
from analysis.helicopter.xcell.params import PARAMETER_UNITS, Params, load_params, parameter_rows
from analysis.helicopter.xcell.rotor import inflow, smooth_sat, wake_state

__all__ = ["STATES", "INPUTS", "ROTOR_STATES", "PARAMETER_UNITS", "Params", "Helicopter", "load_params",
           "parameter_rows", "smooth_sat", "inflow", "wake_state"]
