extends RefCounted
## What the suites of the player maker share (tests/player/test_make_player.gd,
## tests/editor/test_player_maker_menu.gd): a character scene as one arrives (the mannequin's
## skeleton and meshes under Mixamo's bone names, no animators, no model script) and the check
## that a written player walks.
## [codeblock]
## const MadePlayer := preload("res://tests/framework/made_player.gd")
## MadePlayer.save_mixamo_character("user://runner.tscn")
## var moved := await MadePlayer.walk_forward(self, player)
## [/codeblock]

const MANNEQUIN := "res://scenes/mannequin/mannequin.tscn"
## The mannequin's bones under Mixamo's names, in bone order.
const MIXAMO_NAMES: Array[String] = [
	"mixamorig_Hips",
	"mixamorig_Spine",
	"mixamorig_Spine1",
	"mixamorig_Spine2",
	"mixamorig_Neck",
	"mixamorig_Head",
	"mixamorig_LeftArm",
	"mixamorig_LeftForeArm",
	"mixamorig_LeftHand",
	"mixamorig_LeftUpLeg",
	"mixamorig_LeftLeg",
	"mixamorig_LeftFoot",
	"mixamorig_RightArm",
	"mixamorig_RightForeArm",
	"mixamorig_RightHand",
	"mixamorig_RightUpLeg",
	"mixamorig_RightLeg",
	"mixamorig_RightFoot",
]


## Saves at [param path] a copy of the mannequin's skeleton and meshes, bones renamed to
## Mixamo's (those in [param dropped] renamed past recognition), as a plain scene: what an
## imported character is. Returns the save's error.
static func save_mixamo_character(path: String, dropped: Array[String] = []) -> Error:
	var mannequin := (load(MANNEQUIN) as PackedScene).instantiate() as Node3D
	var original := mannequin.get_node("Skeleton3D") as Skeleton3D
	var character := Node3D.new()
	character.name = "Runner"
	var skeleton := Skeleton3D.new()
	skeleton.name = "Skeleton3D"
	character.add_child(skeleton)
	for bone in original.get_bone_count():
		var bone_name := MIXAMO_NAMES[bone]
		skeleton.add_bone(bone_name + "_Stump" if bone_name in dropped else bone_name)
		skeleton.set_bone_parent(bone, original.get_bone_parent(bone))
		skeleton.set_bone_rest(bone, original.get_bone_rest(bone))
	skeleton.reset_bone_poses()
	for child in original.get_children():
		var attachment := child as BoneAttachment3D
		if attachment == null:
			continue
		var copy := BoneAttachment3D.new()
		copy.name = attachment.name
		skeleton.add_child(copy)
		copy.bone_name = skeleton.get_bone_name(attachment.bone_idx)
		for part in attachment.get_children():
			var mesh := part as MeshInstance3D
			if mesh != null:
				var mesh_copy := MeshInstance3D.new()
				mesh_copy.name = mesh.name
				mesh_copy.mesh = mesh.mesh
				mesh_copy.material_override = mesh.material_override
				mesh_copy.transform = mesh.transform
				copy.add_child(mesh_copy)
	mannequin.free()
	_own(character, character)
	var packed := PackedScene.new()
	var error := packed.pack(character)
	character.free()
	return error if error != OK else ResourceSaver.save(packed, path)


## Lets [param player] (in [param test]'s tree, on a floor) settle, holds forward for
## [param frames] physics frames and returns how far it moved on the ground plane, metres.
static func walk_forward(test: ProjectTest, player: Node3D, frames: int = 120) -> float:
	await test.step_physics(10)
	var start := player.global_position
	test.hold(&"move_forward")
	await test.step_physics(frames)
	test.release(&"move_forward")
	return Vector2(player.global_position.x - start.x, player.global_position.z - start.z).length()


static func _own(node: Node, owner_node: Node) -> void:
	for child in node.get_children():
		child.owner = owner_node
		_own(child, owner_node)
