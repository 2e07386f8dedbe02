@tool
extends CourseSection
## A course section for sliding and crawling, in lanes that run forward (−Z) from its origin: a
## bar to slide under, a downhill ramp of ice and one of rough concrete, a vent to crawl
## through.
##
## Built in code when it enters the tree, like the test course (the script is the source). Place
## it anywhere on a floor (or turn [member with_floor] on); each feature has a spawn point (a
## [Marker3D] under [code]Spawns[/code]) just before it and a label.
## [codeblock]
## x     0          4           8             12
##       SlideBar   IceRamp     ConcreteRamp  Vent
## [/codeblock]

## The slide bar's underside above the floor, metres (standing is 1.8 m, sliding 0.8 m).
const BAR_CLEARANCE := 0.9
## The vent's inner height, metres (crawling is 0.55 m, crouching 1.2 m).
const VENT_CLEARANCE := 0.6
## The ramps' start height and angle down, metres and degrees.
const RAMP_HEIGHT := 3.0
const RAMP_ANGLE := 18.0
## The ice's and the concrete's PhysicsMaterial friction.
const ICE_FRICTION := 0.05
const CONCRETE_FRICTION := 1.0

## Whether the section brings its own floor (off when the course has one).
@export var with_floor := false:
	set(value):
		with_floor = value
		if is_inside_tree():
			rebuild()


func _build() -> void:
	if with_floor:
		CourseGeometry.flat_floor(_geometry, Vector2(24.0, 40.0), 0.0, Vector2(6.0, -10.0))
	_build_bar(Vector3(0.0, 0.0, -8.0))
	_build_ramp(Vector3(4.0, 0.0, 0.0), ICE_FRICTION, Color(0.7, 0.85, 0.95), "IceRamp")
	_build_ramp(Vector3(8.0, 0.0, 0.0), CONCRETE_FRICTION, Color(0.5, 0.5, 0.48), "ConcreteRamp")
	_build_vent(Vector3(12.0, 0.0, -3.0), 3.0)


## A bar across a 3 m lane at [param at] (floor level), a run-up of 8 m before it.
func _build_bar(at: Vector3) -> void:
	var bar := CourseGeometry.box(
		_geometry,
		Vector3(3.0, 0.2, 0.3),
		Transform3D(Basis.IDENTITY, at + Vector3.UP * (BAR_CLEARANCE + 0.1)),
		Color(0.8, 0.3, 0.2),
		"SlideBar"
	)
	for side: float in [-1.6, 1.6]:
		CourseGeometry.step(
			_geometry, BAR_CLEARANCE + 0.2, at + Vector3(side, 0.0, 0.0), Vector2(0.2, 0.3)
		)
	bar.name = "SlideBar"
	add_feature("SlideBar", "slide under 0.9 m", at + Vector3(0.0, 0.0, 8.0))


## A platform [constant RAMP_HEIGHT] high at [param at] and a ramp down from it towards −Z,
## both with [param friction].
func _build_ramp(at: Vector3, friction: float, color: Color, feature: String) -> void:
	var material := PhysicsMaterial.new()
	material.friction = friction
	var platform := CourseGeometry.box(
		_geometry,
		Vector3(2.5, RAMP_HEIGHT, 6.0),
		Transform3D(Basis.IDENTITY, at + Vector3(0.0, RAMP_HEIGHT * 0.5, 3.0)),
		color,
		feature + "Top"
	)
	platform.physics_material_override = material
	var length := RAMP_HEIGHT / sin(deg_to_rad(RAMP_ANGLE))
	var ramp := CourseGeometry.slope(
		_geometry, -RAMP_ANGLE, at + Vector3.UP * RAMP_HEIGHT, length, 2.5
	)
	ramp.name = feature
	ramp.physics_material_override = material
	var text := "%s ramp (friction %.2f)" % ["ice" if friction < 0.5 else "concrete", friction]
	add_feature(feature, text, at + Vector3(0.0, RAMP_HEIGHT, 5.0))


## A vent [constant VENT_CLEARANCE] high, 1 m wide and [param length] long from [param at]
## towards −Z.
func _build_vent(at: Vector3, length: float) -> void:
	var middle := at + Vector3(0.0, 0.0, -length * 0.5)
	for side: float in [-0.7, 0.7]:
		CourseGeometry.step(
			_geometry, VENT_CLEARANCE + 0.6, middle + Vector3(side, 0.0, 0.0), Vector2(0.4, length)
		)
	var top := CourseGeometry.ceiling(_geometry, VENT_CLEARANCE, middle, Vector2(1.8, length))
	top.name = "Vent"
	add_feature("Vent", "crawl (0.6 m)", at + Vector3(0.0, 0.0, 2.0))
