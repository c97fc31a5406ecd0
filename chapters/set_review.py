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
# analysis.present.display.user_text; the tables and figures are built by analysis.present.setsections.
import os
from pathlib import Path

from analysis.base.checks import CheckLog, safe_id
from analysis.present import setsections as show
from analysis.requirements import evaluate_review
from analysis.review import run_checks
from analysis.review.progress import steps
from analysis.review.sections.heave import heave_of
from analysis.review.sets import load_set, member_id, review_set, set_record

SET = os.environ.get("ROTORSTAB_MODEL")
if not SET:
    raise RuntimeError("set ROTORSTAB_MODEL to the set file to review (a .set.toml file)")
ms = load_set(SET)
name = Path(SET).name.removesuffix(".set.toml")
CHAPTER = os.environ.get("ROTORSTAB_CHAPTER_ID") or f"set_{safe_id(name)}"
L = safe_id(CHAPTER).replace("_", "-")
log = CheckLog(CHAPTER)
# the chapter's title is the set file's own (user input, escaped); the file and its source below it
show.heading(ms, Path(SET).name)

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
show.members_table(ms, member_logs, L)

# %%
show.member_fails(ms, member_logs, L)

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
show.trend_test_table(res["trend_tests"], L)

# %%
show.outliers_table(res["outliers"], L)

# %%
show.trends_figure(ms, res["outliers"], L)

# %%
show.sign_changes_table(res["sign_changes"], L)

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
show.tracks_table(res["tracks"], L)

# %%
show.tracks_figure(res["tracks"], ms, L)

# %% [markdown]
# ## Requirement margins against speed
#
# Each member's modes are held against the requirements as in the review of a single model file (the shipped
# criteria and the user's, the flight regime and trim speed of the member's own review). The margin is how far
# a mode is inside the limit, in the limit's unit; for each member the smallest margin over the modes a
# requirement applies to is the one drawn. These rows describe the members and are not the set's own rows.

# %%
show.margins_table(ms, member_comp, L)

# %%
show.margins_figure(ms, member_comp, L)

# %%
# the set for results.json's "sets": members and conditions, tracks (one value per member, in member order), outliers
log.sets.append(set_record(ms, CHAPTER, res["tracks"], res["outliers"], res["trend_tests"]))
log.save()
