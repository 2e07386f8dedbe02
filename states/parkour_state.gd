@tool
@icon("res://addons/ultraversal/icons/state.svg")
class_name ParkourState
extends UltraState
## Base of the parkour player's states: typed access to the player, the state's helpers and the
## floor queries every grounded state makes.
##
## A state's helpers are its child nodes (the thesis' mixins): an [UltraAnimatorHelper] that
## drives its driver layer, [UltraPhysicsHelper], [UltraTimeDurationHelper] and so on. The base
## finds them when ready; [member progress] forwards the TimeDuration helper's progress to the
## animator's time curves.

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")

## The player this state moves.
var player: UltraPlayer:
	get:
		return entity as UltraPlayer
## The state's animator helper ([code]null[/code] without one).
var animator: UltraAnimatorHelper:
	get:
		return _animator
## The state's TimeDuration helper ([code]null[/code] without one).
var time: UltraTimeDurationHelper:
	get:
		return _time
## How far through its duration the state is, 0 → 1 (0 without a TimeDuration helper).
var progress: float:
	get:
		return 0.0 if _time == null else _time.progress

var _animator: UltraAnimatorHelper
var _time: UltraTimeDurationHelper


## A vertical ray at [param at] (global) from [param up] metres above it to [param down] metres
## below (recorded as [param id]); only floors within [param max_angle] of up count.
## [br]Returns the record; [code]record.hit[/code] is false for no floor or too steep a one.
func cast_floor(
	at: Vector3, up: float, down: float, id: String, max_angle: float = PI / 4.0
) -> UltraCastRecord:
	var record := player.ray_cast(at + Vector3.UP * up, at + Vector3.DOWN * down, false, true, id)
	if record.hit and not record.is_within_steepness(max_angle):
		record.hit = false
	return record


## The vertical velocity that puts the body at height [param y] after this frame's move.
func velocity_to_height(y: float, delta: float) -> float:
	return 0.0 if delta <= 0.0 else (y - player.global_position.y) / delta


## [param current] damped towards [param target] (UltraDamping: λ halvings per second).
static func damp_vector2(
	current: Vector2, target: Vector2, smoothness: float, delta: float
) -> Vector2:
	return current.lerp(target, UltraDamping.weight(delta, smoothness))


## Lines of debug text for the replay and the overlay (override to add more).
func get_debug_text() -> Array[String]:
	return ["speed %.2f m/s" % player.velocity_h.length()]


func _component_ready() -> void:
	for helper in helpers:
		if helper is UltraAnimatorHelper and _animator == null:
			_animator = helper as UltraAnimatorHelper
		elif helper is UltraTimeDurationHelper and _time == null:
			_time = helper as UltraTimeDurationHelper


## Helper scripts this state needs as children (the editor warns when one is missing).
func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper]


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	var entity_node := UltraEntity.find_above(self)
	if entity_node != null and not entity_node is UltraPlayer:
		warnings.append(
			"Parkour states move an UltraPlayer: the entity is a %s." % entity_node.get_class()
		)
	for script in _required_helpers():
		var found := false
		for child in get_children():
			if is_instance_of(child, script):
				found = true
				break
		if not found:
			warnings.append("Add a %s helper as a child of this state." % script.get_global_name())
	return warnings
