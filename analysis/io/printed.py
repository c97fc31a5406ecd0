"""Printed precision: what a number's printed digits claim, and the digit-level slips of a transcription.

One home for the printed text of a number: its accuracy (half a unit in its last printed digit, :func:`half_ulp`,
:func:`printed_accuracy`, with the rule shown in a review, :data:`ACCURACY_RULES`), its text as the file printed it
(:func:`value_text`, :func:`printed_text`) and the values a slip of its digits gives (:func:`swap_adjacent_digits`).
The review's error classes (:func:`analysis.review.trimfit.classify_error`) and the planted errors of check power
(:mod:`analysis.review.power.planting`) read their digits here.
"""

from __future__ import annotations

import math
from decimal import Decimal

import numpy as np

from analysis.io.records import LinearModel

__all__ = ["half_ulp", "printed_accuracy", "ACCURACY_RULES", "value_text", "printed_text", "swap_adjacent_digits",
           "FLOAT32_DIGITS", "significant_digits", "single_precision", "float32_accuracy", "entry_factor"]


def half_ulp(x) -> float:
    """Half a unit in the last printed digit of a number (``-0.5727`` -> 5e-5; ``1.75`` -> 5e-3).

    A :class:`analysis.io.PrintedFloat` (read from a model file's text) keeps its trailing zeros (``0.0180`` ->
    5e-5); a plain float is read as the shortest decimal that round-trips it (``1.00`` stored as ``1.0`` -> 5e-2).

    Parameters
    ----------
    x : float, int, complex or array_like
        The number as read [any unit]; an int counts as printed to the unit (0.5); a complex number or an array
        gives the largest half-unit of its parts or entries.

    Returns
    -------
    float
        Half a unit in the last printed digit [the unit of ``x``].
    """
    if isinstance(x, (list, tuple, np.ndarray)):
        return max(half_ulp(v) for v in np.ravel(x))
    if isinstance(x, complex):
        return max(half_ulp(x.real), half_ulp(x.imag))
    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        return 0.5
    text = getattr(x, "text", None) or repr(float(x))
    e = Decimal(text).as_tuple().exponent
    return 0.5 * 10.0 ** int(e)


#: How the accuracy of an entry is read, per source of the numbers (shown in the review).
ACCURACY_RULES = {
    "text": "half a unit in each entry's own last printed digit, read from the file's text (0.0180 is 4 "
            "decimals, 166.1 is 1); a zero printed as 0 or 0.0 is a structural zero, one printed as 0.0000 a "
            "number rounded to zero",
    "double": "binary doubles: half a unit in the last digit of the shortest decimal that round-trips each "
              "double (an assumption: give atol in the file where the entries are more or less accurate); an "
              "exact zero is a structural zero",
    "atol": "the file's declared atol, for every entry",
    "float32": "printed from single precision: every entry is a float32 value exactly, and some are printed with "
               "more significant digits than a float32 holds (more than 9), so the trailing digits are noise: the "
               "larger of half a unit in the last printed digit and half a float32 ulp of the entry (2^-24 of its "
               "magnitude); an exact zero is a structural zero",
}

#: More significant digits than this in a printed float32 value are noise: the most a float32 needs to round-trip,
#: ceil(1 + p log10(2)) for its p = 24 bits of significand (C's FLT_DECIMAL_DIG, 9); a file printing more, every
#: entry a float32, was printed from single precision.
FLOAT32_DIGITS = math.ceil(1 + (np.finfo(np.float32).nmant + 1) * math.log10(2))


def _texts(M, texts=None) -> np.ndarray:
    """Every entry as printed (the file's text, else the shortest round-trip decimal), an array of str."""
    out = np.empty(np.shape(M), dtype=object)
    for (i, j), x in np.ndenumerate(np.asarray(M, float)):
        v = texts[i][j] if texts is not None else None
        out[i, j] = getattr(v, "text", None) or (str(v) if isinstance(v, int) else repr(float(x)))
    return out


def printed_accuracy(M, texts=None) -> np.ndarray:
    """Accuracy of every entry of a matrix [unit of the entry]: half a unit in its own last printed digit.

    Parameters
    ----------
    M : array_like
        The matrix (floats) [unit of each entry].
    texts : nested list, optional
        The entries as read (``PrintedFloat``, int or float); without it each double is read as its shortest
        round-trip decimal.

    Returns
    -------
    ndarray
        Same shape as ``M`` [unit of each entry]; 0 for a zero printed as ``0`` or ``0.0`` (a structural zero),
        half a unit in the last digit for a zero printed with two or more decimals (``0.0000``: a number that
        rounded to zero).
    """

    M = np.asarray(M, float)
    out = np.zeros(M.shape)
    for (i, j), x in np.ndenumerate(M):
        v = texts[i][j] if texts is not None else float(x)
        if x == 0.0:
            # "0", "0.0" (how TOML writers and books print a structural zero) is exact; "0.0000" is a number
            # printed to four decimals that rounded to zero
            t = getattr(v, "text", "")
            if t and _decimals(t) >= 2:
                out[i, j] = half_ulp(v)
            continue
        out[i, j] = half_ulp(v)
    return out


def significant_digits(text: str) -> int:
    """Number of significant digits of a number as printed (``-0.0097690001502633`` -> 14, ``1.20e-3`` -> 3).

    Parameters
    ----------
    text : str
        The number as printed.

    Returns
    -------
    int
        Digits from the first non-zero one to the last printed one (trailing zeros count: they were printed).
    """
    mant = text.strip().lower().split("e", 1)[0].lstrip("+-")
    digits = mant.replace(".", "").lstrip("0")
    return len(digits)


def single_precision(M, texts=None) -> bool:
    """Whether a matrix was printed from single precision: every entry is a float32 value exactly (its double is
    that of the nearest float32), and at least one is printed with more than :data:`FLOAT32_DIGITS` significant
    digits (which a float32 cannot hold: they are the noise of printing it as a double).

    Parameters
    ----------
    M : array_like
        The matrix (floats) [unit of each entry].
    texts : nested list, optional
        The entries as read (``PrintedFloat``, int or float); without it each double's shortest round-trip decimal.

    Returns
    -------
    bool
        True when both giveaways are there; a matrix of zeros and small integers (exact in any precision) is not.
    """
    M = np.asarray(M, float)
    if M.size == 0 or not np.all(np.isfinite(M)):
        return False
    if not np.array_equal(M.astype(np.float32).astype(float), M):
        return False
    tx = _texts(M, texts)
    return any(significant_digits(str(t)) > FLOAT32_DIGITS for t in np.ravel(tx))


def float32_accuracy(M, printed) -> np.ndarray:
    """The accuracy of a matrix printed from single precision: per entry the larger of what its printed digits claim
    and half a float32 ulp of its value (exact zeros stay structural).

    Parameters
    ----------
    M : array_like
        The matrix (floats) [unit of each entry].
    printed : array_like
        :func:`printed_accuracy` of the same matrix [unit of each entry].

    Returns
    -------
    ndarray
        Same shape [unit of each entry].
    """
    M = np.asarray(M, float)
    half = np.spacing(np.abs(M).astype(np.float32)).astype(float) / 2.0
    return np.where(M != 0.0, np.maximum(np.asarray(printed, float), half), np.asarray(printed, float))


def _decimals(text: str) -> int:
    return max(-int(Decimal(text).as_tuple().exponent), 0)


def value_text(x) -> str:
    """A number as its file printed it (the text a :class:`analysis.io.PrintedFloat` keeps), else its repr.

    Parameters
    ----------
    x : float
        The number [any unit].

    Returns
    -------
    str
        Its printed text, else ``repr(float(x))``.
    """
    return getattr(x, "text", None) or repr(float(x))


def printed_text(model: LinearModel, i: int, j: int, which: str = "A") -> str:
    """Entry ``(i, j)`` of a matrix as the file printed it, in the file's own units (its shortest round-trip
    decimal when the file gave binary doubles, or when the entry was changed since, as in a planted copy); a file
    whose units were converted printed ``entry_factor(model)[i, j]`` times less than the model's entry.

    Parameters
    ----------
    model : LinearModel
        The model.
    i, j : int
        0-based row and column.
    which : {"A", "B"}
        The matrix.

    Returns
    -------
    str
        The entry's text.
    """
    M = model.file_matrix(which)
    t = model.accuracy.get(f"{which}_text")
    if t is not None and np.shape(t) == M.shape and t[i, j] and float(t[i, j]) == M[i, j]:
        return str(t[i, j])
    return repr(float(M[i, j]))


def entry_factor(model: LinearModel, which: str = "A") -> np.ndarray:
    """Factor of every entry of a matrix from the file's units to the model's (``M = factor * M_file``), for a file
    whose declared units were converted (:mod:`analysis.io.conversion`); all ones otherwise.

    Parameters
    ----------
    model : LinearModel
        The model.
    which : {"A", "B", "C", "D"}
        The matrix.

    Returns
    -------
    ndarray
        Shape of the matrix [working unit per file unit of each entry].
    """
    M = getattr(model, which)
    if model.conversion is None:
        return np.ones(np.shape(M))
    return model.conversion.factor(which)


def swap_adjacent_digits(text: str) -> list[tuple[int, float]]:
    """Every value the printed number becomes with two adjacent distinct digits swapped: ``[(k, value)]``,
    ``k`` the 1-based position of the first of the pair among the significant digits.

    Parameters
    ----------
    text : str
        The number as printed (``"-0.5727"``, ``"1.2e-3"``); leading zeros are not significant.

    Returns
    -------
    list of (int, float)
        Each swap's position and the value it gives [the printed unit]; empty for a zero.
    """
    s = text.strip()
    if "e" in s.lower():
        mant, exp = s.lower().split("e", 1)
        exp = "e" + exp
    else:
        mant, exp = s, ""
    pos = [i for i, ch in enumerate(mant) if ch.isdigit()]
    first = next((n for n, i in enumerate(pos) if mant[i] != "0"), None)
    if first is None:
        return []
    sig = pos[first:]
    out = []
    for k in range(len(sig) - 1):
        a, b = sig[k], sig[k + 1]
        if mant[a] == mant[b]:
            continue
        ch = list(mant)
        ch[a], ch[b] = ch[b], ch[a]
        try:
            out.append((k + 1, float("".join(ch) + exp)))
        except ValueError:
            continue
    return out
