@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourDetectStep
extends UltraAbility
## The Stepping detector [3.2.3]: while Moving, looks ahead along the motion for a small rise
## the body can step onto; found → its top goes into [member stepping_data] and the state
## switches to Stepping.
##
## A ray comes down at [member reach] (or the distance covered in [member look_ahead_time],
## whichever is longer) ahead of the body; a floor between [member min_step_height] and
## [member max_step_height] above the feet with head room above it is a step (measured also
## from the top's plane, so a slope ahead is not one).

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Detection")
## Where the found targets go (the Stepping state reads the same resource).
@export var stepping_data: ParkourSteppingData:
	set(value):
		stepping_data = value
		update_configuration_warnings()
## The lowest rise that makes a step, metres (lower ones are walked over).
@export_range(0.0, 1.0, 0.01, "suffix:m") var min_step_height := 0.1
## The highest rise that makes a step, metres.
@export_range(0.0, 1.0, 0.01, "suffix:m") var max_step_height := 0.45
## The least distance ahead of the body the ray comes down, metres.
@export_range(0.0, 2.0, 0.01, "suffix:m") var reach := 0.4
## The ray comes down where the body will be after this long (when farther than the reach).
@export_range(0.0, 1.0, 0.01, "suffix:s") var look_ahead_time := 0.2
## The steepest step top.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_surface_angle := deg_to_rad(30.0)
## The shape checked for room above the step's top (empty: no check).
@export var room_check_shape: Shape3D:
	set(value):
		room_check_shape = value
		update_configuration_warnings()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"min_step_height": UltraBodyFit.Rule.LEG,
		&"max_step_height": UltraBodyFit.Rule.LEG,
		&"reach": UltraBodyFit.Rule.LEG,
		&"room_check_shape": UltraBodyFit.Rule.HEIGHT,
		&"stepping_data": UltraBodyFit.Rule.OWN,
	}


## Acts while moving.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourMoving


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player.movement.length() < 0.1:
		return
	var velocity := UltraPlayer.to_vector3(player.velocity_h)
	var speed := velocity.length()
	if speed < 0.1:
		return
	var direction := velocity / speed
	var probe := player.global_position + direction * maxf(reach, speed * look_ahead_time)
	var top := probe + Vector3.UP * (max_step_height + 0.05)
	var cast := player.ray_cast(
		top, probe + Vector3.UP * (min_step_height * 0.5), false, true, "detect_step/top"
	)
	if not cast.hit or cast.inside or not cast.is_within_steepness(max_surface_angle):
		return
	var rise := cast.point.y - player.global_position.y
	if rise < min_step_height or rise > max_step_height:
		return
	# A slope rises ahead too; a step's top stands above the feet's plane, a slope's does not.
	if (cast.point - player.global_position).dot(cast.normal) < min_step_height * 0.8:
		return
	if room_check_shape != null:
		var room := Transform3D(Basis.IDENTITY, cast.point + Vector3.UP * 1.0)
		if player.try_shape_cast(room, room_check_shape, false, "detect_step/room").hit:
			return
	if stepping_data != null:
		stepping_data.target_positions = PackedVector3Array([cast.point])
	queue_state_switch(ParkourStepping)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, false, [ParkourStepping])
	if stepping_data == null:
		warnings.append("Set Stepping Data: the resource the Stepping state reads the target from.")
	if room_check_shape == null:
		warnings.append("Set Room Check Shape: without it the room above a step is not checked.")
	return warnings
