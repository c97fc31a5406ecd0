"""Rigid-body terms of a steady turn that the straight-flight forms of eqs. (3.10)-(3.13) miss, as records."""

from __future__ import annotations

from dataclasses import astuple, dataclass

import numpy as np

from analysis.helicopter.dimensional import FORCE_ROWS, STATES8, STATE_UNITS8, rigid_body_terms
from analysis.helicopter.sanity import block_of, entry_unit, expected_terms

__all__ = ["MISSED_COLUMNS", "MissedTerm", "missed_terms", "largest_share"]

#: Headers of :meth:`MissedTerm.row`, in field order.
MISSED_COLUMNS = ["entry", "block", "kind", "form in a turn", "turn term [unit]", "unit", "straight-flight form",
                  "A entry [unit]", "derivative absorbing it", "derivative, direct route [unit of derivative]",
                  "ΔD, straight-flight K [unit of derivative]", "unit of derivative", "|ΔD / derivative| [-]"]


@dataclass(frozen=True)
class MissedTerm:
    """One entry of A whose rigid-body term in a turn is not the straight-flight form.

    Attributes
    ----------
    entry : str
        ``"(i,j) dr/dc"``, 1-based.
    block : str
        Block of eq. (3.9) the entry sits in.
    kind : str
        Kind of the turn term (``kinematic``, ``rate``, ...).
    form : str
        The turn term's general form.
    value : float
        Its value at the trim [unit].
    unit : str
        Unit of the entry.
    straight_form : str
        The straight-flight form at that entry, or ``"0 or aerodynamic only"``.
    a_entry : float
        The entry of the linear model's A [unit].
    absorbed : str
        The derivative a straight-flight K would absorb the term into (``"Xv"`` ...), or why none.
    derivative : float
        That derivative by the direct route [unit of derivative] (NaN for a kinematic row).
    delta : float
        ``Delta D = J (K_turn - K_straight)`` at the entry [unit of derivative] (NaN for a kinematic row).
    delta_unit : str
        Unit of the derivative.
    share : float
        ``|Delta D / derivative|`` [-], NaN where the derivative is below 1e-9.
    """

    entry: str
    block: str
    kind: str
    form: str
    value: float
    unit: str
    straight_form: str
    a_entry: float
    absorbed: str
    derivative: float
    delta: float
    delta_unit: str
    share: float

    def row(self) -> list:
        """The record as a table row with :data:`MISSED_COLUMNS`; returns a list."""
        return list(astuple(self))


def missed_terms(model, derivatives) -> list[MissedTerm]:
    """The entries where a steady turn's rigid-body terms differ from the straight-flight forms.

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        8-state model linearized about a trim with angular rates (its ``x0``, ``g`` [m/s^2], ``inertia``, trim).
    derivatives : analysis.helicopter.dimensional.Derivatives
        The model's derivatives by the direct route (``model.derivatives()``), with their units.

    Returns
    -------
    list of MissedTerm
        In the order of :func:`analysis.helicopter.sanity.expected_terms`; zeros and terms that agree within 1e-12 left out.
    """
    lt = model
    ix = {s: k for k, s in enumerate(STATES8)}
    terms_T = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g, inertia=lt.inertia.moments(),
                             **lt.rates())
    terms_0 = expected_terms(lt.theta0, lt.phi0, lt.U0, lt.V0, lt.W0, lt.g)
    K_T = rigid_body_terms(lt.x0, lt.g, inertia=lt.inertia)
    K_0 = rigid_body_terms(np.where(np.isin(STATES8, ("p", "q", "r")), 0.0, lt.x0), lt.g)
    dD = lt.inertia.matrix() @ (K_T - K_0)
    out = []
    for (r, c), t in terms_T.items():
        t0 = terms_0.get((r, c))
        if t.kind == "zero" or abs(t.value - (t0.value if t0 is not None else 0.0)) <= 1e-12:
            continue  # e.g. (8,8), whose form differs but which vanishes in a steady turn, and Ixz = 0 terms
        i, j = ix[r], ix[c]
        F = FORCE_ROWS[i]
        if F is None:
            absorbed, dval, dunit, dtrue = "none (kinematic row: A − K ≠ 0)", float("nan"), "", float("nan")
        else:
            absorbed, dval, dunit, dtrue = f"{F}{c}", float(dD[i, j]), derivatives.unit(f"{F}{c}"), \
                derivatives[f"{F}{c}"]
        share = abs(dval / dtrue) if np.isfinite(dval) and abs(dtrue) > 1e-9 else float("nan")
        out.append(MissedTerm(f"({i + 1},{j + 1}) d{r}/d{c}", block_of(r, c)[0], t.kind, t.label, t.value,
                              entry_unit(STATE_UNITS8[i], STATE_UNITS8[j]),
                              t0.label if t0 is not None else "0 or aerodynamic only", float(lt.A[i, j]), absorbed,
                              dtrue, dval, dunit, share))
    return out


def largest_share(terms: list[MissedTerm]) -> MissedTerm:
    """The missed term with the largest relative effect on its derivative.

    Parameters
    ----------
    terms : list of MissedTerm
        From :func:`missed_terms`.

    Returns
    -------
    MissedTerm
        The one of largest finite :attr:`MissedTerm.share` (the first such).
    """
    return max((m for m in terms if np.isfinite(m.share)), key=_share)


def _share(m: MissedTerm) -> float:
    return m.share
