"""The set chapter's sections as displayable blocks: members, derivative trends, mode tracks, requirement margins."""

from __future__ import annotations

import numpy as np

from analysis.present import display
from analysis.present.display import user_text as T
from analysis.present.setfigures import plot_margins, plot_tracks, plot_trends
from analysis.present.settables import (MARGIN_COLUMNS, MEMBER_COLUMNS, MEMBER_FAIL_COLUMNS, OUTLIER_COLUMNS,
                                        SIGN_CHANGE_COLUMNS, TRACK_COLUMNS, TREND_TEST_COLUMNS, margin_rows,
                                        member_fail_rows, member_rows, outlier_rows, requirement_margins,
                                        sign_change_rows, track_rows, trend_test_rows)
from analysis.review.sets import END_SHARE, TREND_CURVATURE, TREND_FEW

__all__ = ["TREND_KEYS", "heading", "member_failures", "members_table", "member_fails", "trend_test_table",
           "outliers_table", "trend_keys", "trends_figure", "sign_changes_table", "tracks_table", "tracks_figure",
           "evaluated_margins", "margins_table", "margins_figure"]

#: The Sect. 3.4 derivatives drawn against speed: row state, column state, name.
TREND_KEYS = [("u", "u", "Xu"), ("w", "w", "Zw"), ("q", "u", "Mu"), ("q", "w", "Mw"), ("q", "q", "Mq"),
              ("v", "v", "Yv"), ("p", "v", "Lv"), ("p", "p", "Lp"), ("r", "v", "Nv"), ("r", "r", "Nr")]


def heading(ms, file_name: str):
    """The chapter's heading: the set file's own title, its name and its source (user text, escaped).

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (``title``, ``source``).
    file_name : str
        The set file's name (without its folder).

    Returns
    -------
    object
        A displayable block: ``<h1>`` and the line below it.
    """
    return display.html_block(f"<h1>{T(ms.title)}</h1>"
                              f'<p class="review-title">Model set {T(file_name)}; source: {T(ms.source)}</p>')


def member_failures(members, member_logs, L: str) -> tuple[list, dict]:
    """The failed checks of the members' own reviews, and the HTML id of each one's row.

    Parameters
    ----------
    members : sequence of analysis.review.sets.Member
        The members, in order of speed.
    member_logs : sequence of analysis.base.checks.CheckLog
        Each member's own review.
    L : str
        The chapter's label prefix (ids ``<L>-member-fail-1`` ...).

    Returns
    -------
    (list of (Member, Check), dict)
        Each failed check with its member, in member order; ``id(check)`` -> its row's id.
    """
    failed = [(m, c) for m, ml in zip(members, member_logs) for c in ml.checks if c.verdict == "fail"]
    return failed, {id(c): f"{L}-member-fail-{k + 1}" for k, (_m, c) in enumerate(failed)}


def members_table(ms, member_logs, L: str):
    """The members in order of speed, with the counts of each member's own review.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (members, shared states, notes).
    member_logs : sequence of analysis.base.checks.CheckLog
        Each member's own review.
    L : str
        The chapter's label prefix (``tab-<L>-members``).

    Returns
    -------
    object
        The table of :data:`analysis.present.settables.MEMBER_COLUMNS` (speed [m/s]); a failed check links to its
        row in :func:`member_fails`.
    """
    _failed, fail_ids = member_failures(ms.members, member_logs, L)
    return display.table(
        member_rows(ms.members, member_logs, fail_ids), MEMBER_COLUMNS, f"tab-{L}-members",
        f"The {len(ms.members)} members in order of speed, with the counts of each member's own review "
        f"(the checks of a single model file; a failed check links to its numbers in "
        f'<a href="#tab-{L}-member-fails"></a>). States compared across the set: {T(", ".join(ms.shared))}.'
        + (f" {T('; '.join(ms.notes))}." if ms.notes else ""), spec=["", "", ".3g", ".0f", ".0f", ".0f", ".0f", ""])


def member_fails(ms, member_logs, L: str):
    """The failed checks of the members' own reviews with their numbers, folded in a details element.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (members).
    member_logs : sequence of analysis.base.checks.CheckLog
        Each member's own review.
    L : str
        The chapter's label prefix (``tab-<L>-member-fails``, rows ``<L>-member-fail-1`` ...).

    Returns
    -------
    object
        The ``<details>`` block whose summary counts the failed checks, holding the table of
        :data:`analysis.present.settables.MEMBER_FAIL_COLUMNS` (value and expected in the quantity's unit).
    """
    failed, fail_ids = member_failures(ms.members, member_logs, L)
    fails_table = display.table(
        member_fail_rows(failed), MEMBER_FAIL_COLUMNS, f"tab-{L}-member-fails",
        "The failed checks of the members' own reviews, with their numbers (value and expected in the quantity's "
        "unit).", spec=["", ".3g", "", "", ".6g", ".6g", "", "", ""],
        row_ids=[fail_ids[id(c)] for _m, c in failed] or None)
    return display.html_block(f'<details class="member-fails"><summary>{len(failed)} failed '
                              f'check{"" if len(failed) == 1 else "s"} of the members\' own reviews, with their '
                              f"numbers</summary>{fails_table._repr_html_()}</details>")


def trend_test_table(tt, L: str):
    """The trend test each line of members got (leave-one-out lines or the jump test), and why.

    Parameters
    ----------
    tt : sequence of analysis.review.sets.TrendTest
        ``review_set(...)["trend_tests"]``.
    L : str
        The chapter's label prefix (``tab-<L>-trend-test``).

    Returns
    -------
    object
        The table of :data:`analysis.present.settables.TREND_TEST_COLUMNS`.
    """
    return display.table(trend_test_rows(tt), TREND_TEST_COLUMNS, f"tab-{L}-trend-test",
                         f"The trend test of each line of members (members of one weight, altitude and cg position): "
                         f"leave-one-out lines with {TREND_FEW} members or more, else the jump test.",
                         spec=["", ".0f", "", ""])


def outliers_table(outliers, L: str):
    """The entries off the trend of their neighbours.

    Parameters
    ----------
    outliers : sequence of analysis.review.sets.TrendOutlier
        ``review_set(...)["outliers"]``.
    L : str
        The chapter's label prefix (``tab-<L>-outliers``).

    Returns
    -------
    object
        The table of :data:`analysis.present.settables.OUTLIER_COLUMNS` (values in the entry's unit).
    """
    return display.table(outlier_rows(outliers), OUTLIER_COLUMNS, f"tab-{L}-outliers",
                         f"Entries off the trend of their neighbours (curvature factor "
                         f"{TREND_CURVATURE:g}, end members also off by {END_SHARE:g} of the implied value).",
                         spec=["", "", ".6g", ".6g", ".2g", ".4g", "", ""])


def trend_keys(ms) -> list[tuple[str, str, str]]:
    """The derivatives of :data:`TREND_KEYS` whose row and column states every member has.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (``shared`` states).

    Returns
    -------
    list of (str, str, str)
        Row state, column state and name, in the order of :data:`TREND_KEYS`.
    """
    return [k for k in TREND_KEYS if k[0] in ms.shared and k[1] in ms.shared]


def trends_figure(ms, outliers, L: str):
    """The Sect. 3.4 derivatives of the members against speed, a cross on a member off the trend.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (members, speeds [m/s], the first member's state units).
    outliers : sequence of analysis.review.sets.TrendOutlier
        ``review_set(...)["outliers"]``.
    L : str
        The chapter's label prefix (``fig-<L>-trends``).

    Returns
    -------
    object
        The figure (two columns of entries against speed [m/s]).
    """
    keys = trend_keys(ms)
    fig, axes = display.new_figure(int(np.ceil(len(keys) / 2)), 2, figsize=(7.0, 1.6 * np.ceil(len(keys) / 2)),
                                   sharex=True)
    units = dict(zip(ms.members[0].model.states, ms.members[0].model.state_units))
    plot_trends(axes, ms, keys, ms.speeds, outliers, units)
    return display.figure(fig, f"fig-{L}-trends", "Sect. 3.4 derivatives (matrix entries) of the members against "
                          f'speed (a line through the members, their speeds in <a href="#tab-{L}-members"></a>); a '
                          "cross marks a member off the trend of its neighbours.")


def sign_changes_table(sc, L: str):
    """The entries whose sign changes across the envelope.

    Parameters
    ----------
    sc : sequence of analysis.review.sets.SignChange
        ``review_set(...)["sign_changes"]``.
    L : str
        The chapter's label prefix (``tab-<L>-signs``).

    Returns
    -------
    object
        The table of :data:`analysis.present.settables.SIGN_CHANGE_COLUMNS` (zero crossing [m/s]).
    """
    return display.table(sign_change_rows(sc), SIGN_CHANGE_COLUMNS, f"tab-{L}-signs",
                         "Entries whose sign changes across the envelope (members off the trend left out).",
                         spec=["", "", "", ".3g"])


def tracks_table(tracks, L: str):
    """The mode tracks across the set, with the names each takes along it.

    Parameters
    ----------
    tracks : sequence of analysis.review.sets.ModeTrack
        ``review_set(...)["tracks"]``.
    L : str
        The chapter's label prefix (``tab-<L>-tracks``).

    Returns
    -------
    object
        The table of :data:`analysis.present.settables.TRACK_COLUMNS`.
    """
    return display.table(track_rows(tracks), TRACK_COLUMNS, f"tab-{L}-tracks", "Mode tracks across the set.",
                         spec=["", "", "", ".0f"])


def tracks_figure(tracks, ms, L: str):
    """The mode tracks against speed: natural frequency, damping ratio, and the s-plane path.

    Parameters
    ----------
    tracks : sequence of analysis.review.sets.ModeTrack
        ``review_set(...)["tracks"]``.
    ms : analysis.review.sets.ModelSet
        The set (the members' speeds [m/s]).
    L : str
        The chapter's label prefix (``fig-<L>-tracks``).

    Returns
    -------
    object
        The figure (natural frequency [rad/s], damping ratio [-], s-plane [1/s]).
    """
    fig, axes = display.new_figure(1, 3, figsize=(7.2, 2.8))
    plot_tracks(axes, tracks, ms.speeds)
    return display.figure(fig, f"fig-{L}-tracks", "Mode tracks against speed: natural frequency, damping ratio, and "
                          "the s-plane path (the last member's speed at the end of each path).")


def evaluated_margins(ms, member_comp) -> tuple[dict, dict]:
    """The requirement margins per member, and those of the requirements evaluated on at least one member.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (members).
    member_comp : sequence of analysis.requirements.Compliance
        Each member's modes held against the requirements, in member order.

    Returns
    -------
    (dict, dict)
        Every requirement's margins (:func:`analysis.present.settables.requirement_margins`), and the subset with
        a margin on some member.
    """
    by_req = requirement_margins(ms.members, member_comp)
    return by_req, {k: e for k, e in by_req.items() if e["margin"]}


def margins_table(ms, member_comp, L: str):
    """Per requirement evaluated on a member: the members that meet it and the smallest margin.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (members and their speeds [m/s]).
    member_comp : sequence of analysis.requirements.Compliance
        Each member's modes held against the requirements, in member order.
    L : str
        The chapter's label prefix (``tab-<L>-margins``).

    Returns
    -------
    object
        The table of :data:`analysis.present.settables.MARGIN_COLUMNS` (margin in the unit of the quantity); its
        caption lists the requirements that apply to no member or whose limit was not read.
    """
    by_req, evaluated = evaluated_margins(ms, member_comp)
    speed_of = {m.label: m.speed for m in ms.members}
    return display.table(
        margin_rows(evaluated, speed_of), MARGIN_COLUMNS, f"tab-{L}-margins",
        "Requirement margins across the set: per requirement evaluated on at least one member, the members that meet "
        "it and the smallest margin (the binding member and mode); the citations are those of the review chapters' "
        "table of the requirements held. Requirements that apply to no member or whose limit "
        f"was not read: {T(', '.join(sorted(set(by_req) - set(evaluated))) or 'none')}.",
        spec=["", "", ".0f", ".0f", ".0f", ".3g", ".3g", ""])


def margins_figure(ms, member_comp, L: str):
    """The smallest margin of each requirement evaluated on the members against member speed.

    Parameters
    ----------
    ms : analysis.review.sets.ModelSet
        The set (members and their speeds [m/s]).
    member_comp : sequence of analysis.requirements.Compliance
        Each member's modes held against the requirements, in member order.
    L : str
        The chapter's label prefix (``fig-<L>-margins``).

    Returns
    -------
    object
        The figure (margin in the limit's unit against speed [m/s]), or a note that no requirement was evaluated.
    """
    _by_req, evaluated = evaluated_margins(ms, member_comp)
    if not evaluated:
        return display.md("No requirement was evaluated on any member (none applies, or their limits were not read).")
    n = len(evaluated)
    fig, axes = display.new_figure(int(np.ceil(n / 2)), 2 if n > 1 else 1,
                                   figsize=(7.0, 1.9 * np.ceil(n / 2)), sharex=True, squeeze=False)
    plot_margins(axes, ms, evaluated)
    return display.figure(fig, f"fig-{L}-margins", "The smallest margin of each requirement evaluated on the "
                          "members against member speed (positive: inside the limit; a cross: a member that "
                          "does not meet it; a member the requirement does not apply to, or with an infinite "
                          "margin, every mode stable, is a gap in the line).")
