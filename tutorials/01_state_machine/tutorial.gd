extends Node3D
## Tutorial 01's scene: registers its input actions, shows the capsule's state and abilities, and
## lets the number keys toggle the abilities so you can watch what each one does.

const Capsule := preload("capsule.gd")

## Keys 1–4 toggle the abilities in this order.
const TOGGLE_KEYS: Array[Key] = [KEY_1, KEY_2, KEY_3, KEY_4]
const HELP := """[b]Tutorial 01 — states and abilities[/b]
WASD / left stick: move     Space / A: jump     mouse (click) / right stick: look
Walk off the ledge to fall.  Keys 1–4 toggle the abilities: try moving without Move,
or jumping without ReceiveInput."""

var _history: Array[String] = []

@onready var _capsule: Capsule = %Capsule
@onready var _status: RichTextLabel = %Status


func _ready() -> void:
	UltraInputActions.ensure_registered()
	StateMachine.state_switched.connect(_on_state_switched)
	var first := StateMachine.get_current_state(_capsule)
	if first != null:
		_history.append(String(first.name))


func _process(_delta: float) -> void:
	_status.text = _describe()


func _unhandled_input(event: InputEvent) -> void:
	var key := event as InputEventKey
	if key == null or not key.pressed or key.echo:
		return
	var index := TOGGLE_KEYS.find(key.physical_keycode)
	var abilities := StateMachine.get_abilities(_capsule)
	if index >= 0 and index < abilities.size():
		StateMachine.toggle_ability(_capsule, abilities[index])


## The scripted input `make play` and `make shots` run on a machine without a display.
## [br]Steps: [code]wait[/code] (frames), [code]hold[/code] (actions for [code]frames[/code]),
## [code]shot[/code] (a screenshot name; [code]picture[/code] also saves it for the README).
func tour_steps() -> Array[Dictionary]:
	return [
		{"wait": 20},
		{"shot": "idling", "picture": "res://tutorials/01_state_machine/images/idling.jpg"},
		{"hold": ["move_forward"], "frames": 24},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward"], "frames": 10},
		{"shot": "jumping", "picture": "res://tutorials/01_state_machine/images/jumping.jpg"},
		{"hold": ["move_forward"], "frames": 30},
		{"shot": "falling", "picture": "res://tutorials/01_state_machine/images/falling.jpg"},
		{"wait": 60},
		{"hold": ["move_left"], "frames": 30},
		{"shot": "landed"},
	]


func _describe() -> String:
	var lines: Array[String] = [HELP, ""]
	var state := StateMachine.get_current_state(_capsule)
	lines.append("State: [color=#8eef97][b]%s[/b][/color]" % ("-" if state == null else state.name))
	var abilities: Array[String] = []
	var index := 1
	for ability in StateMachine.get_abilities(_capsule):
		var on := StateMachine.can(_capsule, ability)
		abilities.append(
			(
				"[color=%s]%d %s %s[/color]"
				% ["#ffca5f" if on else "#777777", index, ability.name, "on" if on else "off"]
			)
		)
		index += 1
	lines.append("Abilities: " + "   ".join(abilities))
	lines.append("Last switches: " + "  ".join(_history))
	return "\n".join(lines)


func _on_state_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity != _capsule:
		return
	_history.append(String(switch.to_state.name))
	if _history.size() > 6:
		_history.pop_front()
