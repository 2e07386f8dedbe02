extends SceneTree
## Builds [code]mannequin.tscn[/code]: a 1.8 m humanoid skeleton in T-pose, primitive meshes on
## every bone (left blue, right red, joints dark) and its procedural animators.
## [br]Run: [code]tools/godot.sh --headless --script res://scenes/mannequin/build_mannequin.gd
## [/code]. Forward is −Z (the nose and the feet point there), the model's left is −X.

const OUT_PATH := "res://scenes/mannequin/mannequin.tscn"
const PLAYER_MODEL := preload("res://scenes/mannequin/player_model.gd")

const LEFT_COLOUR := Color(0.25, 0.45, 0.95)
const RIGHT_COLOUR := Color(0.92, 0.3, 0.25)
const CENTRE_COLOUR := Color(0.82, 0.8, 0.74)
const JOINT_COLOUR := Color(0.16, 0.16, 0.18)
const NOSE_COLOUR := Color(1.0, 0.6, 0.1)

# Bone frames (skeleton space): +Y along the bone, −Z the side the next bone folds to.
const UPRIGHT := Basis()
const ARM_L := Basis(Vector3(0, 1, 0), Vector3(-1, 0, 0), Vector3(0, 0, 1))
const ARM_R := Basis(Vector3(0, -1, 0), Vector3(1, 0, 0), Vector3(0, 0, 1))
const LEG := Basis(Vector3(1, 0, 0), Vector3(0, -1, 0), Vector3(0, 0, -1))
const FOOT := Basis(Vector3(1, 0, 0), Vector3(0, 0, -1), Vector3(0, 1, 0))

var _materials: Dictionary[Color, StandardMaterial3D] = {}


## One bone: name, parent name, skeleton-space origin, frame, length and thickness of its mesh.
class BoneSpec:
	var name: String
	var parent: String
	var origin: Vector3
	var basis: Basis
	var length: float
	var radius: float

	func _init(
		p_name: String,
		p_parent: String,
		p_origin: Vector3,
		p_basis: Basis,
		p_len: float,
		p_r: float
	) -> void:
		name = p_name
		parent = p_parent
		origin = p_origin
		basis = p_basis
		length = p_len
		radius = p_r


func _init() -> void:
	var root := build()
	var packed := PackedScene.new()
	var error := packed.pack(root)
	if error == OK:
		error = ResourceSaver.save(packed, OUT_PATH)
	root.free()
	print("saved %s: %s" % [OUT_PATH, error_string(error)])
	quit(0 if error == OK else 1)


## The bones, parents before children.
static func bone_specs() -> Array[BoneSpec]:
	var specs: Array[BoneSpec] = [
		BoneSpec.new("Core", "", Vector3(0, 1.0, 0), UPRIGHT, 0.1, 0.0),
		BoneSpec.new("LowerSpine", "Core", Vector3(0, 1.1, 0), UPRIGHT, 0.14, 0.13),
		BoneSpec.new("MiddleSpine", "LowerSpine", Vector3(0, 1.24, 0), UPRIGHT, 0.14, 0.14),
		BoneSpec.new("UpperSpine", "MiddleSpine", Vector3(0, 1.38, 0), UPRIGHT, 0.14, 0.0),
		BoneSpec.new("Neck", "UpperSpine", Vector3(0, 1.52, 0), UPRIGHT, 0.1, 0.045),
		BoneSpec.new("Head", "Neck", Vector3(0, 1.62, 0), UPRIGHT, 0.2, 0.0),
	]
	for side: String in ["L", "R"]:
		var s := -1.0 if side == "L" else 1.0
		var arm := ARM_L if side == "L" else ARM_R
		(
			specs
			. append_array(
				[
					BoneSpec.new(
						"UpperArm." + side,
						"UpperSpine",
						Vector3(s * 0.19, 1.46, 0),
						arm,
						0.28,
						0.045
					),
					BoneSpec.new(
						"Forearm." + side,
						"UpperArm." + side,
						Vector3(s * 0.47, 1.46, 0),
						arm,
						0.26,
						0.038
					),
					BoneSpec.new(
						"Hand." + side,
						"Forearm." + side,
						Vector3(s * 0.73, 1.46, 0),
						arm,
						0.17,
						0.0
					),
					BoneSpec.new(
						"Thigh." + side, "Core", Vector3(s * 0.1, 0.95, 0), LEG, 0.45, 0.065
					),
					BoneSpec.new(
						"Shin." + side, "Thigh." + side, Vector3(s * 0.1, 0.5, 0), LEG, 0.42, 0.05
					),
					BoneSpec.new(
						"Foot." + side, "Shin." + side, Vector3(s * 0.1, 0.08, 0), FOOT, 0.2, 0.0
					),
				]
			)
		)
	return specs


## The mannequin's root (an [UltraPlayerModel]) with its skeleton, meshes and animators.
func build() -> Node3D:
	var root := Node3D.new()
	root.name = "Mannequin"
	root.set_script(PLAYER_MODEL)
	var skeleton := Skeleton3D.new()
	skeleton.name = "Skeleton3D"
	root.add_child(skeleton)
	var globals: Dictionary[String, Transform3D] = {}
	for spec in bone_specs():
		var bone := skeleton.add_bone(spec.name)
		var global := Transform3D(spec.basis, spec.origin)
		globals[spec.name] = global
		var rest := global
		if not spec.parent.is_empty():
			skeleton.set_bone_parent(bone, skeleton.find_bone(spec.parent))
			rest = globals[spec.parent].affine_inverse() * global
		skeleton.set_bone_rest(bone, rest)
	skeleton.reset_bone_poses()
	for spec in bone_specs():
		_add_geometry(skeleton, spec)
	_add_animators(root, skeleton)
	_set_owner(root, root)
	return root


func _add_animators(root: Node3D, skeleton: Skeleton3D) -> void:
	var torso := UltraTorsoAnimator.new()
	torso.name = "TorsoAnimator"
	skeleton.add_child(torso)
	var head := UltraHeadAnimator.new()
	head.name = "HeadAnimator"
	head.torso = torso
	skeleton.add_child(head)
	var limbs: Array[UltraLimbAnimator] = []
	var names := ["LeftArm", "RightArm", "LeftLeg", "RightLeg"]
	for i in 4:
		var limb := UltraLimbAnimator.new()
		limb.name = names[i]
		limb.limb = i as UltraLimbAnimator.Limb
		limb.torso = torso
		var s := -1.0 if i % 2 == 0 else 1.0
		if i < 2:
			limb.target_position = Vector3(s * 0.27, 0.96, -0.04)
			limb.bend_vector = Vector3(s * 0.3, 0.0, 1.0)
			limb.end_rotation_mode = UltraLimbIK.EndMode.LOCAL
		else:
			limb.target_position = Vector3(s * 0.1, 0.1, -0.02)
			limb.bend_vector = Vector3(0.0, 0.0, -1.0)
			limb.end_rotation_mode = UltraLimbIK.EndMode.GLOBAL
		skeleton.add_child(limb)
		limbs.append(limb)
	root.set("skeleton", skeleton)
	root.set("torso", torso)
	root.set("head", head)
	root.set("left_arm", limbs[0])
	root.set("right_arm", limbs[1])
	root.set("left_leg", limbs[2])
	root.set("right_leg", limbs[3])


func _add_geometry(skeleton: Skeleton3D, spec: BoneSpec) -> void:
	var attachment := BoneAttachment3D.new()
	attachment.name = spec.name.replace(".", "_")
	skeleton.add_child(attachment)
	attachment.bone_name = spec.name
	var colour := CENTRE_COLOUR
	if spec.name.ends_with(".L"):
		colour = LEFT_COLOUR
	elif spec.name.ends_with(".R"):
		colour = RIGHT_COLOUR
	var base := spec.name.get_slice(".", 0)
	match base:
		"Core":
			_add_box(attachment, "Pelvis", Vector3(0.3, 0.16, 0.18), Vector3(0, 0.0, 0), colour)
		"UpperSpine":
			_add_box(attachment, "Chest", Vector3(0.36, 0.2, 0.2), Vector3(0, 0.06, 0), colour)
		"Head":
			var sphere := SphereMesh.new()
			sphere.radius = 0.11
			sphere.height = 0.23
			_add_mesh(attachment, "Skull", sphere, Vector3(0, 0.08, 0), colour)
			_add_box(
				attachment, "Nose", Vector3(0.03, 0.04, 0.05), Vector3(0, 0.07, -0.11), NOSE_COLOUR
			)
			_add_box(
				attachment, "Eyes", Vector3(0.12, 0.025, 0.02), Vector3(0, 0.11, -0.1), JOINT_COLOUR
			)
		"Hand":
			_add_box(attachment, "Palm", Vector3(0.03, 0.16, 0.09), Vector3(0, 0.08, 0), colour)
		"Foot":
			_add_box(attachment, "Sole", Vector3(0.1, 0.24, 0.07), Vector3(0, 0.07, -0.045), colour)
		_:
			var capsule := CapsuleMesh.new()
			capsule.radius = spec.radius
			capsule.height = maxf(spec.length, 2.0 * spec.radius)
			_add_mesh(attachment, "Limb", capsule, Vector3(0, spec.length * 0.5, 0), colour)
	if base != "Core" and base != "Head":
		var joint := SphereMesh.new()
		joint.radius = 0.035 if spec.radius < 0.06 else 0.055
		joint.height = joint.radius * 2.0
		_add_mesh(attachment, "Joint", joint, Vector3.ZERO, JOINT_COLOUR)


func _add_box(parent: Node3D, node_name: String, size: Vector3, at: Vector3, colour: Color) -> void:
	var box := BoxMesh.new()
	box.size = size
	_add_mesh(parent, node_name, box, at, colour)


func _add_mesh(parent: Node3D, node_name: String, mesh: Mesh, at: Vector3, colour: Color) -> void:
	var instance := MeshInstance3D.new()
	instance.name = node_name
	instance.mesh = mesh
	instance.position = at
	instance.material_override = _material(colour)
	parent.add_child(instance)


func _material(colour: Color) -> StandardMaterial3D:
	if not _materials.has(colour):
		var material := StandardMaterial3D.new()
		material.albedo_color = colour
		material.roughness = 0.8
		_materials[colour] = material
	return _materials[colour]


static func _set_owner(node: Node, owner_node: Node) -> void:
	for child in node.get_children():
		child.owner = owner_node
		_set_owner(child, owner_node)
