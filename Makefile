# Ultraversal — everything runs through here.
#   make play    run the main scene (headless machine: Xvfb + scripted tour + screenshots in out/)
#   make test    install what is missing, then format check, lint and every test suite
#   make bench   benchmarks (BENCH <name> <value> <unit> lines)
#   make shots   re-take the README and tutorial pictures
#   make soak    ten minutes of seeded random play on the course: errors, NaN, falls, memory
#   make rerun   re-run a replay through the real player (REPLAY=<file> [SET="<change> …"])
#   make editor  open the project in the Godot editor (under Xvfb where there is no display)
#   make package the Asset Library downloads and listings in out/package/ (docs/PACKAGING.md)
#   make make-player SCENE=character.tscn   a player scene from your character (docs/USING.md)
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
RUNNER_BASE := tests/framework/selected/project_test_base.gd

.PHONY: FORCE help setup godot test format format-check lint unit play-check play bench shots soak \
	replay-check rerun make-player editor editor-shot clean package package-check asset-library-branch

help:
	@sed -n '2,10p' Makefile | sed 's/^# *//'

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

# ProjectTest's parent, GUT's or gd-tools' (tools/test_runner.py); rewritten only when the choice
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
	echo "== the editor runs the game (headless editor, F6, debugger)"; \
	if tools/editor_play_check.sh; then play=1; else play=0; status=1; fi; \
	echo "== package check (both Asset Library downloads installed into new projects)"; \
	rm -f out/package_junit.xml; $(PYTHON) tools/package.py >/dev/null || status=1; \
	$(PYTHON) tools/package_check.py --junit out/package_junit.xml || status=1; \
	$(PYTHON) tools/summary.py out/junit.xml $$fmt $$lnt "editor play check=$$play" \
		out/package_junit.xml || status=1; \
	exit $$status

# The editor plays a scene and the game answers over the debugger (tools/editor_play_check.sh).
play-check: setup
	tools/editor_play_check.sh

## Running ------------------------------------------------------------------
play: setup
	@if [ -n "$$DISPLAY" ] || [ "$$(uname)" = Darwin ]; then \
		$(GODOT_SH) --path . ; \
	else \
		echo "no display: running the main scene under Xvfb with its scripted tour (screenshots in out/)"; \
		echo "(physics runs every frame; only the frames of the pictures are drawn)"; \
		$(GODOT_SH) --gfx --fixed --path . --rendering-driver opengl3 --script res://tools/tour.gd -- --out=out; \
	fi

bench: setup
	@mkdir -p out
	@found=0; for b in $$(find tests/bench -name 'bench_*.gd' 2>/dev/null | sort); do found=1; \
		$(GODOT_SH) --fixed --headless --path . --script "res://$$b" 2>&1 | grep -E '^(BENCH|#)' ; \
	done; [ $$found = 1 ] || echo "no benchmarks yet"

# Every tutorial's scene (tutorials/NN_topic/*.tscn, top level) and the course run their tours
# and save the pictures their steps name (SCENES=... to re-take only some). Only the frames of
# the pictures are drawn; progress lines stream while a tour runs (the full log: out/shots.log).
SCENES ?= $(TOUR_SCENES)
TOUR_SCENES = $(shell ls tutorials/*/*.tscn 2>/dev/null | sort) scenes/levels/course.tscn \
	scenes/second_character/side_by_side.tscn
shots: setup
	@mkdir -p out; : >out/shots.log; for scene in $(SCENES); do \
		$(GODOT_SH) --gfx --fixed --path . --rendering-driver opengl3 --script res://tools/tour.gd \
			-- --scene=res://$$scene --out=out --pictures 2>&1 | tee -a out/shots.log \
			| grep --line-buffered -E '^tour|ERROR'; status=$${PIPESTATUS[0]}; \
		[ $$status = 0 ] || exit $$status; \
	done

# The editor on this project (F5 runs the course, F6 the open scene). Without a display it runs
# under Xvfb: reach it with a VNC server or take pictures (make editor-shot).
editor: setup
	$(GODOT_SH) --gfx --path . --editor $(if $(DISPLAY),,--rendering-driver opengl3)

# Seeded random play on the course (SOAK_SEED, SOAK_MINUTES of game time): prints the errors,
# NaN, falls, node count, memory and states visited; fails when a check does.
SOAK_SEED ?= 1
SOAK_MINUTES ?= 10
soak: setup
	@$(GODOT_SH) --fixed --headless --path . --script res://tools/soak.gd \
		-- --seed=$(SOAK_SEED) --minutes=$(SOAK_MINUTES) 2>&1 | grep -Ev '^(Godot Engine|$$)'; \
		exit $${PIPESTATUS[0]}

# A picture of the editor with the replay dock open: EDITOR_SHOT=<png or jpg> REPLAY=<file>
# [COMPARE=<second replay>] [SCENE=res://…] [FRAME=n] [MAKE_PLAYER=1: the player maker's report
# on SCENE] [INSPECT=1: SCENE's player model in the inspector].
EDITOR_SHOT ?= out/editor_dock.png
# The tool is tools/editor_shot.gd (not shipped): the editor runs inside its SceneTree.
editor-shot: setup
	ULTRAVERSAL_EDITOR_SHOT=$(abspath $(EDITOR_SHOT)) ULTRAVERSAL_EDITOR_SHOT_REPLAY=$(abspath $(REPLAY)) \
	ULTRAVERSAL_EDITOR_SHOT_SCENE=$(SCENE) ULTRAVERSAL_EDITOR_SHOT_FRAME=$(FRAME) \
	ULTRAVERSAL_EDITOR_SHOT_COMPARE=$(if $(COMPARE),$(abspath $(COMPARE))) \
	ULTRAVERSAL_EDITOR_SHOT_MAKE_PLAYER=$(MAKE_PLAYER) ULTRAVERSAL_EDITOR_SHOT_INSPECT=$(INSPECT) \
		$(GODOT_SH) --gfx --path . --editor --rendering-driver opengl3 --script res://tools/editor_shot.gd \
		2>&1 | grep -E 'ultraversal|ERROR' | grep -v 'at exit' || true

# Re-runs a replay through the real player (REPLAY=<file> [SET="res://<file>.tres:<property>=<value> …"]):
# prints RERUN frames=… max_deviation=… first_divergence=… and writes <file>_rerun.uvreplay.
rerun: setup
	@[ -n "$(REPLAY)" ] || { echo "usage: make rerun REPLAY=<file> [SET=\"res://<file>.tres:<property>=<value> …\"]"; exit 2; }
	@$(GODOT_SH) --fixed --headless --path . -s res://addons/ultraversal/replay/ultra_rerun_main.gd \
		-- "$(abspath $(REPLAY))" $(SET) 2>&1 | grep -E '^(RERUN|ERROR|SCRIPT ERROR)'; exit $${PIPESTATUS[0]}

# A player from a scene holding a Skeleton3D: <name>_player.tscn beside it, the bones guessed
# and those it could not (docs/USING.md §5); a non-zero exit when nothing was written.
make-player: setup
	@[ -n "$(SCENE)" ] || { echo "usage: make make-player SCENE=path/to/character.tscn"; exit 2; }
	@$(GODOT_SH) --headless --path . -s res://tools/make_player.gd -- "$(abspath $(SCENE))" 2>&1 \
		| grep -Ev '^(Godot Engine|$$)'; exit $${PIPESTATUS[0]}

# A replay file's summary, or a one-line error and a non-zero exit for a bad one.
replay-check: setup
	@[ -n "$(FILE)" ] || { echo "usage: make replay-check FILE=path/to/run.uvreplay"; exit 2; }
	@$(GODOT_SH) --headless --path . -s res://tools/replay_check.gd -- "$(abspath $(FILE))" 2>&1 \
		| grep -Ev '^(Godot Engine|$$)'; exit $${PIPESTATUS[0]}

## Packaging (docs/PACKAGING.md) ---------------------------------------------
# out/package/: ultraversal-addon-<version>.zip, ultraversal-project-<version>.zip and their
# listings; <version> is addons/ultraversal/plugin.cfg's.
package:
	$(PYTHON) tools/package.py

# Installs each zip into a new project as the editor's installer does and plays it headless.
package-check: setup package
	$(PYTHON) tools/package_check.py --junit out/package_junit.xml

# Commits the addon download's tree on branch asset-library (the addon listing's download
# commit; push it, then give that commit to the Asset Library).
asset-library-branch:
	$(PYTHON) tools/package.py --branch asset-library

clean:
	rm -rf .godot .gd-tools out addons/gd-tools-test addons/gd-tools-coverage addons/gd-tools-editor \
		tests/framework/selected tests/framework/no_runner/.gdignore
