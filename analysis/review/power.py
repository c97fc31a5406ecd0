"""Check power: transcription errors planted in a model, and which the review's checks detect and localize."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from ..checks import CheckLog
from ..config import REVIEW_RULES
from ..data import LinearModel
from ..states import GRAVITY_ENTRIES
from ..trimfit import ENTRY_TERMS, swap_adjacent_digits
from ..units import UNIT_SYSTEMS
from .entries import entry_tolerance, printed_text
from .sections import run_checks

__all__ = ["ERROR_CLASSES", "Injection", "injections", "PowerResult", "check_power", "LocalizationStudy",
           "localization_study", "inject"]

#: The transcription error classes of the check-power study.
ERROR_CLASSES = ("sign flip", "decimal shift x10", "decimal shift /10", "adjacent digits swapped",
                 "rows swapped", "columns swapped", "wrong g for the unit system")


# --------------------------------------------------------------------------------------------- check power
def _swap_digits(x: float, k: int) -> float | None:
    """``x`` with significant digits k and k+1 (0-based, as printed) swapped, or None if they are equal."""
    s = repr(float(x))
    if "e" in s or "E" in s:
        mant, exp = s.lower().split("e")
        exp = "e" + exp
    else:
        mant, exp = s, ""
    pos = [i for i, ch in enumerate(mant) if ch.isdigit()]
    first = next((n for n, i in enumerate(pos) if mant[i] != "0"), None)
    if first is None:
        return None
    sig = pos[first:]
    if k + 1 >= len(sig):
        return None
    a, b = sig[k], sig[k + 1]
    if mant[a] == mant[b]:
        return None
    ch = list(mant)
    ch[a], ch[b] = ch[b], ch[a]
    return float("".join(ch) + exp)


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
            for k, y in [(k, y) for k, y in swap_adjacent_digits(printed_text(model, i, j)) if k <= digits - 1]:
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


@dataclass
class PowerResult:
    """Detection and localization of planted errors by the review's own checks.

    Attributes
    ----------
    per_class : dict
        ``{class: (injected, detected)}``.
    undetected : list of Injection
    uncovered : list of tuple
        Entries (i, j), 0-based, of the non-zero entries no injection into which was detected.
    detectors : dict
        ``{class: {check id: number of injections it detected}}``.
    baseline_fail : list of str
        Checks failing on the model as given (false alarms, unless the model is wrong; their failing does not
        count as detection).
    localization : dict
        ``{class: (injected, detected, localized exactly, with collateral, collateral entries)}``: an injection
        is localized exactly when the entries its new failures name are exactly the planted ones (for a swap of
        rows or columns: entries within them, at least one); collateral entries are correct entries named beside.
    """

    per_class: dict
    undetected: list
    uncovered: list
    detectors: dict
    baseline_fail: list
    localization: dict = field(default_factory=dict)

    def fraction(self, cls: str) -> float:
        n, d = self.per_class[cls]
        return d / n if n else float("nan")

    def rows(self) -> list[list]:
        return [[c, n, d, (d / n if n else float("nan"))] for c, (n, d) in self.per_class.items()]

    def localization_rows(self) -> list[list]:
        """``[class, injected, detected, localized exactly, fraction localized, with collateral, collateral
        entries]`` per class."""
        return [[c, n, d, l, (l / n if n else float("nan")), wc, ce]
                for c, (n, d, l, wc, ce) in self.localization.items()]

    @property
    def single_detected(self) -> tuple[int, int]:
        """(detected, injected) over every class."""
        return (sum(d for _, d in self.per_class.values()), sum(n for n, _ in self.per_class.values()))


def _planted_copy(model: LinearModel, inj: Injection) -> LinearModel:
    """The model with an injection planted, keeping the accuracies of the model as given (a shifted decimal must
    not make the review read the entry as printed to one more decimal; swapped rows carry their accuracies)."""
    if REVIEW_RULES["precision"] == "matrix":
        tol_A = float(entry_tolerance(model)[0, 0]) if model.A.size else 0.0
        atol = {**model.entry_atol, "A": tol_A} if tol_A > 0 else dict(model.entry_atol)
        return replace(model, A=inj.A, entry_atol=atol)
    acc = dict(model.accuracy)
    if inj.swap is not None:
        axis, a, b = inj.swap
        for k in ("A", "A_text"):
            if k in acc and np.shape(acc[k]) == model.A.shape:
                M = np.array(acc[k], copy=True)
                if axis == 0:
                    M[[a, b]] = M[[b, a]]
                else:
                    M[:, [a, b]] = M[:, [b, a]]
                acc[k] = M
    return replace(model, A=inj.A, accuracy=acc)


def _named(log: CheckLog, base_v: dict) -> tuple[list, set]:
    """New failures against the model as given, and the entries they name (as 0-based indices)."""
    hit = [c for c in log.checks if c.verdict == "fail" and base_v.get(c.id) != "fail"]
    return hit, {tuple(e) for c in hit for e in (c.entries or [])}


def check_power(model: LinearModel, classes: Sequence[str] = ERROR_CLASSES) -> PowerResult:
    """Inject every error of :func:`injections` and re-run :func:`run_checks`: an injection is detected when a
    check that passed on the model as given fails (or the review cannot run on it), and localized exactly when
    the entries the new failures name are the planted ones. The entries' accuracy is that of the model as given
    (:func:`entry_tolerance`), not re-read from the planted copy's digits."""
    _, base = run_checks(model)
    base_v = {c.id: c.verdict for c in base.checks}
    per = {c: [0, 0] for c in classes}
    loc = {c: [0, 0, 0, 0, 0] for c in classes}
    undetected, detectors = [], {c: {} for c in classes}
    detected_entries, tried = set(), set()
    states = list(model.states)
    for inj in injections(model, classes):
        mod = _planted_copy(model, inj)
        per[inj.cls][0] += 1
        loc[inj.cls][0] += 1
        try:
            _, log = run_checks(mod)
            hit, named = _named(log, base_v)
            hit = [c.id for c in hit]
        except (ValueError, np.linalg.LinAlgError) as exc:
            hit, named = [f"review refused: {type(exc).__name__}"], set()
        planted = {(states[i], states[j]) for i, j in inj.entries}
        if inj.swap is not None:
            axis, a, b = inj.swap
            planted = {(states[i], states[j]) for i in range(len(states)) for j in range(len(states))
                       if (i in (a, b) if axis == 0 else j in (a, b))}
        if inj.cls in ("sign flip", "decimal shift x10", "decimal shift /10", "adjacent digits swapped"):
            tried.update(inj.entries)
            if hit:
                detected_entries.update(inj.entries)
        if hit:
            per[inj.cls][1] += 1
            loc[inj.cls][1] += 1
            for h in hit:
                detectors[inj.cls][h] = detectors[inj.cls].get(h, 0) + 1
            exact = bool(named) and (named <= planted if inj.swap is not None or inj.cls ==
                                     "wrong g for the unit system" else named == planted)
            loc[inj.cls][2] += exact
            extra = named - planted
            loc[inj.cls][3] += bool(extra)
            loc[inj.cls][4] += len(extra)
        else:
            undetected.append(inj)
    return PowerResult(per_class={c: tuple(v) for c, v in per.items()}, undetected=undetected,
                       uncovered=sorted(tried - detected_entries), detectors=detectors,
                       baseline_fail=[k for k, v in base_v.items() if v == "fail"],
                       localization={c: tuple(v) for c, v in loc.items()})


@dataclass
class LocalizationStudy:
    """Planted errors in the gravity and kinematic entries, k at a time, and what the review names.

    Attributes
    ----------
    k : int
        Errors planted at once.
    injected, detected, exact : int
        Cases; cases with a new failure; cases whose new failures name exactly the planted entries.
    all_named : int
        Cases whose planted entries are all named (at most ``collateral_max`` correct ones beside them).
    with_collateral : int
        Cases with at least one correct entry named.
    collateral : int
        Correct entries named, in all.
    collateral_max : int
        Most correct entries named in one case.
    """

    k: int
    injected: int = 0
    detected: int = 0
    exact: int = 0
    all_named: int = 0
    with_collateral: int = 0
    collateral: int = 0
    collateral_max: int = 0


def localization_study(model: LinearModel, k: int = 1, samples: int | None = None, seed: int = 0,
                       classes: Sequence[str] = ("sign flip", "decimal shift x10", "decimal shift /10",
                                                 "adjacent digits swapped")) -> LocalizationStudy:
    """Plant ``k`` errors at once into distinct gravity and kinematic entries (every single error for ``k = 1``;
    ``samples`` random combinations, seeded, for ``k > 1``) and count what the review names."""
    states = list(model.states)
    gk = [(states.index(r), states.index(c)) for r, c in ENTRY_TERMS if r in states and c in states]
    singles = [inj for inj in injections(model, classes, only=gk)]
    _, base = run_checks(model)
    base_v = {c.id: c.verdict for c in base.checks}
    if k == 1:
        combos = [(inj,) for inj in singles]
    else:
        rng = np.random.default_rng(seed)
        combos = []
        by_entry = {}
        for inj in singles:
            by_entry.setdefault(inj.entries[0], []).append(inj)
        ents = sorted(by_entry)
        if len(ents) < k:
            return LocalizationStudy(k)
        for _ in range(samples or 100):
            pick = rng.choice(len(ents), size=k, replace=False)
            combos.append(tuple(by_entry[ents[p]][rng.integers(len(by_entry[ents[p]]))] for p in pick))
    st = LocalizationStudy(k)
    for combo in combos:
        A = model.A.copy()
        for inj in combo:
            (i, j), = inj.entries
            A[i, j] = inj.A[i, j]
        mod = _planted_copy(model, Injection("planted", "", (), A))
        st.injected += 1
        try:
            _, log = run_checks(mod)
        except (ValueError, np.linalg.LinAlgError):
            st.detected += 1
            continue
        hit, named = _named(log, base_v)
        planted = {(states[i], states[j]) for inj in combo for i, j in inj.entries}
        if hit:
            st.detected += 1
        extra = named - planted
        st.exact += named == planted
        st.all_named += planted <= named
        st.with_collateral += bool(extra)
        st.collateral += len(extra)
        st.collateral_max = max(st.collateral_max, len(extra))
    return st


def inject(model: LinearModel, changes: dict, title: str | None = None) -> LinearModel:
    """A copy of ``model`` with entries of A replaced: ``{(row, col): value}`` by state names (planted errors)."""
    A = model.A.copy()
    for (r, c), v in changes.items():
        A[model.index(r), model.index(c)] = v
    return replace(copy.deepcopy(model), A=A, title=title or model.title)

