"""Check power: transcription errors planted in a model, and which the review's checks detect and localize.

The fast route (the default of :func:`check_power`) does not re-run the whole review on every planted copy. A
planted copy differs from the model as given in a few entries of A; only the checks that can see those entries are
re-evaluated, and every other check keeps the verdict it has on the model as given:

* an entry that feeds the trim (a gravity, kinematic or velocity entry, or any entry of the sanity table other
  than a structural zero; for a swap, any entry of the swapped rows or columns): the trim and the sanity table are
  re-run (:func:`~analysis.review.sections.review_trim`, :func:`~analysis.review.sections.review_sanity`), and the
  published values; the sign checks too when the flight regime changed, else as below;
* any other entry (aerodynamic derivatives, extra states, structural zeros):

  - the sign checks of Sect. 3.4, each from its own entry and its reference entry, of A or of the quasi-static
    reduction. A planted rigid-body entry moves only that entry of the reduction (``A_rr - A_re A_ee^-1 A_er``:
    the product is unchanged and is reused); an entry of the extra rows or columns changes the whole reduction,
    which is recomputed (a solve, no eigenvalues). Only a sign check whose values moved is judged again;
  - the structural zeros together (``sanity.zeros``): every entry moves the eigenvalues, so the shift is recomputed
    for every copy that has a non-zero structural zero (and is 0 without one, with no eigenvalue computed);
  - the published values that depend on A (eigenvalues and mode properties, PBH claims, a derivative at a planted
    entry), with the modes recomputed only then; a published trim term depends on the trim alone;
* never re-evaluated: the structure checks (the planted values are finite; a non-finite one is reviewed in full),
  and ``modes.extra_named``: a mode carried by the extra states is named by :func:`analysis.numerics.modes.extra_mode_name`,
  whose names end in " mode" and are never a rigid-body signature name, so its verdict is the same for every A
  (:data:`STRUCTURAL` checks that premise). ``errata.all_used`` is judged again when the trim section's check ids
  may have changed.

Under rules other than the defaults (:func:`analysis.base.config.rules`) every copy is reviewed in full. The results
are identical to the full re-run (``check_power(model, route="full")``), which ``tests/test_fast_power.py`` shows
on the proof models. Where a study is too large, :func:`check_power` samples the planted errors (``samples`` per
class, seeded): each fraction then comes with its Wilson score interval (:meth:`PowerResult.interval`).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from analysis.base.checks import CheckLog, verdict_of
from analysis.base.config import EXTRA_SHARE, REVIEW_RULES, ZEROS_SHIFT
from analysis.io import LinearModel
from analysis.helicopter.derivatives import STATE_OF_ROW, expected_sign, load_claims, near_zero_fraction, sign_holds
from analysis.numerics.modes import REVIEW_SIGNATURES, SIGNATURES, modal_analysis
from analysis.base.states import GRAVITY_ENTRIES, VELOCITY_ENTRIES, rigid_and_extra
from analysis.review.trimfit import ENTRY_TERMS, swap_adjacent_digits, trim_memo
from analysis.base.units import UNIT_SYSTEMS
from analysis.review.entries import entry_tolerance, printed_text
from analysis.review.inference import effective_A
from analysis.review.sections import (ErrataLog, Review, review_controllability, review_published, review_sanity,
                                      review_signs, review_trim, run_checks, zeros_shift)

__all__ = ["ERROR_CLASSES", "Injection", "injections", "PowerResult", "check_power", "LocalizationStudy",
           "localization_study", "inject", "Planted", "planted_errors", "materialize", "wilson", "FastPower",
           "STRUCTURAL"]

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
    sampled : dict
        ``{class: (population, planted)}`` when the planted errors were sampled (:func:`check_power` with
        ``samples``); empty for a complete study.
    """

    per_class: dict
    undetected: list
    uncovered: list
    detectors: dict
    baseline_fail: list
    localization: dict = field(default_factory=dict)
    sampled: dict = field(default_factory=dict)

    def interval(self, cls: str, what: str = "detected") -> tuple[float, float]:
        """95 % Wilson score interval [-] of the fraction of ``cls`` detected (``what="detected"``) or localized
        exactly (``"exact"``); for a complete study of the class the fraction itself, twice."""
        n, d, l, _, _ = self.localization[cls]
        k = d if what == "detected" else l
        pop, planted = self.sampled.get(cls, (n, n))
        if planted >= pop:
            f = k / n if n else float("nan")
            return f, f
        return wilson(k, n)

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


def _rerun_all(model: LinearModel, classes: Sequence[str] = ERROR_CLASSES) -> PowerResult:
    """The full route of :func:`check_power`. Inject every error of :func:`injections` and re-run :func:`run_checks`: an injection is detected when a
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


#: Whether the premise for leaving ``modes.extra_named`` out holds: no rigid-body mode name ends in " mode".
STRUCTURAL = not any(n.endswith(" mode") or " mode #" in n for n in (*REVIEW_SIGNATURES, *SIGNATURES, "unnamed"))
#: Published kinds whose value depends on the modes (all of A).
MODE_KINDS = ("eigenvalue", "frequency", "damping", "time_constant", "period", "mode", "stable")
#: Largest condition number of the extra states' block for which :func:`~analysis.review.sections.quasi_static` reduces.
_QS_COND = 1e12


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
    n = A.shape[0]
    out = []
    nz = [(i, j) for i in range(n) for j in range(n) if A[i, j] != 0.0 and (only is None or (i, j) in only)]
    for i, j in nz:
        w = f"({i + 1},{j + 1})"
        for cls, f in (("sign flip", -1.0), ("decimal shift x10", 10.0), ("decimal shift /10", 0.1)):
            if cls in classes:
                out.append(Planted(cls, w, ((i, j),), float(A[i, j] * f)))
        if "adjacent digits swapped" in classes:
            for k, y in [(k, y) for k, y in swap_adjacent_digits(printed_text(model, i, j)) if k <= digits - 1]:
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


def wilson(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a fraction ``k / n`` [-] (95 % for the default ``z``); ``(nan, nan)`` for n = 0."""
    if n <= 0:
        return float("nan"), float("nan")
    p = k / n
    d = 1.0 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z / d * math.sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n))
    return max(0.0, c - h), min(1.0, c + h)


class FastPower:
    """What the model as given found, and the dependencies of its checks on the entries of A (see the module
    docstring). :meth:`evaluate` returns the new failures of a planted copy and the entries they name."""

    def __init__(self, model):
        self.model = model
        self.rv, base = run_checks(model)
        self.base = base
        self.base_v = {c.id: c.verdict for c in base.checks}
        self.order = {c.id: k for k, c in enumerate(base.checks)}
        self.prefix = f"{base.chapter}." if base.chapter else ""
        self.errata = dict(model.meta.get("errata") or {})
        states = self.states = list(model.states)
        idx = {s: k for k, s in enumerate(states)}
        n = len(states)
        self.default_rules = REVIEW_RULES == {"trim_fit": "robust", "precision": "printed"}
        # entries that feed the trim, or that the sanity table judges against it
        T = {(idx[r], idx[c]) for r, c in (*ENTRY_TERMS, *VELOCITY_ENTRIES) if r in idx and c in idx}
        table = self.rv.sanity
        self.zero_pos = []
        if table is not None:
            for e in table.entries:
                if e.kind == "zero":
                    self.zero_pos.append((e.i, e.j))
                else:
                    T.add((e.i, e.j))
        self.trim_mask = np.zeros((n, n), bool)
        for i, j in T:
            self.trim_mask[i, j] = True
        # the quasi-static reduction and the product it subtracts
        rigid, extra = rigid_and_extra(states)
        self.r = [idx[s] for s in rigid]
        self.e = [idx[s] for s in extra]
        self.rpos = {k: m for m, k in enumerate(self.r)}
        self.X = None
        A = model.A
        if self.e and self.r and self.rv.reduction is not None:
            Aee = A[np.ix_(self.e, self.e)]
            self.X = A[np.ix_(self.r, self.e)] @ np.linalg.solve(Aee, A[np.ix_(self.e, self.r)])
            self.Ared = A[np.ix_(self.r, self.r)] - self.X
            if not np.array_equal(self.Ared, self.rv.reduction.A):
                self.X = None  # (never expected: the reduction is recomputed for every copy then)
        self.has_reduction = self.rv.reduction is not None
        # the sign checks that ran: (id, row, col, expected, reference column or None)
        frac, _ = near_zero_fraction()
        self.frac = frac
        rotation = {"counter-clockwise": 1.0, "clockwise": -1.0}.get(model.rotor_rotation)
        self.signs = []
        for c in load_claims():
            if c.is_control:
                continue
            r, col = STATE_OF_ROW[c.row], c.column
            if r not in idx or col not in idx:
                continue
            exp = getattr(c, self.rv.flight)
            if not exp or (c.rotation_dependent and rotation is None):
                continue
            ref = None
            if exp == "~0":
                ref = c.near_zero_reference[1:]
                if ref not in idx:
                    continue
            cid = f"sign.{c.key}"
            if self.prefix + cid not in self.order:
                continue
            self.signs.append((self.prefix + cid, cid, idx[r], idx[col], expected_sign(c, self.rv.flight, rotation or 1.0), ref and
                               idx[ref]))
        self.base_sign_vals = self._sign_values(A, self.rv.reduction.A if self.has_reduction else None)
        # published values that depend on A
        pub = [p for p in model.published if p.kind != "trim_term"]
        self.pub_modes = any(p.kind in MODE_KINDS or p.mode for p in pub)
        self.pub_pbh = any(p.kind in ("controllable", "observable") for p in pub)
        self.pub_entries = {(idx[p.entry[0]], idx[p.entry[1]]) for p in pub if p.kind == "derivative" and
                            p.matrix == "A"}
        self.pub = pub
        self.extra_named = any(c.id == "modes.extra_named" for c in base.checks)

    # ------------------------------------------------------------------------------------------------ pieces
    def _value(self, A, Ared, i, j):
        if Ared is not None:
            return float(Ared[self.rpos[i], self.rpos[j]])
        return float(A[i, j])

    def _sign_values(self, A, Ared):
        return [(self._value(A, Ared, i, j), None if ref is None else self._value(A, Ared, i, ref))
                for _, _, i, j, _, ref in self.signs]

    def _reduction(self, A, D):
        """The reduced A of the planted copy (None when the model has none or its extra block is singular)."""
        if not (self.e and self.r):
            return None
        e, r = self.e, self.r
        if self.X is not None and all(i in self.rpos and j in self.rpos for i, j in D):
            Ared = self.Ared.copy()
            for i, j in D:
                Ared[self.rpos[i], self.rpos[j]] = A[i, j] - self.X[self.rpos[i], self.rpos[j]]
            return Ared
        Aee = A[np.ix_(e, e)]
        if np.linalg.cond(Aee) > _QS_COND:
            return None
        return A[np.ix_(r, r)] - A[np.ix_(r, e)] @ np.linalg.solve(Aee, A[np.ix_(e, r)])

    def _changed(self, p: Planted, A):
        """Entries of A that differ (or whose accuracy moved: every entry of swapped rows or columns)."""
        n = A.shape[0]
        if p.swap is not None:
            axis, a, b = p.swap
            return [(a, k) for k in range(n)] + [(b, k) for k in range(n)] if axis == 0 else \
                [(k, a) for k in range(n)] + [(k, b) for k in range(n)]
        return list(p.entries)

    def full(self, inj: Injection):
        mod = _planted_copy(self.model, inj)
        try:
            _, log = run_checks(mod)
            hit, named = _named(log, self.base_v)
            return [c.id for c in hit], named
        except (ValueError, np.linalg.LinAlgError) as exc:
            return [f"review refused: {type(exc).__name__}"], set()

    def evaluate(self, p: Planted):
        """``(ids of the new failures in log order, entries they name as state-name pairs)``."""
        inj = materialize(self.model, p)
        A = inj.A
        D = self._changed(p, A)
        if not self.default_rules or not STRUCTURAL or not all(np.isfinite(A[i, j]) for i, j in D):
            return self.full(inj)
        try:
            if any(self.trim_mask[i, j] for i, j in D):
                new = self._trim_changed(inj, D)
            else:
                new = self._incremental(inj, D)
        except (ValueError, np.linalg.LinAlgError):
            return self.full(inj)
        st = self.states
        hits = [cid for cid, (v, _) in new.items() if v == "fail" and self.base_v.get(cid) != "fail"]
        named = {tuple(x) for cid in hits for x in new[cid][1]}
        return hits, {(st[i], st[j]) if isinstance(i, (int, np.integer)) else (i, j) for i, j in named}

    def _trim_changed(self, inj: Injection, D):
        """A planted entry that feeds the trim: the trim, the sanity table and the published values re-run (the
        signs as well when the flight regime changed, else only those whose values moved); the modes and the
        structure keep theirs. Returns the re-evaluated checks in the review's order."""
        mod = _planted_copy(self.model, inj)
        rv = Review(model=mod, structure=self.rv.structure)
        scratch = CheckLog("review")
        el = ErrataLog(scratch, self.model.meta.get("errata"))
        review_trim(rv, el)
        review_sanity(rv, el)
        new = {c.id: (c.verdict, [tuple(x) for x in (c.entries or [])]) for c in scratch.checks}
        replaced = ("trim.", "sanity.")
        if rv.flight != self.rv.flight:
            n0 = len(scratch.checks)
            review_signs(rv, el)
            new.update({c.id: (c.verdict, [tuple(x) for x in (c.entries or [])]) for c in scratch.checks[n0:]})
            replaced += ("sign.",)
        else:
            new.update(self._signs(inj.A, D))
        rv.modes = self.rv.modes
        if self.pub_modes:
            rigid, extra = rigid_and_extra(mod.states)
            rv.modes = modal_analysis(effective_A(mod, rv.trim), mod.states, REVIEW_SIGNATURES, extra=extra or None,
                                      extra_share=EXTRA_SHARE)
        if self.pub_pbh:
            review_controllability(rv, el)
        n0 = len(scratch.checks)
        review_published(rv, el)
        new.update({c.id: (c.verdict, [tuple(x) for x in (c.entries or [])]) for c in scratch.checks[n0:]})
        aid = self.prefix + "errata.all_used"
        if aid in self.order:
            pre = self.prefix
            kept = {c.id[len(pre):] for c in self.base.checks if not c.id[len(pre):].startswith(replaced)}
            logged = kept | {c.id[len(pre):] for c in scratch.checks}
            new[aid] = ("fail" if set(self.errata) - logged else "pass", [])
        return new

    def _signs(self, A, D) -> dict:
        """The sign checks whose values moved, judged again (in the review's order)."""
        new = {}
        if not self.signs:
            return new
        # (None: no extra states, or the copy's extra block is singular: the file's entries are judged)
        vals = self._sign_values(A, self._reduction(A, D))
        for (cid, local, i, j, e, ref), v, v0 in zip(self.signs, vals, self.base_sign_vals):
            if v == v0:
                continue
            holds = sign_holds(v[0], e, v[1], self.frac)
            new[cid] = (verdict_of(holds, self.errata.get(local))[0], [(i, j)])
        return new

    def _incremental(self, inj: Injection, D):
        A = inj.A
        new = {}
        # the structural zeros together (the sanity section, before the signs)
        zid = self.prefix + "sanity.zeros"
        if self.zero_pos and zid in self.order:
            zeros = [(i, j) for i, j in self.zero_pos if A[i, j] != 0.0]
            mod = replace(self.model, A=A)
            if zeros:
                Aeff = effective_A(mod, self.rv.trim)
                shift = zeros_shift(Aeff, zeros)
                ok = shift < ZEROS_SHIFT
                judged = zeros
                if not ok:
                    judged = [(i, j) for i, j in zeros if zeros_shift(Aeff, [(i, j)]) >= ZEROS_SHIFT] or zeros
            else:
                ok, judged = True, []
            new[zid] = (verdict_of(ok, self.errata.get("sanity.zeros"))[0], judged)
        new.update(self._signs(A, D))
        # published values that depend on A
        if self.pub and (self.pub_modes or self.pub_pbh or any(d in self.pub_entries for d in D)):
            mod = replace(self.model, A=A, published=self.pub)
            rv = replace(self.rv, model=mod)
            if self.pub_modes:
                rigid, extra = rigid_and_extra(mod.states)
                rv.modes = modal_analysis(effective_A(mod, rv.trim), mod.states, REVIEW_SIGNATURES,
                                          extra=extra or None, extra_share=EXTRA_SHARE)
            if self.pub_pbh:
                rv.controllability = {}
                review_controllability(rv, CheckLog("scratch"))
            scratch = CheckLog("review")
            review_published(rv, ErrataLog(scratch, self.model.meta.get("errata")))
            for c in scratch.checks:
                new[c.id] = (c.verdict, [tuple(x) for x in (c.entries or [])])
        return new


@trim_memo()  # the robust trims of this study's planted copies are reused within it, never after it
def check_power(model, classes: Sequence[str] = ERROR_CLASSES, *, route: str = "fast", samples: int | None = None,
                seed: int = 0) -> PowerResult:
    """Plant every error of :func:`planted_errors` (or, with ``samples``, at most that many per class, drawn
    without replacement with ``numpy.random.default_rng(seed)``) and count what the review's checks detect and
    localize, as the full route defines it (:func:`_rerun_all`).

    Parameters
    ----------
    model : LinearModel
    classes : sequence of str
    route : {"fast", "full"}
        ``"fast"`` re-evaluates only the checks that can see the planted entries (module docstring); ``"full"``
        re-runs the whole review on every copy (:func:`run_checks`). Both give the same result.
    samples : int, optional
        Planted errors per class; ``None`` plants them all.
    seed : int

    Returns
    -------
    PowerResult
        Its ``undetected`` injections carry no matrix (``A`` is None; :func:`materialize` of the same planted
        error rebuilds it). With ``sampled`` ``{class: (population, planted)}`` when sampled (fractions then come with
        :meth:`PowerResult.interval`).
    """
    if route not in ("fast", "full"):
        raise ValueError(f"route must be 'fast' or 'full', not {route!r}")
    if route == "full" and samples is None:
        return _rerun_all(model, classes)
    fp = FastPower(model)
    every = planted_errors(model, classes)
    sampled = {}
    if samples is not None:
        rng = np.random.default_rng(seed)
        by = {c: [p for p in every if p.cls == c] for c in classes}
        pick = []
        for c in classes:
            pop = by[c]
            k = min(len(pop), samples)
            sampled[c] = (len(pop), k)
            chosen = set(rng.choice(len(pop), size=k, replace=False).tolist()) if k < len(pop) else set(range(k))
            pick += [p for m, p in enumerate(pop) if m in chosen]
        order = {id(p): k for k, p in enumerate(every)}
        every = sorted(pick, key=lambda p: order[id(p)])
    per = {c: [0, 0] for c in classes}
    loc = {c: [0, 0, 0, 0, 0] for c in classes}
    undetected, detectors = [], {c: {} for c in classes}
    detected_entries, tried = set(), set()
    states = fp.states
    for p in every:
        per[p.cls][0] += 1
        loc[p.cls][0] += 1
        if route == "full":
            hit, named = fp.full(materialize(model, p))
        else:
            hit, named = fp.evaluate(p)
        planted = {(states[i], states[j]) for i, j in p.entries}
        if p.swap is not None:
            axis, a, b = p.swap
            planted = {(states[i], states[j]) for i in range(len(states)) for j in range(len(states))
                       if (i in (a, b) if axis == 0 else j in (a, b))}
        if p.cls in ("sign flip", "decimal shift x10", "decimal shift /10", "adjacent digits swapped"):
            tried.update(p.entries)
            if hit:
                detected_entries.update(p.entries)
        if hit:
            per[p.cls][1] += 1
            loc[p.cls][1] += 1
            for h in hit:
                detectors[p.cls][h] = detectors[p.cls].get(h, 0) + 1
            exact = bool(named) and (named <= planted if p.swap is not None or p.cls ==
                                     "wrong g for the unit system" else named == planted)
            loc[p.cls][2] += exact
            extra = named - planted
            loc[p.cls][3] += bool(extra)
            loc[p.cls][4] += len(extra)
        else:
            # (the record without its matrix: 19 000 copies of a 120-state A are 2 GB; materialize rebuilds one)
            undetected.append(Injection(p.cls, p.where, p.entries, None, p.swap))
    return PowerResult(per_class={c: tuple(v) for c, v in per.items()}, undetected=undetected,
                       uncovered=sorted(tried - detected_entries), detectors=detectors,
                       baseline_fail=[k for k, v in fp.base_v.items() if v == "fail"],
                       localization={c: tuple(v) for c, v in loc.items()}, sampled=sampled)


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


@trim_memo()  # (as check_power's)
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

