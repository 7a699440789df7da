"""The keyframe kick: the baseline the omnidirectional kick is measured against.

A fixed motion (configs/keyframe_kick.yaml ``motion``: the right foot kicks, the left supports;
mirrored for the left foot) played from the measured joint angles, open loop, as teams' classic
keyframe kicks are. The support ankle turns against the
torso's tilt measured by the IMU (`behaviors.motion.stability.ankle_strategy`, the gains of
``balance``), as teams balance their keyframe motions on the gyroscope. It kicks straight ahead
of the kicking foot; toward any other direction the
robot must first walk to the kick's ideal alignment with the ball (`behaviors.ball_approach`,
driven by `agent.keyframe_kick_decision`).

``behaviors.request("keyframe_kick", foot="right")``. Not interruptible until done.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from behaviors.base import Behavior
from behaviors.motion.keyframes import KeyframeMotion, mirror_keyframes
from behaviors.motion.stability import ankle_strategy
from configs.keyframe_schema import KeyframeKickSpec

if TYPE_CHECKING:
    from world_model.world_model import WorldModel

FEET = ("left", "right")


class KeyframeKick(Behavior):
    name = "keyframe_kick"

    def __init__(self, spec: KeyframeKickSpec) -> None:
        self.spec = spec
        self.frames = {"right": list(spec.motion), "left": mirror_keyframes(spec.motion)}
        self.foot = "right"
        self.motion: KeyframeMotion | None = None
        self._t0 = 0.0
        self._elapsed = 0.0

    def start(self, world: "WorldModel", foot: str = "right", **_ignored) -> None:
        if foot not in FEET:
            raise ValueError(f"foot must be one of {FEET}, got {foot!r}")
        self.foot = foot
        self.motion = KeyframeMotion(self.frames[foot], world.joint_angles)
        self._t0 = world.time_s
        self._elapsed = 0.0

    def step(self, world: "WorldModel") -> np.ndarray:
        self._elapsed = world.time_s - self._t0
        b = self.spec.balance
        support = "left" if self.foot == "right" else "right"
        weight = 1.0 if self.motion.balancing(self._elapsed) else 0.0
        return ankle_strategy(self.motion.at(self._elapsed), support,
                              world.orientation.roll_pitch, world.gyro_radps, b.ankle_gain,
                              b.ankle_damping_s, weight)

    def done(self) -> bool:
        return self.motion is None or self._elapsed >= self.motion.duration_s

    def interruptible(self) -> bool:
        return self.done()
