"""The active player's walk to the ball, with the kick it is about to play in mind.

Walking straight at the ball, the player ends facing along its approach; a pass to a teammate
90 to 120 deg off that heading is beyond what the omnidirectional kick plays from where the
robot stands (the ball straight ahead: -75 to +75 deg), so the kick's own walk round the ball
followed, and in the default match (seed 0, tree 379361b) 6 of 10 passes decided were dropped
for an opponent that came into the line meanwhile, 2 to 6 s after the decision. Aimed, the
walk ends facing within ``tolerance_deg`` of the planned kick's direction, so that the kick
is played from where it stops.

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


def facing_ball_pose(ball_robot: np.ndarray, stop_distance_m: float) -> tuple[float, float, float]:
    """The robot's pose (x, y m, theta rad) in the frame of the place `stop_distance_m` short
    of the ball on the line from the robot to it, facing the ball (`ball_robot`: robot frame)."""
    distance = float(np.hypot(*ball_robot[:2]))
    bearing = math.atan2(ball_robot[1], ball_robot[0])
    return float(stop_distance_m - distance), 0.0, float(-bearing)


def aimed_heading_rad(facing_k: float, tolerance_rad: float) -> float:
    """The heading (rad, from K's x axis) the approach ends with: the robot's heading were it
    to face the ball from where it is (`facing_k`), turned round the ball just far enough that
    the kick's direction lies within `tolerance_rad` of it."""
    return max(-tolerance_rad, min(tolerance_rad, facing_k))


def aimed_approach_pose(ball_robot: np.ndarray, kick_direction_rad: float, ball_spots,
                        tolerance_rad: float, orbit: OrbitSpec) -> tuple[float, float, float]:
    """The robot's pose (x, y m, theta rad) in the frame of the waypoint it walks to now.

    The end pose has the ball at one of `ball_spots` (robot frame, m: the stop distance
    straight ahead, or a far kick's spot ahead of either foot; the one nearer the robot) and
    the kick direction (`kick_direction_rad`, robot frame) within `tolerance_rad` of the
    heading; while the robot is more than `orbit.direct_within_deg` round the ball from it,
    the waypoint lies on the orbit (`behaviors.ball_approach.waypoint`), so that the walk
    never crosses the ball."""
    return pose_from_waypoint(orbit, *_aimed_end(ball_robot, kick_direction_rad, ball_spots,
                                                 tolerance_rad))


def aimed_end_in_robot_frame(ball_robot: np.ndarray, kick_direction_rad: float, ball_spots,
                             tolerance_rad: float) -> np.ndarray:
    """The approach's end pose (x, y m, theta rad) in the robot frame now."""
    robot_k, end_k = _aimed_end(ball_robot, kick_direction_rad, ball_spots, tolerance_rad)
    return relative(robot_k, end_k)


def _aimed_end(ball_robot, kick_direction_rad: float, ball_spots, tolerance_rad: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """(the robot's pose, the end pose), both in K."""
    ball_robot = np.asarray(ball_robot, float)[:2]
    robot_k = robot_in_kick_frame(ball_robot, -kick_direction_rad)
    facing_k = math.atan2(-robot_k[1], -robot_k[0])  # from the robot toward the ball, in K
    heading_k = aimed_heading_rad(facing_k, tolerance_rad)
    ends = [robot_in_kick_frame(np.asarray(spot, float), heading_k) for spot in ball_spots]
    end_k = min(ends, key=lambda end: float(np.hypot(*(end[:2] - robot_k[:2]))))
    return robot_k, end_k
