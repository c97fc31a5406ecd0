# Rotorcraft stability analysis: literate validation report.
# `make report` and `make test` set everything up themselves (virtual environment in .venv).

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
TIMEOUT ?= 600

CHAPTER_SRC := $(sort $(wildcard chapters/[0-9]*.py))
NOTEBOOKS   := $(patsubst chapters/%.py,build/chapters/%.ipynb,$(CHAPTER_SRC))
# An executed chapter depends on its source, the executor and the installed environment; the analysis modules it
# imported and the data files it read are listed at execution in build/chapters/<chapter>.d (included below).
TEMPLATES   := $(wildcard templates/*)
REPORT      := build/report/index.html build/report/report.pdf build/report/results.json

.PHONY: help setup report chapters test bench diff clean distclean
.DEFAULT_GOAL := help

help: ## list the targets
	@grep -hE '^[a-z][a-z-]*:.*## ' Makefile | sed -E 's/:.*## /\t/' | expand -t 12

setup: $(STAMP) ## create the virtual environment and install the project (done by the other targets)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[dev]'
	@touch $@

report: $(REPORT) ## execute changed chapters and rebuild build/report/{index.html,report.pdf,results.json}
	@$(PY) -m analysis.pipeline.verdict build/report/results.json

chapters: $(NOTEBOOKS) ## execute changed chapters only

# A chapter that raises removes the previous report: no stale report survives a broken build.
build/chapters/%.ipynb: chapters/%.py analysis/pipeline/execute.py $(STAMP)
	@$(PY) -m analysis.pipeline.execute $< $@ --timeout $(TIMEOUT) || { rm -f $(REPORT); exit 1; }

-include $(wildcard build/chapters/*.d)

$(REPORT) &: $(NOTEBOOKS) $(wildcard analysis/pipeline/*.py) analysis/checks.py analysis/data.py \
           analysis/data/source_chapter.toml $(TEMPLATES) $(STAMP)
	@$(PY) -m analysis.pipeline.assemble --out build/report $(NOTEBOOKS)

test: $(STAMP) ## run the test suite (unit tests, chapter execution, check machinery)
	$(PY) -m pytest -q -n 2

bench: $(STAMP) ## benchmarks: speed and memory of model evaluation, trim and linearization
	$(PY) benchmarks/run.py

diff: $(STAMP) ## compare build/report/results.json with OLD=path/to/old/results.json
	@test -n "$(OLD)" || { echo "usage: make diff OLD=path/to/results.json"; exit 2; }
	$(PY) -m analysis.pipeline.diff $(OLD) build/report/results.json

clean: ## remove build/
	rm -rf build

distclean: clean ## remove build/ and the virtual environment
	rm -rf $(VENV)
