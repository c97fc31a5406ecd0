"""Published tolerances a model file may name for its published values (14 CFR Part 60)."""

from __future__ import annotations

__all__ = ["PART60_TOLERANCES"]

#: 14 CFR Part 60, Appendix C, Table C2A (helicopter FFS objective tests), read from the GPO print
#: (14 CFR Ch. I, 1-1-19 edition, vol. 2, Pt. 60 App. C, pp. 349 and 351):
#: item 2.c.3.a Long-Term Response "±10% of calculated period, ±10% of time to 1/2 or double amplitude, or ±0.02
#: of damping ratio"; item 2.d.3.a Lateral-Directional Oscillations "±0.5 sec. or ±10% of period, ±10% of time
#: to 1/2 or double amplitude or ±0.02 of damping ratio". Per published quantity: (rtol [-], atol [unit]); where
#: the table offers two tolerances joined by "or", either suffices (the larger is applied).
PART60_TOLERANCES = {
    "part60.long_term": {"item": "14 CFR Part 60, App. C, Table C2A, item 2.c.3.a (Long-Term Response)",
                         "period": (0.10, 0.0), "time_constant": (0.10, 0.0), "time_to_half": (0.10, 0.0),
                         "damping": (0.0, 0.02)},
    "part60.lateral_directional": {"item": "14 CFR Part 60, App. C, Table C2A, item 2.d.3.a (Lateral-Directional "
                                           "Oscillations)",
                                   "period": (0.10, 0.5), "time_constant": (0.10, 0.0), "time_to_half": (0.10, 0.0),
                                   "damping": (0.0, 0.02)},
}
