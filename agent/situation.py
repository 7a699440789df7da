"""What the decision layer knows of the game in one cycle, from the world model only.

Frames: the field frame (origin at the centre spot, x toward the right-hand goal, y left; m,
rad). `attack` is +1 for the team playing toward +x (defending the left goal), -1 otherwise,
so that "forward" is `attack` times x.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from behaviors.walk.footsteps import wrap_angle
from world_model.world_model import WorldModel


@dataclass(frozen=True)
class Mate:
    """A teammate as heard (its own pose) or seen."""

    number: int
    xy: np.ndarray
    heading: float | None
    fallen: bool = False
    intention: str = "none"


@dataclass(frozen=True)
class Situation:
    number: int
    pose: np.ndarray  # (x, y, theta) field frame
    ball: np.ndarray | None  # (x, y) field frame
    mates: dict[int, Mate]
    opponents: list[np.ndarray]
    attack: float  # +1 or -1
    half_length: float
    half_width: float
    goal_width: float
    fallen: bool = False
    play_mode: str = "PlayOn"
    side: str = "left"
    localised: bool = True
    extra: dict = field(default_factory=dict)

    @property
    def opponent_goal(self) -> np.ndarray:
        return np.array([self.attack * self.half_length, 0.0])

    @property
    def own_goal(self) -> np.ndarray:
        return np.array([-self.attack * self.half_length, 0.0])

    def forward(self, xy) -> float:
        """How far toward the opponent goal a point lies (m)."""
        return self.attack * float(xy[0])


def situation_from(world: WorldModel, number: int) -> Situation:
    """The situation as this player's world model sees it."""
    game = world.game
    side = game.side if game is not None else "left"
    geometry = world.field
    mates = {}
    for n, estimate in world.players.teammates.items():
        if n == number or estimate.position_field is None:
            continue
        message = estimate.message
        mates[n] = Mate(n, np.asarray(estimate.position_field, float), estimate.heading_field,
                        bool(message.fallen) if message else False,
                        message.intention if message else "none")
    opponents = [np.asarray(e.position_field, float) for e in world.players.opponents.values()
                 if e.position_field is not None]
    ball = world.ball_field
    return Situation(number=number, pose=np.asarray(world.pose, float).copy(),
                     ball=None if ball is None else np.asarray(ball, float)[:2],
                     mates=mates, opponents=opponents, attack=1.0 if side == "left" else -1.0,
                     half_length=geometry.half_length, half_width=geometry.half_width,
                     goal_width=geometry.spec.goal.width, fallen=world.fallen,
                     play_mode=game.play_mode if game is not None else "PlayOn", side=side,
                     localised=world.localised)


def bearing(from_pose: np.ndarray, to_xy) -> float:
    """Direction of `to_xy` seen from `from_pose`, relative to its heading (rad)."""
    return wrap_angle(math.atan2(to_xy[1] - from_pose[1], to_xy[0] - from_pose[0]) - from_pose[2])


def segment_distance(point, a, b) -> float:
    """Distance (m) from `point` to the segment a-b."""
    p, a, b = (np.asarray(v, float)[:2] for v in (point, a, b))
    ab = b - a
    t = 0.0 if not ab.any() else float(np.clip(np.dot(p - a, ab) / np.dot(ab, ab), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))
