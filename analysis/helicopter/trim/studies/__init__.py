"""The trim chapter's studies as records: the trims as solutions, and the trims across flight conditions."""

from analysis.helicopter.trim.studies.solutions import (
    trim_outward, HoverBalance, hover_balance, MethodComparison, compare_methods, EnvelopeEnd, envelope_end,
    largest_difference, TrimTally, tally, SweepAgreement, sweep_agreement,
)
from analysis.helicopter.trim.studies.conditions import (
    ClimbSweep, climb_sweep, StaticDerivatives, static_derivatives, central_gradient, AutorotationSweep,
    autorotation_sweep, TurnSweep, turn_sweep,
)

__all__ = ["trim_outward", "HoverBalance", "hover_balance", "MethodComparison", "compare_methods", "EnvelopeEnd",
           "envelope_end", "ClimbSweep", "climb_sweep", "StaticDerivatives", "static_derivatives", "central_gradient",
           "AutorotationSweep", "autorotation_sweep", "TurnSweep", "turn_sweep", "largest_difference", "TrimTally",
           "tally", "SweepAgreement", "sweep_agreement"]
