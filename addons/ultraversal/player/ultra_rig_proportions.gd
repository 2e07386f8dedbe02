class_name UltraRigProportions
extends RefCounted
## A humanoid rig's measures, read from its rest pose in metres whatever the scale of the nodes
## above the skeleton (bones in centimetres under a node scaled 0.01 measure the same as bones
## in metres), and which way the rig faces.
##
## [method measure] takes the bones by name (the head, one leg and one arm); [method of_model]
## reads the names from an [UltraPlayerModel]'s animators. Heights are above the rig's floor:
## the skeleton's origin, or the lowest bone when a bone lies below it.
## [codeblock]
## var rig := UltraRigProportions.of_model(model)
## print("%.2f m tall, eyes at %.2f m" % [rig.height, rig.eye_height])
## [/codeblock]
## [method rest_forward] tells a rig facing [code]+Z[/code] ([constant Vector3.MODEL_FRONT], Godot's
## humanoid profile and most glTF imports) from one facing [code]−Z[/code] (a [Node3D]'s forward):
## the toes lie ahead of the ankles, and a bent knee points forward.

## The part of the rig's height (from its lowest bone) where foot and toe bones are looked for.
const FOOT_ZONE := 0.15
## The part of the rig's height (from its lowest bone) below which bent knees are looked for.
const LEG_ZONE := 0.6

## The top of the head above the floor, metres: the highest bone, or, when the head bone is the
## highest, the eyes plus as much again as the eyes are above the head bone.
var height := 0.0
## The eyes above the floor, metres (the eye bones when the head has them, else
## the head bone moved by the given eye offset).
var eye_height := 0.0
## Hip to knee to ankle along the bones, metres.
var leg_length := 0.0
## Shoulder to elbow to wrist along the bones, metres.
var arm_length := 0.0
## The ankle (the foot bone's origin) above the floor, metres.
var ankle_height := 0.0
## The hip joint (the thigh bone's origin) above the floor, metres.
var hip_height := 0.0
## The shoulder joint (the upper arm bone's origin) above the floor, metres.
var shoulder_height := 0.0
## How many skeleton units make a metre (100 for centimetres under a node scaled 0.01).
var units_per_metre := 1.0
## The rig's forward in the skeleton's space at rest: [code]Vector3(0, 0, 1)[/code] or
## [code]Vector3(0, 0, −1)[/code] ([method rest_forward]).
var forward := Vector3.FORWARD
## The bones it could not find (names), empty when everything was measured.
var missing: PackedStringArray = []


## Measures [param skeleton]'s rest pose. The names are its head, one leg's thigh, shin and foot,
## and one arm's upper arm, forearm and hand; [param eye_offset] (metres, in the model's space:
## −Z forward) places the eyes from the head bone where the head has no eye bones.
static func measure(
	skeleton: Skeleton3D,
	head: StringName,
	thigh: StringName,
	shin: StringName,
	foot: StringName,
	upper_arm: StringName,
	forearm: StringName,
	hand: StringName,
	eye_offset: Vector3 = Vector3(0.0, 0.1, -0.09)
) -> UltraRigProportions:
	var rig := UltraRigProportions.new()
	if skeleton == null or skeleton.get_bone_count() == 0:
		rig.missing.append("skeleton")
		return rig
	var scale := skeleton_scale(skeleton)
	rig.units_per_metre = 1.0 / scale
	rig.forward = rest_forward(skeleton)
	var points := {}
	for bone_name: StringName in [head, thigh, shin, foot, upper_arm, forearm, hand]:
		var bone := skeleton.find_bone(bone_name)
		if bone < 0:
			rig.missing.append(str(bone_name))
		else:
			points[bone_name] = skeleton.get_bone_global_rest(bone).origin * scale
	var floor_y := 0.0
	var top_y := -INF
	for bone in skeleton.get_bone_count():
		var y := skeleton.get_bone_global_rest(bone).origin.y * scale
		floor_y = minf(floor_y, y)
		top_y = maxf(top_y, y)
	if points.has(thigh) and points.has(shin) and points.has(foot):
		var hip: Vector3 = points[thigh]
		var knee: Vector3 = points[shin]
		var ankle: Vector3 = points[foot]
		rig.leg_length = hip.distance_to(knee) + knee.distance_to(ankle)
		rig.ankle_height = ankle.y - floor_y
		rig.hip_height = hip.y - floor_y
	if points.has(upper_arm) and points.has(forearm) and points.has(hand):
		var shoulder: Vector3 = points[upper_arm]
		var elbow: Vector3 = points[forearm]
		var wrist: Vector3 = points[hand]
		rig.arm_length = shoulder.distance_to(elbow) + elbow.distance_to(wrist)
		rig.shoulder_height = shoulder.y - floor_y
	if points.has(head):
		var head_bone := skeleton.find_bone(head)
		var head_y: float = (points[head] as Vector3).y
		var eyes_y := _eye_bones_height(skeleton, head_bone, scale)
		if is_nan(eyes_y):
			var turn := Quaternion(Vector3.UP, 0.0 if rig.forward.z < 0.0 else PI)
			eyes_y = head_y + (turn * eye_offset).y
		rig.eye_height = eyes_y - floor_y
		rig.height = maxf(top_y, eyes_y + maxf(eyes_y - head_y, 0.0)) - floor_y
	return rig


## Measures [param skeleton] by the bone names of Godot's humanoid profile
## ([SkeletonProfileHumanoid]: [code]Head[/code], [code]LeftUpperLeg[/code] …
## [code]LeftHand[/code]), as a rig imported with a retargeting [BoneMap] has them.
static func of_profile(
	skeleton: Skeleton3D, eye_offset: Vector3 = Vector3(0.0, 0.1, -0.09)
) -> UltraRigProportions:
	return measure(
		skeleton,
		&"Head",
		&"LeftUpperLeg",
		&"LeftLowerLeg",
		&"LeftFoot",
		&"LeftUpperArm",
		&"LeftLowerArm",
		&"LeftHand",
		eye_offset
	)


## The seven measures in metres, in this order: height, eye height, leg length, arm length,
## ankle height, hip height, shoulder height.
func values() -> PackedFloat64Array:
	return PackedFloat64Array(
		[height, eye_height, leg_length, arm_length, ankle_height, hip_height, shoulder_height]
	)


## Measures the rig of [param model] with the bone names of its animators (head, left leg,
## left arm; through their [BoneMap] where they have one) and its head animator's eye offset.
static func of_model(model: UltraPlayerModel) -> UltraRigProportions:
	if model == null or model.skeleton == null:
		var empty := UltraRigProportions.new()
		empty.missing.append("skeleton")
		return empty
	var head := &"Head" if model.head == null else model.head.mapped_bone_name(model.head.head_bone)
	var eye_offset := Vector3(0.0, 0.1, -0.09) if model.head == null else model.head.eye_offset
	var leg := model.left_leg
	var arm := model.left_arm
	return measure(
		model.skeleton,
		head,
		&"" if leg == null else leg.mapped_bone_name(leg.upper_bone),
		&"" if leg == null else leg.mapped_bone_name(leg.lower_bone),
		&"" if leg == null else leg.mapped_bone_name(leg.end_bone),
		&"" if arm == null else arm.mapped_bone_name(arm.upper_bone),
		&"" if arm == null else arm.mapped_bone_name(arm.lower_bone),
		&"" if arm == null else arm.mapped_bone_name(arm.end_bone),
		eye_offset
	)


## How long a skeleton unit is in metres: the scale of [param skeleton] and every [Node3D] above
## it (their transforms multiplied up, so it works outside the tree too); 0.01 for centimetres
## under a node scaled 0.01.
static func skeleton_scale(skeleton: Node3D) -> float:
	var basis := skeleton.transform.basis
	var node := skeleton.get_parent()
	while node != null:
		var node_3d := node as Node3D
		if node_3d != null:
			basis = node_3d.transform.basis * basis
			if node_3d.top_level:
				break
		node = node.get_parent()
	var scale := absf(basis.determinant()) ** (1.0 / 3.0)
	return scale if is_finite(scale) and scale > 1e-9 else 1.0


## Which way [param skeleton]'s rest pose faces, in the skeleton's space: [code]Vector3(0, 0, 1)
## [/code] or [code]Vector3(0, 0, −1)[/code]. Reads, by bone positions only (no names): the toes
## ahead of the ankles (bones in the lowest [constant FOOT_ZONE] of the rig, one above the next
## and mostly level); else the knees, bent forward in the rest (in the lowest
## [constant LEG_ZONE]); else the feet bones' own [code]+Y[/code] where they have no toes (Godot's
## convention: a bone's [code]+Y[/code] points along it). [code]−Z[/code] when nothing tells.
static func rest_forward(skeleton: Skeleton3D) -> Vector3:
	var count := skeleton.get_bone_count()
	var origins := PackedVector3Array()
	origins.resize(count)
	var low := INF
	var high := -INF
	for bone in count:
		origins[bone] = skeleton.get_bone_global_rest(bone).origin
		low = minf(low, origins[bone].y)
		high = maxf(high, origins[bone].y)
	var span := high - low
	if count == 0 or span <= 0.0:
		return Vector3.FORWARD
	var feet_top := low + FOOT_ZONE * span
	var toes := 0.0
	var knees := 0.0
	var has_children := PackedByteArray()
	has_children.resize(count)
	for bone in count:
		var parent := skeleton.get_bone_parent(bone)
		if parent < 0:
			continue
		has_children[parent] = 1
		var along := origins[bone] - origins[parent]
		if origins[bone].y < feet_top and origins[parent].y < feet_top:
			if absf(along.z) >= absf(along.y):
				toes += along.z
		var grandparent := skeleton.get_bone_parent(parent)
		if grandparent >= 0 and origins[grandparent].y < low + LEG_ZONE * span:
			var hip := origins[grandparent]
			var knee := origins[parent]
			var ankle := origins[bone]
			if hip.y > knee.y and knee.y > ankle.y:
				# The knee's offset from the hip–ankle line, forward part.
				var t := (knee.y - hip.y) / (ankle.y - hip.y)
				knees += (knee - hip.lerp(ankle, t)).z
	var tiny := 0.01 * span
	if absf(toes) > tiny:
		return Vector3.BACK if toes > 0.0 else Vector3.FORWARD
	if absf(knees) > tiny:
		return Vector3.BACK if knees > 0.0 else Vector3.FORWARD
	var feet := 0.0
	for bone in count:
		if has_children[bone] == 0 and origins[bone].y < feet_top:
			var along := skeleton.get_bone_global_rest(bone).basis.y.normalized()
			if absf(along.z) > absf(along.y):
				feet += along.z
	if absf(feet) > 0.1:
		return Vector3.BACK if feet > 0.0 else Vector3.FORWARD
	return Vector3.FORWARD


## The eye bones of [param head]: its children named like eyes ([code]LeftEye[/code],
## [code]J_Adj_L_FaceEye[/code], [code]mixamorig:LeftEye[/code]) that sit above it at rest.
static func eye_bones(skeleton: Skeleton3D, head: int) -> PackedInt32Array:
	var found := PackedInt32Array()
	if head < 0:
		return found
	var head_y := skeleton.get_bone_global_rest(head).origin.y
	for child in skeleton.get_bone_children(head):
		var bone_name := String(skeleton.get_bone_name(child)).to_lower()
		if bone_name.contains("eye") and skeleton.get_bone_global_rest(child).origin.y > head_y:
			found.append(child)
	return found


## The mean height (metres, from the skeleton's origin) of [param head]'s [method eye_bones]; NAN
## when it has none.
static func _eye_bones_height(skeleton: Skeleton3D, head: int, scale: float) -> float:
	var eyes := eye_bones(skeleton, head)
	if eyes.is_empty():
		return NAN
	var total := 0.0
	for eye in eyes:
		total += skeleton.get_bone_global_rest(eye).origin.y
	return total / eyes.size() * scale
