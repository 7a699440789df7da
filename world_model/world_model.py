"""What the agent believes, built only from its Perception.

This foundation holds the robot's own state (joint angles, torso orientation from the IMU,
foot loads, fallen or not), the game state and the messages heard. Localisation and ball
tracking are added by the world-model issue.
"""
from __future__ import annotations

import math

import numpy as np

from agent.interface import JOINT_NAMES, GameState, Perception, Vision
from configs.schema import AgentSpec
from world_model.orientation import OrientationFilter


class WorldModel:
    """Updated once per cycle with :meth:`update`."""

    def __init__(self, spec: AgentSpec, cycle_s: float) -> None:
        self.spec, self.cycle_s = spec, cycle_s
        self.orientation = OrientationFilter(spec.orientation_filter)
        self.time_s = 0.0
        self.joint_angles = np.zeros(len(JOINT_NAMES))
        self.joint_rates = np.zeros(len(JOINT_NAMES))
        self.foot_load_n = {"left": 0.0, "right": 0.0}
        self.game: GameState | None = None
        self.last_vision: Vision | None = None
        self.heard: list[tuple[int, str]] = []

    def update(self, perception: Perception) -> None:
        self.time_s = perception.time_s
        self.joint_angles = perception.joint_angles
        self.joint_rates = perception.joint_rates
        self.orientation.update(perception.gyro_radps, perception.accelerometer_mps2, self.cycle_s)
        self.foot_load_n = {"left": float(perception.left_foot.force_n[2]),
                            "right": float(perception.right_foot.force_n[2])}
        self.game = perception.game
        if perception.vision is not None:
            self.last_vision = perception.vision
        self.heard = perception.heard

    @property
    def fallen(self) -> bool:
        return self.orientation.tilt > math.radians(self.spec.fallen_tilt_deg)
