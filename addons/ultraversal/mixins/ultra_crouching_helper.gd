@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraCrouchingHelper
extends UltraPlayerHelper
## The Crouching mixin [3.1.2]: stands the player up when there is head room and crouch is not
## held.
##
## Every physics frame (post slot) it sweeps [member stand_up_check_shape] from
## [member stand_up_check_transform] along [member stand_up_check_motion] (both in the body's
## space). If [member should_uncrouch] and nothing is in the way, it calls the state's
## [code]uncrouch()[/code] (for example Crawling → Moving) and emits [signal uncrouch_requested].
## [member should_uncrouch] is false on enter and set back to true after every check; the Crouch
## ability calls [method hold_crouch] each frame crouch is held:
## [codeblock]
## var crouching := UltraCrouchingHelper.find_on(current_state)
## if crouching != null and Input.is_action_pressed(&"crouch"):
##     crouching.hold_crouch()
## [/codeblock]
## Prefer [method UltraComponent.queue_state_switch] in [code]uncrouch()[/code].

## Emitted when there is room and crouch is not held (right after the state's uncrouch()).
signal uncrouch_requested

@export_group("Head room")
## The shape swept to check head room (for example a capsule the width of the body).
@export var stand_up_check_shape: Shape3D:
	set(value):
		stand_up_check_shape = value
		update_configuration_warnings()
## Where the sweep starts, in the body's space.
@export var stand_up_check_transform := Transform3D(Basis.IDENTITY, Vector3(0.0, 0.5, 0.0))
## How far the shape is swept, in the body's space (usually up to standing height).
@export var stand_up_check_motion := Vector3(0.0, 1.0, 0.0)

## Whether to stand up when there is room; false on enter, true again after every check.
var should_uncrouch := false
## Whether the last check found room to stand.
var has_room := false


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"stand_up_check_shape": UltraBodyFit.Rule.HEIGHT,
		&"stand_up_check_transform": UltraBodyFit.Rule.HEIGHT,
		&"stand_up_check_motion": UltraBodyFit.Rule.HEIGHT,
	}


## The first Crouching helper of [param component], or [code]null[/code].
static func find_on(component: UltraComponent) -> UltraCrouchingHelper:
	return (
		null if component == null else component.find_helper(UltraCrouchingHelper)
		as UltraCrouchingHelper
	)


## Keeps the player crouched this frame (the Crouch ability calls it while crouch is held).
func hold_crouch() -> void:
	should_uncrouch = false


## Sweeps the stand-up shape now (recorded as [code]"crouching/stand_up"[/code]); returns
## whether there is room.
func check_room() -> bool:
	var found := _require_player()
	if found == null or stand_up_check_shape == null:
		return false
	var record := found.try_cast_motion(
		found.body_transform * stand_up_check_transform,
		found.rotate_vector_with_body(stand_up_check_motion),
		stand_up_check_shape,
		false,
		"crouching/stand_up",
		true
	)
	return not record.hit


func _pre_enter() -> void:
	should_uncrouch = false


func _post_physics_process(_delta: float) -> void:
	has_room = check_room()
	if should_uncrouch and has_room:
		if host.has_method(&"uncrouch"):
			host.call(&"uncrouch")
		else:
			report(self, "the state %s has no uncrouch() method" % host.name)
		uncrouch_requested.emit()
	should_uncrouch = true


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := super(candidate_host)
	if stand_up_check_shape == null:
		warnings.append("Set Stand Up Check Shape: the shape swept to check head room.")
	if not candidate_host is UltraState:
		warnings.append("Crouching belongs to a state (it calls the state's uncrouch()).")
	return warnings
