extends "res://tutorials/common/station_tutorial.gd"
## Tutorial 11 — your own character: the second character (a skinned rig of Godot's humanoid
## convention, centimetres under a node scaled 0.01, facing +Z) is the player, made the way a
## user's model becomes one; one station per idea of what the animators need of a rig.
##
## 1 Play: the second character's player ([code]second_character_player.tscn[/code], written by
## [code]make make-player[/code]) on a lane with a box to vault and a 1.6 m wall to catch.
## 2 Frames: the same character twice, once with every bone's rest rolled about its own length
## (its skin rebound, so it looks the same at rest); both limbs' animators get the same moving
## targets and the bones' axes are drawn: the axes differ, the bodies move alike.
## 3 Rests: the character with its arms at rest level (T), 45° down (A) and hanging (I), the same
## targets: the same hands.
## 4 Proportions: what [UltraRigProportions] measures, drawn on the rest pose of the mannequin,
## the second character and the second character under a node scaled
## [constant SMALL_SCALE] (about 1.5 m).
## [br]The signs, keys, panel and cast drawing are the station tutorials' shared scaffolding
## ([code]tutorials/common/station_tutorial.gd[/code]).

const SecondPlayer := preload("res://scenes/second_character/second_character_player.tscn")
const SecondCharacter := preload("res://scenes/second_character/second_character.tscn")
const Mannequin := preload("res://scenes/mannequin/mannequin.tscn")

## The teleport actions (registered when missing), keys 1–4.
const STATION_ACTIONS: Array[StringName] = [
	&"character_station_1",
	&"character_station_2",
	&"character_station_3",
	&"character_station_4",
]
const STATION_KEYS: Array[Key] = [KEY_1, KEY_2, KEY_3, KEY_4]
## How far apart the stations stand along X, metres.
const STATION_SPACING := 12.0
## The play lane: the near face of the waist-high box (z), the near face of the wall (z) and
## the wall's height, metres.
const BOX_Z := -4.0
const WALL_Z := -11.0
const WALL_HEIGHT := 1.6
## How far ahead of a display station's spawn its figures stand (z) and how far apart (x),
## metres.
const DISPLAY_Z := -3.0
const FIGURE_SPACING := 1.6
## How far apart the proportions station's figures stand (their T-pose arms span 1.8 m), metres.
const MEASURED_SPACING := 2.3
## The scale of the node above the small figure of the proportions station (1.8 m → 1.5 m).
const SMALL_SCALE := 0.83
## The seed of the frames station's rolls (each bone rolled by a random angle in ±180°).
const ROLL_SEED := 11
## The rests station's arms: angle below level at rest, degrees.
const REST_ARM_ANGLES: Dictionary[String, float] = {"T": 0.0, "A": 45.0, "I": 88.0}
## The limb bones whose axes the frames and rests stations draw (X red, Y green, Z blue).
const AXIS_BONES: Array[StringName] = [
	&"LeftUpperArm",
	&"LeftLowerArm",
	&"LeftHand",
	&"RightUpperArm",
	&"RightLowerArm",
	&"RightHand",
	&"LeftUpperLeg",
	&"LeftLowerLeg",
	&"RightUpperLeg",
	&"RightLowerLeg",
]
## The joints the panel compares between figures: elbows, wrists, knees, ankles.
const GAP_JOINTS: Array[StringName] = [
	&"LeftLowerArm",
	&"LeftHand",
	&"RightLowerArm",
	&"RightHand",
	&"LeftLowerLeg",
	&"LeftFoot",
	&"RightLowerLeg",
	&"RightFoot",
]
## Length of a drawn bone axis, metres.
const AXIS_LENGTH := 0.15
## Seconds of one cycle of the displays' motion (hands circling, feet stepping).
const MOTION_PERIOD := 3.0
## The look pitch after a teleport, radians (level: from the eyes the figures fill the view).
const LOOK_PITCH := 0.0
## The stations, in key order: name, what to do, and the idea.
const STATIONS: Array[Dictionary] = [
	{
		"name": "Play",
		"press": "W to the box, Space before it (vault); on to the 1.6 m wall, Space (catch), W",
		"casts": "the same casts as the mannequin's, from the same abilities",
		"rule":
		(
			"This player is second_character_player.tscn: the character's scene given to the"
			+ " make-player step (Project → Tools, the model's inspector button, or make"
			+ " make-player SCENE=…), which guessed its bones, put the six animators under its"
			+ " skeleton and wrote the player beside it. Nothing of the mannequin is assumed:"
			+ " units, facing, bone frames and sizes are read from the rig's rest pose."
		),
	},
	{
		"name": "Frames",
		"press": "watch: left as made, right with every bone rolled about its own length",
		"rule":
		(
			"Each limb bends about a hinge read from its rest (the plane of the upper and lower"
			+ " bone, or the bend vector where the rest limb is straight) and each bone keeps its"
			+ " own roll from the rest (Q_bone = Q_solver · F_rest⁻¹ · Q_rest). The axes drawn"
			+ " differ bone by bone; the bodies, given the same targets, move the same."
		),
	},
	{
		"name": "Rests",
		"press": "watch: the same rig with a T, an A and an I rest, given the same targets",
		"rule":
		(
			"The rest pose is only where the frames are read: the hinge and each bone's roll"
			+ " come from it, the targets do the rest. A T-pose, an A-pose and an I-pose (arms"
			+ " hanging: straight, so the bend vector gives the hinge) put the hands in the same"
			+ " places."
		),
	},
	{
		"name": "Proportions",
		"press": "watch: the mannequin, the second character, the second character at 0.83",
		"rule":
		(
			"UltraRigProportions measures the rest pose in metres whatever the scale above the"
			+ " skeleton: height, eyes, shoulder, hip and ankle above the floor, leg and arm"
			+ " length along the bones. The player sizes itself from these (fit_to_rig)."
		),
	},
]
const HELP := (
	"[b]Tutorial 11 — your own character[/b]   1–4: go to a station   V: first/third view\n"
	+ "WASD move · Shift run · Space jump · C crouch · mouse (click) look\n"
	+ "Axes of each limb bone: [color=#ff5a5a]X[/color] [color=#5aff6e]Y[/color]"
	+ " [color=#5a8cff]Z[/color]"
)
## The colours of the drawn axes (X, Y, Z) and of the measures.
const AXIS_COLORS: Array[Color] = [Color(1, 0.35, 0.35), Color(0.35, 1, 0.43), Color(0.35, 0.55, 1)]
const MEASURE_COLOR := Color(1.0, 0.85, 0.3)
## The colour of the rests station's rest arms (where the frames are read).
const REST_COLOR := Color(0.95, 0.95, 1.0, 0.8)

## The display figures by name: [code]plain[/code] and [code]rolled[/code] (frames station),
## [code]T[/code], [code]A[/code], [code]I[/code] (rests station): models with their animators,
## driven by [method display_targets].
var figures: Dictionary[String, UltraPlayerModel] = {}
## What the proportions station draws, one Dictionary a figure: [code]"name"[/code],
## [code]"skeleton"[/code], [code]"rig"[/code] (its [UltraRigProportions]), [code]"floor"[/code]
## (world height of its floor), [code]"marks"[/code] (measure → world height of the drawn tick:
## height, eyes, shoulder, hip, ankle) and [code]"leg"[/code], [code]"arm"[/code] (the drawn
## polylines, world points: hip, knee, ankle / shoulder, elbow, wrist).
var measures: Array[Dictionary] = []
## Seconds of display motion so far (physics time).
var motion_time := 0.0

var _targets: Dictionary[String, Array] = {}
var _rigs: Dictionary[String, UltraRigProportions] = {}
var _player_rig: UltraRigProportions
var _player_guess: UltraBoneGuesser.Result
var _posed: Dictionary[String, PackedVector3Array] = {}


func _init() -> void:
	stations = STATIONS
	station_actions = STATION_ACTIONS
	station_keys = STATION_KEYS
	help = HELP
	look_pitch = LOOK_PITCH
	moves = ["Vaulting", "CatchingLedge"]
	horizontal_speed = true
	# Left of the spawn, a little ahead: in view from behind (the play station's third-person
	# view), out of the figures' way from the eyes (the panel repeats it).
	sign_offset = Vector3(-3.0, 1.6, -1.0)


func _ready() -> void:
	_build_geometry()
	_build_frames_station()
	_build_rests_station()
	_build_proportions_station()
	super()


func _physics_process(delta: float) -> void:
	super(delta)
	motion_time += delta
	for figure_name: String in figures:
		_move_targets(figure_name)


## Where station [param index] starts (feet, global): one lane each, [constant STATION_SPACING]
## apart along X.
func spawn_point(index: int) -> Vector3:
	return Vector3(STATION_SPACING * clampi(index, 0, STATIONS.size() - 1), 0.0, 0.0)


## Sends the player to station [param index] (see the scaffolding's [code]teleport()[/code]): the
## play station in the third-person view, the display stations from the eyes, where the figures
## fill the view (V switches).
func teleport(index: int) -> void:
	super(index)
	_player.third_person = station == 0


## The panel's own lines: what was measured of the player's rig, and (at the play station) what
## the make-player step guesses of its bones.
func status_lines() -> Array[String]:
	if _player_rig == null:
		_player_rig = UltraRigProportions.of_model(_player.player_model)
		_player_guess = UltraBoneGuesser.guess(_player.player_model.skeleton)
	var rig := _player_rig
	var lines: Array[String] = [
		(
			(
				"This rig: %.2f m tall, eyes %.2f m, leg %.2f m, arm %.2f m, ankle %.2f m,"
				+ " %s, faces %s"
			)
			% [
				rig.height,
				rig.eye_height,
				rig.leg_length,
				rig.arm_length,
				rig.ankle_height,
				units_text(rig.units_per_metre),
				"+Z" if rig.forward.z > 0.0 else "−Z",
			]
		)
	]
	match station:
		0:
			lines.append(guess_text(_player_guess))
		1:
			lines.append(
				(
					"Largest joint gap, rolled vs as made: %.2f mm"
					% (joint_gap("plain", "rolled") * 1000.0)
				)
			)
		2:
			var gap := maxf(joint_gap("T", "A"), joint_gap("T", "I"))
			lines.append("Largest joint gap, A and I vs T: %.2f mm" % (gap * 1000.0))
	return lines


## One line of what [UltraBoneGuesser] made of a skeleton: its convention, how many bones it
## mapped and what it could not.
static func guess_text(guess: UltraBoneGuesser.Result) -> String:
	var missing := "nothing" if guess.missing.is_empty() else ", ".join(guess.missing)
	return (
		"Its bones guessed: %s names, %d mapped, required missing: %s"
		% [guess.convention, guess.bones.size(), missing]
	)


## The targets the display figures' hands and feet follow at [param time] seconds, in the
## figure's own space (its root: metres, −Z forward, Y up), from its rig's measures
## [param rig]: the hands circle in front of the shoulders, the feet step in turn. Left hand,
## right hand, left foot, right foot.
static func display_targets(rig: UltraRigProportions, time: float) -> Array[Vector3]:
	var phase := TAU * time / MOTION_PERIOD
	var reach := rig.arm_length
	var shoulder := rig.shoulder_height
	var hands: Array[Vector3] = []
	for side: float in [-1.0, 1.0]:
		var turn := phase + (0.0 if side < 0.0 else PI)
		hands.append(
			Vector3(
				side * 0.3 * reach,
				shoulder - 0.3 * reach + 0.3 * reach * sin(turn),
				-0.4 * reach - 0.2 * reach * cos(turn)
			)
		)
	var feet: Array[Vector3] = []
	var leg := rig.leg_length
	for side: float in [-1.0, 1.0]:
		var turn := phase + (0.0 if side < 0.0 else PI)
		feet.append(
			Vector3(
				side * 0.12 * leg,
				rig.ankle_height + 0.06 * leg + 0.12 * leg * maxf(sin(turn), 0.0),
				-0.2 * leg * cos(turn)
			)
		)
	return hands + feet


## Rolls every bone's rest of [param skeleton] about its own length by a random angle (±180°,
## [param roll_seed]) and rebinds [param skin] to the new rests, so the skinned mesh looks the same:
## another rig of the same body, whose bone frames differ bone by bone.
static func roll_rests(skeleton: Skeleton3D, skin: Skin, roll_seed: int) -> void:
	var random := RandomNumberGenerator.new()
	random.seed = roll_seed
	var old := global_rests(skeleton)
	var rolled: Array[Transform3D] = old.duplicate()
	for bone in skeleton.get_bone_count():
		var along := old[bone].basis.y.normalized()
		for child in skeleton.get_bone_children(bone):
			var to_child := old[child].origin - old[bone].origin
			if to_child.length() > 1e-4:
				along = to_child.normalized()
				break
		var roll := Basis(along, random.randf_range(-PI, PI))
		rolled[bone] = Transform3D(roll * old[bone].basis, old[bone].origin)
	set_global_rests(skeleton, rolled)
	if skin == null:
		return
	for bind in skin.get_bind_count():
		var bone := skin.get_bind_bone(bind)
		if bone < 0:
			bone = skeleton.find_bone(skin.get_bind_name(bind))
		if bone >= 0:
			skin.set_bind_pose(
				bind, rolled[bone].affine_inverse() * old[bone] * skin.get_bind_pose(bind)
			)


## Lowers both arms of [param skeleton]'s rest by [param degrees] about the rig's forward axis
## (each upper arm's subtree turned about its shoulder joint): a T rest becomes an A or an I.
## The skin is left bound as it was, so the mesh takes the new rest too, as a model made in that
## pose would.
static func lower_arms(skeleton: Skeleton3D, degrees: float) -> void:
	var rests := global_rests(skeleton)
	var forward := UltraRigProportions.rest_forward(skeleton)
	for bone_name: StringName in [&"LeftUpperArm", &"RightUpperArm"]:
		var bone := skeleton.find_bone(bone_name)
		if bone < 0:
			continue
		var pivot := rests[bone].origin
		var hand := skeleton.find_bone(
			&"LeftHand" if bone_name == &"LeftUpperArm" else &"RightHand"
		)
		# The turn that swings the arm from out to the side towards down.
		var out := (rests[hand].origin - pivot) if hand >= 0 else Vector3.RIGHT
		var axis := out.cross(Vector3.DOWN).normalized()
		if axis.is_zero_approx():
			axis = forward
		var turn := Transform3D(Basis(axis, deg_to_rad(degrees)), Vector3.ZERO)
		var about := Transform3D(Basis.IDENTITY, pivot) * turn * Transform3D(Basis.IDENTITY, -pivot)
		for moved in _subtree(skeleton, bone):
			rests[moved] = about * rests[moved]
	set_global_rests(skeleton, rests)


## Every bone's rest in the skeleton's space (its global rest), by bone index.
static func global_rests(skeleton: Skeleton3D) -> Array[Transform3D]:
	var rests: Array[Transform3D] = []
	for bone in skeleton.get_bone_count():
		rests.append(skeleton.get_bone_global_rest(bone))
	return rests


## Sets every bone's rest from [param rests] (the skeleton's space, by bone index) and puts the
## bones at their new rests.
static func set_global_rests(skeleton: Skeleton3D, rests: Array[Transform3D]) -> void:
	for bone in skeleton.get_bone_count():
		var parent := skeleton.get_bone_parent(bone)
		var local := rests[bone] if parent < 0 else rests[parent].affine_inverse() * rests[bone]
		skeleton.set_bone_rest(bone, local)
	skeleton.reset_bone_poses()


## The height above the rig's floor [UltraRigProportions] measures from, in world units: the
## skeleton's origin, or its lowest bone when one lies below it (a skeleton standing upright).
static func floor_height(skeleton: Skeleton3D) -> float:
	var lowest := 0.0
	for bone in skeleton.get_bone_count():
		lowest = minf(lowest, skeleton.get_bone_global_rest(bone).origin.y)
	return (skeleton.global_transform * Vector3(0.0, lowest, 0.0)).y


static func _subtree(skeleton: Skeleton3D, bone: int) -> PackedInt32Array:
	var found := PackedInt32Array([bone])
	var index := 0
	while index < found.size():
		for child in skeleton.get_bone_children(found[index]):
			found.append(child)
		index += 1
	return found


func _build_geometry() -> void:
	var geometry := Node3D.new()
	geometry.name = "Geometry"
	add_child(geometry)
	var width := STATION_SPACING * STATIONS.size()
	CourseGeometry.flat_floor(
		geometry,
		Vector2(width + 10.0, 40.0),
		0.0,
		Vector2(width * 0.5 - STATION_SPACING * 0.5, -8.0)
	)
	CourseGeometry.box(
		geometry,
		Vector3(3.0, 1.0, 1.5),
		Transform3D(Basis.IDENTITY, Vector3(0.0, 0.5, BOX_Z - 0.75)),
		Color(0.55, 0.5, 0.42),
		"VaultBox"
	)
	CourseGeometry.box(
		geometry,
		Vector3(3.0, WALL_HEIGHT, 2.0),
		Transform3D(Basis.IDENTITY, Vector3(0.0, WALL_HEIGHT * 0.5, WALL_Z - 1.0)),
		Color(0.5, 0.45, 0.55),
		"LedgeWall"
	)


## Two figures of the second character, the right one with rolled rests.
func _build_frames_station() -> void:
	var at := spawn_point(1) + Vector3(0.0, 0.0, DISPLAY_Z)
	_add_figure(
		"plain", at + Vector3(-FIGURE_SPACING * 0.5, 0.0, 0.0), func(_m: Skeleton3D) -> void: pass
	)
	_add_figure(
		"rolled",
		at + Vector3(FIGURE_SPACING * 0.5, 0.0, 0.0),
		func(skeleton: Skeleton3D) -> void:
			var body := skeleton.find_children("*", "MeshInstance3D", false, false)
			var skin: Skin = null
			if not body.is_empty():
				var mesh := body[0] as MeshInstance3D
				mesh.skin = mesh.skin.duplicate() as Skin
				skin = mesh.skin
			roll_rests(skeleton, skin, ROLL_SEED)
	)


## Three figures of the second character: T, A and I rests, each with its rest arms drawn.
func _build_rests_station() -> void:
	var at := spawn_point(2) + Vector3(0.0, 0.0, DISPLAY_Z)
	var index := -1
	for rest: String in REST_ARM_ANGLES:
		var degrees: float = REST_ARM_ANGLES[rest]
		_add_figure(
			rest,
			at + Vector3(FIGURE_SPACING * index, 0.0, 0.0),
			func(skeleton: Skeleton3D) -> void: lower_arms(skeleton, degrees)
		)
		var skeleton := figures[rest].skeleton
		var lines := PackedVector3Array()
		for arm: Array[StringName] in [
			[&"LeftUpperArm", &"LeftLowerArm", &"LeftHand"] as Array[StringName],
			[&"RightUpperArm", &"RightLowerArm", &"RightHand"] as Array[StringName],
		]:
			var points := joint_positions_at_rest(skeleton, arm)
			for i in points.size() - 1:
				lines.append_array([points[i], points[i + 1]])
		var drawn := _line_mesh(lines, REST_COLOR)
		drawn.name = "RestArms_" + rest
		add_child(drawn)
		index += 1


## A figure: the model of the second character's player (its animators and settings), changed
## by [param change] (its skeleton, before the animators read the rests), facing the station's
## spawn, at [param at]; four targets its limbs follow.
func _add_figure(figure_name: String, at: Vector3, change: Callable) -> void:
	var player := SecondPlayer.instantiate()
	var model := player.get_node(^"Model") as UltraPlayerModel
	player.remove_child(model)
	player.free()
	var holder := Node3D.new()
	holder.name = "Figure_" + figure_name
	holder.position = at
	# The model faces −Z (the animators turn the +Z rig): turned to face the spawn.
	holder.rotation.y = PI
	add_child(holder)
	change.call(model.skeleton)
	holder.add_child(model)
	var targets: Array[Node3D] = []
	var limbs: Array[UltraLimbAnimator] = [
		model.left_arm, model.right_arm, model.left_leg, model.right_leg
	]
	for limb in limbs:
		var target := Node3D.new()
		target.name = "%sTarget" % limb.name
		holder.add_child(target)
		limb.target_node = target
		targets.append(target)
	figures[figure_name] = model
	_rigs[figure_name] = UltraRigProportions.of_model(model)
	_targets[figure_name] = targets
	_move_targets(figure_name)
	model.skeleton.skeleton_updated.connect(_on_figure_posed.bind(figure_name, model.skeleton))
	var label := Label3D.new()
	label.name = "Label"
	label.text = _figure_caption(figure_name)
	label.billboard = BaseMaterial3D.BILLBOARD_ENABLED
	label.pixel_size = 0.004
	label.font_size = 32
	label.outline_size = 8
	label.position = Vector3(0.0, 2.1, 0.0)
	holder.add_child(label)


func _figure_caption(figure_name: String) -> String:
	match figure_name:
		"plain":
			return "as made"
		"rolled":
			return "every rest rolled\n(seed %d)" % ROLL_SEED
	var degrees: float = REST_ARM_ANGLES.get(figure_name, 0.0)
	return "%s rest\narms %d° down" % [figure_name, roundi(degrees)]


func _move_targets(figure_name: String) -> void:
	var points := display_targets(_rigs[figure_name], motion_time)
	var targets: Array = _targets[figure_name]
	for i in targets.size():
		(targets[i] as Node3D).position = points[i]


## The largest distance between the same joint (elbows, wrists, knees, ankles) of figures
## [param a] and [param b] at their last pose, each in its own figure's space, metres (NAN before
## both were posed).
func joint_gap(a: String, b: String) -> float:
	if not (_posed.has(a) and _posed.has(b)):
		return NAN
	var gap := 0.0
	for i in mini(_posed[a].size(), _posed[b].size()):
		gap = maxf(gap, _posed[a][i].distance_to(_posed[b][i]))
	return gap


# After the animators: the figure's joints (for the panel) and its limb bones' axes.
func _on_figure_posed(figure_name: String, skeleton: Skeleton3D) -> void:
	var to_figure := figures[figure_name].get_parent_node_3d().global_transform.affine_inverse()
	var joints := PackedVector3Array()
	for bone_name in GAP_JOINTS:
		var bone := skeleton.find_bone(bone_name)
		if bone >= 0:
			joints.append(
				to_figure * skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin
			)
	_posed[figure_name] = joints
	for bone_name in AXIS_BONES:
		var bone := skeleton.find_bone(bone_name)
		if bone < 0:
			continue
		var pose := skeleton.global_transform * skeleton.get_bone_global_pose(bone)
		var basis := pose.basis.orthonormalized()
		for axis in 3:
			UltraDebugDraw.line(
				pose.origin, pose.origin + basis[axis] * AXIS_LENGTH, AXIS_COLORS[axis], 0.0
			)


## The mannequin, the second character and the second character scaled by
## [constant SMALL_SCALE], at rest, with their measures drawn.
func _build_proportions_station() -> void:
	var at := spawn_point(3) + Vector3(0.0, 0.0, DISPLAY_Z)
	var mannequin := Mannequin.instantiate() as UltraPlayerModel
	for animator in mannequin.animators():
		animator.active = false  # At rest: what is measured.
	var holder := Node3D.new()
	holder.name = "Measured_mannequin"
	holder.position = at + Vector3(-MEASURED_SPACING, 0.0, 0.0)
	holder.rotation.y = PI  # The mannequin faces −Z: turned to face the spawn.
	add_child(holder)
	holder.add_child(mannequin)
	_add_measures("mannequin", mannequin.skeleton, UltraRigProportions.of_model(mannequin))
	var scales: Array[float] = [1.0, SMALL_SCALE]
	for i in scales.size():
		var character := SecondCharacter.instantiate() as Node3D
		var scaled := Node3D.new()
		scaled.name = "Measured_second" if i == 0 else "Measured_small"
		scaled.position = at + Vector3(MEASURED_SPACING * i, 0.0, 0.0)
		scaled.scale = Vector3.ONE * scales[i]
		add_child(scaled)
		scaled.add_child(character)
		var skeleton := character.find_children("*", "Skeleton3D", true, false)[0] as Skeleton3D
		var rig := UltraRigProportions.of_profile(skeleton)
		_add_measures(String(scaled.name).trim_prefix("Measured_"), skeleton, rig)


## Draws [param rig]'s measures beside [param skeleton]'s figure (ticks with labels for the
## heights, polylines along the left leg and arm) and records them in [member measures].
func _add_measures(figure_name: String, skeleton: Skeleton3D, rig: UltraRigProportions) -> void:
	var ground := floor_height(skeleton)
	var leg := joint_positions_at_rest(skeleton, [&"LeftUpperLeg", &"LeftLowerLeg", &"LeftFoot"])
	var arm := joint_positions_at_rest(skeleton, [&"LeftUpperArm", &"LeftLowerArm", &"LeftHand"])
	# The ticks stand on the side away from the measured (left) arm.
	var away := -signf(arm[0].x - skeleton.global_position.x) if arm.size() == 3 else 1.0
	var side := skeleton.global_position + Vector3(0.42 * away, 0.0, 0.0)
	var marks: Dictionary[String, float] = {
		"height": ground + rig.height,
		"eyes": ground + rig.eye_height,
		"shoulder": ground + rig.shoulder_height,
		"hip": ground + rig.hip_height,
		"ankle": ground + rig.ankle_height,
	}
	var lines := PackedVector3Array()
	var holder := Node3D.new()
	holder.name = "Measures_" + figure_name
	add_child(holder)
	for mark: String in marks:
		var y: float = marks[mark]
		lines.append_array([Vector3(side.x - 0.1 * away, y, side.z), Vector3(side.x, y, side.z)])
		var value: float = marks[mark] - ground
		var text := "%s %.2f m" % [mark, value]
		_measure_label(holder, mark, text, Vector3(side.x + 0.03 * away, y, side.z), away)
	for polyline: PackedVector3Array in [leg, arm]:
		for i in polyline.size() - 1:
			lines.append_array([polyline[i], polyline[i + 1]])
	if leg.size() == 3:
		var text := "leg %.2f m" % rig.leg_length
		_measure_label(holder, "leg", text, leg[1] - Vector3(0.08 * away, 0.0, 0.0), -away)
	if arm.size() == 3:
		var text := "arm %.2f m" % rig.arm_length
		_measure_label(holder, "arm", text, arm[1] + Vector3(0.0, 0.07, 0.0), 0.0)
	_measure_label(
		holder,
		"name",
		(
			"%s\n%s · faces %s"
			% [figure_name, units_text(rig.units_per_metre), "+Z" if rig.forward.z > 0.0 else "−Z"]
		),
		Vector3(skeleton.global_position.x, ground + rig.height + 0.2, side.z),
		0.0
	)
	holder.add_child(_line_mesh(lines))
	(
		measures
		. append(
			{
				"name": figure_name,
				"skeleton": skeleton,
				"rig": rig,
				"floor": ground,
				"marks": marks,
				"leg": leg,
				"arm": arm,
			}
		)
	)


## How [param units_per_metre] reads: "bones in metres", "bones in centimetres" or
## "120 units a metre".
static func units_text(units_per_metre: float) -> String:
	if is_equal_approx(units_per_metre, 1.0):
		return "bones in metres"
	if is_equal_approx(units_per_metre, 100.0):
		return "bones in centimetres"
	return "%.0f units a metre" % units_per_metre


## The global positions of [param bones] of [param skeleton] at rest.
static func joint_positions_at_rest(
	skeleton: Skeleton3D, bones: Array[StringName]
) -> PackedVector3Array:
	var at := PackedVector3Array()
	for bone_name in bones:
		var bone := skeleton.find_bone(bone_name)
		if bone >= 0:
			at.append(skeleton.global_transform * skeleton.get_bone_global_rest(bone).origin)
	return at


## A label of the measures named [param label_name] at [param at] (world), reading to the right
## of it ([param towards] > 0), to the left (< 0) or centred on it (0).
func _measure_label(
	holder: Node3D, label_name: String, text: String, at: Vector3, towards: float
) -> void:
	var label := Label3D.new()
	label.name = label_name.capitalize()
	label.text = text
	label.billboard = BaseMaterial3D.BILLBOARD_ENABLED
	label.no_depth_test = true
	label.pixel_size = 0.003
	label.font_size = 28
	label.outline_size = 8
	label.modulate = MEASURE_COLOR
	label.horizontal_alignment = HORIZONTAL_ALIGNMENT_CENTER
	if towards != 0.0:
		label.horizontal_alignment = (
			HORIZONTAL_ALIGNMENT_LEFT if towards > 0.0 else HORIZONTAL_ALIGNMENT_RIGHT
		)
	label.position = at
	holder.add_child(label)


func _line_mesh(lines: PackedVector3Array, color: Color = MEASURE_COLOR) -> MeshInstance3D:
	var mesh := ImmediateMesh.new()
	var material := StandardMaterial3D.new()
	material.shading_mode = BaseMaterial3D.SHADING_MODE_UNSHADED
	material.albedo_color = color
	material.no_depth_test = true
	mesh.surface_begin(Mesh.PRIMITIVE_LINES, material)
	for point in lines:
		mesh.surface_add_vertex(point)
	mesh.surface_end()
	var instance := MeshInstance3D.new()
	instance.name = "Lines"
	instance.mesh = mesh
	return instance


## The scripted input [code]make shots[/code] runs: the play lane's vault and catch, then each
## display station. Steps of [code]tools/tour.gd[/code].
func tour_steps() -> Array[Dictionary]:
	const IMAGES := "res://tutorials/11_your_own_character/images/"
	var steps: Array[Dictionary] = [{"wait": 20}]
	steps.append_array(play_steps(true))
	var displays: Array[Dictionary] = [
		{"hold": ["character_station_2"], "frames": 1},
		{"wait": 70},
		{"shot": "frames", "picture": IMAGES + "frames.jpg"},
		{"hold": ["character_station_3"], "frames": 1},
		{"wait": 100},
		{"shot": "rests", "picture": IMAGES + "rests.jpg"},
		{"hold": ["character_station_4"], "frames": 1},
		{"wait": 20},
		{"shot": "proportions", "picture": IMAGES + "proportions.jpg"},
	]
	steps.append_array(displays)
	return steps


## The play station's run from its spawn (steps): walk at the box and jump (a vault), on to the
## wall, jump at it (a catch) and hold forward (the climb). With [param pictures], a shot of the
## vault and one of the climb.
static func play_steps(pictures: bool = false) -> Array[Dictionary]:
	const IMAGES := "res://tutorials/11_your_own_character/images/"
	var steps: Array[Dictionary] = [
		{"hold": ["move_forward"], "frames": 97},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 14},
		{"shot": "vault", "picture": IMAGES + "vault.jpg"},
		{"hold": ["move_forward"], "frames": 190},
		{"hold": ["move_forward", "jump"], "frames": 7},
		{"hold": ["move_forward"], "frames": 30},
		{"shot": "climb", "picture": IMAGES + "climb.jpg"},
		{"hold": ["move_forward"], "frames": 40},
	]
	return steps if pictures else without_shots(steps)
