extends ProjectTest
## The editor's configuration warnings: each node type a user places names what is wrong in a
## wrong tree (a missing export, a wrong parent, a missing state or ability), and the shipped
## scenes, the right trees, have none. The trees are built outside the scene tree, so nothing of
## the game runs.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const RecordingState := preload("res://tests/state_machine/fixtures/recording_state.gd")
## The model, checked in the scene tree (a skeleton modifier finds its skeleton only there).
const MANNEQUIN := "res://scenes/mannequin/mannequin.tscn"
## The shipped scenes, checked outside the tree (their models' skeleton modifiers are checked
## in the mannequin): none of their nodes may warn.
const SCENES: Array[String] = [
	"res://scenes/player/player.tscn",
	"res://scenes/levels/course.tscn",
	"res://scenes/levels/test_course.tscn",
	"res://scenes/levels/parkour_line.tscn",
	"res://scenes/levels/parkour_climbing.tscn",
	"res://scenes/levels/parkour_slide_crawl.tscn",
]

var _to_free: Array[Node] = []


func after_each() -> void:
	for node in _to_free:
		if is_instance_valid(node):
			node.free()
	_to_free.clear()
	super()


## [param node], freed after the test (it never enters the scene tree).
func _keep(node: Node) -> Node:
	_to_free.append(node)
	return node


## [param node]'s warnings on one line.
static func _warnings(node: Node) -> String:
	return " | ".join(node.call(&"_get_configuration_warnings") as PackedStringArray)


## An UltraPlayer entity with one state, ReceiveInput, and [param states] (scripts) under it.
func _player(states: Array[Script] = []) -> UltraPlayer:
	var player := _keep(UltraPlayer.new()) as UltraPlayer
	player.model = Node3D.new()
	player.add_child(player.model)
	var recording := RecordingState.new()
	recording.initial_state = true
	player.add_child(recording)
	player.add_child(ParkourReceiveInput.new())
	for script in states:
		player.add_child((script as GDScript).new() as Node)
	return player


#region The shipped scenes
func test_the_shipped_scenes_have_no_warnings() -> void:
	for path in SCENES:
		var root := _keep((load(path) as PackedScene).instantiate())
		var nodes: Array[Node] = [root]
		nodes.append_array(root.find_children("*", "Node", true, false))
		for node in nodes:
			if node.has_method(&"_get_configuration_warnings") and not node is SkeletonModifier3D:
				assert_eq(_warnings(node), "", "%s: %s" % [path, root.get_path_to(node)])


func test_the_mannequin_has_no_warnings() -> void:
	var model := add_scene(MANNEQUIN)
	var nodes := model.find_children("*", "Node", true, false)
	assert_gt(nodes.filter(func(node: Node) -> bool: return node is UltraModelAnimator).size(), 4)
	nodes.append(model)
	for node in nodes:
		if node.has_method(&"_get_configuration_warnings"):
			assert_eq(_warnings(node), "", "%s: %s" % [MANNEQUIN, model.get_path_to(node)])


func test_an_animator_warns_off_its_skeleton_and_without_its_bones() -> void:
	var model := add_scene(MANNEQUIN) as UltraPlayerModel
	var heads := model.find_children("*", "Node", true, false).filter(
		func(node: Node) -> bool: return node is UltraHeadAnimator
	)
	var head := heads[0] as UltraHeadAnimator
	head.neck_bone = &"NoSuchNeck"
	assert_string_contains(_warnings(head), "no bone named: NoSuchNeck")
	var loose := _keep(UltraTorsoAnimator.new())
	assert_string_contains(_warnings(loose), "must be a child of a Skeleton3D")


func test_the_model_warns_without_skeleton_or_animators() -> void:
	var model := _keep(UltraPlayerModel.new())
	assert_string_contains(_warnings(model), "Set Skeleton")
	assert_string_contains(_warnings(model), "No animator is set")


#endregion


#region The player
func test_a_player_warns_without_model_states_or_camera() -> void:
	var player := _keep(UltraPlayer.new()) as UltraPlayer
	var warnings := _warnings(player)
	assert_string_contains(warnings, "Set Model")
	assert_string_contains(warnings, "No UltraState under this player")
	player.rotate_model_with_body = false
	assert_false(_warnings(player).contains("Set Model"), "no model to turn: no warning")
	var eyes := Camera3D.new()
	player.add_child(eyes)
	assert_string_contains(_warnings(player), "A Camera3D is under this player")
	player.camera = eyes
	var states := Node.new()
	player.add_child(states)
	states.add_child(RecordingState.new())
	assert_eq(_warnings(player), "", "a state (under a grouping node) and the camera set")


func test_the_parkour_player_warns_without_its_model_and_cameras() -> void:
	var player := _keep((load("res://scenes/player/player.gd") as GDScript).new() as Node) as Node
	player.add_child(RecordingState.new())
	player.set(&"rotate_model_with_body", false)
	var warnings := _warnings(player)
	assert_string_contains(warnings, "Set Player Model")
	assert_string_contains(warnings, "Set First Person Camera")
	assert_false(warnings.contains("Third Person Camera"), "the third-person view is off")
	player.set(&"third_person", true)
	assert_string_contains(_warnings(player), "Third Person Camera (Cameras) is not set")


#endregion


#region Replay and debugging
func test_the_recorder_warns_without_an_entity() -> void:
	var recorder := _keep(UltraReplayRecorder.new()) as UltraReplayRecorder
	assert_string_contains(_warnings(recorder), "Set Entity")
	recorder.entity = _keep(Node3D.new()) as Node3D
	assert_eq(_warnings(recorder), "")


func test_the_debug_replay_warns_without_recorder_and_model() -> void:
	var replay := _keep(UltraDebugReplay.new()) as UltraDebugReplay
	assert_string_contains(_warnings(replay), "Set Recorder")
	assert_string_contains(_warnings(replay), "Set Model Scene")
	replay.recorder = _keep(UltraReplayRecorder.new()) as UltraReplayRecorder
	replay.model_scene = PackedScene.new()
	assert_eq(_warnings(replay), "")


func test_the_overlay_warns_without_a_recorder() -> void:
	var overlay := _keep(UltraDebugOverlay.new()) as UltraDebugOverlay
	assert_string_contains(_warnings(overlay), "Set Recorder")
	overlay.recorder = _keep(UltraReplayRecorder.new()) as UltraReplayRecorder
	assert_eq(_warnings(overlay), "")


func test_the_playback_warns_without_a_player() -> void:
	var playback := _keep(UltraReplayPlayback.new()) as UltraReplayPlayback
	assert_string_contains(_warnings(playback), "Set Player")
	playback.player = _keep(UltraReplayPlayer.new()) as UltraReplayPlayer
	assert_eq(_warnings(playback), "")


func test_the_replay_camera_warns_without_a_target_in_orbit() -> void:
	var camera := _keep(UltraReplayCamera.new()) as UltraReplayCamera
	assert_string_contains(_warnings(camera), "Set Target")
	camera.mode = UltraReplayCamera.Mode.POV
	assert_eq(_warnings(camera), "", "POV needs no target")
	camera.mode = UltraReplayCamera.Mode.ORBIT
	camera.target = _keep(Node3D.new()) as Node3D
	assert_eq(_warnings(camera), "")


#endregion


#region Abilities
func test_an_ability_warns_outside_a_player() -> void:
	var body := _keep(Node3D.new())
	UltraEntity.mark(body)
	var jump := ParkourJump.new()
	body.add_child(jump)
	assert_string_contains(_warnings(jump), "Parkour abilities move an UltraPlayer")


func test_an_ability_warns_without_receive_input_or_its_state() -> void:
	var player := _keep(UltraPlayer.new()) as UltraPlayer
	var jump := ParkourJump.new()
	player.add_child(jump)
	assert_string_contains(_warnings(jump), "Add a ParkourReceiveInput ability")
	assert_string_contains(_warnings(jump), "Add a ParkourJumping state")
	var right := _player([ParkourJumping])
	var jump_right := ParkourJump.new()
	right.add_child(jump_right)
	assert_eq(_warnings(jump_right), "")


func test_every_parkour_ability_names_the_states_it_needs() -> void:
	var needs := {
		ParkourCatchLedge: "ParkourCatchingLedge",
		ParkourClimbUp: "ParkourClimbingUpMuscleUp",
		ParkourCrawl: "ParkourCrawling",
		ParkourCrouch: "ParkourCrouching",
		ParkourDetectStep: "ParkourStepping",
		ParkourDrop: "ParkourFalling",
		ParkourLandRoll: "ParkourRolling",
		ParkourLandSoftly: "ParkourLandingSoftly",
		ParkourMove: "ParkourMoving",
		ParkourRoll: "ParkourRolling",
		ParkourRun: "ParkourMoving",
		ParkourSlide: "ParkourSliding",
		ParkourVault: "ParkourVaulting",
		ParkourWallJump: "ParkourWallJumping",
	}
	for script: Script in needs:
		var player := _player()
		var ability := (script as GDScript).new() as UltraAbility
		player.add_child(ability)
		assert_string_contains(_warnings(ability), "Add a %s state" % needs[script])


func test_receive_input_warns_when_not_first() -> void:
	var player := _keep(UltraPlayer.new()) as UltraPlayer
	var move := ParkourMove.new()
	move.name = "Move"
	player.add_child(move)
	var input := ParkourReceiveInput.new()
	player.add_child(input)
	assert_string_contains(_warnings(input), "Put ReceiveInput first among the abilities: Move")
	player.move_child(input, 0)
	assert_eq(_warnings(input), "")


func test_the_ledge_and_step_abilities_warn_without_their_resources() -> void:
	var player := _player()
	var detect := ParkourDetectStep.new()
	player.add_child(detect)
	assert_string_contains(_warnings(detect), "Set Stepping Data")
	assert_string_contains(_warnings(detect), "Set Room Check Shape")
	detect.room_check_shape = SphereShape3D.new()
	assert_false(_warnings(detect).contains("Room Check Shape"))


#endregion


#region States
func test_moving_warns_without_its_configurations() -> void:
	var player := _player()
	var moving := ParkourMoving.new()
	player.add_child(moving)
	assert_string_contains(_warnings(moving), "Set Walk Configuration")
	moving.walk_configuration = ParkourMovementConfiguration.new()
	assert_false(_warnings(moving).contains("Walk Configuration"))
	assert_false(_warnings(moving).contains("Run Configuration"), "no Run ability")
	player.add_child(ParkourRun.new())
	assert_string_contains(_warnings(moving), "set Run Configuration")
	moving.run_configuration = ParkourMovementConfiguration.new()
	assert_false(_warnings(moving).contains("Run Configuration"))


func test_stepping_warns_without_its_data_and_configurations() -> void:
	var player := _player()
	var stepping := ParkourStepping.new()
	player.add_child(stepping)
	assert_string_contains(_warnings(stepping), "Set Stepping Data")
	assert_string_contains(_warnings(stepping), "Set Walk and Run Configuration")
	stepping.stepping_data = ParkourSteppingData.new()
	stepping.walk_configuration = ParkourMovementConfiguration.new()
	stepping.run_configuration = ParkourMovementConfiguration.new()
	assert_false(_warnings(stepping).contains("Stepping Data"))
	assert_false(_warnings(stepping).contains("Configuration"))


func test_rolling_warns_without_its_speed_curve() -> void:
	var player := _player()
	var rolling := ParkourRolling.new()
	player.add_child(rolling)
	assert_string_contains(_warnings(rolling), "Set Speed Curve")
	rolling.speed_curve = Curve.new()
	assert_false(_warnings(rolling).contains("Speed Curve"))


func test_a_parkour_state_warns_outside_a_player() -> void:
	var body := _keep(Node3D.new())
	UltraEntity.mark(body)
	var falling := ParkourFalling.new()
	body.add_child(falling)
	assert_string_contains(_warnings(falling), "Parkour states move an UltraPlayer")
	assert_string_contains(_warnings(falling), "Add a UltraAnimatorHelper helper")


#endregion


#region Missing exports, each node type
## [script, where it goes ("player", "state", "ability", "body": a non-player entity's state),
## the warning's fragment, the export that silences it, a value for it].
func _export_cases() -> Array[Array]:
	var ledge := ParkourLedgeData.new()
	return [
		[ParkourCatchingLedge, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourHanging, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourVaulting, "player", "Set Vault Data", &"vault_data", ParkourVaultData.new()],
		[ParkourWallJumping, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourCatchLedge, "player", "Set Ledge Data", &"ledge_data", ledge],
		[
			ParkourCatchLedge,
			"player",
			"Set Hands Room Shape",
			&"hands_room_shape",
			BoxShape3D.new()
		],
		[ParkourClimbUp, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourClimbUp, "player", "Set Standing Shape", &"standing_shape", BoxShape3D.new()],
		[ParkourDrop, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourShimmy, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourWallJump, "player", "Set Ledge Data", &"ledge_data", ledge],
		[ParkourVault, "player", "Set Vault Data", &"vault_data", ParkourVaultData.new()],
		[ParkourVault, "player", "Set Check Shape", &"check_shape", SphereShape3D.new()],
		[
			ParkourDetectStep,
			"player",
			"Set Stepping Data",
			&"stepping_data",
			ParkourSteppingData.new()
		],
		[
			UltraCrouchingHelper,
			"state",
			"Set Stand Up Check Shape",
			&"stand_up_check_shape",
			BoxShape3D.new()
		],
		[
			UltraGaitHelper,
			"state",
			"Set Walk Animation",
			&"walk_animation",
			UltraGaitAnimation.new()
		],
		[
			UltraNaturalBodyRotationHelper,
			"state",
			"Set Config",
			&"config",
			UltraNaturalBodyRotationConfig.new()
		],
		[UltraAnimatorHelper, "state", "No driver layer", &"driver_layer", UltraDriverLayer.new()],
		[
			UltraCachedAnimatorHelper,
			"state",
			"No driver layer",
			&"driver_layer",
			UltraDriverLayer.new()
		],
		[
			UltraCollidersHelper,
			"state",
			"Set Collider Set",
			&"collider_set",
			UltraPlayerColliderSet.new()
		],
	]


func test_every_node_type_names_its_missing_export() -> void:
	for case in _export_cases():
		var script := case[0] as GDScript
		var node := script.new() as Node
		var host := _host(case[1] as String)
		host.add_child(node)
		var fragment := case[2] as String
		var label := "%s: %s" % [script.get_global_name(), fragment]
		if case[4] != null and node.get(case[3] as StringName) != null:
			node.set(case[3] as StringName, null)
		assert_string_contains(_warnings(node), fragment)
		node.set(case[3] as StringName, case[4])
		assert_false(_warnings(node).contains(fragment), label + " (set: gone)")


## [script, where, fragment]: warnings about the place in the tree.
func test_every_helper_names_a_wrong_host() -> void:
	var cases: Array[Array] = [
		[UltraTimeDurationHelper, "ability", "put it under a state"],
		[UltraUsesGaitStateHelper, "ability", "put it under a state"],
		[UltraCollidersHelper, "ability", "put this under a state"],
		[UltraCrouchingHelper, "ability", "Crouching belongs to a state"],
		[UltraPhysicsHelper, "body", "Physics moves a CharacterBody3D"],
		[UltraRecordPlayerPropertiesHelper, "body", "works on an UltraPlayer entity only"],
		[UltraCollidersHelper, "body", "must be a CollisionObject3D"],
	]
	for case in cases:
		var helper := (case[0] as GDScript).new() as Node
		_host(case[1] as String).add_child(helper)
		assert_string_contains(_warnings(helper), case[2] as String)


## A node to put the node under test in: the player itself, a state or an ability of a player,
## or a state of a plain Node3D entity ("body").
func _host(where: String) -> Node:
	if where == "player":
		return _player()
	if where == "body":
		var body := _keep(Node3D.new())
		UltraEntity.mark(body)
		var state := RecordingState.new()
		body.add_child(state)
		return state
	var host: Node = RecordingState.new() if where == "state" else UltraAbility.new()
	_player().add_child(host)
	return host

#endregion
