"""The linearization chapter's studies as records: the numerics of the derivatives, the turn, the sweeps in speed."""

from analysis.helicopter.linstudies.numerics import (
    JacobianStudy, SLOPE_RANGES, jacobian_study, PerturbationRemainder, small_perturbation, RankTests, rank_tests,
    log_rank_checks, model_sanity, holding, log_sanity_checks, ab_error, kinematic_rows_max,
)
from analysis.helicopter.linstudies.turns import (
    TURN_SANITY, log_turn_sanity, pitch_rate_remainders, turn_body_rates, roll_yaw, straight_flight_derivatives,
    changed_kinematic_entries, TurnLinearization, turn_linearization, TurnSanity, turn_sanity, TurnModes,
    turn_modes,
)
from analysis.helicopter.linstudies.sweeps import (
    dominated_from, ReductionStudy, reduction_study, InertiaStudy, inertia_study, DerivativeSweep,
    derivative_sweep, heave_of, DerivativeChecks, derivative_checks,
)

__all__ = ["JacobianStudy", "SLOPE_RANGES", "jacobian_study", "PerturbationRemainder", "small_perturbation",
           "RankTests", "rank_tests", "log_rank_checks", "model_sanity", "holding", "log_sanity_checks",
           "TURN_SANITY", "log_turn_sanity", "pitch_rate_remainders", "dominated_from", "turn_body_rates", "roll_yaw",
           "ab_error", "kinematic_rows_max", "straight_flight_derivatives", "changed_kinematic_entries",
           "TurnLinearization", "turn_linearization", "ReductionStudy", "reduction_study", "InertiaStudy",
           "inertia_study", "DerivativeSweep", "derivative_sweep", "TurnSanity", "turn_sanity", "TurnModes",
           "turn_modes", "heave_of", "DerivativeChecks", "derivative_checks"]
