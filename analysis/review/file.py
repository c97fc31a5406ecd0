"""The review of one model file or set file as data: what ``python -m analysis review`` prints."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Sequence

from analysis.base.checks import CheckLog, safe_id, strict_from_env
from analysis.io import DataError, load_model
from analysis.requirements import assert_claims, evaluate_review
from analysis.review.power import check_power, control_power, power_samples
from analysis.review.progress import progress_to
from analysis.review.sections import ErrataLog, review_coupling, run_checks
from analysis.review.sections.heave import heave_of
from analysis.review.sets import load_set, review_set

__all__ = ["review_file", "review_set_file", "check_json", "fmt_value", "main"]


def check_json(c) -> dict:
    """A check as the command line prints it: the fields a reviewer reads, in a fixed order.

    Parameters
    ----------
    c : analysis.base.checks.Check
        The check.

    Returns
    -------
    dict
        ``id``, ``verdict``, ``quantity``, ``source``, ``computed``, ``published``, ``implied``, ``tolerance``,
        ``unit``, ``entries``, ``roles`` (per entry of a failed check, ``"at fault"`` or ``"ambiguous"``),
        ``error_class``, ``note``, those the check has, as strict-JSON values.
    """
    d = c.to_dict()
    keep = ("id", "verdict", "quantity", "source", "computed", "published", "implied", "tolerance", "unit",
            "entries", "roles", "error_class", "note")
    return {k: d[k] for k in keep if k in d}


def review_file(path, *, power: bool = False) -> dict:
    """The review's checks of one model file, as the command line prints them (no kernel, chapter or report).

    Parameters
    ----------
    path : str or Path
        A model file (``.toml`` or ``.mat``); a ``.set.toml`` file is reviewed by :func:`review_set_file` (and
        ``power`` is ignored).
    power : bool
        Also run the check-power (localization) study.

    Returns
    -------
    dict
        ``{"file", "title", "flight", "modes": [...], "checks": [...], "counts": {...}, "requirements": [...],
        "not_applicable": [...]}`` (the flight regime the review read; each mode's ``name``, ``eigenvalue``
        ``[re, im]`` [1/s], ``zeta`` [-], ``wn`` [rad/s], carrying ``states`` and the source's ``alias``, from
        :meth:`analysis.numerics.modes.Mode.to_record`; the requirement rows of :mod:`analysis.requirements`; the
        checks not made, ``{"checks", "reason"}``, e.g. the gravity and kinematic checks of a model whose states
        are not Euler angles) and, with ``power``, ``"power"`` (per class: injected, detected,
        ``planted_only``, ``with_others``, ``only_correct``, ``collateral_entries``) and ``"false_alarms"``; for a file whose declared units were
        converted, ``"conversion"`` (``summary``, the sentence, and ``converted``: ``[{"kind", "names", "from",
        "to"}]``).

    Raises
    ------
    analysis.io.DataError
        When the file is malformed (naming the file and the field).
    """
    if str(path).endswith(".set.toml"):
        return review_set_file(path)
    model = load_model(path)
    log = CheckLog(f"review_{safe_id(Path(path).stem)}")
    # the chapter's checks: run_checks plus the coupling section (the rank of the controllability matrix carries
    # no verdict and needs python-control, 2 s to import: left to the chapter)
    rv, _ = run_checks(model, log)
    review_coupling(rv, ErrataLog(log, model.meta.get("errata")))
    # requirements (analysis.requirements): the rows, and the file's compliance claims asserted as checks
    comp = evaluate_review(rv, log.chapter, heave=heave_of(rv))  # heave fit: numpy only (no python-control)
    assert_claims(model.published, comp, log)
    out = {"file": str(path), "title": model.title, "flight": rv.flight,
           "modes": [md.to_record() for md in rv.modes], "checks": [check_json(c) for c in log.checks],
           "counts": log.counts(), "requirements": comp.to_dict(),
           "not_applicable": [{"checks": k, "reason": v} for k, v in rv.not_applicable.items()],
           "controls": rv.controls.to_record() if rv.controls is not None else []}
    if model.conversion is not None:  # the file's declared units, converted (analysis.io.conversion)
        out["conversion"] = {"summary": model.conversion.summary(),
                             "converted": [{"kind": k, "names": list(v), "from": a, "to": b}
                                           for k, v, a, b in model.conversion.changes()]}
    if power:  # (a set's members: review each file with --power)
        samples = power_samples(model)  # every planted error, or a seeded sample of a large model's
        pw = check_power(model, samples=samples)
        out["power_samples"] = samples
        out["power"] = [r.to_record() for r in pw.localization_rows() + control_power(model)]
        out["false_alarms"] = pw.baseline_fail
    return out


def review_set_file(path, *, model_set=None, member_logs=None) -> dict:
    """A set file's review for the command line: its trend checks, members, outliers and mode tracks.

    Parameters
    ----------
    path : str or Path
        A ``.set.toml`` file.
    model_set : analysis.review.sets.ModelSet, optional
        The set as :func:`analysis.review.sets.load_set` read it from ``path`` (default: read here).
    member_logs : sequence, optional
        Each member's own review, in member order, made elsewhere (a worker of ``rotorstab review --jobs`` or
        ``--dask``: :mod:`analysis.review.batch`); default: each member reviewed here, one after the other. Either
        way :func:`analysis.review.sets.review_set` reads the same ids and verdicts.

    Returns
    -------
    dict
        ``{"file", "title", "set": True, "shared_states", "notes", "members", "outliers", "tracks", "trend_tests",
        "sign_changes", "checks", "counts"}``.

    Raises
    ------
    analysis.io.DataError
        When the set file or a member is malformed (naming the file and the field).
    """
    ms = load_set(path) if model_set is None else model_set
    log = CheckLog(f"set_{safe_id(Path(path).name.removesuffix('.set.toml'))}")
    res = review_set(ms, log, member_logs=member_logs)
    return {"file": str(path), "title": ms.title, "set": True, "shared_states": ms.shared, "notes": res["notes"],
            "members": res["members"], "outliers": [o.to_dict() for o in res["outliers"]],
            "tracks": [t.to_dict() for t in res["tracks"]],
            "trend_tests": [t.to_dict() for t in res["trend_tests"]],
            "sign_changes": [{"entry": list(c.entry), "between": list(c.between), "speed": c.speed}
                             for c in res["sign_changes"]],
            "checks": [check_json(c) for c in log.checks], "counts": log.counts()}


def fmt_value(v) -> str:
    """A computed or published value for one line of text (6 significant digits; a complex as re+imj).

    Parameters
    ----------
    v : float, dict or Any
        A value of :meth:`analysis.base.checks.Check.to_dict` [its unit]: a float, a complex as ``{"re", "im"}``, or
        anything else (shown with ``str``).

    Returns
    -------
    str
        A float to 6 significant digits, a complex to 5 (``-0.1+2.3j``), anything else as ``str``.
    """
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, dict) and set(v) == {"re", "im"}:
        return f"{v['re']:.5g}{v['im']:+.5g}j" if not isinstance(v["re"], str) else str(v)
    return str(v)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m analysis review FILE... [--json] [--power] [--strict]``: the review's checks of model files.

    Prints one line per failed check (id, entries, value, implied value, error class), per query (the question to
    the supplier) and per requirement row not met, or with ``--json`` one object per file (a list for several files;
    its ``requirements`` are the rows of :mod:`analysis.requirements`). Exit status 0 when nothing fails (a query is
    not a failure, unless ``--strict`` or ``$ROTORSTAB_STRICT``), 1 when a check fails or a requirement declared
    required is not met, 2 on bad input (the message on stderr names the file and the field).

    Parameters
    ----------
    argv : sequence of str, optional
        The command line after ``review`` (default ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status (0, 1 or 2).
    """
    ap = argparse.ArgumentParser(prog="python -m analysis review",
                                 description="Review linear helicopter model files (.toml or .mat): the checks of "
                                 "the report's review chapter, without building it.")
    ap.add_argument("files", nargs="+", metavar="FILE", help="model file(s)")
    ap.add_argument("--json", action="store_true", help="print the checks as JSON (an object per file)")
    ap.add_argument("--power", action="store_true", help="add the check-power (localization) table")
    ap.add_argument("--strict", action="store_true", help="a query (a typical expectation of the source that does "
                    "not hold: a question for the supplier) fails as a failed check does (also $ROTORSTAB_STRICT=1)")
    args = ap.parse_args(argv)
    strict = args.strict or strict_from_env()
    results, status = [], 0
    for f in args.files:
        # check power's progress (a large model's takes minutes) on stderr, never on stdout (the summary, --json)
        say = (lambda line, name=Path(f).name: print(f"[review] {name}: {line}", file=sys.stderr, flush=True))
        try:
            with progress_to(say):
                res = review_file(f, power=args.power)
        except DataError as exc:
            print(f"error: {exc}", file=sys.stderr)
            status = 2
            continue
        except (OSError, UnicodeDecodeError) as exc:  # an unreadable file is bad input too
            print(f"error: {f}: cannot be read ({type(exc).__name__}: {exc})", file=sys.stderr)
            status = 2
            continue
        results.append(res)
        fails = [c for c in res["checks"] if c["verdict"] == "fail"]
        queries = [c for c in res["checks"] if c["verdict"] == "query"]
        req_fails = [r for r in res.get("requirements", []) if r["verdict"] == "does not meet" and r["required"]]
        if (fails or (strict and queries) or req_fails) and status == 0:
            status = 1
        if not args.json:
            n = res["counts"]
            print(f"{f}: {n['fail']} fail, {n['query']} query, {n['erratum']} erratum, {n['pass']} pass")
            if res.get("conversion"):
                print(f"  units: {res['conversion']['summary']}")
            for mb in res.get("members", []):
                if mb.get("failed"):
                    print(f"  member {mb['file']}: {len(mb['failed'])} failed check(s): {', '.join(mb['failed'])}")
            rq = res.get("requirements", [])  # (a set file's review has none of its own)
            if rq:
                print(f"  requirements: {sum(r['verdict'] == 'meets' for r in rq)} rows meet, "
                      f"{sum(r['verdict'] == 'does not meet' for r in rq)} do not meet, "
                      f"{sum(r['verdict'] in ('not applicable', 'not evaluated') for r in rq)} n.a. or not "
                      "evaluated")
            for r in rq:
                if r["verdict"] == "does not meet":
                    print(f"  {'REQUIRED NOT MET' if r['required'] else 'not met'}"
                          f"{' (screened ' + r['screened'] + ')' if r.get('screened') else ''} {r['requirement']} "
                          f"({r['citation']}): {r['mode']}, {r['quantity']} {fmt_value(r['value'])} "
                          f"{r['relation']} {fmt_value(r['limit'])} {r['unit']}, margin {fmt_value(r['margin'])}")
            for na in res.get("not_applicable", []):
                print(f"  not applicable: {na['checks']}: {na['reason']}")
            for c in queries:
                print(f"  QUERY {c['id']}  value {fmt_value(c['computed'])}  expected {fmt_value(c['published'])}: "
                      f"{c['note']}")
            for c in fails:
                roles = c.get("roles") or []
                ents = " ".join(f"({r},{k})" + (" ambiguous" if k_ < len(roles) and roles[k_] == "ambiguous" else "")
                                for k_, (r, k) in enumerate(c.get("entries") or []))
                line = f"  FAIL {c['id']}"
                if ents:
                    line += f"  entries {ents}"
                line += f"  value {fmt_value(c['computed'])}"
                if "implied" in c:
                    line += f"  implied {fmt_value(c['implied'])}"
                else:
                    line += f"  expected {fmt_value(c['published'])}"
                if c.get("error_class"):
                    line += f"  class: {c['error_class']}"
                print(line)
                if c["id"].endswith(".structure.euler_kinematics"):
                    print(f"    {c['quantity']}")
            if args.power and "power" in res:
                print("  check power (class: injected, detected, named the planted entry only, named it with "
                      "other entries, named only a correct entry):")
                for r in res["power"]:
                    print(f"    {r['class']}: {r['injected']}, {r['detected']}, {r['planted_only']}, "
                          f"{r['with_others']}, {r['only_correct']}")
    if args.json:
        print(json.dumps(results[0] if len(args.files) == 1 and results else results, indent=1, allow_nan=False))
    return status

