"""Compare two results.json files: checks added, removed, changed verdicts and changed computed values.

Usage::

    python -m analysis.pipeline.diff OLD.json NEW.json [--rtol 1e-9] [--html PATH | --no-html]

Prints one line per difference and writes a small HTML page of them (default: ``diff.html`` beside NEW, whose
check ids link to the report ``index.html`` beside NEW). Exit status 0 when the checks of the two builds agree,
1 when they differ, 2 when a file cannot be read; changed library versions are listed as context.
"""

from __future__ import annotations

import argparse
import html
import json
import math
import os
import sys
from pathlib import Path

from analysis.base.checks import nearest_pairing

__all__ = ["changes", "compare", "version_changes", "diff_html", "main"]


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


def _num(v):
    if isinstance(v, dict) and set(v) == {"re", "im"}:
        return complex(float(v["re"]), float(v["im"]))
    return complex(float(v))


def _as_set(a, b):
    """``b`` reordered to pair each element of ``a`` with its nearest one, for a check whose value is a set."""
    try:
        x, y = [_num(v) for v in a], [_num(v) for v in b]
    except (TypeError, ValueError):
        return b
    if len(x) != len(y) or len(x) < 2 or not all(map(math.isfinite, [abs(z) for z in x + y])):
        return b
    return [b[k] for k in nearest_pairing(x, y)]


def _text(v) -> str:
    return json.dumps(v, ensure_ascii=False, allow_nan=True)


def changes(old: dict, new: dict, rtol: float = 1e-9) -> list[dict]:
    """Differences between two results objects, each ``{"kind", "id", "old", "new", "check"}``, sorted.

    ``kind`` is ``removed``, ``added``, ``verdict``, ``value`` or ``source`` (published value); ``old``/``new`` are
    text; ``check`` is the check as in NEW (as in OLD for a removed one). Numbers, published ones included, are
    compared within ``rtol``; the value of a check marked ``unordered`` as a set (nearest elements paired).

    Parameters
    ----------
    old, new : dict
        The two results objects (``results.json``), each with ``checks``.
    rtol : float
        Relative tolerance [-] on computed values (nan equals nan).

    Returns
    -------
    list of dict
        Sorted by kind (in the order above), then by id.
    """
    o = {c["id"]: c for c in old["checks"]}
    n = {c["id"]: c for c in new["checks"]}
    out = [{"kind": "removed", "id": k, "old": o[k]["verdict"], "new": "", "check": o[k]} for k in o if k not in n]
    out += [{"kind": "added", "id": k, "old": "", "new": n[k]["verdict"], "check": n[k]} for k in n if k not in o]
    for k in o.keys() & n.keys():
        if o[k]["verdict"] != n[k]["verdict"]:
            out.append({"kind": "verdict", "id": k, "old": o[k]["verdict"], "new": n[k]["verdict"], "check": n[k]})
        a, b, pa, pb = o[k]["computed"], n[k]["computed"], o[k]["published"], n[k]["published"]
        if n[k].get("unordered") and isinstance(a, list) and isinstance(b, list):  # a set: matched, not by position
            b = _as_set(a, b)
            pb = _as_set(pa, pb) if isinstance(pa, list) and isinstance(pb, list) else pb
        if not _close(a, b, rtol):
            out.append({"kind": "value", "id": k, "old": _text(o[k]["computed"]), "new": _text(n[k]["computed"]),
                        "check": n[k]})
        if not _close(pa, pb, rtol):
            out.append({"kind": "source", "id": k, "old": _text(o[k]["published"]),
                        "new": _text(n[k]["published"]), "check": n[k]})
    order = ("removed", "added", "verdict", "value", "source")
    return sorted(out, key=lambda d: (order.index(d["kind"]), d["id"]))


def _line(d: dict) -> str:
    if d["kind"] == "removed":
        return f"removed {d['id']}"
    if d["kind"] == "added":
        return f"added   {d['id']} ({d['new']})"
    if d["kind"] == "verdict":
        return f"verdict {d['id']}: {d['old']} -> {d['new']}"
    if d["kind"] == "value":
        return f"value   {d['id']}: {_plain(d['old'])} -> {_plain(d['new'])}"
    return f"source  {d['id']}: published {_plain(d['old'])} -> {_plain(d['new'])}"


def _plain(text: str) -> str:
    """Old line format: values as Python printed them (kept for the console output)."""
    try:
        return str(json.loads(text))
    except json.JSONDecodeError:
        return text


def compare(old: dict, new: dict, rtol: float = 1e-9) -> list[str]:
    """Differences between two results objects, one line each.

    Parameters
    ----------
    old, new : dict
        The two results objects.
    rtol : float
        Relative tolerance [-] on computed values.

    Returns
    -------
    list of str
        One line per difference of :func:`changes`, sorted.
    """
    return sorted(_line(d) for d in changes(old, new, rtol))


def version_changes(old: dict, new: dict) -> list[str]:
    """Library versions that differ between the two builds (context for the differences, not a difference).

    Parameters
    ----------
    old, new : dict
        The two results objects (their ``versions``).

    Returns
    -------
    list of str
        ``"version <library>: <old> -> <new>"`` per library of NEW whose version differs.
    """
    ov = old.get("versions", {})
    return [f"version {k}: {ov.get(k)} -> {v}" for k, v in new.get("versions", {}).items() if ov.get(k) != v]


_TITLES = {"removed": "Checks removed", "added": "Checks added", "verdict": "Changed verdict",
           "value": "Changed computed value", "source": "Changed published value"}
_CSS = """body{font-family:sans-serif;max-width:60em;margin:1em auto;padding:0 1em;color:#111;line-height:1.4}
table{border-collapse:collapse;width:100%;font-size:.9em;margin:.5em 0 1.2em}th,td{border:1px solid #999;
padding:2px 6px;text-align:left;vertical-align:top}thead th{background:#e8ecf2}code{overflow-wrap:anywhere}
.v{font-weight:bold;padding:0 4px;border-radius:3px}.v-pass{background:#cfe3f7;color:#063a6b}
.v-erratum{background:#ffe2a8;color:#4a3000}.v-fail{background:#6b0d0d;color:#fff}a{color:#0b4a8b}"""


def _verdict(v: str) -> str:
    return f'<span class="v v-{html.escape(v)}">{html.escape(v)}</span>' if v else ""


def diff_html(old: dict, new: dict, old_name: str, new_name: str, report_href: str | None = "index.html",
              rtol: float = 1e-9) -> str:
    """A small self-contained HTML page of the differences; every text is escaped.

    Parameters
    ----------
    old, new : dict
        The two results objects.
    old_name, new_name : str
        How to name the two builds on the page (their paths).
    report_href : str or None
        Relative URL of NEW's report; check ids link to ``<report_href>#check-<id>`` (removed checks to nothing).
    rtol : float
        Relative tolerance [-] on computed values, as in :func:`changes`.

    Returns
    -------
    str
        The HTML page, ending in a newline.
    """
    e = html.escape
    diffs = changes(old, new, rtol)
    link = (lambda cid: f'<a href="{e(report_href)}#check-{e(cid)}"><code>{e(cid)}</code></a>') if report_href \
        else (lambda cid: f"<code>{e(cid)}</code>")
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             "<title>Changes between two report builds</title>", f"<style>{_CSS}</style></head><body>",
             "<h1>Changes between two report builds</h1>",
             f"<p>Old: <code>{e(old_name)}</code> ({len(old['checks'])} checks). "
             f"New: <code>{e(new_name)}</code> ({len(new['checks'])} checks)."
             + (f' <a href="{e(report_href)}">The new report</a>.' if report_href else "") + "</p>"]
    counts = {k: sum(d["kind"] == k for d in diffs) for k in _TITLES}
    parts.append('<p class="summary">' + ("No differences in checks" if not diffs else
                 "; ".join(f"{e(_TITLES[k].lower())}: {n}" for k, n in counts.items() if n))
                 + f" (computed values compared to a relative {rtol:g}).</p>")
    for kind, title in _TITLES.items():
        rows = [d for d in diffs if d["kind"] == kind]
        if not rows:
            continue
        parts.append(f'<h2 id="{kind}">{e(title)} ({len(rows)})</h2>')
        parts.append('<table><thead><tr><th scope="col">check</th><th scope="col">quantity</th>'
                     '<th scope="col">old</th><th scope="col">new</th></tr></thead><tbody>')
        for d in rows:
            c = d["check"]
            cid = link(d["id"]) if kind != "removed" else f"<code>{e(d['id'])}</code>"
            old_cell = _verdict(d["old"]) if kind in ("removed", "verdict") else f"<code>{e(d['old'])}</code>"
            new_cell = _verdict(d["new"]) if kind in ("added", "verdict") else f"<code>{e(d['new'])}</code>"
            parts.append(f"<tr><td>{cid}</td><td>{e(str(c.get('quantity', '')))}</td>"
                         f"<td>{old_cell}</td><td>{new_cell}</td></tr>")
        parts.append("</tbody></table>")
    versions = version_changes(old, new)
    if versions:
        parts.append("<h2>Library versions (context)</h2><ul>"
                     + "".join(f"<li><code>{e(v)}</code></li>" for v in versions) + "</ul>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def main(argv=None) -> int:
    """``python -m analysis diff OLD.json NEW.json``: print the differences and write the HTML page.

    Parameters
    ----------
    argv : sequence of str, optional
        The command line (default ``sys.argv[1:]``; see the module docstring).

    Returns
    -------
    int
        0 when the checks agree, 1 when any difference (of :func:`changes`) is found, 2 when a file cannot be read.
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--rtol", type=float, default=1e-9, help="relative tolerance on computed values")
    ap.add_argument("--html", type=Path, default=None, help="where to write the HTML page (default: diff.html beside NEW)")
    ap.add_argument("--no-html", action="store_true", help="print only")
    args = ap.parse_args(argv)
    loaded = []
    for path in (args.old, args.new):
        try:
            loaded.append(json.loads(path.read_text()))
        except (OSError, json.JSONDecodeError) as exc:
            print(f"[diff] ERROR: cannot read {path}: {exc}", file=sys.stderr)
            return 2
    old, new = loaded
    diffs = compare(old, new, args.rtol)
    print("\n".join(diffs) if diffs else "no differences in checks")
    for line in version_changes(old, new):
        print(line)
    if not args.no_html:
        out = args.html or args.new.with_name("diff.html")
        report = args.new.with_name("index.html")
        href = Path(os.path.relpath(report.resolve(), out.resolve().parent)).as_posix() if report.exists() else None
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(out.name + ".tmp")
        tmp.write_text(diff_html(old, new, str(args.old), str(args.new), href, args.rtol))
        tmp.replace(out)
        print(f"[diff] {out}" + (f" (links to {report})" if href else ""))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
