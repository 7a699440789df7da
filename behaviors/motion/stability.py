"""The Stability module (paper section 2.4): keep the ground projection of the centre of mass
inside the support foot's sole polygon.

Two parts:

* generic geometry on any Pinocchio model (:func:`com_in_support_frame`, :func:`polygon_margin`),
  tested on the NAO and on a humanoid of example-robot-data;
* :class:`StabilityController`, the paper's feedback loop: every cycle of single support the
  ground-projected CoM, computed from the measured joint angles and the torso orientation
  estimated from the IMU, is compared with the support sole; while it is outside (or inside by
  less than the margin) the arm on the support side opens step by step, and when the arm is
  fully open the support leg's hip roll and ankle roll tilt the robot over the foot.
  The paper opens the support-side arm because the CoM usually leaves the sole on its inner
  side, toward the kicking leg. A kick across the body can throw it over the outer edge, where
  that arm would push it further out: there the other arm opens instead, and the tilt leans
  the robot back inward.

Frames: the support frame is the support sole frame (origin on the sole's bottom face, x toward
the toes, z up out of the sole); polygons are (N, 2) counter-clockwise corners in metres.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin


def com_in_support_frame(model: pin.Model, data: pin.Data, q: np.ndarray,
                         sole_frame_id: int) -> np.ndarray:
    """Centre of mass (m) in the sole frame `sole_frame_id`, for configuration q.

    q's free-flyer rotation should be the torso orientation in a gravity-aligned frame; the
    result is then re-expressed in a frame at the sole with z up (the sole's yaw kept), so its
    x, y are the ground projection relative to the sole even when the sole is not flat.
    """
    com_world = pin.centerOfMass(model, data, q)
    pin.updateFramePlacements(model, data)
    sole = data.oMf[sole_frame_id]
    forward = sole.rotation[:, 0].copy()
    forward[2] = 0.0
    norm = np.linalg.norm(forward)
    forward = forward / norm if norm > 1e-9 else np.array([1.0, 0.0, 0.0])
    left = np.array([-forward[1], forward[0], 0.0])
    offset = com_world - sole.translation
    return np.array([offset @ forward, offset @ left, offset[2]])


def ankle_strategy(joints: np.ndarray, support: str, roll_pitch: tuple[float, float],
                   rate_radps: np.ndarray, gain: float, damping_s: float,
                   weight: float = 1.0) -> np.ndarray:
    """Not in the paper: turn the support ankle against the torso's measured tilt (IMU roll
    and pitch, rad, times `gain`) and its rate (rad/s, torso frame, times `damping_s`), scaled
    by `weight`. `joints` (24, rad) is changed in place and returned."""
    from agent.interface import JOINT_INDEX

    roll, pitch = roll_pitch
    prefix = "L" if support == "left" else "R"
    joints[JOINT_INDEX[prefix + "AnkleRoll"]] += weight * (gain * roll + damping_s * rate_radps[0])
    joints[JOINT_INDEX[prefix + "AnklePitch"]] += weight * (gain * pitch + damping_s * rate_radps[1])
    return joints


def polygon_margin(point, polygon: np.ndarray) -> float:
    """Signed distance (m) from `point` (x, y) to the boundary of the convex CCW `polygon`:
    positive inside (distance to the nearest edge), negative outside."""
    p = np.asarray(point, dtype=float)[:2]
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    edge = b - a
    length = np.linalg.norm(edge, axis=1)
    # Signed distance to each edge's supporting line (inward normal for CCW order).
    inward = np.stack([-edge[:, 1], edge[:, 0]], axis=1) / length[:, None]
    line_distance = ((p - a) * inward).sum(axis=1)
    if np.all(line_distance >= 0.0):
        return float(line_distance.min())
    s = np.clip(((p - a) * edge).sum(axis=1) / length ** 2, 0.0, 1.0)
    nearest = a + s[:, None] * edge
    return -float(np.linalg.norm(nearest - p, axis=1).min())


def _turn(a, b, c) -> float:
    """z of (b - a) x (c - a): positive for a left (counter-clockwise) turn."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull of (N, 2) points (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, dtype=float)))
    if len(pts) <= 2:
        return np.array(pts)

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2 and _turn(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]

    return np.array(half(pts) + half(reversed(pts)))


@dataclass(frozen=True)
class StabilityLimits:
    """Tuning of the feedback loop (configs/kick.yaml, `stability`)."""

    required_margin_m: float  # the CoM must be at least this far inside the sole
    release_margin_m: float  # above this the corrections are slowly released
    arm_step_rad: float  # arm opening per cycle while unstable
    arm_max_rad: float
    tilt_step_rad: float  # hip/ankle roll tilt per cycle once the arm is fully open
    tilt_max_rad: float
    release_fraction: float  # of the corrections removed per cycle when stable


@dataclass
class StabilityCorrection:
    """Joint offsets (rad) to add to the planned targets this cycle, and the margin (m).

    arm_opening_rad > 0 opens the support-side arm, < 0 the other arm; tilt_rad is added to the
    support leg's hip roll and ankle roll (positive moves the CoM toward +y)."""

    arm_opening_rad: float = 0.0
    tilt_rad: float = 0.0
    margin_m: float = 0.0
    com_xy_m: tuple[float, float] = (0.0, 0.0)


class StabilityController:
    """The paper's arm-opening and hip/ankle-roll correction, one step per cycle."""

    def __init__(self, limits: StabilityLimits) -> None:
        self.limits = limits
        self.reset()

    def reset(self) -> None:
        self._arm, self._tilt = 0.0, 0.0
        self.correction = StabilityCorrection()

    def update(self, com_xy: np.ndarray, polygon: np.ndarray, toward: float,
               outward: float = 1.0) -> StabilityCorrection:
        """One cycle. `com_xy` is the CoM's ground projection in the support frame, `polygon`
        the support sole there, `toward` the sign (+1 or -1) of the y direction in which the
        CoM must move (toward the support foot's centre), `outward` the sign of y on the
        support foot's outer side (+1 for the left foot)."""
        lim = self.limits
        margin = polygon_margin(com_xy, polygon)
        if margin < lim.required_margin_m:
            arm_sign = toward * outward  # +1: the support-side arm helps, -1: the other one
            if self._arm * arm_sign < lim.arm_max_rad:
                self._arm = float(np.clip(self._arm + lim.arm_step_rad * arm_sign,
                                          -lim.arm_max_rad, lim.arm_max_rad))
            else:
                self._tilt = float(np.clip(self._tilt + lim.tilt_step_rad * toward,
                                           -lim.tilt_max_rad, lim.tilt_max_rad))
        elif margin > lim.release_margin_m:
            keep = 1.0 - lim.release_fraction
            self._arm, self._tilt = self._arm * keep, self._tilt * keep
        self.correction = StabilityCorrection(self._arm, self._tilt, margin,
                                              (float(com_xy[0]), float(com_xy[1])))
        return self.correction
