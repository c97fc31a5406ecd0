# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %%
# Review of one model set (<name>.set.toml): one aircraft's linear models across its flight envelope, as one
# chapter. The set file comes from ROTORSTAB_MODEL, the chapter id from ROTORSTAB_CHAPTER_ID (default
# set_<name>). Everything read from the files is user input and reaches the page through
# analysis.present.display.user_text.
import os
from pathlib import Path

import numpy as np

from analysis.present import display
from analysis.base.checks import CheckLog
from analysis.requirements import evaluate_review
from analysis.present.display import user_text as T
from analysis.review.sets import TREND_CURVATURE, END_SHARE, TREND_FEW, load_set, member_id, review_set, set_record
from analysis.base.checks import safe_id
from analysis.review import run_checks
from analysis.review.progress import steps
from analysis.review.sections.heave import heave_of
from analysis.present.setfigures import plot_margins, plot_tracks, plot_trends
from analysis.present.settables import (MARGIN_COLUMNS, MEMBER_COLUMNS, MEMBER_FAIL_COLUMNS, OUTLIER_COLUMNS,
                                        SIGN_CHANGE_COLUMNS, TRACK_COLUMNS, TREND_TEST_COLUMNS, margin_rows,
                                        member_fail_rows, member_rows, outlier_rows, requirement_margins,
                                        sign_change_rows, track_rows, trend_test_rows)

SET = os.environ.get("ROTORSTAB_MODEL")
if not SET:
    raise RuntimeError("set ROTORSTAB_MODEL to the set file to review (a .set.toml file)")
ms = load_set(SET)
name = Path(SET).name.removesuffix(".set.toml")
CHAPTER = os.environ.get("ROTORSTAB_CHAPTER_ID") or f"set_{safe_id(name)}"
L = safe_id(CHAPTER).replace("_", "-")
log = CheckLog(CHAPTER)
# the chapter's title is the set file's own (user input, escaped); the file and its source below it
display.html_block(f"<h1>{T(ms.title)}</h1>"
                   f'<p class="review-title">Model set {T(Path(SET).name)}; source: {T(ms.source)}</p>')

# %% [markdown]
# A supplier's linear models of one aircraft across its flight envelope are reviewed here as a whole. Each member
# gets the review of a single model file, summarised in one row. The set's own checks compare the members with
# each other, because a mistyped entry shows as a member that breaks the trend of its neighbours. Modes are
# followed from member to member by the shape of their eigenvectors, so a mode that changes name along the sweep is
# visible.
#
# ## Members

# %%
# each member's own review (the checks of a single model file, not the set's: their ids are the member's), and its
# modes held against the requirements as in a model's review chapter (rows shown here, not counted as the set's)
member_logs, member_comp = [], []
for m in steps(ms.members, "set members", "reviewed"):  # (progress to the build's output, not here)
    rv, ml = run_checks(m.model, CheckLog(f"member_{member_id(m)}"))
    member_logs.append(ml)
    member_comp.append(evaluate_review(rv, CHAPTER, aircraft=ms.aircraft, heave=heave_of(rv)))
# the set's checks; a member's failed check is a failed check of the set (one check per member carries its verdict)
res = review_set(ms, log, member_checks=False, member_logs=member_logs)
failed = [(m, c) for m, ml in zip(ms.members, member_logs) for c in ml.checks if c.verdict == "fail"]
fail_ids = {id(c): f"{L}-member-fail-{k + 1}" for k, (_m, c) in enumerate(failed)}
display.table(member_rows(ms.members, member_logs, fail_ids), MEMBER_COLUMNS, f"tab-{L}-members",
              f"The {len(ms.members)} members in order of speed, with the counts of each member's own review "
              f"(the checks of a single model file; a failed check links to its numbers in "
              f'<a href="#tab-{L}-member-fails"></a>). States compared across the set: {T(", ".join(ms.shared))}.'
              + (f" {T('; '.join(ms.notes))}." if ms.notes else ""),
              spec=["", "", ".3g", ".0f", ".0f", ".0f", ".0f", ""])


# %%
fails_table = display.table(
    member_fail_rows(failed), MEMBER_FAIL_COLUMNS, f"tab-{L}-member-fails",
    "The failed checks of the members' own reviews, with their numbers (value and expected in the quantity's unit).",
    spec=["", ".3g", "", "", ".6g", ".6g", "", "", ""], row_ids=[fail_ids[id(c)] for _m, c in failed] or None)
display.html_block(f'<details class="member-fails"><summary>{len(failed)} failed '
                   f'check{"" if len(failed) == 1 else "s"} of the members\' own reviews, with their numbers'
                   f"</summary>{fails_table._repr_html_()}</details>")

# %% [markdown]
# ## Derivative trends
#
# For each member and each entry, every straight line through two other members close to it (one on each side,
# or two on the same side) predicts the entry. Each prediction's allowance is the accuracy of the entries it uses
# plus a curvature allowance: the largest bend the neighbouring members show, times a fixed factor, over the
# member's spacing. A member is off the trend only when every such line disagrees with it beyond that allowance,
# so one wrong neighbour cannot spoil the test of a correct member. At either end of the sweep only extrapolation
# is available, and the member must also be off by a fixed share of the implied value.
#
# This test needs members enough to show the set's curvature. A published series of one helicopter's models has
# three to six speeds, so widely spaced that a straight line through two of them fits any smooth change. With
# fewer members than a fixed count, only a jump counts: the member's entry is far outside what the straight line
# between its two neighbours and the change between them allow, and a transcription error explains the jump
# against both neighbours. The errors are a shifted decimal point, a sign flipped against neighbours of one sign,
# and two adjacent digits swapped; an end member has neighbours on one side only, so only a shifted decimal is
# told there. A smooth change, however large, is not judged. The table below says which test each line of
# members got, and why.

# %%
tt = res["trend_tests"]
display.table(trend_test_rows(tt), TREND_TEST_COLUMNS, f"tab-{L}-trend-test",
              f"The trend test of each line of members (members of one weight, altitude and cg position): "
              f"leave-one-out lines with {TREND_FEW} members or more, else the jump test.",
              spec=["", ".0f", "", ""])

# %%
out = res["outliers"]
display.table(outlier_rows(out), OUTLIER_COLUMNS, f"tab-{L}-outliers",
              f"Entries off the trend of their neighbours (curvature factor "
              f"{TREND_CURVATURE:g}, end members also off by {END_SHARE:g} of the implied value).",
              spec=["", "", ".6g", ".6g", ".2g", ".4g", "", ""])

# %%
keys = [("u", "u", "Xu"), ("w", "w", "Zw"), ("q", "u", "Mu"), ("q", "w", "Mw"), ("q", "q", "Mq"),
        ("v", "v", "Yv"), ("p", "v", "Lv"), ("p", "p", "Lp"), ("r", "v", "Nv"), ("r", "r", "Nr")]
keys = [k for k in keys if k[0] in ms.shared and k[1] in ms.shared]
fig, axes = display.new_figure(int(np.ceil(len(keys) / 2)), 2, figsize=(7.0, 1.6 * np.ceil(len(keys) / 2)),
                               sharex=True)
x = ms.speeds
_units = dict(zip(ms.members[0].model.states, ms.members[0].model.state_units))
plot_trends(axes, ms, keys, x, out, _units)
display.figure(fig, f"fig-{L}-trends", "Sect. 3.4 derivatives (matrix entries) of the members against speed (a line "
               f'through the members, their speeds in <a href="#tab-{L}-members"></a>); a '
               "cross marks a member off the trend of its neighbours.")

# %%
sc = res["sign_changes"]
display.table(sign_change_rows(sc), SIGN_CHANGE_COLUMNS, f"tab-{L}-signs",
              "Entries whose sign changes across the envelope (members off the trend left out).",
              spec=["", "", "", ".3g"])

# %%
log.table()

# %% [markdown]
# ## Mode tracks
#
# The modes of consecutive members are paired by an optimal assignment. The cost is the dissimilarity of their
# eigenvectors on the shared states (one minus the modal assurance criterion) plus a weighted change of the
# eigenvalue. Sort order plays no part, so two modes whose frequencies cross keep their tracks. A track whose name
# changes along the set is reported: a mode can change character (a real pair that becomes an oscillation), or the
# naming from participation factors can switch between two close candidates.

# %%
tracks = res["tracks"]
display.table(track_rows(tracks), TRACK_COLUMNS, f"tab-{L}-tracks",
              "Mode tracks across the set.", spec=["", "", "", ".0f"])

# %%
fig, axes = display.new_figure(1, 3, figsize=(7.2, 2.8))
plot_tracks(axes, tracks, x)
display.figure(fig, f"fig-{L}-tracks", "Mode tracks against speed: natural frequency, damping ratio, and the "
               "s-plane path (the last member's speed at the end of each path).")

# %% [markdown]
# ## Requirement margins against speed
#
# Each member's modes are held against the requirements as in the review of a single model file (the shipped
# criteria and the user's, the flight regime and trim speed of the member's own review). The margin is how far
# a mode is inside the limit, in the limit's unit; for each member the smallest margin over the modes a
# requirement applies to is the one drawn. These rows describe the members and are not the set's own rows.

# %%
by_req = requirement_margins(ms.members, member_comp)
evaluated = {k: e for k, e in by_req.items() if e["margin"]}
speed_of = {m.label: m.speed for m in ms.members}


display.table(
    margin_rows(evaluated, speed_of), MARGIN_COLUMNS, f"tab-{L}-margins",
    "Requirement margins across the set: per requirement evaluated on at least one member, the members that meet "
    "it and the smallest margin (the binding member and mode); the citations are those of the review chapters' "
    "table of the requirements held. Requirements that apply to no member or whose limit "
    f"was not read: {T(', '.join(sorted(set(by_req) - set(evaluated))) or 'none')}.",
    spec=["", "", ".0f", ".0f", ".0f", ".3g", ".3g", ""])

# %%
if evaluated:
    n = len(evaluated)
    fig, axes = display.new_figure(int(np.ceil(n / 2)), 2 if n > 1 else 1,
                                   figsize=(7.0, 1.9 * np.ceil(n / 2)), sharex=True, squeeze=False)
    plot_margins(axes, ms, evaluated)
    out_fig = display.figure(fig, f"fig-{L}-margins", "The smallest margin of each requirement evaluated on the "
                             "members against member speed (positive: inside the limit; a cross: a member that "
                             "does not meet it; a member the requirement does not apply to, or with an infinite margin, every mode stable, "
                             "is a gap in the line).")
else:
    out_fig = display.md("No requirement was evaluated on any member (none applies, or their limits were not read).")
out_fig

# %%
# the set for results.json's "sets": members and conditions, tracks (one value per member, in member order), outliers
log.sets.append(set_record(ms, CHAPTER, tracks, out, tt))
log.save()
