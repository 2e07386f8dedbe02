extends ProjectTest
## Re-runs (UltraRerun): a recording of the course's parkour line re-run through the real player
## from its file reproduces every frame; a tweak that matters parts the runs at the first frame it
## can act; recordings that cannot be re-run are refused with their reason and still play.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraRerun := preload("res://addons/ultraversal/replay/ultra_rerun.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")
const COURSE := "res://scenes/levels/course.tscn"
const PLAYER := "res://scenes/player/player.tscn"
## The change the course recordings are made with: the player starts on the parkour line.
const ON_THE_LINE := 'res://scenes/levels/course.tscn:.:start_spawn="RunStart"'
const DIR := "user://test_ultra_rerun"
## Frames of the line up to just after the first vault.
const TO_THE_VAULT := 440

var _course: Node


func before_each() -> void:
	super()
	_course = null
	DirAccess.make_dir_recursive_absolute(DIR)


func after_each() -> void:
	for file in DirAccess.get_files_at(DIR):
		DirAccess.remove_absolute(DIR.path_join(file))
	super()


#region Recording
## Adds the course with the player on the line's start and returns the player's recorder.
func _add_course() -> UltraReplayRecorder:
	_course = (load(COURSE) as PackedScene).instantiate()
	_course.set(&"start_spawn", "RunStart")
	var recorder := _recorder_of(_course)
	recorder.rerun_changes = PackedStringArray([ON_THE_LINE])
	add_node(_course)
	return recorder


static func _recorder_of(course: Node) -> UltraReplayRecorder:
	return UltraReplayRecorder.find_below(course, course.get(&"player") as Node)


## Plays the course's scripted parkour line (at most [param limit] frames, −1: all of it) with
## the test's own input helpers; returns the frames played.
func _play_line(limit: int = -1) -> int:
	var played := 0
	for step: Dictionary in _course.call(&"parkour_run_steps"):
		var held: Array = step.get("hold", [])
		var count: int = step.get("wait", step.get("frames", 0))
		if limit >= 0:
			count = mini(count, limit - played)
		if count <= 0:
			continue
		await hold_for(held, count)
		played += count
	return played


## Records the line (up to [param limit] frames) and returns the replay as the recorder saves it.
func _record_line(limit: int = -1) -> UltraReplay:
	var recorder := _add_course()
	await _play_line(limit)
	var path := recorder.save_replay(DIR.path_join("line.uvreplay"))
	assert_eq(recorder.rerun_unavailable, "", "the recording can be re-run")
	_remove_course()
	var loaded := UltraReplayFile.load_file(path)
	assert_eq(loaded.error, "")
	return loaded.replay


func _remove_course() -> void:
	_course.get_parent().remove_child(_course)
	_course.free()
	_course = null


## The first frame of [param track] whose state is [param state], or −1.
static func _first_frame_in(track: UltraRerunTrack, state: String) -> int:
	for i in track.frame_count():
		if track.state(i) == state:
			return i
	return -1


#endregion


#region Determinism
func test_the_course_line_re_run_from_its_file_reproduces_every_frame() -> void:
	var replay := await _record_line()
	var track := replay.rerun
	assert_not_null(track, "the file holds the re-run track")
	if track == null:
		return
	assert_gt(track.frame_count(), 3000, "the whole line, beyond the 30-s ring buffer")
	assert_gt(track.replay_offset, 0, "the ring buffer dropped the first frames, the track not")
	assert_eq(track.scene, COURSE)
	assert_eq(track.changes, PackedStringArray([ON_THE_LINE]))
	for state: String in ["Vaulting", "Sliding", "CatchingLedge", "Clinging", "Hanging"]:
		assert_true(track.states.has(state), "the line goes through %s" % state)
	var result: UltraRerun.Result = await UltraRerun.run(get_tree(), replay)
	assert_eq(result.error, "")
	assert_eq(result.frames, track.frame_count())
	assert_eq(result.first_divergence, -1, "first_divergence=none")
	var worst := 0.0
	for deviation in result.deviations:
		worst = maxf(worst, deviation)
	assert_eq(result.deviations.size(), track.frame_count())
	assert_lte(worst, UltraRerunTrack.POSITION_TOLERANCE, "within 1e-4 m at every frame")
	assert_eq(
		result.line(),
		(
			"RERUN frames=%d max_deviation=%s first_divergence=none"
			% [track.frame_count(), String.num(worst, 6)]
		)
	)
	assert_not_null(result.replay.rerun, "the re-run's replay can be re-run too")
	assert_eq(result.replay.frame_count(), track.frame_count(), "the re-run keeps every frame")


func test_an_unchanged_re_run_in_memory_matches_and_a_higher_jump_parts_at_the_take_off() -> void:
	var replay := await _record_line(TO_THE_VAULT)
	var take_off := _first_frame_in(replay.rerun, "Jumping")
	assert_gt(take_off, 0, "the recording jumps")
	var same: UltraRerun.Result = await UltraRerun.run(get_tree(), replay)
	assert_eq(same.error, "")
	assert_eq(same.first_divergence, -1, "unchanged: the same run (the control)")
	var higher: UltraRerun.Result = await UltraRerun.run(
		get_tree(), replay, [PLAYER + ":States/Jumping:jump_strength=6.0"]
	)
	assert_eq(higher.error, "")
	# Jumping's entry sets the take-off speed in the take-off's frame (the switch at its end).
	assert_eq(higher.first_divergence, take_off, "the runs part on the take-off frame")
	assert_gt(higher.max_deviation, 0.05, "a higher jump goes elsewhere")
	assert_lte(higher.deviations[take_off - 1], 0.0, "the same run before the take-off")
	var jumping := _course_player_state_value(&"jump_strength")
	assert_almost_eq(jumping, 4.5, 1e-6, "the scene's own value is untouched")


func test_a_lower_vault_height_threshold_parts_the_run_where_the_vault_first_looks() -> void:
	var replay := await _record_line(TO_THE_VAULT)
	# The Vault ability acts only in Jumping: the switch is applied at the end of the take-off's
	# frame (the first recorded as Jumping), so the first frame it can act is the next one.
	var take_off := _first_frame_in(replay.rerun, "Jumping")
	var vault := _first_frame_in(replay.rerun, "Vaulting")
	assert_gt(vault, take_off, "the recording vaults after its take-off")
	# The hands' rays start 1.6 m above the feet: an obstacle taller than that is refused.
	var rays := PLAYER + ":Abilities/Vault:%s_hand_rays:position:y=0.3"
	var result: UltraRerun.Result = await UltraRerun.run(
		get_tree(), replay, [rays % "left", rays % "right"]
	)
	assert_eq(result.error, "")
	assert_eq(result.first_divergence, take_off + 1, "the runs part where the vault first looks")
	assert_lte(result.deviations[take_off], 0.0, "the same run before")
	assert_ne(_first_frame_in(result.replay.rerun, "Vaulting"), vault, "the vault changed")
	var player := (load(PLAYER) as PackedScene).instantiate()
	var vault_ability := player.get_node("Abilities/Vault")
	var height: float = vault_ability.get_indexed(^"left_hand_rays:position:y")
	assert_almost_eq(height, 1.6, 1e-6, "the scene's shared ray config is set back")
	player.free()


## The default value of the player scene's Jumping state's [param property].
func _course_player_state_value(property: StringName) -> float:
	var player := (load(PLAYER) as PackedScene).instantiate()
	var value: float = player.get_node("States/Jumping").get(property)
	player.free()
	return value


func test_the_look_turned_between_frames_is_re_run() -> void:
	var turned := await _record_walk_with_a_turn(Vector2(0.4, 0.1))
	var straight := await _record_walk_with_a_turn(Vector2.ZERO)
	var at := 10
	assert_almost_eq(turned.rerun.look_turn(at).x, 0.4, 1e-6, "the mouse's turn is recorded")
	assert_almost_eq(turned.rerun.look_turn(at).y, 0.1, 1e-6)
	assert_eq(turned.rerun.look_turn(at + 1), Vector2.ZERO, "once")
	var without := turned.rerun.compare(straight.rerun)
	assert_gt(without.first_divergence, at - 1, "the turn matters (the control)")
	var result: UltraRerun.Result = await UltraRerun.run(get_tree(), turned)
	assert_eq(result.error, "")
	assert_eq(result.first_divergence, -1, "re-run with its turn: the same run")


## Records 10 frames of walking, a look turn of [param turn] between two frames (as the mouse
## does), and 30 more.
func _record_walk_with_a_turn(turn: Vector2) -> UltraReplay:
	var recorder := _add_course()
	await hold_for(&"move_forward", 10)
	var look := (_course.get(&"player") as Node).get_node("Abilities/Look") as ParkourLook
	look.turn(turn.x, turn.y)
	await hold_for(&"move_forward", 30)
	var path := recorder.save_replay(DIR.path_join("walk.uvreplay"))
	_remove_course()
	return UltraReplayFile.load_file(path).replay


#endregion


#region Refusals
func test_an_old_format_replay_is_refused_for_re_run_with_its_reason_and_still_plays() -> void:
	var recorder := _add_course()
	await step_physics(20)
	var path := recorder.save_replay(DIR.path_join("new.uvreplay"))
	var old_path := DIR.path_join("old.uvreplay")
	_write_as_version_1(path, old_path)
	var old := UltraReplayFile.load_file(old_path)
	assert_eq(old.error, "", "an old file reads")
	assert_null(old.replay.rerun)
	assert_string_contains(old.replay.rerun_unavailable, "format version 1")
	var result: UltraRerun.Result = await UltraRerun.run(get_tree(), old.replay)
	assert_string_contains(result.error, "format version 1")
	assert_null(result.replay)
	var debug_replay := (_course.get(&"player") as Node).get_node("DebugReplay") as UltraDebugReplay
	assert_true(debug_replay.start_playback(old.replay), "it plays")
	debug_replay.playback.seek(old.replay.frame_count() - 1)
	assert_not_null(debug_replay.playback.get_current_frame())
	debug_replay.stop_playback()
	get_tree().paused = false
	var control := UltraReplayFile.load_file(path)
	assert_not_null(control.replay.rerun, "the same recording in the new format can be re-run")


## Rewrites the version-2 file at [param from] as version 1 (no re-run data) at [param to].
func _write_as_version_1(from: String, to: String) -> void:
	var file := FileAccess.open_compressed(from, FileAccess.READ, FileAccess.COMPRESSION_ZSTD)
	var plain := file.get_buffer(file.get_length())
	file.close()
	var header_size := plain.decode_u32(12)
	var header: Dictionary = JSON.parse_string(
		plain.slice(16, 16 + header_size).get_string_from_utf8()
	)
	header.erase("rerun")
	var header_bytes := JSON.stringify(header).to_utf8_buffer()
	var frames_at := 16 + header_size
	var count := plain.decode_u32(frames_at)
	var at := frames_at + 4
	for i in count:
		at += 4 + plain.decode_u32(at)
	var out := plain.slice(0, 12)
	out.encode_u32(8, 1)
	var size := PackedByteArray([0, 0, 0, 0])
	size.encode_u32(0, header_bytes.size())
	out.append_array(size)
	out.append_array(header_bytes)
	out.append_array(plain.slice(frames_at, at))
	out.append_array(UltraReplayFile.END_MAGIC.to_ascii_buffer())
	var written := FileAccess.open_compressed(to, FileAccess.WRITE, FileAccess.COMPRESSION_ZSTD)
	written.store_buffer(out)
	written.close()


func test_a_recording_that_begins_mid_run_is_refused_and_one_from_the_start_is_not() -> void:
	var recorder := _add_course()
	await hold_for(&"move_forward", 30)
	# A recorder added mid-run (its scene started 30 frames ago) begins its track there.
	var late_recorder := UltraReplayRecorder.new()
	late_recorder.entity = _course.get(&"player") as Node3D
	late_recorder.rerun_changes = PackedStringArray([ON_THE_LINE])
	late_recorder.entity.add_child(late_recorder)
	await hold_for(&"move_forward", 10)
	var late := UltraReplayFile.load_file(late_recorder.save_replay(DIR.path_join("late.uvreplay")))
	var early := UltraReplayFile.load_file(recorder.save_replay(DIR.path_join("early.uvreplay")))
	_remove_course()
	assert_not_null(late.replay.rerun)
	var result: UltraRerun.Result = await UltraRerun.run(get_tree(), late.replay)
	assert_string_contains(result.error, "does not begin at its scene's start")
	assert_null(result.replay)
	var control: UltraRerun.Result = await UltraRerun.run(get_tree(), early.replay)
	assert_eq(control.error, "", "the recording from the start re-runs")
	assert_eq(control.first_divergence, -1)


func test_the_recorder_says_why_a_recording_cannot_be_re_run() -> void:
	var recorder := _add_course()
	await step_physics(5)
	assert_eq(recorder.rerun_unavailable, "", "recording from the scene's start (the control)")
	assert_not_null(recorder.get_rerun_track())
	recorder.recording = false
	await step_physics(2)
	assert_string_contains(recorder.rerun_unavailable, "paused")
	assert_null(recorder.get_rerun_track())
	var saved := UltraReplayFile.load_file(recorder.save_replay(DIR.path_join("paused.uvreplay")))
	assert_null(saved.replay.rerun)
	assert_string_contains(saved.replay.rerun_unavailable, "paused")
	_remove_course()
	var built := Node3D.new()
	var player := (load(PLAYER) as PackedScene).instantiate() as Node3D
	built.add_child(player)
	add_node(built)
	await step_physics(2)
	var built_recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	assert_string_contains(built_recorder.rerun_unavailable, "built in code")


func test_a_game_with_more_actions_than_a_track_holds_re_runs_until_one_beyond_is_held() -> void:
	# More actions than the masks tell apart: the project's own come first, the extra ones last.
	var extra: Array[StringName] = []
	for i in UltraRerunTrack.MAX_ACTIONS + 2:
		var action := StringName("rerun_test_extra_%d" % i)
		InputMap.add_action(action)
		extra.append(action)
	var recorder := _add_course()
	await hold_for(&"move_forward", 10)
	var track := recorder.get_rerun_track()
	assert_not_null(track, "no action beyond the masks held yet: re-runnable (the control)")
	assert_eq(recorder.rerun_unavailable, "")
	assert_true(track.actions.has("move_forward"), "the project's actions are among the tracked")
	var beyond := extra[extra.size() - 1]
	assert_false(track.actions.has(String(beyond)))
	await hold_for([&"move_forward", beyond], 3)
	assert_null(recorder.get_rerun_track())
	assert_string_contains(recorder.rerun_unavailable, String(beyond))
	assert_string_contains(recorder.rerun_unavailable, "beyond the 63 input actions")
	_remove_course()
	for action in extra:
		InputMap.erase_action(action)


func test_changes_are_read_or_refused_with_a_message() -> void:
	var error: Array[String] = []
	var resource := UltraRerun.parse_change(
		"res://drivers/movement/walk_configuration.tres:lean_factor=0.1"
	)
	assert_eq(resource.file, "res://drivers/movement/walk_configuration.tres")
	assert_eq(resource.node, NodePath())
	assert_eq(resource.property, NodePath("lean_factor"))
	assert_eq(resource.value, 0.1)
	var node := UltraRerun.parse_change(
		PLAYER + ":Abilities/Vault:left_hand_rays:position=Vector3(0, 1, 0)"
	)
	assert_eq(node.node, NodePath("Abilities/Vault"))
	assert_eq(node.property, NodePath("left_hand_rays:position"))
	assert_eq(node.value, Vector3(0, 1, 0))
	assert_eq(UltraRerun.parse_change(COURSE + ":.:start_spawn=RunStart").value, "RunStart")
	for bad: String in [
		"walk.tres:lean_factor=1",
		"res://x.tres:lean_factor",
		PLAYER + ":jump_strength=1",
		"res://x.tres:=1",
	]:
		assert_null(UltraRerun.parse_change(bad, error), bad)
		assert_eq(error.size(), 1, "%s: a message" % bad)
	var replay := await _record_line(5)
	for bad: String in [
		PLAYER + ":States/Jumping:jump_strength=high",
		PLAYER + ":States/Nowhere:jump_strength=1.0",
		"res://drivers/movement/walk_configuration.tres:no_such_thing=1",
		"res://nowhere.tres:value=1",
	]:
		var result: UltraRerun.Result = await UltraRerun.run(get_tree(), replay, [bad])
		assert_string_contains(result.error, "change '%s'" % bad)
	assert_eq(UltraRerun.output_path("user://a/run.uvreplay"), "user://a/run_rerun.uvreplay")
	assert_eq(UltraRerun.output_path("user://a/run_rerun.uvreplay"), "user://a/run_rerun.uvreplay")


#endregion


#region Damaged re-run data
func test_damaged_re_run_data_is_refused_with_a_message_or_re_runs() -> void:
	var recorder := _add_course()
	await step_physics(12)
	var path := recorder.save_replay(DIR.path_join("small.uvreplay"))
	_remove_course()
	var file := FileAccess.open_compressed(path, FileAccess.READ, FileAccess.COMPRESSION_ZSTD)
	var plain := file.get_buffer(file.get_length())
	file.close()
	var block := _find(plain, UltraReplayFile.RERUN_MAGIC)
	assert_gt(block, 0, "the file holds the track's frames")
	var random := RandomNumberGenerator.new()
	random.seed = 2112
	var refused := 0
	var re_run := 0
	var read_without_rerun := 0
	for i in 24:
		var mutant := plain.duplicate()
		match i % 4:
			0:
				mutant[block + 8 + random.randi_range(0, 12 * UltraRerunTrack.BYTES_PER_FRAME - 1)] ^= (
					1 << random.randi_range(0, 7)
				)
			1:
				mutant = mutant.slice(0, random.randi_range(block, mutant.size() - 1))
			2:
				mutant.encode_u32(block + 4, random.randi())
			3:
				var header_at := 16 + random.randi_range(0, plain.decode_u32(12) - 1)
				mutant[header_at] = random.randi_range(32, 126)
		var mutant_path := DIR.path_join("mutant_%d.uvreplay" % i)
		var out := FileAccess.open_compressed(
			mutant_path, FileAccess.WRITE, FileAccess.COMPRESSION_ZSTD
		)
		out.store_buffer(mutant)
		out.close()
		var loaded := UltraReplayFile.load_file(mutant_path)
		if loaded.replay == null:
			assert_ne(loaded.error, "", "refused with a message")
			refused += 1
			continue
		var result: UltraRerun.Result = await UltraRerun.run(get_tree(), loaded.replay)
		if loaded.replay.rerun == null:
			assert_ne(result.error, "", "no track: refused with a message")
			read_without_rerun += 1
		elif result.error.is_empty():
			re_run += 1
		else:
			refused += 1
	assert_gt(refused, 0, "some are refused")
	assert_gt(re_run + read_without_rerun, 0, "some are read")
	assert_no_engine_errors()


static func _find(bytes: PackedByteArray, marker: String) -> int:
	var wanted := marker.to_ascii_buffer()
	for i in range(bytes.size() - wanted.size(), -1, -1):
		if bytes.slice(i, i + wanted.size()) == wanted:
			return i
	return -1
#endregion
