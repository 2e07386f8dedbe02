extends RefCounted
## The thesis' example poses as parameter values, and how a pose is put on the mannequin.
##
## Figure 2.5 shows three torso poses (the eight [UltraTorsoAnimator] parameters), figure 2.7
## four look angles of the [UltraHeadAnimator], two of them on a tilted torso. A pose is a
## dictionary [i]parameter → value[/i]: offsets in metres, angles in radians; the parameters it
## does not name are zero. [method apply] writes one to a [UltraPlayerModel]'s animators;
## [method hang_arms] lets the hands hang below the shoulders, wherever the torso put them.

## The ten parameters of a pose, in slider order: the torso animator's eight, then the look.
const PARAMETERS: Array[StringName] = [
	&"core_x_offset",
	&"core_y_offset",
	&"core_z_offset",
	&"core_yaw",
	&"core_tilt",
	&"core_lean",
	&"spine_twist",
	&"spine_curl",
	&"look_yaw",
	&"look_pitch",
]
## The parameters that are offsets (metres); all the others are angles (radians).
const OFFSETS: Array[StringName] = [&"core_x_offset", &"core_y_offset", &"core_z_offset"]
## Where a hanging hand is, from its shoulder (metres, model space; x mirrored for the right).
const HANG := Vector3(-0.06, -0.47, -0.07)


## One example pose: a short title, the figure it comes from and the values it sets.
class Pose:
	## A short title, e.g. "Fig 2.5 a".
	var title: String
	## What it sets, in the thesis' words, one setting each, e.g. ["y −0.1", "yaw 45°"].
	var settings: PackedStringArray
	## The settings on one line, e.g. ["y −0.1", "yaw 45°", "lean −20°"].
	var caption: String
	## parameter → value (metres or radians); a parameter not named is zero.
	var values: Dictionary[StringName, float]

	func _init(
		p_title: String, p_settings: PackedStringArray, p_values: Dictionary[StringName, float]
	) -> void:
		title = p_title
		settings = p_settings
		caption = ", ".join(p_settings)
		values = p_values

	## The value of [param parameter] in this pose (zero when it does not set it).
	func value(parameter: StringName) -> float:
		return values.get(parameter, 0.0)


## Whether [param parameter] is an angle (shown in degrees, stored in radians).
static func is_angle(parameter: StringName) -> bool:
	return not OFFSETS.has(parameter)


## The three torso poses of figure 2.5.
static func torso_poses() -> Array[Pose]:
	return [
		Pose.new(
			"Fig 2.5 a",
			["y −0.1", "yaw 45°", "lean −20°"],
			{&"core_y_offset": -0.1, &"core_yaw": deg_to_rad(45.0), &"core_lean": deg_to_rad(-20.0)}
		),
		(
			Pose
			. new(
				"Fig 2.5 b",
				["y −0.05", "z −0.15", "twist 45°", "curl −60°"],
				{
					&"core_y_offset": -0.05,
					&"core_z_offset": -0.15,
					&"spine_twist": deg_to_rad(45.0),
					&"spine_curl": deg_to_rad(-60.0),
				}
			)
		),
		(
			Pose
			. new(
				"Fig 2.5 c",
				["y −0.3", "tilt 30°", "twist −45°"],
				{
					&"core_y_offset": -0.3,
					&"core_tilt": deg_to_rad(30.0),
					&"spine_twist": deg_to_rad(-45.0),
				}
			)
		),
	]


## The four look angles of figure 2.7 (look = (yaw, pitch)).
static func head_poses() -> Array[Pose]:
	return [
		Pose.new("Fig 2.7 a", ["look (0°, 0°)"], {}),
		Pose.new("Fig 2.7 b", ["look (0°, 90°)"], {&"look_pitch": deg_to_rad(90.0)}),
		Pose.new(
			"Fig 2.7 c",
			["look (0°, −30°)", "tilt −30°"],
			{&"look_pitch": deg_to_rad(-30.0), &"core_tilt": deg_to_rad(-30.0)}
		),
		(
			Pose
			. new(
				"Fig 2.7 d",
				["look (30°, 45°)", "tilt 15°"],
				{
					&"look_yaw": deg_to_rad(30.0),
					&"look_pitch": deg_to_rad(45.0),
					&"core_tilt": deg_to_rad(15.0),
				}
			)
		),
	]


## The seven poses: figure 2.5's three, then figure 2.7's four.
static func all_poses() -> Array[Pose]:
	var poses := torso_poses()
	poses.append_array(head_poses())
	return poses


## Writes [param values] (parameter → value; missing ones count as zero) to [param model]'s
## torso and head animators.
static func apply(model: UltraPlayerModel, values: Dictionary[StringName, float]) -> void:
	var torso := model.torso
	if torso != null:
		torso.core_x_offset = values.get(&"core_x_offset", 0.0)
		torso.core_y_offset = values.get(&"core_y_offset", 0.0)
		torso.core_z_offset = values.get(&"core_z_offset", 0.0)
		torso.core_yaw = values.get(&"core_yaw", 0.0)
		torso.core_tilt = values.get(&"core_tilt", 0.0)
		torso.core_lean = values.get(&"core_lean", 0.0)
		torso.spine_twist = values.get(&"spine_twist", 0.0)
		torso.spine_curl = values.get(&"spine_curl", 0.0)
	if model.head != null:
		var look_yaw: float = values.get(&"look_yaw", 0.0)
		var look_pitch: float = values.get(&"look_pitch", 0.0)
		model.head.look_angle = Vector2(look_yaw, look_pitch)


## Puts both hand targets [constant HANG] below the shoulders of the last skeleton update (the
## chest slot), turned with the torso's yaw: the arms hang however the spine is posed.
static func hang_arms(model: UltraPlayerModel) -> void:
	var skeleton := model.skeleton
	if skeleton == null or not model.slot_transforms.has(UltraModelAnimator.Slot.CHEST):
		return
	var chest := model.slot_transforms[UltraModelAnimator.Slot.CHEST]
	var yaw := Basis(Vector3.UP, model.torso.core_yaw if model.torso != null else 0.0)
	for arm: UltraLimbAnimator in [model.left_arm, model.right_arm]:
		if arm == null:
			continue
		var upper := skeleton.find_bone(arm.upper_bone)
		if upper < 0:
			continue
		var shoulder := chest * skeleton.get_bone_rest(upper).origin
		var side := -1.0 if arm.limb == UltraLimbAnimator.Limb.LEFT_ARM else 1.0
		arm.target_position = shoulder + yaw * Vector3(HANG.x * -side, HANG.y, HANG.z)
