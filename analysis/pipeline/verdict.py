"""Summary line of a report build, and its exit status: non-zero when any check failed.

Usage::

    python -m analysis.pipeline.verdict build/report/results.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["summarize", "main"]


def summarize(results: dict) -> tuple[str, int]:
    """Summary text and exit status (1 on any ``fail`` verdict, or a requirement declared required that is not
    met) of a ``results.json`` object."""
    s = results["summary"]
    lines = [f"[report] {len(results['chapters'])} chapters, {len(results['checks'])} checks: "
             f"{s['pass']} pass, {s['erratum']} erratum, {s['fail']} fail"]
    fails = [c for c in results["checks"] if c["verdict"] == "fail"]
    for c in fails:
        lines.append(f"  FAIL {c['id']} ({c['source']}): {c['quantity']}: computed {c['computed']}, "
                     f"published {c['published']}, tolerance {c['tolerance']}")
    reqs = results.get("requirements") or []
    if reqs:
        n = {v: sum(r["verdict"] == v for r in reqs) for v in ("meets", "does not meet", "not applicable",
                                                               "not evaluated")}
        lines.append(f"[report] {len(reqs)} requirement rows: {n['meets']} meet, {n['does not meet']} do not meet "
                     f"(findings about the aircraft), {n['not applicable']} not applicable, {n['not evaluated']} "
                     "not evaluated")
    req_fails = [r for r in reqs if r["verdict"] == "does not meet" and r.get("required")]
    for r in req_fails:
        lines.append(f"  REQUIRED NOT MET {r['id']} ({r.get('citation')}): {r.get('quantity')} = {r.get('value')} "
                     f"{r.get('unit')}, limit {r.get('relation')} {r.get('limit')}, margin {r.get('margin')}")
    return "\n".join(lines), (1 if fails or req_fails else 0)


def main(argv=None) -> int:
    """``verdict [RESULTS]``: print the report's summary line; exit 1 when a check fails or a required
    requirement is not met, 2 when the results cannot be read."""
    ap = argparse.ArgumentParser(description="exit status of a report from its results.json")
    ap.add_argument("results", nargs="?", default="build/report/results.json", help="default: %(default)s")
    path = Path(ap.parse_args(sys.argv[1:] if argv is None else argv).results)
    try:
        results = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        print(f"[report] ERROR: cannot read {path}: {exc}", file=sys.stderr)
        return 2
    text, status = summarize(results)
    print(text)
    if status:
        print(f"[report] the report is written ({path.parent}/index.html) but the build FAILS.", file=sys.stderr)
    return status


if __name__ == "__main__":
    sys.exit(main())
