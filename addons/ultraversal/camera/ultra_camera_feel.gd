@tool
@icon("res://addons/ultraversal/icons/animator.svg")
class_name UltraCameraFeel
extends Node
## The first-person camera's feel: three camera channels — [member fov_offset] (the view widens
## with speed), [member roll_angle] (slides and wall jumps roll it) and [member dip] (a landing
## dips it, more for a harder one) — driven every physics frame towards the active state's
## [UltraCameraFeelPreset], then put on the camera after the head animator placed it at the eyes.
##
## Place it under an [UltraPlayer] (the entity) and set [member camera]; the entity's script
## calls [method apply_to_camera] after each skeleton update (the ready [code]ParkourPlayer[/code]
## does, from its model's [signal UltraPlayerModel.slots_updated]). A state without a preset in
## [member presets] uses [member default_preset]; presets are resources, so an edit in the
## inspector reaches a running game.
## [br][br]Three settings (what an options menu sets): [member base_fov], [member motion] (scales
## every camera motion — widening, roll, dip and the head's own roll — down to none, for comfort)
## and [member head_bob] (how much of the head bone's bob the camera follows; 0 keeps it on a
## smoothed eye height and looking exactly where the player looks).
## [codeblock]
## fov    = base_fov + fov_offset · motion
## camera = level(eyes) ⟶ eyes by motion, rolled by roll_angle · motion, down by dip · motion
## [/codeblock]

## Emitted after the channels were driven (once per physics frame).
signal channels_driven

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")
const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")

@export_group("Camera")
## The first-person camera the head animator places at the eyes.
@export var camera: Camera3D:
	set(value):
		camera = value
		update_configuration_warnings()
@export_group("Presets")
## The preset of each state, by the state node's name (e.g. Moving, Sliding, LandingContact).
@export var presets: Dictionary[StringName, UltraCameraFeelPreset] = {}
## The preset of a state not in [member presets] (none: the view stays at rest).
@export var default_preset: UltraCameraFeelPreset
@export_group("Settings")
## The field of view at rest, degrees.
@export_range(1.0, 179.0, 0.1, "suffix:°") var base_fov := 80.0
## How much of the camera's motion is shown: 1 all, 0 none (a steady, level view).
@export_range(0.0, 1.0, 0.01) var motion := 1.0
## How much of the head bone's bob the camera follows: 1 all, 0 a steady view.
@export_range(0.0, 1.0, 0.01) var head_bob := 1.0
@export_group("Dip")
## λ of the dip's return to zero after a landing: halvings per second.
@export_range(0.1, 60.0, 0.1, "or_greater", "suffix:1/s") var dip_recovery := 5.0
## λ of the view following the dip: halvings per second (how quickly it goes down).
@export_range(0.1, 100.0, 0.1, "or_greater", "suffix:1/s") var dip_smoothness := 25.0
@export_group("Steady view")
## λ of the smoothing of the eye height with no head bob: halvings per second.
@export_range(0.1, 60.0, 0.1, "or_greater", "suffix:1/s") var steady_smoothness := 4.0

## Camera channel: how much wider the view is than [member base_fov], degrees (before
## [member motion]).
var fov_offset := 0.0
## Camera channel: the roll about the view's axis, radians; positive lowers the right side.
var roll_angle := 0.0
## Camera channel: how far the view is lowered, metres.
var dip := 0.0

var _dip_target := 0.0
var _state_name := &""
var _previous_fall_speed := 0.0
## The eyes relative to the body (its space, metres), smoothed, for the steady view.
var _steady_eyes := Vector3.ZERO
var _has_steady := false


## The preset in use for the state named [param state_name].
func preset_for(state_name: StringName) -> UltraCameraFeelPreset:
	return presets.get(state_name, default_preset) as UltraCameraFeelPreset


## The field of view the camera gets: [code]base_fov + fov_offset · motion[/code], degrees.
func current_fov() -> float:
	return clampf(base_fov + fov_offset * motion, 1.0, 179.0)


## The roll of [param basis] about its view axis, radians: how far its X axis is out of level
## (0 for a level view, positive when the right side is lower).
static func roll_of(basis: Basis) -> float:
	var forward := -basis.z.normalized()
	var level_right := forward.cross(Vector3.UP)
	if level_right.length_squared() < 1e-8:
		return 0.0
	level_right = level_right.normalized()
	return level_right.signed_angle_to(basis.x.normalized(), forward)


## [param basis] turned about its own view axis so its X axis is level (no roll), keeping where it
## looks.
static func leveled(basis: Basis) -> Basis:
	var forward := -basis.z.normalized()
	if absf(forward.dot(Vector3.UP)) > 0.9999:
		return basis.orthonormalized()
	return Basis.looking_at(forward, Vector3.UP)


func _ready() -> void:
	if Engine.is_editor_hint():
		set_physics_process(false)


func _physics_process(delta: float) -> void:
	var body := get_parent() as UltraPlayer
	if body == null:
		body = UltraEntity.find_above(self) as UltraPlayer
	if body == null:
		return
	drive(body, _current_state(body), delta)


## Drives the three channels one frame of [param delta] seconds for [param body] in
## [param state] (entering a state kicks its dip).
func drive(body: UltraPlayer, state: Node, delta: float) -> void:
	var state_name := StringName() if state == null else StringName(state.name)
	var preset := preset_for(state_name)
	if state_name != _state_name:
		_state_name = state_name
		if preset != null:
			var impact: Variant = null
			if state != null and preset.impact_property in state:
				impact = state.get(preset.impact_property)
			var speed := (impact as float) if impact is float else _previous_fall_speed
			_dip_target = maxf(_dip_target, preset.dip_for(speed))
	var velocity := body.velocity if body.velocity.is_finite() else Vector3.ZERO
	var speed_h := Vector2(velocity.x, velocity.z).length()
	var fov_target := 0.0
	var roll_target := 0.0
	var smoothness := 6.0
	if preset != null:
		fov_target = preset.fov_widening(speed_h, -velocity.y)
		var right := Basis(Vector3.UP, body.look_angle.x) * Vector3.RIGHT
		var side := velocity.dot(right)
		roll_target = preset.roll * (-1.0 if side < -0.1 else 1.0)
		smoothness = preset.smoothness
	fov_offset = UltraDamping.damp(fov_offset, fov_target, smoothness, delta)
	roll_angle = UltraDamping.damp(roll_angle, roll_target, smoothness, delta)
	_dip_target = UltraDamping.damp(_dip_target, 0.0, dip_recovery, delta)
	dip = UltraDamping.damp(dip, _dip_target, dip_smoothness, delta)
	_previous_fall_speed = maxf(-velocity.y, 0.0)
	channels_driven.emit()


## Puts the feel on [member camera], which the head animator has just placed at the eyes: the
## steady view blended in by [member head_bob], the level view by [member motion], then the
## roll, the dip and the field of view. Call it after each skeleton update.
func apply_to_camera() -> void:
	if camera == null or not is_instance_valid(camera) or Engine.is_editor_hint():
		return
	var eyes := camera.global_transform
	if not eyes.is_finite():
		return
	var body := get_parent() as Node3D
	var view := eyes
	if body != null and head_bob < 1.0:
		view = _steady_view(body, eyes)
	var basis := view.basis.orthonormalized()
	if motion < 1.0:
		basis = leveled(basis).slerp(basis, motion)
	var roll := roll_angle * motion
	if roll != 0.0:
		basis = Basis(basis.z.normalized(), -roll) * basis
	var origin := view.origin + Vector3.DOWN * (dip * motion)
	var placed := Transform3D(basis, origin)
	if placed.is_finite():
		camera.global_transform = placed
	camera.fov = current_fov()


## The eyes blended towards the steady view by 1 − [member head_bob]: at a smoothed height (in the
## body's space) and looking along the player's look angle, without the head's sway.
func _steady_view(body: Node3D, eyes: Transform3D) -> Transform3D:
	var to_body := body.global_transform.affine_inverse()
	var local := to_body * eyes.origin
	var delta := get_physics_process_delta_time()
	if not _has_steady:
		_steady_eyes = local
		_has_steady = true
	else:
		_steady_eyes = UltraDamping.damp_vector3(_steady_eyes, local, steady_smoothness, delta)
	var look := Vector2.ZERO
	var player := body as UltraPlayer
	if player != null and player.look_angle.is_finite():
		look = player.look_angle
	var steady_basis := Basis(Vector3.UP, look.x) * Basis(Vector3.RIGHT, look.y)
	var steady_origin := body.global_transform * _steady_eyes
	var eyes_rotation := eyes.basis.orthonormalized().get_rotation_quaternion()
	var rotation := steady_basis.get_rotation_quaternion().slerp(eyes_rotation, head_bob)
	return Transform3D(Basis(rotation), steady_origin.lerp(eyes.origin, head_bob))


func _current_state(body: Node) -> Node:
	var server := get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
	if server == null or not server.has_entity(body):
		return null
	return server.get_current_state(body)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if camera == null:
		warnings.append("Set Camera: the first-person camera the feel moves.")
	if not get_parent() is UltraPlayer:
		warnings.append("Put CameraFeel directly under an UltraPlayer: it reads its velocity.")
	if presets.is_empty() and default_preset == null:
		warnings.append("Add presets (or a default preset): without one the view never moves.")
	return warnings
