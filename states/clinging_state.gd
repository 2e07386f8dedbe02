@tool
class_name ParkourClinging
extends ParkourLedgeState
## Clinging [3.3] ("hangs, bracing with the feet"; design: docs/DESIGN.md, "Ledges and
## walls"): the hands on the edge, the feet braced on the wall under it.
##
## Every frame the body is placed at the hang (Shimmy moves it along the edge), the hands are
## aimed at the edge's points and two rays from the hang towards the wall
## ([method ParkourLedgeState.find_wall_under_feet]) find where the feet go: each foot's channel
## is aimed [member foot_clearance] out from its ray's hit; the preset bends the knees and
## pushes the core out. Shimmy, ClimbUp (a top-out), WallJump and Drop act here. Both rays
## missing (the wall under the feet is gone) → Hanging.

@export_group("Feet")
## How far out from the wall face the feet's targets are, metres.
@export_range(0.0, 0.2, 0.005, "suffix:m") var foot_clearance := 0.02


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"foot_clearance": UltraBodyFit.Rule.HEIGHT,
	}


func _enter() -> void:
	player.velocity = Vector3.ZERO
	place_on_ledge()
	plant_hands()
	find_wall_under_feet()
	_brace_feet()


func _component_physics_process(_delta: float) -> void:
	place_on_ledge()
	plant_hands()
	if not find_wall_under_feet():
		if ledge_data != null:
			ledge_data.can_brace = false
		queue_state_switch(ParkourHanging)
		return
	_brace_feet()


## Where a foot goes for a wall hit at [param hit] facing [param normal]:
## [code]hit + normal · clearance[/code].
static func foot_point(hit: Vector3, normal: Vector3, clearance: float) -> Vector3:
	return hit + normal * clearance


func _brace_feet() -> void:
	if animator == null or ledge_data == null:
		return
	for i in 2:
		var hit := brace_points[i]
		if not hit.is_finite():
			# One foot on the wall: the other one beside it.
			hit = brace_points[1 - i]
			if not hit.is_finite():
				continue
			var side := (1.0 if i == 1 else -1.0) * brace_half_spacing * 2.0
			hit += ledge_data.edge_direction * side
		animator.set_target(
			(
				UltraAnimationChannels.Channel.LEFT_FOOT_POSITION
				if i == 0
				else UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION
			),
			foot_point(hit, ledge_data.wall_normal, foot_clearance)
		)
