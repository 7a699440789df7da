"""Get up from lying on the front or on the back: keyframe joint trajectories (configs/getup.yaml).

``behaviors.request("getup")``: the side the robot lies on is read from the IMU orientation
estimate (front, back; on its side it first plays ``side_roll`` to roll onto its back or front).
The front get-up starts propped on the forearms, where a front fall lands the robot; lying on the
front flat on the chest instead (IMU tilt beyond ``front_flat_tilt_deg``: after a failed attempt)
it first plays ``front_flat``, which lifts the chest onto the forearms. The back get-up is ``back``
(the roll onto the chest, which always ends flat) followed by the same ``front_flat``.
A motion may end with the robot lying on another side than it began on -- the back get-up rolls
the robot over onto its front, ``side_roll`` onto its back or front: then the motion for the side
it now lies on follows at once, as part of the same attempt (at most ``chain_limit`` such
follow-ups per attempt). Each keyframe gives target angles (degrees) for some joints, the others
keeping the previous keyframe's; the motion goes from the measured angles through the keyframes,
each reached along a minimum-jerk blend in ``duration_s`` and held ``hold_s``. At the end the
robot must be upright (IMU tilt below ``success_tilt_deg``), otherwise the get-up starts again
(at most ``retry_limit`` times). Not interruptible until done.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from behaviors.base import Behavior
from behaviors.fall import BACK, FRONT, SIDE, lying_side
from behaviors.motion.keyframes import KeyframeMotion
from configs.schema import StandSpec
from configs.walk_schema import GetupSpec

if TYPE_CHECKING:
    from world_model.world_model import WorldModel


def flat_on_the_chest(tilt: float, spec: GetupSpec) -> bool:
    """Lying on the front, flat on the chest rather than propped on the forearms: the IMU tilt
    (radians) beyond ``front_flat_tilt_deg`` (propped, the torso is tilted less than 90 degrees)."""
    return tilt > math.radians(spec.front_flat_tilt_deg)


class GetUp(Behavior):
    name = "getup"
    owns_head = True  # the keyframes move the head (its mass matters); no ball tracking

    def __init__(self, spec: GetupSpec, stand: StandSpec, max_velocity: np.ndarray) -> None:
        self.spec = spec
        self.stand = stand.posture_rad
        self.max_velocity = np.asarray(max_velocity, float)
        self.motion: KeyframeMotion | None = None
        self.side = FRONT
        self.flat = False  # the current front motion began with the front_flat lead-in
        self.attempts = 0
        self.chained = 0  # follow-up motions in the current attempt (after a roll)
        self.succeeded = False
        self._done = False
        self._t0 = 0.0

    def start(self, world: "WorldModel", **arguments) -> None:
        self.attempts = 0
        self.succeeded = False
        self._done = False
        self._begin(world)

    def _begin(self, world: "WorldModel", follow_up: bool = False) -> None:
        self.side = lying_side(world.orientation.rotation)
        self.flat = self.side == FRONT and flat_on_the_chest(world.orientation.tilt, self.spec)
        if self.side == FRONT:
            frames = (self.spec.front_flat if self.flat else []) + self.spec.front
        else:
            # the back get-up's roll always ends flat on the chest: the lift onto the forearms follows
            frames = {BACK: self.spec.back + self.spec.front_flat, SIDE: self.spec.side_roll}[self.side]
        self.motion = KeyframeMotion(frames, world.joint_angles)
        self._t0 = world.time_s
        if follow_up:
            self.chained += 1
        else:
            self.attempts += 1
            self.chained = 0

    def step(self, world: "WorldModel") -> np.ndarray:
        t = world.time_s - self._t0
        if t >= self.motion.duration_s and not self._done:
            upright = world.orientation.tilt < math.radians(self.spec.success_tilt_deg)
            rolled = lying_side(world.orientation.rotation) != self.side
            if self.side != SIDE and upright:
                self.succeeded, self._done = True, True
            elif rolled and self.chained < self.spec.chain_limit:
                self._begin(world, follow_up=True)  # now on another side: its motion follows
                t = 0.0
            elif self.attempts <= self.spec.retry_limit:
                self._begin(world)
                t = 0.0
            else:
                self._done = True
        return self.motion.at(t)

    def done(self) -> bool:
        return self._done

    def interruptible(self) -> bool:
        return self._done
