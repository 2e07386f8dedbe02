extends ProjectTest
## The Replay dock comparing two runs, without the editor: a second file on the same timeline
## (its state band, the divergence, the deviation strip, the frame's differences, the ghost's
## frame), and "Re-run with the current values" through the re-run protocol — its output read by
## a pure parser, a stand-in re-run script run in a second Godot, and the refusals.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const TimelineView := preload("res://addons/ultraversal/editor/timeline_view.gd")
const RerunClient := preload("res://addons/ultraversal/editor/rerun_client.gd")
const PATH_A := "user://test_compare_dock_a.uvreplay"
const PATH_B := "user://test_compare_dock_b.uvreplay"
const RERUN_OUT := "user://test_compare_dock_a.rerun.uvreplay"
const FAKE_RERUN := "res://tests/editor/fixtures/fake_rerun_main.gd"
const MISSING_SCRIPT := "res://tests/editor/fixtures/no_such_rerun.gd"

var dock: TimelineDock
var ghost_frames: Array = []


func before_each() -> void:
	super()
	dock = add_node(TimelineDock.new()) as TimelineDock
	ghost_frames = []


func after_each() -> void:
	for path: String in [PATH_A, PATH_B, RERUN_OUT]:
		if FileAccess.file_exists(path):
			DirAccess.remove_absolute(path)
	super()


## Ten frames along −Z; from [param vault_at] on (−1: never) the state is Vaulting, the vault
## cast passes and the body rises 0.1 m a frame.
func _run(vault_at: int = -1) -> UltraReplay:
	var replay := UltraReplay.new()
	for i in 10:
		var frame := UltraReplayFrame.new()
		var vaulting := vault_at >= 0 and i >= vault_at
		frame.has_model = true
		frame.position = Vector3(0, 0.1 * (i - vault_at + 1) if vaulting else 0.0, -0.1 * i)
		frame.player = {
			"state": "Vaulting" if vaulting else "Moving",
			"velocity": [0, 6 if vaulting else 0, -6],
			"casts": [{"id": "vault_height", "success": vaulting}],
		}
		replay.push_frame(frame)
	return replay


func _on_ghost(frame: UltraReplayFrame) -> void:
	ghost_frames.append(frame)


func test_a_second_file_shows_on_the_same_timeline() -> void:
	UltraReplayFile.save(_run(), PATH_A)
	UltraReplayFile.save(_run(6), PATH_B)
	assert_eq(dock.open_file(PATH_A), "")
	assert_eq(dock.compare_file(PATH_B), "")
	assert_not_null(dock.comparison)
	assert_eq(dock.comparison.first_divergence, 6)
	var view := dock._view
	var names: Array = view.tracks().map(func(row: Array) -> String: return str(row[0]))
	assert_eq(names.slice(0, 2), ["State", "State ▸ 2nd"], "the bands one above the other")
	assert_true(view.is_state_row(1))
	assert_eq(
		view.row_y(2), TimelineView.ROW * 2 + TimelineView.STRIP + 4.0, "the strip under the bands"
	)
	assert_eq(view.compare_model.state_spans.size(), 2, "Moving, then Vaulting")
	var heights := TimelineView.strip_heights(dock.comparison, 30.0)
	assert_eq(heights.size(), 10)
	assert_eq(heights[5], 0.0, "the same before the vault")
	assert_almost_eq(heights[9], 30.0, 1e-4, "the largest deviation fills the strip")
	assert_almost_eq(heights[6], 30.0 * 0.1 / 0.4, 1e-4)
	assert_string_contains(dock._compare_status.text, "first divergence frame 7")


func test_the_selected_frame_lists_what_differs_and_poses_the_ghost() -> void:
	dock.compare_frame_selected.connect(_on_ghost)
	dock.show_replay(_run())
	dock.show_comparison(_run(6), "vault")
	dock.select_frame(7)
	var details := dock._details.text
	assert_string_contains(details, "state: Moving → Vaulting")
	assert_string_contains(details, "cast vault_height: failed → passed")
	assert_string_contains(details, "velocity")
	assert_string_contains(details, "first divergence frame 7")
	assert_eq(ghost_frames[-1], dock.compare_replay.get_frame(7), "the ghost is run 2's frame")
	dock.select_frame(2)
	assert_string_contains(dock._details.text, "the same on this frame")
	dock.clear_comparison()
	assert_null(dock.comparison)
	assert_eq(dock._view.tracks().size(), 1, "one state band again")
	assert_false(dock._details.text.contains("compared"))


func test_a_bad_second_file_is_refused_and_both_runs_stay() -> void:
	dock.show_replay(_run())
	dock.show_comparison(_run(4), "first")
	var file := FileAccess.open(PATH_B, FileAccess.WRITE)
	file.store_string("not a replay")
	file.close()
	assert_ne(dock.compare_file(PATH_B), "")
	assert_eq(dock.comparison.first_divergence, 4, "the shown comparison stays")
	assert_string_contains(dock._compare_status.text, "second run refused")


func test_the_rerun_summary_and_new_replay_are_read_from_the_output() -> void:
	var output := (
		"\n"
		. join(
			[
				"Godot Engine v4.6.3.stable - https://godotengine.org",
				"RERUN frames=1800 max_deviation=0.0123 first_divergence=412",
				"RERUN_OUT /tmp/runs/run.rerun.uvreplay",
				"",
			]
		)
	)
	var result := RerunClient.parse(output, 0)
	assert_true(result.ok, result.error)
	assert_eq(result.frames, 1800)
	assert_almost_eq(result.max_deviation, 0.0123, 1e-9)
	assert_eq(result.first_divergence, 412)
	assert_eq(result.out_path, "/tmp/runs/run.rerun.uvreplay")
	var same := RerunClient.parse(
		"RERUN frames=60 max_deviation=0 first_divergence=none\nRERUN_OUT /a.uvreplay", 0
	)
	assert_true(same.ok)
	assert_eq(same.first_divergence, -1, "none")
	assert_eq(same.summary(), "Re-run: 60 frames, max deviation 0.0000 m, first divergence none")


func test_a_refused_or_broken_rerun_says_why() -> void:
	var refused := RerunClient.parse("RERUN_ERROR the replay has no start state (format 1)\n", 2)
	assert_false(refused.ok)
	assert_eq(refused.error, "the replay has no start state (format 1)")
	assert_eq(refused.summary(), "Re-run refused: the replay has no start state (format 1)")
	var crashed := RerunClient.parse("SCRIPT ERROR: boom\n", 1)
	assert_false(crashed.ok)
	assert_eq(crashed.error, "the re-run exited with code 1 (SCRIPT ERROR: boom)")
	var no_out := RerunClient.parse("RERUN frames=3 max_deviation=0 first_divergence=none", 0)
	assert_eq(no_out.error, "the re-run printed no RERUN_OUT line")
	var bad_summary := RerunClient.parse("RERUN frames=x max_deviation=0\nRERUN_OUT /a", 0)
	assert_eq(bad_summary.error, "the re-run printed no RERUN summary line")
	# An error line wins over an exit code of 0.
	assert_false(RerunClient.parse("RERUN_ERROR no\nRERUN_OUT /a", 0).ok)


func test_the_command_line_is_the_protocols() -> void:
	var script := RerunClient.default_script()
	assert_eq(script.get_file(), "ultra_rerun_main.gd")
	assert_eq(script.get_base_dir(), "res://addons/ultraversal/replay", "beside the replay scripts")
	var args := RerunClient.arguments("/p", "/r.uvreplay")
	assert_eq(
		Array(args),
		[
			"--headless",
			"--fixed-fps",
			"60",
			"--path",
			"/p",
			"-s",
			RerunClient.default_script(),
			"--",
			"/r.uvreplay",
		]
	)


func test_rerun_without_a_file_or_without_the_script_is_refused_clearly() -> void:
	dock.show_replay(_run())
	assert_string_contains(dock.rerun(), "needs a replay file")
	assert_string_contains(dock._compare_status.text, "Re-run unavailable")
	UltraReplayFile.save(_run(), PATH_A)
	dock.open_file(PATH_A)
	dock.rerun_client.script_path = MISSING_SCRIPT
	assert_string_contains(dock.rerun(), "no_such_rerun.gd is missing")
	assert_false(dock.rerun_client.running, "nothing started")
	# Control: with a script there, it starts (see the next test).
	assert_eq(RerunClient.unavailable_reason(PATH_A, FAKE_RERUN), "")


func test_a_rerun_in_a_second_godot_becomes_the_second_run() -> void:
	UltraReplayFile.save(_run(), PATH_A)
	dock.open_file(PATH_A)
	dock.rerun_client.script_path = FAKE_RERUN
	assert_eq(dock.rerun(), "", "started")
	assert_true(dock.rerun_client.running)
	# Real time: at the fixed step, game frames pass far faster than the second Godot runs.
	var deadline := Time.get_ticks_msec() + 60000
	while dock.rerun_client.running and Time.get_ticks_msec() < deadline:
		OS.delay_msec(10)
		await wait_physics_frames(1)
	assert_false(dock.rerun_client.running, "the second Godot answered")
	assert_not_null(dock.last_rerun)
	assert_true(dock.last_rerun.ok, dock.last_rerun.error)
	assert_eq(dock.last_rerun.out_path, ProjectSettings.globalize_path(RERUN_OUT))
	assert_not_null(dock.comparison, "the new replay is the second run")
	assert_true(dock.comparison.identical())
	assert_string_contains(dock._compare_status.text, "first divergence none")


func test_a_refusal_from_the_rerun_is_shown_and_nothing_is_compared() -> void:
	dock.show_replay(_run())
	var refused := RerunClient.parse("RERUN_ERROR recorded mid-run: no snapshot", 4)
	dock.take_rerun_result(refused)
	assert_null(dock.comparison)
	assert_string_contains(dock._compare_status.text, "Re-run refused: recorded mid-run")


func test_live_frames_from_the_game_end_the_comparison_of_a_file() -> void:
	UltraReplayFile.save(_run(), PATH_A)
	dock.open_file(PATH_A)
	dock.show_comparison(_run(3), "second")
	assert_not_null(dock.comparison)
	dock.live = true
	var frame := UltraReplayFrame.new()
	frame.player = {"state": "Moving"}
	dock.add_live_frame(frame)
	assert_null(dock.comparison, "a live run is compared with nothing")
	assert_eq(dock.replay_path, "", "and it has no file to re-run")
