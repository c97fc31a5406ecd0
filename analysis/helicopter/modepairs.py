"""Modes of a reduced and a full linear model side by side, paired by participation (records for a table)."""

from __future__ import annotations

from dataclasses import astuple, dataclass

from analysis.numerics.modes import match_modes

__all__ = ["PAIR_COLUMNS", "ModePair", "pair_modes"]

#: Headers of :meth:`ModePair.row`, in field order.
PAIR_COLUMNS = ["V [m/s]", "reduced: mode", "λ reduced [1/s]", "full: mode", "λ full [1/s]",
                "full: dominant states", "participation overlap [-]", "|Δλ|/|λ full| [-]"]


@dataclass(frozen=True)
class ModePair:
    """A mode of the full model and the reduced model's mode paired with it (if any).

    Attributes
    ----------
    condition : str
        The flight condition, e.g. the airspeed ``"20"`` [m/s].
    reduced_name : str
        Name of the reduced model's mode, ``"–"`` if none is paired.
    reduced : complex
        Its eigenvalue [1/s] (NaN if none).
    full_name : str
        Name of the full model's mode.
    full : complex
        Its eigenvalue [1/s].
    dominant : str
        The full mode's three dominant states.
    overlap : float
        Participation overlap over the rigid-body states [-] (NaN if unpaired).
    relative_shift : float
        ``|lambda_full - lambda_reduced| / |lambda_full|`` [-] (NaN if unpaired).
    """

    condition: str
    reduced_name: str
    reduced: complex
    full_name: str
    full: complex
    dominant: str
    overlap: float
    relative_shift: float

    def row(self) -> list:
        """The record as a table row with :data:`PAIR_COLUMNS`; returns a list."""
        return list(astuple(self))


def pair_modes(condition: str, reduced, full) -> list[ModePair]:
    """Pair the modes of a reduced model with those of the full model (:func:`analysis.numerics.modes.match_modes`).

    Parameters
    ----------
    condition : str
        The flight condition written into each record (e.g. ``f"{V:g}"`` [m/s]).
    reduced, full : analysis.numerics.modes.ModeTable
        Modes of the reduced (8-state) and of the full model.

    Returns
    -------
    list of ModePair
        The pairs, least stable reduced mode first, then the full model's unpaired modes in their order.
    """
    pairs = match_modes(reduced, full)
    used = set()
    out = []
    for i, j, ov in sorted(pairs, key=_least_stable_first(reduced)):
        a, b = reduced.modes[i], full.modes[j]
        used.add(j)
        out.append(ModePair(condition, a.name, a.eigenvalue, b.name, b.eigenvalue, ", ".join(b.dominant(3)), ov,
                            abs(b.eigenvalue - a.eigenvalue) / abs(b.eigenvalue)))
    for j, b in enumerate(full.modes):
        if j not in used:
            out.append(ModePair(condition, "–", float("nan"), b.name, b.eigenvalue, ", ".join(b.dominant(3)),
                                float("nan"), float("nan")))
    return out


def _least_stable_first(reduced):
    def key(pair):
        return -reduced.modes[pair[0]].eigenvalue.real
    return key
