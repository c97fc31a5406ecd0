"""Compare two results.json files: checks added, removed, changed verdicts and changed computed values.

Usage::

    python -m analysis.pipeline.diff OLD.json NEW.json [--rtol 1e-9]

Exit status 0 when the checks of the two builds agree, 1 when they differ; changed library versions are
listed as context.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

__all__ = ["compare", "version_changes", "main"]


def _close(a, b, rtol: float) -> bool:
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], rtol) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y, rtol) for x, y in zip(a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if math.isnan(a) and math.isnan(b):
            return True
        return abs(a - b) <= rtol * max(abs(a), abs(b)) or a == b
    return a == b


def compare(old: dict, new: dict, rtol: float = 1e-9) -> list[str]:
    """Differences between two results objects, one line each."""
    o = {c["id"]: c for c in old["checks"]}
    n = {c["id"]: c for c in new["checks"]}
    out = [f"removed {k}" for k in o if k not in n] + [f"added   {k} ({n[k]['verdict']})" for k in n if k not in o]
    for k in o.keys() & n.keys():
        if o[k]["verdict"] != n[k]["verdict"]:
            out.append(f"verdict {k}: {o[k]['verdict']} -> {n[k]['verdict']}")
        if not _close(o[k]["computed"], n[k]["computed"], rtol):
            out.append(f"value   {k}: {o[k]['computed']} -> {n[k]['computed']}")
        if o[k]["published"] != n[k]["published"]:
            out.append(f"source  {k}: published {o[k]['published']} -> {n[k]['published']}")
    return sorted(out)


def version_changes(old: dict, new: dict) -> list[str]:
    """Library versions that differ between the two builds (context for the differences, not a difference)."""
    ov = old.get("versions", {})
    return [f"version {k}: {ov.get(k)} -> {v}" for k, v in new.get("versions", {}).items() if ov.get(k) != v]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--rtol", type=float, default=1e-9, help="relative tolerance on computed values")
    args = ap.parse_args(argv)
    old, new = json.loads(args.old.read_text()), json.loads(args.new.read_text())
    diffs = compare(old, new, args.rtol)
    print("\n".join(diffs) if diffs else "no differences in checks")
    for line in version_changes(old, new):
        print(line)
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
