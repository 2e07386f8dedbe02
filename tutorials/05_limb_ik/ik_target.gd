@tool
extends Node3D
## A draggable IK target: move this node (in the editor with the move gizmo, or while the game
## runs) and the limb it is given reaches for it.
##
## Setting [member limb] makes this node the limb's [member UltraLimbAnimator.target_node]; the
## limb animator reads the node's global position at every skeleton update, in the editor too
## (both scripts are [code]@tool[/code]), so the arm follows the gizmo live. The orange sphere is
## an internal child made here (not saved with the scene).

## The limb that reaches for this node.
@export var limb: UltraLimbAnimator:
	set(value):
		limb = value
		_attach()
		update_configuration_warnings()
## Radius of the orange sphere (metres).
@export_range(0.005, 0.2, 0.005, "suffix:m") var radius := 0.035:
	set(value):
		radius = value
		if _sphere != null:
			(_sphere.mesh as SphereMesh).radius = value
			(_sphere.mesh as SphereMesh).height = value * 2.0

var _sphere: MeshInstance3D


func _ready() -> void:
	var mesh := SphereMesh.new()
	mesh.radius = radius
	mesh.height = radius * 2.0
	var material := StandardMaterial3D.new()
	material.albedo_color = Color(1.0, 0.6, 0.1)
	material.shading_mode = BaseMaterial3D.SHADING_MODE_UNSHADED
	material.no_depth_test = true
	mesh.material = material
	_sphere = MeshInstance3D.new()
	_sphere.mesh = mesh
	add_child(_sphere, false, INTERNAL_MODE_BACK)
	_attach()


func _attach() -> void:
	if limb != null and is_inside_tree() and limb.target_node != self:
		limb.target_node = self


func _get_configuration_warnings() -> PackedStringArray:
	if limb == null:
		return PackedStringArray(["Set Limb to the UltraLimbAnimator that reaches for this node."])
	return PackedStringArray()
