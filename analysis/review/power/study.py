"""Check power and the localization study: what the review detects and localizes of the planted errors."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.config import POWER_FULL_MAX_STATES, POWER_SAMPLES
from analysis.io import LinearModel
from analysis.review.power.fast import FastPower
from analysis.review.power.full import _named, _planted_copy, _rerun_all
from analysis.review.power.planting import ERROR_CLASSES, Injection, injections, materialize, planted_errors
from analysis.review.power.result import PowerResult, tally
from analysis.review.progress import steps
from analysis.review.sections import run_checks
from analysis.review.trimfit import ENTRY_TERMS, trim_memo

__all__ = ["check_power", "power_samples", "LocalizationStudy", "localization_study"]


def power_samples(model) -> int | None:
    """How many errors per class a review plants in A: all of them (None) up to
    :data:`analysis.base.config.POWER_FULL_MAX_STATES` states, a seeded sample of
    :data:`analysis.base.config.POWER_SAMPLES` per class past it.

    Parameters
    ----------
    model : LinearModel
        The model reviewed.

    Returns
    -------
    int or None
        The ``samples`` argument of :func:`check_power`.
    """
    return None if len(model.states) <= POWER_FULL_MAX_STATES else POWER_SAMPLES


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
    loc = {c: [0, 0, 0, 0, 0, 0] for c in classes}
    undetected, detectors = [], {c: {} for c in classes}
    detected_entries, tried = set(), set()
    states = fp.states
    for p in steps(every, "check power", "planted errors"):  # (progress to the build, never the page)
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
            tally(loc[p.cls], named, planted,
                  p.swap is not None or p.cls == "wrong g for the unit system")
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
    only_correct : int
        Cases whose new failures name correct entries only (no planted one).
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
    only_correct: int = 0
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
        st.only_correct += bool(named) and not (named & planted)
        st.collateral += len(extra)
        st.collateral_max = max(st.collateral_max, len(extra))
    return st
