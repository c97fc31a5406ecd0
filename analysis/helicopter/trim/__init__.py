"""Trim problems declared as data (Table 3.1) and their solution (Sect. 3.2): Newton, chord, Broyden or Gauss-Newton.

Modules: :mod:`~analysis.helicopter.trim.problems` (flight conditions, trim variables and targets: the problems as data),
:mod:`~analysis.helicopter.trim.assembly` (state and inputs from the trim variables; the residual),
:mod:`~analysis.helicopter.trim.solve` (:func:`trim` and its :class:`TrimResult`), :mod:`~analysis.helicopter.trim.sweeps`
(sequences and continuation in speed), :mod:`~analysis.helicopter.trim.starts` (trims started far from the
solution), :mod:`~analysis.helicopter.trim.turns` (the resultant force of a turn) and
:mod:`~analysis.helicopter.trim.autorotation` (an autorotation's descent, rotor speed and wake state).

References
----------
Stability Analysis for Rotary-Wing Aircraft, Sect. 3.2 (trim by Newton's method and the chord method, Table 3.1).
"""

from analysis.helicopter.trim.autorotation import Autorotation, autorotation_state
from analysis.helicopter.trim.assembly import assemble, declaration, earth_from_body, residual_function
from analysis.helicopter.trim.problems import (CONDITION_VARIABLES, FLIGHT_PATH_VARIABLES, KNOT, TABLE_3_1, VARIANTS,
                                               FlightCondition, TrimProblem, TrimVariable, autorotation,
                                               autorotation_free_rotor, climb_descent, coordinated_turn,
                                               coordinated_turn_bank, knots, lateral_static_stability, level_flight,
                                               longitudinal_static_stability, table_3_1_published)
from analysis.helicopter.trim.solve import TrimError, TrimResult, jacobian_null_direction, trim, trim_scipy
from analysis.helicopter.trim.starts import START_COLUMNS, FarStart, far_starts
from analysis.helicopter.trim.sweeps import Continuation, continuation, trim_sequence
from analysis.helicopter.trim.turns import TurnForce, turn_force

__all__ = [
    "FlightCondition", "TrimVariable", "TrimProblem", "TrimResult", "TrimError", "Continuation",
    "FLIGHT_PATH_VARIABLES", "CONDITION_VARIABLES", "level_flight", "climb_descent", "autorotation",
    "autorotation_free_rotor", "coordinated_turn", "coordinated_turn_bank", "longitudinal_static_stability",
    "lateral_static_stability", "TABLE_3_1", "VARIANTS", "table_3_1_published", "declaration",
    "residual_function", "assemble", "trim", "trim_scipy", "trim_sequence", "continuation", "earth_from_body",
    "knots", "KNOT", "jacobian_null_direction", "FarStart", "far_starts", "START_COLUMNS",
    "TurnForce", "turn_force", "Autorotation", "autorotation_state",
]
