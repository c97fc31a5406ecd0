"""The lowest layer: checks and their verdicts, defaults, state names, units, published tolerances."""
