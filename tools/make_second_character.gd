extends SceneTree
## The fixture that wrote [code]scenes/second_character/second_character.tscn[/code], kept to show
## how it was made; the scene file is the character's one source of truth (set-up never runs this).
##
## The second character is built the way a user's model arrives: a [Skeleton3D] of all 56
## [SkeletonProfileHumanoid] bones with the profile's own bone axes (each bone's global rest
## rotation is [method SkeletonProfile.get_reference_pose]'s), about 1.8 m in a T-pose, facing
## [code]+Z[/code], its bones in centimetres under a node scaled 0.01, and one skinned
## [MeshInstance3D] (tubes and spheres around the bones, weights painted here: each ring of a
## limb blends into the bone above or below near a joint) with its [Skin].
## Run: [code]tools/godot.sh --headless --path . -s res://tools/make_second_character.gd[/code]
## (then [code]make make-player SCENE=scenes/second_character/second_character.tscn[/code]).

const PATH := "res://scenes/second_character/second_character.tscn"
## The body's mesh and skin, files of their own beside the scene (as an import's are): a player
## made from the scene then refers to them instead of carrying a copy.
const MESH_PATH := "res://scenes/second_character/second_character_body.mesh"
const SKIN_PATH := "res://scenes/second_character/second_character_skin.tres"
## Skeleton units per metre.
const UNITS := 100.0
## How much the finger, eye and jaw offsets of the profile's reference pose are scaled.
const DETAIL_SCALE := 1.2
## The main joints (metres, facing +Z, the character's left at +X); every other profile bone sits
## at its reference offset from its parent, scaled by [constant DETAIL_SCALE].
const JOINTS := {
	&"Root": Vector3(0.0, 0.0, 0.0),
	&"Hips": Vector3(0.0, 1.0, 0.0),
	&"Spine": Vector3(0.0, 1.1, 0.0),
	&"Chest": Vector3(0.0, 1.24, 0.0),
	&"UpperChest": Vector3(0.0, 1.37, 0.0),
	&"Neck": Vector3(0.0, 1.53, 0.0),
	&"Head": Vector3(0.0, 1.61, 0.0),
	&"LeftEye": Vector3(0.033, 1.7, 0.095),
	&"RightEye": Vector3(-0.033, 1.7, 0.095),
	&"Jaw": Vector3(0.0, 1.63, 0.04),
	&"LeftShoulder": Vector3(0.03, 1.46, 0.0),
	&"LeftUpperArm": Vector3(0.19, 1.47, 0.0),
	&"LeftLowerArm": Vector3(0.48, 1.47, 0.0),
	&"LeftHand": Vector3(0.74, 1.47, 0.0),
	&"RightShoulder": Vector3(-0.03, 1.46, 0.0),
	&"RightUpperArm": Vector3(-0.19, 1.47, 0.0),
	&"RightLowerArm": Vector3(-0.48, 1.47, 0.0),
	&"RightHand": Vector3(-0.74, 1.47, 0.0),
	&"LeftUpperLeg": Vector3(0.1, 0.96, 0.0),
	&"LeftLowerLeg": Vector3(0.1, 0.52, 0.0),
	&"LeftFoot": Vector3(0.1, 0.09, 0.0),
	&"LeftToes": Vector3(0.1, 0.02, 0.14),
	&"RightUpperLeg": Vector3(-0.1, 0.96, 0.0),
	&"RightLowerLeg": Vector3(-0.1, 0.52, 0.0),
	&"RightFoot": Vector3(-0.1, 0.09, 0.0),
	&"RightToes": Vector3(-0.1, 0.02, 0.14),
}
const SKIN := Color(0.86, 0.66, 0.52)
const SHIRT := Color(0.18, 0.45, 0.62)
const TROUSERS := Color(0.22, 0.22, 0.27)
const SHOES := Color(0.55, 0.2, 0.12)
const EYES := Color(0.08, 0.08, 0.1)
## Rings along a tube and points around a ring.
const RINGS := 7
const SIDES := 12

var _skeleton: Skeleton3D
var _globals: Array[Transform3D] = []
var _vertices := PackedVector3Array()
var _normals := PackedVector3Array()
var _colors := PackedColorArray()
var _bones := PackedInt32Array()
var _weights := PackedFloat32Array()
var _indices := PackedInt32Array()


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	_skeleton = _build_skeleton()
	var bones := _skeleton.get_bone_count()
	_build_body()
	var error := _save()
	print(
		(
			"second character: %d bones, %d vertices: %s"
			% [bones, _vertices.size(), error_string(error)]
		)
	)
	quit(0 if error == OK else 1)


func _build_skeleton() -> Skeleton3D:
	var profile := SkeletonProfileHumanoid.new()
	var reference := Skeleton3D.new()
	var skeleton := Skeleton3D.new()
	skeleton.name = "Skeleton3D"
	for bone in profile.bone_size:
		reference.add_bone(profile.get_bone_name(bone))
		skeleton.add_bone(profile.get_bone_name(bone))
	for bone in profile.bone_size:
		var parent := profile.get_bone_parent(bone)
		if parent != &"":
			reference.set_bone_parent(bone, reference.find_bone(parent))
			skeleton.set_bone_parent(bone, skeleton.find_bone(parent))
		reference.set_bone_rest(bone, profile.get_reference_pose(bone))
	# Global rests: the profile's rotations, this character's joints (centimetres).
	for bone in profile.bone_size:
		var bone_name := profile.get_bone_name(bone)
		var turn := reference.get_bone_global_rest(bone).basis.orthonormalized()
		var at: Vector3
		if JOINTS.has(bone_name):
			at = JOINTS[bone_name] as Vector3
		else:
			var parent := reference.get_bone_parent(bone)
			var offset := (
				reference.get_bone_global_rest(bone).origin
				- reference.get_bone_global_rest(parent).origin
			)
			at = _globals[parent].origin / UNITS + offset * DETAIL_SCALE
		_globals.append(Transform3D(turn, at * UNITS))
	for bone in profile.bone_size:
		var parent := skeleton.get_bone_parent(bone)
		var local := (
			_globals[bone] if parent < 0 else _globals[parent].affine_inverse() * _globals[bone]
		)
		skeleton.set_bone_rest(bone, local)
	skeleton.reset_bone_poses()
	reference.free()
	return skeleton


func _at(bone_name: StringName) -> Vector3:
	return _globals[_skeleton.find_bone(bone_name)].origin


func _bone(bone_name: StringName) -> int:
	return _skeleton.find_bone(bone_name)


func _build_body() -> void:
	# Torso: elliptic rings (metres: half width, half depth) from the hips to the neck.
	var torso := [
		[&"Hips", &"Spine", Vector2(0.15, 0.1), Vector2(0.14, 0.095), TROUSERS],
		[&"Spine", &"Chest", Vector2(0.14, 0.095), Vector2(0.15, 0.1), SHIRT],
		[&"Chest", &"UpperChest", Vector2(0.15, 0.1), Vector2(0.17, 0.11), SHIRT],
		[&"UpperChest", &"Neck", Vector2(0.17, 0.11), Vector2(0.07, 0.06), SHIRT],
		[&"Neck", &"Head", Vector2(0.055, 0.055), Vector2(0.05, 0.05), SKIN],
	]
	for part: Array in torso:
		_tube(
			part[0] as StringName,
			part[1] as StringName,
			part[2] as Vector2,
			part[3] as Vector2,
			part[4] as Color
		)
	_sphere(
		&"Head",
		_at(&"Head") + Vector3(0.0, 0.085, 0.01) * UNITS,
		Vector3(0.095, 0.115, 0.105),
		SKIN
	)
	for side: String in ["Left", "Right"]:
		var shoulder := StringName(side + "Shoulder")
		var upper_arm := StringName(side + "UpperArm")
		var forearm := StringName(side + "LowerArm")
		var hand := StringName(side + "Hand")
		var thigh := StringName(side + "UpperLeg")
		var shin := StringName(side + "LowerLeg")
		var foot := StringName(side + "Foot")
		var toes := StringName(side + "Toes")
		var eye := _at(StringName(side + "Eye"))
		_sphere(&"Head", eye + Vector3(0.0, 0.0, 0.004) * UNITS, Vector3.ONE * 0.014, EYES)
		_tube(shoulder, upper_arm, Vector2(0.05, 0.05), Vector2(0.055, 0.055), SHIRT)
		_tube(upper_arm, forearm, Vector2(0.055, 0.055), Vector2(0.043, 0.043), SHIRT)
		_tube(forearm, hand, Vector2(0.042, 0.042), Vector2(0.032, 0.028), SKIN)
		var wrist := _at(hand)
		var out := (wrist - _at(forearm)).normalized()
		_tube_between(
			wrist,
			wrist + out * 0.18 * UNITS,
			[_bone(hand), -1, -1],
			Vector2(0.045, 0.018),
			Vector2(0.04, 0.015),
			SKIN
		)
		_tube(thigh, shin, Vector2(0.085, 0.085), Vector2(0.06, 0.06), TROUSERS)
		_tube(shin, foot, Vector2(0.058, 0.058), Vector2(0.045, 0.045), TROUSERS)
		var ankle := _at(foot)
		var tip := _at(toes)
		_tube_between(
			Vector3(ankle.x, 0.035 * UNITS, ankle.z - 0.05 * UNITS),
			Vector3(tip.x, 0.035 * UNITS, tip.z),
			[_bone(foot), -1, -1],
			Vector2(0.045, 0.035),
			Vector2(0.045, 0.035),
			SHOES
		)
		_tube_between(
			Vector3(tip.x, 0.03 * UNITS, tip.z),
			Vector3(tip.x, 0.025 * UNITS, tip.z + 0.07 * UNITS),
			[_bone(toes), -1, -1],
			Vector2(0.045, 0.03),
			Vector2(0.035, 0.02),
			SHOES
		)


## A tube from [param from]'s joint to [param to]'s, skinned to [param from] and blended near
## its ends into the parent (at the start) and into [param to] (at the end).
func _tube(from: StringName, to: StringName, start: Vector2, end: Vector2, color: Color) -> void:
	var bone := _bone(from)
	var parent := _skeleton.get_bone_parent(bone)
	if from == &"Hips" or parent == _bone(&"Root"):
		parent = -1
	_tube_between(_at(from), _at(to), [bone, parent, _bone(to)], start, end, color)


## A tube of elliptic rings (half axes in metres) from [param a] to [param b] (skeleton units):
## [param bones] is [bone, bone at the start or -1, bone at the end or -1].
func _tube_between(
	a: Vector3, b: Vector3, bones: Array, start: Vector2, end: Vector2, color: Color
) -> void:
	var along := (b - a).normalized()
	# The rings' first axis: the character's left-right where the tube runs up or down or front
	# to back, else up (arms): every ellipse is wide across the body and flat front to back.
	var across := Vector3.RIGHT if absf(along.x) < 0.7 else Vector3.UP
	across = (across - along * along.dot(across)).normalized()
	var depth := along.cross(across).normalized()
	if absf(along.x) >= 0.7:
		depth = Vector3.BACK
		across = depth.cross(along).normalized()
	var first := _vertices.size()
	for ring in RINGS:
		var t := float(ring) / (RINGS - 1)
		var centre := a.lerp(b, t)
		var radii := start.lerp(end, t) * UNITS
		var weights := _ring_weights(t, bones)
		for side in SIDES:
			var angle := TAU * side / SIDES
			var offset := across * cos(angle) * radii.x + depth * sin(angle) * radii.y
			var normal := (
				(
					across * cos(angle) / maxf(radii.x, 0.01)
					+ depth * sin(angle) / maxf(radii.y, 0.01)
				)
				. normalized()
			)
			_add_vertex(centre + offset, normal, color, weights)
	for ring in RINGS - 1:
		for side in SIDES:
			var next := (side + 1) % SIDES
			var i := first + ring * SIDES
			_quad(i + side, i + next, i + SIDES + next, i + SIDES + side)
	_cap(first, a, -along, color, _ring_weights(0.0, bones), false)
	_cap(first + (RINGS - 1) * SIDES, b, along, color, _ring_weights(1.0, bones), true)


## Each ring's bones and weights: the tube's bone, blended half into the bone at the start over
## the first third of the tube and half into the bone at the end over the last third.
func _ring_weights(t: float, bones: Array) -> Array:
	var start_bone: int = bones[1]
	var end_bone: int = bones[2]
	var to_start := 0.5 * (1.0 - t / 0.35) if start_bone >= 0 and t < 0.35 else 0.0
	var to_end := 0.5 * (t - 0.65) / 0.35 if end_bone >= 0 and t > 0.65 else 0.0
	var result := [[bones[0] as int, 1.0 - to_start - to_end]]
	if to_start > 0.0:
		result.append([start_bone, to_start])
	if to_end > 0.0:
		result.append([end_bone, to_end])
	return result


func _cap(
	ring: int, centre: Vector3, normal: Vector3, color: Color, weights: Array, flip: bool
) -> void:
	var middle := _vertices.size()
	_add_vertex(centre, normal, color, weights)
	for side in SIDES:
		var next := (side + 1) % SIDES
		if flip:
			_indices.append_array([middle, ring + next, ring + side])
		else:
			_indices.append_array([middle, ring + side, ring + next])


## An ellipsoid (half axes in metres) around [param centre] (skeleton units) on [param bone].
func _sphere(bone_name: StringName, centre: Vector3, radii: Vector3, color: Color) -> void:
	var weights := [[_bone(bone_name), 1.0]]
	var first := _vertices.size()
	var rows := 10
	for row in rows + 1:
		var polar := PI * row / rows
		for side in SIDES:
			var angle := TAU * side / SIDES
			var unit := Vector3(sin(polar) * cos(angle), cos(polar), sin(polar) * sin(angle))
			var normal := Vector3(unit.x / radii.x, unit.y / radii.y, unit.z / radii.z).normalized()
			_add_vertex(centre + unit * radii * UNITS, normal, color, weights)
	for row in rows:
		for side in SIDES:
			var next := (side + 1) % SIDES
			var i := first + row * SIDES
			_quad(i + side, i + SIDES + side, i + SIDES + next, i + next)


func _quad(a: int, b: int, c: int, d: int) -> void:
	# Godot's front faces wind clockwise.
	_indices.append_array([a, c, b, a, d, c])


func _add_vertex(at: Vector3, normal: Vector3, color: Color, weights: Array) -> void:
	_vertices.append(at)
	_normals.append(normal)
	_colors.append(color)
	for k in 4:
		var pair: Array = weights[k] if k < weights.size() else [0, 0.0]
		_bones.append(pair[0] as int)
		_weights.append(pair[1] as float)


func _save() -> Error:
	var arrays := []
	arrays.resize(Mesh.ARRAY_MAX)
	arrays[Mesh.ARRAY_VERTEX] = _vertices
	arrays[Mesh.ARRAY_NORMAL] = _normals
	arrays[Mesh.ARRAY_COLOR] = _colors
	arrays[Mesh.ARRAY_BONES] = _bones
	arrays[Mesh.ARRAY_WEIGHTS] = _weights
	arrays[Mesh.ARRAY_INDEX] = _indices
	var mesh := ArrayMesh.new()
	mesh.add_surface_from_arrays(Mesh.PRIMITIVE_TRIANGLES, arrays)
	var material := StandardMaterial3D.new()
	material.vertex_color_use_as_albedo = true
	material.roughness = 0.8
	mesh.surface_set_material(0, material)
	var skin := Skin.new()
	for bone in _skeleton.get_bone_count():
		skin.add_named_bind(_skeleton.get_bone_name(bone), _globals[bone].affine_inverse())
	DirAccess.make_dir_recursive_absolute(PATH.get_base_dir())
	for saved: Array in [[mesh, MESH_PATH], [skin, SKIN_PATH]]:
		var error := ResourceSaver.save(saved[0] as Resource, saved[1] as String)
		if error != OK:
			return error
		(saved[0] as Resource).take_over_path(saved[1] as String)
	var root := Node3D.new()
	root.name = "SecondCharacter"
	var armature := Node3D.new()
	armature.name = "Armature"
	armature.scale = Vector3.ONE / UNITS
	root.add_child(armature)
	armature.add_child(_skeleton)
	var body := MeshInstance3D.new()
	body.name = "Body"
	body.mesh = mesh
	body.skin = skin
	_skeleton.add_child(body)
	body.skeleton = NodePath("..")
	for node: Node in [armature, _skeleton, body]:
		node.owner = root
	var packed := PackedScene.new()
	var error := packed.pack(root)
	if error == OK:
		error = ResourceSaver.save(packed, PATH)
	root.free()
	return error
