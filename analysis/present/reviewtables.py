"""Rows of the model review's tables: the robust trim's observations with their status, the top detectors."""

from __future__ import annotations

from analysis.present.display import user_text

__all__ = ["FIT_COLUMNS", "observation_status", "fit_rows", "top_detectors"]

#: Headers of the :func:`fit_rows` table.
FIT_COLUMNS = ["observation", "derivative or unit", "in the file", "implied by the consistent trim", "residual",
               "allowance", "residual / allowance", "status", "error class"]


def observation_status(est, key) -> str:
    """The status of one observation in the robust trim fit.

    Parameters
    ----------
    est : analysis.review.TrimEstimate
        The review's trim estimate.
    key : tuple
        The observation: a matrix entry ``(row, col)`` or ``("trim", "theta0")`` ...

    Returns
    -------
    str
        ``"at fault"``, ``"ambiguous"``, ``"consistent"`` or ``"inconsistent"``.
    """
    if key in est.at_fault:
        return "at fault"
    if key in est.ambiguous:
        return "ambiguous"
    return "consistent" if est.consistent.get(key, True) else "inconsistent"


def fit_rows(est, declared: dict) -> list[list]:
    """The gravity and kinematic entries and the declared trim against the trim the consistent set implies.

    Parameters
    ----------
    est : analysis.review.TrimEstimate
        The review's trim estimate (entries, observations, implied values, classes).
    declared : dict
        The file's declared trim values by name (their ``unit``), ``Review.declared``.

    Returns
    -------
    list of list
        One row per observation with :data:`FIT_COLUMNS`: in the file, implied, residual and allowance in the
        observation's unit [unit of the entry, or of the declared value].
    """
    T = user_text
    rows = [[f"({r},{c})", T(f"d{r}/d{c}"), a, f, a - f, t, abs(a - f) / t if t else 0.0,
             observation_status(est, (r, c)), T(est.classes.get((r, c), ""))] for r, c, a, f, t in est.entries]
    for k in ("theta0", "phi0", "g"):
        key = ("trim", k)
        if key in est.observations:
            o = est.observations[key]
            imp, u = est.implied[key]
            allow = o.tol + u
            rows.append([f"declared {k}", T(declared[k].unit), o.value / o.scale, imp / o.scale,
                         (o.value - imp) / o.scale, allow / o.scale, abs(o.value - imp) / allow if allow else 0.0,
                         observation_status(est, key), T(est.classes.get(key, ""))])
    return rows


def top_detectors(detectors: dict, k: int = 3) -> dict:
    """The checks that detect most planted errors, per error class.

    Parameters
    ----------
    detectors : dict
        Error class -> check id -> number of planted errors it detected [-] (``CheckPower.detectors``).
    k : int
        How many per class [-].

    Returns
    -------
    dict
        Error class -> ``[(check id, count), ...]``, most first (ties in the given order).
    """
    return {c: sorted(d.items(), key=_most_first)[:k] for c, d in detectors.items()}


def _most_first(item) -> float:
    return -item[1]
