"""Walking around the ball to a kick's ideal alignment: the classic preparation of a keyframe
kick (and of any kick that can only go straight ahead of the foot).

Frames. The **kick frame** K has its origin at the ball's centre on the ground and its x axis
along the kick's target direction; poses in K are (x, y m, theta rad). The robot frame is the
ground below the pelvis (x forward, y left). Aligned, the robot faces along K's x axis with the
ball at the kick's ball spot ahead of the kicking foot (`KickAlignmentSpec`, right foot;
mirrored in y for the left), so its pose in K is minus that spot.

The approach: seen from the ball, the robot stands at some bearing; the aligned pose is at
another. While the two differ by more than ``direct_within_deg`` the robot circles the ball at
``orbit_radius_m``, facing it, toward the aligned side (the waypoint leads it by
``orbit_step_deg``); then it walks straight to the aligned pose. The ball is never in the way.
"""
from __future__ import annotations

import math

import numpy as np

from behaviors.walk.footsteps import relative, wrap_angle
from configs.keyframe_schema import KickAlignmentSpec, OrbitSpec

FEET = ("right", "left")


def ball_seen_from(pose_k: np.ndarray) -> np.ndarray:
    """The ball (K's origin) in the robot frame of a robot at `pose_k` (m)."""
    c, s = math.cos(pose_k[2]), math.sin(pose_k[2])
    return np.array([-(c * pose_k[0] + s * pose_k[1]), -(-s * pose_k[0] + c * pose_k[1])])


def ball_spot(alignment: KickAlignmentSpec, foot: str) -> np.ndarray:
    """Where the ball lies (robot frame, m) when the robot is aligned to kick with `foot`."""
    y = alignment.ball_y_m if foot == "right" else -alignment.ball_y_m
    return np.array([alignment.ball_x_m, y])


def aim_rad(alignment: KickAlignmentSpec, foot: str) -> float:
    """The aligned heading from K's x axis (rad): the kick's bias corrected (mirrored for the
    left foot)."""
    aim = math.radians(alignment.aim_offset_deg)
    return aim if foot == "right" else -aim


def aligned_pose(alignment: KickAlignmentSpec, foot: str) -> np.ndarray:
    """The robot's pose in K when aligned to kick with `foot` (x, y m, theta rad): facing the
    aim, the ball at the spot ahead of the foot."""
    return robot_in_kick_frame(ball_spot(alignment, foot), aim_rad(alignment, foot))


def robot_in_kick_frame(ball_robot: np.ndarray, heading_rad: float) -> np.ndarray:
    """The robot's pose in K from the ball (robot frame, m) and the robot's heading from K's x
    axis (rad)."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    position = -np.array([[c, -s], [s, c]]) @ np.asarray(ball_robot[:2], float)
    return np.array([position[0], position[1], heading_rad])


def bearing_gap(robot_k: np.ndarray, target_k: np.ndarray) -> float:
    """How far (rad, signed) the robot must go around the ball to reach the target's bearing."""
    return wrap_angle(math.atan2(target_k[1], target_k[0]) - math.atan2(robot_k[1], robot_k[0]))


def choose_foot(alignment: KickAlignmentSpec, robot_k: np.ndarray, foot: str = "auto") -> str:
    """`foot`, or with 'auto' the foot whose aligned pose is the shorter way around the ball
    (the right on a tie)."""
    if foot != "auto":
        return foot
    return min(FEET, key=lambda f: abs(bearing_gap(robot_k, aligned_pose(alignment, f))))


def waypoint(spec: OrbitSpec, robot_k: np.ndarray, target_k: np.ndarray) -> np.ndarray:
    """The pose (K) to walk toward now: the target itself once the robot is within
    ``direct_within_deg`` of its bearing, else a point ahead on the orbit, facing the ball."""
    gap = bearing_gap(robot_k, target_k)
    if abs(gap) <= math.radians(spec.direct_within_deg):
        return np.asarray(target_k, float)
    here = math.atan2(robot_k[1], robot_k[0])
    ahead = here + math.copysign(math.radians(spec.orbit_step_deg), gap)
    r = spec.orbit_radius_m
    return np.array([r * math.cos(ahead), r * math.sin(ahead), wrap_angle(ahead + math.pi)])


def pose_from_waypoint(spec: OrbitSpec, robot_k: np.ndarray, target_k: np.ndarray
                       ) -> tuple[float, float, float]:
    """The robot's pose (x, y m, theta rad) in the frame of the waypoint toward `target_k`:
    walk_to_pose, given this as its pose estimate, walks to that frame's origin."""
    x, y, theta = relative(waypoint(spec, robot_k, target_k), robot_k)
    return float(x), float(y), float(theta)


def alignment_error(alignment: KickAlignmentSpec, ball_robot: np.ndarray, heading_rad: float,
                    foot: str, fraction: float = 1.0) -> str | None:
    """None when aligned to kick with `foot` (ball in the window, heading within tolerance of
    the aim; both scaled by `fraction`), else what is off. `heading_rad`: the robot's heading
    from the kick direction."""
    offset = np.asarray(ball_robot, float)[:2] - ball_spot(alignment, foot)
    off_aim = wrap_angle(heading_rad - aim_rad(alignment, foot))
    problems = []
    window_x, window_y = fraction * alignment.window_x_m, fraction * alignment.window_y_m
    tolerance = fraction * alignment.angle_tolerance_deg
    if abs(offset[0]) > window_x:
        problems.append(f"ball {offset[0]:+.3f} m off in x (window {window_x:g} m)")
    if abs(offset[1]) > window_y:
        problems.append(f"ball {offset[1]:+.3f} m off in y (window {window_y:g} m)")
    if abs(math.degrees(off_aim)) > tolerance:
        problems.append(f"heading {math.degrees(off_aim):+.1f} deg off the aim "
                        f"(tolerance {tolerance:g} deg)")
    return "; ".join(problems) or None
