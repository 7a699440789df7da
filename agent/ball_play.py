"""The active player's choice, by a utility a reader can follow: a shot at the open part of
the goal when in range, a pass to an open teammate, or carrying the ball forward.

Each option has a target (field frame, m), a kick distance (m) and a utility; the best one is
played, and its reason (all the utilities) is logged.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.situation import Situation, segment_distance
from behaviors.walk.footsteps import wrap_angle
from configs.soccer_schema import BallPlaySpec

PASS, SHOT, DRIBBLE = "pass", "shot", "dribble"


@dataclass(frozen=True)
class Option:
    kind: str
    target: np.ndarray  # field frame (m)
    distance_m: float  # requested rolling distance of the kick (m)
    utility: float
    receiver: int | None = None
    note: str = ""

    def describe(self) -> str:
        who = f" to #{self.receiver}" if self.receiver is not None else ""
        return f"{self.kind}{who} ({self.utility:.2f}{', ' + self.note if self.note else ''})"


def line_clear(s: Situation, a, b, clearance_m: float, near_m: float = 0.0,
               near_clearance_m: float = 0.0) -> bool:
    """Whether no opponent (as this player sees them) is within `clearance_m` of segment a-b
    (field frame, m) where it is ahead of `a`: the ball rolls from a toward b, and an opponent
    whose centre is behind it is not in its way (in the default match, seed 0, a pass was
    dropped for an opponent 0.2 m behind the ball). Opponents within `near_m` of a count only
    within `near_clearance_m` of the line."""
    a, b = np.asarray(a, float)[:2], np.asarray(b, float)[:2]

    def in_the_way(o) -> bool:
        o = np.asarray(o, float)[:2]
        if float(np.dot(o - a, b - a)) < 0.0:
            return False
        near = float(np.linalg.norm(o - a)) < near_m
        return segment_distance(o, a, b) < (near_clearance_m if near else clearance_m)

    return not any(in_the_way(o) for o in s.opponents)


def _open(s: Situation, a, b, spec: BallPlaySpec) -> bool:
    return line_clear(s, a, b, spec.open_m)


def shot_option(s: Situation, spec: BallPlaySpec) -> Option | None:
    """At the open point of the goal mouth nearest its middle, when within range."""
    goal = s.opponent_goal
    distance = float(np.linalg.norm(goal - s.ball))
    if distance > spec.shot_range_m:
        return None
    half = s.goal_width / 2 - spec.shot_post_margin_m
    points = [np.array([goal[0], y]) for y in np.linspace(-half, half, spec.shot_samples)]
    open_points = [p for p in points if _open(s, s.ball, p, spec)]
    if not open_points:
        return None
    target = min(open_points, key=lambda p: abs(p[1]))
    closed_share = 1.0 - len(open_points) / len(points)
    utility = (spec.shot_utility - spec.shot_distance_weight * distance
               - spec.shot_closed_weight * closed_share)
    # past the line by the margin: a near shot is the flat kick from where the player stands,
    # not the far kick, whose walk to its spot took 15 to 22 s in the default match
    to_target = float(np.linalg.norm(target - s.ball))
    power = min(spec.shot_power_margin * to_target, spec.max_kick_distance_m)
    return Option(SHOT, target, power, utility,
                  note=f"{len(open_points)}/{len(points)} of the goal open, {distance:.1f} m")


def pass_options(s: Situation, spec: BallPlaySpec) -> list[Option]:
    options = []
    for mate in s.mates.values():
        if mate.fallen or mate.intention == "goalkeeper":
            continue
        distance = float(np.linalg.norm(mate.xy - s.ball))
        if not spec.pass_min_m <= distance <= spec.pass_max_m or not _open(s, s.ball, mate.xy, spec):
            continue
        progress = s.forward(mate.xy) - s.forward(s.ball)
        utility = (spec.pass_utility + spec.pass_progress_weight * progress
                   - spec.pass_distance_weight * distance)
        options.append(Option(PASS, mate.xy.copy(), min(spec.kick_power_margin * distance,
                                                        spec.max_kick_distance_m),
                              utility, mate.number, f"open, {distance:.1f} m, {progress:+.1f} m forward"))
    return options


def dribble_option(s: Situation, spec: BallPlaySpec) -> Option:
    """Carry the ball: a short kick toward the opponent goal."""
    goal = s.opponent_goal
    direction = (goal - s.ball) / max(float(np.linalg.norm(goal - s.ball)), 1e-9)
    return Option(DRIBBLE, s.ball + spec.dribble_distance_m * direction, spec.dribble_distance_m,
                  spec.dribble_utility)


def straight_carry_option(s: Situation, spec: BallPlaySpec, note: str = "") -> Option | None:
    """Carry the ball along the robot's heading (the front kick, kickable from most places);
    None when that goes back toward the own goal."""
    heading = np.array([math.cos(s.pose[2]), math.sin(s.pose[2])])
    if s.forward(heading) < 0.0:
        return None
    return Option(DRIBBLE, s.ball + spec.dribble_distance_m * heading, spec.dribble_distance_m,
                  spec.dribble_utility, note=note)


def choose(s: Situation, spec: BallPlaySpec) -> tuple[Option, list[Option]]:
    """The best option and all those considered (best first)."""
    options = [o for o in [shot_option(s, spec), *pass_options(s, spec), dribble_option(s, spec)]
               if o is not None]
    options.sort(key=lambda o: -o.utility)
    return options[0], options


def kick_direction_deg(s: Situation, target) -> float:
    """The direction (deg) of the target from the ball, in the robot frame (from its heading)."""
    return math.degrees(wrap_angle(math.atan2(target[1] - s.ball[1], target[0] - s.ball[0])
                                   - s.pose[2]))
