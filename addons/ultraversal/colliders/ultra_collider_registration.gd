extends RefCounted
## The shape owners that a collider or a collider set created on one body, and the calls that
## drive them: [method update], [method enable], [method disable], [method unregister].
##
## This is the per-body half of the dynamic colliders: the [UltraPlayerCollider] resources stay
## shared and unchanged, each body keeps its own registration (the [UltraCollidersHelper] holds
## it), so two players using one [code].tres[/code] never touch each other's shapes.

## The body the shape owners belong to.
var body: CollisionObject3D:
	get:
		return _body

## How many times [method update] ran (for tests and profiling).
var updates := 0
## How many shape moves [method update] passed to the body: only shapes whose place changed.
var moves := 0

var _body: CollisionObject3D
var _colliders: Array[UltraPlayerCollider] = []
var _owners: PackedInt64Array = PackedInt64Array()
var _enabled := false


func _init(target: CollisionObject3D) -> void:
	_body = target


## Adds a disabled shape owner for [param collider] (with its shape) to the body.
func add(collider: UltraPlayerCollider) -> void:
	if not is_instance_valid(_body):
		return
	var owner_id := _body.create_shape_owner(_body)
	if collider.shape != null:
		_body.shape_owner_add_shape(owner_id, collider.shape)
	_body.shape_owner_set_disabled(owner_id, true)
	_colliders.append(collider)
	_owners.append(owner_id)


## The shape owner ids on the body, in collider order.
func owner_ids() -> PackedInt64Array:
	return _owners.duplicate()


## The colliders, in order.
func colliders() -> Array[UltraPlayerCollider]:
	return _colliders.duplicate()


## Moves every shape to its collider's transform for [param slots] (slot → [Transform3D]
## relative to the body; missing slots count as the body's origin).
func update(slots: Dictionary) -> void:
	if not is_instance_valid(_body):
		return
	for i in _owners.size():
		var placed := _colliders[i].transform_for(slots)
		# A shape moved to where it already is still makes the physics engine rebuild the body's
		# shape (tens of µs): a collider fixed to the body is set once, not every frame.
		if placed != _body.shape_owner_get_transform(_owners[i]):
			_body.shape_owner_set_transform(_owners[i], placed)
			moves += 1
	updates += 1


## Turns every shape on.
func enable() -> void:
	_set_disabled(false)


## Turns every shape off.
func disable() -> void:
	_set_disabled(true)


## Whether the shapes are on.
func is_enabled() -> bool:
	return _enabled


## Removes the shape owners from the body.
func unregister() -> void:
	if is_instance_valid(_body):
		for owner_id in _owners:
			_body.remove_shape_owner(owner_id)
	_owners.clear()
	_colliders.clear()
	_enabled = false


func _set_disabled(disabled: bool) -> void:
	_enabled = not disabled and not _owners.is_empty()
	if not is_instance_valid(_body):
		return
	for owner_id in _owners:
		_body.shape_owner_set_disabled(owner_id, disabled)
