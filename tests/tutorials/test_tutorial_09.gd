extends ProjectTest
## Tutorial 09 headless: a vault refused at the ridge is in the debug replay, with the ray that
## refused it, and the replay opens at that frame with the overlay describing the ray; re-run
## with a steeper limit, the same input vaults the ridge.

const SCENE := "res://tutorials/09_replay_and_debugging/replay_tutorial.tscn"
const Tutorial := preload("res://tutorials/09_replay_and_debugging/replay_tutorial.gd")
const UltraRerun := preload("res://addons/ultraversal/replay/ultra_rerun.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")

var tutorial: Tutorial
var states: Array[String] = []


func before_each() -> void:
	super()
	states.clear()
	StateMachine.state_switched.connect(_on_switched)
	tutorial = add_scene(SCENE) as Tutorial
	await step_physics(20)


func after_each() -> void:
	StateMachine.state_switched.disconnect(_on_switched)
	var debug_replay := tutorial.player.get_node("DebugReplay") as UltraDebugReplay
	debug_replay.stop_playback()
	get_tree().paused = false
	super()


func _on_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if tutorial != null and entity == tutorial.player:
		states.append(String(switch.to_state.name))


func _jump_at_the_ridge() -> void:
	hold(&"move_forward")
	await step_physics(14)
	await tap(&"jump")
	await step_physics(50)
	release_all()


func test_the_ridge_refuses_the_vault_and_the_replay_keeps_the_refusing_ray() -> void:
	await _jump_at_the_ridge()
	assert_has(states, "Jumping", "jumped: %s" % [states])
	assert_false(states.has("Vaulting"), "no vault at the ridge: %s" % [states])
	var recorder := tutorial.player.get_node("ReplayRecorder") as UltraReplayRecorder
	var at := Tutorial.find_refusal(recorder.replay)
	var cast := Tutorial.refusing_cast(recorder.replay.get_frame(at))
	assert_false(cast.is_empty(), "a failed vault cast was recorded")
	assert_true(str(cast.get("id")).begins_with("vault/"))
	assert_no_engine_errors()


func test_the_replay_opens_at_the_refusal_with_the_ray_described() -> void:
	await _jump_at_the_ridge()
	tutorial.open_replay_at_the_jump()
	var debug_replay := tutorial.player.get_node("DebugReplay") as UltraDebugReplay
	assert_true(debug_replay.is_playing_back())
	assert_false(debug_replay.playback.playing, "paused at the frame")
	assert_true(debug_replay.overlay.visible)
	assert_true(debug_replay.draw_frames)
	var frame := debug_replay.playback.get_current_frame()
	assert_false(Tutorial.refusing_cast(frame).is_empty(), "the shown frame has the refusal")
	assert_true(
		debug_replay.overlay.hovered_text.contains("failure"), debug_replay.overlay.hovered_text
	)


func test_the_box_beside_it_is_vaulted() -> void:
	tutorial.player.global_position = Vector3(1.5, 0.0, 0.0)
	await step_physics(5)
	await _jump_at_the_ridge()
	assert_has(states, "Vaulting", "the same jump vaults the box: %s" % [states])


func test_what_if_a_steeper_limit_turns_the_refused_vault_into_a_vault() -> void:
	await _jump_at_the_ridge()
	assert_false(states.has("Vaulting"), "refused at the ridge (the control): %s" % [states])
	var jumps := states.count("Jumping")
	var result: UltraRerun.Result = await tutorial.rerun_with_steeper_vaults()
	DirAccess.remove_absolute(Tutorial.SAVED_REPLAY)
	assert_eq(result.error, "")
	var recorded := tutorial.player.get_node("ReplayRecorder") as UltraReplayRecorder
	var track := recorded.get_rerun_track()
	var take_off := _first_frame_in(track, "Jumping")
	assert_gt(take_off, 0)
	assert_eq(_first_frame_in(track, "Vaulting"), -1)
	var vault := _first_frame_in(result.replay.rerun, "Vaulting")
	assert_gt(vault, take_off, "re-run: a vault after the take-off")
	# The body parts from the recording when the vault begins (the Vault ability, acting from
	# the frame after the take-off, first finds its way free there).
	assert_eq(result.first_divergence, vault, "the runs part where the vault begins")
	assert_lte(result.deviations[vault - 1], 0.0, "the same run before")
	assert_eq(states.count("Jumping"), jumps, "the scene's own player ignored the re-run's keys")


static func _first_frame_in(track: UltraRerunTrack, state: String) -> int:
	for i in track.frame_count():
		if track.state(i) == state:
			return i
	return -1
