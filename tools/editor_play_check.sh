#!/usr/bin/env bash
# Checks that the editor of tools/godot.sh's Godot runs the game: starts the editor headless
# with tests/editor/play_check/editor_play_check.gd as its main loop, which plays a scene, checks
# the game answered over the debugger (the probe, the Replay dock's live frames, a live
# inspector edit) and quits. The editor gets a config, data and cache folder of its own (the
# user's editor settings are neither read nor changed). Exit code 0 when the check passed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
home="$(mktemp -d)"
trap '[ -n "${PLAY_CHECK_KEEP:-}" ] || rm -rf "$home"' EXIT
log="$home/editor.log"
# In a session of its own, so that a game the editor left behind is stopped with it.
XDG_CONFIG_HOME="$home/config" XDG_DATA_HOME="$home/data" XDG_CACHE_HOME="$home/cache" \
	setsid timeout -k 10 "${PLAY_CHECK_TIMEOUT:-240}" "$here/tools/godot.sh" --headless --editor \
	--path "$here" --script res://tests/editor/play_check/editor_play_check.gd >"$log" 2>&1 &
session=$!
wait "$session"
status=$?
kill -TERM -- "-$session" 2>/dev/null
# The editor's own errors, but not the leak report of an editor that quits from a script.
grep -E '^\[play check\]|SCRIPT ERROR|^ERROR' "$log" | grep -Ev 'at exit|were leaked'
if [ "$status" -ne 0 ]; then
	[ "$status" -eq 124 ] && echo "[play check] FAILED: timed out"
	echo "[play check] the editor's output (last 40 lines):"
	tail -n 40 "$log"
fi
exit "$status"
