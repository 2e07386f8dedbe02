extends ProjectTest
## UltraBoneGuesser on the bone lists of each convention it knows (written here as fixtures:
## name and parent, in bone order), the failures it reports, and the BoneMap it makes.

const MANNEQUIN := preload("res://scenes/mannequin/mannequin.tscn")

## What the Rigify fixture's required bones are.
const RIGIFY_EXPECTED := [
	"DEF-spine",
	"DEF-spine.001",
	"DEF-spine.002",
	"DEF-spine.003",
	"DEF-spine.004",
	"DEF-spine.006",
	"DEF-upper_arm.L",
	"DEF-forearm.L",
	"DEF-hand.L",
	"DEF-upper_arm.R",
	"DEF-forearm.R",
	"DEF-hand.R",
	"DEF-thigh.L",
	"DEF-shin.L",
	"DEF-foot.L",
	"DEF-thigh.R",
	"DEF-shin.R",
	"DEF-foot.R",
]

## The expected guess of every required bone, in UltraBoneGuesser.REQUIRED's order.
const PROFILE_ORDER: Array[StringName] = [
	&"Hips",
	&"Spine",
	&"Chest",
	&"UpperChest",
	&"Neck",
	&"Head",
	&"LeftUpperArm",
	&"LeftLowerArm",
	&"LeftHand",
	&"RightUpperArm",
	&"RightLowerArm",
	&"RightHand",
	&"LeftUpperLeg",
	&"LeftLowerLeg",
	&"LeftFoot",
	&"RightUpperLeg",
	&"RightLowerLeg",
	&"RightFoot",
]


## A rig's bones as [name, parent name] pairs ("" for a root), mirrored for the right side:
## every "{s}" is the side word as [param left] / [param right] spell it.
func _rig(pairs: Array, left: String, right: String) -> Array:
	var bones: Array = []
	for pair: Array in pairs:
		var bone_name: String = pair[0]
		var parent: String = pair[1]
		if bone_name.contains("{s}"):
			for side: String in [left, right]:
				bones.append([bone_name.format({"s": side}), parent.format({"s": side})])
		else:
			bones.append([bone_name, parent])
	return bones


func _names(bones: Array) -> PackedStringArray:
	var names := PackedStringArray()
	for bone: Array in bones:
		names.append(bone[0] as String)
	return names


func _parents(bones: Array) -> PackedInt32Array:
	var names := _names(bones)
	var parents := PackedInt32Array()
	for bone: Array in bones:
		parents.append(names.find(bone[1] as String))
	return parents


func _guess(bones: Array, with_parents: bool = true) -> UltraBoneGuesser.Result:
	return UltraBoneGuesser.guess_names(
		_names(bones), _parents(bones) if with_parents else PackedInt32Array()
	)


## Asserts the guess names [param expected] (skeleton names in PROFILE_ORDER's order).
func _assert_guess(result: UltraBoneGuesser.Result, expected: Array, text: String) -> void:
	for i in PROFILE_ORDER.size():
		assert_eq(
			result.bones.get(PROFILE_ORDER[i], &""),
			StringName(expected[i] as String),
			"%s: %s" % [text, PROFILE_ORDER[i]]
		)
	assert_eq(Array(result.missing), [], text + ": nothing required is missing")


func _mixamo(separator: String) -> Array:
	var pairs := [
		["Hips", ""],
		["Spine", "Hips"],
		["Spine1", "Spine"],
		["Spine2", "Spine1"],
		["Neck", "Spine2"],
		["Head", "Neck"],
		["HeadTop_End", "Head"],
		["{s}Shoulder", "Spine2"],
		["{s}Arm", "{s}Shoulder"],
		["{s}ForeArm", "{s}Arm"],
		["{s}Hand", "{s}ForeArm"],
		["{s}HandIndex1", "{s}Hand"],
		["{s}HandThumb1", "{s}Hand"],
		["{s}UpLeg", "Hips"],
		["{s}Leg", "{s}UpLeg"],
		["{s}Foot", "{s}Leg"],
		["{s}ToeBase", "{s}Foot"],
		["{s}Toe_End", "{s}ToeBase"],
	]
	var bones := _rig(pairs, "Left", "Right")
	for bone: Array in bones:
		bone[0] = "mixamorig" + separator + (bone[0] as String)
		if not (bone[1] as String).is_empty():
			bone[1] = "mixamorig" + separator + (bone[1] as String)
	return bones


func _mixamo_expected(prefix: String) -> Array:
	var expected := []
	for bone_name: String in [
		"Hips",
		"Spine",
		"Spine1",
		"Spine2",
		"Neck",
		"Head",
		"LeftArm",
		"LeftForeArm",
		"LeftHand",
		"RightArm",
		"RightForeArm",
		"RightHand",
		"LeftUpLeg",
		"LeftLeg",
		"LeftFoot",
		"RightUpLeg",
		"RightLeg",
		"RightFoot",
	]:
		expected.append(prefix + bone_name)
	return expected


func _rigify() -> Array:
	return _rig(
		[
			["root", ""],
			["DEF-spine", "root"],
			["DEF-spine.001", "DEF-spine"],
			["DEF-spine.002", "DEF-spine.001"],
			["DEF-spine.003", "DEF-spine.002"],
			["DEF-spine.004", "DEF-spine.003"],
			["DEF-spine.005", "DEF-spine.004"],
			["DEF-spine.006", "DEF-spine.005"],
			["DEF-pelvis.{s}", "DEF-spine"],
			["DEF-breast.{s}", "DEF-spine.003"],
			["DEF-shoulder.{s}", "DEF-spine.003"],
			["DEF-upper_arm.{s}", "DEF-shoulder.{s}"],
			["DEF-upper_arm.{s}.001", "DEF-upper_arm.{s}"],
			["DEF-forearm.{s}", "DEF-upper_arm.{s}.001"],
			["DEF-forearm.{s}.001", "DEF-forearm.{s}"],
			["DEF-hand.{s}", "DEF-forearm.{s}.001"],
			["DEF-thigh.{s}", "DEF-spine"],
			["DEF-thigh.{s}.001", "DEF-thigh.{s}"],
			["DEF-shin.{s}", "DEF-thigh.{s}.001"],
			["DEF-shin.{s}.001", "DEF-shin.{s}"],
			["DEF-foot.{s}", "DEF-shin.{s}.001"],
			["DEF-toe.{s}", "DEF-foot.{s}"],
			["ORG-spine", "root"],
			["ORG-upper_arm.{s}", "ORG-spine"],
			["ORG-hand.{s}", "ORG-upper_arm.{s}"],
			["MCH-forearm_ik.{s}", "root"],
		],
		"L",
		"R"
	)


func test_mixamo_with_a_colon_is_guessed_shoulders_and_toes_included() -> void:
	var result := _guess(_mixamo(":"))
	_assert_guess(result, _mixamo_expected("mixamorig:"), "Mixamo :")
	assert_eq(result.bones[&"LeftShoulder"], &"mixamorig:LeftShoulder")
	assert_eq(result.bones[&"RightToes"], &"mixamorig:RightToeBase")
	assert_eq(result.convention, "Mixamo")
	assert_true(result.is_complete(), "%s" % [result.problems])


func test_mixamo_with_an_underscore_is_guessed_from_the_names_alone() -> void:
	var result := _guess(_mixamo("_"), false)
	_assert_guess(result, _mixamo_expected("mixamorig_"), "Mixamo _")
	assert_eq(result.convention, "Mixamo")
	assert_eq(Array(result.missing_optional), [])


func test_rigify_takes_the_deforming_bones_and_its_spine_chain() -> void:
	var result := _guess(_rigify(), false)
	_assert_guess(result, RIGIFY_EXPECTED, "Rigify")
	assert_eq(result.bones[&"LeftShoulder"], &"DEF-shoulder.L")
	assert_eq(result.bones[&"LeftToes"], &"DEF-toe.L")
	assert_eq(result.convention, "Rigify")


func test_rigify_twist_segments_are_reported_as_breaking_the_limb_chain() -> void:
	var result := _guess(_rigify())
	_assert_guess(result, RIGIFY_EXPECTED, "Rigify with its hierarchy")
	assert_false(result.is_complete(), "a limb the IK cannot solve is a problem")
	assert_eq(result.problems.size(), 8, "two links in each of four limbs: %s" % [result.problems])
	var lines := "\n".join(result.describe())
	assert_string_contains(
		lines, "LeftLowerArm (DEF-forearm.L) is not a child of LeftUpperArm (DEF-upper_arm.L)"
	)
	assert_string_contains(lines, "but of DEF-upper_arm.L.001")
	# Control: the same bones parented in a row are no problem.
	var bones := _rigify()
	for bone: Array in bones:
		var child: String = bone[0]
		if child.begins_with("DEF-forearm.") and not child.ends_with(".001"):
			bone[1] = "DEF-upper_arm." + child.get_slice(".", 1)
		elif child.begins_with("DEF-hand."):
			bone[1] = "DEF-forearm." + child.get_slice(".", 1)
		elif child.begins_with("DEF-shin.") and not child.ends_with(".001"):
			bone[1] = "DEF-thigh." + child.get_slice(".", 1)
		elif child.begins_with("DEF-foot."):
			bone[1] = "DEF-shin." + child.get_slice(".", 1)
	assert_eq(Array(_guess(bones).problems), [])


func test_vrm_joints_are_guessed_and_its_helper_joints_ignored() -> void:
	var bones := _rig(
		[
			["Root", ""],
			["J_Bip_C_Hips", "Root"],
			["J_Bip_C_Spine", "J_Bip_C_Hips"],
			["J_Bip_C_Chest", "J_Bip_C_Spine"],
			["J_Bip_C_UpperChest", "J_Bip_C_Chest"],
			["J_Bip_C_Neck", "J_Bip_C_UpperChest"],
			["J_Bip_C_Head", "J_Bip_C_Neck"],
			["J_Adj_{s}_FaceEye", "J_Bip_C_Head"],
			["J_Sec_Hair1_01", "J_Bip_C_Head"],
			["J_Bip_{s}_Shoulder", "J_Bip_C_UpperChest"],
			["J_Bip_{s}_UpperArm", "J_Bip_{s}_Shoulder"],
			["J_Bip_{s}_LowerArm", "J_Bip_{s}_UpperArm"],
			["J_Bip_{s}_Hand", "J_Bip_{s}_LowerArm"],
			["J_Bip_{s}_Index1", "J_Bip_{s}_Hand"],
			["J_Bip_{s}_UpperLeg", "J_Bip_C_Hips"],
			["J_Bip_{s}_LowerLeg", "J_Bip_{s}_UpperLeg"],
			["J_Bip_{s}_Foot", "J_Bip_{s}_LowerLeg"],
			["J_Bip_{s}_ToeBase", "J_Bip_{s}_Foot"],
		],
		"L",
		"R"
	)
	var expected := []
	for part: String in [
		"C_Hips",
		"C_Spine",
		"C_Chest",
		"C_UpperChest",
		"C_Neck",
		"C_Head",
		"L_UpperArm",
		"L_LowerArm",
		"L_Hand",
		"R_UpperArm",
		"R_LowerArm",
		"R_Hand",
		"L_UpperLeg",
		"L_LowerLeg",
		"L_Foot",
		"R_UpperLeg",
		"R_LowerLeg",
		"R_Foot",
	]:
		expected.append("J_Bip_" + part)
	var result := _guess(bones)
	_assert_guess(result, expected, "VRM")
	assert_eq(result.bones[&"RightToes"], &"J_Bip_R_ToeBase")
	assert_eq(result.convention, "VRM")
	assert_true(result.is_complete(), "%s" % [result.problems])


func _unreal(spines: int) -> Array:
	var pairs := [["root", ""], ["pelvis", "root"]]
	for i in spines:
		pairs.append(["spine_%02d" % (i + 1), "pelvis" if i == 0 else "spine_%02d" % i])
	var top := "spine_%02d" % spines
	(
		pairs
		. append_array(
			[
				["clavicle_{s}", top],
				["upperarm_{s}", "clavicle_{s}"],
				["upperarm_twist_01_{s}", "upperarm_{s}"],
				["lowerarm_{s}", "upperarm_{s}"],
				["lowerarm_twist_01_{s}", "lowerarm_{s}"],
				["hand_{s}", "lowerarm_{s}"],
				["index_01_{s}", "hand_{s}"],
				["neck_01", top],
				["neck_02", "neck_01"],
				["head", "neck_02"],
				["thigh_{s}", "pelvis"],
				["thigh_twist_01_{s}", "thigh_{s}"],
				["calf_{s}", "thigh_{s}"],
				["calf_twist_01_{s}", "calf_{s}"],
				["foot_{s}", "calf_{s}"],
				["ball_{s}", "foot_{s}"],
				["ik_foot_root", "root"],
				["ik_foot_{s}", "ik_foot_root"],
				["ik_hand_root", "root"],
				["ik_hand_gun", "ik_hand_root"],
				["ik_hand_{s}", "ik_hand_gun"],
			]
		)
	)
	return _rig(pairs, "l", "r")


func _unreal_expected(spine: String, chest: String, upper_chest: String) -> Array:
	var expected := ["pelvis", spine, chest, upper_chest, "neck_01", "head"]
	for side: String in ["l", "r"]:
		for part: String in ["upperarm_", "lowerarm_", "hand_"]:
			expected.append(part + side)
	for side: String in ["l", "r"]:
		for part: String in ["thigh_", "calf_", "foot_"]:
			expected.append(part + side)
	return expected


func test_unreals_mannequin_is_guessed_past_its_twist_and_ik_bones() -> void:
	var result := _guess(_unreal(3))
	_assert_guess(result, _unreal_expected("spine_01", "spine_02", "spine_03"), "UE4")
	assert_eq(result.bones[&"LeftShoulder"], &"clavicle_l")
	assert_eq(result.bones[&"RightToes"], &"ball_r")
	assert_eq(result.convention, "Unreal")
	assert_true(result.is_complete(), "%s" % [result.problems])


func test_a_longer_spine_ends_at_the_bone_the_arms_hang_from() -> void:
	var result := _guess(_unreal(5))
	_assert_guess(result, _unreal_expected("spine_01", "spine_03", "spine_05"), "UE5")
	assert_true(result.is_complete(), "%s" % [result.problems])


func test_the_profiles_own_names_map_to_themselves_on_the_mannequin() -> void:
	var model := MANNEQUIN.instantiate() as UltraPlayerModel
	var result := UltraBoneGuesser.guess(model.skeleton)
	model.free()
	var expected := []
	for profile_name in PROFILE_ORDER:
		expected.append(String(profile_name))
	_assert_guess(result, expected, "the mannequin")
	assert_eq(result.convention, "Godot humanoid")
	assert_true(result.is_complete())
	assert_eq(
		Array(result.missing_optional),
		["LeftShoulder", "RightShoulder", "LeftToes", "RightToes"],
		"the mannequin has no shoulders or toes"
	)


func test_missing_required_bones_are_listed_by_name() -> void:
	# Mixamo's rig without its third spine bone and without the left hand.
	var bones: Array = []
	for bone: Array in _mixamo(":"):
		var bone_name: String = bone[0]
		if bone_name == "mixamorig:Spine2" or bone_name.begins_with("mixamorig:LeftHand"):
			continue
		if bone[1] == "mixamorig:Spine2":
			bone[1] = "mixamorig:Spine1"
		bones.append(bone)
	var result := _guess(bones)
	assert_eq(Array(result.missing), ["UpperChest", "LeftHand"])
	assert_eq(result.bones[&"Chest"], &"mixamorig:Spine1", "two spine bones: spine and chest")
	assert_false(result.is_complete())
	assert_has(Array(result.describe()), "missing (required): UpperChest, LeftHand")


func test_names_of_no_convention_leave_every_bone_missing() -> void:
	var names := PackedStringArray(["Bone", "Bone.001", "Bone.002", "Cube", "Armature"])
	var result := UltraBoneGuesser.guess_names(names)
	assert_eq(result.missing.size(), UltraBoneGuesser.REQUIRED.size())
	assert_eq(result.bones.size(), 0)
	assert_eq(result.convention, "other")
	assert_false(result.is_complete())


func test_two_bones_for_one_part_is_reported_as_a_choice() -> void:
	var bones := _mixamo(":")
	bones.append(["hand.L", "mixamorig:LeftForeArm"])
	var result := _guess(bones)
	assert_eq(result.bones[&"LeftHand"], &"mixamorig:LeftHand", "the first in bone order")
	assert_eq(result.choices.size(), 1, "%s" % [result.choices])
	assert_string_contains(result.choices[0], "LeftHand: both mixamorig:LeftHand and hand.L")
	assert_true(result.is_complete(), "a choice does not stop the player being made")
	assert_true(_guess(_mixamo(":")).choices.is_empty(), "control: one hand, no choice")


func test_the_guess_becomes_a_humanoid_bone_map() -> void:
	var result := _guess(_mixamo(":"))
	var bone_map := result.to_bone_map()
	assert_is(bone_map.profile, SkeletonProfileHumanoid)
	assert_eq(bone_map.get_skeleton_bone_name(&"LeftLowerArm"), &"mixamorig:LeftForeArm")
	assert_eq(bone_map.get_skeleton_bone_name(&"UpperChest"), &"mixamorig:Spine2")
	assert_eq(bone_map.find_profile_bone_name(&"mixamorig:RightUpLeg"), &"RightUpperLeg")
