"""Published tolerances a model file may name for its published values (14 CFR Part 60)."""

from __future__ import annotations

__all__ = ["PART60_TOLERANCES", "part60_tolerance"]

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


def part60_tolerance(name: str, kind: str, published: float) -> tuple[float, str]:
    """Absolute tolerance of a published mode value under a Part 60 Table C2A tolerance kind.

    Parameters
    ----------
    name : str
        ``"part60.long_term"`` or ``"part60.lateral_directional"``.
    kind : str
        Published quantity: ``period`` [s], ``time_constant`` [s] (time to half or double amplitude is ln 2 times
        it, so ±10 % of one is ±10 % of the other), ``time_to_half`` [s] or ``damping`` [-].
    published : float
        The published (flight-test) value, in its unit.

    Returns
    -------
    atol : float
        The allowed difference [unit of the value]: ``max(rtol |published|, atol)`` (the table's "or").
    text : str
        The tolerance in words, with the table item.

    Raises
    ------
    KeyError
        For an unknown tolerance kind or a quantity the table item does not cover.
    """
    spec = PART60_TOLERANCES[name]
    if kind not in spec:
        raise KeyError(f"{name} has no tolerance for {kind!r}; it covers "
                       f"{[k for k in spec if k != 'item']}")
    rtol, atol = spec[kind]
    parts = ([f"±{rtol:.0%}"] if rtol else []) + ([f"±{atol:g}"] if atol else [])
    return max(rtol * abs(published), atol), f"{' or '.join(parts)} ({spec['item']})"
