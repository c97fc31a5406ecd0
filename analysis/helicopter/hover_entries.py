"""The printed entries of eq. (3.19) against the hover case model: symbol, tolerance and the erratum diagnosis."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from analysis.base.checks import CheckLog
from analysis.helicopter.hover_case import A_LAYOUT, B_LAYOUT, KINEMATIC
from analysis.io import half_ulp

__all__ = ["EXACT_ZERO_TOL", "EntryVerdict", "entry_symbol", "printed_decimals", "judge_entry", "log_printed_entries",
           "disagreeing_entries"]

#: Tolerance of a printed zero, checked as an exact zero [unit of the entry].
EXACT_ZERO_TOL = 1e-12


@dataclass(frozen=True)
class EntryVerdict:
    """How one printed entry compares with the model.

    Attributes
    ----------
    tolerance : float
        Half a unit in the entry's last printed digit, or :data:`EXACT_ZERO_TOL` for a printed zero [unit of the
        entry].
    holds : bool
        ``|computed - printed| <= tolerance``.
    erratum : str or None
        The diagnosis when it does not hold: ratio, a slipped decimal, a flipped sign, the ``-w_c`` reading.
    """

    tolerance: float
    holds: bool
    erratum: str | None


def entry_symbol(layout: dict, ij: tuple, kinematic=()) -> str:
    """The symbol of entry ``ij`` in the model's layout (``"1 (kinematic)"``, ``"0 (structural)"`` or a parameter).

    Parameters
    ----------
    layout : dict
        ``(i, j) -> symbol`` of the model's A or B (:data:`analysis.helicopter.hover_case.A_LAYOUT`).
    ij : tuple
        0-based (row, column) [-].
    kinematic : collection of tuple
        The kinematic entries (value 1) [-].

    Returns
    -------
    str
        The symbol.
    """
    if ij in kinematic:
        return "1 (kinematic)"
    return layout.get(ij, "0 (structural)")


def printed_decimals(v: float) -> int:
    """Number of decimals of a printed value (``-0.0632`` -> 4), from :func:`analysis.io.half_ulp`.

    Parameters
    ----------
    v : float
        The printed value [any unit].

    Returns
    -------
    int
        Its decimals [-].
    """
    return int(round(-math.log10(2 * half_ulp(v))))


def judge_entry(computed: float, printed: float, symbol: str, w_c: float) -> EntryVerdict:
    """A printed entry against its value from the model, with the diagnosis of a mismatch.

    Parameters
    ----------
    computed : float
        The entry from the model at (x0, u0) [unstated units, ref. [9]].
    printed : float
        The entry as printed in eq. (3.19) [same unit].
    symbol : str
        Its symbol (:func:`entry_symbol`); ``"-w_c"`` adds the reading of that entry.
    w_c : float
        The model's constant ``w_c`` [unstated units].

    Returns
    -------
    EntryVerdict
        Tolerance, verdict and, when it does not hold, the erratum text.
    """
    tol = EXACT_ZERO_TOL if printed == 0.0 else half_ulp(printed)
    holds = abs(computed - printed) <= tol
    if holds:
        return EntryVerdict(tol, True, None)
    parts = []
    if computed != 0 and printed != 0:
        ratio = printed / computed
        parts.append(f"printed {printed:g}, model gives {symbol} = {computed:.6g}; printed/computed = {ratio:.4g}")
        if abs(abs(ratio) - 10) < 1e-6 * 10:
            parts.append("a factor of 10 (a decimal place slipped)")
        if ratio < 0:
            parts.append("and the sign is opposite")
        if symbol == "-w_c":
            parts.append(f"with w_c = {w_c:g} the entry is -w_c = {-w_c:g}; the printed value "
                         f"equals 10 w_c = {10 * w_c:g}, i.e. w_c was entered without the minus sign of "
                         "A in eq. (3.16) and with its decimal point shifted")
    elif computed == 0:
        parts.append(f"printed {printed:g} where the model gives an exact zero ({symbol})")
    else:
        parts.append(f"printed 0 where the model gives {symbol} = {computed:.6g}")
    return EntryVerdict(tol, False, "; ".join(parts) + ". Not tuned: the polynomial value is kept.")


def log_printed_entries(log: CheckLog, model, Jx, Ju, unit: str) -> dict:
    """Log every printed entry of A and B in eq. (3.19) against the Jacobians, row by row, A first.

    The checks ``A_<i>_<j>`` and ``B_<i>_<j>`` (1-based): the computed entry against the printed one within
    half a unit in its last printed digit (:func:`judge_entry`), with the erratum diagnosis of a mismatch; kinematic
    entries in ``"-"``, the others in ``unit``.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model (``A_printed``, ``B_printed``, ``w_c``, ``sources``).
    Jx, Ju : array_like
        ``df/dx`` (6 x 6) and ``df/du`` (6 x 2) at the operating point [unstated].
    unit : str
        The unit of the non-kinematic entries (unstated in the source).

    Returns
    -------
    dict
        ``"A"`` and ``"B"`` -> boolean array of the printed shape, true where the printed entry holds.
    """
    status = {}
    for kind, J, printed, layout, kin in (("A", Jx, model.A_printed, A_LAYOUT, KINEMATIC),
                                          ("B", Ju, model.B_printed, B_LAYOUT, ())):
        status[kind] = np.zeros(printed.shape, bool)
        for (i, j), p in np.ndenumerate(printed):
            sym = entry_symbol(layout, (i, j), kin)
            v = judge_entry(J[i, j], p, sym, model.w_c)
            log.compare(f"{kind}_{i + 1}_{j + 1}", f"{kind}({i + 1},{j + 1}) = {sym} at (x0, u0)", J[i, j], p,
                        source=model.sources[kind], unit="-" if sym == "1 (kinematic)" else unit, atol=v.tolerance,
                        erratum=v.erratum)
            status[kind][i, j] = v.holds
    return status


def disagreeing_entries(status: dict) -> list[tuple[str, str]]:
    """The printed entries that do not hold: their label and their check id, those of A first.

    Parameters
    ----------
    status : dict
        ``"A"`` and ``"B"`` -> boolean arrays of :func:`log_printed_entries`.

    Returns
    -------
    list of (str, str)
        ``("(i,j)", "A_i_j")`` for A, ``("B(i,j)", "B_i_j")`` for B (1-based).
    """
    return ([(f"({i + 1},{j + 1})", f"A_{i + 1}_{j + 1}") for i, j in zip(*np.nonzero(~status["A"]))]
            + [(f"B({i + 1},{j + 1})", f"B_{i + 1}_{j + 1}") for i, j in zip(*np.nonzero(~status["B"]))])
