class_name UltraDebugDraw
extends RefCounted
## Debug drawing from anywhere: lines, spheres, boxes, capsules, shapes and animated motion casts,
## each with a colour and a duration, drawn as wireframes by one node that appears on first use.
##
## [codeblock]
## UltraDebugDraw.sphere(foot_target, 0.05, Color.ORANGE)          # this frame only
## UltraDebugDraw.line(from, hit.position, Color.GREEN, 0.5)       # for half a second
## UltraDebugDraw.motion(start, shape, motion, Color.CYAN, 1.0)    # a shape sweeping along
## [/codeblock]
## Calls are queued and drawn on the next frames until their duration runs out (0: one frame).
## [member enabled] switches everything off: queued items are dropped, the drawing node and its
## mesh are freed, and every call returns at once — nothing is left running.

## Segments of a circle in the wireframes.
const CIRCLE_SEGMENTS := 24

## Whether drawing is on. Turning it off clears every item and frees the drawer.
static var enabled := true:
	set(value):
		enabled = value
		if not value:
			clear()

static var _drawer: UltraDebugDrawer


## A line from [param from] to [param to].
static func line(
	from: Vector3,
	to: Vector3,
	color: Color = Color.WHITE,
	duration: float = 0.0,
	on_top: bool = true
) -> void:
	if enabled:
		_push(
			_item(
				UltraDebugDrawer.Kind.LINE,
				Transform3D(Basis.IDENTITY, from),
				color,
				duration,
				on_top,
				{"to": to}
			)
		)


## An arrow from [param from] to [param to] (a line with a head).
static func arrow(
	from: Vector3,
	to: Vector3,
	color: Color = Color.WHITE,
	duration: float = 0.0,
	on_top: bool = true
) -> void:
	if enabled:
		_push(
			_item(
				UltraDebugDrawer.Kind.ARROW,
				Transform3D(Basis.IDENTITY, from),
				color,
				duration,
				on_top,
				{"to": to}
			)
		)


## A wire sphere of [param radius] around [param center].
static func sphere(
	center: Vector3,
	radius: float,
	color: Color = Color.WHITE,
	duration: float = 0.0,
	on_top: bool = true
) -> void:
	if enabled:
		_push(
			_item(
				UltraDebugDrawer.Kind.SPHERE,
				Transform3D(Basis.IDENTITY, center),
				color,
				duration,
				on_top,
				{"radius": radius}
			)
		)


## A wire box of [param size] placed by [param transform] (its centre).
static func box(
	transform: Transform3D,
	size: Vector3,
	color: Color = Color.WHITE,
	duration: float = 0.0,
	on_top: bool = true
) -> void:
	if enabled:
		_push(_item(UltraDebugDrawer.Kind.BOX, transform, color, duration, on_top, {"size": size}))


## A wire capsule (Godot's: total [param height], along the local Y axis) placed by
## [param transform].
static func capsule(
	transform: Transform3D,
	radius: float,
	height: float,
	color: Color = Color.WHITE,
	duration: float = 0.0,
	on_top: bool = true
) -> void:
	if enabled:
		_push(
			_item(
				UltraDebugDrawer.Kind.CAPSULE,
				transform,
				color,
				duration,
				on_top,
				{"radius": radius, "height": height}
			)
		)


## Any [Shape3D] (sphere, box, capsule, cylinder, convex, concave, ray…) placed by
## [param transform].
static func shape(
	transform: Transform3D,
	shape_3d: Shape3D,
	color: Color = Color.WHITE,
	duration: float = 0.0,
	on_top: bool = true
) -> void:
	if enabled and shape_3d != null:
		_push(
			_item(
				UltraDebugDrawer.Kind.SHAPE, transform, color, duration, on_top, {"shape": shape_3d}
			)
		)


## [param shape_3d] sweeping from [param transform] along [param motion]: drawn at the start and
## the end, with a copy that travels the path over [param duration] seconds.
static func motion(
	transform: Transform3D,
	shape_3d: Shape3D,
	motion_vector: Vector3,
	color: Color = Color.WHITE,
	duration: float = 1.0,
	on_top: bool = true
) -> void:
	if enabled and shape_3d != null:
		_push(
			_item(
				UltraDebugDrawer.Kind.MOTION,
				transform,
				color,
				duration,
				on_top,
				{"shape": shape_3d, "motion": motion_vector}
			)
		)


## The number of items queued or being drawn.
static func item_count() -> int:
	return 0 if _drawer == null else _drawer.item_count()


## The drawing node, or [code]null[/code] while nothing is drawn (or drawing is off).
static func drawer() -> UltraDebugDrawer:
	return _drawer if is_instance_valid(_drawer) else null


## Drops every item and frees the drawing node.
static func clear() -> void:
	if is_instance_valid(_drawer):
		if _drawer.is_inside_tree():
			# Hidden at once and deleted at the end of the frame, in the tree until then (a node
			# taken out of the tree before its deletion would be an orphan meanwhile).
			_drawer.visible = false
			_drawer.set_process(false)
			_drawer.queue_free()
		else:
			_drawer.free()  # not attached yet: _attach will find nothing
	_drawer = null


static func _item(
	kind: UltraDebugDrawer.Kind,
	transform: Transform3D,
	color: Color,
	duration: float,
	on_top: bool,
	data: Dictionary
) -> UltraDebugDrawer.Item:
	var item := UltraDebugDrawer.Item.new()
	item.kind = kind
	item.transform = transform
	item.color = color
	item.duration = maxf(duration, 0.0) if is_finite(duration) else 0.0
	item.on_top = on_top
	item.data = data
	return item


static func _push(item: UltraDebugDrawer.Item) -> void:
	if not item.transform.is_finite():
		return
	if not is_instance_valid(_drawer):
		var tree := Engine.get_main_loop() as SceneTree
		if tree == null:
			return
		_drawer = UltraDebugDrawer.new()
		_drawer.name = "UltraDebugDrawer"
		# Deferred: the root may be busy adding children right now.
		_attach.call_deferred(_drawer.get_instance_id())
	_drawer.add(item)


# Adds the drawer made under [param drawer_id] to the root, unless it was cleared meanwhile.
static func _attach(drawer_id: int) -> void:
	var tree := Engine.get_main_loop() as SceneTree
	if tree != null and is_instance_valid(_drawer) and _drawer.get_instance_id() == drawer_id:
		if not _drawer.is_inside_tree():
			tree.root.add_child(_drawer)
