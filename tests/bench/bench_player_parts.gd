extends SceneTree
## Where one player frame goes: every piece of it timed on its own, next to references.
##
## Prints [code]BENCH player_part_<name> <value> us[/code] lines (and [code]#[/code] notes), each
## the mean time of one call of that piece on a running player (the real player scene, running
## forward on a wide floor in its Moving state; HUD and meshes removed, as in bench_player.gd).
## The pieces are called directly, [constant REPEATS] times on each of [constant CROWD] players
## per batch, between two physics frames; the best batch of [constant BATCHES] in the best of
## [constant ROUNDS] rounds is printed (the machines are shared and noise only adds time).
## Every figure includes the harness ([code]reference_harness[/code]: a call of an empty piece
## and closing the frame's cast list). References measured in the same run:
## [br]- [code]reference_empty_move_and_slide[/code]: [method CharacterBody3D.move_and_slide] of
## a bare capsule body on the same floor: what the engine's physics costs by itself.
## [br]- [code]reference_empty_dispatch[/code]: [method UltraComponent.dispatch] of a state with
## no helpers and no logic: the cost of the state machine's hooks.
## [br]The in-frame figures ([code]skeleton_update[/code]) are timed inside the real frames, from
## a marker modifier placed first on the skeleton to the end of the model's slot publishing.
## [br]Run: [code]tools/godot.sh --fixed --headless --path . --script
## res://tests/bench/bench_player_parts.gd[/code] (or [code]make bench[/code]).

const BenchPlayer := preload("bench_player.gd")
const CROWD := 8
const REPEATS := 5
## Each piece is timed in this many batches of [constant REPEATS] calls per player; the best
## batch counts (a batch is short, so one without interruption from other processes is likely).
const BATCHES := 12
const ROUNDS := 3
const WARMUP_FRAMES := 40
const SKELETON_FRAMES := 60
const DELTA := 1.0 / 60.0

var _level: Node3D
var _server: UltraComponent.StateMachineScript
var _players: Array[ParkourPlayer] = []
var _best: Dictionary[String, float] = {}
var _order: Array[String] = []
## Player → its UltraCollidersHelpers (every state's).
var _colliders: Dictionary[ParkourPlayer, Array] = {}
var _skeleton_usec := 0
var _skeleton_samples := 0


## Records when the skeleton update reaches it (put first among the modifiers).
class StartMarker:
	extends SkeletonModifier3D
	## When the last skeleton update started.
	var started_usec := 0

	func _process_modification_with_delta(_delta: float) -> void:
		started_usec = Time.get_ticks_usec()


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	# Measured with the scenes' own settings, not the options this machine saved.
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, "")
	print("# Godot %s, %s" % [Engine.get_version_info()["string"], OS.get_processor_name()])
	UltraInputActions.ensure_registered()
	_server = root.get_node(^"StateMachine") as UltraComponent.StateMachineScript
	await _build()
	for round in ROUNDS:
		await _time_skeleton_updates()
		_time_parts()
		# Let the players run real frames between rounds (keeps them in their running state).
		for i in 5:
			await physics_frame
	for part in _order:
		print("BENCH player_part_%s %.2f us" % [part, _best[part]])
	var state := _state_of(_players[0])
	print("# player velocity %s" % _players[0].velocity)
	print("# players in state %s; helpers: %s" % [state.name, _helper_names(state)])
	Input.action_release(UltraInputActions.MOVE_FORWARD)
	Input.action_release(UltraInputActions.RUN)
	_level.free()
	quit()


func _build() -> void:
	_level = Node3D.new()
	root.add_child(_level)
	CourseGeometry.flat_floor(_level, Vector2(400.0, 400.0))
	for i in CROWD:
		var player := BenchPlayer.simulated_player(i, CROWD)
		_level.add_child(player)
		var marker := StartMarker.new()
		player.player_model.skeleton.add_child(marker)
		player.player_model.skeleton.move_child(marker, 0)
		# Connected after the model's own publishing: ends once the slots reached the colliders.
		player.player_model.skeleton.skeleton_updated.connect(_on_skeleton_updated.bind(marker))
		_players.append(player)
		_colliders[player] = player.find_children("*", "UltraCollidersHelper", true, false)
	Input.action_press(UltraInputActions.MOVE_FORWARD)
	Input.action_press(UltraInputActions.RUN)
	for i in WARMUP_FRAMES:
		await physics_frame


func _time_skeleton_updates() -> void:
	_skeleton_usec = 0
	_skeleton_samples = 0
	for i in SKELETON_FRAMES:
		await process_frame
	_keep("skeleton_update_in_frame", float(_skeleton_usec) / maxi(_skeleton_samples, 1))


func _on_skeleton_updated(marker: StartMarker) -> void:
	_skeleton_usec += Time.get_ticks_usec() - marker.started_usec
	_skeleton_samples += 1


#region The parts
func _time_parts() -> void:
	var reference := _reference_body()
	_keep("reference_empty_move_and_slide", _time_body(reference))
	reference.free()
	_keep("reference_harness", _time(_nothing))
	var empty_state := UltraState.new()
	_keep("reference_empty_dispatch", _time(_dispatch.bind(empty_state)))
	empty_state.free()
	_keep("state_dispatch_total", _time(_dispatch_state))
	_keep("state_logic", _time(_state_logic))
	var helpers := _state_of(_players[0]).helpers
	for index in helpers.size():
		_keep("helper_%s" % String(helpers[index].name).to_snake_case(), _time(_helper.bind(index)))
	_keep("abilities_dispatch_total", _time(_dispatch_abilities))
	var abilities := _server.get_enabled_abilities(_players[0])
	for index in abilities.size():
		if abilities[index].is_acting():
			var ability_name := String(abilities[index].name).to_snake_case()
			_keep("ability_%s" % ability_name, _time(_ability.bind(abilities[index])))
	_keep("move_and_slide", _time(_move))
	_keep("reference_raw_intersect_ray", _time(_raw_ray))
	_keep("cast_ray", _time(_cast_ray))
	_keep("cast_floor_matrix", _time(_cast_floor_matrix))
	_keep("animator_animate", _time(_animate))
	_keep("model_apply_channels", _time(_apply_channels))
	for part: StringName in [
		&"torso", &"head", &"left_arm", &"right_arm", &"left_leg", &"right_leg"
	]:
		_keep("modifier_%s" % part, _time(_modify.bind(part)))
	_keep("model_publish_slots_total", _time(_publish_model_slots))
	_keep("animators_publish_slots", _time(_publish_animator_slots))
	_keep("player_set_body_slots", _time(_set_body_slots))
	_keep("colliders_update_all_helpers", _time(_update_all_colliders))
	_keep("replay_record_frame", _time_recorder(true))
	_keep("replay_record_frame_no_debug", _time_recorder(false))


## The mean time of one call of [param piece] (microseconds) over every player.
func _time(piece: Callable) -> float:
	var best := INF
	for batch in BATCHES:
		var start := Time.get_ticks_usec()
		for player in _players:
			for i in REPEATS:
				piece.call(player)
				# Like the end of a physics frame: the frame's cast list starts empty again.
				player.finish_frame_casts()
		best = minf(best, float(Time.get_ticks_usec() - start) / (REPEATS * _players.size()))
	return best


func _keep(part: String, usec: float) -> void:
	if not _best.has(part):
		_order.append(part)
		_best[part] = usec
	else:
		_best[part] = minf(_best[part], usec)


func _nothing(_player: ParkourPlayer) -> void:
	pass


func _dispatch(_player: ParkourPlayer, state: UltraState) -> void:
	state.dispatch(UltraComponent.Event.PHYSICS_PROCESS, DELTA)


func _dispatch_state(player: ParkourPlayer) -> void:
	_state_of(player).dispatch(UltraComponent.Event.PHYSICS_PROCESS, DELTA)


func _state_logic(player: ParkourPlayer) -> void:
	_state_of(player)._component_physics_process(DELTA)


func _helper(player: ParkourPlayer, index: int) -> void:
	var helper := _state_of(player).helpers[index]
	helper._pre_physics_process(DELTA)
	helper._post_physics_process(DELTA)


func _animate(player: ParkourPlayer) -> void:
	_animator_of(player).animate(DELTA)


func _apply_channels(player: ParkourPlayer) -> void:
	player.player_model.apply_channels_now()


func _modify(player: ParkourPlayer, part: StringName) -> void:
	(player.player_model.get(part) as UltraModelAnimator)._process_modification_with_delta(DELTA)


func _publish_model_slots(player: ParkourPlayer) -> void:
	player.player_model.publish_slots()


func _set_body_slots(player: ParkourPlayer) -> void:
	player.set_body_slots(player.body_slots)


func _move(player: ParkourPlayer) -> void:
	var before := player.global_transform
	player.move_and_slide()
	player.global_transform = before


# One ability of the first player (the same work for every player's turn in _time).
func _ability(_player: ParkourPlayer, ability: UltraAbility) -> void:
	ability.dispatch(UltraComponent.Event.PHYSICS_PROCESS, DELTA)


func _dispatch_abilities(player: ParkourPlayer) -> void:
	for ability in _server.get_enabled_abilities(player):
		if ability.is_acting():
			ability.dispatch(UltraComponent.Event.PHYSICS_PROCESS, DELTA)


func _raw_ray(player: ParkourPlayer) -> void:
	var at := player.global_position
	var query := PhysicsRayQueryParameters3D.create(at + Vector3.UP, at + Vector3.DOWN)
	player.get_world_3d().direct_space_state.intersect_ray(query)


func _cast_ray(player: ParkourPlayer) -> void:
	var at := player.global_position
	player.ray_cast(at + Vector3.UP, at + Vector3.DOWN, false, true, "bench/ray")


func _cast_floor_matrix(player: ParkourPlayer) -> void:
	player.floor_matrix(0.4, 0.5, -0.5)


func _publish_animator_slots(player: ParkourPlayer) -> void:
	for animator in player.player_model.animators():
		animator.publish_slots()


func _update_all_colliders(player: ParkourPlayer) -> void:
	for helper: UltraCollidersHelper in _colliders[player]:
		helper.update_slots(player.body_slots)


func _time_recorder(debug: bool) -> float:
	var recorders: Array[UltraReplayRecorder] = []
	for player in _players:
		var recorder := UltraReplayRecorder.new()
		recorder.entity = player
		recorder.skeleton = player.player_model.skeleton
		recorder.record_debug = debug
		recorder.recording = false
		player.add_child(recorder)
		recorders.append(recorder)
	var usec := INF
	for batch in BATCHES:
		var start := Time.get_ticks_usec()
		for recorder in recorders:
			for i in REPEATS:
				recorder.record_frame()
				(recorder.entity as UltraPlayer).finish_frame_casts()
		usec = minf(usec, float(Time.get_ticks_usec() - start) / (REPEATS * recorders.size()))
	for recorder in recorders:
		recorder.free()
	return usec


#endregion


#region References
func _reference_body() -> CharacterBody3D:
	var body := CharacterBody3D.new()
	var shape := CollisionShape3D.new()
	var capsule := CapsuleShape3D.new()
	capsule.radius = 0.3
	capsule.height = 1.8
	shape.shape = capsule
	shape.position.y = 0.9
	body.add_child(shape)
	body.position = Vector3(0.0, 0.0, -150.0)
	_level.add_child(body)
	return body


func _time_body(body: CharacterBody3D) -> float:
	var before := body.global_transform
	var best := INF
	for batch in BATCHES:
		var start := Time.get_ticks_usec()
		for i in REPEATS * _players.size():
			body.velocity = Vector3(0.0, 0.0, -5.0)
			body.move_and_slide()
			body.global_transform = before
		best = minf(best, float(Time.get_ticks_usec() - start) / (REPEATS * _players.size()))
	return best


func _empty_state() -> UltraState:
	var state := UltraState.new()
	return state


#endregion


func _state_of(player: ParkourPlayer) -> UltraState:
	return _server.get_current_state(player)


func _animator_of(player: ParkourPlayer) -> UltraAnimatorHelper:
	for helper in _state_of(player).helpers:
		if helper is UltraAnimatorHelper:
			return helper as UltraAnimatorHelper
	return null


static func _helper_names(state: UltraState) -> String:
	var names := PackedStringArray()
	for helper in state.helpers:
		names.append(String(helper.name))
	return ", ".join(names)
