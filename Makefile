# Rotorcraft stability analysis: literate validation report.
# `make report` and `make test` set everything up themselves (virtual environment in .venv).

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
# seconds: per chapter cell in make report and make verification; make review's whole time limit (reading, the
# chapter, the report), past which it is 'not reviewed: time limit', exit 3
TIMEOUT ?= 600

# Variables a user or a CI job sets are text, never commands. make exports a variable set on the command line to
# every recipe, expanding it first (MODEL='$(shell touch F)' ran there), so none of them is exported: those that
# are text for the tool (MODEL, REQUIRE, STRICT, CRITERIA, OLD) reach it through their own environment variables,
# read with $(value ...) (unexpanded), and those the Makefile itself uses as paths or words (below) may hold only
# letters, digits and / . _ - + : checked on their text ($(value ...)) before anything expands them.
# (the list is unexported at the end of this file: an unexport before a `?=` would define the variable empty)
USER_VARS    := PYTHON B CACHE CH DOC BASELINE MODELS TIMEOUT KERNEL FUZZ_EXAMPLES MODEL REQUIRE STRICT CRITERIA OLD \
                DOCUMENT PDF
_SAFE_CHARS  := a b c d e f g h i j k l m n o p q r s t u v w x y z A B C D E F G H I J K L M N O P Q R S T U V W X Y Z \
                0 1 2 3 4 5 6 7 8 9 / . _ - +
_drop         = $(if $(2),$(call _drop,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
# $(call unsafe,NAME): the characters of NAME's text outside _SAFE_CHARS (empty when it is safe)
unsafe        = $(strip $(call _drop,$(value $(1)),$(_SAFE_CHARS))$(if $(word 2,x$(value $(1))x), (a space)))
PATH_VARS    := PYTHON B CACHE CH DOC BASELINE MODELS TIMEOUT KERNEL FUZZ_EXAMPLES DOCUMENT PDF
$(foreach v,$(PATH_VARS),$(if $(call unsafe,$(v)),$(error $(v) may hold only letters, digits and / . _ - + \
  (a path or a word, never a command): its text '$(value $(v))' holds $(call unsafe,$(v)))))
$(foreach v,TIMEOUT FUZZ_EXAMPLES,$(if $(strip $(call _drop,$(value $(v)),0 1 2 3 4 5 6 7 8 9)),$(error $(v) must be \
  a whole number, not '$(value $(v))')))

# Python writes its bytecode caches (__pycache__/, ignored by git) for the build's processes and the tests: where the
# machine sets PYTHONDONTWRITEBYTECODE, every `python -m analysis` step, kernel and test worker would compile the
# package afresh (about 1 s of each of the build's hundred-odd processes, 5 s of each test worker's collection).
unexport PYTHONDONTWRITEBYTECODE

B       ?= build
# Content-addressed caches that outlive `make clean` (formula SVGs, the front matter's PDF); `make distclean` empties.
CACHE   ?= .cache
export ROTORSTAB_MATH_CACHE := $(abspath $(CACHE))/math

CH      ?= chapters
CHAPTER_SRC := $(sort $(wildcard $(CH)/[0-9]*.py))
# Two documents. DOC=report (the default): the user's report, filed by a reviewer: the textbook chapters and one
# review chapter per model file or set in $(MODELS). DOC=verification (`make verification`): the tool's verification
# manual, its own evidence: the reviews of the proof models and proof sets, with their check-power and
# localization tables. Each has its own parts folder, output folder, validation matrix, results.json and baseline.
DOC          ?= report
ifeq ($(value DOC),verification)
P            := $(B)/verification-parts
OUT          := $(B)/verification
BASELINE     ?= validation/verification-baseline.json
else ifeq ($(value DOC),report)
P            := $(B)/parts
OUT          := $(B)/report
BASELINE     ?= validation/baseline.json
else
$(error DOC must be report or verification, not '$(value DOC)')
endif
# PDF=no: a draft, the HTML page, results.json and checks.xml without report.pdf (no chapter PDF is rendered, no
# front matter laid out: about half the rendering time), for a writer at work on a chapter; not the filed document.
# The mode is kept in $(P)/pdf.mode: switching it renders every part again.
PDF          ?= yes
ifeq ($(filter yes no,$(value PDF)),)
$(error PDF must be yes or no, not '$(value PDF)')
endif
NO_PDF       := $(if $(filter no,$(PDF)),--no-pdf)
# Model reviews: one chapter per model file, all executed from chapters/model_review.py. The proof
# models (analysis/pipeline/proofmodels.py: the R50 and AF25B data files, the AF25B permuted, X-Cell linearizations) are
# written to $(B)/models by one command; every *.toml and *.mat in $(MODELS) is the user's. Chapter stems:
# 90_review_<name> (proof, in the verification manual), 91_review_<name> (user, in the report); file names must be
# [A-Za-z0-9_.+-] (the chapter id). `make MODELS=/empty report` builds the textbook chapters alone.
MODELS       ?= models
PROOF_FILES  := $(if $(filter verification,$(DOC)),r50_hover.toml af25b_40kt.toml af25b_40kt_permuted.toml af25b_40kt_stabilizer.toml \
                xcell_hover_12.toml xcell_hover_8.toml \
                xcell_10mps_12.toml xcell_10mps_8.mat r50_hover_inferred.toml af25b_40kt_inferred.toml \
                xcell_hover_8_4d.toml xcell_10mps_8_4d.toml xcell_20mps_8_4d.toml xcell_hover_8_4s.toml \
                xcell_10mps_8_4s.toml xcell_20mps_8_4s.toml xcell_10mps_8_4d_mixed.toml xcell_hover_hybrid.toml \
                xcell_10mps_8_f32.toml xcell_10mps_8_deg.toml xcell_10mps_8_alpha.toml \
                xcell_20mps_4_long.toml xcell_20mps_2_wq.toml)
PROOF_MODELS := $(PROOF_FILES:%=$(B)/models/%)
# Requirements: the user's criteria files ($(CRITERIA)/*.toml) are held beside the shipped set
# (analysis/data/criteria/) on every model; REQUIRE names requirement ids required of every model (space or comma
# separated; a model file adds its own in [requirements] required = [...]): a "does not meet" of those fails the build.
CRITERIA     ?= criteria
REQUIRE      ?=
# (its text as given: a folder whose name has a space or a $ is the tool's to read; it refuses a folder that is
# missing or unreadable; the dependency list below is made only from a name of the safe characters)
export ROTORSTAB_CRITERIA := $(if $(value CRITERIA),$(if $(filter /%,$(value CRITERIA)),,$(CURDIR)/)$(value CRITERIA))
# its text as given, never expanded by make (a $(...) in it stays text; the criteria reader refuses it)
REQUIRE_TEXT := $(value REQUIRE)
export ROTORSTAB_REQUIRE  := $(REQUIRE_TEXT)
CRITERIA_DEPS := $(if $(call unsafe,CRITERIA),,$(wildcard $(value CRITERIA)/*.toml)) $(P)/require.txt
# Document control of the filed report (analysis/io/document.py): DOCUMENT names a TOML file with one [document]
# table (number, revision, date, organisation, prepared/checked/approved, revisions); report.toml at the top of the
# checkout by default when it exists (none for the verification manual unless DOCUMENT is given). A path of the
# safe characters (PATH_VARS), never expanded by make.
DOCUMENT_TEXT := $(if $(filter undefined,$(origin DOCUMENT)),$(if $(filter report,$(DOC)),$(wildcard report.toml)),$(value DOCUMENT))
export ROTORSTAB_DOCUMENT := $(if $(DOCUMENT_TEXT),$(abspath $(DOCUMENT_TEXT)))
# STRICT=1: a query (a typical expectation of the source that does not hold: a question for the model's supplier)
# fails the build as a failed check does (read by `analysis verdict` and the review command; text, never expanded)
STRICT       ?=
export ROTORSTAB_STRICT := $(value STRICT)
# Goals that build no document: the chapter lists below are not listed (no script runs while the Makefile is read)
NO_DOC_GOALS := help setup lock clean distclean review test test-slow fuzz bench docs docs-setup
DOC_GOAL     := $(if $(MAKECMDGOALS),$(filter-out $(NO_DOC_GOALS),$(MAKECMDGOALS)),)
# the user's files, by a script that names and leaves out any file whose name is outside [A-Za-z0-9_.+-]: such a
# name would reach make's $(eval ...) and the shell ($, quotes, ;, spaces); they are the report's, not the manual's
USER_MODELS  := $(if $(DOC_GOAL),$(if $(filter report,$(DOC)),$(shell $(PYTHON) analysis/pipeline/modelnames.py '$(MODELS)')))
review_stem   = $(1)_review_$(basename $(notdir $(2)))
REVIEW_STEMS := $(foreach m,$(PROOF_MODELS),$(call review_stem,90,$(m))) \
                $(foreach m,$(USER_MODELS),$(call review_stem,91,$(m)))
# Model sets: one chapter per <name>.set.toml (chapters/set_review.py), 92_set_<name> (proof: the X-Cell sweeps that
# export-proof writes beside the proof models) and 93_set_<name> (the user's, in $(MODELS)).
PROOF_SET_FILES := $(if $(filter verification,$(DOC)),xcell_sweep.set.toml xcell_sweep_planted.set.toml xcell_sweep_shuffled.set.toml xcell_cut3.set.toml xcell_cut3_planted.set.toml)
PROOF_SETS   := $(PROOF_SET_FILES:%=$(B)/models/%)
USER_SETS    := $(if $(DOC_GOAL),$(if $(filter report,$(DOC)),$(shell $(PYTHON) analysis/pipeline/modelnames.py --sets '$(MODELS)')))
set_name      = $(patsubst %.set.toml,%,$(notdir $(1)))
set_stem      = $(1)_set_$(call set_name,$(2))
SET_STEMS    := $(foreach m,$(PROOF_SETS),$(call set_stem,92,$(m))) $(foreach m,$(USER_SETS),$(call set_stem,93,$(m)))
TEXTBOOK    := $(if $(filter report,$(DOC)),$(patsubst $(CH)/%.py,%,$(CHAPTER_SRC)))
STEMS       := $(TEXTBOOK) $(REVIEW_STEMS) $(SET_STEMS)
NOTEBOOKS   := $(STEMS:%=$(B)/chapters/%.ipynb)
LABELS      := $(STEMS:%=$(P)/%.labels.json)
PARTS       := $(STEMS:%=$(P)/%.part.json)
TEMPLATES   := $(wildcard templates/*)
REPORT      := $(OUT)/index.html $(if $(NO_PDF),,$(OUT)/report.pdf) $(OUT)/results.json $(OUT)/checks.xml
RENDER_CODE := analysis/pipeline/render.py analysis/present/page.py analysis/present/svgids.py analysis/base/checks.py \
               templates/report.css $(STAMP)

# Chapter numbers are positions in the document, kept in $(P)/<chapter>.num beside the list of chapters
# ($(P)/chapters.list), each rewritten (while this Makefile is read) only when it changes: adding a chapter
# renumbers only the chapters after it, and a removed chapter (e.g. a model file taken out of $(MODELS))
# re-assembles the report without it (analysis/pipeline/numbering.py, stdlib only).
ifneq ($(DOC_GOAL),)
_numbered := $(shell $(PYTHON) analysis/pipeline/numbering.py '$(subst ','\'',$(P))' $(STEMS))
# REQUIRE as a file, rewritten only when it changes: the chapters that evaluate requirements re-run then
$(if $(filter-out $(file < $(P)/require.txt),$(REQUIRE_TEXT))$(filter-out $(REQUIRE_TEXT),$(file < $(P)/require.txt)),$(file > $(P)/require.txt,$(REQUIRE_TEXT)))
$(if $(wildcard $(P)/require.txt),,$(file > $(P)/require.txt,$(REQUIRE_TEXT)))
# PDF as a file, rewritten only when it changes: the parts are rendered again, with or without their PDF
$(if $(filter-out $(file < $(P)/pdf.mode),$(PDF)),$(file > $(P)/pdf.mode,$(PDF)))
endif

.PHONY: help setup lock report verification chapters review test test-slow fuzz bench diff regress regress-doc \
        accept accept-doc kernel-regress docs docs-setup clean distclean
# every intermediate file is a cache: never deleted after a build
.SECONDARY:
.DEFAULT_GOAL := help

help: ## list the targets
	@grep -hE '^[a-z][a-z-]*:.*## ' Makefile | sed -E 's/:.*## /\t/' | expand -t 12

setup: $(STAMP) ## create the virtual environment and install the project (done by the other targets)

# The install takes the exact versions (and their hashes) of requirements.lock, so that a clone a year from now
# computes with the libraries the baseline and the report's versions table record; pyproject.toml keeps the ranges
# for an install into one's own environment. The installer is uv (pinned; it also writes the lock file): it fetches
# and compiles in parallel, about 15 s on a fresh machine where pip takes 40. `make lock` re-resolves the lock file.
UV_VERSION := 0.13.15
UV         := $(VENV)/bin/uv
$(STAMP): requirements.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -qq --disable-pip-version-check 'uv==$(UV_VERSION)'
	$(UV) pip install -q --python $(PY) --compile-bytecode --require-hashes --no-deps -r requirements.lock
	$(UV) pip install -q --python $(PY) --compile-bytecode --no-deps -e .
	$(PY) -m compileall -q -j 0 analysis
	@touch $@

lock: ## re-resolve requirements.lock and docs/requirements.lock (exact versions and hashes, Python 3.11)
	@test -x $(UV) || { $(PYTHON) -m venv $(VENV) && $(VENV)/bin/pip install -qq 'uv==$(UV_VERSION)'; }
	$(UV) pip compile pyproject.toml --extra dev --extra cluster --python-version 3.11 --generate-hashes \
	  --quiet -o requirements.lock
	$(UV) pip compile pyproject.toml --extra docs -c requirements.lock --python-version 3.11 --generate-hashes \
	  --quiet -o docs/requirements.lock
	@echo "requirements.lock and docs/requirements.lock rewritten: review their diff, then \`make setup\` installs them"

report: $(REPORT) ## the report: textbook chapters and $(MODELS)/ -> $(B)/report/{index.html,report.pdf,results.json,checks.xml}
	@$(PY) -m analysis verdict $(OUT)/results.json

# (the environment first, here: `make -j2 report verification` on a fresh clone would otherwise set it up twice at
# once, once in this make and once in the one below)
verification: $(STAMP) ## the verification manual: proof-model reviews and proof sets -> $(B)/verification/ (same four files)
	@$(MAKE) --no-print-directory DOC=verification report

chapters: $(NOTEBOOKS) ## execute changed chapters only

# 1. Execute. A chapter that raises removes the previous report: no stale report survives a broken build.
#    The analysis modules a chapter imported and the data files it read are listed in $(B)/chapters/<chapter>.d.
$(B)/chapters/%.ipynb: $(CH)/%.py analysis/pipeline/execute.py $(STAMP)
	@$(PY) -m analysis execute $< $@ --timeout $(TIMEOUT) || { rm -rf $(OUT); exit 1; }

-include $(wildcard $(B)/chapters/*.d)
# the chapters that hold their modes against the requirements also depend on the user's criteria and REQUIRE
$(B)/chapters/04_linearization.ipynb $(B)/chapters/07_r50_hover.ipynb $(B)/chapters/08_af25b_40kt.ipynb: $(CRITERIA_DEPS)

# 1b. Model reviews. The proof models are rewritten only where their bytes change (so only those chapters re-run);
#     a review chapter depends on its model file, the review source and (through its .d) the modules it imported.
#     The export writes its own dependency fragment (every module it imported, every data file it read).
$(B)/models/.stamp: $(STAMP)
	@$(PY) -m analysis export-proof --out $(B)/models --deps $(B)/models/.stamp.d >/dev/null || { rm -rf $(OUT); exit 1; }
	@touch $@
-include $(B)/models/.stamp.d
$(PROOF_MODELS) $(PROOF_SETS): $(B)/models/.stamp ;

# (the model file and the chapter id reach the executor through the environment, not the recipe's text)
define review_rule
$(B)/chapters/$(call review_stem,$(1),$(2)).ipynb: export ROTORSTAB_MODEL := $(2)
$(B)/chapters/$(call review_stem,$(1),$(2)).ipynb: export ROTORSTAB_CHAPTER_ID := review_$(basename $(notdir $(2)))
$(B)/chapters/$(call review_stem,$(1),$(2)).ipynb: $(2) chapters/model_review.py analysis/pipeline/execute.py $(STAMP) $(CRITERIA_DEPS)
	@$(PY) -m analysis execute chapters/model_review.py $$@ --timeout $(TIMEOUT) || { rm -rf $(OUT); exit 1; }
endef
$(foreach m,$(PROOF_MODELS),$(eval $(call review_rule,90,$(m))))
$(foreach m,$(USER_MODELS),$(eval $(call review_rule,91,$(m))))

# a set chapter depends on its set file and (it holds its members' modes against them) the criteria; its member
# files (and the modules) come through its .d
define set_rule
$(B)/chapters/$(call set_stem,$(1),$(2)).ipynb: export ROTORSTAB_MODEL := $(2)
$(B)/chapters/$(call set_stem,$(1),$(2)).ipynb: export ROTORSTAB_CHAPTER_ID := set_$(call set_name,$(2))
$(B)/chapters/$(call set_stem,$(1),$(2)).ipynb: $(2) chapters/set_review.py analysis/pipeline/execute.py $(STAMP) $(CRITERIA_DEPS)
	@$(PY) -m analysis execute chapters/set_review.py $$@ --timeout $(TIMEOUT) || { rm -rf $(OUT); exit 1; }
endef
$(foreach m,$(PROOF_SETS),$(eval $(call set_rule,92,$(m))))
$(foreach m,$(USER_SETS),$(eval $(call set_rule,93,$(m))))

# Standalone review of one model file (not part of the report): its own HTML, PDF and results.json. MODEL never
# appears in a recipe: make exports it unexpanded ($(value ...): a name holding $(shell ...) or $HOME is just
# text) and analysis.pipeline.standalone reads it from the environment, checks the name, removes what an earlier
# review of that name left, and exits 2 on a bad name or a DataError, 3 past the time limit TIMEOUT (see
# docs/bad-input.md).
export ROTORSTAB_REVIEW_MODEL := $(value MODEL)
unexport MODEL
review: $(STAMP) ## review one model file or set: MODEL=path/to/file.toml|.mat|.set.toml -> $(B)/review/<name>/{index.html,report.pdf,results.json}
	@$(PY) -m analysis standalone --out-root $(B)/review --timeout $(TIMEOUT)

# 2. Number: HTML with math, numbered; its labels file changes only when a label does (the empty rule below lets
#    make see that, so the other chapters are not re-rendered after a narrative edit).
$(P)/%.a.json: $(B)/chapters/%.ipynb $(P)/%.num $(RENDER_CODE)
	@$(PY) -m analysis render number $< --number $(file < $(P)/$*.num) --out $(P) \
	  || { rm -rf $(OUT); exit 1; }
$(P)/%.labels.json: $(P)/%.a.json ;
$(P)/pdf.mode: ;

# 3. Render: cross references resolved, the chapter's PDF part. It depends on the labels of the chapters it
#    refers to (listed in $(P)/<chapter>.refs.d); all labels exist before any chapter is rendered.
$(P)/%.part.json: $(P)/%.a.json $(RENDER_CODE) $(P)/pdf.mode | $(LABELS)
	@$(PY) -m analysis render part $< --labels $(LABELS) $(NO_PDF) || { rm -rf $(OUT); exit 1; }

-include $(wildcard $(P)/*.refs.d)

# 4. Assemble: front matter, the parts joined, the three files published together.
$(REPORT) &: $(PARTS) $(DOCUMENT_TEXT) $(P)/chapters.list $(wildcard analysis/pipeline/*.py) $(wildcard analysis/io/*.py) $(wildcard analysis/present/*.py) analysis/data/source_chapter.toml \
           $(TEMPLATES) $(STAMP) $(P)/pdf.mode
	@$(PY) -m analysis assemble --out $(OUT) --document $(DOC) $(NO_PDF) $(PARTS)

test: $(STAMP) ## run the test suite (unit tests, tiny chapters made for the tests, browser on a tiny report)
	$(PY) -m pytest -q -n 2 -m "not slow" --durations=25

# The tests marked slow read what `make report` and `make verification` built ($(B)/chapters, $(B)/report,
# $(B)/verification), and never build it: a missing file fails them. Run them after both builds (.ci/run does).
# The others marked slow take long by themselves (the wheel, a Dask cluster, two whole reviews).
test-slow: $(STAMP) ## the slow tests, on what `make report`, `make verification` and `make docs` built
	ROTORSTAB_BUILD=$(abspath $(B)) $(PY) -m pytest -q -n 2 -p no:cacheprovider -m slow --durations=25

# The documentation: docs/*.md (MyST markdown) and the API reference from the docstrings (numpydoc), by Sphinx.
# Its tools are the docs extra of pyproject.toml, locked in docs/requirements.lock (constrained to requirements.lock:
# the packages both use keep the report's versions) and installed into .venv with their own stamp. -W --keep-going
# -n: every warning, and every cross-reference that does not resolve (nitpicky), fails the build, all listed.
DOCS_STAMP := $(VENV)/.docs-stamp
$(DOCS_STAMP): docs/requirements.lock $(STAMP)
	$(UV) pip install -q --python $(PY) --compile-bytecode --require-hashes --no-deps -r docs/requirements.lock
	@touch $@

docs-setup: $(DOCS_STAMP) ## install the documentation's tools (Sphinx, MyST, numpydoc: docs/requirements.lock)

docs: $(DOCS_STAMP) ## the documentation: docs/*.md and the API reference from the docstrings -> $(B)/docs/index.html
	$(PY) -m sphinx -W --keep-going -n -q -b html -d $(B)/docs-doctrees docs $(B)/docs
	@echo "[docs] $(B)/docs/index.html"

# Long fuzzing run of the model reader and the review (tests/system/test_fuzz.py; make test runs a fast profile of it).
FUZZ_EXAMPLES ?= 10000
fuzz: $(STAMP) ## fuzz the model-file reader and the review: FUZZ_EXAMPLES=10000 generated and corrupted files
	HYPOTHESIS_PROFILE=fuzz FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) $(PY) -m pytest -q -s -p no:cacheprovider tests/system/test_fuzz.py tests/system/test_fuzz_inputs.py

bench: $(STAMP) ## benchmarks: speed and memory of model evaluation, trim, linearization, peers and the report build
	$(PY) benchmarks/run.py

export ROTORSTAB_OLD := $(value OLD)
diff: $(STAMP) ## compare $(B)/report/results.json with OLD=path/to/old/results.json (also writes diff.html)
	@test -n "$$ROTORSTAB_OLD" || { echo "usage: make diff OLD=path/to/results.json"; exit 2; }
	$(PY) -m analysis diff "$$ROTORSTAB_OLD" $(B)/report/results.json

regress: ## compare both documents with their reviewed baselines (validation/); fails on any change beyond tolerance
	@$(MAKE) --no-print-directory DOC=report regress-doc
	@$(MAKE) --no-print-directory DOC=verification regress-doc
regress-doc: $(REPORT)
	@$(PY) -m analysis regress --results $(OUT)/results.json --baseline $(BASELINE)

accept: ## accept both documents' results as the new baselines (review and commit the diff of validation/)
	@$(MAKE) --no-print-directory DOC=report accept-doc
	@$(MAKE) --no-print-directory DOC=verification accept-doc
accept-doc: $(REPORT)
	@$(PY) -m analysis regress --accept --results $(OUT)/results.json --baseline $(BASELINE)

# Portability, proved on one machine: build both documents again with OpenBLAS forced to another kernel (one this
# processor supports: Sandybridge runs on any x86-64 with AVX) into $(B)/kernel-$(KERNEL), and regress them against
# the same baselines. The chapters' numbers differ in their last bits; the verdicts and values within tolerance
# must not.
KERNEL ?= Sandybridge
kernel-regress: $(STAMP) ## build and regress both documents under OPENBLAS_CORETYPE=$(KERNEL) in $(B)/kernel-$(KERNEL)
	@OPENBLAS_CORETYPE=$(KERNEL) $(PY) -c "import sys, numpy; from threadpoolctl import threadpool_info as t; \
	  k = sorted({i.get('architecture') or '?' for i in t() if i.get('internal_api') == 'openblas'}); \
	  print('[kernel] OpenBLAS runs', ', '.join(k), 'with OPENBLAS_CORETYPE=$(KERNEL)'); \
	  sys.exit(0 if [x.lower() for x in k] == ['$(KERNEL)'.lower()] else 'OpenBLAS did not take that kernel: name one it knows')"
	@OPENBLAS_CORETYPE=$(KERNEL) $(MAKE) --no-print-directory B=$(B)/kernel-$(KERNEL) report verification
	@OPENBLAS_CORETYPE=$(KERNEL) $(MAKE) --no-print-directory B=$(B)/kernel-$(KERNEL) regress

clean: ## remove $(B)/
	rm -rf $(B)

distclean: clean ## remove build/, the caches (.cache/) and the virtual environment
	rm -rf $(VENV) $(CACHE)

# the variables a user sets never reach a recipe's environment through make's export (see USER_VARS)
unexport $(USER_VARS)
