"""Rows of the model-set chapter's tables: check values as cells, entry units, requirement margins per member."""

from __future__ import annotations

import numpy as np

from analysis.present.display import Markup, user_text

__all__ = ["cell_value", "entry_unit", "requirement_margins", "margin_row", "local_name", "MEMBER_COLUMNS",
           "member_rows", "MEMBER_FAIL_COLUMNS", "member_fail_rows", "TREND_TEST_COLUMNS", "trend_test_rows",
           "OUTLIER_COLUMNS", "outlier_rows", "SIGN_CHANGE_COLUMNS", "sign_change_rows", "TRACK_COLUMNS",
           "track_rows", "MARGIN_COLUMNS", "margin_rows"]

#: Headers of :func:`member_rows`.
MEMBER_COLUMNS = ["member", "speed as given", "speed [m/s]", "states", "pass", "erratum", "fail",
                  "failed checks of its own review"]
#: Headers of :func:`member_fail_rows`.
MEMBER_FAIL_COLUMNS = ["member", "speed [m/s]", "check", "quantity [unit]", "value",
                       "expected (implied, else published)", "tolerance", "entries", "error class"]
#: Headers of :func:`trend_test_rows`.
TREND_TEST_COLUMNS = ["members of one condition", "members", "trend test", "why"]
#: Headers of :func:`outlier_rows`.
OUTLIER_COLUMNS = ["member", "entry", "value", "implied by the neighbours", "allowance", "ratio", "error class",
                   "test"]
#: Headers of :func:`sign_change_rows`.
SIGN_CHANGE_COLUMNS = ["entry", "from member", "to member", "zero crossing near [m/s]"]
#: Headers of :func:`track_rows`.
TRACK_COLUMNS = ["track", "name changes", "names along the set", "members"]
#: Headers of :func:`margin_rows`.
MARGIN_COLUMNS = ["requirement", "quantity [unit]", "members evaluated", "meet", "do not meet",
                  "smallest margin [unit of the quantity]", "at speed [m/s]", "binding mode"]


def local_name(check) -> str:
    """A check's id without its chapter: ``review_x.sanity.u.theta`` -> ``sanity.u.theta``.

    Parameters
    ----------
    check : analysis.base.checks.Check
        A check of a member's own review.

    Returns
    -------
    str
        The id after the first dot.
    """
    return check.id.split(".", 1)[1]


def _none(rows: list, n: int) -> list:
    return rows or [["none"] + [""] * (n - 1)]


def member_rows(members, member_logs, fail_ids: dict) -> list[list]:
    """One row per member (:data:`MEMBER_COLUMNS`): its speed as given and in m/s, states, its own review's counts.

    Parameters
    ----------
    members : sequence of analysis.review.sets.Member
        The members, in order of speed.
    member_logs : sequence of analysis.base.checks.CheckLog
        Each member's own review.
    fail_ids : dict
        ``id(check)`` -> the HTML id of the failed check's row in :func:`member_fail_rows`' table.

    Returns
    -------
    list of list
        The rows; a failed check links to its row.
    """
    rows = []
    for m, ml in zip(members, member_logs):
        c = ml.counts()
        g = m.condition["as_given"]
        links = [Markup(f'<a href="#{fail_ids[id(x)]}">{user_text(local_name(x))}</a>') for x in ml.checks
                 if x.verdict == "fail"]
        rows.append([user_text(m.label), f"{g['speed'][0]:g} {g['speed'][1]}", m.speed, m.model.n_states,
                     c["pass"], c["erratum"], c["fail"], Markup(", ".join(links)) if links else "–"])
    return rows


def member_fail_rows(failed) -> list[list]:
    """The failed checks of the members' own reviews with their numbers (:data:`MEMBER_FAIL_COLUMNS`).

    Parameters
    ----------
    failed : sequence of (Member, Check)
        Each failed check with its member.

    Returns
    -------
    list of list
        Member, speed [m/s], check, quantity, value, expected (implied, else published), tolerance, entries and
        error class; one row ``none`` when nothing failed.
    """
    return _none([[user_text(m.label), m.speed, user_text(local_name(c)), user_text(c.quantity),
                   cell_value(c.computed), cell_value(c.implied if c.implied is not None else c.published),
                   user_text(c.tolerance), user_text(", ".join(f"d{r}/d{q}" for r, q in (c.entries or [])) or "–"),
                   user_text(c.error_class or "–")] for m, c in failed], len(MEMBER_FAIL_COLUMNS))


def trend_test_rows(tests) -> list[list]:
    """The trend test of each line of members (:data:`TREND_TEST_COLUMNS`).

    Parameters
    ----------
    tests : sequence of analysis.review.sets.TrendTest
        ``review_set(...)["trend_tests"]``.

    Returns
    -------
    list of list
        The condition (or ``speed only``), the number of members, the test and why.
    """
    return [[user_text("; ".join(f"{k} {v:g}" for k, v in t.condition.items()) or "speed only"), len(t.members),
             user_text(t.test), user_text(t.reason)] for t in tests]


def outlier_rows(outliers) -> list[list]:
    """Entries off the trend of their neighbours (:data:`OUTLIER_COLUMNS`).

    Parameters
    ----------
    outliers : sequence of analysis.review.sets.Outlier
        ``review_set(...)["outliers"]``.

    Returns
    -------
    list of list
        Member, entry, value and implied value [unit of the entry], allowance, ratio [-], error class, test; one
        row ``none`` when there are none.
    """
    return _none([[user_text(o.member), f"({user_text(o.entry[0])},{user_text(o.entry[1])})", o.value, o.expected,
                   o.allowance, o.ratio, user_text(o.error_class or "–"), user_text(o.test)] for o in outliers],
                 len(OUTLIER_COLUMNS))


def sign_change_rows(changes) -> list[list]:
    """Entries whose sign changes across the envelope (:data:`SIGN_CHANGE_COLUMNS`).

    Parameters
    ----------
    changes : sequence of analysis.review.sets.SignChange
        ``review_set(...)["sign_changes"]``.

    Returns
    -------
    list of list
        Entry, the two members, the speed of the zero crossing [m/s]; one row ``none`` when there are none.
    """
    return _none([[f"({user_text(s.entry[0])},{user_text(s.entry[1])})", user_text(s.between[0]),
                   user_text(s.between[1]), s.speed] for s in changes], len(SIGN_CHANGE_COLUMNS))


def track_rows(tracks) -> list[list]:
    """The mode tracks across the set (:data:`TRACK_COLUMNS`).

    Parameters
    ----------
    tracks : sequence of analysis.review.sets.ModeTrack
        ``review_set(...)["tracks"]``.

    Returns
    -------
    list of list
        Track name, whether its name changes, the names along the set, the members it has a root in.
    """
    return [[user_text(t.name), "yes" if t.renamed else "no",
             user_text(" → ".join(dict.fromkeys(n for n in t.names if n is not None))),
             sum(v is not None for v in t.values)] for t in tracks]


def margin_rows(evaluated: dict, speed_of: dict) -> list[list]:
    """:func:`margin_row` of each requirement evaluated (:data:`MARGIN_COLUMNS`); one row ``none`` without any.

    Parameters
    ----------
    evaluated : dict
        Requirement id -> its entry of :func:`requirement_margins`, those with a margin.
    speed_of : dict
        Member label -> its speed [m/s].

    Returns
    -------
    list of list
        The rows.
    """
    return _none([margin_row(k, e, speed_of) for k, e in evaluated.items()], len(MARGIN_COLUMNS))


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
