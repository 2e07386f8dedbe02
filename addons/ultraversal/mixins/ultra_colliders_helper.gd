@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraCollidersHelper
extends UltraComponentHelper
## Gives its state a set of colliders [2.3.3]: registered and disabled when the state is ready,
## enabled on enter, disabled on exit, moved whenever the body parts move.
##
## Put it under a state of a body ([CollisionObject3D] entity) and set [member collider_set].
## Body-part transforms come from [method update_slots] (slot → [Transform3D] relative to the
## body); on an [UltraPlayer] it also follows [signal UltraPlayer.body_slots_updated], so the
## model only calls [method UltraPlayer.set_body_slots] after each skeleton update. With no
## model, every slot is the body's origin: a capsule on [constant UltraPlayerCollider.Slot.NONE]
## with an offset works as it is.
## [codeblock]
## Crouching (UltraState)
## └─ Colliders (UltraCollidersHelper)   collider_set = crouching_colliders.tres
## [/codeblock]

const UltraColliderRegistration := preload(
	"res://addons/ultraversal/colliders/ultra_collider_registration.gd"
)
## The colliders this state enables while it is active.
@export var collider_set: UltraPlayerColliderSet:
	set(value):
		var changed := value != collider_set
		collider_set = value
		update_configuration_warnings()
		if changed and _registration != null:
			_register_again()

## The body's shape owners for [member collider_set] ([code]null[/code] before the state is ready).
var registration: UltraColliderRegistration:
	get:
		return _registration
## The last body-part transforms received (slot → [Transform3D] relative to the body): current
## while the state is active (the helper listens to the player's slots only then; on enter it
## takes the player's latest ones).
var slots: Dictionary:
	get:
		return _slots

var _registration: UltraColliderRegistration
var _slots: Dictionary = {}
var _player: UltraPlayer


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"collider_set": UltraBodyFit.Rule.HEIGHT,
	}


## Moves the colliders to [param new_slots] (slot → [Transform3D] relative to the body).
## [br]Only an enabled set moves (its state is active): a disabled one just keeps the slots and
## is brought up to date when its state enters.
func update_slots(new_slots: Dictionary) -> void:
	_slots = new_slots
	if _registration != null and _registration.is_enabled():
		_registration.update(_slots)


func _post_ready() -> void:
	if collider_set == null:
		return
	var body := host.entity as CollisionObject3D
	if body == null:
		UltraPlayerHelper.report(self, "UltraCollidersHelper needs a CollisionObject3D entity")
		return
	_registration = collider_set.register(body)
	_player = body as UltraPlayer
	if _player != null:
		_slots = _player.body_slots
	_registration.update(_slots)
	_registration.disable()


# A new set after ready (the body fit sets its copy): the old shape owners go, the new set's
# come, enabled when the state is active.
func _register_again() -> void:
	var was_enabled := _registration.is_enabled()
	var body := _registration.body
	_registration.unregister()
	_registration = null
	if collider_set == null or not is_instance_valid(body):
		return
	_registration = collider_set.register(body)
	_registration.update(_slots)
	if was_enabled:
		_registration.enable()
	else:
		_registration.disable()


func _pre_enter() -> void:
	if _registration == null:
		return
	# Only the active state's colliders follow the body parts: the others wait disconnected.
	if _player != null:
		_slots = _player.body_slots
		if not _player.body_slots_updated.is_connected(update_slots):
			_player.body_slots_updated.connect(update_slots)
	_registration.update(_slots)
	_registration.enable()


func _post_exit() -> void:
	if _registration != null:
		_registration.disable()
	if _player != null and _player.body_slots_updated.is_connected(update_slots):
		_player.body_slots_updated.disconnect(update_slots)


func _exit_tree() -> void:
	if _player != null and _player.body_slots_updated.is_connected(update_slots):
		_player.body_slots_updated.disconnect(update_slots)
	_player = null
	if _registration != null:
		_registration.unregister()
		_registration = null
	super()


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := PackedStringArray()
	if not candidate_host is UltraState:
		warnings.append("Colliders follow a state's enter and exit: put this under a state.")
	var owner_entity := UltraEntity.find_above(candidate_host)
	if owner_entity != null and not owner_entity is CollisionObject3D:
		warnings.append("The entity must be a CollisionObject3D (the player's CharacterBody3D).")
	if collider_set == null:
		warnings.append("Set Collider Set: the colliders this state enables.")
	return warnings
