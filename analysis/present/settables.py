"""Rows of the model-set chapter's tables: check values as cells, entry units, requirement margins per member."""

from __future__ import annotations

import numpy as np

from analysis.present.display import user_text

__all__ = ["cell_value", "entry_unit", "requirement_margins", "margin_row"]


def cell_value(v):
    """A check's value for a table cell: a number as a number, anything else as (escaped) text.

    Parameters
    ----------
    v : object
        A check's computed, implied or published value.

    Returns
    -------
    float or Markup
        ``v`` itself when it is a number, else its text escaped for HTML.
    """
    if isinstance(v, (int, float, np.number)) and not isinstance(v, bool):
        return v
    return user_text(v if isinstance(v, str) else repr(v))


def entry_unit(units: dict, r: str, c: str) -> str:
    """Unit of the entry d(r')/d(c) of A: the row state's unit per second per the column state's unit.

    Parameters
    ----------
    units : dict
        State name -> its unit (``"m/s"``, ``"rad/s"``, ``"rad"`` ...).
    r, c : str
        Row and column state of the entry.

    Returns
    -------
    str
        ``"1/s"`` when both states have one unit, else ``"(<row unit>)/s per <column unit>"``.
    """
    ur, uc = units.get(r, "-"), units.get(c, "-")
    return "1/s" if ur == uc else f"({ur})/s per {uc}"


def requirement_margins(members, comps) -> dict:
    """Per requirement, the verdicts over the members and each member's smallest margin.

    Parameters
    ----------
    members : sequence of analysis.review.sets.Member
        The set's members, in order.
    comps : sequence of analysis.requirements.Compliance
        Each member's requirement rows (:func:`analysis.requirements.evaluate_review`), in member order.

    Returns
    -------
    dict
        Requirement id -> ``{"citation", "quantity", "unit", "verdicts": {verdict: count}, "margin": {member
        label: (smallest margin [unit of the quantity], met, binding mode)}}``.
    """
    by_req = {}
    for m, comp in zip(members, comps):
        for r in comp.rows:
            e = by_req.setdefault(r.requirement, {"citation": r.citation, "quantity": r.quantity, "unit": r.unit,
                                                  "verdicts": {}, "margin": {}, "mode": {}})
            e["verdicts"][r.verdict] = e["verdicts"].get(r.verdict, 0) + 1
            if r.verdict in ("meets", "does not meet") and not np.isnan(r.margin):
                if m.label not in e["margin"] or r.margin < e["margin"][m.label][0]:
                    e["margin"][m.label] = (float(r.margin), r.verdict == "meets", r.mode)
    return by_req


def margin_row(k: str, e: dict, speed_of: dict) -> list:
    """One requirement's row: members evaluated, meeting and not, and the binding member (smallest margin) and mode.

    Parameters
    ----------
    k : str
        The requirement id.
    e : dict
        Its entry of :func:`requirement_margins` (with at least one margin).
    speed_of : dict
        Member label -> its speed [m/s].

    Returns
    -------
    list
        ``[id, quantity [unit], evaluated, meet, do not meet, smallest margin, at speed [m/s], binding mode]``.
    """
    label, (margin, _ok, mode) = min(e["margin"].items(), key=lambda kv: kv[1][0])
    oks = [ok for _mg, ok, _md in e["margin"].values()]
    return [user_text(k), user_text(f"{e['quantity']} [{e['unit'] or '-'}]"), len(oks), sum(oks),
            len(oks) - sum(oks), margin if np.isfinite(margin) else user_text("∞ (every mode stable)"),
            speed_of[label], user_text(mode)]
