"""Stand: move smoothly from any pose to the knees-bent ready posture, then hold it."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np


from behaviors.base import Behavior
from configs.schema import StandSpec

if TYPE_CHECKING:
    from world_model.world_model import WorldModel


def minimum_jerk(s: float) -> float:
    """Minimum-jerk blend 0 -> 1 for s in [0, 1] (zero speed and acceleration at both ends)."""
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


class Stand(Behavior):
    """Reach `spec.posture_deg` from the measured joint angles along a minimum-jerk profile
    timed so that no joint exceeds `transition_speed_fraction` of its maximum speed."""

    name = "stand"

    def __init__(self, spec: StandSpec, max_velocity: np.ndarray) -> None:
        self.posture = spec.posture_rad
        self.spec = spec
        self.max_velocity = np.asarray(max_velocity, dtype=float)
        self._from = self.posture.copy()
        self._start_s = 0.0
        self._duration_s = 0.0
        self._elapsed_s = 0.0

    def start(self, world: "WorldModel", **arguments) -> None:
        self._from = world.joint_angles.copy()
        self._start_s = world.time_s
        # Minimum jerk peaks at 1.875 times the mean speed.
        speed = self.spec.transition_speed_fraction * self.max_velocity
        needed = 1.875 * np.max(np.abs(self.posture - self._from) / speed)
        self._duration_s = max(self.spec.min_transition_s, float(needed))

    def step(self, world: "WorldModel") -> np.ndarray:
        self._elapsed_s = world.time_s - self._start_s
        blend = minimum_jerk(self._elapsed_s / self._duration_s) if self._duration_s > 0 else 1.0
        return self._from + blend * (self.posture - self._from)

    def done(self) -> bool:
        return self._elapsed_s >= self._duration_s
