"""Omnidirectional footstep planner: from a commanded (vx, vy, omega) to alternating footsteps.

Poses are (x, y, theta) in the walk's odometry frame (the ground plane, z up). The planner keeps
a *reference frame* midway between the feet; each step moves it by the step's displacement
(vx T, vy T, omega T), expressed in the reference frame, and puts the swing foot at half the
nominal foot separation beside it. Sideways and turning motion are made only by the foot on the
side of the motion (it steps twice as far), the other foot closing up to the nominal stance, so
that the feet never cross or collide (as in B-Human's and rUNSWift's walks).

The commanded velocity is clipped to the walk's limits (the unit ball of a p-norm through the
maximum forward or backward, sideways and turning speeds) and approached with acceleration limits, so
that the walk starts and stops smoothly.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from configs.walk_schema import WalkLimitsSpec

LEFT, RIGHT = "left", "right"


def side_sign(side: str) -> float:
    return 1.0 if side == LEFT else -1.0


def other_side(side: str) -> str:
    return RIGHT if side == LEFT else LEFT


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def compose(a, b) -> np.ndarray:
    """SE(2) composition a (+) b: pose b given in frame a, expressed in a's parent frame."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], wrap_angle(a[2] + b[2])])


def relative(a, b) -> np.ndarray:
    """Pose b expressed in frame a (the inverse of compose: compose(a, relative(a, b)) = b)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return np.array([c * dx + s * dy, -s * dx + c * dy, wrap_angle(b[2] - a[2])])


def midpoint(a, b) -> np.ndarray:
    """Pose halfway between two poses (positions averaged, angles averaged on the circle)."""
    return np.array([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, wrap_angle(a[2] + wrap_angle(b[2] - a[2]) / 2)])


@dataclass(frozen=True)
class Footstep:
    side: str  # the foot placed
    pose: np.ndarray  # (x, y, theta) of its sole frame, odometry frame
    reference: np.ndarray  # the reference frame (between the feet) after this step
    displacement: np.ndarray  # the reference frame's move in this step (its own frame)


class FootstepPlanner:
    """Plans one step at a time from the commanded velocity; keeps the smoothed velocity."""

    def __init__(self, limits: WalkLimitsSpec, foot_separation_m: float, step_duration_s: float):
        self.limits = limits
        self.separation = foot_separation_m
        self.step_s = step_duration_s
        self.velocity = np.zeros(3)  # the rate-limited (vx, vy, omega) actually walked
        self.command = np.zeros(3)

    # --- command ------------------------------------------------------------------------

    def clip_command(self, vx: float, vy: float, omega: float) -> np.ndarray:
        """The command within the limits: each axis clipped, then scaled into the unit ball of
        the p-norm (p = `combination_norm`; 2: an ellipsoid, 1: a diamond) of the axes divided
        by their maxima, so that combined motions are slower than pure ones."""
        lim = self.limits
        v = np.array([min(max(vx, -lim.max_backward_mps), lim.max_forward_mps),
                      min(max(vy, -lim.max_sideways_mps), lim.max_sideways_mps),
                      min(max(omega, -lim.max_turn_radps), lim.max_turn_radps)])
        scale = np.array([lim.max_forward_mps if v[0] >= 0 else lim.max_backward_mps,
                          lim.max_sideways_mps, lim.max_turn_radps])
        p = lim.combination_norm
        norm = float(np.sum(np.abs(v / scale) ** p) ** (1.0 / p))
        if norm > 1.0:
            v = v / norm
        return v

    def set_command(self, vx: float, vy: float, omega: float) -> None:
        self.command = self.clip_command(vx, vy, omega)

    def advance_velocity(self, velocity: np.ndarray) -> np.ndarray:
        """The velocity one step later, moved toward the command within the acceleration
        limits (a larger limit for slowing down)."""
        lim = self.limits
        accel = np.array([lim.acceleration_mps2, lim.acceleration_mps2, lim.angular_acceleration_radps2])
        out = velocity.copy()
        for i in range(3):
            slowing = abs(self.command[i]) < abs(velocity[i]) or self.command[i] * velocity[i] < 0
            limit = accel[i] * self.step_s * (lim.deceleration_factor if slowing else 1.0)
            out[i] = velocity[i] + min(max(self.command[i] - velocity[i], -limit), limit)
        return out

    # --- steps --------------------------------------------------------------------------

    def displacement(self, velocity: np.ndarray, swing: str) -> np.ndarray:
        """Move of the reference frame in a step of foot `swing` at `velocity`: forward always,
        sideways and turning only when the swing foot is on that side (twice as far)."""
        s = side_sign(swing)
        dx = velocity[0] * self.step_s
        dy = 2.0 * velocity[1] * self.step_s if velocity[1] * s > 0 else 0.0
        dtheta = 2.0 * velocity[2] * self.step_s if velocity[2] * s > 0 else 0.0
        return np.array([dx, dy, dtheta])

    def foot_in_reference(self, side: str) -> np.ndarray:
        return np.array([0.0, side_sign(side) * self.separation / 2.0, 0.0])

    def plan_step(self, reference: np.ndarray, swing: str, velocity: np.ndarray) -> Footstep:
        d = self.displacement(velocity, swing)
        new_reference = compose(reference, d)
        return Footstep(swing, compose(new_reference, self.foot_in_reference(swing)), new_reference, d)

    def next_step(self, reference: np.ndarray, swing: str) -> Footstep:
        """The next step; advances the smoothed velocity by one step."""
        self.velocity = self.advance_velocity(self.velocity)
        self.velocity[np.abs(self.velocity) < 1e-9] = 0.0
        return self.plan_step(reference, swing, self.velocity)

    def preview(self, reference: np.ndarray, swing: str, count: int) -> list[Footstep]:
        """The next `count` steps if the command stays as it is (nothing is changed)."""
        steps, velocity = [], self.velocity.copy()
        for _ in range(count):
            velocity = self.advance_velocity(velocity)
            step = self.plan_step(reference, swing, velocity)
            steps.append(step)
            reference, swing = step.reference, other_side(swing)
        return steps

    def at_rest(self) -> bool:
        return not np.any(self.velocity) and not np.any(self.command)

    def first_swing(self) -> str:
        """The foot to lift first: the one on the side of the sideways or turning command."""
        vy, omega = self.command[1], self.command[2]
        if abs(vy) > 1e-6:
            return LEFT if vy > 0 else RIGHT
        if abs(omega) > 1e-6:
            return LEFT if omega > 0 else RIGHT
        return LEFT
