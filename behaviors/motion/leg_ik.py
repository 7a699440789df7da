"""Analytic inverse kinematics of the NAO legs: the paper's Inverse Kinematics module (sec. 2.2).

The geometric method of equations (1)-(4), after B-Human's 2011 code release (chapter 5).

Frames and units
----------------
* **Pelvis frame**: origin midway between the two hip joint centres, axes of the torso (x forward,
  y left, z up); the hip joint centres are at (0, +-hip_offset_y, 0) = (0, +-0.05, 0) m.
* **Ankle frame**: the frame of the ankle-roll link (URDF links ``l_ankle`` / ``r_ankle``), origin
  where the ankle pitch and roll axes cross. With all joints at zero it is parallel to the pelvis
  frame and the legs hang straight down; the sole frame is parallel to it, 0.04511 m below.
* **Poses** ("pose12"): the ankle frame in the pelvis frame, given as the first three rows of the
  4x4 homogeneous transform, row-major, 12 Python floats
  ``(r00, r01, r02, x, r10, r11, r12, y, r20, r21, r22, z)`` -- rotation entries and metres.
  :func:`pose12_from` builds one from a 4x4 / 3x4 array or a (position, rotation) pair.
* **Joint angles**: radians, the manufacturer's signs, leg order
  (HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll) = :data:`LEG_JOINTS`.

Method
------
The chain is ``Trans(hip) . Rot(a, q0) . Rx(q1) . Ry(q2) . Trans_z(-thigh) . Ry(q3) .
Trans_z(-tibia) . Ry(q4) . Rx(q5)`` with the HipYawPitch axis ``a = (0, 1, -s) / sqrt(2)`` (s = +1
left, -1 right). Since ``Rot(a, q0) = Rx(s pi/4) Rz(-s q0) Rx(-s pi/4)``, rotating the target by
``Rx(-s pi/4)`` about the hip (eq. (1)) turns the hip into an ordinary yaw-roll-pitch joint.
The hip centre seen from the ankle gives the ankle roll (it must lie in the ankle-pitch plane),
the knee (law of cosines on thigh, tibia and that distance) and the ankle pitch (atan2); the hip
rotation of eq. (3) is then split into yaw, roll and pitch as in eq. (2).

Limits and unreachable targets
------------------------------
The analytic solution is used when it lies within the joint limits (the hyper-extended knee
branch is tried too). Otherwise the result is the nearest solution within the limits -- never
NaN, never an exception for a finite target; the angles are always within the limits and the
residuals are those of the returned angles (FK):

* ``mode="position-first"``: position first, orientation second. When the position is
  reachable it is reached exactly, and the orientation error (the geodesic angle; with a
  ``twist_weight`` other than 1, the twist about the sole normal weighed that many times against
  the tilt of the normal) is minimised over the one-parameter family of exact-position
  solutions: HipYawPitch searched (grid, then golden section), hip roll/pitch and knee
  recomputed from it, ankle pitch/roll the best orientation match within their limits. When it
  is not, the nearest position (bounded least squares from grid seeds), then the same
  orientation search among the hip angles reaching that point.
* ``mode="full"`` (default): the nearest pose in the metric
  ``|dp|^2 + (ORIENTATION_WEIGHT_M_PER_RAD * angle)^2`` (bounded least squares seeded by the
  position-first answer, plus grid seeds far out of reach). The small weight (1 degree ~ 0.17 mm)
  trades at most a fraction of a millimetre of position for orientation.

Off the hot path these take milliseconds (about 1-3 ms near the workspace, up to ~15 ms far
out of it). ``reachable`` is True when the whole pose is reached within
:data:`POSITION_TOLERANCE_M` and :data:`ORIENTATION_TOLERANCE_RAD`.

Shared HipYawPitch
------------------
Both legs are driven by one HipYawPitch motor: :meth:`LegIK.solve_legs` solves the priority leg,
then the other with HipYawPitch fixed to that value (:meth:`LegIK.solve_fixed_hip_yaw_pitch`):
HipRoll, HipPitch and KneePitch put the ankle exactly at its position, AnklePitch and AnkleRoll
align its sole normal (its roll and pitch relative to the pelvis), and the twist about the sole
normal that is left is reported as ``yaw_error_rad``.

The hot path (:meth:`LegIK.solve` on a reachable target) uses only :mod:`math` on floats.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from math import acos, asin, atan2, cos, hypot, isfinite, pi, sin, sqrt
from pathlib import Path
from typing import NamedTuple, Sequence

import numpy as np

from configs import CONFIG_DIR, load_yaml

FIGURES_PATH = CONFIG_DIR / "robot" / "nao_h25_v50.yaml"

LEFT = "left"
RIGHT = "right"
LEGS = (LEFT, RIGHT)
LEG_JOINTS = ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
MODES = ("full", "position-first")

POSITION_TOLERANCE_M = 1e-6
ORIENTATION_TOLERANCE_RAD = 1e-6
ORIENTATION_WEIGHT_M_PER_RAD = 0.01
"""Full-mode metric: one radian of orientation error weighs as much as 1 cm of position error."""

LIMIT_SLACK_RAD = 1e-9  # analytic angles this close outside a limit are clipped onto it
ROTATION_TOLERANCE = 1e-6  # accepted deviation of a target rotation from orthonormal
MAX_TARGET_DISTANCE_M = 100.0  # farther targets are pulled along the ray from the hip

HALF_SQRT2 = math.sqrt(0.5)
TWO_PI = 2.0 * pi


# ----------------------------------------------------------------------------------------------
# Geometry


@dataclass(frozen=True)
class LegGeometry:
    """One leg's dimensions (m) and joint limits (rad, LEG_JOINTS order)."""

    leg: str
    side: float  # +1 left, -1 right
    hip_offset_y: float  # signed y of the hip joint centre in the pelvis frame
    thigh: float  # hip centre to knee axis
    tibia: float  # knee axis to ankle centre
    lower: tuple[float, ...]
    upper: tuple[float, ...]

    @property
    def prefix(self) -> str:
        return "L" if self.side > 0 else "R"

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(self.prefix + j for j in LEG_JOINTS)


def load_leg_geometry(leg: str, figures_path: Path = FIGURES_PATH) -> LegGeometry:
    """Read one leg's geometry and limits from the manufacturer's figures (the URDF's source)."""
    side = _side(leg)
    prefix = "L" if side > 0 else "R"
    joints = {j["name"]: j for j in load_yaml(figures_path)["joints"]}
    leg_joints = [joints[prefix + name] for name in LEG_JOINTS]
    _check_axes(leg_joints, side)
    hip, knee, ankle = leg_joints[0], leg_joints[3], leg_joints[4]
    at_parent = (leg_joints[1], leg_joints[2], leg_joints[5])
    offsets = [v for j in at_parent for v in j["origin_xyz"]] + [hip["origin_xyz"][0]]
    offsets += [v for j in (knee, ankle) for v in j["origin_xyz"][:2]]
    if any(abs(v) > 1e-12 for v in offsets):
        raise ValueError(f"{prefix} leg: the joint offsets are not the NAO's (hip, knee and ankle "
                         f"axes in line below the hip centre)")
    return LegGeometry(
        leg=leg, side=side, hip_offset_y=float(hip["origin_xyz"][1]),
        thigh=-float(knee["origin_xyz"][2]), tibia=-float(ankle["origin_xyz"][2]),
        lower=tuple(float(j["lower"]) for j in leg_joints),
        upper=tuple(float(j["upper"]) for j in leg_joints))


def _check_axes(leg_joints: list[dict], side: float) -> None:
    expected = [(0.0, HALF_SQRT2, -side * HALF_SQRT2), (1, 0, 0), (0, 1, 0), (0, 1, 0), (0, 1, 0),
                (1, 0, 0)]
    for joint, axis in zip(leg_joints, expected):
        a = np.asarray(joint["axis"], float)
        if np.linalg.norm(a / np.linalg.norm(a) - axis) > 1e-5:
            raise ValueError(f"{joint['name']}: axis {joint['axis']} is not the NAO's {axis}")


def _side(leg: str) -> float:
    if leg == LEFT:
        return 1.0
    if leg == RIGHT:
        return -1.0
    raise ValueError(f"leg must be 'left' or 'right', got {leg!r}")


# ----------------------------------------------------------------------------------------------
# Results


class LegSolution(NamedTuple):
    """One leg's IK result. Angles in rad (LEG_JOINTS order), errors in m and rad.

    ``target`` is the requested ankle pose and ``reached`` the one ``angles`` produce (pose12s,
    pelvis frame). ``orientation_error_rad`` is the geodesic angle between their rotations;
    :attr:`tilt_error_rad` splits off the angle between the two sole normals and
    :attr:`yaw_error_rad` the signed twist about the sole normal (reached minus target).
    """

    leg: str
    angles: tuple[float, ...]
    reachable: bool
    position_error_m: float
    orientation_error_rad: float
    reached: tuple[float, ...]
    target: tuple[float, ...]

    @property
    def position_reachable(self) -> bool:
        return self.position_error_m <= POSITION_TOLERANCE_M

    @property
    def tilt_error_rad(self) -> float:
        """Angle between the target's and the reached sole normals (rad)."""
        return _tilt_of(_relative_rotation(self.target, self.reached))

    @property
    def yaw_error_rad(self) -> float:
        """Signed twist about the sole normal, reached minus target (rad, swing-twist split)."""
        return _twist_of(_relative_rotation(self.target, self.reached))

    def joint_angles(self) -> dict[str, float]:
        """Angles by the manufacturer's joint name, e.g. {'LHipYawPitch': ..., ...}."""
        prefix = "L" if self.leg == LEFT else "R"
        return {prefix + name: a for name, a in zip(LEG_JOINTS, self.angles)}


class LegsSolution(NamedTuple):
    """Both legs solved with one shared HipYawPitch angle (rad)."""

    left: LegSolution
    right: LegSolution
    priority: str
    hip_yaw_pitch: float

    @property
    def reachable(self) -> bool:
        return self.left.reachable and self.right.reachable

    @property
    def angles(self) -> tuple[float, ...]:
        """Twelve angles: left leg then right leg, the interface's order."""
        return self.left.angles + self.right.angles


# ----------------------------------------------------------------------------------------------
# Pose helpers


def pose12_from(target, rotation=None) -> tuple[float, ...]:
    """A validated pose12 from a 4x4 or 3x4 transform, 12 numbers, or a position (3,) and an
    optional rotation (3x3, default identity). Raises ValueError for a malformed target."""
    if rotation is not None:
        return _pose12_from_parts(target, rotation)
    try:
        arr = np.asarray(target, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"target must be numbers, got {target!r}") from None
    if arr.shape in ((4, 4), (3, 4)):
        if arr.shape == (4, 4) and not np.allclose(arr[3], (0, 0, 0, 1)):
            raise ValueError(f"a 4x4 target must end with the row (0, 0, 0, 1), got {arr[3]}")
        return _checked_pose12(tuple(arr[:3].ravel().tolist()))
    if arr.shape == (12,):
        return _checked_pose12(tuple(arr.tolist()))
    if arr.shape == (3,):
        return _pose12_from_parts(arr, np.eye(3))
    raise ValueError(f"target must be a 4x4 or 3x4 transform, 12 numbers or a position (3,), "
                     f"got shape {arr.shape}")


def _pose12_from_parts(position, rotation) -> tuple[float, ...]:
    try:
        p = np.asarray(position, dtype=float)
        r = np.asarray(rotation, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("position and rotation must be numbers") from None
    if p.shape != (3,) or r.shape != (3, 3):
        raise ValueError(f"position must have shape (3,) and rotation (3, 3), got {p.shape} "
                         f"and {r.shape}")
    return _checked_pose12(tuple(np.hstack([r, p[:, None]]).ravel().tolist()))


def matrix_from_pose12(pose: Sequence[float]) -> np.ndarray:
    """The 4x4 homogeneous transform of a pose12."""
    m = np.eye(4)
    m[:3] = np.asarray(pose, dtype=float).reshape(3, 4)
    return m


def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> tuple[float, ...]:
    """Rz(yaw) Ry(pitch) Rx(roll) as 9 row-major floats (angles in rad)."""
    cr, sr, cp, sp, cy, sy = cos(roll), sin(roll), cos(pitch), sin(pitch), cos(yaw), sin(yaw)
    return (cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp, cp * sr, cp * cr)


def rpy_from_pose12(pose: Sequence[float]) -> tuple[float, float, float]:
    """(roll, pitch, yaw) in rad with R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r00, r10, r20, r21, r22 = pose[0], pose[4], pose[8], pose[9], pose[10]
    return (atan2(r21, r22), atan2(-r20, hypot(r21, r22)), atan2(r10, r00))


def pose12_from_xyz_rpy(x: float, y: float, z: float, roll: float = 0.0, pitch: float = 0.0,
                        yaw: float = 0.0) -> tuple[float, ...]:
    """Pose12 from a position (m) and roll, pitch, yaw (rad), R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r = rotation_from_rpy(roll, pitch, yaw)
    return _checked_pose12((r[0], r[1], r[2], x, r[3], r[4], r[5], y, r[6], r[7], r[8], z))


def _checked_pose12(t) -> tuple[float, ...]:
    """`t` as a tuple of 12 finite floats whose rotation is orthonormal, else ValueError."""
    if type(t) is not tuple:
        try:
            t = tuple(t)
        except TypeError:
            raise ValueError(f"target must be a sequence of 12 numbers, got {t!r}") from None
    if len(t) != 12:
        raise ValueError(f"target must have 12 numbers (3x4 transform, row-major), got {len(t)}")
    try:
        if not isfinite(sum(t)) and not all(isfinite(v) for v in t):  # sum: fast path
            raise ValueError(f"target must be finite, got {t!r}")
    except TypeError:
        raise ValueError(f"target must be numbers, got {t!r}") from None
    r00, r01, r02, _, r10, r11, r12, _, r20, r21, r22, _ = t
    tol = ROTATION_TOLERANCE
    if (abs(r00 * r00 + r01 * r01 + r02 * r02 - 1.0) > tol
            or abs(r10 * r10 + r11 * r11 + r12 * r12 - 1.0) > tol
            or abs(r00 * r10 + r01 * r11 + r02 * r12) > tol
            or abs(r01 * r12 - r02 * r11 - r20) > tol
            or abs(r02 * r10 - r00 * r12 - r21) > tol
            or abs(r00 * r11 - r01 * r10 - r22) > tol):
        raise ValueError("target rotation is not a rotation matrix (orthonormal, det +1)")
    return t


# ----------------------------------------------------------------------------------------------
# Forward kinematics (math on floats)


def _hip_yaw_rotation(side: float, q0: float) -> tuple[float, ...]:
    """Rotation about the HipYawPitch axis (0, 1, -side)/sqrt(2) by q0, 9 row-major floats."""
    c, sn = cos(q0), sin(q0)
    a = HALF_SQRT2 * sn
    h = 0.5 * (1.0 - c)
    return (c, side * a, a,
            -side * a, c + h, -side * h,
            -a, -side * h, c + h)


def _forward(g: LegGeometry, q: Sequence[float]) -> tuple[float, ...]:
    """Ankle pose12 in the pelvis frame for the six leg angles `q` (rad)."""
    q0, q1, q2, q3, q4, q5 = q
    side = g.side
    # R0 = _hip_yaw_rotation(side, q0), inlined: this function is on the hot path
    a00, sn = cos(q0), sin(q0)
    a02, h = HALF_SQRT2 * sn, 0.5 * (1.0 - a00)
    a01, a10, a11, a12 = side * a02, -side * a02, a00 + h, -side * h
    a20, a21, a22 = -a02, a12, a11
    c1, s1, c5, s5 = cos(q1), sin(q1), cos(q5), sin(q5)
    c2, s2, c23, s23 = cos(q2), sin(q2), cos(q2 + q3), sin(q2 + q3)
    phi = q2 + q3 + q4
    cf, sf = cos(phi), sin(phi)
    # B = Rx(q1) Ry(phi) Rx(q5)
    b01, b02 = sf * s5, sf * c5
    b10, b11, b12 = s1 * sf, c1 * c5 - s1 * cf * s5, -c1 * s5 - s1 * cf * c5
    b20, b21, b22 = -c1 * sf, s1 * c5 + c1 * cf * s5, -s1 * s5 + c1 * cf * c5
    # leg vector in the hip-rolled plane, then Rx(q1)
    wx = -(g.thigh * s2 + g.tibia * s23)
    wz = -(g.thigh * c2 + g.tibia * c23)
    vy, vz = -s1 * wz, c1 * wz
    return (a00 * cf + a01 * b10 + a02 * b20, a00 * b01 + a01 * b11 + a02 * b21,
            a00 * b02 + a01 * b12 + a02 * b22, a00 * wx + a01 * vy + a02 * vz,
            a10 * cf + a11 * b10 + a12 * b20, a10 * b01 + a11 * b11 + a12 * b21,
            a10 * b02 + a11 * b12 + a12 * b22, a10 * wx + a11 * vy + a12 * vz + g.hip_offset_y,
            a20 * cf + a21 * b10 + a22 * b20, a20 * b01 + a21 * b11 + a22 * b21,
            a20 * b02 + a21 * b12 + a22 * b22, a20 * wx + a21 * vy + a22 * vz)


# ----------------------------------------------------------------------------------------------
# Analytic inverse kinematics (math on floats)


def _clamp_unit(x: float) -> float:
    return 1.0 if x > 1.0 else (-1.0 if x < -1.0 else x)


def _wrap(a: float) -> float:
    """Angle in [-pi, pi)."""
    if -pi <= a < pi:
        return a
    return (a + pi) % TWO_PI - pi


def _knee_cosine(g: LegGeometry, distance_sq: float) -> float:
    """cos(KneePitch) for a hip-ankle distance^2 (law of cosines), clamped to [-1, 1]."""
    c = (distance_sq - g.thigh * g.thigh - g.tibia * g.tibia) / (2.0 * g.thigh * g.tibia)
    return 1.0 if c > 1.0 else (-1.0 if c < -1.0 else c)


def _analytic(g: LegGeometry, t: Sequence[float], knee_sign: float) -> tuple[float, ...]:
    """The six angles that put the ankle exactly at pose12 `t` (limits ignored; the knee is
    straightened for a target beyond reach). knee_sign +1: knee bent forward, -1: hyper-extended."""
    r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz = t
    dy = py - g.hip_offset_y
    # hip centre in the ankle frame: -R^T (p - hip)
    hx = -(r00 * px + r10 * dy + r20 * pz)
    hy = -(r01 * px + r11 * dy + r21 * pz)
    hz = -(r02 * px + r12 * dy + r22 * pz)
    # AnkleRoll brings the hip into the ankle-pitch plane (branch with |roll| <= pi/2)
    roll = atan2(-hy, -hz) if hz < 0.0 else atan2(hy, hz)
    cr, sr = cos(roll), sin(roll)
    c3 = _knee_cosine(g, hx * hx + hy * hy + hz * hz)
    knee = knee_sign * acos(c3)
    s3 = sin(knee)
    # AnklePitch: angle of the hip seen from the ankle minus the thigh-tibia triangle's angle
    pitch = _wrap(atan2(-g.thigh * s3, g.tibia + g.thigh * c3) - atan2(hx, sr * hy + cr * hz))
    yaw, hip_roll, hip_pitch = _hip_angles(g.side, t, knee + pitch, cr, sr)
    return (yaw, hip_roll, hip_pitch, knee, pitch, roll)


def _hip_angles(side: float, t: Sequence[float], shank_pitch: float, cr: float, sr: float):
    """HipYawPitch, HipRoll, HipPitch from eqs. (2)-(3): the thigh rotation
    N = R_target Rx(-roll) Ry(-(knee+pitch)), seen in the 45-degree-rotated hip frame,
    M = Rx(-side pi/4) N = Rz(-side yaw) Rx(hip_roll - side pi/4) Ry(hip_pitch).
    (The paper's eq. (2) prints -cx cy for the (3, 1) entry of Rz Rx Ry; it is -cx sy.)"""
    r00, r01, r02, _, r10, r11, r12, _, r20, r21, r22, _ = t
    cp, sp = cos(shank_pitch), sin(shank_pitch)
    # the needed entries of N = R B^T, B = Ry(shank_pitch) Rx(roll)
    spr, sp_c, cp_r, cp_c = sp * sr, sp * cr, cp * sr, cp * cr
    n01, n11, n21 = r01 * cr - r02 * sr, r11 * cr - r12 * sr, r21 * cr - r22 * sr
    n10 = r10 * cp + r11 * spr + r12 * sp_c
    n20 = r20 * cp + r21 * spr + r22 * sp_c
    n12 = -r10 * sp + r11 * cp_r + r12 * cp_c
    n22 = -r20 * sp + r21 * cp_r + r22 * cp_c
    m11 = HALF_SQRT2 * (n11 + side * n21)
    m21 = HALF_SQRT2 * (n21 - side * n11)
    yaw = -side * atan2(-n01, m11)
    hip_roll = asin(_clamp_unit(m21)) + side * (0.25 * pi)
    hip_pitch = atan2(-(n20 - side * n10), n22 - side * n12)
    return yaw, hip_roll, hip_pitch


def _within_limits(g: LegGeometry, q: Sequence[float]) -> tuple[float, ...] | None:
    """`q` clipped onto the limits if it is at most LIMIT_SLACK_RAD outside them, else None."""
    lower, upper = g.lower, g.upper
    if (lower[0] <= q[0] <= upper[0] and lower[1] <= q[1] <= upper[1]
            and lower[2] <= q[2] <= upper[2] and lower[3] <= q[3] <= upper[3]
            and lower[4] <= q[4] <= upper[4] and lower[5] <= q[5] <= upper[5]):
        return q
    out = list(q)
    for i in range(6):
        v = out[i]
        if v < lower[i]:
            if v < lower[i] - LIMIT_SLACK_RAD:
                return None
            out[i] = lower[i]
        elif v > upper[i]:
            if v > upper[i] + LIMIT_SLACK_RAD:
                return None
            out[i] = upper[i]
    return tuple(out)


def _analytic_within_limits(g: LegGeometry, t: Sequence[float]) -> tuple[float, ...] | None:
    """The analytic solution if one knee branch lies within the joint limits, else None."""
    q = _within_limits(g, _analytic(g, t, 1.0))
    if q is None and g.lower[3] < 0.0:
        q = _within_limits(g, _analytic(g, t, -1.0))
    return q


def _position_for_fixed_yaw(g: LegGeometry, t: Sequence[float], yaw: float, knee_sign: float):
    """(HipRoll, HipPitch, KneePitch) putting the ankle at t's position with HipYawPitch = yaw."""
    a = _hip_yaw_rotation(g.side, yaw)
    dx, dy, dz = t[3], t[7] - g.hip_offset_y, t[11]
    ux = a[0] * dx + a[3] * dy + a[6] * dz  # R0^T d
    uy = a[1] * dx + a[4] * dy + a[7] * dz
    uz = a[2] * dx + a[5] * dy + a[8] * dz
    hip_roll = atan2(uy, 0.0 - uz)
    wz = -hypot(uy, uz)
    c3 = _knee_cosine(g, ux * ux + wz * wz)
    knee = knee_sign * acos(c3)
    gamma = atan2(g.tibia * sin(knee), g.thigh + g.tibia * c3)
    hip_pitch = _wrap(atan2(-ux, -wz) - gamma)
    return hip_roll, hip_pitch, knee


def _shank_frame(g: LegGeometry, q0: float, q1: float, phi: float) -> tuple[float, ...]:
    """Rotation R0(q0) Rx(q1) Ry(phi) of the ankle-pitch frame before AnklePitch/Roll, 9 floats."""
    a00, a01, a02, a10, a11, a12, a20, a21, a22 = _hip_yaw_rotation(g.side, q0)
    c1, s1, cf, sf = cos(q1), sin(q1), cos(phi), sin(phi)
    b = (cf, 0.0, sf, s1 * sf, c1, -s1 * cf, -c1 * sf, s1, c1 * cf)
    return (a00 * b[0] + a01 * b[3] + a02 * b[6], a00 * b[1] + a01 * b[4] + a02 * b[7],
            a00 * b[2] + a01 * b[5] + a02 * b[8],
            a10 * b[0] + a11 * b[3] + a12 * b[6], a10 * b[1] + a11 * b[4] + a12 * b[7],
            a10 * b[2] + a11 * b[5] + a12 * b[8],
            a20 * b[0] + a21 * b[3] + a22 * b[6], a20 * b[1] + a21 * b[4] + a22 * b[7],
            a20 * b[2] + a21 * b[5] + a22 * b[8])


def _sole_normal_angles(f: Sequence[float], t: Sequence[float]) -> tuple[float, float]:
    """(AnklePitch, AnkleRoll) aligning the sole normal with t's, from shank frame `f`:
    Ry(pitch) Rx(roll) e_z = f^T n_target."""
    nx_, ny_, nz_ = t[2], t[6], t[10]
    mx = f[0] * nx_ + f[3] * ny_ + f[6] * nz_
    my = f[1] * nx_ + f[4] * ny_ + f[7] * nz_
    mz = f[2] * nx_ + f[5] * ny_ + f[8] * nz_
    return atan2(mx, mz), -asin(_clamp_unit(my))


# ----------------------------------------------------------------------------------------------
# Residuals


def _rotation_angle(t: Sequence[float], r: Sequence[float]) -> float:
    """Geodesic angle (rad) between the rotations of pose12s t and r: that of E = Rt^T R."""
    t00, t01, t02, _, t10, t11, t12, _, t20, t21, t22, _ = t
    r00, r01, r02, _, r10, r11, r12, _, r20, r21, r22, _ = r
    e00 = t00 * r00 + t10 * r10 + t20 * r20
    e01 = t00 * r01 + t10 * r11 + t20 * r21
    e02 = t00 * r02 + t10 * r12 + t20 * r22
    e10 = t01 * r00 + t11 * r10 + t21 * r20
    e11 = t01 * r01 + t11 * r11 + t21 * r21
    e12 = t01 * r02 + t11 * r12 + t21 * r22
    e20 = t02 * r00 + t12 * r10 + t22 * r20
    e21 = t02 * r01 + t12 * r11 + t22 * r21
    e22 = t02 * r02 + t12 * r12 + t22 * r22
    return atan2(0.5 * sqrt((e21 - e12) ** 2 + (e02 - e20) ** 2 + (e10 - e01) ** 2),
                 0.5 * (e00 + e11 + e22 - 1.0))


def _solution(g: LegGeometry, t: Sequence[float], q: Sequence[float]) -> LegSolution:
    """LegSolution of angles `q` (already within limits) for target `t`: FK and residuals."""
    reached = _forward(g, q)
    position_error = hypot(reached[3] - t[3], reached[7] - t[7], reached[11] - t[11])
    angle = _rotation_angle(t, reached)
    reachable = position_error <= POSITION_TOLERANCE_M and angle <= ORIENTATION_TOLERANCE_RAD
    return LegSolution(g.leg, tuple(q), reachable, position_error, angle, reached, tuple(t))


# ----------------------------------------------------------------------------------------------
# The solver


class LegIK:
    """Analytic IK and FK of both NAO legs. Thread-safe (no mutable state)."""

    def __init__(self, figures_path: Path = FIGURES_PATH, twist_weight: float = 1.0) -> None:
        """`twist_weight`: in position-first mode, how much a twist of the sole about its
        normal counts against a tilt of the normal (1: about the geodesic angle)."""
        if not (isfinite(twist_weight) and twist_weight > 0.0):
            raise ValueError(f"twist_weight must be a positive number, got {twist_weight!r}")
        self.geometry = {leg: load_leg_geometry(leg, figures_path) for leg in LEGS}
        self.twist_weight = float(twist_weight)

    def forward(self, leg: str, angles: Sequence[float]) -> tuple[float, ...]:
        """Ankle pose12 (pelvis frame, m) of one leg for its six angles (rad, LEG_JOINTS order)."""
        if len(angles) != 6:
            raise ValueError(f"a leg has 6 joint angles, got {len(angles)}")
        return _forward(self._geometry(leg), angles)

    def solve(self, leg: str, target: Sequence[float], mode: str = "full",
              yaw_window: tuple[float, float] | None = None,
              yaw_hold: float | None = None) -> LegSolution:
        """Six joint angles (rad) putting the `leg`'s ankle frame at `target` (pose12, pelvis
        frame); the nearest solution within limits when it is unreachable (see module doc).

        `yaw_window` (position-first only; rad, lo <= hi): HipYawPitch is kept within it
        where the position can be reached so, e.g. within what its motor can turn in one
        cycle from the last posture: two HipYawPitch values can orient the sole about equally
        well, and a motion solved pose by pose must not jump between them. Within the window
        HipYawPitch goes downhill from `yaw_hold` (default: the window's middle; e.g. the last
        posture's value) and stays there where that orients the sole about as well."""
        g = self.geometry.get(leg) or self._geometry(leg)
        t = _checked_pose12(target)
        if mode != "full" and mode != "position-first":
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        if yaw_window is not None and (mode != "position-first" or not yaw_window[0] <= yaw_window[1]):
            raise ValueError(f"yaw_window needs position-first mode and lo <= hi, got {yaw_window!r}")
        q = _analytic_within_limits(g, t)
        if q is not None and (yaw_window is None or yaw_window[0] <= q[0] <= yaw_window[1]):
            solution = _solution(g, t, q)
            if solution.reachable:
                return solution
        if mode == "full":
            return _nearest_pose(g, t)
        return _position_first(g, t, self.twist_weight, yaw_window, yaw_hold)

    def solve_fixed_hip_yaw_pitch(self, leg: str, target: Sequence[float],
                                  hip_yaw_pitch: float) -> LegSolution:
        """Five joints with HipYawPitch fixed (rad): the position exactly and the sole normal
        (roll, pitch) as closely as the limits allow; the twist left over is `yaw_error_rad`."""
        g = self._geometry(leg)
        t = _checked_pose12(target)
        if not isfinite(hip_yaw_pitch):
            raise ValueError(f"hip_yaw_pitch must be finite, got {hip_yaw_pitch!r}")
        yaw = min(max(float(hip_yaw_pitch), g.lower[0]), g.upper[0])
        return _fixed_yaw_solution(g, t, yaw)

    def solve_legs(self, left_target: Sequence[float], right_target: Sequence[float],
                   priority: str = LEFT, mode: str = "full",
                   yaw_window: tuple[float, float] | None = None,
                   yaw_hold: float | None = None) -> LegsSolution:
        """Both legs with the shared HipYawPitch motor: the `priority` leg is solved fully
        (within `yaw_window`, see :meth:`solve`), the other with HipYawPitch fixed to the
        priority leg's value."""
        targets = {LEFT: left_target, RIGHT: right_target}
        if priority not in LEGS:
            raise ValueError(f"priority must be 'left' or 'right', got {priority!r}")
        other = RIGHT if priority == LEFT else LEFT
        first = self.solve(priority, targets[priority], mode, yaw_window, yaw_hold)
        second = self.solve_fixed_hip_yaw_pitch(other, targets[other], first.angles[0])
        left, right = (first, second) if priority == LEFT else (second, first)
        return LegsSolution(left, right, priority, first.angles[0])

    def _geometry(self, leg: str) -> LegGeometry:
        try:
            return self.geometry[leg]
        except KeyError:
            raise ValueError(f"leg must be 'left' or 'right', got {leg!r}") from None


def _fixed_yaw_solution(g: LegGeometry, t: Sequence[float], yaw: float) -> LegSolution:
    """Analytic five-joint solution (exact position, aligned sole normal) if within limits."""
    for knee_sign in (1.0, -1.0) if g.lower[3] < 0.0 else (1.0,):
        hip_roll, hip_pitch, knee = _position_for_fixed_yaw(g, t, yaw, knee_sign)
        f = _shank_frame(g, yaw, hip_roll, hip_pitch + knee)
        pitch, roll = _sole_normal_angles(f, t)
        q = _within_limits(g, (yaw, hip_roll, hip_pitch, knee, pitch, roll))
        if q is not None:
            solution = _solution(g, t, q)
            if solution.position_reachable and solution.tilt_error_rad <= ORIENTATION_TOLERANCE_RAD:
                return solution
    return _nearest_with_fixed_yaw(g, t, yaw)


# ----------------------------------------------------------------------------------------------
# Nearest solutions within limits (numpy; off the hot path)


def _position_jacobian(g: LegGeometry, q: Sequence[float]):
    """(pose12, joint axes in the pelvis frame (6 x 3 floats), position Jacobian (3, 6)) at q."""
    pose = _forward(g, q)
    a00, a01, a02, a10, a11, a12, a20, a21, a22 = _hip_yaw_rotation(g.side, q[0])
    c1, s1, c2, s2 = cos(q[1]), sin(q[1]), cos(q[2]), sin(q[2])
    phi = q[2] + q[3] + q[4]
    cf, sf = cos(phi), sin(phi)
    # columns of A = R0 Rx(q1): x, y (the pitch axis), z
    ax, ay, az = (a00, a10, a20), (a01 * c1 + a02 * s1, a11 * c1 + a12 * s1, a21 * c1 + a22 * s1), \
        (a02 * c1 - a01 * s1, a12 * c1 - a11 * s1, a22 * c1 - a21 * s1)
    roll_axis = tuple(ax[i] * cf - az[i] * sf for i in range(3))
    yaw_axis = (0.0, HALF_SQRT2, -g.side * HALF_SQRT2)
    hip = (0.0, g.hip_offset_y, 0.0)
    knee = tuple(hip[i] - g.thigh * (ax[i] * s2 + az[i] * c2) for i in range(3))
    p = (pose[3], pose[7], pose[11])
    axes = (yaw_axis, ax, ay, ay, ay, roll_axis)
    origins = (hip, hip, hip, knee, p, p)
    columns = [_cross(w, (p[0] - o[0], p[1] - o[1], p[2] - o[2])) for w, o in zip(axes, origins)]
    return pose, axes, np.array(columns).T


def _cross(a, b) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _rotation_log(t: Sequence[float], pose: Sequence[float]) -> tuple[float, float, float]:
    """Rotation vector (rad) of E = R_t^T R for pose12s t (target) and pose (reached)."""
    e = _relative_rotation(t, pose)
    v = (0.5 * (e[7] - e[5]), 0.5 * (e[2] - e[6]), 0.5 * (e[3] - e[1]))
    s = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    c = 0.5 * (e[0] + e[4] + e[8] - 1.0)
    angle = atan2(s, c)
    if angle < 1e-9:
        return v
    if angle < pi - 1e-4:
        k = angle / s
        return (k * v[0], k * v[1], k * v[2])
    # near pi: the axis from the symmetric part (1 - c) a a^T + c I
    diag = (e[0] - c, e[4] - c, e[8] - c)
    i = max(range(3), key=lambda j: diag[j])
    column = [0.5 * (e[3 * r + i] + e[3 * i + r]) - (c if r == i else 0.0) for r in range(3)]
    norm = sqrt(sum(x * x for x in column)) or 1.0
    sign = -1.0 if sum(a * b for a, b in zip(column, v)) < 0.0 else 1.0
    return tuple(sign * angle * x / norm for x in column)


def _relative_rotation(t: Sequence[float], r: Sequence[float]) -> tuple[float, ...]:
    """R_t^T R, 9 row-major floats, for pose12s t and r."""
    rows_t, rows_r = (t[0:3], t[4:7], t[8:11]), (r[0:3], r[4:7], r[8:11])
    return tuple(rows_t[0][i] * rows_r[0][j] + rows_t[1][i] * rows_r[1][j]
                 + rows_t[2][i] * rows_r[2][j] for i in range(3) for j in range(3))


def _tilt_of(e: Sequence[float]) -> float:
    """The angle (rad) by which relative rotation e (9 row-major floats) tilts the z axis."""
    return atan2(hypot(e[2], e[5]), e[8])


def _twist_of(e: Sequence[float]) -> float:
    """The signed twist (rad) of relative rotation e about the z axis (swing-twist split)."""
    return atan2(e[3] - e[1], e[0] + e[4])


def _log_jacobian_rows(e: Sequence[float], pose: Sequence[float], axes) -> list[list[float]]:
    """d log(R_t^T R) / dq (3 rows x 6): Jr^-1(e) R^T axis_i, with Jr^-1 = I + K/2 + c K^2."""
    angle = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
    if angle < 1e-6:
        coef = 1.0 / 12.0
    elif angle > pi - 1e-3:
        coef = 1.0 / (angle * angle)
    else:
        coef = 1.0 / angle ** 2 - (1.0 + cos(angle)) / (2.0 * angle * sin(angle))
    columns = []
    for w in axes:
        u = (pose[0] * w[0] + pose[4] * w[1] + pose[8] * w[2],
             pose[1] * w[0] + pose[5] * w[1] + pose[9] * w[2],
             pose[2] * w[0] + pose[6] * w[1] + pose[10] * w[2])
        eu = e[0] * u[0] + e[1] * u[1] + e[2] * u[2]
        cross = _cross(e, u)
        columns.append([u[i] + 0.5 * cross[i] + coef * (e[i] * eu - angle * angle * u[i])
                        for i in range(3)])
    return [list(row) for row in zip(*columns)]


def _pose_residual(g: LegGeometry, t: Sequence[float], weight: float, q: np.ndarray):
    """Residual [p - p_t, weight * log(R_t^T R)] (6,) and its Jacobian (6, 6) for pose12 t."""
    pose, axes, jac_p = _position_jacobian(g, q)
    err = _rotation_log(t, pose)
    rows = _log_jacobian_rows(err, pose, axes)
    jac = np.empty((6, 6))
    jac[:3] = jac_p
    jac[3:] = rows
    jac[3:] *= weight
    residual = (pose[3] - t[3], pose[7] - t[7], pose[11] - t[11],
                weight * err[0], weight * err[1], weight * err[2])
    return np.array(residual), jac


def _position_residual(g: LegGeometry, t_pos: np.ndarray, q: np.ndarray):
    pose, _, jac_p = _position_jacobian(g, q)
    return np.array((pose[3], pose[7], pose[11])) - t_pos, jac_p


def _box_least_squares(residual, q, lower, upper, free_mask=None, max_iterations=60):
    """Minimise |residual(q)|^2 over lower <= q <= upper; `residual(q)` returns (r, J).

    Projected Levenberg-Marquardt. While the residual is large (cost > NEWTON_COST, a target
    far out of reach) the Gauss-Newton matrix J^T J gets the second-order term
    sum_i r_i Hess(r_i) (finite differences of J), without which convergence is slow. Joints at
    a bound that the step would push outward are held (active set); joints outside `free_mask`
    do not move."""
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    q = np.clip(np.asarray(q, dtype=float), lower, upper)
    movable = np.ones(len(q), bool) if free_mask is None else np.asarray(free_mask, bool)
    r, jac = residual(q)
    cost = float(r @ r)
    damping = 1e-6
    for _ in range(max_iterations):
        grad = jac.T @ r
        blocked = ((q <= lower) & (grad > 0.0)) | ((q >= upper) & (grad < 0.0))
        free = np.flatnonzero(movable & ~blocked)
        if free.size == 0 or cost == 0.0:
            break
        jf = jac[:, free]
        hess = _newton_matrix(residual, q, r, jac, free) if cost > NEWTON_COST else jf.T @ jf
        accepted = False
        while damping < 1e8 and not accepted:
            step = _bounded_step(q, grad, hess, free, damping, lower, upper)
            q_new = np.clip(q + step, lower, upper)
            r_new, jac_new = residual(q_new)
            cost_new = float(r_new @ r_new)
            accepted = cost_new < cost
            if not accepted:
                damping *= 10.0
        if not accepted:
            break
        gain = cost - cost_new
        moved = float(np.abs(q_new - q).max())
        q, r, jac, cost = q_new, r_new, jac_new, cost_new
        damping = max(damping * 0.1, 1e-12)
        if gain <= 1e-12 * cost or moved < 1e-12:
            break
    return q, cost


def _bounded_step(q, grad, hess, free, damping, lower, upper):
    """Damped Newton step on the free joints, holding those it would push out of a bound."""
    index = np.arange(free.size)
    scale = max(float(np.trace(hess)) / free.size, 1e-12)
    while True:
        h = hess[np.ix_(index, index)] + damping * scale * np.eye(index.size)
        step = np.zeros_like(q)
        try:
            step[free[index]] = -np.linalg.solve(h, grad[free[index]])
        except np.linalg.LinAlgError:
            return step
        j = free[index]
        outward = ((q[j] <= lower[j]) & (step[j] < 0.0)) | ((q[j] >= upper[j]) & (step[j] > 0.0))
        if not outward.any() or outward.all():
            return step
        index = index[~outward]


YAW_GRID_POINTS = 25  # position-first: HipYawPitch values tried before the golden section
YAW_WINDOW_GRID_POINTS = 5  # ... within a yaw window (a cycle's turn: a few degrees)
# ... which then narrows the bracket of two grid spacings (0.16 rad) to 1e-5 rad
GOLDEN_SECTION_ITERATIONS = 20
# Within a yaw window the held value (the last posture's, or the checked plan's) is kept unless
# the minimum found orients the sole better by more than this (weighted orientation error, rad)
YAW_HOLD_TOLERANCE_RAD = math.radians(0.25)
# ... and, where the position is out of reach, unless another HipYawPitch in the window misses
# by this much less (m)
YAW_HOLD_MISS_M = 0.001
FAR_COST = 1e-4  # m^2: full-mode cost above which the grid seeds are tried as well
NEWTON_COST = 1e-4  # m^2: above it, the residuals' curvature matters (|r| > 1 cm)


def _newton_matrix(residual, q, r, jac, free, h=1e-7):
    """J^T J + sum_i r_i Hess(r_i) on the free joints (second term by forward differences)."""
    jf = jac[:, free]
    second = np.empty((free.size, free.size))
    for col, k in enumerate(free):
        shifted = q.copy()
        shifted[k] += h
        second[:, col] = ((residual(shifted)[1][:, free] - jf).T @ r) / h
    return jf.T @ jf + 0.5 * (second + second.T)


def _safe_target(g: LegGeometry, t: Sequence[float]) -> tuple[float, ...]:
    """t with its position pulled toward the hip to at most MAX_TARGET_DISTANCE_M (same ray)."""
    dx, dy, dz = t[3], t[7] - g.hip_offset_y, t[11]
    distance = hypot(dx, dy, dz)
    if distance <= MAX_TARGET_DISTANCE_M:
        return tuple(t)
    k = MAX_TARGET_DISTANCE_M / distance
    out = list(t)
    out[3], out[7], out[11] = dx * k, dy * k + g.hip_offset_y, dz * k
    return tuple(out)


def forward_batch(g: LegGeometry, angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised FK: rotations (N, 3, 3) and positions (N, 3) of the ankle for angles (N, 6)."""
    q = np.asarray(angles, dtype=float)
    q0, q1, q2, q3, q4, q5 = q.T
    c, sn = np.cos(q0), np.sin(q0)
    a, h, s = HALF_SQRT2 * sn, 0.5 * (1.0 - np.cos(q0)), g.side
    r0 = np.stack([np.stack([c, s * a, a], -1), np.stack([-s * a, c + h, -s * h], -1),
                   np.stack([-a, -s * h, c + h], -1)], -2)
    rx1, ry, rx5 = _batch_rot_x(q1), _batch_rot_y(q2 + q3 + q4), _batch_rot_x(q5)
    rot = r0 @ rx1 @ ry @ rx5
    wx = -(g.thigh * np.sin(q2) + g.tibia * np.sin(q2 + q3))
    wz = -(g.thigh * np.cos(q2) + g.tibia * np.cos(q2 + q3))
    v = np.stack([wx, -np.sin(q1) * wz, np.cos(q1) * wz], -1)
    p = np.einsum("nij,nj->ni", r0, v) + (0.0, g.hip_offset_y, 0.0)
    return rot, p


def _batch_rot_x(a):
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    rows = (np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1))
    return np.stack(rows, -2)


def _batch_rot_y(a):
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    rows = (np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1))
    return np.stack(rows, -2)


def _grid(g: LegGeometry, points_per_joint: Sequence[int]) -> np.ndarray:
    """All combinations of evenly spaced angles within limits, (N, 6)."""
    axes = [np.linspace(lo, hi, n) if n > 1 else np.array([0.5 * (lo + hi)])
            for lo, hi, n in zip(g.lower, g.upper, points_per_joint)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 6)


_GRIDS: dict[tuple[str, tuple[int, ...]], np.ndarray] = {}


def _cached_grid(g: LegGeometry, points_per_joint: tuple[int, ...]):
    key = (g.leg, points_per_joint)
    if key not in _GRIDS:
        grid = _grid(g, points_per_joint)
        _GRIDS[key] = (grid, *forward_batch(g, grid))
    return _GRIDS[key]


def _best_of(candidates: np.ndarray, costs: np.ndarray, count: int) -> list[np.ndarray]:
    order = np.argsort(costs)[:count]
    return [candidates[i] for i in order]


def _nearest_position_angles(g: LegGeometry, t: Sequence[float], q_start: Sequence[float]):
    """Angles within limits whose ankle is nearest to t's position (q4, q5 kept from q_start)."""
    t_pos = np.array((t[3], t[7], t[11]))
    grid, _, grid_p = _cached_grid(g, (7, 5, 7, 7, 1, 1))
    seeds = _best_of(grid, np.sum((grid_p - t_pos) ** 2, axis=1), 3)
    seeds.append(np.clip(np.asarray(q_start, float), g.lower, g.upper))
    mask = (True, True, True, True, False, False)
    best_q, best_cost = None, math.inf
    for seed in seeds:
        seed = np.array(seed)
        seed[4:] = np.clip(q_start[4:], g.lower[4:], g.upper[4:])
        q, cost = _box_least_squares(lambda x: _position_residual(g, t_pos, x), seed,
                                     g.lower, g.upper, mask)
        if cost < best_cost:
            best_q, best_cost = q, cost
    return best_q


def _nearest_pose(g: LegGeometry, t: Sequence[float]) -> LegSolution:
    """Full mode: the angles within limits minimising |dp|^2 + (w angle)^2 (see module doc)."""
    work = _safe_target(g, t)
    weight = ORIENTATION_WEIGHT_M_PER_RAD
    q = _weighted_pose_fit(g, work, [np.array(_position_first(g, work).angles)], weight)
    fit = _solution(g, work, q)
    if fit.position_error_m ** 2 + (weight * fit.orientation_error_rad) ** 2 > FAR_COST:
        # far out of reach other basins exist: try the best configurations of a coarse grid too
        q = _weighted_pose_fit(g, work, [np.array(q)] + _grid_pose_seeds(g, work, 2), weight)
    return _solution(g, t, q)


def _grid_pose_seeds(g: LegGeometry, t: Sequence[float], count: int) -> list[np.ndarray]:
    """The `count` grid configurations nearest to pose t in the full-mode metric."""
    t_rot = np.array(t, dtype=float).reshape(3, 4)[:, :3]
    t_pos = np.array((t[3], t[7], t[11]))
    grid, grid_r, grid_p = _cached_grid(g, (5, 4, 5, 5, 4, 4))
    cosines = np.clip((np.einsum("ij,nij->n", t_rot, grid_r) - 1.0) * 0.5, -1.0, 1.0)
    costs = (np.sum((grid_p - t_pos) ** 2, axis=1)
             + (ORIENTATION_WEIGHT_M_PER_RAD * np.arccos(cosines)) ** 2)
    return _best_of(grid, costs, count)


def _weighted_pose_fit(g: LegGeometry, t: Sequence[float], seeds, weight: float):
    """Angles within limits minimising |dp|^2 + (weight * angle)^2, best over the seeds."""
    best_q, best_cost = None, math.inf
    for seed in seeds:
        q, cost = _box_least_squares(lambda x: _pose_residual(g, t, weight, x),
                                     seed, g.lower, g.upper)
        if cost < best_cost:
            best_q, best_cost = q, cost
    return _clipped(g, best_q)


def _clipped(g: LegGeometry, q) -> tuple[float, ...]:
    return tuple(min(max(float(v), lo), hi) for v, lo, hi in zip(q, g.lower, g.upper))


# --- ankle angles within limits that best match an orientation ---------------------------------


def _best_on_interval(a: float, b: float, lo: float, hi: float) -> float:
    """argmax of a cos x + b sin x over [lo, hi] (hi - lo < 2 pi)."""
    x = atan2(b, a)
    for candidate in (x, x - TWO_PI, x + TWO_PI):
        if lo <= candidate <= hi:
            return candidate
    return lo if a * cos(lo) + b * sin(lo) >= a * cos(hi) + b * sin(hi) else hi


def _ankle_trace(c: Sequence[float], x: float, y: float) -> float:
    """trace(C Ry(x) Rx(y)) for C given as 9 row-major floats."""
    cx, sx, cy, sy = cos(x), sin(x), cos(y), sin(y)
    return (c[0] * cx - c[2] * sx + c[3] * sx * sy + c[4] * cy + c[5] * cx * sy
            + c[6] * sx * cy - c[7] * sy + c[8] * cx * cy)


def _ascend(c, x, y, box, iterations=200):
    """Coordinate ascent of trace(C Ry(x) Rx(y)) within box (xlo, xhi, ylo, yhi)."""
    xlo, xhi, ylo, yhi = box
    c0, _, c2, c3, c4, c5, c6, c7, c8 = c
    for _ in range(iterations):
        sx, cx = sin(x), cos(x)
        a, b = c4 + c6 * sx + c8 * cx, c3 * sx + c5 * cx - c7
        y_new = atan2(b, a)  # _best_on_interval's first answer, inlined: the hot path
        if not ylo <= y_new <= yhi:
            y_new = _best_on_interval(a, b, ylo, yhi)
        sy, cy = sin(y_new), cos(y_new)
        a, b = c0 + c5 * sy + c8 * cy, -c2 + c3 * sy + c6 * cy
        x_new = atan2(b, a)
        if not xlo <= x_new <= xhi:
            x_new = _best_on_interval(a, b, xlo, xhi)
        done = abs(x_new - x) < 1e-13 and abs(y_new - y) < 1e-13
        x, y = x_new, y_new
        if done:
            break
    return x, y


def _best_ankle_angles(c: Sequence[float], start: tuple[float, float], box,
                       extra_starts: bool = True) -> tuple[float, float]:
    """(AnklePitch, AnkleRoll) within box maximising trace(C Ry(pitch) Rx(roll)): C = R_t^T F
    matches the whole rotation, C = e_z (F^T n_t)^T the sole normal only. The ascent starts
    from `start` and, with `extra_starts`, also from the middles of the box's two pitch edges
    (the trace can have a second local maximum inside the box)."""
    xlo, xhi, ylo, yhi = box
    starts = [(min(max(start[0], xlo), xhi), min(max(start[1], ylo), yhi))]
    if extra_starts:
        starts += [(xlo, 0.5 * (ylo + yhi)), (xhi, 0.5 * (ylo + yhi))]
    best, best_value = starts[0], -math.inf
    for x, y in starts:
        x, y = _ascend(c, x, y, box)
        value = _ankle_trace(c, x, y)
        if value > best_value:
            best, best_value = (x, y), value
    return best


def _rotation_product_transposed(t: Sequence[float], f: Sequence[float]) -> tuple[float, ...]:
    """R_t^T F (9 floats) for pose12 t and rotation f (9 floats). Written out: on the hot path."""
    t00, t01, t02, _, t10, t11, t12, _, t20, t21, t22, _ = t
    f00, f01, f02, f10, f11, f12, f20, f21, f22 = f
    return (t00 * f00 + t10 * f10 + t20 * f20, t00 * f01 + t10 * f11 + t20 * f21,
            t00 * f02 + t10 * f12 + t20 * f22,
            t01 * f00 + t11 * f10 + t21 * f20, t01 * f01 + t11 * f11 + t21 * f21,
            t01 * f02 + t11 * f12 + t21 * f22,
            t02 * f00 + t12 * f10 + t22 * f20, t02 * f01 + t12 * f11 + t22 * f21,
            t02 * f02 + t12 * f12 + t22 * f22)


def _normal_alignment_matrix(t: Sequence[float], f: Sequence[float]) -> tuple[float, ...]:
    m = [f[0 + j] * t[2] + f[3 + j] * t[6] + f[6 + j] * t[10] for j in range(3)]
    return (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, m[0], m[1], m[2])


def _ankle_box(g: LegGeometry) -> tuple[float, float, float, float]:
    return (g.lower[4], g.upper[4], g.lower[5], g.upper[5])


def _with_best_ankle(g: LegGeometry, t, q, normal_only: bool,
                     extra_starts: bool = True) -> tuple[float, ...]:
    """q with AnklePitch/Roll replaced by the best orientation match within limits."""
    f = _shank_frame(g, q[0], q[1], q[2] + q[3])
    c = _normal_alignment_matrix(t, f) if normal_only else _rotation_product_transposed(t, f)
    pitch, roll = _best_ankle_angles(c, _sole_normal_angles(f, t), _ankle_box(g), extra_starts)
    return (q[0], q[1], q[2], q[3], pitch, roll)


# --- position-first: exact position, best orientation --------------------------------------------


def _exact_position_angles(g: LegGeometry, t, yaw: float, knee_sign: float):
    """Hip and knee angles within limits reaching t's position with HipYawPitch = yaw, or None."""
    hip_roll, hip_pitch, knee = _position_for_fixed_yaw(g, t, yaw, knee_sign)
    q = _within_limits(g, (yaw, hip_roll, hip_pitch, knee, 0.0, 0.0))
    if q is None:
        return None
    reached = _forward(g, q)
    miss = hypot(reached[3] - t[3], reached[7] - t[7], reached[11] - t[11])
    if miss > 0.1 * POSITION_TOLERANCE_M:
        return None
    return q


def _weighted_orientation_error(t, r, twist_weight: float) -> float:
    """The orientation error (rad) of pose12 r against t: the geodesic angle, or with a
    `twist_weight` other than 1, hypot(twist_weight * twist about the sole normal, tilt of the
    normal)."""
    if twist_weight == 1.0:
        return _rotation_angle(t, r)
    e = _relative_rotation(t, r)
    return hypot(twist_weight * _twist_of(e), _tilt_of(e))


def _orientation_error_for_yaw(g: LegGeometry, t, yaw: float, extra_starts: bool = True,
                               twist_weight: float = 1.0):
    """(orientation error rad, angles) of the best exact-position solution with this
    HipYawPitch, or (inf, None) when the position cannot be reached exactly with it
    (`extra_starts`: see :func:`_best_ankle_angles`; the error as
    :func:`_weighted_orientation_error` weighs it)."""
    best = (math.inf, None)
    for knee_sign in (1.0, -1.0) if g.lower[3] < 0.0 else (1.0,):
        q = _exact_position_angles(g, t, yaw, knee_sign)
        if q is None:
            continue
        q = _with_best_ankle(g, t, q, normal_only=False, extra_starts=extra_starts)
        error = _weighted_orientation_error(t, _forward(g, q), twist_weight)
        if error < best[0]:
            best = (error, q)
    return best


def _golden_section(f, lo: float, hi: float, iterations: int = GOLDEN_SECTION_ITERATIONS):
    """(x, f(x)) minimising f on [lo, hi] (f may be inf where infeasible)."""
    ratio = 0.5 * (sqrt(5.0) - 1.0)
    a, b = lo, hi
    x1, x2 = b - ratio * (b - a), a + ratio * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(iterations):
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - ratio * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + ratio * (b - a)
            f2 = f(x2)
    return (x1, f1) if f1 <= f2 else (x2, f2)


def _position_first(g: LegGeometry, t: Sequence[float], twist_weight: float = 1.0,
                    yaw_window: tuple[float, float] | None = None,
                    yaw_hold: float | None = None) -> LegSolution:
    """Position-first mode: the exact position when it is reachable, HipYawPitch searched for
    the best orientation; else the nearest position, and among the hip angles that reach it
    the one with the best orientation; the ankle joints always give the best orientation they
    can. With `yaw_window`: HipYawPitch within it, at the orientation minimum downhill from
    `yaw_hold` (:func:`_local_exact_position_yaw`, :func:`_held_yaw`), or where the position
    cannot be reached within it, the nearest (:func:`_nearest_within_window`)."""
    work = _safe_target(g, t)
    lo, hi = g.lower[0], g.upper[0]
    points = YAW_GRID_POINTS
    if yaw_window is not None:
        lo = min(max(yaw_window[0], g.lower[0]), g.upper[0])
        hi = max(min(yaw_window[1], g.upper[0]), lo)
        points = YAW_WINDOW_GRID_POINTS
    yaws = np.linspace(lo, hi, points).tolist()
    spacing = max(yaws[1] - yaws[0], 1e-9)
    if yaw_window is not None:
        last = 0.5 * (lo + hi) if yaw_hold is None else min(max(float(yaw_hold), lo), hi)
        error, q = _local_exact_position_yaw(g, work, yaws, last, spacing, twist_weight)
        if q is not None:
            return _solution(g, t, _held_yaw(g, work, last, error, q, twist_weight))
        return _nearest_within_window(g, t, work, (lo, hi), last)
    analytic_yaw = _analytic(g, work, 1.0)[0]
    if lo <= analytic_yaw <= hi:
        yaws.append(analytic_yaw)
    _, q = _best_exact_position_yaw(g, work, yaws, spacing, twist_weight)
    if q is None:
        start = _clipped(g, _analytic(g, work, 1.0))
        nearest = _clipped(g, _nearest_position_angles(g, work, start))
        reached = _forward(g, nearest)
        at_nearest = (work[:3] + (reached[3],) + work[4:7] + (reached[7],) + work[8:11]
                      + (reached[11],))
        local = np.clip(nearest[0] + np.linspace(-0.2, 0.2, 41), g.lower[0], g.upper[0])
        _, q = _best_exact_position_yaw(g, at_nearest, [nearest[0]] + local.tolist(), 0.01,
                                        twist_weight)
        if q is None:
            q = _with_best_ankle(g, work, nearest, normal_only=False)
    return _solution(g, t, q)


def _local_exact_position_yaw(g: LegGeometry, t, yaws: list[float], last: float,
                              spacing: float, twist_weight: float):
    """(orientation error, angles) of the exact-position solution at the orientation
    minimum that HipYawPitch reaches going downhill from `last` over the grid `yaws` (the
    window's), refined by golden section within `spacing`; (inf, None) if no grid value
    reaches the position exactly. Not the window's best: where the leg works at a joint limit
    the error has two minima about as deep, which one is deeper changed with a tenth of a
    degree of pelvis turn, and the best in the window went from one edge to the other every
    cycle (bench kick seed 0, #3 toward -45); downhill from the last value it stays in its
    valley, and follows it at the motor's speed when the valley moves or vanishes."""
    grid = [_orientation_error_for_yaw(g, t, yaw, twist_weight=twist_weight) for yaw in yaws]
    errors = [error for error, _ in grid]
    if not any(math.isfinite(e) for e in errors):
        return math.inf, None
    k = min(range(len(yaws)), key=lambda i: abs(yaws[i] - last))
    if not math.isfinite(errors[k]):
        k = min((i for i in range(len(yaws)) if math.isfinite(errors[i])),
                key=lambda i: abs(yaws[i] - last))
    while True:
        neighbours = [i for i in (k - 1, k + 1) if 0 <= i < len(yaws) and errors[i] < errors[k]]
        if not neighbours:
            break
        k = min(neighbours, key=lambda i: errors[i])
    lo, hi = max(yaws[0], yaws[k] - spacing), min(yaws[-1], yaws[k] + spacing)
    yaw, _ = _golden_section(
        lambda y: _orientation_error_for_yaw(g, t, y, False, twist_weight)[0], lo, hi)
    return min(_orientation_error_for_yaw(g, t, yaw, twist_weight=twist_weight), grid[k],
               key=lambda c: c[0])


def _nearest_within_window(g: LegGeometry, t, work, window: tuple[float, float],
                           last: float) -> LegSolution:
    """Out of reach within the window: the nearest position over HipYawPitch values across
    it, the one nearest the held value `last` (`yaw_hold`: the last posture's, or the checked
    plan's; by default the window's middle) unless another misses by YAW_HOLD_MISS_M less.
    The nearest answer without the window has two branches that miss about equally
    (HipYawPitch -0.09 and 0.59 rad for a raise's end 1 cm out of reach), and taking the
    window's edge nearer to it flipped from edge to edge as the pelvis turned by a tenth of a
    degree (bench kick seed 0, #3 toward -45)."""
    yaws = sorted(np.linspace(window[0], window[1], YAW_WINDOW_GRID_POINTS).tolist() + [last],
                  key=lambda y: abs(y - last))
    best = None
    for yaw in yaws:
        if not window[0] <= yaw <= window[1]:
            continue
        solution = _solution(g, t, _fixed_yaw_solution(g, work, yaw).angles)
        if best is None or solution.position_error_m < best.position_error_m - YAW_HOLD_MISS_M:
            best = solution
    return best


def _held_yaw(g: LegGeometry, t, last: float, best_error: float, best_q, twist_weight: float):
    """The angles with HipYawPitch kept at the held value `last` (`yaw_hold`) when they
    orient the sole within YAW_HOLD_TOLERANCE_RAD of the minimum found in the window, else
    `best_q` (`last` lies in the window, within the joint's limits). Where the leg works at
    a joint limit the orientation error is nearly flat in HipYawPitch, and the best found
    within each window lay at its far edge."""
    error, q = _orientation_error_for_yaw(g, t, last, twist_weight=twist_weight)
    return q if q is not None and error <= best_error + YAW_HOLD_TOLERANCE_RAD else best_q


def _best_exact_position_yaw(g: LegGeometry, t, yaws: Sequence[float], spacing: float,
                             twist_weight: float = 1.0, bounds: tuple[float, float] | None = None):
    """(orientation error, angles) of the best exact-position solution over the HipYawPitch
    values `yaws`, refined by golden section within `spacing` of the best (and within
    `bounds`, by default the joint's limits); (inf, None) if none of them reaches t's
    position within limits."""
    best_yaw, best = None, (math.inf, None)
    for yaw in yaws:
        candidate = _orientation_error_for_yaw(g, t, yaw, twist_weight=twist_weight)
        if candidate[0] < best[0]:
            best_yaw, best = yaw, candidate
    if best_yaw is None:
        return best
    lower, upper = bounds if bounds is not None else (g.lower[0], g.upper[0])
    lo, hi = max(lower, best_yaw - spacing), min(upper, best_yaw + spacing)
    # Within the bracket the ankle ascent from its first start is enough to compare yaws (two
    # thirds of the cost); the yaw found is then solved with all three starts.
    yaw, _ = _golden_section(
        lambda y: _orientation_error_for_yaw(g, t, y, False, twist_weight)[0], lo, hi)
    return min(_orientation_error_for_yaw(g, t, yaw, twist_weight=twist_weight), best,
               key=lambda c: c[0])


def _nearest_with_fixed_yaw(g: LegGeometry, t: Sequence[float], yaw: float) -> LegSolution:
    """HipYawPitch fixed: the nearest position within limits, then the sole normal."""
    work = _safe_target(g, t)
    t_pos = np.array((work[3], work[7], work[11]))
    mask = (False, True, True, True, False, False)
    grid = _grid(g, (1, 7, 7, 7, 1, 1))
    grid[:, 0] = yaw
    seeds = _best_of(grid, np.sum((forward_batch(g, grid)[1] - t_pos) ** 2, axis=1), 2)
    for knee_sign in (1.0, -1.0) if g.lower[3] < 0.0 else (1.0,):
        seeds.append(np.array((yaw, *_position_for_fixed_yaw(g, work, yaw, knee_sign), 0.0, 0.0)))
    best_q, best_cost = None, math.inf
    for seed in seeds:
        q, cost = _box_least_squares(lambda x: _position_residual(g, t_pos, x),
                                     np.clip(seed, g.lower, g.upper), g.lower, g.upper, mask)
        if cost < best_cost:
            best_q, best_cost = q, cost
    return _solution(g, t, _with_best_ankle(g, work, _clipped(g, best_q), normal_only=True))


# ----------------------------------------------------------------------------------------------
# Module-level convenience API (a shared solver)

_DEFAULT: LegIK | None = None


def default_solver() -> LegIK:
    """The shared LegIK on the project's NAO figures."""
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = LegIK()
    return _DEFAULT


def solve_leg(leg: str, target, mode: str = "full", rotation=None) -> LegSolution:
    """IK of one leg; `target` as accepted by :func:`pose12_from` (4x4, 3x4, 12 numbers, or a
    position (m) with `rotation`, default identity), in the pelvis frame."""
    return default_solver().solve(leg, pose12_from(target, rotation), mode)


def solve_legs(left_target, right_target, priority: str = LEFT, mode: str = "full") -> LegsSolution:
    """Both legs with the shared HipYawPitch (see :meth:`LegIK.solve_legs`); targets as for
    :func:`solve_leg` (4x4 or 12 numbers or a position)."""
    return default_solver().solve_legs(pose12_from(left_target), pose12_from(right_target),
                                       priority, mode)


def forward_leg(leg: str, angles) -> np.ndarray:
    """4x4 ankle pose in the pelvis frame for six leg angles (rad)."""
    angles = tuple(np.asarray(angles, dtype=float).tolist())
    return matrix_from_pose12(default_solver().forward(leg, angles))


def leg_joint_names(leg: str) -> tuple[str, ...]:
    """The manufacturer's names of a leg's six joints, e.g. ('LHipYawPitch', ...)."""
    return default_solver()._geometry(leg).joint_names
