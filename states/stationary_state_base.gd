@tool
class_name ParkourStationaryState
extends ParkourState
## Base of the states that stand still (Default, Crouching; [3.2.1]): the speed damps to zero
## and the feet find the floor with a UltraFloorMatrix.
##
## Every physics frame: [code]velocity_h[/code] damps to zero ([member stop_smoothness]), nine
## rays build the floor matrix, the body's height becomes the mean of the two feet's floor
## heights and the core drops by [code]min(foot y) − body y[/code] (given to the layer's
## uneven-ground transformers), so both feet touch the floor on a slope. With only the centre
## under the body the layer's toggleable Balancing layer is enabled; with no support at all the
## state falls. Needs an [UltraPhysicsHelper] and an [UltraAnimatorHelper] whose layer tree holds
## the Balancing [UltraToggleableDriverLayer].

const UltraFloorMatrix := preload("res://addons/ultraversal/casts/ultra_floor_matrix.gd")

@export_group("Stopping")
## λ of the horizontal velocity's damping to zero: halvings per second.
@export_range(0.0, 60.0, 0.1, "or_greater", "suffix:1/s") var stop_smoothness := 8.0
@export_group("Floor")
## The stance width: the floor matrix's ring has a diameter of this, in metres.
@export_range(0.05, 1.0, 0.01, "suffix:m") var stance_width := 0.3
## Where the floor rays start, metres above the body's origin.
@export_range(0.0, 2.0, 0.01, "suffix:m") var floor_ray_from_y := 0.5
## Where the floor rays end, metres below the body's origin.
@export_range(0.0, 2.0, 0.01, "suffix:m") var floor_ray_depth := 0.35
## The steepest floor a foot stands on.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_floor_angle := deg_to_rad(45.0)
## Height of the ankle (the foot bone) above the sole: added to the feet's floor points.
@export_range(0.0, 0.3, 0.005, "suffix:m") var ankle_height := 0.08

## The floor matrix of the last frame.
var floor: UltraFloorMatrix
## Whether the last frame balanced on the centre cell only.
var is_balancing := false

var _balancing_layer: UltraToggleableDriverLayer
# The animator's layer the balancing layer was found in (the body fit sets a copy after ready).
var _balancing_source: UltraDriverLayerBase


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"stance_width": UltraBodyFit.Rule.HEIGHT,
		&"floor_ray_from_y": UltraBodyFit.Rule.LEG,
		&"floor_ray_depth": UltraBodyFit.Rule.LEG,
		&"ankle_height": UltraBodyFit.Rule.ANKLE,
	}


func _component_ready() -> void:
	super()
	_find_balancing_layer()


func _find_balancing_layer() -> void:
	_balancing_layer = null
	_balancing_source = null if animator == null else animator.driver_layer
	if animator != null:
		var layers := animator.get_drivers_of_type(UltraToggleableDriverLayer)
		if not layers.is_empty():
			_balancing_layer = layers[0] as UltraToggleableDriverLayer


func _enter() -> void:
	player.velocity_v = 0.0
	_balancing_layer_set(false)


func _component_physics_process(delta: float) -> void:
	var body := player
	body.velocity_h = damp_vector2(body.velocity_h, Vector2.ZERO, stop_smoothness, delta)
	floor = body.floor_matrix(stance_width, floor_ray_from_y, -floor_ray_depth, max_floor_angle)
	if not floor.can_stand:
		body.velocity_v = 0.0
		queue_state_switch(ParkourFalling)
		return
	body.velocity_v = velocity_to_height(floor.body_y, delta)
	is_balancing = floor.choice == UltraFloorMatrix.Choice.CENTRE
	_balancing_layer_set(is_balancing)
	if animator != null:
		animator.set_ground_adjustment(floor.core_y_offset_adjustment)
		var lift := Vector3.UP * ankle_height
		animator.set_target(
			UltraAnimationChannels.Channel.LEFT_FOOT_POSITION, floor.left_foot + lift
		)
		animator.set_target(
			UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION, floor.right_foot + lift
		)


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append("floor %s%s" % [floor, " (balancing)" if is_balancing else ""])
	return lines


func _balancing_layer_set(enabled: bool) -> void:
	if animator != null and animator.driver_layer != _balancing_source:
		_find_balancing_layer()
	if animator != null and _balancing_layer != null:
		animator.set_layer_enabled(_balancing_layer, enabled)


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper]
