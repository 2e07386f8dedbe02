@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraPlayerHelper
extends UltraComponentHelper
## Base of the helpers that work on an [UltraPlayer] entity: gives them [member player], a
## warning when the entity is something else, and [method report] for runtime errors.

## The player this helper's state belongs to ([code]null[/code] when the entity is no
## [UltraPlayer]).
var player: UltraPlayer:
	get:
		return null if host == null else host.entity as UltraPlayer

var _reported_missing_player := false


## Reports [param message] about [param helper] through the StateMachine (the error log and
## [signal error_reported]), prefixed with the helper's path.
static func report(helper: Node, message: String) -> void:
	var text := "%s: %s" % [helper.get_path(), message]
	var server := (
		helper.get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
	)
	if server != null:
		server.report_error(UltraEntity.find_above(helper), text)
	else:
		push_error("[ultraversal] " + text)


## The helpers of [param component] that are (or extend) [param script], in tree order.
static func helpers_of(component: UltraComponent, script: Script) -> Array[UltraComponentHelper]:
	if component == null:
		return [] as Array[UltraComponentHelper]
	return component.find_helpers(script)


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := PackedStringArray()
	var owner_entity := UltraEntity.find_above(candidate_host)
	if owner_entity != null and not owner_entity is UltraPlayer:
		warnings.append("%s works on an UltraPlayer entity only." % helper_name())
	return warnings


## The player, or [code]null[/code] after reporting that the entity is no [UltraPlayer].
func _require_player() -> UltraPlayer:
	var found := player
	if found == null and not _reported_missing_player:
		_reported_missing_player = true
		report(self, "%s needs an UltraPlayer entity" % helper_name())
	return found
