"""Section 7: every value the model file publishes, held against the model."""

from __future__ import annotations

import numpy as np

from analysis.base.checks import CheckLog, safe_id
from analysis.base.tolerances import part60_tolerance
from analysis.helicopter.sanity import _propagated, expected_terms
from analysis.io import entry_factor, half_ulp
from analysis.review.sections.context import Review, _si

__all__ = ["review_published"]


def review_published(rv: Review, log: CheckLog) -> None:
    """Assert every published value of the file; a mismatch is an erratum when the file records one beside it.

    Parameters
    ----------
    rv : Review
        The review after :func:`review_modes` (and :func:`review_controllability` for controllability claims).
    log : CheckLog
        Where the checks go, one per published value.
    """
    m = rv.model
    modes = rv.modes
    states = list(m.states)
    for k, p in enumerate(m.published):
        cid = f"published.{safe_id(p.key)}"
        err = p.erratum or None
        q = p.quantity or p.kind
        tol = {"atol": p.atol, "rtol": p.rtol}
        if not (p.atol or p.rtol):
            tol = {"atol": half_ulp(p.value) if isinstance(p.value, (int, float, complex)) and
                   not isinstance(p.value, bool) else 0.0}
        if p.tolerance:  # a named tolerance: 14 CFR Part 60 App. C Table C2A (analysis.requirements)
            tol = {"atol": part60_tolerance(p.tolerance, p.kind, p.value)[0]}
            q = f"{q}, {p.tolerance} tolerance {part60_tolerance(p.tolerance, p.kind, p.value)[1]}"
        mode = None
        if p.mode and p.kind not in ("mode",):
            try:
                mode = modes[p.mode]
            except KeyError:
                log.property(cid, f"{q}: mode {p.mode!r} found", ", ".join(modes.names), False,
                             f"a mode named {p.mode!r}", source=p.source, erratum=err)
                continue
        if p.kind == "eigenvalue":
            if mode is not None:
                s = mode.eigenvalue
            else:
                ev = modes.eigenvalues
                s = ev[int(np.argmin(np.abs(ev - p.value)))]
            pub = p.value if (mode is None or p.value.imag >= 0) else p.value.conjugate()
            log.compare(cid, f"{q} (eigenvalue{' of the ' + p.mode if p.mode else ', nearest'}) [1/s]", complex(s),
                      complex(pub), source=p.source, unit=p.unit or "1/s", erratum=err, **tol)
        elif p.kind in ("frequency", "damping", "time_constant", "period"):
            attr = {"frequency": "wn", "damping": "zeta", "time_constant": "time_constant", "period": "period"}
            log.compare(cid, f"{q} ({p.kind} of the {p.mode}) [{p.unit}]", getattr(mode, attr[p.kind]), p.value,
                      source=p.source, unit=p.unit, erratum=err, **tol)
        elif p.kind == "mode":
            log.property(cid, f"{q or 'mode'}: a mode named {p.value!r} among the modes found",
                         ", ".join(md.label for md in modes), p.value in modes, f"contains {p.value!r}", source=p.source, erratum=err)
        elif p.kind == "stable":
            sel = [mode] if mode is not None else list(modes)
            val = all(md.stable for md in sel)
            what = f"the {p.mode}" if mode is not None else "every mode"
            log.property(cid, f"{q or 'stability'}: {what} stable (real part < 0)",
                         [md.eigenvalue.real for md in sel], val == p.value,
                         f"{'stable' if p.value else 'not stable'}", source=p.source, unit="1/s", erratum=err)
        elif p.kind in ("controllable", "observable"):
            pbh = rv.controllability.get("pbh")
            flag = None if pbh is None else getattr(pbh, p.kind)
            log.property(cid, f"{q or p.kind}: every mode {p.kind} (PBH test)", flag, flag is not None and
                         flag == p.value, f"{'yes' if p.value else 'no'}", source=p.source, erratum=err)
        elif p.kind == "derivative":
            M = m.file_matrix(p.matrix)  # a published derivative is in the file's own units, as its entries
            cols = states if p.matrix == "A" else list(m.inputs)
            i, j = states.index(p.entry[0]), cols.index(p.entry[1])
            log.compare(cid, f"{q or 'derivative'}: entry ({i + 1},{j + 1}) of {p.matrix}, d{p.entry[0]}/d{p.entry[1]} "
                      f"[{p.unit}]", float(M[i, j]), p.value, source=p.source, unit=p.unit, erratum=err,
                      entries=[tuple(p.entry)], **tol)
        elif p.kind == "trim_term":
            e = rv.sanity[p.entry] if rv.sanity is not None else None
            if e is None:
                continue
            # a published term was computed by the source from its own trim: compared at the declared trim (the
            # fit where the file declares none), within the rounding the declared values carry
            t, dd = _declared_first(rv)
            tt = expected_terms(t["theta0"], t["phi0"], t["U0"], t["V0"], t["W0"], t["g"])[p.entry]
            extra_tol = _propagated(t["theta0"], t["phi0"], t["U0"], t["V0"], t["W0"], t["g"], p.entry,
                                    dd["theta0"], dd["phi0"], dd["g"])
            f = float(entry_factor(m)[e.i, e.j])  # the term in the file's units, as the file publishes it
            log.compare(cid, f"{q or 'published term'}: {tt.label} for entry ({e.i + 1},{e.j + 1}) at the trim "
                      f"[{p.unit}]", p.value, tt.value / f, source=p.source, unit=p.unit, erratum=err,
                      atol=tol.get("atol", 0.0) + extra_tol / f, rtol=tol.get("rtol", 0.0), entries=[tuple(p.entry)])


def _declared_first(rv: Review) -> tuple[dict, dict]:
    """The trim with every declared value as declared (SI angles), and the uncertainty of each attitude and g:
    half a unit in the declared value's last digit (0 if exact), else the fit's bound."""
    t = dict(rv.trim)
    d = {}
    for k in ("theta0", "phi0", "g"):
        if k in rv.declared:
            p = rv.declared[k]
            t[k] = _si(p)
            d[k] = 0.0 if p.exact else half_ulp(p.value) * (np.pi / 180 if p.unit == "deg"
                                                                                   else 1.0)
        else:
            b = rv.estimate.bound.get(k, 0.0)
            d[k] = b if np.isfinite(b) else 0.0
    return t, d
