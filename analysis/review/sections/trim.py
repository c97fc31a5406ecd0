"""Section 2: the trim inferred from the gravity and kinematic entries, the velocity terms, the declared trim."""

from __future__ import annotations

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.config import G_RTOL, HOVER_SPEED, REVIEW_RULES, VELOCITY_AGREEMENT, flight_regime
from analysis.base.states import GRAVITY_ENTRIES
from analysis.base.units import FT, UNIT_SYSTEMS
from analysis.io import half_ulp
from analysis.review.entries import standard_g
from analysis.review.eulerform import NOT_EULER
from analysis.review.inference import TrimEstimate, infer_trim, trim_from_values
from analysis.review.sections.context import Review, _si
from analysis.review.trimfit import ENTRY_TERMS

__all__ = ["review_trim"]


def _fault_note(key, est: TrimEstimate, unit: str = "") -> str:
    """"(u,theta) reads -98.081; the other 8 observations imply -9.808 (ratio 10.0): a decimal shift x10"."""
    o = est.observations[key]
    imp, u = est.implied[key]
    name = (f"({key[0]},{key[1]})" if key[0] != "trim" else "standard gravity of the unit system"
            if key[1] == "g_standard" else f"declared {key[1]}")
    shown = o.value / (o.scale or 1.0)
    imp_shown = imp / (o.scale or 1.0)
    n_ok = len(est.observations) - len(est.at_fault) - len(est.ambiguous)
    ratio = o.value / imp if imp else float("inf")
    cls = est.classes.get(key, "")
    amb = (" (ambiguous: the largest consistent sets leave out different observations among "
           + ", ".join(f"({k[0]},{k[1]})" if k[0] != "trim" else "standard g" if k[1] == "g_standard" else
                       f"declared {k[1]}" for k in est.ambiguous)
           + ")") if key in est.ambiguous else ""
    who = (f"the other {n_ok} observations (the largest consistent set)" if not est.ambiguous else
           f"the {n_ok} observations common to every largest consistent set")
    return (f"{name} reads {o.text or f'{shown:.6g}'}; {who} imply "
            f"{imp_shown:.6g} ± {u / (o.scale or 1.0):.2g}{(' ' + unit) if unit else ''} (ratio {ratio:.4g})"
            + (f": {cls}" if cls else ": consistent with them within that looser uncertainty"
               if est.consistent.get(key, False) else ": no known error class matches") + amb)


def _deciders(rv: Review, est: TrimEstimate) -> str:
    """The observations the model lacks that would tell ambiguous ones apart: one more carrier of a fitted
    parameter ("a declared theta0 or g, or a lateral gravity entry"); "" when the model lacks none."""
    states = set(rv.model.states)
    free = [k for k in ("theta0", "phi0", "g") if k not in est.fixed]
    dec = [k for k in free if ("trim", k) not in est.observations]
    words = []
    if dec:
        words.append("a declared " + (" or ".join(dec) if len(dec) < 3 else f"{dec[0]}, {dec[1]} or {dec[2]}"))
    if not {"v", "phi"} <= states:
        words.append("a lateral gravity entry (the states v and phi, eqs. (3.10)-(3.11))")
    else:
        lack = [f"({r},{c})" for r, c in ENTRY_TERMS if (r, c) not in est.observations and r in states
                and c in states]
        if lack:
            words.append("the entr" + ("y " if len(lack) == 1 else "ies ") + ", ".join(lack))
    return ", or ".join(words)


def review_trim(rv: Review, log: CheckLog) -> TrimEstimate:
    """Infer the trim; check the fit's residuals, g against the unit system and every declared trim value.

    The declared trim values take part in the robust fit as observations of their own (half a unit in their
    printed digit; exact ones exactly): a declared value that the matrix contradicts is named at fault, and the
    trim used by the later sections is the fit of the consistent observations. Velocities not declared come from
    the velocity terms (or are 0 when the convention excludes them, said in ``trim_source``). When the kinematic
    rows are not those of Euler angles (``rv.structure.not_euler``, :mod:`analysis.review.eulerform`) the trim is
    not inferred and its checks are not made (``rv.not_applicable`` says so); the declared values, else 0 and
    standard gravity, are used below.

    Parameters
    ----------
    rv : Review
        The review so far (its ``model``); ``declared``, ``estimate``, ``trim``, ``trim_source`` and ``flight``
        are set.
    log : CheckLog
        Where the checks go.

    Returns
    -------
    TrimEstimate
        The inferred trim (also ``rv.estimate``).
    """
    m = rv.model
    declared = trim_from_values(m)
    rv.declared = declared
    not_euler = rv.structure is not None and rv.structure.not_euler
    if not_euler:  # the entries do not carry the trim: nothing is fitted, no gravity or kinematic entry judged
        est = infer_trim(m, declared, not_inferred=NOT_EULER)
        rv.not_applicable["the trim inference (trim.fit_residuals, trim.g_unit_system, trim.declared_*), the "
                          "gravity and kinematic entries (sanity.<row>.<col>) and the kinematic rows' zeros in "
                          "sanity.zeros"] = NOT_EULER
    else:
        est = infer_trim(m, declared if REVIEW_RULES["trim_fit"] == "robust" else None)
    rv.estimate = est
    g_std = standard_g(m)
    sys = UNIT_SYSTEMS[m.units]
    entry_keys = [(r, c) for r, c, *_ in est.entries]
    used = ", ".join(f"({r},{c})" for r, c in entry_keys)
    if est.entries:
        sus = est.suspects if est.majority else entry_keys
        faults = [k for k in est.at_fault + est.ambiguous]
        n_obs = len(est.observations) if est.rule == "robust" else len(est.entries)
        if est.rule == "robust":
            what = (f"gravity and kinematic entries {used}" + (" and the declared trim" if n_obs > len(est.entries)
                                                               else "") +
                    f": observations that one trim does not explain within their accuracy [-] (largest "
                    f"residual / allowance {est.max_residual_ratio:.3g})")
            if faults and est.majority:
                what += "; " + "; ".join(("ambiguous: " if k in est.ambiguous else "at fault: ") + _fault_note(k, est)
                                         for k in faults)
            elif not est.majority and est.reason:
                what += f"; not localized: {est.reason}"
                if est.not_localized:
                    what += ("; every entry is ambiguous (any one of them may be the wrong one)"
                             + (f"; {_deciders(rv, est)} would decide" if _deciders(rv, est) else ""))
            elif est.ambiguous and _deciders(rv, est):
                what += f"; {_deciders(rv, est)} would decide between the ambiguous ones"
            bad = faults if est.majority else [k for k in est.observations if not est.consistent.get(k, True)]
            ents = sus if bad else entry_keys
            log.property("trim.fit_residuals", what, len(bad), not bad,
                         "0 (one trim explains every gravity and kinematic entry and the declared trim)",
                         source="eqs. (3.10)-(3.13)", unit="-", entries=ents,
                         roles=[("ambiguous" if k in est.ambiguous or not est.majority else "at fault")
                                for k in ents])
        else:
            log.property("trim.fit_residuals", f"largest |entry - fitted term| / entry accuracy over {used} [-]",
                         est.max_residual_ratio, est.max_residual_ratio <= 1.0,
                         "<= 1 (one trim explains every gravity and kinematic entry)", source="eqs. (3.10)-(3.13)",
                         unit="-", entries=entry_keys)
    if "g" not in est.fixed:
        grav = [k for k in entry_keys if k in GRAVITY_ENTRIES]
        other = UNIT_SYSTEMS["SI" if m.units == "ft-slug" else "ft-slug"]["g0"]
        ok = abs(est.g - g_std) <= G_RTOL * g_std
        cls = "wrong g for the unit system" if (not ok and abs(est.g - other) <= G_RTOL * other) else ""
        loc = not est.not_localized  # (else est.g is that of a fit nobody trusts: no class, no implied value)
        log.compare("trim.g_unit_system", f"g implied by the gravity entries vs standard gravity in {m.units} "
                  f"[{sys['accel']}]", est.g, g_std, source="eqs. (3.10)-(3.13); standard gravity (ISO 80000-3)",
                  unit=sys["accel"], rtol=G_RTOL, entries=grav, error_class=cls if loc else "",
                  implied=g_std if not ok and loc else None,
                  roles=["at fault" if loc else "ambiguous"] * len(grav))
    for k in ("theta0", "phi0", "g"):
        if k not in declared or k in est.fixed:
            continue
        p = declared[k]
        key = ("trim", k)
        scale = 180.0 / np.pi if p.unit == "deg" else 1.0
        if key in est.implied:
            imp, unc = est.implied[key]
            cls = est.classes.get(key, "")
            at_fault = key in est.at_fault or key in est.ambiguous
        else:  # the earlier rule: the least-squares fit of the entries alone
            imp, unc = getattr(est, k), (est.bound[k] if np.isfinite(est.bound[k]) else 0.0)
            cls, at_fault = "", False
        q = (f"declared {k} vs {k} implied by the matrix [{p.unit}]"
             + (f"; {_fault_note(key, est, p.unit)}" if at_fault else ""))
        if k == "g":
            log.compare(f"trim.declared_{k}", q, imp, p.value, source=p.source, unit=p.unit,
                      atol=half_ulp(p.value) + unc, implied=imp if at_fault else None, error_class=cls)
        else:
            log.compare(f"trim.declared_{k}", q, imp * scale, p.value, source=p.source, unit=p.unit,
                      atol=half_ulp(p.value) + unc * scale, implied=imp * scale if at_fault else None,
                      error_class=cls)
    trim, src = {}, {}
    for k in ("theta0", "phi0", "g"):
        key = ("trim", k)
        if k in declared and (key not in est.observations or not est.majority):
            trim[k], src[k] = _si(declared[k]), f"declared ({declared[k].source})"
        elif k in declared and (key in est.at_fault or key in est.ambiguous):
            trim[k] = getattr(est, k)
            src[k] = (f"inferred from the matrix (robust fit): the declared value ({declared[k].source}) is "
                      "contradicted by the consistent entries")
        elif k in declared:
            trim[k] = getattr(est, k)
            src[k] = f"declared ({declared[k].source}), fitted with the consistent entries"
        elif not_euler:
            trim[k], src[k] = getattr(est, k), est.fixed[k][1]
        else:
            trim[k] = getattr(est, k)
            src[k] = ("inferred: " + est.fixed[k][1] if k in est.fixed else
                      "inferred from the matrix (" + ("robust fit: the largest consistent set of entries)"
                                                      if est.rule == "robust" else "least squares)"))
    for k in ("U0", "V0", "W0"):
        if k in declared:
            trim[k], src[k] = float(declared[k].value), f"declared ({declared[k].source})"
        elif k in est.velocities:
            val, ents, _ = est.velocities[k]
            trim[k] = val
            src[k] = ("inferred from the velocity term(s) " + ", ".join(f"({r},{c})" for r, c in ents) +
                      (" (median)" if len(ents) > 1 else "") + ", aerodynamic part neglected")
        else:
            trim[k] = 0.0
            src[k] = ("taken as 0: no velocity term carries it" if m.velocity_terms == "included"
                      else "taken as 0: the file's derivatives exclude the velocity terms")
    rv.trim, rv.trim_source = trim, src
    _review_velocity_terms(rv, log)
    # the flight regime from the trim speed; an inferred W0 takes no part: Xq - W0 and Yp + W0 hold the rotor's
    # large Xq and Yp, which agree with each other by the rotor's symmetry at hover (the X-Cell's read W0 = -1.2 m/s
    # from both), so the velocity terms do not tell W0 from them
    w0 = trim["W0"] if "W0" in declared else 0.0
    speed = float(np.sqrt(trim["U0"] ** 2 + trim["V0"] ** 2 + w0 ** 2))
    speed_si = speed * (FT if m.units == "ft-slug" else 1.0)
    rv.flight = m.flight or flight_regime(speed_si)
    return est


def _review_velocity_terms(rv: Review, log: CheckLog) -> None:
    """Where two velocity terms carry the same trim velocity (U0 in Zq and -Yr ...), check that they agree; when
    they do not and the velocity is declared, the one farther from it is named."""
    m, est = rv.model, rv.estimate
    sys = UNIT_SYSTEMS[m.units]
    for k, (val, ents, vals) in est.velocities.items():
        if len(ents) < 2:
            continue
        big = max(abs(v) for v in vals)
        if big * (FT if m.units == "ft-slug" else 1.0) < HOVER_SPEED:
            continue  # a hover model's velocity terms are aerodynamic remainders only
        ok = max(vals) - min(vals) <= VELOCITY_AGREEMENT * big
        fault = ents
        if not ok and k in rv.declared:
            ref = float(rv.declared[k].value)
            fault = [max(zip(ents, vals), key=lambda ev: abs(ev[1] - ref))[0]]
        log.property(f"trim.velocity_{k}_agree", f"{k} read from the velocity terms "
                     + ", ".join(f"({r},{c}) = {v:.5g}" for (r, c), v in zip(ents, vals)) + f" [{sys['velocity']}]",
                     vals, ok, f"agree within {VELOCITY_AGREEMENT:g} of the larger (each is {k} plus an aerodynamic "
                     "remainder of at most half of it)", source="eqs. (3.10)-(3.13), velocity terms",
                     unit=sys["velocity"], entries=ents if ok else fault)
