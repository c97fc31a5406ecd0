"""The report's front matter as data: the document it validates (title, subtitle), the one-screen summary (the
verdict, each failed check and erratum with its numbers, a model's modes, the check-power headline) and the
traceability to the source document and to the model files.

What a review chapter knows about its model it records itself (:mod:`analysis.present.docmeta`, saved with its checks);
this module only reads those records and the checks, and re-computes nothing. The templates escape every text
(model titles and sources are user input).
"""

from __future__ import annotations

import math
from typing import Any

from analysis.base.checks import VERDICTS
from analysis.present.docmeta import KIND_REVIEW

__all__ = ["document", "entry_text", "fmt_value", "numbers_row", "verdict_line", "file_traceability",
           "review_summaries", "front_matter"]

_MAX_ITEMS = 4


def _num(x: float, spec: str = ".6g") -> str:
    x = float(x)
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    return format(x, spec).replace("-", "−")


def fmt_value(v: Any, unit: str = "", spec: str = ".6g") -> str:
    """A check's computed or published value as short text: numbers to 6 significant digits, complex values as
    ``a ± bj``, lists shortened after four items, the unit appended to numbers.

    >>> fmt_value(-32.1731, "ft/s^2")
    '−32.1731 ft/s^2'
    >>> fmt_value({"re": -0.5, "im": 1.25})
    '−0.5 + 1.25j'
    >>> fmt_value("< 0")
    '< 0'
    """
    def one(x):
        if isinstance(x, bool):
            return "yes" if x else "no"
        if isinstance(x, dict) and set(x) == {"re", "im"}:
            re_, im = float(_f(x["re"])), float(_f(x["im"]))
            return f"{_num(re_, spec)} {'+' if im >= 0 or math.isnan(im) else '−'} {_num(abs(im), spec)}j"
        if isinstance(x, (int, float)):
            return _num(x, spec)
        if isinstance(x, str) and x in ("NaN", "Infinity", "-Infinity"):
            return _num(_f(x))
        if isinstance(x, (list, tuple)):
            items = [one(y) for y in x[:_MAX_ITEMS]]
            return "[" + ", ".join(items) + (f", … {len(x) - _MAX_ITEMS} more" if len(x) > _MAX_ITEMS else "") + "]"
        if x is None:
            return "–"
        s = str(x)
        return s if len(s) <= 80 else s[:79] + "…"

    text = one(v)
    numeric = isinstance(v, (int, float, dict, list, tuple)) and not isinstance(v, bool)
    return f"{text} {unit}" if unit and unit != "-" and numeric else text


def _f(x) -> float:
    if isinstance(x, str):
        return {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}.get(x, math.nan)
    return float(x)


def entry_text(entries, states=(), inputs=(), limit: int | None = _MAX_ITEMS) -> str:
    """Matrix entries as ``A(4,8) dtheta/dr``: 1-based row and column when the chapter recorded the state and
    input names, the derivative by name always; empty when the check names no entry.

    More than ``limit`` entries (a check on every structural zero names many) read as a count and the first
    positions only: ``12 entries: A(1,3), A(2,5), A(3,4), A(5,8) and 8 more`` (``limit=None``: all, named).

    >>> entry_text([["u", "w"], ["w", "q"], ["q", "u"], ["u", "q"], ["w", "u"], ["q", "w"]], ["u", "w", "q"])
    '6 entries: A(1,2), A(2,3), A(3,1), A(1,3) and 2 more'
    """
    states, inputs = list(states or ()), list(inputs or ())
    entries = list(entries or [])

    def where(e):
        r, c = str(e[0]), str(e[1])
        if r in states and c in states:
            return f"A({states.index(r) + 1},{states.index(c) + 1})"
        if r in states and c in inputs:
            return f"B({states.index(r) + 1},{inputs.index(c) + 1})"
        return ""

    if limit is not None and len(entries) > limit:
        shown = [where(e) or f"d{e[0]}/d{e[1]}" for e in entries[:limit]]
        return f"{len(entries)} entries: " + ", ".join(shown) + f" and {len(entries) - limit} more"
    return ", ".join(f"{where(e)} d{e[0]}/d{e[1]}".strip() for e in entries)


def _shorten(text: str, n: int = 110) -> str:
    """``text`` cut after at most ``n`` characters at a word boundary, with an ellipsis (the check row has it all)."""
    text = " ".join(str(text).split())
    if len(text) <= n:
        return text
    cut = text[:n].rsplit(" ", 1)[0]
    return cut.rstrip(",;:") + " …"


def numbers_row(c: dict, meta: dict | None = None) -> dict:
    """A failed check or erratum as a row with its numbers: the entry (if the check names one), the printed or
    computed value, the expected value (the value the rest of the model implies when the chapter recorded one,
    else the published value or property), the tolerance and the error class when known."""
    meta = meta or {}
    implied = "implied" in c
    return {"id": c["id"], "short": c["id"].removeprefix(f"{c.get('chapter', '')}."), "quantity": c["quantity"],
            "quantity_short": _shorten(c["quantity"]), "source": c["source"], "note": c.get("note", ""),
            "entry": entry_text(c.get("entries"), meta.get("states"), meta.get("inputs")),
            # the full list, when the entry above is a count and the first positions (folded beside it)
            "entries_all": (entry_text(c.get("entries"), meta.get("states"), meta.get("inputs"), limit=None)
                            if len(c.get("entries") or []) > _MAX_ITEMS else ""),
            "computed": fmt_value(c["computed"], c.get("unit", "")),
            "expected": fmt_value(c["implied"] if implied else c["published"], c.get("unit", "")),
            "expected_is": "implied" if implied else "published",
            "tolerance": c.get("tolerance", ""), "error_class": c.get("error_class", "")}


def verdict_line(checks: list[dict]) -> str:
    """The verdict in one sentence, entries at fault first when the failed checks name them.

    >>> verdict_line([{"verdict": "fail", "entries": [["theta", "r"]]}, {"verdict": "pass"}])
    '1 failed check names 1 entry, 0 errata, 1 check passes.'
    >>> verdict_line([{"verdict": "query"}, {"verdict": "pass"}])
    'No check fails: 1 check passes, 1 query to the supplier, 0 errata.'
    """
    n = {v: sum(c["verdict"] == v for c in checks) for v in VERDICTS}

    def k(x, one, many):
        return f"{x} {one if x == 1 else many}"

    errata = k(n["erratum"], "erratum", "errata")
    if n["query"]:
        errata = f"{k(n['query'], 'query', 'queries')} to the supplier, {errata}"
    passes = k(n["pass"], "check passes", "checks pass")
    if not n["fail"]:
        return f"No check fails: {passes}, {errata}."
    at_fault = {tuple(e) for c in checks if c["verdict"] == "fail" for e in (c.get("entries") or [])}
    fails = k(n["fail"], "failed check", "failed checks")
    if at_fault:
        return f"{fails} {'names' if n['fail'] == 1 else 'name'} {k(len(at_fault), 'entry', 'entries')}, {errata}, {passes}."
    return f"{k(n['fail'], 'check fails', 'checks fail')}, {errata}, {passes}."


def file_traceability(chapters: list[dict], checks: list[dict]) -> list[dict]:
    """The model files' own sources (recorded by each review chapter), each with the checks that cite it and
    their verdicts: rows like :func:`analysis.pipeline.assemble.traceability`'s, with the chapter and file."""
    verdict = {c["id"]: c["verdict"] for c in checks}
    rows = []
    for ch in chapters:
        meta = ch.get("meta") or {}
        if meta.get("kind") != KIND_REVIEW:
            continue
        for item in meta.get("catalogue", []):
            ids = [i for i in item.get("checks", []) if i in verdict]
            rows.append({"chapter": ch["id"], "chapter_number": ch["number"], "file": meta.get("file", ""),
                         "item": item["item"], "title": item.get("title", ""), "checks": ids,
                         "counts": {v: sum(verdict[i] == v for i in ids) for v in VERDICTS}})
    return rows


def review_summaries(chapters: list[dict]) -> list[dict]:
    """Per review chapter: its model, compact modes and check-power headline, formatted for the summary."""
    out = []
    for ch in chapters:
        meta = ch.get("meta") or {}
        if meta.get("kind") != KIND_REVIEW:
            continue
        modes = [{"name": m["name"],
                  "eigenvalue": fmt_value({"re": m["re"], "im": m["im"]} if m.get("oscillatory") else m["re"],
                                          spec=".4g").replace("+", "±"),
                  "wn": fmt_value(m["wn"], spec=".4g") if m.get("oscillatory") else "–",
                  "zeta": fmt_value(m["zeta"], spec=".3g") if m.get("oscillatory") else "–",
                  "stable": "stable" if m["stable"] else "unstable"} for m in meta.get("modes", [])]
        power = meta.get("power")
        headline = share = None
        if power and power.get("injected"):
            frac = _f(power.get("fraction", power["detected"] / power["injected"]))
            share = f"{100 * frac:.0f} % ({power['detected']} of {power['injected']})"
            headline = (f"The checks detect {100 * frac:.0f} % of planted single errors "
                        f"({power['detected']} of {power['injected']}).")
        out.append({"chapter": ch["id"], "number": ch["number"], "file": meta.get("file", ""),
                    "title": meta.get("title", ""), "source": meta.get("source", ""), "modes": modes,
                    "power": headline, "power_share": share, "counts": ch.get("counts", {}),
                    "conversion": str(meta.get("conversion", "")),
                    "unstable": [m["name"] for m in modes if m["stable"] != "stable"]})
    return out


def document(chapters: list[dict], catalogue: dict, title: str | None = None, which: str = "report") -> dict:
    """Title and subtitle of the document: the verification manual (``which="verification"``: the tool's own
    evidence, the reviews of its proof models and sets); a review of one model file is titled after the model
    (subtitle: the file's source), a set of reviews after their number; otherwise the report validates the source
    document of ``catalogue`` (its ``title`` and ``part``). ``title`` overrides the title."""
    name = catalogue.get("title", "")
    if which == "verification":
        return {"kind": "verification", "title": title or "Rotorcraft stability analysis: verification manual",
                "subtitle": "The tool's own evidence: its checks applied to proof models and model sets whose "
                            "answers are known" + (f", against “{name}”" if name else ""),
                "detail": "Not the report a reviewer files: that is the validation report (make report). This "
                          "manual shows what the checks find on known models, planted errors included."}
    reviews = [ch.get("meta") or {} for ch in chapters]
    if chapters and all(m.get("kind") == KIND_REVIEW for m in reviews):
        if len(reviews) == 1:
            m = reviews[0]
            return {"kind": "review", "title": title or f"Review of {m.get('title') or m.get('file')}",
                    "subtitle": m.get("source", ""), "detail": f"Model file {m.get('file', '')}, reviewed by "
                    f"the checks of “{catalogue.get('title', 'the source document')}”."}
        return {"kind": "review", "title": title or f"Review of {len(reviews)} model files",
                "subtitle": "; ".join(m.get("title", "") for m in reviews), "detail": ""}
    part = catalogue.get("part", "")
    sub = f"Validation report against “{name}”" + (f" ({part})" if part else "") if name else "Validation report"
    return {"kind": "report", "title": title or "Rotorcraft stability analysis", "subtitle": sub, "detail": ""}


def front_matter(chapters: list[dict], checks: list[dict], trace: list[dict], catalogue: dict,
                 title: str | None = None, which: str = "report") -> dict:
    """Everything the front matter shows, as data for the template.

    Returns
    -------
    dict
        ``doc`` (:func:`document`), ``verdict`` (:func:`verdict_line`), ``fails`` and ``errata`` (rows of
        :func:`numbers_row`), ``reviews`` (:func:`review_summaries`), ``trace`` (the source document's items:
        all of them for a report, only those cited for a review), ``file_trace`` (:func:`file_traceability`).
    """
    metas = {ch["id"]: ch.get("meta") or {} for ch in chapters}
    doc = document(chapters, catalogue, title, which)

    def rows(verdict):
        return [numbers_row(c, metas.get(c["chapter"])) for c in checks if c["verdict"] == verdict]

    return {"doc": doc, "verdict": verdict_line(checks), "fails": rows("fail"), "queries": rows("query"),
            "errata": rows("erratum"),
            "reviews": review_summaries(chapters),
            "trace": [t for t in trace if t["checks"]] if doc["kind"] in ("review", "verification") else trace,
            "file_trace": file_traceability(chapters, checks)}
