extends ProjectTest
## Tutorial 11 played headless at 60 Hz: keys 1–4 teleport to the stations; the second character
## is the player and walks forward with scripted input; the rig with rolled rests moves like the
## one without, and the T, A and I rests reach the same hands and feet (their rests do differ);
## the proportions drawn are UltraRigProportions' own numbers, the scaled figure's 0.83 of the
## full one's.

const SCENE := "res://tutorials/11_your_own_character/your_own_character_tutorial.tscn"
const Tutorial := preload("res://tutorials/11_your_own_character/your_own_character_tutorial.gd")

## The joints compared between figures: elbows, wrists, knees, ankles.
const JOINTS := Tutorial.GAP_JOINTS
## The bones whose turn from their rest is compared between the plain and the rolled rig.
const TURNED: Array[StringName] = [
	&"LeftUpperArm",
	&"LeftLowerArm",
	&"RightUpperArm",
	&"RightLowerArm",
	&"LeftUpperLeg",
	&"LeftLowerLeg",
	&"RightUpperLeg",
	&"RightLowerLeg",
]

var tutorial: Tutorial
var player: ParkourPlayer
## Per figure, at its skeleton's last update (after the animators): joint → position in the
## figure's holder space (metres), and bone → its turn from its rest (skeleton space).
var joints: Dictionary[String, Dictionary] = {}
var turns: Dictionary[String, Dictionary] = {}


func before_each() -> void:
	super()
	joints = {}
	turns = {}
	tutorial = add_scene(SCENE) as Tutorial
	player = tutorial.get_node("%Player") as ParkourPlayer
	for figure_name: String in tutorial.figures:
		var skeleton := tutorial.figures[figure_name].skeleton
		skeleton.skeleton_updated.connect(_capture.bind(figure_name, skeleton))
	await step_physics(5)


func _capture(figure_name: String, skeleton: Skeleton3D) -> void:
	var holder := tutorial.figures[figure_name].get_parent() as Node3D
	var at := {}
	for bone_name in JOINTS:
		var bone := skeleton.find_bone(bone_name)
		var world := skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin
		at[bone_name] = holder.global_transform.affine_inverse() * world
	joints[figure_name] = at
	var turned := {}
	for bone_name in TURNED:
		var bone := skeleton.find_bone(bone_name)
		var pose := skeleton.get_bone_global_pose(bone).basis.get_rotation_quaternion()
		var rest := skeleton.get_bone_global_rest(bone).basis.get_rotation_quaternion()
		turned[bone_name] = pose * rest.inverse()
	turns[figure_name] = turned


func _state() -> String:
	var current := StateMachine.get_current_state(player)
	return "-" if current == null else String(current.name)


## The largest distance between the same joint of two figures, metres.
func _joint_gap(a: String, b: String) -> float:
	var gap := 0.0
	for bone_name: StringName in JOINTS:
		var from: Vector3 = joints[a][bone_name]
		var to: Vector3 = joints[b][bone_name]
		gap = maxf(gap, from.distance_to(to))
	return gap


func test_the_scene_loads_at_the_play_station_with_its_signs() -> void:
	assert_eq(tutorial.station, 0, "starts at the first station")
	assert_lt(player.global_position.distance_to(tutorial.spawn_point(0)), 0.2, "at its spawn")
	for info: Dictionary in Tutorial.STATIONS:
		var sign_name := "%sSign" % info["name"]
		assert_not_null(tutorial.get_node_or_null(NodePath(sign_name)), sign_name)
	for action: StringName in Tutorial.STATION_ACTIONS:
		assert_true(InputMap.has_action(action), "%s is registered" % action)
	var rig := UltraRigProportions.of_model(player.player_model)
	assert_almost_eq(rig.units_per_metre, 100.0, 0.01, "the player is the centimetre rig")
	assert_gt(rig.forward.z, 0.0, "which faces +Z at rest")
	assert_string_contains(tutorial.describe(), "%.2f m tall" % rig.height, "the panel says so")
	var guess := UltraBoneGuesser.guess(player.player_model.skeleton)
	assert_true(guess.is_complete(), "every bone the animators need is guessed")
	assert_string_contains(tutorial.describe(), Tutorial.guess_text(guess), "the panel shows it")
	assert_string_contains(Tutorial.guess_text(guess), "required missing: nothing")
	await tap(Tutorial.STATION_ACTIONS[3])
	assert_false(tutorial.describe().contains("Its bones guessed"), "at the play station only")
	for figure_name: String in ["plain", "rolled", "T", "A", "I"]:
		assert_true(tutorial.figures.has(figure_name), "figure %s" % figure_name)
	assert_eq(tutorial.measures.size(), 3, "three figures measured")
	assert_eq(reported_errors, [] as Array[String], "no StateMachine errors")
	assert_no_engine_errors()


func test_number_keys_teleport_to_each_station() -> void:
	for index: int in [3, 1, 2, 0]:
		await tap(Tutorial.STATION_ACTIONS[index])
		await step_physics(15)
		assert_eq(tutorial.station, index)
		var spawn := tutorial.spawn_point(index)
		var off := Vector2(player.global_position.x - spawn.x, player.global_position.z - spawn.z)
		assert_lt(off.length(), 0.2, "at station %d" % (index + 1))
		assert_almost_eq(player.global_position.y, spawn.y, 0.1, "on the floor")
	assert_eq(reported_errors, [] as Array[String], "no StateMachine errors")
	assert_no_engine_errors()


func test_the_second_character_walks_forward_in_the_play_lane() -> void:
	await step_physics(30)
	var start := player.global_position
	assert_lt(start.distance_to(tutorial.spawn_point(0)), 0.05, "stands still without input")
	hold(&"move_forward")
	await step_physics(60)
	release_all()
	var moved := player.global_position - start
	assert_lt(moved.z, -1.0, "one second of W moves it over a metre along −Z: %s" % moved)
	assert_lt(absf(moved.x), 0.1, "straight down the lane")
	# The body faces the way it walks: the rig faces +Z at rest, the player walks along −Z.
	var skeleton := player.player_model.skeleton
	var posed := {}
	var capture := func() -> void:
		for bone: StringName in [&"LeftToes", &"LeftFoot"]:
			posed[bone] = _posed(skeleton, bone)
	skeleton.skeleton_updated.connect(capture)
	await step_physics(2)
	skeleton.skeleton_updated.disconnect(capture)
	var toes: Vector3 = posed[&"LeftToes"]
	var ankle: Vector3 = posed[&"LeftFoot"]
	assert_lt(toes.z, ankle.z - 0.05, "the toes are ahead of the ankle (%s, %s)" % [toes, ankle])
	assert_no_engine_errors()


func test_the_play_lane_vaults_catches_and_climbs() -> void:
	var states: Array[String] = []
	var on_switch := func(entity: Node, switch: UltraStateSwitch) -> void:
		if entity == player:
			states.append(String(switch.to_state.name))
	StateMachine.state_switched.connect(on_switch)
	hold(&"move_forward")
	var near := await step_until(
		func() -> bool: return player.global_position.z < Tutorial.BOX_Z + 1.4, 150
	)
	assert_true(near, "walks up to the box")
	await tap(&"jump")
	hold(&"move_forward")
	var vaulted := await step_until(func() -> bool: return _state() == "Vaulting", 40)
	assert_true(vaulted, "jumps into a vault: %s" % [states])
	near = await step_until(
		func() -> bool: return player.global_position.z < Tutorial.WALL_Z + 0.8, 300
	)
	assert_true(near, "on to the wall: %s" % [states])
	await tap(&"jump")
	hold(&"move_forward")
	var climbed := await step_until(
		func() -> bool: return player.global_position.y > Tutorial.WALL_HEIGHT - 0.05, 200
	)
	release_all()
	StateMachine.state_switched.disconnect(on_switch)
	assert_true(climbed, "caught the 1.6 m wall and climbed onto it: %s" % [states])
	assert_has(states, "CatchingLedge", "a catch")
	assert_no_engine_errors()


## [param bone]'s global position in [param skeleton]'s pose now (read in its
## [signal Skeleton3D.skeleton_updated]: after the animators).
func _posed(skeleton: Skeleton3D, bone: StringName) -> Vector3:
	return (
		skeleton.global_transform * skeleton.get_bone_global_pose(skeleton.find_bone(bone)).origin
	)


func test_the_rolled_rig_moves_like_the_plain_one() -> void:
	var plain := tutorial.figures["plain"].skeleton
	var rolled := tutorial.figures["rolled"].skeleton
	# The control: the rests really differ, bone by bone.
	var most := 0.0
	for bone_name: StringName in TURNED:
		var a := plain.get_bone_global_rest(plain.find_bone(bone_name)).basis
		var b := rolled.get_bone_global_rest(rolled.find_bone(bone_name)).basis
		most = maxf(
			most, rotation_between(a.get_rotation_quaternion(), b.get_rotation_quaternion())
		)
	assert_gt(rad_to_deg(most), 30.0, "the rolled rests differ from the plain ones")
	var worst_gap := 0.0
	var worst_turn := 0.0
	var moved := 0.0
	var first := {}
	for sample in 12:
		await step_physics(15)
		worst_gap = maxf(worst_gap, _joint_gap("plain", "rolled"))
		for bone_name: StringName in TURNED:
			var a: Quaternion = turns["plain"][bone_name]
			var b: Quaternion = turns["rolled"][bone_name]
			worst_turn = maxf(worst_turn, rotation_between(a, b))
		if sample == 0:
			first = joints["plain"].duplicate()
		else:
			var hand: Vector3 = joints["plain"][&"LeftHand"]
			var hand_first: Vector3 = first[&"LeftHand"]
			moved = maxf(moved, hand.distance_to(hand_first))
	assert_gt(moved, 0.1, "the hands do move (the same motion is a motion)")
	assert_lt(worst_gap, 0.001, "every joint within 1 mm of the plain rig's")
	assert_almost_eq(tutorial.joint_gap("plain", "rolled"), _joint_gap("plain", "rolled"), 1e-6)
	await tap(Tutorial.STATION_ACTIONS[1])
	assert_string_contains(tutorial.describe(), "rolled vs as made: 0.", "the panel: under 1 mm")
	assert_lt(rad_to_deg(worst_turn), 1.0, "each bone turned from its rest alike, within 1°")
	assert_no_engine_errors()


func test_the_t_a_and_i_rests_reach_the_same_hands_and_feet() -> void:
	var t_rest := tutorial.figures["T"].skeleton
	var i_rest := tutorial.figures["I"].skeleton
	var hand_t := t_rest.get_bone_global_rest(t_rest.find_bone(&"LeftHand")).origin
	var hand_i := i_rest.get_bone_global_rest(i_rest.find_bone(&"LeftHand")).origin
	var units := UltraRigProportions.of_model(tutorial.figures["T"]).units_per_metre
	assert_gt((hand_t.y - hand_i.y) / units, 0.4, "the I rest's hands hang far below the T's")
	var worst := 0.0
	for sample in 10:
		await step_physics(18)
		worst = maxf(worst, maxf(_joint_gap("T", "A"), _joint_gap("T", "I")))
	assert_lt(worst, 0.001, "the same hands and feet within 1 mm")
	assert_no_engine_errors()


func test_the_drawn_proportions_are_the_rig_measures() -> void:
	var heights := {}
	for measured: Dictionary in tutorial.measures:
		var figure_name: String = measured["name"]
		var skeleton: Skeleton3D = measured["skeleton"]
		var model := skeleton.get_parent() as UltraPlayerModel
		var rig := (
			UltraRigProportions.of_model(model)
			if model != null
			else UltraRigProportions.of_profile(skeleton)
		)
		assert_eq(rig.missing, PackedStringArray(), "%s: every bone measured" % figure_name)
		var ground: float = measured["floor"]
		assert_almost_eq(ground, 0.0, 0.03, "%s: stands on the floor" % figure_name)
		var marks: Dictionary = measured["marks"]
		var expected := {
			"height": rig.height,
			"eyes": rig.eye_height,
			"shoulder": rig.shoulder_height,
			"hip": rig.hip_height,
			"ankle": rig.ankle_height,
		}
		var holder := tutorial.get_node("Measures_" + figure_name)
		for mark: String in expected:
			var drawn: float = marks[mark]
			assert_almost_eq(drawn - ground, expected[mark], 1e-4, "%s %s" % [figure_name, mark])
			var label := holder.get_node(mark.capitalize()) as Label3D
			assert_almost_eq(label.global_position.y, drawn, 1e-4, "%s: label at the tick" % mark)
			assert_string_contains(label.text, "%.2f m" % expected[mark])
		var leg: PackedVector3Array = measured["leg"]
		var arm: PackedVector3Array = measured["arm"]
		assert_almost_eq(_length(leg), rig.leg_length, 1e-4, "%s: leg drawn" % figure_name)
		assert_almost_eq(_length(arm), rig.arm_length, 1e-4, "%s: arm drawn" % figure_name)
		heights[figure_name] = rig.height
	assert_almost_eq(heights["second"], 1.8, 0.05, "the second character is about 1.8 m")
	assert_almost_eq(heights["small"], heights["second"] * Tutorial.SMALL_SCALE, 0.001, "scaled")
	assert_almost_eq(heights["small"], 1.5, 0.05, "about 1.5 m")
	assert_ne(heights["mannequin"], heights["second"], "two rigs of their own sizes")
	assert_no_engine_errors()


func _length(points: PackedVector3Array) -> float:
	var total := 0.0
	for i in points.size() - 1:
		total += points[i].distance_to(points[i + 1])
	return total
