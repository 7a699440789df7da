"""Who does what: the active player (the one that reaches the ball first), the goalkeeper,
and where the supporters and the goalkeeper stand. Pure functions of a `Situation`; every
player computes them for the whole team from what it hears, so they agree without a vote.

Frames and units: field frame (m, rad), see `agent.situation`.
"""
from __future__ import annotations

import math

import numpy as np

from agent.situation import Situation, bearing, segment_distance
from configs.soccer_schema import RolesSpec, SupportSpec

ACTIVE, GOALKEEPER, SUPPORTER = "active", "goalkeeper", "supporter"


def time_to_ball(pose, ball, spec: RolesSpec, fallen: bool = False) -> float:
    """Seconds for a player at `pose` (x, y, theta; theta None: unknown, no turn counted) to
    reach the ball: the walk at `walk_speed_mps`, the turn toward it, a fallen player's get-up."""
    distance = math.hypot(ball[0] - pose[0], ball[1] - pose[1])
    turn = 0.0 if pose[2] is None else abs(bearing(np.asarray(pose, float), ball))
    return (distance / spec.walk_speed_mps + turn / spec.turn_speed_radps
            + (spec.fallen_penalty_s if fallen else 0.0))


def _keeper_clears(s: Situation, spec: RolesSpec) -> bool:
    return s.ball is not None and float(np.linalg.norm(s.ball - s.own_goal)) < spec.keeper_clears_within_m


def active_player(s: Situation, spec: RolesSpec, previous: int | None = None) -> int | None:
    """The number of the player who goes to the ball: the soonest there among the field
    players (the goalkeeper only near its goal); the previous one keeps it unless another is
    `active_hysteresis_s` sooner. None when the ball is unknown."""
    if s.ball is None:
        return None
    times = {s.number: time_to_ball(s.pose, s.ball, spec, s.fallen)}
    for mate in s.mates.values():
        pose = (mate.xy[0], mate.xy[1], mate.heading)
        times[mate.number] = time_to_ball(pose, s.ball, spec, mate.fallen)
    if not _keeper_clears(s, spec):
        times.pop(spec.goalkeeper_number, None)
    if not times:
        return None
    best = min(sorted(times), key=lambda n: times[n])
    if previous in times and times[previous] <= times[best] + spec.active_hysteresis_s:
        return previous
    return best


def role_of(s: Situation, spec: RolesSpec, active: int | None) -> str:
    if active == s.number:
        return ACTIVE
    if s.number == spec.goalkeeper_number:
        return GOALKEEPER
    return SUPPORTER


def mate_is_passing(s: Situation) -> bool:
    """Whether a teammate says it is passing: the pass is aimed at where its receiver stood
    when it decided, so supporters hold their places until the ball is on its way."""
    return any(mate.intention == "pass" for mate in s.mates.values())


def supporter_index(s: Situation, spec: RolesSpec, active: int | None) -> int:
    """This supporter's place in the order of the team's supporters (by number)."""
    numbers = sorted(n for n in [s.number, *s.mates] if n not in (active, spec.goalkeeper_number))
    return numbers.index(s.number) if s.number in numbers else 0


def supporter_target(s: Situation, spec: SupportSpec, index: int) -> np.ndarray:
    """Where supporter `index` stands (x, y, theta facing the ball): an offset from the ball
    in the attacking direction, on the side away from the nearer touch line, kept inside the
    field, clear of the ball and of teammates, and shifted to open the pass line."""
    ball = s.ball if s.ball is not None else np.zeros(2)
    dx, dy = spec.offsets_m[index % len(spec.offsets_m)]
    toward_middle = -1.0 if ball[1] > 0 else 1.0
    target = np.array([ball[0] + s.attack * dx, ball[1] + toward_middle * dy])
    target = _clear_of(target, ball, spec.keep_from_ball_m)
    for mate in s.mates.values():
        target = _clear_of(target, mate.xy, spec.keep_from_mate_m)
    for opponent in s.opponents:
        if segment_distance(opponent, ball, target) < spec.open_shift_m:
            side = 1.0 if opponent[1] < target[1] else -1.0
            target[1] += side * spec.open_shift_m
    target = _inside(s, target, spec.field_margin_m)
    heading = math.atan2(ball[1] - target[1], ball[0] - target[0])
    return np.array([target[0], target[1], heading])


def goalkeeper_target(s: Situation, spec: SupportSpec) -> np.ndarray:
    """In front of its own goal, following the ball's y, facing the ball."""
    goal = s.own_goal
    ball = s.ball if s.ball is not None else np.zeros(2)
    y = float(np.clip(spec.goalkeeper_follow * ball[1], -s.goal_width / 2, s.goal_width / 2))
    x = goal[0] + s.attack * spec.goalkeeper_line_m
    heading = math.atan2(ball[1] - y, ball[0] - x)
    return np.array([x, y, heading])


def _clear_of(target: np.ndarray, point, distance: float) -> np.ndarray:
    offset = target - np.asarray(point, float)[:2]
    norm = float(np.linalg.norm(offset))
    if norm >= distance:
        return target
    direction = offset / norm if norm > 1e-9 else np.array([0.0, 1.0])
    return np.asarray(point, float)[:2] + distance * direction


def _inside(s: Situation, xy: np.ndarray, margin: float) -> np.ndarray:
    return np.array([np.clip(xy[0], -s.half_length + margin, s.half_length - margin),
                     np.clip(xy[1], -s.half_width + margin, s.half_width - margin)])
