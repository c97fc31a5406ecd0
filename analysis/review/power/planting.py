"""Planted transcription errors: the error classes and every planted copy of a model, one at a time."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from analysis.base.states import GRAVITY_ENTRIES
from analysis.base.units import UNIT_SYSTEMS
from analysis.io import LinearModel, entry_factor, printed_text, swap_adjacent_digits

__all__ = ["ERROR_CLASSES", "Injection", "injections", "Planted", "planted_errors", "materialize", "inject"]


#: The transcription error classes of the check-power study.
ERROR_CLASSES = ("sign flip", "decimal shift x10", "decimal shift /10", "adjacent digits swapped",
                 "rows swapped", "columns swapped", "wrong g for the unit system")


# --------------------------------------------------------------------------------------------- check power


@dataclass(frozen=True)
class Injection:
    """One planted transcription error: its class, where (entries or rows/columns, 1-based), and the new A.

    ``entries`` are the 0-based ``(i, j)`` it changes; ``swap`` is ``(axis, a, b)`` for a swap of rows (axis 0)
    or columns (axis 1), else None."""

    cls: str
    where: str
    entries: tuple
    A: np.ndarray = field(repr=False, compare=False)
    swap: tuple | None = None


def injections(model: LinearModel, classes: Sequence[str] = ERROR_CLASSES, digits: int = 4,
               only: Sequence[tuple] | None = None) -> list[Injection]:
    """Every injection of the given classes into A: each non-zero entry flipped, shifted x10 and /10, each pair of
    adjacent distinct digits among the first ``digits`` significant ones swapped; every pair of rows and of
    columns swapped (when they differ); the gravity entries rescaled to the other unit system's g. ``only``
    limits the entry classes to those 0-based entries."""
    A = model.A
    F = entry_factor(model)  # digits are swapped in the file's printed text, in the file's units
    n = A.shape[0]
    out = []
    nz = [(i, j) for i in range(n) for j in range(n) if A[i, j] != 0.0 and (only is None or (i, j) in only)]
    for i, j in nz:
        w = f"({i + 1},{j + 1})"
        for cls, f in (("sign flip", -1.0), ("decimal shift x10", 10.0), ("decimal shift /10", 0.1)):
            if cls in classes:
                B = A.copy()
                B[i, j] = A[i, j] * f
                out.append(Injection(cls, w, ((i, j),), B))
        if "adjacent digits swapped" in classes:
            for k, y in [(k, y * F[i, j]) for k, y in swap_adjacent_digits(printed_text(model, i, j))
                         if k <= digits - 1]:
                if y != A[i, j]:
                    B = A.copy()
                    B[i, j] = y
                    out.append(Injection("adjacent digits swapped", f"{w} digits {k}-{k + 1}", ((i, j),), B))
    for cls, axis in (("rows swapped", 0), ("columns swapped", 1)):
        if cls not in classes or only is not None:
            continue
        for a in range(n):
            for b in range(a + 1, n):
                B = A.copy()
                if axis == 0:
                    B[[a, b]] = B[[b, a]]
                else:
                    B[:, [a, b]] = B[:, [b, a]]
                if np.array_equal(A, B):
                    continue
                ents = tuple((a, j) for j in range(n)) + tuple((b, j) for j in range(n)) if axis == 0 else \
                    tuple((i, a) for i in range(n)) + tuple((i, b) for i in range(n))
                out.append(Injection(cls, f"{'rows' if axis == 0 else 'columns'} {a + 1} and {b + 1}",
                                     tuple(e for e in ents if A[e] != 0.0 or B[e] != 0.0), B, (axis, a, b)))
    if "wrong g for the unit system" in classes and only is None:
        states = list(model.states)
        other = "SI" if model.units == "ft-slug" else "ft-slug"
        f = UNIT_SYSTEMS[other]["g0"] / UNIT_SYSTEMS[model.units]["g0"]
        B = A.copy()
        ents = []
        for r, c in GRAVITY_ENTRIES:
            if r in states and c in states:
                B[states.index(r), states.index(c)] *= f
                ents.append((states.index(r), states.index(c)))
        if ents:
            out.append(Injection("wrong g for the unit system", f"gravity entries x {f:.4f} (g of {other})",
                                 tuple(ents), B))
    return out


@dataclass(frozen=True)
class Planted:
    """One planted error, without its matrix (built on demand by :func:`materialize`).

    Attributes
    ----------
    cls, where : str
        Error class and where, as :class:`Injection`.
    entries : tuple
        0-based ``(i, j)`` it changes (for a swap: the non-zero entries of the swapped rows or columns).
    value : float or None
        The new value of the single entry (entry classes).
    swap : tuple or None
        ``(axis, a, b)`` for a swap of rows (axis 0) or columns (axis 1).
    factor : float or None
        The factor of the gravity entries (the other unit system's g).
    """

    cls: str
    where: str
    entries: tuple
    value: float | None = None
    swap: tuple | None = None
    factor: float | None = None


def planted_errors(model, classes: Sequence[str] = ERROR_CLASSES, digits: int = 4,
                   only: Sequence[tuple] | None = None) -> list[Planted]:
    """The errors of :func:`injections`, in the same order, without a copy of A each (a 120-state
    model has about 19 000 of them: 2 GB of copies)."""
    A = model.A
    F = entry_factor(model)  # digits are swapped in the file's printed text, in the file's units
    n = A.shape[0]
    out = []
    nz = [(i, j) for i in range(n) for j in range(n) if A[i, j] != 0.0 and (only is None or (i, j) in only)]
    for i, j in nz:
        w = f"({i + 1},{j + 1})"
        for cls, f in (("sign flip", -1.0), ("decimal shift x10", 10.0), ("decimal shift /10", 0.1)):
            if cls in classes:
                out.append(Planted(cls, w, ((i, j),), float(A[i, j] * f)))
        if "adjacent digits swapped" in classes:
            for k, y in [(k, y * F[i, j]) for k, y in swap_adjacent_digits(printed_text(model, i, j))
                         if k <= digits - 1]:
                if y != A[i, j]:
                    out.append(Planted("adjacent digits swapped", f"{w} digits {k}-{k + 1}", ((i, j),), float(y)))
    for cls, axis in (("rows swapped", 0), ("columns swapped", 1)):
        if cls not in classes or only is not None:
            continue
        M = A if axis == 0 else A.T
        for a in range(n):
            for b in range(a + 1, n):
                if np.array_equal(M[a], M[b]):
                    continue
                keep = [k for k in range(n) if M[a, k] != 0.0 or M[b, k] != 0.0]
                ents = tuple((a, k) for k in keep) + tuple((b, k) for k in keep) if axis == 0 else \
                    tuple((k, a) for k in keep) + tuple((k, b) for k in keep)
                out.append(Planted(cls, f"{'rows' if axis == 0 else 'columns'} {a + 1} and {b + 1}", ents,
                                   swap=(axis, a, b)))
    if "wrong g for the unit system" in classes and only is None:
        states = list(model.states)
        other = "SI" if model.units == "ft-slug" else "ft-slug"
        f = UNIT_SYSTEMS[other]["g0"] / UNIT_SYSTEMS[model.units]["g0"]
        ents = tuple((states.index(r), states.index(c)) for r, c in GRAVITY_ENTRIES if r in states and c in states)
        if ents:
            out.append(Planted("wrong g for the unit system", f"gravity entries x {f:.4f} (g of {other})", ents,
                               factor=f))
    return out


def materialize(model, p: Planted) -> Injection:
    """The :class:`Injection` of a planted error (its A built as :func:`injections` builds it)."""
    B = model.A.copy()
    if p.swap is not None:
        axis, a, b = p.swap
        if axis == 0:
            B[[a, b]] = B[[b, a]]
        else:
            B[:, [a, b]] = B[:, [b, a]]
    elif p.factor is not None:
        for i, j in p.entries:
            B[i, j] *= p.factor
    else:
        (i, j), = p.entries
        B[i, j] = p.value
    return Injection(p.cls, p.where, p.entries, B, p.swap)


def inject(model: LinearModel, changes: dict, title: str | None = None) -> LinearModel:
    """A copy of ``model`` with entries of A replaced: ``{(row, col): value}`` by state names (planted errors)."""
    A = model.A.copy()
    for (r, c), v in changes.items():
        A[model.index(r), model.index(c)] = v
    return replace(copy.deepcopy(model), A=A, title=title or model.title)
