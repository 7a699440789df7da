"""WalkToPose: walk to a pose (x, y, theta), slowing down and aligning at the end.

``behaviors.request("walk_to_pose", x=1.0, y=0.5, theta=0.0)``: a pose in the frame of the pose
estimate (the field, when the estimate is the localisation); ``relative=True`` makes it
relative to the robot's pose when the behavior starts. The pose estimate is an injected
callable ``pose_estimate(world) -> (x, y, theta)`` (constructor or request argument); by default
it is the walk's own odometry (:attr:`behaviors.walk.walk.Walk.odometry`), which is what the
bench and the tests use until the world model's self-localisation plugs in.

The controller (:class:`WalkToPoseController`): far from the target the robot turns toward it
and walks mostly forward; nearer than ``align_within_m`` it turns to the final heading and
walks omnidirectionally; the speed is proportional to the distance, limited by the walk's
maxima, and the limit falls linearly within ``slow_down_distance_m``. It has arrived within
``position_tolerance_m`` and ``angle_tolerance_deg``; it sets off again only if the error grows
beyond ``hysteresis`` times those tolerances.

With ``obstacles`` (a callable giving other robots' positions in the robot frame), the walk keeps
clear of them (:func:`keep_clear`): within ``obstacle_influence_m`` of one, the part of the
velocity that approaches it is taken out progressively, all of it at ``obstacle_stop_m``, and
given back as a sidestep round it.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable

import numpy as np

from behaviors.base import Behavior
from behaviors.walk.footsteps import compose, relative, wrap_angle
from configs.walk_schema import WalkLimitsSpec, WalkToPoseSpec

if TYPE_CHECKING:
    from behaviors.walk.walk import Walk
    from world_model.world_model import WorldModel

PoseEstimate = Callable[["WorldModel"], tuple[float, float, float]]
Obstacles = Callable[["WorldModel"], list]


def keep_clear(velocity_xy, obstacles, stop_m: float, influence_m: float,
               target_xy=None) -> np.ndarray:
    """The walk velocity (vx, vy m/s, robot frame) with its approach to each obstacle (x, y m,
    robot frame) nearer than `influence_m` reduced linearly to none at `stop_m`; what is taken
    out goes sideways round the obstacle, on the side the velocity already leans to (left when
    it heads straight at it), and the speed never grows. Moving away or past an obstacle is
    left as it is. With `target_xy` (robot frame), obstacles beyond the target are ignored, and
    one within `stop_m` of the target is only not approached: going round it would circle the
    target for ever."""
    v = np.array(velocity_xy, dtype=float)
    speed = float(np.hypot(*v))
    target = None if target_xy is None else np.asarray(target_xy, dtype=float)[:2]
    for obstacle in obstacles:
        o = np.asarray(obstacle, dtype=float)[:2]
        distance = float(np.hypot(*o))
        if distance >= influence_m or distance < 1e-9:
            continue
        if target is not None and distance > float(np.hypot(*target)):
            continue
        toward = o / distance
        approach = float(v @ toward)
        if approach <= 0.0:
            continue
        kept = min(max((distance - stop_m) / (influence_m - stop_m), 0.0), 1.0)
        removed = (1.0 - kept) * approach
        v -= removed * toward
        if target is None or float(np.hypot(*(target - o))) > stop_m:
            left = np.array([-toward[1], toward[0]])
            v += removed * (1.0 if v @ left >= 0.0 else -1.0) * left
    grown = float(np.hypot(*v))
    return v * (speed / grown) if grown > speed > 0.0 else v


def field_pose(world: "WorldModel") -> tuple[float, float, float]:
    """The world model's self-localisation (field frame), for ``pose_estimate=field_pose``."""
    return tuple(float(v) for v in world.pose)


class WalkToPoseController:
    """Walk command from the pose error; pure function of the poses and its arrived flag."""

    def __init__(self, spec: WalkToPoseSpec, limits: WalkLimitsSpec) -> None:
        self.spec, self.limits = spec, limits
        self.arrived = False

    def reset(self) -> None:
        self.arrived = False

    def command(self, estimate, target) -> np.ndarray:
        """(vx, vy, omega) in the robot frame for the robot at `estimate` to reach `target`."""
        s = self.spec
        error = relative(np.asarray(estimate, float), np.asarray(target, float))
        dx, dy, dtheta = error
        distance = math.hypot(dx, dy)
        position_tol, angle_tol = s.position_tolerance_m, math.radians(s.angle_tolerance_deg)
        factor = s.hysteresis if self.arrived else 1.0
        if distance <= position_tol * factor and abs(dtheta) <= angle_tol * factor:
            self.arrived = True
            return np.zeros(3)
        self.arrived = False
        # heading: toward the target when far, the final heading when near, blended between
        bearing = math.atan2(dy, dx) if distance > 1e-9 else 0.0
        span = max(s.face_target_beyond_m - s.align_within_m, 1e-9)
        w = min(max((distance - s.align_within_m) / span, 0.0), 1.0)
        if distance <= position_tol:
            w = 0.0
        heading_error = wrap_angle(w * bearing + (1.0 - w) * dtheta) if w < 1.0 else bearing
        if w > 0.0 and abs(wrap_angle(bearing - dtheta)) > math.pi / 2 and w < 1.0:
            heading_error = wrap_angle(dtheta + w * wrap_angle(bearing - dtheta))
        lim = self.limits
        slow = max(s.min_speed_fraction, min(1.0, distance / s.slow_down_distance_m))
        v = s.position_gain_per_s * np.array([dx, dy]) if distance > position_tol else np.zeros(2)
        # keep the direction, scale into the walk's (slowed) limits; walk mostly forward when
        # the target is far off to a side and the robot is still turning toward it
        cap_x = (lim.max_forward_mps if v[0] >= 0 else lim.max_backward_mps) * slow
        cap_y = lim.max_sideways_mps * slow
        scale = max(abs(v[0]) / cap_x if cap_x > 0 else 0.0, abs(v[1]) / cap_y if cap_y > 0 else 0.0, 1.0)
        v = v / scale
        omega = s.angle_gain_per_s * heading_error
        omega = min(max(omega, -lim.max_turn_radps), lim.max_turn_radps)
        # while the heading is far off, turn first
        turning = min(1.0, abs(heading_error) / (math.pi / 2))
        v = v * (1.0 - 0.7 * turning * w)
        return np.array([v[0], v[1], omega])


class WalkToPose(Behavior):
    name = "walk_to_pose"

    def __init__(self, spec: WalkToPoseSpec, walk: "Walk",
                 pose_estimate: PoseEstimate | None = None) -> None:
        self.spec, self.walk = spec, walk
        self.controller = WalkToPoseController(spec, walk.spec.limits)
        self.default_estimate = pose_estimate or (lambda world: walk.odometry)
        self.estimate = self.default_estimate
        self.target = np.zeros(3)
        self.last_command = np.zeros(3)
        self.obstacles: Obstacles | None = None
        self.active_spec = spec

    def start(self, world: "WorldModel", x: float = 0.0, y: float = 0.0, theta: float = 0.0,
              relative: bool = False, pose_estimate: PoseEstimate | None = None,
              settings: dict | None = None, obstacles: Obstacles | None = None,
              **_ignored) -> None:
        """Walk to (x, y m, theta rad). `settings` (WalkToPoseSpec fields) replace the
        configured ones for this walk: a kick's reposition needs centimetres, positioning
        does not. `obstacles`: see the module docstring."""
        self.estimate = pose_estimate or self.default_estimate
        self.obstacles = obstacles
        spec = self.spec
        if settings:
            spec = WalkToPoseSpec.model_validate({**self.spec.model_dump(), **settings})
        self.active_spec = spec
        self.controller = WalkToPoseController(spec, self.walk.spec.limits)
        self.walk.start(world, **self._walk_arguments())
        target = np.array([x, y, theta], float)
        if relative:
            target = compose(np.asarray(self.estimate(world), float), target)
        self.target = target
        self.controller.reset()

    def _walk_arguments(self) -> dict:
        c = self.last_command
        return {"vx": float(c[0]), "vy": float(c[1]), "omega": float(c[2])}

    def step(self, world: "WorldModel") -> np.ndarray:
        estimate = self.estimate(world)
        command = self.controller.command(estimate, self.target)
        if self.obstacles is not None:
            s = self.active_spec
            target = relative(np.asarray(estimate, float), self.target)[:2]
            command[:2] = keep_clear(command[:2], self.obstacles(world), s.obstacle_stop_m,
                                     s.obstacle_influence_m, target)
        self.last_command = command
        self.walk.set_command(*command)
        return self.walk.step(world)

    @property
    def arrived(self) -> bool:
        return self.controller.arrived

    def done(self) -> bool:
        return self.controller.arrived and self.walk.done()

    def interruptible(self) -> bool:
        return self.walk.interruptible()
