class_name UltraBoneGuesser
extends RefCounted
## Guesses which of a skeleton's bones are Godot's humanoid ones ([SkeletonProfileHumanoid]) from
## their names, and the hierarchy where names leave it open; makes the [BoneMap] the animators
## take ([member UltraPlayerModel.bone_map]).
##
## Recognised: the profile's own names ([code]LeftUpperArm[/code]), Mixamo with [code]:[/code] or
## [code]_[/code] ([code]mixamorig:LeftForeArm[/code] in the file, [code]mixamorig_LeftForeArm
## [/code] once imported: Godot's bone names cannot hold a colon), Blender and Rigify
## ([code]DEF-upper_arm.L[/code], [code]forearm.L[/code]), VRM ([code]J_Bip_L_UpperArm[/code])
## and Unreal's mannequin ([code]upperarm_l[/code], [code]calf_l[/code], [code]spine_01[/code]).
## A name is read as a
## prefix (namespace, [code]mixamorig[/code], [code]DEF-[/code], [code]J_Bip_[/code]), a side
## ([code]Left[/code], [code]L_[/code], [code].L[/code], [code]_l[/code]), a body part and an
## index ([code]Spine2[/code], [code]spine.003[/code], [code]spine_01[/code]); the spine is the
## chain of centre spine bones in index order (or hierarchy order when parents are given): a rig
## without a hips or neck or head name (Rigify's [code]DEF-spine.006[/code]) takes them from its
## ends, and the bone the arms hang from is the upper chest.
## [codeblock]
## var result := UltraBoneGuesser.guess(skeleton)
## if result.missing.is_empty():
##     model.bone_map = result.to_bone_map()
## for line in result.describe():
##     print(line)
## [/codeblock]

## The bones the six animators need (torso, head, two arms, two legs).
const REQUIRED: Array[StringName] = [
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
## Bones the guesser maps when the rig has them (shoulders, toes), not needed by the animators.
const OPTIONAL: Array[StringName] = [&"LeftShoulder", &"RightShoulder", &"LeftToes", &"RightToes"]
## The three-bone chains the limb IK solves: each bone must be the parent of the next.
const LIMBS: Array = [
	[&"LeftUpperArm", &"LeftLowerArm", &"LeftHand"],
	[&"RightUpperArm", &"RightLowerArm", &"RightHand"],
	[&"LeftUpperLeg", &"LeftLowerLeg", &"LeftFoot"],
	[&"RightUpperLeg", &"RightLowerLeg", &"RightFoot"],
]

# Body part (normalised name) → [role, rank]; the rank orders synonyms (0 first).
const _PARTS := {
	"hips": ["Hips", 0],
	"hip": ["Hips", 1],
	"pelvis": ["Hips", 1],
	"spine": ["spine", 0],
	"chest": ["spine", 1],
	"upperchest": ["spine", 2],
	"neck": ["Neck", 0],
	"head": ["Head", 0],
	"shoulder": ["Shoulder", 0],
	"clavicle": ["Shoulder", 0],
	"collar": ["Shoulder", 1],
	"collarbone": ["Shoulder", 1],
	"upperarm": ["UpperArm", 0],
	"uparm": ["UpperArm", 1],
	"arm": ["UpperArm", 2],
	"lowerarm": ["LowerArm", 0],
	"forearm": ["LowerArm", 0],
	"hand": ["Hand", 0],
	"wrist": ["Hand", 1],
	"upperleg": ["UpperLeg", 0],
	"upleg": ["UpperLeg", 0],
	"thigh": ["UpperLeg", 0],
	"lowerleg": ["LowerLeg", 0],
	"shin": ["LowerLeg", 0],
	"calf": ["LowerLeg", 0],
	"leg": ["LowerLeg", 2],
	"foot": ["Foot", 0],
	"ankle": ["Foot", 1],
	"toes": ["Toes", 0],
	"toe": ["Toes", 0],
	"toebase": ["Toes", 0],
	"ball": ["Toes", 1],
}
# Prefixes of bones that are not deforming body bones of a rig that has deforming ones.
const _HELPER_PREFIXES := ["ORG-", "MCH-", "CTRL-", "VIS-", "WGT-", "IK-", "FK-"]
# Prefixes of bones that are never body bones (VRM's adjusters and secondary bones).
const _SKIPPED_PREFIXES := ["J_Adj_", "J_Sec_", "J_Opt_"]


## What [method guess] found.
class Result:
	extends RefCounted
	## Profile bone name → the skeleton's bone name, for every bone guessed.
	var bones: Dictionary[StringName, StringName] = {}
	## The [constant REQUIRED] bones not found (empty: the animators have every bone).
	var missing := PackedStringArray()
	## The [constant OPTIONAL] bones not found.
	var missing_optional := PackedStringArray()
	## What stands in the way besides missing bones (a limb whose bones are not parented in a
	## row, which the IK cannot solve), one sentence each.
	var problems := PackedStringArray()
	## Where two bones could be one part and one was taken, one sentence each (worth a look).
	var choices := PackedStringArray()
	## The naming convention recognised: "Godot humanoid", "Mixamo", "Rigify", "VRM", "Unreal",
	## "Blender" or "other" (most of the bones guessed are named so).
	var convention := "other"

	## Whether every required bone was found and no limb is broken.
	func is_complete() -> bool:
		return missing.is_empty() and problems.is_empty()

	## A [BoneMap] with a [SkeletonProfileHumanoid] profile naming every bone guessed.
	func to_bone_map() -> BoneMap:
		var bone_map := BoneMap.new()
		bone_map.profile = SkeletonProfileHumanoid.new()
		for profile_name: StringName in bones:
			bone_map.set_skeleton_bone_name(profile_name, bones[profile_name])
		return bone_map

	## The guess as lines to show: the convention, each bone guessed, what is missing, problems
	## and choices.
	func describe() -> PackedStringArray:
		var lines := PackedStringArray(["convention: %s" % convention])
		for profile_name: StringName in REQUIRED + OPTIONAL:
			if bones.has(profile_name):
				lines.append("guessed: %s ← %s" % [profile_name, bones[profile_name]])
		if not missing.is_empty():
			lines.append("missing (required): %s" % ", ".join(missing))
		if not missing_optional.is_empty():
			lines.append("missing (optional): %s" % ", ".join(missing_optional))
		for problem in problems:
			lines.append("problem: %s" % problem)
		for choice in choices:
			lines.append("choice: %s" % choice)
		return lines


# One bone read as prefix class, side, part and index.
class _Reading:
	extends RefCounted
	var bone := -1
	var name := ""
	var side := ""
	var role := ""
	var rank := 0
	var index := 0
	var helper := 1
	var depth := 0


## Guesses [param skeleton]'s humanoid bones from its bone names and hierarchy.
static func guess(skeleton: Skeleton3D) -> Result:
	var names := PackedStringArray()
	var parents := PackedInt32Array()
	for bone in skeleton.get_bone_count():
		names.append(skeleton.get_bone_name(bone))
		parents.append(skeleton.get_bone_parent(bone))
	return guess_names(names, parents)


## Guesses the humanoid bones from [param names] (by bone index) and, when given, each bone's
## parent index in [param parents] (−1 for a root; empty: names only).
static func guess_names(
	names: PackedStringArray, parents: PackedInt32Array = PackedInt32Array()
) -> Result:
	var result := Result.new()
	var has_parents := parents.size() == names.size()
	var readings: Array[_Reading] = []
	for bone in names.size():
		var reading := _read(names[bone])
		if reading == null:
			continue
		reading.bone = bone
		reading.depth = _depth(parents, bone) if has_parents else 0
		readings.append(reading)
	_guess_limbs(readings, result)
	_guess_centre(readings, result, parents if has_parents else PackedInt32Array(), names)
	for profile_name in REQUIRED:
		if not result.bones.has(profile_name):
			result.missing.append(profile_name)
	for profile_name in OPTIONAL:
		if not result.bones.has(profile_name):
			result.missing_optional.append(profile_name)
	if has_parents:
		_check_limbs(result, names, parents)
	result.convention = _convention(result)
	return result


# The sided parts: for each side and part the best candidate.
static func _guess_limbs(readings: Array[_Reading], result: Result) -> void:
	for side: String in ["Left", "Right"]:
		var has_upper_leg := false
		for reading in readings:
			if reading.side == side and reading.role == "UpperLeg" and reading.rank < 2:
				has_upper_leg = true
		for role: String in (
			["Shoulder", "UpperArm", "LowerArm", "Hand"] + ["UpperLeg", "LowerLeg", "Foot", "Toes"]
		):
			var candidates: Array[_Reading] = []
			for reading in readings:
				var reading_role := reading.role
				# Mixamo's "Leg" is the lower leg under its "UpLeg"; alone, it is the upper leg.
				if reading.rank == 2 and reading_role == "LowerLeg" and not has_upper_leg:
					reading_role = "UpperLeg"
				if reading.side == side and reading_role == role:
					candidates.append(reading)
			var best := _best(candidates, side + role, result)
			if best != null:
				result.bones[StringName(side + role)] = StringName(best.name)


# The centre parts: hips, the spine chain, neck and head.
static func _guess_centre(
	readings: Array[_Reading], result: Result, parents: PackedInt32Array, names: PackedStringArray
) -> void:
	var hips_candidates: Array[_Reading] = []
	var neck_candidates: Array[_Reading] = []
	var head_candidates: Array[_Reading] = []
	var chain: Array[_Reading] = []
	for reading in readings:
		if not reading.side.is_empty():
			continue
		match reading.role:
			"spine":
				chain.append(reading)
			"Hips":
				hips_candidates.append(reading)
			"Neck":
				neck_candidates.append(reading)
			"Head":
				head_candidates.append(reading)
	var hips := _best(hips_candidates, "Hips", result)
	var neck := _best(neck_candidates, "Neck", result)
	var head := _best(head_candidates, "Head", result)
	chain = _best_class(chain)
	if parents.is_empty():
		chain.sort_custom(
			func(a: _Reading, b: _Reading) -> bool:
				return a.rank < b.rank or (a.rank == b.rank and a.index < b.index)
		)
	else:
		chain.sort_custom(func(a: _Reading, b: _Reading) -> bool: return a.depth < b.depth)
	# Rigify names its hips, neck and head "spine" too (DEF-spine … DEF-spine.006).
	if hips == null and not chain.is_empty():
		hips = chain.pop_front() as _Reading
	if head == null and neck == null and chain.size() > 1:
		head = chain.pop_back() as _Reading
	# The arms hang from the upper chest: bones of the chain above it belong to the neck.
	var attach := -1
	if not parents.is_empty():
		for arm: StringName in [&"LeftShoulder", &"LeftUpperArm", &"RightShoulder"]:
			if result.bones.has(arm) and attach < 0:
				var parent := parents[names.find(result.bones[arm])]
				for i in chain.size():
					if chain[i].bone == parent:
						attach = i
	var torso_count := chain.size()
	if attach >= 0:
		torso_count = attach + 1
	elif neck == null and chain.size() > 3:
		torso_count = 3
	if neck == null and torso_count < chain.size():
		neck = chain[torso_count]
	chain.resize(torso_count)
	if hips != null:
		result.bones[&"Hips"] = StringName(hips.name)
	if neck != null:
		result.bones[&"Neck"] = StringName(neck.name)
	if head != null:
		result.bones[&"Head"] = StringName(head.name)
	var count := chain.size()
	if count >= 1:
		result.bones[&"Spine"] = StringName(chain[0].name)
	if count == 2:
		result.bones[&"Chest"] = StringName(chain[1].name)
	if count >= 3:
		result.bones[&"Chest"] = StringName(chain[(count - 1) / 2].name)
		result.bones[&"UpperChest"] = StringName(chain[count - 1].name)


# The candidate to take for one part: deforming bones first, then the lowest index, then the
# first synonym; a tie is a choice, reported.
static func _best(candidates: Array[_Reading], part: String, result: Result) -> _Reading:
	var best: _Reading = null
	var tied: _Reading = null
	for reading in _best_class(candidates):
		if best == null or _before(reading, best):
			best = reading
			tied = null
		elif not _before(best, reading):
			tied = reading
	if tied != null:
		result.choices.append(
			"%s: both %s and %s could be it; took %s" % [part, best.name, tied.name, best.name]
		)
	return best


static func _before(a: _Reading, b: _Reading) -> bool:
	if a.index != b.index:
		return a.index < b.index
	return a.rank < b.rank


# The candidates of the most deforming prefix class present (DEF- before plain before ORG-, …).
static func _best_class(candidates: Array[_Reading]) -> Array[_Reading]:
	var lowest := 99
	for reading in candidates:
		lowest = mini(lowest, reading.helper)
	var kept: Array[_Reading] = []
	for reading in candidates:
		if reading.helper == lowest:
			kept.append(reading)
	return kept


# Reads one bone name; null for a name that is no body part.
static func _read(bone_name: String) -> _Reading:
	var reading := _Reading.new()
	reading.name = bone_name
	var rest := bone_name.get_slice(":", bone_name.get_slice_count(":") - 1)
	for prefix: String in _SKIPPED_PREFIXES:
		if rest.begins_with(prefix):
			return null
	var mixamo := RegEx.create_from_string("^mixamorig\\d*_")
	rest = mixamo.sub(rest, "")
	if rest.begins_with("DEF-"):
		reading.helper = 0
		rest = rest.substr(4)
	for prefix: String in _HELPER_PREFIXES:
		if rest.begins_with(prefix):
			reading.helper = 2
			rest = rest.substr(prefix.length())
	if rest.begins_with("J_Bip_"):
		rest = rest.substr(6)
	var side := RegEx.create_from_string("^(?:(Left|Right)|(left|right)[_. ]|([LRC])_)")
	var found := side.search(rest)
	if found != null:
		var word := found.get_string(1) + found.get_string(2) + found.get_string(3)
		reading.side = _side(word)
		rest = rest.substr(found.get_end())
	var index := RegEx.create_from_string("[._ ]?(\\d+)$")
	found = index.search(rest)
	if found != null:
		reading.index = found.get_string(1).to_int()
		rest = rest.substr(0, found.get_start())
	if reading.side.is_empty():
		var suffix := RegEx.create_from_string("[._ -](L|R|l|r|Left|Right|left|right)$")
		found = suffix.search(rest)
		if found != null:
			reading.side = _side(found.get_string(1))
			rest = rest.substr(0, found.get_start())
			found = index.search(rest)
			if found != null and reading.index == 0:
				reading.index = found.get_string(1).to_int()
				rest = rest.substr(0, found.get_start())
	var key := rest.to_lower().replace("_", "").replace(".", "").replace(" ", "").replace("-", "")
	if not _PARTS.has(key):
		return null
	reading.role = _PARTS[key][0]
	reading.rank = _PARTS[key][1]
	var centre := reading.role in ["Hips", "spine", "Neck", "Head"]
	if centre != reading.side.is_empty():
		# A sided spine or an unsided hand (Rigify's DEF-pelvis.L, a prop's "hand") is not one.
		return null
	return reading


static func _side(word: String) -> String:
	match word.to_lower():
		"left", "l":
			return "Left"
		"right", "r":
			return "Right"
	return ""


static func _depth(parents: PackedInt32Array, bone: int) -> int:
	var depth := 0
	var at := parents[bone]
	while at >= 0 and at < parents.size() and depth < parents.size():
		depth += 1
		at = parents[at]
	return depth


# Every limb must be parented in a row (the IK turns the upper bone and expects the lower on it).
static func _check_limbs(
	result: Result, names: PackedStringArray, parents: PackedInt32Array
) -> void:
	for limb: Array in LIMBS:
		for i in 2:
			var upper: StringName = limb[i]
			var lower: StringName = limb[i + 1]
			if not result.bones.has(upper) or not result.bones.has(lower):
				continue
			var parent := parents[names.find(result.bones[lower])]
			if parent != names.find(result.bones[upper]):
				(
					result
					. problems
					. append(
						(
							(
								"%s (%s) is not a child of %s (%s) but of %s: the limb IK needs the three"
								+ " bones parented in a row"
							)
							% [
								lower,
								result.bones[lower],
								upper,
								result.bones[upper],
								names[parent] if parent >= 0 else "nothing",
							]
						)
					)
				)


static func _convention(result: Result) -> String:
	var counts := {
		"Godot humanoid": 0, "Mixamo": 0, "Rigify": 0, "VRM": 0, "Unreal": 0, "Blender": 0
	}
	for profile_name: StringName in result.bones:
		var bone_name := String(result.bones[profile_name])
		if bone_name == String(profile_name):
			counts["Godot humanoid"] += 1
		elif bone_name.begins_with("mixamorig"):
			counts["Mixamo"] += 1
		elif bone_name.begins_with("DEF-"):
			counts["Rigify"] += 1
		elif bone_name.begins_with("J_Bip_"):
			counts["VRM"] += 1
		elif bone_name.ends_with(".L") or bone_name.ends_with(".R"):
			counts["Blender"] += 1
		elif (
			bone_name == bone_name.to_lower()
			and (bone_name.ends_with("_l") or bone_name.ends_with("_r") or bone_name.contains("_0"))
		):
			counts["Unreal"] += 1
	var best := "other"
	for convention: String in counts:
		if counts[convention] * 2 > result.bones.size() and counts[convention] > 0:
			best = convention
	return best
