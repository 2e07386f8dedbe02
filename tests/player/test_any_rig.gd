extends ProjectTest
## The real player with rigs of other conventions (RigBuilder) in its model, driven by scripted
## input at 60 Hz side by side: bones rolled in the rest move as the plain mannequin; T, A and I
## rests keep the arms and thighs unwrung; a rig in centimetres moves as in metres; rigs facing +Z
## or −Z and Godot's bare humanoid profile walk forward with body, knees and toes forward and the
## camera at the eyes. Poses are read when final (on [signal Skeleton3D.skeleton_updated]).

const MANNEQUIN_PATH := "res://scenes/mannequin/mannequin.tscn"
const MM := 0.001
const ONE_DEGREE := PI / 180.0
var players: Array[ParkourPlayer] = []
## Per player: every bone's final pose relative to the player, at its last skeleton update.
var poses: Array[Array] = []
## The largest value each measure reached (name → value), kept by [method keep_max].
var worst: Dictionary[String, float] = {}


func before_each() -> void:
	super()
	players.clear()
	poses.clear()
	worst.clear()


func after_each() -> void:
	players.clear()
	poses.clear()
	super()


## Puts [param player] (not yet in the tree) at the origin of a world of its own (a
## [SubViewport] with its own [World3D] and floor: the players run the same input in the same
## place without meeting) and records its pose.
func add_player(player: ParkourPlayer) -> ParkourPlayer:
	var world := SubViewport.new()
	world.own_world_3d = true
	world.render_target_update_mode = SubViewport.UPDATE_DISABLED
	add_node(world)
	var level := LevelBuilder.new()
	world.add_child(level)
	level.add_floor(Vector2(80.0, 80.0))
	var index := players.size()
	players.append(player)
	poses.append([] as Array[Transform3D])
	level.add_child(player)
	var skeleton := player.player_model.skeleton
	skeleton.skeleton_updated.connect(_record.bind(index))
	return player


## Keeps the largest [param value] seen under [param key].
func keep_max(key: String, value: float) -> void:
	worst[key] = maxf(worst.get(key, -INF) as float, value)


## The largest value kept under [param key] (−INF when none).
func worst_of(key: String) -> float:
	return worst.get(key, -INF) as float


## The plain mannequin, or with its rests rolled by [param seed] (0: not rolled).
func mannequin_player(seed: int = 0) -> ParkourPlayer:
	var player := (load(RigBuilder.PLAYER_PATH) as PackedScene).instantiate() as ParkourPlayer
	if seed != 0:
		RigBuilder.roll_rests(player.player_model.skeleton, seed)
	return player


## Standing, walking, turning, running and a jump: the scripted input every test here plays.
## [param each_frame] runs after every physics frame.
func play_script(each_frame: Callable) -> void:
	var steps := [
		[[], 30],
		[[UltraInputActions.MOVE_FORWARD], 90],
		[[UltraInputActions.MOVE_FORWARD, UltraInputActions.LOOK_LEFT], 30],
		[[UltraInputActions.MOVE_FORWARD, UltraInputActions.RUN], 60],
		[[UltraInputActions.MOVE_FORWARD, UltraInputActions.JUMP], 3],
		[[UltraInputActions.MOVE_FORWARD], 60],
		[[], 40],
	]
	for step: Array in steps:
		for action: StringName in step[0]:
			hold(action)
		for frame in step[1] as int:
			await step_physics()
			each_frame.call()
		release_all()


## The player's name for messages.
func label(index: int) -> String:
	return "player %d" % index


## [param bone]'s rest rotation carried by its parent's turn since rest, and its rest direction
## likewise ([param posed]: the final poses, relative to the player): what the bone's roll is
## measured against (the skin between a bone and its parent wrings when they differ).
static func carried_rest(skeleton: Skeleton3D, posed: Array, bone: int) -> Array:
	var parent := skeleton.get_bone_parent(bone)
	var parent_rest := skeleton.get_bone_global_rest(parent).basis.get_rotation_quaternion()
	var parent_pose := (posed[parent] as Transform3D).basis.get_rotation_quaternion()
	var carry := parent_pose * parent_rest.inverse()
	var rests: Array[Transform3D] = []
	for other in skeleton.get_bone_count():
		rests.append(skeleton.get_bone_global_rest(other))
	var rest := rests[bone].basis.get_rotation_quaternion()
	return [carry * rest, carry * along(skeleton, rests, bone)]


## The direction a bone runs in [param globals] (toward its first child, else its +Y).
static func along(skeleton: Skeleton3D, globals: Array, bone: int) -> Vector3:
	var children := skeleton.get_bone_children(bone)
	var transform: Transform3D = globals[bone]
	if not children.is_empty():
		var to_child := (globals[children[0]] as Transform3D).origin - transform.origin
		if to_child.length_squared() > 1e-12:
			return to_child.normalized()
	return transform.basis.y.normalized()


func test_a_mannequin_rolled_in_its_rest_runs_the_script_as_the_plain_one() -> void:
	var seeds: Array[int] = [5, 23, 77]
	add_player(mannequin_player())
	for seed in seeds:
		add_player(mannequin_player(seed))
	await step_physics(2)
	var skeletons: Array[Skeleton3D] = []
	for player in players:
		skeletons.append(player.player_model.skeleton)
	var compare := func() -> void:
		var plain: Array = poses[0]
		for k in seeds.size():
			var rolled: Array = poses[k + 1]
			for bone in plain.size():
				var a: Transform3D = plain[bone]
				var b: Transform3D = rolled[bone]
				keep_max("distance %d" % k, a.origin.distance_to(b.origin))
				var rest_a := skeletons[0].get_bone_global_rest(bone).basis
				var rest_b := skeletons[k + 1].get_bone_global_rest(bone).basis
				var turn_a := (
					a.basis.get_rotation_quaternion() * rest_a.get_rotation_quaternion().inverse()
				)
				var turn_b := (
					b.basis.get_rotation_quaternion() * rest_b.get_rotation_quaternion().inverse()
				)
				keep_max("turn %d" % k, rotation_between(turn_a, turn_b))
	await play_script(compare)
	assert_lt(players[0].global_position.z, -3.0, "the script walks and runs forward")
	for k in seeds.size():
		assert_lt(
			worst_of("distance %d" % k),
			MM,
			"seed %d: every joint within 1 mm at every frame" % seeds[k]
		)
		assert_lt(
			worst_of("turn %d" % k),
			ONE_DEGREE,
			"seed %d: each bone's turn since rest within 1°" % seeds[k]
		)
	assert_no_engine_errors()


func test_t_a_and_i_rests_keep_the_arms_and_thighs_unwrung() -> void:
	# Control: the measure sees a roll about the bone's own length.
	var rest := Quaternion(Vector3.BACK, 0.3)
	var rolled := rest * Quaternion(Vector3.UP, deg_to_rad(70.0))
	var seen := RigBuilder.roll_against_rest(rolled, rest, rest * Vector3.UP, rolled * Vector3.UP)
	assert_almost_eq(seen, deg_to_rad(70.0), 1e-4, "control: a 70° roll measures 70°")
	var rests := [RigBuilder.Rest.T, RigBuilder.Rest.A, RigBuilder.Rest.I]
	for rest_pose: RigBuilder.Rest in rests:
		add_player(RigBuilder.player_with(RigBuilder.humanoid_skeleton(rest_pose, true)))
	await step_physics(2)
	var watched := ["LeftUpperArm", "RightUpperArm", "LeftUpperLeg", "RightUpperLeg"]
	var ends := ["LeftHand", "RightHand", "LeftFoot", "RightFoot"]
	var frame := [0]
	var measure := func() -> void:
		frame[0] += 1
		for index in players.size():
			var skeleton := players[index].player_model.skeleton
			var posed: Array = poses[index]
			for bone_name: String in watched:
				var bone := skeleton.find_bone(bone_name)
				var pose: Transform3D = posed[bone]
				var rest_now := carried_rest(skeleton, posed, bone)
				var roll := RigBuilder.roll_against_rest(
					pose.basis.get_rotation_quaternion(),
					rest_now[0] as Quaternion,
					rest_now[1] as Vector3,
					along(skeleton, posed, bone)
				)
				keep_max("ever", roll)
				if frame[0] <= 150:
					keep_max("walking", roll)
			for end_name: String in ends:
				var bone := skeleton.find_bone(end_name)
				var first: Transform3D = poses[0][bone]
				keep_max("apart", first.origin.distance_to((posed[bone] as Transform3D).origin))
	await play_script(measure)
	assert_lt(worst_of("walking"), deg_to_rad(45.0), "standing and walking: rolls under 45°")
	assert_lt(worst_of("ever"), deg_to_rad(100.0), "running and jumping: rolls under 100°")
	assert_lt(worst_of("apart"), MM, "hands and feet in the same places whatever the rest")
	assert_no_engine_errors()


func test_a_rig_in_centimetres_runs_the_script_as_the_same_rig_in_metres() -> void:
	add_player(RigBuilder.player_with(RigBuilder.humanoid_skeleton(RigBuilder.Rest.A, true)))
	add_player(
		RigBuilder.player_with(RigBuilder.humanoid_skeleton(RigBuilder.Rest.A, true, 100.0), 100.0)
	)
	await step_physics(2)
	var compare := func() -> void:
		for bone in poses[0].size():
			var a: Transform3D = poses[0][bone]
			var b: Transform3D = poses[1][bone]
			keep_max("joints", a.origin.distance_to(b.origin))
		var cameras: Array[Vector3] = []
		for player in players:
			cameras.append(player.to_local(player.first_person_camera.global_position))
		keep_max("camera", cameras[0].distance_to(cameras[1]))
	await play_script(compare)
	assert_lt(players[1].global_position.z, -3.0, "the centimetre rig moved forward")
	assert_lt(worst_of("joints"), MM, "every joint within 1 mm, in metres, at every frame")
	assert_lt(worst_of("camera"), MM, "the cameras at the same place")
	assert_no_engine_errors()


func test_rigs_facing_either_way_and_the_bare_profile_walk_forward() -> void:
	var names := ["+Z in centimetres", "−Z", "Godot's humanoid profile"]
	add_player(
		RigBuilder.player_with(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, true, 100.0), 100.0)
	)
	add_player(RigBuilder.player_with(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, false)))
	add_player(RigBuilder.player_with(RigBuilder.profile_skeleton()))
	await step_physics(20)
	var starts: Array[Vector3] = []
	for player in players:
		starts.append(player.global_position)
	var measure := func() -> void:
		for index in players.size():
			var player := players[index]
			var skeleton := player.player_model.skeleton
			var posed: Array = poses[index]
			var at := func(bone_name: String) -> Vector3:
				return (posed[skeleton.find_bone(bone_name)] as Transform3D).origin
			# Relative to the player: −Z is its forward, +X its right.
			for side: String in ["Left", "Right"]:
				var hip: Vector3 = at.call(side + "UpperLeg")
				var knee: Vector3 = at.call(side + "LowerLeg")
				var ankle: Vector3 = at.call(side + "Foot")
				var line := hip.lerp(ankle, (knee.y - hip.y) / (ankle.y - hip.y))
				var ahead := line.z - knee.z
				keep_max("knee back %d" % index, -ahead)
				keep_max("knee forward %d" % index, ahead)
				var toes: Vector3 = at.call(side + "Toes")
				keep_max("toes %d" % index, toes.z - ankle.z)
			var left: Vector3 = at.call("LeftUpperArm")
			var right: Vector3 = at.call("RightUpperArm")
			if left.x > right.x:
				keep_max("backward %d" % index, 1.0)
			var eyes := (
				player.global_transform
				* (((at.call("LeftEye") as Vector3) + (at.call("RightEye") as Vector3)) / 2.0)
			)
			var camera := player.first_person_camera.global_position
			keep_max("camera %d" % index, camera.distance_to(eyes))
	for frame in 120:
		hold(UltraInputActions.MOVE_FORWARD)
		await step_physics()
		measure.call()
	for index in players.size():
		var moved := starts[index].z - players[index].global_position.z
		assert_gt(moved, 1.0, "%s: walked forward (−Z) over a metre in 2 s" % names[index])
		assert_lt(
			worst_of("backward %d" % index), 0.5, "%s: the left shoulder on the left" % names[index]
		)
		assert_lt(
			worst_of("knee back %d" % index), 0.01, "%s: no knee bent backwards" % names[index]
		)
		assert_gt(
			worst_of("knee forward %d" % index), 0.02, "%s: knees bent forward" % names[index]
		)
		assert_lt(worst_of("toes %d" % index), -0.03, "%s: toes ahead of the ankles" % names[index])
		assert_lt(worst_of("camera %d" % index), 0.05, "%s: camera at the eyes" % names[index])
	assert_no_engine_errors()


func _record(index: int) -> void:
	var player := players[index]
	var skeleton := player.player_model.skeleton
	var to_player := player.global_transform.affine_inverse() * skeleton.global_transform
	var recorded: Array = poses[index]
	recorded.resize(skeleton.get_bone_count())
	for bone in skeleton.get_bone_count():
		recorded[bone] = to_player * skeleton.get_bone_global_pose(bone)
