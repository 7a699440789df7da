"""The referee: game clock, play mode, goals and score, and who may beam when.

Play modes follow the RoboCup 3D Simulation League's names. This foundation runs
BeforeKickOff -> PlayOn and detects goals (ball wholly over the goal line, between the posts and
under the crossbar); the match issue adds the set plays.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from configs.schema import FieldSpec

BEFORE_KICK_OFF = "BeforeKickOff"
PLAY_ON = "PlayOn"
GAME_OVER = "GameOver"
BEAM_ALLOWED = {BEFORE_KICK_OFF, "Goal_Left", "Goal_Right"}


@dataclass
class GoalEvent:
    time_s: float
    scoring_side: str


@dataclass
class Referee:
    field: FieldSpec
    ball_radius: float
    duration_s: float
    kick_off_delay_s: float = 0.0
    play_mode: str = BEFORE_KICK_OFF
    game_time_s: float = 0.0
    score: dict[str, int] = field(default_factory=lambda: {"left": 0, "right": 0})
    goals: list[GoalEvent] = field(default_factory=list)

    def beam_allowed(self) -> bool:
        return self.play_mode in BEAM_ALLOWED

    def update(self, cycle_s: float, ball_position: np.ndarray) -> GoalEvent | None:
        """Advance the clock by one cycle and judge the ball; returns a goal if one was scored."""
        if self.play_mode == GAME_OVER:
            return None
        if self.play_mode != BEFORE_KICK_OFF or self.game_time_s < self.kick_off_delay_s:
            self.game_time_s += cycle_s
        if self.play_mode == BEFORE_KICK_OFF and self.game_time_s >= self.kick_off_delay_s:
            self.play_mode = PLAY_ON
        if self.game_time_s >= self.duration_s - 1e-9:
            self.play_mode = GAME_OVER
            return None
        side = self.goal_side(ball_position)
        if side is None or self.play_mode != PLAY_ON:
            return None
        scoring = "right" if side == "left" else "left"
        self.score[scoring] += 1
        event = GoalEvent(self.game_time_s, scoring)
        self.goals.append(event)
        return event

    def goal_side(self, ball_position: np.ndarray) -> str | None:
        """'left' or 'right' if the ball is wholly inside that goal, else None."""
        half = self.field.length / 2
        x, y, z = ball_position
        inside_mouth = abs(y) < self.field.goal.width / 2 and z < self.field.goal.height
        if not inside_mouth or abs(x) < half + self.ball_radius:
            return None
        return "left" if x < 0 else "right"
