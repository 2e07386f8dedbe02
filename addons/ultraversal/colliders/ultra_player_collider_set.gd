@tool
class_name UltraPlayerColliderSet
extends Resource
## The colliders of one state [2.3.3]: for example a sphere on the head and a capsule on the
## torso while standing, a low box while sliding.
##
## [method register] gives a body one shape owner per collider, all held by the returned
## UltraColliderRegistration (update, enable, disable). A state uses it through an
## [UltraCollidersHelper]: registered and disabled when ready, enabled on enter, disabled on exit.

const UltraColliderRegistration := preload(
	"res://addons/ultraversal/colliders/ultra_collider_registration.gd"
)

## The colliders of the set.
@export var colliders: Array[UltraPlayerCollider] = []:
	set(value):
		colliders = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"colliders": UltraBodyFit.Rule.INHERIT,
	}


## A set of [param items].
static func create(items: Array[UltraPlayerCollider]) -> UltraPlayerColliderSet:
	var result := UltraPlayerColliderSet.new()
	result.colliders = items
	return result


## Creates a disabled shape owner on [param body] for every collider of the set; returns the
## registration that owns them.
func register(body: CollisionObject3D) -> UltraColliderRegistration:
	var registration := UltraColliderRegistration.new(body)
	for collider in colliders:
		if collider != null:
			registration.add(collider)
	return registration


## [param global_slots] (slot → global [Transform3D]) relative to [param body]:
## [code]body.global_transform.affine_inverse() * slot_global[/code].
static func to_body_space(body: Node3D, global_slots: Dictionary) -> Dictionary:
	var inverse := body.global_transform.affine_inverse()
	var relative := {}
	for slot: Variant in global_slots:
		var value: Variant = global_slots[slot]
		if value is Transform3D:
			var global: Transform3D = value
			relative[slot] = inverse * global
	return relative
