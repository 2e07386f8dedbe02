@icon("res://addons/ultraversal/icons/limb_ik.svg")
extends RefCounted
## Analytic IK for a three-bone limb (shoulder–elbow–hand, hip–knee–foot): pure math.
##
## The thesis' solver [2.4.3] in three stages. Stage 1 measures the limb and clamps the limb
## vector to what the two bones can span. Stage 2 places the middle joint with Heron's formula
## on the triangle (upper bone, lower bone, limb vector) and pushes it out along the limb's bend
## vector. Stage 3 decomposes each bone's direction into roll, swing, twist and fold rotations.
## The end bone (hand, foot) is rotated separately, in [enum EndMode] global or local mode.
## [br][br]Every input is sanitised: a target at the root, zero or collinear vectors, and
## NaN/INF components all give a valid pose, never NaN.
## [codeblock]
## var pose := UltraLimbPose.new()
## UltraLimbIK.solve(shoulder, hand_target, 0.28, 0.26, Vector3.BACK, 0.0, 0.0, pose)
## skeleton_hand_position = pose.end
## [/codeblock]

## How the end bone's rotation is read: see [method end_rotation].
enum EndMode {
	## The value is the end bone's rotation in the space the limb is solved in (the model's
	## space; [UltraLimbAnimator] applies it on top of the bone's rest orientation), whatever the
	## lower bone does.
	GLOBAL,
	## The end bone inherits the lower bone; the value is an extra local rotation.
	LOCAL,
}

const UltraLimbPose := preload("res://addons/ultraversal/ik/ultra_limb_pose.gd")

## ε of stage 1: the shortest limb vector is [code]|len_upper − len_lower| + EPSILON[/code].
const EPSILON := 1e-4
## The shortest bone length accepted; shorter (or invalid) lengths are raised to it.
const MIN_BONE_LENGTH := 1e-3
## How far (metres) the end may be from the target and still count as reached.
const REACH_TOLERANCE := 1e-5
## The roll axis of stage 3 (FORWARD, −Z).
const ROLL_AXIS := Vector3(0.0, 0.0, -1.0)
## swing₀ and fold₀ of stage 3 (LEFT, −X).
const HINGE_AXIS := Vector3(-1.0, 0.0, 0.0)
## The direction a limb hangs in its own frame; [code]Q_limb[/code] rotates it onto the limb.
const DOWN := Vector3(0.0, -1.0, 0.0)
## The bend vector used when the given one is zero or invalid (elbow/knee forward).
const DEFAULT_BEND := Vector3(0.0, 0.0, -1.0)

const _TINY_SQUARED := 1e-12


## Solves the limb and writes the result into [param out] (a new pose when null); returns it.
## [br][param root]: where the upper bone starts. [param target]: where the end should be.
## [param len_upper], [param len_lower]: the bone lengths (rest pose).
## [param bend]: the per-limb bend vector, in the frame of a limb hanging DOWN from an
## unrotated torso. [param joint_spin_angle]: extra rotation of the middle joint about the limb
## vector (radians). [param core_yaw]: the torso's yaw, which turns the bend vector with it.
static func solve(
	root: Vector3,
	target: Vector3,
	len_upper: float,
	len_lower: float,
	bend: Vector3,
	joint_spin_angle: float,
	core_yaw: float,
	out: UltraLimbPose = null
) -> UltraLimbPose:
	var pose := out if out != null else UltraLimbPose.new()
	if not root.is_finite():
		root = Vector3.ZERO
	var a := len_upper if is_finite(len_upper) and len_upper > MIN_BONE_LENGTH else MIN_BONE_LENGTH
	var b := len_lower if is_finite(len_lower) and len_lower > MIN_BONE_LENGTH else MIN_BONE_LENGTH

	#region Stage 1: lengths and the clamped limb vector
	## v_limb = target − root
	var v_limb := target - root
	if not v_limb.is_finite():
		v_limb = DOWN * (a + b)
	var distance := v_limb.length()
	if not is_finite(distance):  # |v| overflows single precision: rescale, keep the direction
		v_limb /= maxf(absf(v_limb.x), maxf(absf(v_limb.y), absf(v_limb.z)))
		distance = INF
	var limb_dir := DOWN
	if distance * distance > _TINY_SQUARED:
		limb_dir = v_limb.normalized()
	## |v_limb| clamped to [|a − b| + ε, a + b]
	var c_min := absf(a - b) + EPSILON
	var c := clampf(distance, c_min, a + b)
	pose.reached = absf(c - distance) <= REACH_TOLERANCE and target.is_finite()
	v_limb = limb_dir * c
	var end := root + v_limb
	#endregion

	#region Stage 2: the middle joint
	## Heron: p = (a + b + c) / 2, S = sqrt(p(p − a)(p − b)(p − c))
	var p := (a + b + c) * 0.5
	var area := sqrt(maxf(p * (p - a) * (p - b) * (p - c), 0.0))
	## h = 2S / c (the elbow's height over the limb vector)
	var h := 2.0 * area / c
	## weight = sqrt(a² − h²) / c, signed: negative when the angle at the root is obtuse
	## (a² + c² < b²), where the foot of the height lies behind the root.
	var along := sqrt(maxf(a * a - h * h, 0.0))
	if a * a + c * c < b * b:
		along = -along
	var weight := along / c
	## elbow_base = lerp(root, end, weight)
	var elbow_base := root.lerp(end, weight)

	if not bend.is_finite() or bend.length_squared() < _TINY_SQUARED:
		bend = DEFAULT_BEND
	if not is_finite(joint_spin_angle):
		joint_spin_angle = 0.0
	if not is_finite(core_yaw):
		core_yaw = 0.0
	## Q_limb rotates DOWN onto v_limb (shortest_arc(DOWN, v_limb), inlined:
	## axis DOWN × v_limb = (−v.z, 0, v.x), w = 1 + DOWN · v_limb = 1 − v.y)
	var q_limb := Quaternion(Vector3.BACK, PI)
	if limb_dir.y < 0.999999:
		q_limb = Quaternion(-limb_dir.z, 0.0, limb_dir.x, 1.0 - limb_dir.y).normalized()
	## Q_spin rotates about v_limb by joint_spin_angle
	var q_spin := Quaternion(limb_dir, joint_spin_angle)
	## Q_root_twist rotates about DOWN by core_yaw (built inverted: by −core_yaw)
	var q_root_twist_inverse := Quaternion(DOWN, -core_yaw)
	## v' = Q_root_twist⁻¹ · v_limb_bend, v'' = Q_limb · v', v''' = Q_spin · v''
	var v_bend := q_spin * (q_limb * (q_root_twist_inverse * bend))
	# Only v'''s part perpendicular to the limb, at unit length, keeps both bone lengths exact.
	var bend_dir := v_bend - limb_dir * limb_dir.dot(v_bend)
	if bend_dir.length_squared() < _TINY_SQUARED:
		bend_dir = any_perpendicular(limb_dir)
	bend_dir = bend_dir.normalized()
	## v_elbow = v''' · h, elbow = elbow_base + v_elbow
	var elbow := elbow_base + bend_dir * h
	#endregion

	#region Stage 3: bone rotations (roll, swing, twist, fold)
	var v_upper := (elbow - root) / a
	var v_lower := (end - elbow) / b
	## upper_roll: about the roll axis, from UP to v_upper projected on the plane ⟂ roll axis
	var projected := Vector3(v_upper.x, v_upper.y, 0.0)
	var roll := 0.0
	if projected.length_squared() > _TINY_SQUARED:
		roll = Vector3.UP.signed_angle_to(projected, ROLL_AXIS)
	var q_roll := Quaternion(ROLL_AXIS, roll)
	## up_after_roll = Q_roll · UP
	var up_after_roll := q_roll * Vector3.UP
	## swing_axis = Q_roll · swing₀; upper_swing from up_after_roll to v_upper about it
	var swing_axis := q_roll * HINGE_AXIS
	var q_swing := Quaternion(swing_axis, up_after_roll.signed_angle_to(v_upper, swing_axis))
	## Q_swing_roll = Q_swing · Q_roll
	var q_swing_roll := q_swing * q_roll
	## twist_ref = Q_swing_roll · FORWARD; twist between the rejections of twist_ref and v_lower
	var twist_ref := q_swing_roll * ROLL_AXIS
	twist_ref -= v_upper * v_upper.dot(twist_ref)
	var lower_rejection := v_lower - v_upper * v_upper.dot(v_lower)
	if lower_rejection.length_squared() < 1e-10:
		# Straight limb: the fold side is the opposite of the bend side.
		lower_rejection = -bend_dir + v_upper * v_upper.dot(bend_dir)
	## Q_twist about UP; Q_upper = Q_swing · Q_roll · Q_twist
	var q_twist := Quaternion(Vector3.UP, twist_ref.signed_angle_to(lower_rejection, v_upper))
	var q_upper := q_swing_roll * q_twist
	## fold_axis = Q_upper · fold₀; fold from v_upper to v_lower about it
	var fold_axis := q_upper * HINGE_AXIS
	var q_fold := Quaternion(fold_axis, v_upper.signed_angle_to(v_lower, fold_axis))
	## lower bone = Q_fold · Q_upper
	var q_lower := q_fold * q_upper
	#endregion

	pose.root = root
	pose.elbow = elbow
	pose.end = end
	pose.bend_direction = bend_dir
	pose.upper_rotation = q_upper.normalized()
	pose.lower_rotation = q_lower.normalized()
	pose.limb_length = c
	return pose


## The end bone's rotation in the limb's space.
## [br]GLOBAL: [param value] itself. LOCAL: [param value] on top of [param lower_rotation]
## (the end bone inherits the lower bone).
static func end_rotation(
	mode: EndMode, lower_rotation: Quaternion, value: Quaternion
) -> Quaternion:
	var rotation := value if mode == EndMode.GLOBAL else lower_rotation * value
	return rotation.normalized() if rotation.is_finite() else lower_rotation


## The solver's frame of a bone along unit [param along] whose next bone folds toward
## [param fold_side] (only its part perpendicular to [param along] counts): [code]+Y[/code] along
## the bone, [code]−Z[/code] toward the fold side, [code]X[/code] the hinge. Stage 3 gives the
## upper bone this frame ([code]fold_side[/code] = the lower bone's direction); the animators
## build it for the rest pose to map the solver's frames onto a rig's own bone frames.
static func bone_frame(along: Vector3, fold_side: Vector3) -> Quaternion:
	var back := along * along.dot(fold_side) - fold_side
	if back.length_squared() < _TINY_SQUARED:
		back = any_perpendicular(along)
	back = back.normalized()
	return Basis(along.cross(back), along, back).get_rotation_quaternion()


## The shortest rotation taking unit vector [param from] onto unit vector [param to]; a half
## turn about a perpendicular axis when they are opposite.
static func shortest_arc(from: Vector3, to: Vector3) -> Quaternion:
	var d := from.dot(to)
	if d < -0.999999:
		return Quaternion(any_perpendicular(from), PI)
	var axis := from.cross(to)
	return Quaternion(axis.x, axis.y, axis.z, 1.0 + d).normalized()


## A unit vector perpendicular to unit vector [param v].
static func any_perpendicular(v: Vector3) -> Vector3:
	var other := Vector3.RIGHT if absf(v.x) < 0.9 else Vector3.BACK
	return v.cross(other).normalized()
