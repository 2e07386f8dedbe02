# Ultraversal — everything runs through here.
#   make play    run the main scene (headless machine: Xvfb + scripted tour + screenshots in out/)
#   make test    install what is missing, then format check, lint and every test suite
#   make bench   benchmarks (BENCH <name> <value> <unit> lines)
#   make shots   re-take the README and tutorial pictures
SHELL := /bin/bash
.DEFAULT_GOAL := help

PYTHON ?= python3
VENV := .venv
GODOT_SH := tools/godot.sh
GD_TOOLS := $(VENV)/bin/gd-tools
GDLINT := $(VENV)/bin/gdlint
GDFORMAT := $(VENV)/bin/gdformat
# Our own GDScript (the deployed test addons are not ours and are not checked).
GD_DIRS := addons/ultraversal scenes states drivers tests tutorials tools
GD_FILES = $(shell find $(GD_DIRS) -name '*.gd' 2>/dev/null | sort)
export GODOT_BIN := $(CURDIR)/tools/godot_fixed.sh
# The test runner: auto = GUT 9.6 when addons/gut holds it (else `make test` tries to download it
# into .cache/), else gd-tools; RUNNER=gd-tools or RUNNER=gut to choose.
RUNNER ?= auto
RUNNER_BASE := tests/framework/selected/ultra_test_base.gd

.PHONY: FORCE help setup godot test format format-check lint unit play bench shots replay-check editor-shot clean

help:
	@sed -n '2,5p' Makefile | sed 's/^# *//'

## Set-up -------------------------------------------------------------------
$(VENV)/.installed: requirements.txt
	[ -x $(VENV)/bin/pip ] || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
	touch $@

godot:
	@$(GODOT_SH) --bootstrap >/dev/null

addons/gd-tools-test/gd_tools_test.gd: $(VENV)/.installed
	@$(MAKE) --no-print-directory godot
	$(GD_TOOLS) --quiet init --non-interactive >/dev/null
	@git checkout -- .gitignore gdlintrc gdformatrc 2>/dev/null || true
	@touch $@

# UltraTest's parent, GUT's or gd-tools' (tools/test_runner.py); rewritten only when the choice
# changes, which then re-imports.
$(RUNNER_BASE): FORCE addons/gd-tools-test/gd_tools_test.gd
	@$(PYTHON) tools/test_runner.py select --runner $(RUNNER)

.godot/.ultraversal-imported: addons/gd-tools-test/gd_tools_test.gd project.godot $(RUNNER_BASE)
	$(GODOT_SH) --headless --import >out-import.log 2>&1 || (cat out-import.log; rm -f out-import.log; exit 1)
	@rm -f out-import.log
	@mkdir -p .godot && touch $@

# out/ holds screenshots and reports; .gdignore keeps Godot from importing them as assets.
out/.gdignore:
	@mkdir -p out && touch $@

setup: out/.gdignore $(VENV)/.installed godot addons/gd-tools-test/gd_tools_test.gd $(RUNNER_BASE) \
	.godot/.ultraversal-imported

## Checks -------------------------------------------------------------------
format:
	$(GDFORMAT) $(GD_FILES)

format-check: $(VENV)/.installed
	$(GDFORMAT) --check $(GD_FILES)

lint: $(VENV)/.installed
	$(GDLINT) $(GD_FILES)

unit: setup
	@mkdir -p out
	$(VENV)/bin/python tools/test_runner.py run --runner $(RUNNER) --junit-xml out/junit.xml --parallel 2

test: setup
	@mkdir -p out; status=0; \
	echo "== gdformat --check"; if $(GDFORMAT) --check $(GD_FILES); then fmt=1; else fmt=0; status=1; fi; \
	echo "== gdlint"; if $(GDLINT) $(GD_FILES); then lnt=1; else lnt=0; status=1; fi; \
	echo "== test suites (headless, fixed 60 Hz)"; rm -f out/junit.xml; \
	$(VENV)/bin/python tools/test_runner.py run --runner $(RUNNER) --junit-xml out/junit.xml \
		--parallel 2 || status=1; \
	$(PYTHON) tools/summary.py out/junit.xml $$fmt $$lnt || status=1; \
	exit $$status

## Running ------------------------------------------------------------------
play: setup
	@if [ -n "$$DISPLAY" ] || [ "$$(uname)" = Darwin ]; then \
		$(GODOT_SH) --path . ; \
	else \
		echo "no display: running the main scene under Xvfb with its scripted tour (screenshots in out/)"; \
		$(GODOT_SH) --gfx --fixed --path . --rendering-driver opengl3 --script res://tools/tour.gd -- --out=out; \
	fi

bench: setup
	@mkdir -p out
	@found=0; for b in $$(find tests/bench -name 'bench_*.gd' 2>/dev/null | sort); do found=1; \
		$(GODOT_SH) --fixed --headless --path . --script "res://$$b" 2>&1 | grep -E '^(BENCH|#)' ; \
	done; [ $$found = 1 ] || echo "no benchmarks yet"

# Every tutorial's scene (tutorials/NN_topic/*.tscn, top level) and the course run their tours
# and save the pictures their steps name (SCENES=... to re-take only some).
SCENES ?= $(TOUR_SCENES)
TOUR_SCENES = $(shell ls tutorials/*/*.tscn 2>/dev/null | sort) scenes/levels/course.tscn
shots: setup
	@mkdir -p out; for scene in $(SCENES); do \
		$(GODOT_SH) --gfx --fixed --path . --rendering-driver opengl3 --script res://tools/tour.gd \
			-- --scene=res://$$scene --out=out --pictures >out/shots.log 2>&1; status=$$?; \
		grep -E '^tour|ERROR' out/shots.log; [ $$status = 0 ] || exit $$status; \
	done

# A picture of the editor with the replay dock open: EDITOR_SHOT=<png> REPLAY=<file>
# [SCENE=res://…] [FRAME=n].
EDITOR_SHOT ?= out/editor_dock.png
editor-shot: setup
	ULTRAVERSAL_EDITOR_SHOT=$(abspath $(EDITOR_SHOT)) ULTRAVERSAL_EDITOR_SHOT_REPLAY=$(abspath $(REPLAY)) \
	ULTRAVERSAL_EDITOR_SHOT_SCENE=$(SCENE) ULTRAVERSAL_EDITOR_SHOT_FRAME=$(FRAME) \
		$(GODOT_SH) --gfx --path . --editor --rendering-driver opengl3 2>&1 | grep -E 'ultraversal|ERROR' || true

# A replay file's summary, or a one-line error and a non-zero exit for a bad one.
replay-check: setup
	@[ -n "$(FILE)" ] || { echo "usage: make replay-check FILE=path/to/run.uvreplay"; exit 2; }
	@$(GODOT_SH) --headless --path . -s res://tools/replay_check.gd -- "$(abspath $(FILE))" 2>&1 \
		| grep -Ev '^(Godot Engine|$$)'; exit $${PIPESTATUS[0]}

clean:
	rm -rf .godot .gd-tools out addons/gd-tools-test addons/gd-tools-coverage addons/gd-tools-editor \
		tests/framework/selected tests/framework/no_runner/.gdignore
