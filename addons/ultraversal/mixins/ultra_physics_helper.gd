@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraPhysicsHelper
extends UltraComponentHelper
## The Physics mixin [3.1.6]: moves the body with [method CharacterBody3D.move_and_slide] after
## its state's physics logic.
##
## The state sets [member CharacterBody3D.velocity] in its [code]_component_physics_process[/code];
## this helper runs in the post physics slot and slides the body. States that place the body
## directly (fixed animations such as Vaulting) leave it out: the thesis' hybrid movement.


func _post_physics_process(_delta: float) -> void:
	var body := host.entity as CharacterBody3D
	if body != null:
		body.move_and_slide()


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := PackedStringArray()
	var owner_entity := UltraEntity.find_above(candidate_host)
	if owner_entity != null and not owner_entity is CharacterBody3D:
		warnings.append(
			"Physics moves a CharacterBody3D: the entity is a %s." % owner_entity.get_class()
		)
	return warnings
