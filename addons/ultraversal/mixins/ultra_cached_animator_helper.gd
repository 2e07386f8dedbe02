@tool
@icon("res://addons/ultraversal/icons/animator_helper.svg")
class_name UltraCachedAnimatorHelper
extends UltraAnimatorHelper
## Deprecated: an [UltraAnimatorHelper] under its former name, kept so scenes that use it load.
##
## [UltraAnimatorHelper] itself now remembers its layer tree and each channel's driver between
## frames (and forgets them on an edit, a layer choice or a reset), so this alias adds nothing:
## use [UltraAnimatorHelper] in new scenes.
