"""The active player's walk to the ball, with the kick it is about to play in mind.

Walking straight at the ball, the player ends facing along its approach. In the default match
(seed 0, tree 379361b) 7 of the 10 passes decided went 77 to 123 deg off that heading, beyond
what the omnidirectional kick plays from where the robot stands (the ball straight ahead:
-75 to +75 deg, but for a gap at -60), and 8 were asked beyond the flat-sole kick (1.52 to
2.9 m), whose far kick first walks the ball to its spot: 6 were dropped for an opponent that
came into the line meanwhile. Aimed, the walk ends with the planned kick's direction within
``tolerance_deg`` of the heading, or for a far kick with the ball at its spot and the heading
along the kick, so that the kick is played from where the walk stops. On by default for
passes and shots, not carries (configs/soccer.yaml `approach.aim`, with the measurements).

Frames: the kick frame K (`behaviors.ball_approach`): origin at the ball on the ground, x
axis along the planned kick's direction; poses (x, y m, theta rad). The robot frame is the
ground below the pelvis (x forward, y left).
"""
from __future__ import annotations

import math

import numpy as np

from behaviors.ball_approach import pose_from_waypoint, robot_in_kick_frame
from behaviors.walk.footsteps import relative
from configs.keyframe_schema import OrbitSpec

TIE_M = 0.02  # m: an end spot other than the first is taken only if nearer by more than this


def facing_ball_pose(ball_robot: np.ndarray, stop_distance_m: float) -> tuple[float, float, float]:
    """The robot's pose (x, y m, theta rad) in the frame of the place `stop_distance_m` short
    of the ball on the line from the robot to it, facing the ball (`ball_robot`: robot frame)."""
    distance = float(np.hypot(*ball_robot[:2]))
    bearing = math.atan2(ball_robot[1], ball_robot[0])
    return float(stop_distance_m - distance), 0.0, float(-bearing)


def aimed_heading_rad(facing_k: float, spot_bearing_rad: float, tolerance_rad: float) -> float:
    """The heading (rad, from K's x axis) the approach ends with: the heading at which the
    robot, where it is, would see the ball at its end spot's bearing (`facing_k`: the
    direction from the robot toward the ball, in K; `spot_bearing_rad`: the spot's bearing in
    the robot frame), turned round the ball just far enough that the kick's direction lies
    within `tolerance_rad` of it."""
    return max(-tolerance_rad, min(tolerance_rad, facing_k - spot_bearing_rad))


def aimed_approach_pose(ball_robot: np.ndarray, kick_direction_rad: float, ball_spots,
                        tolerance_rad: float, orbit: OrbitSpec) -> tuple[float, float, float]:
    """The robot's pose (x, y m, theta rad) in the frame of the waypoint it walks to now.

    The end pose has the ball at one of `ball_spots` (robot frame, m: the stop distance
    straight ahead, or a far kick's spot ahead of either foot; the first unless another is
    nearer the robot by more than TIE_M) and the kick direction (`kick_direction_rad`, robot
    frame) within `tolerance_rad` of the heading; while the robot is more than
    `orbit.direct_within_deg` round the ball from it, the waypoint lies on the orbit
    (`behaviors.ball_approach.waypoint`), so that the walk never crosses the ball."""
    return pose_from_waypoint(orbit, *_aimed_end(ball_robot, kick_direction_rad, ball_spots,
                                                 tolerance_rad))


def aimed_end_in_robot_frame(ball_robot: np.ndarray, kick_direction_rad: float, ball_spots,
                             tolerance_rad: float) -> np.ndarray:
    """The approach's end pose (x, y m, theta rad) in the robot frame now."""
    robot_k, end_k = _aimed_end(ball_robot, kick_direction_rad, ball_spots, tolerance_rad)
    return relative(robot_k, end_k)


def _aimed_end(ball_robot, kick_direction_rad: float, ball_spots, tolerance_rad: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """(the robot's pose, the end pose), both in K: of the spots' end poses the first, unless
    another is nearer the robot by more than TIE_M (mirrored spots are equally near a robot
    on the kick's line: the nearer by a hair would flip from cycle to cycle)."""
    ball_robot = np.asarray(ball_robot, float)[:2]
    robot_k = robot_in_kick_frame(ball_robot, -kick_direction_rad)
    facing_k = math.atan2(-robot_k[1], -robot_k[0])  # from the robot toward the ball, in K
    ends = []
    for spot in ball_spots:
        spot = np.asarray(spot, float)
        heading_k = aimed_heading_rad(facing_k, math.atan2(spot[1], spot[0]), tolerance_rad)
        ends.append(robot_in_kick_frame(spot, heading_k))
    distances = [float(np.hypot(*(end[:2] - robot_k[:2]))) for end in ends]
    nearest = 0
    for i in range(1, len(ends)):
        if distances[i] < distances[nearest] - TIE_M:
            nearest = i
    return robot_k, ends[nearest]
