@tool
extends UltraState
## One of tutorial 07's four demo states: it holds a body pose and writes it to the entity's
## animation channels every physics frame, damped, so the mannequin blends from the last pose.
##
## The state has no logic of its own: what matters in this tutorial is its child
## [UltraCollidersHelper], whose collider set the state enables on enter and disables on exit.
## [codeblock]
## Crouched (this script)
## └── Colliders (UltraCollidersHelper)   collider_set = colliders/crouched.tres
## [/codeblock]
## Positions are body-local (x right, y up, −z forward; the sole of a foot is 0.08 m below its
## target, the ankle).

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")

@export_group("Core")
## Core (pelvis) offset up, in metres (negative: lower).
@export_range(-1.0, 0.5, 0.01, "suffix:m") var core_y_offset := 0.0
## Core offset backwards, in metres.
@export_range(-1.0, 1.0, 0.01, "suffix:m") var core_z_offset := 0.0
## Core tilt (negative: bend forward).
@export_range(-90.0, 90.0, 0.5, "radians_as_degrees") var core_tilt := 0.0
## Spine curl (negative: curl forward).
@export_range(-90.0, 90.0, 0.5, "radians_as_degrees") var spine_curl := 0.0

@export_group("Limbs")
## Left foot's ankle, body-local.
@export var left_foot := Vector3(-0.1, 0.08, 0.0)
## Right foot's ankle, body-local.
@export var right_foot := Vector3(0.1, 0.08, 0.0)
## Left hand, body-local.
@export var left_hand := Vector3(-0.25, 0.95, 0.0)
## Right hand, body-local.
@export var right_hand := Vector3(0.25, 0.95, 0.0)
@export_group("")

## How fast the body blends into this pose (halvings per second, as UltraDamping).
@export_range(0.0, 40.0, 0.5, "or_greater", "suffix:1/s") var smoothness := 8.0


func _component_physics_process(delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null:
		return
	var c := UltraAnimationChannels.for_node(player)
	var body := player.body_transform
	var w := UltraDamping.weight(delta, smoothness)
	c.core_y_offset = lerpf(c.core_y_offset, core_y_offset, w)
	c.core_z_offset = lerpf(c.core_z_offset, core_z_offset, w)
	c.core_tilt = lerp_angle(c.core_tilt, core_tilt, w)
	c.spine_curl = lerp_angle(c.spine_curl, spine_curl, w)
	c.left_foot_position = c.left_foot_position.lerp(body * left_foot, w)
	c.right_foot_position = c.right_foot_position.lerp(body * right_foot, w)
	c.left_hand_position = c.left_hand_position.lerp(body * left_hand, w)
	c.right_hand_position = c.right_hand_position.lerp(body * right_hand, w)
	# Written by hand rather than by an animator helper: say so, and the model applies them.
	c.updated.emit()
