# Rotorcraft stability analysis: literate validation report.
# `make report` and `make test` set everything up themselves (virtual environment in .venv).

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
TIMEOUT ?= 600

B       ?= build
export ROTORSTAB_MATH_CACHE := $(abspath $(B))/cache/math

CH      ?= chapters
CHAPTER_SRC := $(sort $(wildcard $(CH)/[0-9]*.py))
STEMS       := $(patsubst $(CH)/%.py,%,$(CHAPTER_SRC))
NOTEBOOKS   := $(STEMS:%=$(B)/chapters/%.ipynb)
LABELS      := $(STEMS:%=$(B)/parts/%.labels.json)
PARTS       := $(STEMS:%=$(B)/parts/%.part.json)
TEMPLATES   := $(wildcard templates/*)
REPORT      := $(B)/report/index.html $(B)/report/report.pdf $(B)/report/results.json
RENDER_CODE := analysis/pipeline/render.py analysis/display.py analysis/checks.py templates/report.css $(STAMP)

# Chapter numbers are positions in the report, kept in $(B)/parts/<chapter>.num and rewritten (while this Makefile
# is read, without a shell) only when a number changes: adding a chapter renumbers only the chapters after it.
ifeq ($(filter help clean distclean,$(MAKECMDGOALS)),)
$(shell mkdir -p $(B)/parts)
_n :=
$(foreach s,$(STEMS),$(eval _n += x)$(if $(filter $(words $(_n)),$(file < $(B)/parts/$(s).num)),,$(file > $(B)/parts/$(s).num,$(words $(_n)))))
endif

.PHONY: help setup report chapters test bench diff clean distclean
# every intermediate file is a cache: never deleted after a build
.SECONDARY:
.DEFAULT_GOAL := help

help: ## list the targets
	@grep -hE '^[a-z][a-z-]*:.*## ' Makefile | sed -E 's/:.*## /\t/' | expand -t 12

setup: $(STAMP) ## create the virtual environment and install the project (done by the other targets)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[dev]'
	@touch $@

report: $(REPORT) ## execute and render changed chapters, rebuild $(B)/report/{index.html,report.pdf,results.json}
	@$(PY) -m analysis.pipeline.verdict $(B)/report/results.json

chapters: $(NOTEBOOKS) ## execute changed chapters only

# 1. Execute. A chapter that raises removes the previous report: no stale report survives a broken build.
#    The analysis modules a chapter imported and the data files it read are listed in $(B)/chapters/<chapter>.d.
$(B)/chapters/%.ipynb: $(CH)/%.py analysis/pipeline/execute.py $(STAMP)
	@$(PY) -m analysis.pipeline.execute $< $@ --timeout $(TIMEOUT) || { rm -rf $(B)/report; exit 1; }

-include $(wildcard $(B)/chapters/*.d)

# 2. Number: HTML with math, numbered; its labels file changes only when a label does (the empty rule below lets
#    make see that, so the other chapters are not re-rendered after a narrative edit).
$(B)/parts/%.a.json: $(B)/chapters/%.ipynb $(B)/parts/%.num $(RENDER_CODE)
	@$(PY) -m analysis.pipeline.render number $< --number $(file < $(B)/parts/$*.num) --out $(B)/parts \
	  || { rm -rf $(B)/report; exit 1; }
$(B)/parts/%.labels.json: $(B)/parts/%.a.json ;

# 3. Render: cross references resolved, the chapter's PDF part. It depends on the labels of the chapters it
#    refers to (listed in $(B)/parts/<chapter>.refs.d); all labels exist before any chapter is rendered.
$(B)/parts/%.part.json: $(B)/parts/%.a.json $(RENDER_CODE) | $(LABELS)
	@$(PY) -m analysis.pipeline.render part $< --labels $(LABELS) || { rm -rf $(B)/report; exit 1; }

-include $(wildcard $(B)/parts/*.refs.d)

# 4. Assemble: front matter, the parts joined, the three files published together.
$(REPORT) &: $(PARTS) $(wildcard analysis/pipeline/*.py) analysis/data.py analysis/data/source_chapter.toml \
           $(TEMPLATES) $(STAMP)
	@$(PY) -m analysis.pipeline.assemble --out $(B)/report $(PARTS)

test: $(STAMP) ## run the test suite (unit tests, chapter execution, check machinery)
	$(PY) -m pytest -q -n 2

bench: $(STAMP) ## benchmarks: speed and memory of model evaluation, trim and linearization
	$(PY) benchmarks/run.py

diff: $(STAMP) ## compare $(B)/report/results.json with OLD=path/to/old/results.json
	@test -n "$(OLD)" || { echo "usage: make diff OLD=path/to/results.json"; exit 2; }
	$(PY) -m analysis.pipeline.diff $(OLD) $(B)/report/results.json

clean: ## remove $(B)/
	rm -rf $(B)

distclean: clean ## remove build/ and the virtual environment
	rm -rf $(VENV)
