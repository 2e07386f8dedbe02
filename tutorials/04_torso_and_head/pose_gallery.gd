extends Node3D
## The pose gallery: the seven poses of the thesis' figures 2.5 and 2.7, each on its own copy of
## the real mannequin, side by side, for one picture ([code]images/pose_gallery.jpg[/code]).
##
## The mannequins are the children of [code]%Mannequins[/code], in the order of
## [method ThesisPoses.all_poses]; each label under a mannequin names its pose. Every frame each
## mannequin's animators get their pose ([method ThesisPoses.apply]) and its arms hang from the
## shoulders ([method ThesisPoses.hang_arms]).

const ThesisPoses := preload("thesis_poses.gd")

var _poses: Array[ThesisPoses.Pose] = ThesisPoses.all_poses()
var _models: Array[UltraPlayerModel] = []

@onready var _mannequins: Node3D = %Mannequins
@onready var _captions: Node3D = %Captions


func _ready() -> void:
	for child in _mannequins.get_children():
		var model := child as UltraPlayerModel
		if model != null:
			_models.append(model)
	var labels := _captions.get_children()
	for i in mini(labels.size(), _poses.size()):
		var label := labels[i] as Label3D
		if label != null:
			label.text = "%s\n%s" % [_poses[i].title, "\n".join(_poses[i].settings)]


func _process(_delta: float) -> void:
	for i in mini(_models.size(), _poses.size()):
		ThesisPoses.apply(_models[i], _poses[i].values)
		ThesisPoses.hang_arms(_models[i])


## The models showing the poses, in the order of [method ThesisPoses.all_poses].
func models() -> Array[UltraPlayerModel]:
	return _models


## The screenshot tool's steps: let the arms settle, then take the gallery picture.
func tour_steps() -> Array[Dictionary]:
	return [
		{"wait": 6},
		{
			"shot": "pose_gallery",
			"picture": "res://tutorials/04_torso_and_head/images/pose_gallery.jpg",
		},
	]
