extends SceneTree
## Benchmark of the whole player: state logic, abilities, casts, physics and animation.
##
## Prints [code]BENCH <name> <value> <unit>[/code] lines (and [code]#[/code] notes):
## [br]- [code]player_frame[/code]: one full player frame, microseconds: the frame time with
## [constant CROWD] running players minus the frame time of the same level without players,
## divided by [constant CROWD] (the players are apart and do not collide with each other).
## [br]- [code]players_per_tick[/code]: how many such players fit in a 16.6 ms frame.
## [br]- [code]player_frame_with_meshes[/code]: the same with the mannequin's meshes and bone
## attachments kept (what a visible player costs besides rendering).
## [br]- [code]player_frame_without_debug_data[/code]: the same with the replay recorder keeping
## only the pose (its debug data — state, casts, colliders, input — off).
## [br]- [code]player_frame_standing[/code]: the same crowd standing still (Default: the nine
## rays of the floor matrix every frame instead of Moving's three).
## [br]- [code]player_frame_second_character[/code]: the same crowd of the second character's
## players ([code]scenes/second_character/[/code]: Godot's humanoid profile, 56 bones in
## centimetres under a node scaled 0.01, its skinned mesh removed like the mannequin's meshes);
## [code]player_frame_second_character_vs_player_frame[/code] is its ratio to
## [code]player_frame[/code].
## [br]- [code]reference_capsule_frame[/code]: a bare capsule [CharacterBody3D] whose GDScript
## calls [method CharacterBody3D.move_and_slide] every physics frame, measured the same way: what
## the engine's own character costs; [code]player_frame_vs_capsule[/code] is the ratio.
## [br]The players run forward on a wide floor with the real player scene: abilities, states,
## helpers, casts, move_and_slide, the animator helpers, the skeleton modifiers (IK) and the
## colliders. Simulated players have no rendering: their HUD and the mannequin's visual parts
## (bone attachments with meshes) are removed. Each figure is the best of [constant ROUNDS].
## Run: [code]make bench[/code].

const PLAYER := preload("res://scenes/player/player.tscn")
const SECOND_PLAYER := preload("res://scenes/second_character/second_character_player.tscn")
const CROWD := 24
const FRAMES := 120
const WARMUP_FRAMES := 20
const ROUNDS := 5
const FRAME_BUDGET_USEC := 16600.0


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	# Measured with the scenes' own settings, not the options this machine saved.
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, "")
	print("# Godot %s, %s" % [Engine.get_version_info()["string"], OS.get_processor_name()])
	UltraInputActions.ensure_registered()
	var best := INF
	var visible := INF
	var no_debug := INF
	var capsule := INF
	var standing := INF
	var second := INF
	for round in ROUNDS:
		var empty := await _frame_usec(0, false)
		best = minf(best, maxf(await _frame_usec(CROWD, false) - empty, 0.0) / CROWD)
		visible = minf(visible, maxf(await _frame_usec(CROWD, true) - empty, 0.0) / CROWD)
		no_debug = minf(no_debug, maxf(await _frame_usec(CROWD, false, false) - empty, 0.0) / CROWD)
		capsule = minf(capsule, maxf(await _capsules_usec(CROWD) - empty, 0.0) / CROWD)
		standing = minf(
			standing, maxf(await _frame_usec(CROWD, false, true, false) - empty, 0.0) / CROWD
		)
		second = minf(
			second,
			maxf(await _frame_usec(CROWD, false, true, true, SECOND_PLAYER) - empty, 0.0) / CROWD
		)
	print("BENCH player_frame %.1f us" % best)
	print("BENCH players_per_tick %d players" % floori(FRAME_BUDGET_USEC / maxf(best, 1.0)))
	print("BENCH player_frame_with_meshes %.1f us" % visible)
	print("BENCH player_frame_without_debug_data %.1f us" % no_debug)
	print("BENCH player_frame_standing %.1f us" % standing)
	print("BENCH player_frame_second_character %.1f us" % second)
	print(
		"BENCH player_frame_second_character_vs_player_frame %.2f x" % (second / maxf(best, 0.01))
	)
	print("BENCH reference_capsule_frame %.1f us" % capsule)
	print("BENCH player_frame_vs_capsule %.1f x" % (best / maxf(capsule, 0.01)))
	quit()


## Player [param index] of a crowd of [param count], side by side 3 m apart: the real player
## scene ([param scene], the mannequin's unless given) without its HUD and camera (and without
## the model's meshes unless [param meshes]).
static func simulated_player(
	index: int, count: int, meshes: bool = false, scene: PackedScene = PLAYER
) -> ParkourPlayer:
	var player := scene.instantiate() as ParkourPlayer
	player.take_camera = false
	player.position = Vector3((index - count * 0.5) * 3.0, 0.0, 150.0)
	player.get_node("HUD").free()
	player.hud_label = null
	if not meshes:
		for child in player.player_model.skeleton.get_children():
			if child is BoneAttachment3D or child is MeshInstance3D:
				child.free()
	return player


## The mean frame time, microseconds, of a level with [param count] running players (with the
## mannequin's meshes when [param meshes], the replay's debug data when [param debug_data];
## standing still unless [param running]; the mannequin's players unless [param scene]).
func _frame_usec(
	count: int, meshes: bool, debug_data: bool = true, running := true, scene: PackedScene = PLAYER
) -> float:
	var level := Node3D.new()
	root.add_child(level)
	CourseGeometry.flat_floor(level, Vector2(400.0, 400.0))
	for i in count:
		var player := simulated_player(i, count, meshes, scene)
		(player.get_node("ReplayRecorder") as UltraReplayRecorder).record_debug = debug_data
		level.add_child(player)
	if running:
		Input.action_press(UltraInputActions.MOVE_FORWARD)
		Input.action_press(UltraInputActions.RUN)
	for i in WARMUP_FRAMES:
		await physics_frame
	var start := Time.get_ticks_usec()
	for i in FRAMES:
		await process_frame
	var elapsed := Time.get_ticks_usec() - start
	Input.action_release(UltraInputActions.MOVE_FORWARD)
	Input.action_release(UltraInputActions.RUN)
	root.remove_child(level)
	level.free()
	return float(elapsed) / FRAMES


## A capsule body that runs forward with move_and_slide every physics frame.
class Capsule:
	extends CharacterBody3D

	func _physics_process(delta: float) -> void:
		velocity = Vector3(0.0, -9.8 * delta, -5.5)
		move_and_slide()


## The mean frame time, microseconds, of a level with [param count] bare capsules.
func _capsules_usec(count: int) -> float:
	var level := Node3D.new()
	root.add_child(level)
	CourseGeometry.flat_floor(level, Vector2(400.0, 400.0))
	for i in count:
		var body := Capsule.new()
		var shape := CollisionShape3D.new()
		var capsule := CapsuleShape3D.new()
		capsule.radius = 0.3
		capsule.height = 1.5
		shape.shape = capsule
		shape.position.y = 1.05
		body.add_child(shape)
		body.position = Vector3((i - count * 0.5) * 3.0, 0.0, 150.0)
		level.add_child(body)
	for i in WARMUP_FRAMES:
		await physics_frame
	var start := Time.get_ticks_usec()
	for i in FRAMES:
		await process_frame
	var elapsed := Time.get_ticks_usec() - start
	root.remove_child(level)
	level.free()
	return float(elapsed) / FRAMES
