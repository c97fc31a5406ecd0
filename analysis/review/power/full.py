"""The full route of check power: the whole review re-run on every planted copy."""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.config import REVIEW_RULES
from analysis.io import LinearModel
from analysis.review.entries import entry_tolerance
from analysis.review.power.planting import ERROR_CLASSES, Injection, injections
from analysis.review.power.result import PowerResult, tally
from analysis.review.sections import run_checks

__all__ = []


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
    loc = {c: [0, 0, 0, 0, 0, 0] for c in classes}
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
            tally(loc[inj.cls], named, planted,
                  inj.swap is not None or inj.cls == "wrong g for the unit system")
        else:
            undetected.append(inj)
    return PowerResult(per_class={c: tuple(v) for c, v in per.items()}, undetected=undetected,
                       uncovered=sorted(tried - detected_entries), detectors=detectors,
                       baseline_fail=[k for k, v in base_v.items() if v == "fail"],
                       localization={c: tuple(v) for c, v in loc.items()})
