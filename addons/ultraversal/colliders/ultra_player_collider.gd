@tool
class_name UltraPlayerCollider
extends Resource
## One collision shape of the player that follows a body part [2.3.3]: a sphere on the head, a
## capsule on the torso …
##
## The shape's transform relative to the body is
## [code]slot_transform * Transform3D(Basis.from_euler(rotation).scaled(scale), offset)[/code],
## where [code]slot_transform[/code] is the body part's transform relative to the body (identity
## for [constant Slot.NONE] or a slot the model has not published).
## [br][br]A collider is a shared [Resource]: one [code].tres[/code] can serve many players. What
## belongs to one body — its shape owner — lives in the UltraColliderRegistration that
## [method register] returns, not here.
## [codeblock]
## var registration := collider.register(player)   # a disabled shape owner on the player
## registration.update({UltraPlayerCollider.Slot.HEAD: head_relative_to_body})
## registration.enable()
## [/codeblock]

## The body part a collider follows. The values are those of the model's slots
## ([code]UltraModelAnimator.Slot[/code]), with [constant NONE] = −1 for "the body itself".
enum Slot {
	NONE = -1,  ## The body's origin: the collider does not follow a body part.
	PELVIS = 0,  ## The hips (the Core bone).
	TORSO = 1,  ## The lower and middle spine.
	CHEST = 2,  ## The upper spine.
	NECK = 3,  ## The neck.
	HEAD = 4,  ## The head.
	EYES = 5,  ## Between the eyes (where the camera sits).
	UPPER_ARM_L = 6,  ## The left upper arm.
	FOREARM_L = 7,  ## The left forearm.
	HAND_L = 8,  ## The left hand.
	UPPER_ARM_R = 9,  ## The right upper arm.
	FOREARM_R = 10,  ## The right forearm.
	HAND_R = 11,  ## The right hand.
	THIGH_L = 12,  ## The left thigh.
	SHIN_L = 13,  ## The left shin.
	FOOT_L = 14,  ## The left foot.
	THIGH_R = 15,  ## The right thigh.
	SHIN_R = 16,  ## The right shin.
	FOOT_R = 17,  ## The right foot.
}

const UltraColliderRegistration := preload(
	"res://addons/ultraversal/colliders/ultra_collider_registration.gd"
)

@export_group("Shape")
## The collision shape (shared by every body that registers this collider).
@export var shape: Shape3D:
	set(value):
		shape = value
		emit_changed()
## The body part the shape follows ([constant Slot.NONE]: the body's origin).
@export var slot := Slot.NONE:
	set(value):
		slot = value
		emit_changed()

@export_group("Placement")
## The shape's position in the slot's space, in metres.
@export var offset := Vector3.ZERO:
	set(value):
		offset = value
		emit_changed()
## The shape's rotation in the slot's space (Euler angles, YXZ order; degrees in the inspector).
@export_custom(PROPERTY_HINT_RANGE, "-360,360,0.1,radians_as_degrees") var rotation := Vector3.ZERO:
	set(value):
		rotation = value
		emit_changed()
## The shape's scale (keep it uniform: Jolt scales primitive shapes uniformly only).
@export var scale := Vector3.ONE:
	set(value):
		scale = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"shape": UltraBodyFit.Rule.INHERIT,
		&"offset": UltraBodyFit.Rule.INHERIT,
	}


## A collider of [param collider_shape] on [param collider_slot], at [param at].
static func create(
	collider_shape: Shape3D, collider_slot: Slot = Slot.NONE, at: Vector3 = Vector3.ZERO
) -> UltraPlayerCollider:
	var collider := UltraPlayerCollider.new()
	collider.shape = collider_shape
	collider.slot = collider_slot
	collider.offset = at
	return collider


## The shape's transform in the slot's space:
## [code]Transform3D(Basis.from_euler(rotation).scaled(scale), offset)[/code].
func local_transform() -> Transform3D:
	return Transform3D(Basis.from_euler(rotation).scaled(scale), offset)


## The slot's transform relative to the body from [param slots] (slot → [Transform3D]); identity
## for [constant Slot.NONE] or a slot missing from [param slots].
func slot_transform(slots: Dictionary) -> Transform3D:
	if slot == Slot.NONE:
		return Transform3D.IDENTITY
	var value: Variant = slots.get(slot)
	return value if value is Transform3D else Transform3D.IDENTITY


## The shape's transform relative to the body: [code]slot_transform * local_transform()[/code].
func transform_for(slots: Dictionary) -> Transform3D:
	return slot_transform(slots) * local_transform()


## Creates a shape owner for this collider on [param body], disabled, at the body's origin
## until UltraColliderRegistration.update(); returns the registration that owns it.
func register(body: CollisionObject3D) -> UltraColliderRegistration:
	var registration := UltraColliderRegistration.new(body)
	registration.add(self)
	return registration
