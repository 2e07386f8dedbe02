@tool
extends RefCounted
## The configuration warnings every parkour ability shares (preloaded by each as
## [code]AbilityWarnings[/code]): its entity is an [UltraPlayer], it
## has the ReceiveInput ability the ability reads, and the states it switches to.
## [codeblock]
## func _get_configuration_warnings() -> PackedStringArray:
##     return super() + AbilityWarnings.of(self, true, [ParkourJumping])
## [/codeblock]

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")


## What is wrong around [param ability] (nothing when it has no entity yet: the component's own
## warning says so): the entity is not an [UltraPlayer]; [param reads_input] and no
## [ParkourReceiveInput] ability; a state of [param targets] missing under the entity.
static func of(
	ability: UltraAbility, reads_input: bool, targets: Array[Script] = []
) -> PackedStringArray:
	var warnings := PackedStringArray()
	var entity := UltraEntity.find_above(ability)
	if entity == null:
		return warnings
	if not entity is UltraPlayer:
		warnings.append(
			"Parkour abilities move an UltraPlayer: the entity is a %s." % entity.get_class()
		)
		return warnings
	if reads_input and not UltraEntity.has_below(entity, ParkourReceiveInput):
		warnings.append("Add a ParkourReceiveInput ability to the player: this ability reads it.")
	for target in targets:
		if not UltraEntity.has_below(entity, target):
			warnings.append(
				(
					"Add a %s state to the player: this ability switches to it."
					% target.get_global_name()
				)
			)
	return warnings
