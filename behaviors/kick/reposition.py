"""Not in the paper: where to walk before a kick that cannot be done from here.

The kick is planned in single support from the stance the robot stands in (`planner`); a ball
outside that leg's workspace for the direction asked is refused (a kick straight across the
body needs the kicking foot to start on the far side of the ball, about 12 cm outward of its
stance for a ball ahead of the foot). A kick that is refused for where the ball lies is then
done from a nearby stance: the robot walks so that the ball lies at the ball spot for the
direction (configs/kick.yaml `reposition.ball_spots`: found with the planner, the middle of
each direction's feasible area), and kicks from there.

Frames: the robot frame (ground below the pelvis, x forward, y left, m); the direction of the
kick in degrees from the robot's x axis, positive to the left. `inward` directions are measured
from the kicking foot's forward axis toward the support foot (+90: the right foot kicks to the
left), as in `behaviors.kick.power`; spots are given for the right foot and mirrored for the
left.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from behaviors.ball_approach import robot_in_kick_frame
from configs.kick_schema import RepositionSpec

FEET = ("right", "left")


@dataclass(frozen=True)
class Reposition:
    """A walk before a kick: the foot that will kick, where the ball should then lie (robot
    frame after the walk, m), the walk's target pose relative to the robot now (dx, dy m,
    dtheta rad), and the turn it makes (rad, for kicks beyond ``max_direction_deg``)."""

    foot: str
    ball_spot: np.ndarray
    walk: np.ndarray
    turn_rad: float = 0.0
    # the heading a walk without a turn keeps (rad, in the frame of the first kick request;
    # None: that request's): a second walk after a turn round the ball keeps the turned one
    heading_rad: float | None = None

    @property
    def distance_m(self) -> float:
        return float(np.hypot(self.walk[0], self.walk[1]))

    def pose_from_ball(self, heading_rad: float = 0.0) -> tuple[float, float, float]:
        """The walk's target: the robot's pose (x, y m, theta rad) in a frame at the ball
        whose x axis is the heading of the first kick request, such that the ball then lies at
        the spot. Without a turn the target keeps that heading (or the walk's own
        `self.heading_rad`, when it has one); with one, it turns by `turn_rad` from the
        robot's heading now (`heading_rad`, in the same frame)."""
        if self.turn_rad == 0.0 and self.heading_rad is None:
            return float(-self.ball_spot[0]), float(-self.ball_spot[1]), 0.0
        if self.turn_rad == 0.0:
            x, y, theta = robot_in_kick_frame(self.ball_spot, self.heading_rad)
            return float(x), float(y), float(theta)
        x, y, theta = robot_in_kick_frame(self.ball_spot, heading_rad + self.turn_rad)
        return float(x), float(y), float(theta)


def inward_deg(direction_deg: float, foot: str) -> float:
    """The kick direction measured from `foot`'s forward axis toward the support foot."""
    return direction_deg if foot == "right" else -direction_deg


def for_foot(right_spot_xy, foot: str) -> np.ndarray:
    """A spot given for the right foot (robot frame, m), mirrored across x for the left."""
    x, y = right_spot_xy
    return np.array([float(x), float(y) if foot == "right" else -float(y)])


def ball_spot(spec: RepositionSpec, direction_deg: float, foot: str) -> np.ndarray:
    """Where the ball should lie (robot frame, m) for `foot` to kick toward `direction_deg`:
    the spots interpolated linearly by inward direction, held beyond the last ones."""
    angle = inward_deg(direction_deg, foot)
    angles = [s.inward_deg for s in spec.ball_spots]
    x = float(np.interp(angle, angles, [s.x for s in spec.ball_spots]))
    y = float(np.interp(angle, angles, [s.y for s in spec.ball_spots]))
    return for_foot((x, y), foot)


def long_kick_spot(spec: RepositionSpec, direction_deg: float, foot: str) -> np.ndarray:
    """Where the far kick (`spec.long_kick`) wants the ball for `foot` (robot frame, m): its
    own `ball_spot` (mirrored for the left foot), else the direction's spot."""
    long = spec.long_kick
    if long is None or long.ball_spot is None:
        return ball_spot(spec, direction_deg, foot)
    return for_foot(long.ball_spot, foot)


def long_kick_foot(spec: RepositionSpec, direction_deg: float, foot: str = "auto") -> str:
    """The foot a far kick toward `direction_deg` (robot frame) is walked to: `foot` unless it
    is 'auto'; then, beyond `long_kick.inward_within_deg` of straight ahead, the foot for which
    the kick goes outward (a kick toward the support foot swings the sole across the body and
    loses distance fast: 2.9 m asked, 2.64 m at 5 deg inward, 3.00 at 5 deg outward,
    configs/kick.yaml); else 'auto'."""
    long = spec.long_kick
    if foot != "auto" or long is None or long.inward_within_deg is None \
            or abs(direction_deg) <= long.inward_within_deg:
        return foot
    return "left" if direction_deg > 0 else "right"


def plan_reposition(spec: RepositionSpec, ball_robot: np.ndarray, direction_deg: float,
                    foot: str = "auto", max_direction_deg: float | None = None,
                    spot_right: tuple[float, float] | None = None,
                    tolerance_m: float | None = None,
                    min_inward_deg: float | None = None) -> Reposition | None:
    """The shortest walk that puts the ball (robot frame, m) at a kicking foot's spot, keeping
    the heading; with `foot` 'auto' either foot may kick, but only for kicks at least
    `min_inward_deg` toward its support foot. A kick more than `max_direction_deg` to a side
    (behind the robot) also turns the robot toward it, by as much as brings the direction to
    `max_direction_deg`. None when no foot may, when the walk would be longer than
    `max_walk_m` (`max_turn_walk_m` when it turns), or shorter than the walk's position
    tolerance (the ball is already at a spot: walking cannot help). `max_direction_deg`
    replaces the spec's (a far kick turns until it goes nearly straight), `spot_right` (the
    right foot's, mirrored for the left) the direction's ball spot, `tolerance_m` the
    walk's position tolerance and `min_inward_deg` the spec's (a far kick goes a little
    outward)."""
    if not math.isfinite(direction_deg):
        raise ValueError(f"direction_deg must be a finite number, got {direction_deg!r}")
    max_direction_deg = spec.max_direction_deg if max_direction_deg is None else max_direction_deg
    min_inward_deg = spec.min_inward_deg if min_inward_deg is None else min_inward_deg
    turn_deg = math.copysign(max(0.0, abs(direction_deg) - max_direction_deg), direction_deg)
    kick_deg = direction_deg - turn_deg
    feet = FEET if foot == "auto" else (foot,)
    ball = np.asarray(ball_robot, float)[:2]
    options = []
    for kicking in feet:
        if inward_deg(kick_deg, kicking) < min_inward_deg:
            continue  # that foot's workspace for the kick is too small to walk to
        spot = (ball_spot(spec, kick_deg, kicking) if spot_right is None
                else for_foot(spot_right, kicking))
        if turn_deg == 0.0:
            # walking by (ball - spot) in the robot frame, heading kept, puts the ball at the spot
            options.append(Reposition(kicking, spot, np.append(ball - spot, 0.0)))
            continue
        turn = Reposition(kicking, spot, np.zeros(3), math.radians(turn_deg))
        x, y, theta = turn.pose_from_ball()
        target = np.array([ball[0] + x, ball[1] + y, theta])  # the ball frame is parallel
        options.append(Reposition(kicking, spot, target, turn.turn_rad))
    if not options:
        return None
    best = min(options, key=lambda r: r.distance_m)
    shortest = (spec.position_tolerance_m if tolerance_m is None else tolerance_m) or 0.0
    if best.turn_rad == 0.0 and not shortest <= best.distance_m <= spec.max_walk_m:
        return None
    if best.distance_m > (spec.max_turn_walk_m if best.turn_rad else spec.max_walk_m):
        return None
    return best
