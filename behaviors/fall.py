"""Fall detection from the IMU, and the safe-fall behavior.

:class:`FallDetector` reads the torso orientation estimate (world model's IMU filter) and its
angular rate: the robot is *falling* when its tilt passes ``certain_tilt_deg``, or passes
``falling_tilt_deg`` while still tilting further faster than ``falling_tilt_rate_radps``. It is
*lying* when the tilt exceeds ``lying_tilt_deg`` and the angular rate has stayed below
``lying_still_radps`` for ``lying_still_s``. :func:`lying_side` says front, back or side.

:class:`SafeFall` (behavior ``fall``) moves quickly to a protective posture for the fall's
direction (front: arms forward and bent to absorb the impact, head back; back: chin tucked,
arms by the body, hips bent) and holds it until the robot lies still (or ``max_fall_s``).
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.base import Behavior
from behaviors.stand import minimum_jerk
from configs.walk_schema import FallSpec

if TYPE_CHECKING:
    from world_model.world_model import WorldModel

FRONT, BACK, SIDE = "front", "back", "side"


def torso_rate(world: "WorldModel", previous_rotation: np.ndarray | None, dt: float) -> np.ndarray:
    """Angular rate (rad/s, torso frame): the world model's gyroscope if it keeps one, else the
    change of its IMU orientation estimate over one cycle."""
    gyro = getattr(world, "gyro_radps", None)
    if gyro is not None:
        return np.asarray(gyro, float)
    if previous_rotation is None:
        return np.zeros(3)
    delta = previous_rotation.T @ world.orientation.rotation
    cos_angle = min(1.0, max(-1.0, (np.trace(delta) - 1.0) / 2.0))
    angle = math.acos(cos_angle)
    if angle < 1e-9 or angle > math.pi - 1e-6:
        return np.zeros(3)
    axis = np.array([delta[2, 1] - delta[1, 2], delta[0, 2] - delta[2, 0], delta[1, 0] - delta[0, 1]])
    return axis / (2.0 * math.sin(angle)) * angle / dt


def lying_side(rotation: np.ndarray) -> str:
    """front (chest down), back (chest up) or side, from the torso rotation (world <- torso)."""
    forward_up = rotation[2, 0]  # vertical component of the torso's x axis
    left_up = rotation[2, 1]
    if abs(left_up) > abs(forward_up):
        return SIDE
    return BACK if forward_up > 0 else FRONT


def falling_direction(rotation: np.ndarray) -> str:
    """front or back: the way the torso is tipping (its x axis below or above the horizon)."""
    return FRONT if rotation[2, 0] < 0 else BACK


class FallDetector:
    """Call :meth:`update` once per cycle."""

    def __init__(self, spec: FallSpec, cycle_s: float = 0.02) -> None:
        self.spec, self.cycle_s = spec, cycle_s
        self.reset()

    def reset(self) -> None:
        self.falling = False
        self.lying = False
        self.tilt = 0.0
        self.tilt_rate = 0.0
        self._previous_rotation: np.ndarray | None = None
        self._previous_tilt: float | None = None
        self._still_s = 0.0
        self._last_time: float | None = None

    def update(self, world: "WorldModel") -> None:
        s = self.spec
        dt = self.cycle_s if self._last_time is None else max(world.time_s - self._last_time, 1e-6)
        self._last_time = world.time_s
        tilt = world.orientation.tilt
        rate = torso_rate(world, self._previous_rotation, dt)
        self._previous_rotation = world.orientation.rotation.copy()
        self.tilt_rate = 0.0 if self._previous_tilt is None else (tilt - self._previous_tilt) / dt
        self._previous_tilt = tilt
        self.tilt = tilt
        if tilt > math.radians(s.certain_tilt_deg) or (
                tilt > math.radians(s.falling_tilt_deg) and self.tilt_rate > s.falling_tilt_rate_radps):
            self.falling = True
        still = float(np.linalg.norm(rate)) < s.lying_still_radps
        self._still_s = self._still_s + dt if still else 0.0
        self.lying = tilt > math.radians(s.lying_tilt_deg) and self._still_s >= s.lying_still_s


class SafeFall(Behavior):
    """Protective posture while falling; done once lying still (or after max_fall_s)."""

    name = "fall"
    owns_head = True  # the posture sets the head

    def __init__(self, spec: FallSpec, max_velocity: np.ndarray, cycle_s: float = 0.02) -> None:
        self.spec = spec
        self.detector = FallDetector(spec, cycle_s)
        self.postures = {FRONT: _posture(spec.front_posture_deg), BACK: _posture(spec.back_posture_deg)}
        self.max_velocity = np.asarray(max_velocity, float)
        self.direction = FRONT
        self._from = np.zeros(len(JOINT_NAMES))
        self._t0 = 0.0
        self._elapsed = 0.0

    def start(self, world: "WorldModel", **arguments) -> None:
        self.detector.reset()
        self.direction = falling_direction(world.orientation.rotation)
        self._from = np.asarray(world.joint_angles, float).copy()
        self._t0 = world.time_s
        self._elapsed = 0.0

    def step(self, world: "WorldModel") -> np.ndarray:
        self.detector.update(world)
        self._elapsed = world.time_s - self._t0
        target = self._from.copy()
        for index, angle in self.postures[self.direction].items():
            target[index] = angle
        s = minimum_jerk(self._elapsed / self.spec.posture_blend_s)
        return self._from + s * (target - self._from)

    def done(self) -> bool:
        return self.detector.lying or self._elapsed >= self.spec.max_fall_s

    def interruptible(self) -> bool:
        return self.done()


def _posture(joints_deg: dict[str, float]) -> dict[int, float]:
    unknown = set(joints_deg) - set(JOINT_NAMES)
    if unknown:
        raise ValueError(f"unknown joints {sorted(unknown)}")
    return {JOINT_INDEX[n]: math.radians(v) for n, v in joints_deg.items()}
