extends PlayerStatesTest
## The jump's forgiveness and feel: coyote time, input buffering (Jump, Vault), variable height.
## Every lateness is counted in physics frames at 60 Hz.

const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## The coyote window in frames (0.1 s).
const COYOTE_FRAMES := 6


func before_each() -> void:
	super()
	full_jumps = false  # the real player's jump, variable height on


func _tower(height: float) -> void:
	level.add_floor(Vector2(40, 40))
	level.add_box(Vector3(3, height, 3), Vector3(0, height * 0.5, 0))


## A fresh level and player (for a second run in the same test).
func _reset() -> void:
	release_all()
	if player != null:
		player.free()
		player = null
	level.free()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	states.clear()
	await step_physics(1)


## Walks off the front edge of a [param height] tower; returns once the player is Falling.
func _walk_off(height: float) -> void:
	await spawn(Vector3(0, height, 0.9), 10)
	hold(&"move_forward")
	var fell := await until_state("Falling", 120)
	assert_true(fell, "walks off the edge")


## Walks off a 1 m tower and taps jump on the [param frame]-th frame of the fall (1: the first);
## returns whether the player jumped from the fall.
func _jump_while_falling(frame: int) -> bool:
	_tower(1.0)
	await _walk_off(1.0)
	if frame > 1:
		await step_physics(frame - 1)
	tap(&"jump")
	await step_physics(1)
	return went_through(["Falling", "Jumping"])


func test_coyote_time_jumps_2_and_5_frames_after_walking_off() -> void:
	for frame: int in [2, 5]:
		await _reset()
		var jumped := await _jump_while_falling(frame)
		assert_true(jumped, "pressed %d frames into the fall: %s" % [frame, states])
		var peak := player.global_position.y
		for i in 40:
			await step_physics(1)
			peak = maxf(peak, player.global_position.y)
		assert_gt(peak, 1.4, "a real jump up from the edge (peak %.2f m)" % peak)
	assert_no_engine_errors()


func test_coyote_time_is_over_12_frames_after_walking_off() -> void:
	var jumped := await _jump_while_falling(12)
	assert_false(jumped, "pressed 12 frames into the fall: %s" % [states])
	await step_physics(3)
	assert_eq(state(), "Falling", "still falling")
	# Control: the same walk-off, pressed within the window, jumps.
	await _reset()
	jumped = await _jump_while_falling(COYOTE_FRAMES - 1)
	assert_true(jumped, "control: pressed %d frames in jumps" % (COYOTE_FRAMES - 1))
	assert_no_engine_errors()


func test_coyote_jump_is_recorded_with_its_lateness() -> void:
	var jumped := await _jump_while_falling(4)
	assert_true(jumped, "jumps: %s" % [states])
	var casts := player.get_last_frame_casts()
	var coyote := casts.filter(func(r: UltraCastRecord) -> bool: return r.id == "jump/coyote")
	assert_eq(coyote.size(), 1, "the take-off is a recorded cast")
	await step_physics(1)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	var events: Array[String] = []
	var windows := 0
	for frame in recorder.replay.frames():
		for event: Variant in frame.game.get(UltraTimelineModel.EVENTS_KEY, []):
			events.append(str(event))
		for cast: Dictionary in frame.player_value("casts", []):
			if cast.get("id", "") == "jump/coyote_window":
				windows += 1
	assert_true(
		events.any(func(e: String) -> bool: return e.begins_with("coyote jump 4 frames")),
		"the replay event says how late: %s" % [events]
	)
	assert_eq(windows, 3, "the open window is recorded on the fall's frames before the press")
	assert_no_engine_errors()


func test_no_second_jump_from_the_window_after_a_take_off() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	# A jump let go of at once with no share of its height kept turns into a fall within the
	# coyote window of its take-off.
	(player.get_node("States/Jumping") as ParkourJumping).tap_height_share = 0.0
	tap(&"jump")
	var frames := 1
	await step_physics(1)
	assert_eq(state(), "Jumping", "takes off")
	while state() != "Falling" and frames < 20:
		await step_physics(1)
		frames += 1
	assert_eq(state(), "Falling", "the cut jump falls")
	tap(&"jump")
	await step_physics(1)
	frames += 1
	assert_lte(frames, COYOTE_FRAMES, "the press is within coyote time of the take-off")
	await step_physics(3)
	# (The press may still wait in the buffer and jump on landing: that is not the window's.)
	assert_false(went_through(["Falling", "Jumping"]), "no jump from the fall: %s" % [states])
	# Control: the same lateness after walking off does jump.
	await _reset()
	assert_true(await _jump_while_falling(frames - 1), "control: a walk-off jumps")
	assert_no_engine_errors()


## Walks off a 1.5 m tower, measures the frames of the fall (from its first frame to the first
## of LandingContact) and returns them.
func _fall_frames() -> int:
	_tower(1.5)
	await _walk_off(1.5)
	var frames := 0
	while state() == "Falling" and frames < 120:
		await step_physics(1)
		frames += 1
	assert_eq(state(), "LandingContact", "lands")
	return frames


## Walks off a 1.5 m tower and taps jump [param early] frames before the landing's first frame
## (LandingContact), [param fall] being the fall's length in frames; returns whether the player
## jumped on landing.
func _jump_before_landing(early: int, fall: int) -> bool:
	await _reset()
	_tower(1.5)
	await _walk_off(1.5)
	await step_physics(fall - early)
	assert_eq(state(), "Falling", "%d frames before landing, still in the air" % early)
	tap(&"jump")
	await step_physics(early + 3)
	return went_through(["Falling", "LandingContact", "Jumping"])


func test_jump_pressed_3_and_6_frames_before_landing_jumps_on_landing() -> void:
	var fall := await _fall_frames()
	for early: int in [3, 6]:
		var jumped := await _jump_before_landing(early, fall)
		assert_true(jumped, "pressed %d frames before landing: %s" % [early, states])
	assert_no_engine_errors()


func test_jump_pressed_15_frames_before_landing_does_not() -> void:
	var fall := await _fall_frames()
	var jumped := await _jump_before_landing(15, fall)
	assert_false(jumped, "pressed 15 frames before: forgotten (%s)" % [states])
	assert_false(states.has("Jumping"), "no jump at all")
	# Control: the same fall, pressed within the window.
	jumped = await _jump_before_landing(5, fall)
	assert_true(jumped, "control: pressed 5 frames before jumps on landing")
	assert_no_engine_errors()


## Walks off a 1 m platform towards a 1 m box on the floor beyond it (its near face 2.3 m past
## the edge), tapping jump on the fall's frames in [param taps] (1: the first); returns whether
## it vaulted and on which frame of the fall the vault was decided (−1: none).
func _fall_towards_a_box(taps: Array[int]) -> int:
	await _reset()
	_tower(1.0)
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, -1.5 - 2.3 - 0.75))
	await _walk_off(1.0)
	for frame in range(1, 60):
		if taps.has(frame):
			tap(&"jump")
		await step_physics(1)
		if state() == "Vaulting":
			return frame
		if state() != "Falling":
			return -1
	return -1


func test_a_vault_pressed_4_frames_before_the_box_is_in_reach_vaults() -> void:
	# The first frame of the fall a press vaults on: pressing every other frame from frame 10.
	var every: Array[int] = []
	for frame in range(10, 60, 2):
		every.append(frame)
	var in_reach := await _fall_towards_a_box(every)
	assert_gt(in_reach, COYOTE_FRAMES + 4, "the box comes in reach after coyote time")
	var vaulted := await _fall_towards_a_box([in_reach - 4] as Array[int])
	assert_eq(vaulted, in_reach, "pressed 4 frames early, it vaults once in reach: %s" % [states])
	# Control: without the press the fall does not vault.
	var no_press := await _fall_towards_a_box([] as Array[int])
	assert_eq(no_press, -1, "no press, no vault: %s" % [states])
	assert_no_engine_errors()


## The peak of a jump from the floor with jump held for [param frames] frames, metres.
func _jump_peak(frames: int) -> float:
	await _reset()
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold_for(&"jump", frames)
	var peak := 0.0
	for i in 80:
		await step_physics(1)
		peak = maxf(peak, player.global_position.y)
	return peak


func test_a_held_jump_rises_1_m_as_before() -> void:
	var peak := await _jump_peak(80)
	assert_almost_eq(peak, 1.0, 0.01, "a held jump's peak")
	assert_no_engine_errors()


func test_a_tapped_jump_rises_at_most_three_quarters_of_a_held_one() -> void:
	var held := await _jump_peak(80)
	var tapped := await _jump_peak(3)
	assert_lte(tapped, 0.75 * held, "tap %.3f m vs held %.3f m" % [tapped, held])
	assert_gt(tapped, 0.4 * held, "still a jump")
	assert_no_engine_errors()


func test_cut_velocity_peaks_at_the_share_of_the_full_height() -> void:
	var v0 := 4.5
	var g := -9.8
	var full := v0 * v0 / (2.0 * absf(g))
	# Released having risen 0.2 m: the rest of the rise ends at 0.6 of the full height.
	var v := ParkourJumping.cut_velocity(4.0, v0, g, 0.6, 0.2)
	assert_almost_eq(0.2 + v * v / (2.0 * absf(g)), 0.6 * full, 1e-5)
	# Never faster than now; past the share it stops rising.
	assert_eq(ParkourJumping.cut_velocity(1.0, v0, g, 0.6, 0.2), 1.0)
	assert_eq(ParkourJumping.cut_velocity(3.0, v0, g, 0.6, 0.9), 0.0)
	# Share 1 released at once: the full jump.
	assert_almost_eq(ParkourJumping.cut_velocity(v0, v0, g, 1.0, 0.0), v0, 1e-5)
