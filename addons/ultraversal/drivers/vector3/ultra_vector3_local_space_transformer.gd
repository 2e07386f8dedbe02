@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3LocalSpaceTransformer
extends UltraVector3TransformerDriver
## Runs its inner driver in the body's local space: positions are authored as offsets from the
## body (a hand at [code](−0.3, 1, 0)[/code]) and come out as global positions.
##
## [codeblock]
## input  = (previous body transform if cancel_out_movement else body transform)⁻¹ · current
## output = body transform · inner result
## [/codeblock]
## The animator gives it the body transform (yaw and position) every frame, before driving, with
## [method set_body_transform]. With [member cancel_out_movement] the input uses the transform of
## the previous frame, so the value is first carried along with the body and only the pose
## itself is smoothed: a limb moves with the body without lagging behind it.

## Whether the body's own motion is kept out of the inner driver's smoothing (limbs move with
## the body).
@export var cancel_out_movement := true:
	set(value):
		cancel_out_movement = value
		emit_changed()


## Gives this user's body transform for the coming [method UltraVector3Driver.drive] calls.
func set_body_transform(body_transform: Transform3D, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(self)[&"body"] = body_transform


## This user's body transform (identity until set).
func get_body_transform(context: UltraDriverContext = null) -> Transform3D:
	var body: Transform3D = resolve_context(context).data_for(self).get(&"body", Transform3D())
	return body


## Whether this user drove since the last reset (so a previous body transform exists).
func has_previous_body_transform(context: UltraDriverContext = null) -> bool:
	return resolve_context(context).data_for(self).has(&"previous_body")


## The body transform of this user's previous drive (the current one after a reset).
func get_previous_body_transform(context: UltraDriverContext = null) -> Transform3D:
	var data := resolve_context(context).data_for(self)
	var previous: Transform3D = data.get(&"previous_body", data.get(&"body", Transform3D()))
	return previous


## [method _transform_input], the inner driver and [method _transform_output] in one pass over
## this user's values (the same result; this runs for every hand and foot every frame).
func _drive(current: Vector3, delta: float, context: UltraDriverContext) -> Vector3:
	if inner == null:
		return current
	var data := context.data_for(self)
	var body: Transform3D = data.get(&"body", Transform3D())
	var space := body
	if cancel_out_movement:
		var previous: Variant = data.get(&"previous_body")
		if previous != null:
			space = previous
	# inner.drive() without its context check: the context is given here.
	var driven := inner._drive(space.affine_inverse() * current, delta, context)
	data[&"previous_body"] = body
	return body * driven


func _transform_input(value: Vector3, context: UltraDriverContext) -> Vector3:
	var data := context.data_for(self)
	var space: Transform3D = data.get(&"body", Transform3D())
	if cancel_out_movement and data.has(&"previous_body"):
		space = data[&"previous_body"]
	return space.affine_inverse() * value


func _transform_output(value: Vector3, context: UltraDriverContext) -> Vector3:
	var data := context.data_for(self)
	var body: Transform3D = data.get(&"body", Transform3D())
	data[&"previous_body"] = body
	return body * value
