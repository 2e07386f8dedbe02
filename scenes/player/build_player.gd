extends SceneTree
## Writes scenes/player/player.tscn: the parkour player with its abilities, its ten basic states
## (each with its helpers and driver preset), the mannequin, the cameras, the replay recorder
## and the HUD.
##
## Run once to (re)create it:
## [code]tools/godot.sh --headless -s scenes/player/build_player.gd[/code].
## After that the scene is the source: edit it in the editor.

const OUT := "res://scenes/player/player.tscn"
const MANNEQUIN := "res://scenes/mannequin/mannequin.tscn"
const PRESETS := "res://drivers/states/"
const WALK := "res://drivers/gait/walk_animation.tres"
const RUN := "res://drivers/gait/run_animation.tres"
const WALK_CONFIG := "res://drivers/movement/walk_configuration.tres"
const RUN_CONFIG := "res://drivers/movement/run_configuration.tres"
const STANDING := "res://scenes/player/standing_colliders.tres"
const CROUCHED := "res://scenes/player/crouched_colliders.tres"
const LOW := "res://scenes/player/low_colliders.tres"

var _root: ParkourPlayer
var _shared_rotation: UltraNaturalBodyRotationConfig


func _init() -> void:
	var failed := 0
	failed += _save(_colliders(1.8), STANDING)
	failed += _save(_colliders(1.2), CROUCHED)
	failed += _save(_colliders(1.0), LOW)
	var packed := PackedScene.new()
	var error := packed.pack(_build())
	if error != OK:
		printerr("build_player: cannot pack (%s)" % error_string(error))
		quit(1)
		return
	failed += _save(packed, OUT)
	_root.free()
	quit(failed)


## A capsule of radius 0.3 from 0.3 m above the feet up to [param top]: the body floats over the
## ground (the states place it on the floor they find), so small steps never block it.
func _colliders(top: float) -> UltraPlayerColliderSet:
	var capsule := CapsuleShape3D.new()
	capsule.radius = 0.3
	capsule.height = top - 0.3
	var collider := UltraPlayerCollider.new()
	collider.shape = capsule
	collider.offset = Vector3(0.0, 0.3 + capsule.height * 0.5, 0.0)
	var items: Array[UltraPlayerCollider] = [collider]
	return UltraPlayerColliderSet.create(items)


func _build() -> ParkourPlayer:
	_root = ParkourPlayer.new()
	_root.name = "Player"
	_root.collision_layer = 2
	_root.collision_mask = 1
	_root.motion_mode = CharacterBody3D.MOTION_MODE_FLOATING
	# The real shapes come from the states' collider sets at run time; this disabled capsule only
	# shows the standing size in the editor (and answers the body's "no shape" warning).
	var outline := _add(_root, CollisionShape3D.new(), "EditorOutline") as CollisionShape3D
	var standing := (load(STANDING) as UltraPlayerColliderSet).colliders[0]
	outline.shape = standing.shape
	outline.position = standing.offset
	outline.disabled = true
	var stepping_data := ParkourSteppingData.new()
	stepping_data.resource_local_to_scene = true

	var abilities := _add(_root, Node.new(), "Abilities")
	_add(abilities, ParkourReceiveInput.new(), "ReceiveInput")
	_add(abilities, ParkourLook.new(), "Look")
	_add(abilities, ParkourRun.new(), "Run")
	_add(abilities, ParkourMove.new(), "Move")
	_add(abilities, ParkourJump.new(), "Jump")
	_add(abilities, ParkourCrouch.new(), "Crouch")
	_add(abilities, ParkourLandSoftly.new(), "LandSoftly")
	var detect := _add(abilities, ParkourDetectStep.new(), "DetectStep") as ParkourDetectStep
	detect.stepping_data = stepping_data
	var room := SphereShape3D.new()
	room.radius = 0.25
	detect.room_check_shape = room

	var states := _add(_root, Node.new(), "States")
	var default_state := _state(states, ParkourDefault.new(), "Default", ["physics", "rotation"])
	default_state.initial_state = true
	var moving := (
		_state(states, ParkourMoving.new(), "Moving", ["gait", "physics"]) as ParkourMoving
	)
	moving.walk_configuration = load(WALK_CONFIG) as ParkourMovementConfiguration
	moving.run_configuration = load(RUN_CONFIG) as ParkourMovementConfiguration
	var stepping := (
		_state(states, ParkourStepping.new(), "Stepping", ["time", "gait"]) as ParkourStepping
	)
	stepping.stepping_data = stepping_data
	stepping.walk_configuration = moving.walk_configuration
	stepping.run_configuration = moving.run_configuration
	stepping.step_curve = _curve([[0.0, 0.0], [0.5, 0.6], [1.0, 1.0]])
	_state(states, ParkourGrinding.new(), "Grinding", ["physics"])
	_state(states, ParkourJumping.new(), "Jumping", ["physics", "rotation"])
	_state(states, ParkourFalling.new(), "Falling", ["physics", "rotation"])
	_state(states, ParkourLandingContact.new(), "LandingContact", ["time"])
	var harsh := _state(states, ParkourLandingHarshly.new(), "LandingHarshly", ["time"], CROUCHED)
	(harsh.get_node("TimeDuration") as UltraTimeDurationHelper).duration = 0.6
	var soft := (
		_state(states, ParkourLandingSoftly.new(), "LandingSoftly", ["time"])
		as ParkourLandingSoftly
	)
	(soft.get_node("TimeDuration") as UltraTimeDurationHelper).duration = 0.45
	soft.body_movement_curve = _curve([[0.0, 0.0], [0.6, 0.45], [1.0, 0.6]])
	_state(states, ParkourCrouching.new(), "Crouching", ["physics", "rotation", "crouch"], CROUCHED)
	_add_vault_and_roll(abilities, states)
	_add_slide_crawl(abilities, states)

	var model := (
		(load(MANNEQUIN) as PackedScene).instantiate(PackedScene.GEN_EDIT_STATE_INSTANCE)
		as UltraPlayerModel
	)
	model.name = "Model"
	_root.add_child(model)
	model.owner = _root
	_root.model = model
	_root.player_model = model
	var eyes := _add(_root, Camera3D.new(), "FirstPersonCamera") as Camera3D
	eyes.near = 0.04
	eyes.fov = 80.0
	eyes.position = Vector3(0.0, 1.65, -0.1)
	_root.first_person_camera = eyes
	_root.camera = eyes
	var orbit := _add(_root, Camera3D.new(), "ThirdPersonCamera") as Camera3D
	orbit.fov = 70.0
	orbit.position = Vector3(0.0, 2.0, 3.2)
	_root.third_person_camera = orbit
	var recorder := _add(_root, UltraReplayRecorder.new(), "ReplayRecorder") as UltraReplayRecorder
	recorder.entity = _root
	recorder.skeleton = model.skeleton
	recorder.camera = eyes
	var hud := _add(_root, CanvasLayer.new(), "HUD")
	var label := _add(hud, Label.new(), "Status") as Label
	label.position = Vector2(16.0, 12.0)
	label.add_theme_font_size_override(&"font_size", 20)
	label.add_theme_color_override(&"font_outline_color", Color.BLACK)
	label.add_theme_constant_override(&"outline_size", 6)
	_root.hud_label = label
	# F5 plays the last 30 s back on a copy of the mannequin; F3 the overlay; F4 the casts drawn.
	var debug_replay := _add(_root, UltraDebugReplay.new(), "DebugReplay") as UltraDebugReplay
	debug_replay.recorder = recorder
	debug_replay.model_scene = load(MANNEQUIN) as PackedScene
	var overlay := _add(hud, UltraDebugOverlay.new(), "DebugOverlay") as UltraDebugOverlay
	overlay.recorder = recorder
	overlay.visible = false
	return _root


## Adds a state with its helpers, in the order their slots must run.
func _state(
	parent: Node,
	state: ParkourState,
	state_name: String,
	kinds: Array[String],
	colliders: String = STANDING
) -> ParkourState:
	_add(parent, state, state_name)
	if "time" in kinds:
		_add(state, UltraTimeDurationHelper.new(), "TimeDuration")
	if "gait" in kinds:
		_add(state, UltraUsesGaitStateHelper.new(), "UsesGaitState")
		var gait := _add(state, UltraGaitHelper.new(), "Gait") as UltraGaitHelper
		gait.walk_animation = load(WALK) as UltraGaitAnimation
		gait.run_animation = load(RUN) as UltraGaitAnimation
	if "physics" in kinds:
		_add(state, UltraPhysicsHelper.new(), "Physics")
	_add(state, UltraRecordPlayerPropertiesHelper.new(), "RecordProperties")
	if "rotation" in kinds:
		var rotation := (
			_add(state, UltraNaturalBodyRotationHelper.new(), "BodyRotation")
			as UltraNaturalBodyRotationHelper
		)
		rotation.config = _rotation_config()
	if "crouch" in kinds:
		var crouch := _add(state, UltraCrouchingHelper.new(), "Crouching") as UltraCrouchingHelper
		var sphere := SphereShape3D.new()
		sphere.radius = 0.28
		crouch.stand_up_check_shape = sphere
		crouch.stand_up_check_transform = Transform3D(Basis.IDENTITY, Vector3(0.0, 0.9, 0.0))
		crouch.stand_up_check_motion = Vector3(0.0, 0.62, 0.0)
	var collider_helper := (
		_add(state, UltraCollidersHelper.new(), "Colliders") as UltraCollidersHelper
	)
	collider_helper.collider_set = load(colliders) as UltraPlayerColliderSet
	var animator := _add(state, UltraAnimatorHelper.new(), "Animator") as UltraAnimatorHelper
	animator.driver_layer = (
		load(PRESETS + state_name.to_snake_case() + ".tres") as UltraDriverLayerBase
	)
	return state


#region Vaulting and Rolling [3.3.1], [3.3.2]
## Adds the Vault, Roll and LandRoll abilities and the Vaulting and Rolling states.
func _add_vault_and_roll(abilities: Node, states: Node) -> void:
	var vault_data := ParkourVaultData.new()
	vault_data.resource_local_to_scene = true
	var vault := _add(abilities, ParkourVault.new(), "Vault") as ParkourVault
	vault.vault_data = vault_data
	vault.left_hand_rays = _hand_rays(-0.22, "vault/left_hand")
	vault.right_hand_rays = _hand_rays(0.22, "vault/right_hand")
	var chest := SphereShape3D.new()
	chest.radius = 0.25
	vault.check_shape = chest
	_add(abilities, ParkourRoll.new(), "Roll")
	_add(abilities, ParkourLandRoll.new(), "LandRoll")

	var vaulting := (
		_state(states, ParkourVaulting.new(), "Vaulting", ["time"], CROUCHED) as ParkourVaulting
	)
	(vaulting.get_node("TimeDuration") as UltraTimeDurationHelper).duration = 0.45
	vaulting.vault_data = vault_data
	var feet := SphereShape3D.new()
	feet.radius = 0.25
	vaulting.landing_check_shape = feet
	var rolling := (
		_state(states, ParkourRolling.new(), "Rolling", ["time", "physics"], LOW) as ParkourRolling
	)
	(rolling.get_node("TimeDuration") as UltraTimeDurationHelper).duration = 0.75
	rolling.speed_curve = _ranged_curve([[0.0, 4.0], [0.6, 3.2], [1.0, 1.0]])
	rolling.look_y_angle_curve = _ranged_curve(
		[[0.0, 0.0], [0.15, -30.0], [0.8, -330.0], [1.0, -360.0]]
	)
	rolling.look_y_angle_sync_duration = 0.15


## A row of 8 rays 10 cm apart going forward from 25 cm ahead of the body, from 1.6 m above the
## feet down to 0.15 m, [param x] metres to the side.
func _hand_rays(x: float, prefix: String) -> UltraRayArrayConfig:
	var rays := UltraRayArrayConfig.new()
	rays.position = Vector3(x, 1.6, -0.25)
	rays.length = 1.45
	rays.z_axis = UltraRayArrayAxis.create(8, 0.1, UltraRayArrayAxis.Offset.NEGATIVE)
	rays.id_prefix = prefix
	rays.hit_from_inside = true
	return rays


## A curve through [param pairs] ([x, y] on x 0 → 1) whose value range holds every y.
func _ranged_curve(pairs: Array) -> Curve:
	var curve := Curve.new()
	var low := 0.0
	var high := 1.0
	for pair: Array in pairs:
		low = minf(low, pair[1] as float)
		high = maxf(high, pair[1] as float)
	curve.min_value = low
	curve.max_value = high
	for pair: Array in pairs:
		curve.add_point(Vector2(pair[0] as float, pair[1] as float))
	curve.bake()
	return curve


#endregion


#region Slide and Crawl (issue 5)
## Adds the Slide and Crawl abilities and the Sliding and Crawling states [3.3.3], [3.3.4],
## each with a low capsule (kept in the scene): the slide's under a 0.9 m bar, the crawl's in a
## 0.6 m vent.
func _add_slide_crawl(abilities: Node, states: Node) -> void:
	_add(abilities, ParkourSlide.new(), "Slide")
	_add(abilities, ParkourCrawl.new(), "Crawl")
	var sliding := _state(states, ParkourSliding.new(), "Sliding", ["time", "physics"])
	(sliding.get_node("TimeDuration") as UltraTimeDurationHelper).duration = 1.0
	(sliding.get_node("Colliders") as UltraCollidersHelper).collider_set = _low_capsule(
		0.25, 0.3, 0.8
	)
	var crawling := (
		_state(states, ParkourCrawling.new(), "Crawling", ["physics", "rotation", "crouch"])
		as ParkourCrawling
	)
	crawling.snap_curve = _curve([[0.0, 0.0], [0.5, 0.6], [1.0, 1.0]])
	crawling.snap_y_offset_curve = _curve([[0.0, 0.0], [0.45, 0.07], [1.0, 0.0]])
	(crawling.get_node("Colliders") as UltraCollidersHelper).collider_set = _low_capsule(
		0.2, 0.15, 0.55
	)
	var room := crawling.get_node("Crouching") as UltraCrouchingHelper
	var sphere := SphereShape3D.new()
	sphere.radius = 0.3
	room.stand_up_check_shape = sphere
	room.stand_up_check_transform = Transform3D(Basis.IDENTITY, Vector3(0.0, 0.65, 0.0))
	room.stand_up_check_motion = Vector3(0.0, 0.85, 0.0)


## A vertical capsule of [param radius] from [param bottom] to [param top] metres above the feet.
func _low_capsule(radius: float, bottom: float, top: float) -> UltraPlayerColliderSet:
	var capsule := CapsuleShape3D.new()
	capsule.radius = radius
	capsule.height = top - bottom
	var collider := UltraPlayerCollider.new()
	collider.shape = capsule
	collider.offset = Vector3(0.0, (bottom + top) * 0.5, 0.0)
	var items: Array[UltraPlayerCollider] = [collider]
	return UltraPlayerColliderSet.create(items)


#endregion


func _rotation_config() -> UltraNaturalBodyRotationConfig:
	if _shared_rotation == null:
		_shared_rotation = UltraNaturalBodyRotationConfig.new()
		_shared_rotation.head_follow_angle_soft_threshold = deg_to_rad(30.0)
		_shared_rotation.head_follow_angle_hard_threshold = deg_to_rad(80.0)
		_shared_rotation.rotation_smoothness = 6.0
	return _shared_rotation


func _add(parent: Node, node: Node, node_name: String) -> Node:
	node.name = node_name
	parent.add_child(node)
	node.owner = _root
	return node


func _curve(pairs: Array) -> Curve:
	var curve := Curve.new()
	for pair: Array in pairs:
		curve.add_point(Vector2(pair[0] as float, pair[1] as float))
	curve.bake()
	return curve


func _save(resource: Resource, path: String) -> int:
	var error := ResourceSaver.save(resource, path)
	if error != OK:
		printerr("build_player: cannot save %s (%s)" % [path, error_string(error)])
		return 1
	print("wrote ", path)
	return 0
