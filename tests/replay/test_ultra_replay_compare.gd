extends ProjectTest
## UltraReplayCompare on replays built here: alignment by frame, the deviation of each frame, the
## first divergence, and what differs on a frame (state, casts, velocity).

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayCompare := preload("res://addons/ultraversal/replay/ultra_replay_compare.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const PATH_A := "user://test_compare_a.uvreplay"
const PATH_B := "user://test_compare_b.uvreplay"
const FRAMES := 40


func after_each() -> void:
	for path: String in [PATH_A, PATH_B]:
		if FileAccess.file_exists(path):
			DirAccess.remove_absolute(path)
	super()


## A run along −Z at 3 m/s: state Moving from frame 10, a vault cast each frame that passes
## from frame 20. From frame [param part_at] on (−1: never) the body drifts sideways by
## [param drift] metres a frame, and from [param fail_at] on the vault cast fails.
func _run(part_at: int = -1, drift: float = 0.0, fail_at: int = -1) -> UltraReplay:
	var replay := UltraReplay.new()
	var side := 0.0
	for i in FRAMES:
		if part_at >= 0 and i >= part_at:
			side += drift
		var frame := UltraReplayFrame.new()
		frame.has_model = true
		frame.position = Vector3(side, 0.0, -0.05 * i)
		var velocity := Vector3(drift * 60.0 if part_at >= 0 and i >= part_at else 0.0, 0, -3)
		var passed := i >= 20 and (fail_at < 0 or i < fail_at)
		frame.player = {
			"state": "Default" if i < 10 else "Moving",
			"velocity": [velocity.x, velocity.y, velocity.z],
			"casts":
			[
				{"id": "vault_height", "success": passed, "hit": passed},
				{"id": "floor", "success": true},
			],
		}
		replay.push_frame(frame)
	return replay


func test_identical_runs_never_diverge() -> void:
	var comparison := UltraReplayCompare.compare(_run(), _run())
	assert_true(comparison.identical(), "no divergence")
	assert_eq(comparison.first_divergence, -1)
	assert_eq(comparison.frame_count, FRAMES)
	assert_eq(comparison.common_frames, FRAMES)
	assert_eq(comparison.max_deviation, 0.0)
	assert_eq(comparison.differences(25).size(), 0, "nothing differs on a frame")
	# Control: the same runs, one drifting from frame 12, do diverge.
	assert_false(UltraReplayCompare.compare(_run(), _run(12, 0.01)).identical())


func test_a_run_differing_from_frame_k_diverges_at_k() -> void:
	for k: int in [0, 7, 23, FRAMES - 1]:
		var comparison := UltraReplayCompare.compare(_run(), _run(k, 0.01))
		assert_eq(comparison.first_divergence, k, "parts at frame %d" % k)
		assert_eq(comparison.deviation_at(k - 1), 0.0 if k > 0 else -1.0, "same before")


func test_a_drift_below_the_tolerance_is_no_divergence_above_it_is() -> void:
	var below := UltraReplayCompare.compare(_run(), _run(5, 1e-6))
	assert_true(below.identical(), "35 µm at most: within 0.1 mm")
	assert_almost_eq(below.max_deviation, 35 * 1e-6, 1e-7)
	var above := UltraReplayCompare.compare(_run(), _run(5, 1e-6), 1e-5)
	assert_eq(above.first_divergence, 5 + 10, "1e-5 m is passed at the 11th drifting frame")


func test_the_deviation_strip_is_the_distance_on_each_frame() -> void:
	var comparison := UltraReplayCompare.compare(_run(), _run(30, 0.02))
	assert_eq(comparison.deviation.size(), FRAMES)
	for i in FRAMES:
		var expected := 0.0 if i < 30 else 0.02 * (i - 29)
		assert_almost_eq(comparison.deviation[i], expected, 1e-6, "frame %d" % i)
	assert_almost_eq(comparison.max_deviation, 0.2, 1e-6)


func test_a_state_difference_is_a_divergence_and_is_listed() -> void:
	var other := _run()
	other.get_frame(15).player["state"] = "Vaulting"
	var comparison := UltraReplayCompare.compare(_run(), other)
	assert_eq(comparison.first_divergence, 15, "same positions, another state")
	var found := comparison.differences(15)
	assert_eq(found.size(), 1)
	assert_eq(found[0].kind, "state")
	assert_eq(found[0].text(), "state: Moving → Vaulting")
	assert_eq(comparison.states_b[15], "Vaulting")


func test_a_cast_that_passed_in_one_run_and_failed_in_the_other_is_listed() -> void:
	var comparison := UltraReplayCompare.compare(_run(), _run(-1, 0.0, 26))
	assert_eq(comparison.differences(25).size(), 0, "both passed at frame 25")
	var found := comparison.differences(26)
	assert_eq(found.size(), 1, "the floor cast passed in both")
	assert_eq(found[0].kind, "cast")
	assert_eq(found[0].label, "vault_height")
	assert_eq(found[0].a, "passed")
	assert_eq(found[0].b, "failed")
	assert_eq(found[0].text(), "cast vault_height: passed → failed")


func test_a_cast_made_in_one_run_only_is_listed() -> void:
	var other := _run()
	(other.get_frame(3).player["casts"] as Array).append({"id": "ledge", "success": false})
	var found := UltraReplayCompare.compare(_run(), other).differences(3)
	assert_eq(found.size(), 1)
	assert_eq(found[0].text(), "cast ledge: not made → failed")


func test_velocity_and_position_differences_are_listed() -> void:
	var comparison := UltraReplayCompare.compare(_run(), _run(10, 0.01))
	var kinds: Array[String] = []
	for difference in comparison.differences(12):
		kinds.append(difference.kind)
	assert_eq(kinds, ["velocity", "position"] as Array[String])
	assert_eq(comparison.differences(12)[0].b, "(0.600, 0.000, -3.000)")
	assert_eq(comparison.differences(9).size(), 0, "before the drift: nothing")


func test_runs_of_different_lengths_part_where_the_shorter_ends() -> void:
	var short := UltraReplay.new()
	var long := _run()
	for i in 25:
		short.push_frame(long.get_frame(i))
	var comparison := UltraReplayCompare.compare(long, short)
	assert_eq(comparison.frame_count, FRAMES)
	assert_eq(comparison.common_frames, 25)
	assert_eq(comparison.first_divergence, 25)
	assert_eq(comparison.differences(30)[0].text(), "frame: present → none")
	assert_eq(comparison.differences(99).size(), 0, "past both runs: nothing")


func test_runs_read_back_from_files_compare_like_the_recorded_ones() -> void:
	assert_eq(UltraReplayFile.save(_run(), PATH_A), OK)
	assert_eq(UltraReplayFile.save(_run(17, 0.01, 30), PATH_B), OK)
	var a := UltraReplayFile.load_file(PATH_A).replay
	var b := UltraReplayFile.load_file(PATH_B).replay
	var comparison := UltraReplayCompare.compare(a, b)
	assert_eq(comparison.first_divergence, 17)
	var casts := UltraReplayCompare.cast_differences(a.get_frame(31), b.get_frame(31))
	assert_eq(casts.size(), 1)
	assert_eq(casts[0].text(), "cast vault_height: passed → failed")


func test_frames_without_positions_or_with_odd_values_compare_safely() -> void:
	var a := UltraReplay.new()
	var b := UltraReplay.new()
	for i in 3:
		var frame_a := UltraReplayFrame.new()
		frame_a.player = {"position": [0, 0, i], "velocity": "fast", "casts": [7, {"id": 3}]}
		a.push_frame(frame_a)
		var frame_b := UltraReplayFrame.new()
		frame_b.player = {"position": [0, 0, i] if i < 2 else [NAN, 0, 0], "casts": "none"}
		b.push_frame(frame_b)
	var comparison := UltraReplayCompare.compare(a, b)
	assert_eq(comparison.first_divergence, 2, "a position against none")
	assert_eq(comparison.deviation_at(2), -1.0)
	assert_eq(comparison.deviation_at(1), 0.0, "debug positions are read")
	var found := comparison.differences(0)
	assert_eq(found.size(), 1, "the cast with id 3 (as text)")
	assert_eq(found[0].text(), "cast 3: failed → not made")
	assert_no_engine_errors()


func test_casts_that_flipped_are_listed_before_those_made_in_one_run_only() -> void:
	var other := _run(-1, 0.0, 26)
	(other.get_frame(27).player["casts"] as Array).append({"id": "a_ledge", "success": false})
	var found := UltraReplayCompare.compare(_run(), other).differences(27)
	var texts: Array = found.map(func(d: UltraReplayCompare.Difference) -> String: return d.text())
	assert_eq(texts, ["cast vault_height: passed → failed", "cast a_ledge: not made → failed"])
