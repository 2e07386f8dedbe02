class_name UltraBodyFit
extends RefCounted
## Sizes a player for its rig: from an [UltraRigProportions] and the mannequin's own measures (the
## [code]REFERENCE_*[/code] constants, what every length of the player was tuned for) it computes
## one factor per measure and multiplies each length of the player by the factor of its rule
## (design: docs/DESIGN.md, "Body fit").
##
## The factors ([method factor]):
## [codeblock]
## height = rig.height / REFERENCE_HEIGHT          # the body's size: capsules, rays, reach
## leg    = rig.leg_length / REFERENCE_LEG_LENGTH  # steps, strides, floor rays
## arm    = rig.arm_length / REFERENCE_ARM_LENGTH  # what the hands reach along an edge
## reach  = (rig.shoulder_height + rig.arm_length)
##        / (REFERENCE_SHOULDER_HEIGHT + REFERENCE_ARM_LENGTH)  # the hang below the hands
## ankle  = rig.ankle_height / REFERENCE_ANKLE_HEIGHT  # the feet's targets above the floor
## hip    = rig.hip_height / REFERENCE_HIP_HEIGHT      # the pelvis' drop (crouch, crawl)
## [/codeblock]
## A factor within [constant SNAP_TOLERANCE] of 1 is 1.
## Which length follows which factor is declared by each class, not scattered in code: a script
## (a state, an ability, a helper, a resource) lists its lengths in a static method named
## [constant TABLE]:
## [codeblock]
## static func body_fit_table() -> Dictionary:
##     return {&"check_height": UltraBodyFit.Rule.HEIGHT}
## [/codeblock]
## [method apply] walks the player's nodes and the resources they hold, multiplies every listed
## [float], [Vector2], [Vector3] or [Transform3D] origin, scales shapes
## ([constant SHAPE_SIZES]) and the values of [Curve]s (a gait's bob and swing in metres). A
## resource is never changed in place: each one met is duplicated once per [method apply] (what
## several nodes of the player share stays shared among them) and the copy is set back, so two
## players of different sizes can share one scene and its [code].tres[/code] files.
## [br][br]A rig of the mannequin's measures fits as [b]identity[/b] ([method is_identity]):
## [method apply] then changes nothing at all. Bad measures (a missing bone, a height out of
## [constant MIN_HEIGHT]…[constant MAX_HEIGHT], a factor out of
## [constant MIN_FACTOR]…[constant MAX_FACTOR], NaN) make the fit invalid ([member error]): it
## applies nothing.
## [codeblock]
## var fit := UltraBodyFit.of(UltraRigProportions.of_model(model))
## if fit.is_valid():
##     fit.apply(player)
## print("\n".join(fit.describe()))
## [/codeblock]

## Which factor a length follows.
enum Rule {
	## Not fitted.
	NONE,
	## The rig's height: the body's size (colliders, ray heights, the reach band).
	HEIGHT,
	## The leg's length (hip to knee to ankle): steps, strides, floor rays, bracing feet.
	LEG,
	## The arm's length (shoulder to elbow to wrist).
	ARM,
	## Shoulder height plus arm length: how far below its hands the body hangs.
	REACH,
	## The ankle's height above the floor: the feet's targets.
	ANKLE,
	## The hip joint's height: the pelvis' drop.
	HIP,
	## The rule of the property that led to this resource (a driver chain's constants, a
	## collider's shape): a length in a metres channel, nothing elsewhere.
	INHERIT,
	## A resource fitted by its own table only (a state's ledge data, a helper's driver layer).
	OWN,
}

## The static method a script declares its lengths with: it returns property → [enum Rule].
const TABLE := &"body_fit_table"

## The mannequin's height (metres): the top of its head above its floor.
const REFERENCE_HEIGHT := 1.82
## The mannequin's eyes above its floor, metres.
const REFERENCE_EYE_HEIGHT := 1.72
## The mannequin's leg, hip to knee to ankle, metres.
const REFERENCE_LEG_LENGTH := 0.87
## The mannequin's arm, shoulder to elbow to wrist, metres.
const REFERENCE_ARM_LENGTH := 0.54
## The mannequin's ankle above its floor, metres (the states' [code]ankle_height[/code]).
const REFERENCE_ANKLE_HEIGHT := 0.08
## The mannequin's hip joint above its floor, metres.
const REFERENCE_HIP_HEIGHT := 0.95
## The mannequin's shoulder joint above its floor, metres.
const REFERENCE_SHOULDER_HEIGHT := 1.46

## The shortest rig fitted, metres.
const MIN_HEIGHT := 0.5
## The tallest rig fitted, metres.
const MAX_HEIGHT := 3.0
## The smallest factor fitted (a limb a quarter of the mannequin's); the ankle's may be 0 (a
## foot bone at the sole).
const MIN_FACTOR := 0.25
## The largest factor fitted.
const MAX_FACTOR := 4.0
## A factor this close to 1 is 1: a measure within 2 % of the mannequin's keeps the values as
## tuned (tuned values have margins of more than that; a scripted run stays as it was tuned), and
## a rig whose every factor is 1 fits as identity ([method is_identity]).
const SNAP_TOLERANCE := 0.02

## The sizes of Godot's primitive shapes, scaled by the rule of the property holding the shape.
const SHAPE_SIZES := {
	&"CapsuleShape3D": [&"radius", &"height"],
	&"SphereShape3D": [&"radius"],
	&"BoxShape3D": [&"size"],
	&"CylinderShape3D": [&"radius", &"height"],
	&"SeparationRayShape3D": [&"length"],
}

## How [method describe] shows the rig's measures.
const RIG_LINE := (
	"rig: %.2f m tall, eyes %.2f m, leg %.2f m, arm %.2f m, ankle %.3f m, hip %.2f m,"
	+ " shoulder %.2f m"
)

# Script → its merged table (tables do not change while the game runs).
static var _tables: Dictionary = {}

## The measures this fit was made from.
var proportions: UltraRigProportions
## Why the fit is invalid (empty when it is valid).
var error := ""
## Every value [method apply] changed: "node/property: before → after (rule)".
var changes: PackedStringArray = []

var _factors: Array[float] = []
# Original resource → its fitted copy, for one apply.
var _copies: Dictionary = {}


## The fit of [param rig] against the mannequin; check [method is_valid].
static func of(rig: UltraRigProportions) -> UltraBodyFit:
	var fit := UltraBodyFit.new()
	fit.proportions = rig
	fit._compute()
	return fit


## The fit of [param model]'s rig ([method UltraRigProportions.of_model]).
static func of_model(model: UltraPlayerModel) -> UltraBodyFit:
	return of(UltraRigProportions.of_model(model))


## The factor of [param rule] (1 for [constant Rule.NONE] and [constant Rule.INHERIT], and for
## every rule of an invalid fit).
func factor(rule: Rule) -> float:
	if not is_valid() or rule == Rule.NONE or rule >= Rule.INHERIT:
		return 1.0
	return _factors[rule]


## Whether the measures were good enough to fit ([member error] tells why not).
func is_valid() -> bool:
	return error.is_empty()


## Whether every factor is 1 (each measure within [constant SNAP_TOLERANCE] of the mannequin's):
## the rig is built like the mannequin and [method apply] changes nothing.
func is_identity() -> bool:
	if not is_valid():
		return false
	for rule in range(Rule.HEIGHT, Rule.INHERIT):
		if _factors[rule] != 1.0:
			return false
	return true


## [param value] multiplied by the factor of [param rule]: a [float], each component of a
## [Vector2] or [Vector3], a [Transform3D]'s origin (its basis kept); anything else unchanged.
func fit_value(value: Variant, rule: Rule) -> Variant:
	var k := factor(rule)
	match typeof(value):
		TYPE_FLOAT:
			return (value as float) * k
		TYPE_VECTOR2:
			return (value as Vector2) * k
		TYPE_VECTOR3:
			return (value as Vector3) * k
		TYPE_TRANSFORM3D:
			var t: Transform3D = value
			return Transform3D(t.basis, t.origin * k)
	return value


## Fits [param root] and every node below it (the player, its states, abilities, helpers, the
## model's animators): each length its script declares in [constant TABLE] is multiplied by its
## rule's factor; each resource met on the way is duplicated and fitted the same way, the copy
## set back. Returns how many values changed (0 for an identity or invalid fit: nothing is
## touched). [member changes] lists them.
func apply(root: Node) -> int:
	changes.clear()
	_copies.clear()
	if root == null or not is_valid() or is_identity():
		return 0
	var nodes: Array[Node] = [root]
	nodes.append_array(root.find_children("*", "", true, false))
	for node in nodes:
		var table := table_of(node)
		if table.is_empty():
			continue
		var path := "." if node == root else str(root.get_path_to(node))
		for property: StringName in table:
			_fit_property(node, property, table[property] as Rule, Rule.NONE, path)
	# A node that holds a fitted resource without listing it (a state reading the abilities'
	# ledge data) gets the copy too: no node keeps an original the others replaced.
	for node in nodes:
		_share_copies(node)
	_copies.clear()
	return changes.size()


## The lengths [param object]'s script declares (property → [enum Rule]): what its static
## [code]body_fit_table()[/code] returns, merged over its base scripts' (a subclass declares its
## own lengths and may override an entry); empty without a script or a table. Read once per
## script.
static func table_of(object: Object) -> Dictionary:
	var script := object.get_script() as Script
	if script == null:
		return {}
	if _tables.has(script):
		return _tables[script]
	var chain: Array[Script] = []
	var each := script
	while each != null:
		chain.push_front(each)
		each = each.get_base_script()
	var table := {}
	for link in chain:
		for method: Dictionary in link.get_script_method_list():
			if method["name"] == TABLE:
				var own: Variant = link.call(TABLE)
				if own is Dictionary:
					table.merge(own as Dictionary, true)
				break
	_tables[script] = table
	return table


## The fit in readable lines, for the player maker and a debug print: the measures, the factors
## and, after [method apply], how many values changed.
func describe() -> PackedStringArray:
	var lines := PackedStringArray()
	var rig := proportions
	if rig != null:
		lines.append(RIG_LINE % Array(rig.values()))
	if not is_valid():
		lines.append("body fit: none (%s)" % error)
		return lines
	if is_identity():
		lines.append("body fit: identity (the mannequin's measures: nothing changes)")
		return lines
	lines.append(
		(
			"body fit: height ×%.3f, leg ×%.3f, arm ×%.3f, reach ×%.3f, ankle ×%.3f, hip ×%.3f"
			% [
				factor(Rule.HEIGHT),
				factor(Rule.LEG),
				factor(Rule.ARM),
				factor(Rule.REACH),
				factor(Rule.ANKLE),
				factor(Rule.HIP)
			]
		)
	)
	if not changes.is_empty():
		lines.append("body fit: %d values fitted" % changes.size())
	return lines


func _compute() -> void:
	_factors.resize(Rule.OWN + 1)
	_factors.fill(1.0)
	var rig := proportions
	if rig == null:
		error = "no measures"
		return
	if not rig.missing.is_empty():
		error = "the rig lacks %s" % ", ".join(rig.missing)
		return
	for measure: float in rig.values():
		if not is_finite(measure):
			error = "a measure is not a number"
			return
	if rig.height < MIN_HEIGHT or rig.height > MAX_HEIGHT:
		error = ("a height of %.2f m is out of %.1f…%.1f m" % [rig.height, MIN_HEIGHT, MAX_HEIGHT])
		return
	_factors[Rule.HEIGHT] = rig.height / REFERENCE_HEIGHT
	_factors[Rule.LEG] = rig.leg_length / REFERENCE_LEG_LENGTH
	_factors[Rule.ARM] = rig.arm_length / REFERENCE_ARM_LENGTH
	_factors[Rule.REACH] = (
		(rig.shoulder_height + rig.arm_length) / (REFERENCE_SHOULDER_HEIGHT + REFERENCE_ARM_LENGTH)
	)
	_factors[Rule.ANKLE] = rig.ankle_height / REFERENCE_ANKLE_HEIGHT
	_factors[Rule.HIP] = rig.hip_height / REFERENCE_HIP_HEIGHT
	for rule in range(Rule.HEIGHT, Rule.INHERIT):
		var k := _factors[rule]
		# A foot bone at the sole (ankle 0) is a rig's convention, not a bad measure.
		var low := 0.0 if rule == Rule.ANKLE else MIN_FACTOR
		if not is_finite(k) or k < low or k > MAX_FACTOR:
			error = (
				"the %s factor %.3f is out of %.2f…%.2f"
				% [str(Rule.keys()[rule]).to_lower(), k, MIN_FACTOR, MAX_FACTOR]
			)
			_factors.fill(1.0)
			return
		if absf(k - 1.0) <= SNAP_TOLERANCE:
			_factors[rule] = 1.0


# Fits one property of [param object] by [param rule] ([param incoming]: the rule that led here,
# for INHERIT).
func _fit_property(
	object: Object, property: StringName, rule: Rule, incoming: Rule, path: String
) -> void:
	if rule == Rule.INHERIT:
		rule = incoming
	var value: Variant = object.get(property)
	var where := "%s:%s" % [path, property]
	if value is Resource:
		var fitted := _fitted_resource(value as Resource, rule, where)
		if fitted != value:
			object.set(property, fitted)
	elif value is Array:
		var items := (value as Array).duplicate()
		var changed := false
		for i in items.size():
			var item: Variant = items[i]
			if item is Resource:
				var fitted := _fitted_resource(item as Resource, rule, "%s[%d]" % [where, i])
				changed = changed or fitted != item
				items[i] = fitted
		if changed:
			object.set(property, items)
	elif rule != Rule.NONE and rule != Rule.OWN:
		var fitted: Variant = fit_value(value, rule)
		if fitted != value:
			object.set(property, fitted)
			changes.append("%s: %s → %s (%s)" % [where, value, fitted, _rule_name(rule)])


# The fitted copy of [param resource] (made once per apply), or the resource itself when nothing
# in it is fitted.
func _fitted_resource(resource: Resource, rule: Rule, where: String) -> Resource:
	if _copies.has(resource):
		return _copies[resource]
	var sizes: Array = SHAPE_SIZES.get(StringName(resource.get_class()), [])
	var table := table_of(resource)
	var values_fitted := resource.get_script() == null and _factor_rule(rule)
	var is_curve := resource is Curve and values_fitted
	if table.is_empty() and not is_curve and (sizes.is_empty() or not values_fitted):
		_copies[resource] = resource
		return resource
	var copy := resource.duplicate(false)
	_copies[resource] = copy
	if is_curve:
		_fit_curve(copy as Curve, rule, where)
	elif values_fitted:
		for size: StringName in sizes:
			_fit_property(copy, size, rule, rule, where)
	for property: StringName in table:
		_fit_property(copy, property, table[property] as Rule, rule, where)
	return copy


# Sets the fitted copy in every stored property of [param node] that still holds an original.
func _share_copies(node: Node) -> void:
	for property in node.get_property_list():
		if property["type"] != TYPE_OBJECT or not (property["usage"] & PROPERTY_USAGE_STORAGE):
			continue
		var property_name := StringName(property["name"] as String)
		var value: Variant = node.get(property_name)
		if value is Resource and _copies.has(value) and _copies[value] != value:
			node.set(property_name, _copies[value])


# Multiplies every point's value of [param curve] (a copy) and its tangents by the rule's factor,
# and its value range with them (widened first, narrowed last, so no point is clamped).
func _fit_curve(curve: Curve, rule: Rule, where: String) -> void:
	var k := factor(rule)
	if k == 1.0:
		return
	if k > 1.0:
		curve.max_value *= k
		curve.min_value *= k
	for i in curve.point_count:
		var position := curve.get_point_position(i)
		curve.set_point_value(i, position.y * k)
		curve.set_point_left_tangent(i, curve.get_point_left_tangent(i) * k)
		curve.set_point_right_tangent(i, curve.get_point_right_tangent(i) * k)
	if k < 1.0:
		curve.min_value *= k
		curve.max_value *= k
	changes.append("%s: %d points ×%.3f (%s)" % [where, curve.point_count, k, _rule_name(rule)])


static func _factor_rule(rule: Rule) -> bool:
	return rule != Rule.NONE and rule != Rule.INHERIT and rule != Rule.OWN


static func _rule_name(rule: Rule) -> String:
	return str(Rule.keys()[rule]).to_lower()
