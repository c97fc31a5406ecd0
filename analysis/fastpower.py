"""Check power without re-running the whole review on every planted copy.

A planted copy differs from the model as given in a few entries of A. Only the checks that can see those entries
change, and they are re-evaluated; every other check keeps the verdict it has on the model as given:

* an entry that feeds the trim (a gravity, kinematic or velocity entry, or any entry of the sanity table other
  than a structural zero: these carry theta0, phi0, g and the trim velocities, and through them the flight regime
  and every check after the trim), a non-finite value, or a rule other than the defaults: the copy is reviewed in
  full (:func:`analysis.review.run_checks`), as before;
* otherwise (aerodynamic derivatives, extra states, structural zeros):

  - the sign checks of Sect. 3.4, each from its own entry and its reference entry, of A or of the quasi-static
    reduction. A planted rigid-body entry moves only that entry of the reduction (``A_rr - A_re A_ee^-1 A_er``:
    the product is unchanged and is reused); an entry of the extra rows or columns changes the whole reduction,
    which is recomputed (a solve, no eigenvalues). Only a sign check whose values moved is judged again;
  - the structural zeros together (``sanity.zeros``): every entry moves the eigenvalues, so the shift is recomputed
    for every copy that has a non-zero structural zero (and is 0 without one, with no eigenvalue computed);
  - the published values that depend on A (eigenvalues and mode properties, PBH claims, a derivative at a planted
    entry), with the modes recomputed only then; a published trim term depends on the trim alone;
  - ``modes.extra_named`` is not re-evaluated: a mode carried by the extra states is named by
    :func:`analysis.modes.extra_mode_name`, whose names end in " mode" (never a rigid-body signature name), so its
    verdict is the same for every A (:data:`STRUCTURAL` checks the premise; the test compares both routes);
  - the structure, trim and sanity-entry checks and ``errata.all_used`` keep their verdicts.

The results are identical to the full re-run (``route="full"``), which ``tests/test_fast_power.py`` shows on the
proof models. Where a study is too large, :func:`check_power` samples the planted errors (``samples`` per class,
seeded): each fraction then comes with its Wilson score interval (:func:`wilson`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from .checks import CheckLog, verdict_of
from .modelfile import rigid_and_extra
from .modes import SIGNATURES, modal_analysis
from .review import (DEFAULTS, ERROR_CLASSES, EXTRA_SHARE, GRAVITY_ENTRIES, REVIEW_SIGNATURES, VELOCITY_ENTRIES,
                     ZEROS_SHIFT, ErrataLog, Injection, PowerResult, _named, _planted_copy, effective_A,
                     printed_text, review_controllability, review_published, run_checks, zeros_shift)
from .trimfit import ENTRY_TERMS, swap_adjacent_digits
from .modelfile import UNIT_SYSTEMS

__all__ = ["Planted", "planted_errors", "materialize", "check_power", "wilson", "STRUCTURAL", "FastPower"]

#: Whether the premise for leaving ``modes.extra_named`` out holds: no rigid-body mode name ends in " mode".
STRUCTURAL = not any(n.endswith(" mode") or " mode #" in n for n in (*REVIEW_SIGNATURES, *SIGNATURES, "unnamed"))
#: Published kinds whose value depends on the modes (all of A).
MODE_KINDS = ("eigenvalue", "frequency", "damping", "time_constant", "period", "mode", "stable")
#: Largest condition number of the extra states' block for which :func:`analysis.review.quasi_static` reduces.
_QS_COND = 1e12


@dataclass(frozen=True)
class Planted:
    """One planted error, without its matrix (built on demand by :func:`materialize`).

    Attributes
    ----------
    cls, where : str
        Error class and where, as :class:`analysis.review.Injection`.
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
    """The errors of :func:`analysis.review.injections`, in the same order, without a copy of A each (a 120-state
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
    """The :class:`analysis.review.Injection` of a planted error (its A built as :func:`injections` builds it)."""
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
        from .derivatives import STATE_OF_ROW, expected_sign, load_claims, near_zero_fraction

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
        self.default_rules = DEFAULTS == {"trim_fit": "robust", "precision": "printed"}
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
        from .review import Review, review_sanity, review_signs, review_trim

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
        from .derivatives import sign_holds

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


def check_power(model, classes: Sequence[str] = ERROR_CLASSES, *, route: str = "fast", samples: int | None = None,
                seed: int = 0) -> PowerResult:
    """Plant every error of :func:`planted_errors` (or, with ``samples``, at most that many per class, drawn
    without replacement with ``numpy.random.default_rng(seed)``) and count what the review's checks detect and
    localize, as :func:`analysis.review.check_power` defines it.

    Parameters
    ----------
    model : LinearModel
    classes : sequence of str
    route : {"fast", "full"}
        ``"fast"`` re-evaluates only the checks that can see the planted entries (module docstring); ``"full"``
        re-runs the whole review on every copy. Both give the same result.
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
    res = PowerResult(per_class={c: tuple(v) for c, v in per.items()}, undetected=undetected,
                      uncovered=sorted(tried - detected_entries), detectors=detectors,
                      baseline_fail=[k for k, v in fp.base_v.items() if v == "fail"],
                      localization={c: tuple(v) for c, v in loc.items()})
    if sampled:
        res.sampled = sampled
    return res
