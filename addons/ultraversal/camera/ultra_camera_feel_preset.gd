@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraCameraFeelPreset
extends Resource
## How the first-person camera moves in one state: the field of view widening with speed, a roll,
## and the dip on entering the state (a landing). An [UltraCameraFeel] picks the preset of the
## active state; edits in the inspector reach a running game at once.
## [codeblock]
## widen = clamp((|v_h| − fov_speed_start) · fov_per_speed, 0, fov_max_widen)
##       + max(−v_y, 0) · fov_per_fall_speed        (degrees, at most fov_max_widen)
## dip   = min(impact · dip_per_speed, max_dip)      (metres, once on entering)
## [/codeblock]

@export_group("Field of view")
## The horizontal speed from which the view widens, m/s (walking stays at the base view).
@export_range(0.0, 20.0, 0.1, "or_greater", "suffix:m/s") var fov_speed_start := 3.0:
	set(value):
		fov_speed_start = value
		emit_changed()
## How much the view widens per m/s of horizontal speed above the start, degrees.
@export_range(0.0, 10.0, 0.1, "or_greater", "suffix:°/(m/s)") var fov_per_speed := 3.0:
	set(value):
		fov_per_speed = value
		emit_changed()
## How much the view widens per m/s of falling speed, degrees.
@export_range(0.0, 10.0, 0.1, "or_greater", "suffix:°/(m/s)") var fov_per_fall_speed := 0.0:
	set(value):
		fov_per_fall_speed = value
		emit_changed()
## The most the view widens, degrees.
@export_range(0.0, 40.0, 0.1, "or_greater", "suffix:°") var fov_max_widen := 10.0:
	set(value):
		fov_max_widen = value
		emit_changed()
@export_group("Roll")
## The roll while in the state, towards the side the body moves to (radians; shown in degrees).
@export_range(-30.0, 30.0, 0.1, "radians_as_degrees") var roll := 0.0:
	set(value):
		roll = value
		emit_changed()
@export_group("Dip")
## How far the view dips on entering the state per m/s of impact, metres.
@export_range(0.0, 0.2, 0.001, "or_greater", "suffix:m/(m/s)") var dip_per_speed := 0.0:
	set(value):
		dip_per_speed = value
		emit_changed()
## The deepest dip, metres.
@export_range(0.0, 1.0, 0.01, "or_greater", "suffix:m") var max_dip := 0.2:
	set(value):
		max_dip = value
		emit_changed()
## The state's property holding the impact, m/s (a landing's [code]landing_speed[/code]); when
## the state has none, the body's falling speed the frame before.
@export var impact_property := &"landing_speed":
	set(value):
		impact_property = value
		emit_changed()
@export_group("Smoothing")
## λ of the damping of the view widening and the roll towards their targets: halvings per
## second.
@export_range(0.1, 60.0, 0.1, "or_greater", "suffix:1/s") var smoothness := 6.0:
	set(value):
		smoothness = value
		emit_changed()


## How much wider the view is at [param speed_h] m/s horizontal and [param fall_speed] m/s down,
## degrees (see the class doc).
func fov_widening(speed_h: float, fall_speed: float) -> float:
	var widen := maxf(speed_h - fov_speed_start, 0.0) * fov_per_speed
	widen += maxf(fall_speed, 0.0) * fov_per_fall_speed
	return clampf(widen, 0.0, fov_max_widen)


## How deep the view dips for an impact of [param impact] m/s, metres.
func dip_for(impact: float) -> float:
	return clampf(maxf(impact, 0.0) * dip_per_speed, 0.0, max_dip)
