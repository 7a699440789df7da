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

from configs.kick_schema import RepositionSpec

FEET = ("right", "left")


@dataclass(frozen=True)
class Reposition:
    """A walk before a kick: the foot that will kick, where the ball should then lie (robot
    frame, m) and the walk's target pose relative to the robot now (dx, dy m, dtheta rad)."""

    foot: str
    ball_spot: np.ndarray
    walk: np.ndarray

    @property
    def distance_m(self) -> float:
        return float(np.hypot(self.walk[0], self.walk[1]))


def inward_deg(direction_deg: float, foot: str) -> float:
    """The kick direction measured from `foot`'s forward axis toward the support foot."""
    return direction_deg if foot == "right" else -direction_deg


def ball_spot(spec: RepositionSpec, direction_deg: float, foot: str) -> np.ndarray:
    """Where the ball should lie (robot frame, m) for `foot` to kick toward `direction_deg`:
    the spots interpolated linearly by inward direction, held beyond the last ones."""
    angle = inward_deg(direction_deg, foot)
    angles = [s.inward_deg for s in spec.ball_spots]
    x = float(np.interp(angle, angles, [s.x for s in spec.ball_spots]))
    y = float(np.interp(angle, angles, [s.y for s in spec.ball_spots]))
    return np.array([x, y if foot == "right" else -y])


def plan_reposition(spec: RepositionSpec, ball_robot: np.ndarray, direction_deg: float,
                    foot: str = "auto") -> Reposition | None:
    """The shortest walk that puts the ball (robot frame, m) at a kicking foot's spot, keeping
    the heading; with `foot` 'auto' either foot may kick, but only for kicks at least
    `min_inward_deg` toward its support foot. None when no foot may, when the walk would be longer
    than `max_walk_m`, or shorter than the walk's position tolerance (the ball is already at
    a spot: walking cannot help)."""
    if not math.isfinite(direction_deg):
        raise ValueError(f"direction_deg must be a finite number, got {direction_deg!r}")
    feet = FEET if foot == "auto" else (foot,)
    ball = np.asarray(ball_robot, float)[:2]
    options = []
    for kicking in feet:
        if inward_deg(direction_deg, kicking) < spec.min_inward_deg:
            continue  # that foot's workspace for the kick is too small to walk to
        spot = ball_spot(spec, direction_deg, kicking)
        # walking by (ball - spot) in the robot frame, heading kept, puts the ball at the spot
        options.append(Reposition(kicking, spot, np.append(ball - spot, 0.0)))
    if not options:
        return None
    best = min(options, key=lambda r: r.distance_m)
    shortest = spec.position_tolerance_m or 0.0
    if not shortest <= best.distance_m <= spec.max_walk_m:
        return None
    return best
