@tool
class_name CourseSection
extends Node3D
## Base of the course sections built in code: a [code]Geometry[/code] node with the blocks, a
## [code]Spawns[/code] node with a [Marker3D] before each feature, and a label over it.
##
## A section builds itself when it enters the tree (also in the editor, where the blocks are not
## saved: the script is the source) and again on [method rebuild]. Subclasses fill in
## [method _build] with [CourseGeometry] calls under [method geometry] and name each feature
## with [method add_feature]:
## [codeblock]
## func _build() -> void:
##     CourseGeometry.step(geometry(), 0.2, Vector3(0, 0, -3), Vector2(2, 1))
##     add_feature("Step20", "step 20 cm", Vector3(0, 0, -1))
## [/codeblock]

## Whether each feature shows its label (a scene that explains the features itself turns it off).
@export var show_labels := true:
	set(value):
		show_labels = value
		if is_inside_tree():
			rebuild()

var _geometry: Node3D
var _spawns: Node3D


func _ready() -> void:
	rebuild()


## Throws the generated blocks and spawn points away and builds the section again.
func rebuild() -> void:
	for node: Node in [_geometry, _spawns]:
		if node != null and is_instance_valid(node):
			remove_child(node)
			node.queue_free()
	_geometry = Node3D.new()
	_geometry.name = "Geometry"
	add_child(_geometry)
	_spawns = Node3D.new()
	_spawns.name = "Spawns"
	add_child(_spawns)
	_build()


## The node the blocks go under (rebuilt by [method rebuild]).
func geometry() -> Node3D:
	return _geometry


## The spawn point [param feature] (a marker's name), global; the section's origin when there is
## no such feature.
func spawn_point(feature: String) -> Vector3:
	var marker := get_node_or_null(NodePath("Spawns/" + feature)) as Marker3D
	return global_position if marker == null else marker.global_position


## Every spawn point's name, in the order they were added.
func spawn_names() -> PackedStringArray:
	var names := PackedStringArray()
	if _spawns != null:
		for child in _spawns.get_children():
			names.append(String(child.name))
	return names


## Adds the spawn point [param feature] at [param spawn] (section space) and a label reading
## [param text] at [param label_offset] from it (above it by default; when
## [member show_labels]).
func add_feature(
	feature: String, text: String, spawn: Vector3, label_offset := Vector3(0.0, 2.2, -0.5)
) -> void:
	add_spawn(feature, spawn)
	if not show_labels:
		return
	var label := Label3D.new()
	label.name = feature + "Label"
	label.text = text
	label.billboard = BaseMaterial3D.BILLBOARD_ENABLED
	label.pixel_size = 0.01
	label.position = spawn + label_offset
	_geometry.add_child(label)


## Adds the spawn point [param feature] at [param at] (section space) without a label.
func add_spawn(feature: String, at: Vector3) -> void:
	var marker := Marker3D.new()
	marker.name = feature
	marker.position = at
	_spawns.add_child(marker)


## Builds the section's blocks and features (override it).
func _build() -> void:
	pass
