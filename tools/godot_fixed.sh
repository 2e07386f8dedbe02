#!/usr/bin/env bash
# Godot at a fixed 60 Hz step (no real-time sync): what the test runner and
# the benchmarks use as GODOT_BIN, so every physics frame is exactly 1/60 s.
exec "$(dirname "${BASH_SOURCE[0]}")/godot.sh" --fixed "$@"
