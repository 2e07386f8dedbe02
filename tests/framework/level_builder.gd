class_name LevelBuilder
extends Node3D
## A level built by a test: exactly the geometry it needs, and a minimal player to put on it.
##
## Add it with [method ProjectTest.add_node], then add blocks; everything is on the world layer
## (layer 1) and freed with the level. Blocks come from [CourseGeometry], the same builder as
## the test course.
## [codeblock]
## var level := add_node(LevelBuilder.new()) as LevelBuilder
## level.add_floor()
## level.add_slope(20.0, Vector3(0, 0, -1))
## var player := level.add_player(Vector3(0, 1, -3))
## await step_physics(2)
## [/codeblock]

## The test player's capsule radius, in metres.
const PLAYER_RADIUS := 0.3
## The test player's capsule height, in metres (origin at the feet).
const PLAYER_HEIGHT := 1.8


## A flat floor of [param size] (x, z) with its top at [param top_y].
func add_floor(size: Vector2 = Vector2(40.0, 40.0), top_y: float = 0.0) -> StaticBody3D:
	return CourseGeometry.flat_floor(self, size, top_y)


## A static box of [param size] centred at [param center], turned by [param rotation] (radians).
func add_box(
	size: Vector3, center: Vector3, rotation_euler: Vector3 = Vector3.ZERO
) -> StaticBody3D:
	return CourseGeometry.box(self, size, Transform3D(Basis.from_euler(rotation_euler), center))


## A ramp rising at [param angle_degrees] forward (−Z) from [param start] (middle of its lower
## edge, on the surface).
func add_slope(
	angle_degrees: float, start: Vector3, length: float = 6.0, width: float = 2.0
) -> StaticBody3D:
	return CourseGeometry.slope(self, angle_degrees, start, length, width)


## A block [param height] tall standing on [param base] (middle of its footprint).
func add_step(height: float, base: Vector3, size: Vector2 = Vector2(2.0, 1.0)) -> StaticBody3D:
	return CourseGeometry.step(self, height, base, size)


## A slab whose underside is [param clearance] above [param base], covering [param size].
func add_ceiling(
	clearance: float, base: Vector3, size: Vector2 = Vector2(2.0, 2.0)
) -> StaticBody3D:
	return CourseGeometry.ceiling(self, clearance, base, size)


## A minimal [UltraPlayer] (a capsule, origin at the feet) at [param at], with the states in
## [param states] (the first one starts) added before it enters the tree.
func add_player(
	at: Vector3, states: Array[UltraState] = [], with_capsule: bool = true
) -> UltraPlayer:
	var player := make_player(states, with_capsule)
	player.position = at
	add_child(player)
	return player


## A minimal [UltraPlayer] not yet in the tree: a capsule (unless [param with_capsule] is false)
## on the player layer colliding with the world, and [param states] as children.
static func make_player(states: Array[UltraState] = [], with_capsule: bool = true) -> UltraPlayer:
	var player := UltraPlayer.new()
	player.name = "Player"
	player.collision_layer = 2
	player.collision_mask = 1
	var capsule := CapsuleShape3D.new()
	capsule.radius = PLAYER_RADIUS
	capsule.height = PLAYER_HEIGHT
	var collision := CollisionShape3D.new()
	collision.name = "Capsule"
	collision.shape = capsule
	collision.position = Vector3.UP * PLAYER_HEIGHT * 0.5
	if with_capsule:
		player.add_child(collision)
	else:
		collision.free()
	for state in states:
		player.add_child(state, true)
	return player
