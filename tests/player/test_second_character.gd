extends ProjectTest
## The second character (scenes/second_character/): a skinned mesh on a rig of Godot's humanoid
## convention (the profile's own bone axes, about 1.8 m, T-pose, centimetres under a node scaled
## 0.01, facing +Z), and its player made by the project's player maker. Driven by scripted input
## at 60 Hz it walks forward with body, knees and toes forward and its first-person camera at its
## eyes; no bone ever gets a NaN. Poses are read when final (on [signal
## Skeleton3D.skeleton_updated]).

const CHARACTER := "res://scenes/second_character/second_character.tscn"
const PLAYER := "res://scenes/second_character/second_character_player.tscn"
const TEMPLATE := "res://scenes/player/player.tscn"
const REMADE := "user://test_second_character_player.tscn"
const AnyRig := preload("res://tests/player/test_any_rig.gd")

var player: ParkourPlayer
## The final bone poses relative to the player, at the last skeleton update.
var poses: Array[Transform3D] = []
## The largest value each measure reached.
var worst: Dictionary[String, float] = {}
var nan_bones: Array[String] = []


func before_each() -> void:
	super()
	player = null
	poses = []
	worst = {}
	nan_bones = []


func after_each() -> void:
	player = null
	if FileAccess.file_exists(REMADE):
		DirAccess.remove_absolute(REMADE)
	super()


func keep_max(key: String, value: float) -> void:
	worst[key] = maxf(worst.get(key, -INF) as float, value)


func test_the_scene_is_a_rig_of_godots_humanoid_convention_in_centimetres() -> void:
	var character := add_scene(CHARACTER) as Node3D
	var skeleton := character.get_node("Armature/Skeleton3D") as Skeleton3D
	var armature := character.get_node("Armature") as Node3D
	assert_lt(
		armature.scale.distance_to(Vector3.ONE * 0.01), 1e-6, "bones under a node scaled 0.01"
	)
	var profile := SkeletonProfileHumanoid.new()
	assert_eq(skeleton.get_bone_count(), profile.bone_size, "every profile bone")
	# The profile's own bone axes: each global rest rotation is its reference pose's.
	var reference := RigBuilder.profile_skeleton()
	var worst_turn := 0.0
	for bone in profile.bone_size:
		var bone_name := profile.get_bone_name(bone)
		var mine := skeleton.get_bone_global_rest(skeleton.find_bone(bone_name)).basis
		var theirs := reference.get_bone_global_rest(reference.find_bone(bone_name)).basis
		worst_turn = maxf(
			worst_turn,
			rotation_between(mine.get_rotation_quaternion(), theirs.get_rotation_quaternion())
		)
	reference.free()
	assert_lt(worst_turn, 1e-4, "the profile's bone axes")
	# Frames that differ bone to bone: the upper arm's X and the forearm's are square.
	var upper := skeleton.get_bone_global_rest(skeleton.find_bone(&"LeftUpperArm")).basis
	var lower := skeleton.get_bone_global_rest(skeleton.find_bone(&"LeftLowerArm")).basis
	assert_lt(absf(upper.x.normalized().dot(lower.x.normalized())), 0.01, "frames differ")
	var rig := UltraRigProportions.of_profile(skeleton)
	assert_eq(Array(rig.missing), [])
	assert_almost_eq(rig.units_per_metre, 100.0, 1e-3, "centimetres")
	assert_between(rig.height, 1.75, 1.85, "about 1.8 m")
	assert_eq(rig.forward, Vector3(0.0, 0.0, 1.0), "facing +Z")
	var left_hand := skeleton.get_bone_global_rest(skeleton.find_bone(&"LeftHand")).origin
	assert_almost_eq(left_hand.y, 147.0, 0.01, "T-pose: the hands level with the shoulders")
	var body := skeleton.get_node("Body") as MeshInstance3D
	assert_not_null(body.skin, "a skinned mesh")
	assert_eq(body.skin.get_bind_count(), skeleton.get_bone_count())
	var arrays := body.mesh.surface_get_arrays(0)
	var weights: PackedFloat32Array = arrays[Mesh.ARRAY_WEIGHTS]
	var bones: PackedInt32Array = arrays[Mesh.ARRAY_BONES]
	var blended := 0
	var worst_sum := 0.0
	for vertex in weights.size() / 4:
		var sum := 0.0
		for k in 4:
			sum += weights[vertex * 4 + k]
		worst_sum = maxf(worst_sum, absf(sum - 1.0))
		if weights[vertex * 4 + 1] > 0.0:
			blended += 1
	assert_lt(worst_sum, 1e-3, "every vertex's weights sum to 1")
	assert_gt(blended, 100, "the joints' rings are blended over two bones")
	assert_eq(bones.size(), weights.size())


func test_the_committed_player_is_what_the_player_maker_makes_of_the_scene() -> void:
	var made := UltraPlayerMaker.make(CHARACTER, TEMPLATE, REMADE)
	assert_eq(made.error, "")
	assert_eq(Array(made.guess.missing), [], "every bone guessed, optional ones too")
	assert_eq(made.guess.convention, "Godot humanoid")
	var remade := (load(REMADE) as PackedScene).instantiate() as ParkourPlayer
	var committed := (load(PLAYER) as PackedScene).instantiate() as ParkourPlayer
	var shapes: Array[String] = []
	for scene: ParkourPlayer in [remade, committed]:
		var nodes: Array[String] = []
		for node in scene.find_children("*", "", true, true):
			nodes.append("%s %s" % [scene.get_path_to(node), node.get_class()])
		var model := scene.player_model
		nodes.append("bone map: %s" % model.bone_map)
		for animator in model.animators():
			for property in animator.get_property_list():
				var property_name := StringName(property["name"] as String)
				if str(property_name).ends_with("_bone"):
					nodes.append(
						"%s.%s=%s" % [animator.name, property_name, animator.get(property_name)]
					)
		shapes.append("\n".join(nodes))
	remade.free()
	committed.free()
	assert_gt(shapes[0].count("\n"), 100, "the players' nodes listed")
	assert_eq(shapes[0], shapes[1], "the same nodes and bone names as the committed player")
	assert_no_engine_errors()


func test_its_player_walks_forward_with_its_camera_at_its_eyes() -> void:
	var level := add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor(Vector2(80.0, 80.0))
	player = (load(PLAYER) as PackedScene).instantiate() as ParkourPlayer
	assert_not_null(player, "the made player scene is a player")
	level.add_child(player)
	var skeleton := player.player_model.skeleton
	assert_null(player.player_model.bone_map, "Godot's names: no bone map needed")
	assert_true(
		(skeleton.get_parent() as Node3D).scale.is_equal_approx(Vector3.ONE * 0.01), "under 0.01"
	)
	assert_eq(player.player_model.animators().size(), 6)
	skeleton.skeleton_updated.connect(_record)
	await step_physics(20)
	var start := player.global_position
	var frames := [0]
	var measure := func() -> void:
		var at := func(bone_name: String) -> Vector3:
			return poses[skeleton.find_bone(bone_name)].origin
		# Relative to the player: −Z is its forward, +X its right.
		for side: String in ["Left", "Right"]:
			var hip: Vector3 = at.call(side + "UpperLeg")
			var knee: Vector3 = at.call(side + "LowerLeg")
			var ankle: Vector3 = at.call(side + "Foot")
			var line := hip.lerp(ankle, (knee.y - hip.y) / (ankle.y - hip.y))
			keep_max("knee back", knee.z - line.z)
			keep_max("knee forward", line.z - knee.z)
			keep_max("toes", (at.call(side + "Toes") as Vector3).z - ankle.z)
		keep_max("left arm on the right", (at.call("LeftUpperArm") as Vector3).x)
		keep_max("right arm on the left", -(at.call("RightUpperArm") as Vector3).x)
		var eyes := (
			player.global_transform
			* (((at.call("LeftEye") as Vector3) + (at.call("RightEye") as Vector3)) / 2.0)
		)
		keep_max("camera", player.first_person_camera.global_position.distance_to(eyes))
		# The skin wrings where a bone rolls about its length against its parent-carried rest.
		for bone_name: String in ["LeftUpperArm", "RightUpperArm", "LeftUpperLeg", "RightUpperLeg"]:
			var bone := skeleton.find_bone(bone_name)
			var rest_now := AnyRig.carried_rest(skeleton, poses, bone)
			var roll := RigBuilder.roll_against_rest(
				poses[bone].basis.get_rotation_quaternion(),
				rest_now[0] as Quaternion,
				rest_now[1] as Vector3,
				AnyRig.along(skeleton, poses, bone)
			)
			keep_max("roll", roll)
		frames[0] += 1
	for frame in 120:
		hold(UltraInputActions.MOVE_FORWARD)
		await step_physics()
		measure.call()
	release_all()
	var moved := start.z - player.global_position.z
	assert_gt(frames[0], 100, "measured while walking")
	assert_gt(moved, 1.0, "forward held 2 s walks it over a metre forward (−Z): %.2f m" % moved)
	assert_lt(worst["left arm on the right"], 0.0, "its left arm on its left: it faces forward")
	assert_lt(worst["right arm on the left"], 0.0, "its right arm on its right")
	assert_lt(worst["knee back"], 0.01, "no knee bent backwards")
	assert_gt(worst["knee forward"], 0.02, "the knees bend forward")
	assert_lt(worst["toes"], -0.03, "the toes ahead of the ankles")
	assert_lt(worst["camera"], 0.05, "the camera within 5 cm of the eyes: %.3f m" % worst["camera"])
	assert_lt(
		worst["roll"],
		deg_to_rad(45.0),
		"no upper arm or thigh wrung: %.1f°" % rad_to_deg(worst["roll"])
	)
	assert_eq(nan_bones, [] as Array[String], "no NaN in any bone")
	assert_no_engine_errors()


func test_the_nan_check_sees_a_nan() -> void:
	# Control for the walking test's NaN check: a NaN pose is seen.
	var skeleton := RigBuilder.profile_skeleton()
	add_node(skeleton)
	skeleton.set_bone_pose_position(3, Vector3(NAN, 0.0, 0.0))
	poses = []
	_check_bones(skeleton)
	assert_eq(nan_bones, ["Chest"] as Array[String])


func _record() -> void:
	var skeleton := player.player_model.skeleton
	var to_player := player.global_transform.affine_inverse() * skeleton.global_transform
	poses.resize(skeleton.get_bone_count())
	for bone in skeleton.get_bone_count():
		poses[bone] = to_player * skeleton.get_bone_global_pose(bone)
	_check_bones(skeleton)


func _check_bones(skeleton: Skeleton3D) -> void:
	for bone in skeleton.get_bone_count():
		var pose := skeleton.get_bone_pose(bone)
		if not (pose.origin.is_finite() and pose.basis.is_finite()):
			var bone_name := skeleton.get_bone_name(bone)
			if not bone_name in nan_bones:
				nan_bones.append(bone_name)
