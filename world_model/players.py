"""Other players: teammates and opponents seen by vision, and teammates heard over team talk.

A seen player (its head and feet, polar, as the league reports them) becomes one point on the
ground: the middle of its feet when seen, else below its head (robot frame), and, when the robot
is localised, a field-frame position. A heard teammate reports its own pose, its ball and its
intention (world_model.team_messages). Estimates older than `forget_after_s` are dropped.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.interface import GameState, Vision
from configs.world_model_schema import PlayersSpec
from world_model.body_frame import BodyState, inverse, transform_points
from world_model.team_messages import TeamMessage, decode


@dataclass
class PlayerEstimate:
    """Where another player was last seen or heard of."""

    team: str  # "own" or "opponent"
    number: int
    position_robot: np.ndarray | None  # (x, y) robot frame at `time_s` (None if only heard)
    position_field: np.ndarray | None  # (x, y) field frame (None if we were not localised)
    heading_field: float | None  # from team talk only
    time_s: float
    source: str  # "vision" or "heard"
    message: TeamMessage | None = None


class PlayerTracker:
    def __init__(self, spec: PlayersSpec) -> None:
        self.spec = spec
        self.seen: dict[tuple[str, int], PlayerEstimate] = {}
        self.heard: dict[int, PlayerEstimate] = {}

    def observe(self, vision: Vision, state: BodyState, motion: np.ndarray, pose: np.ndarray,
                time_s: float, localised: bool = True) -> None:
        back = inverse(motion) if np.any(motion != 0.0) else None
        for player in vision.players:
            parts = player.parts
            feet = [parts[k] for k in ("lfoot", "rfoot") if k in parts]
            source = feet if feet else [parts[k] for k in ("head",) if k in parts]
            if not source:
                continue
            xy = state.polar_to_robot(np.array(source))[:, :2].mean(axis=0)
            if back is not None:
                xy = transform_points(back, xy)[0, :2]
            field = transform_points(pose, xy)[0, :2] if localised else None
            self.seen[(player.team, player.number)] = PlayerEstimate(
                player.team, player.number, xy, field, None, time_s, "vision")

    def hear(self, heard: list[tuple[int, str]], time_s: float, game: GameState | None) -> None:
        for number, text in heard:
            message = decode(text)
            if message is None:
                continue
            self.heard[number] = PlayerEstimate(
                "own", number, None, np.array(message.pose[:2]), message.pose[2], time_s,
                "heard", message)

    def predict(self, time_s: float) -> None:
        for store, limit in ((self.seen, self.spec.forget_after_s),
                             (self.heard, self.spec.heard_forget_after_s)):
            for key in [k for k, e in store.items() if time_s - e.time_s > limit]:
                del store[key]

    @property
    def teammates(self) -> dict[int, PlayerEstimate]:
        """Per number: the heard report when there is one (the teammate knows its own pose
        best), else the sighting."""
        result = {e.number: e for (team, _), e in self.seen.items() if team == "own"}
        result.update(self.heard)
        return result

    @property
    def opponents(self) -> dict[int, PlayerEstimate]:
        return {e.number: e for (team, _), e in self.seen.items() if team == "opponent"}

    def heard_ball(self, time_s: float) -> np.ndarray | None:
        """The freshest ball position heard from a localised teammate (field frame), carried to
        now by its reported velocity (no friction: the message is at most a few cycles old)."""
        best, best_age = None, math.inf
        for estimate in self.heard.values():
            m = estimate.message
            if m is None or m.ball is None or not m.localised:
                continue
            age = m.ball_age_s + (time_s - estimate.time_s)
            if age < best_age:
                best, best_age = (estimate, m), age
        if best is None:
            return None
        estimate, m = best
        dt = time_s - estimate.time_s
        return np.array(m.ball) + dt * np.array(m.ball_velocity)
