"""Head control: keep the ball in view, glance at landmarks often enough to stay localised.

:class:`HeadControl` gives (HeadYaw, HeadPitch) targets (rad, NAO conventions: yaw positive to
the left, pitch positive down) every cycle from the world model; :meth:`HeadControl.apply`
writes them into another behavior's joint targets, and :class:`WithHead` wraps any behavior so
that its head follows the head control. Modes:

* ``track``: look at the ball (the robot-frame estimate), the camera axis
  `ball_pitch_offset_deg` above it, so the 120 deg view also holds the horizon's landmarks;
* ``glance``: when fewer than `min_landmarks` landmarks were seen in the last `recent_views`
  vision updates, or the localisation is unsure, turn to the head yaw that brings the most
  landmarks into view (predicted from the pose estimate; the ball kept in view when possible),
  hold `glance_hold_s` once there, then go back to tracking; at most once per
  `glance_period_s`;
* ``scan``: ball unknown, or not seen for `ball_lost_after_s` while the head looked where it
  should be, or robot lost: sweep the head.

Head targets move at most `max_speed_radps` (a fast head throws a walking robot off balance).
"""
from __future__ import annotations

import math
from collections import deque
from typing import TYPE_CHECKING

import numpy as np

from agent.interface import JOINT_INDEX
from behaviors.base import Behavior
from configs.world_model_schema import HeadControlSpec
from world_model.body_frame import inverse, transform_points

if TYPE_CHECKING:
    from world_model.world_model import WorldModel

YAW, PITCH = JOINT_INDEX["HeadYaw"], JOINT_INDEX["HeadPitch"]


class HeadControl:
    def __init__(self, spec: HeadControlSpec) -> None:
        self.spec = spec
        self.mode = "scan"
        self._recent: deque[int] = deque(maxlen=spec.recent_views)
        self._last_vision_time: float | None = None
        self._glance_target: tuple[float, float] | None = None
        self._glance_started = -math.inf
        self._arrived_at: float | None = None
        self._last_glance_end = -math.inf
        self._track_since = -math.inf
        self._scan_phase = 0.0
        self._scan_direction = 1.0
        self._scan_sweep = 0
        self.target = (0.0, 0.0)
        self._previous_target: tuple[float, float] | None = None
        self._cycle_s = 0.02
        self.glances = 0

    # --- public ---------------------------------------------------------------------------

    def step(self, world: "WorldModel") -> tuple[float, float]:
        """(yaw, pitch) head targets for this cycle."""
        s = self.spec
        now = world.time_s
        self._cycle_s = world.cycle_s
        if self._previous_target is None:
            self._previous_target = (float(world.joint_angles[YAW]),
                                     float(world.joint_angles[PITCH]))
        vision = world.last_vision
        if vision is not None and vision.time_s != self._last_vision_time:
            self._last_vision_time = vision.time_s
            self._recent.append(len(vision.landmarks))
        yaw_now, pitch_now = float(world.joint_angles[YAW]), float(world.joint_angles[PITCH])
        ball = world.ball
        # The ball is missing when, looking where it should be, the head has not seen it for
        # `ball_lost_after_s` (a glance's absence does not count).
        ball_ok = ball.known and (ball.age_s <= s.ball_lost_after_s
                                  or now - self._track_since <= s.ball_lost_after_s)
        lost = world.localisation.lost
        if self.mode == "glance":
            target = self._glance_target
            arrived = (abs(yaw_now - target[0]) < math.radians(s.arrive_tolerance_deg)
                       and abs(pitch_now - target[1]) < math.radians(2 * s.arrive_tolerance_deg))
            if arrived and self._arrived_at is None:
                self._arrived_at = now
            done = ((self._arrived_at is not None and now - self._arrived_at >= s.glance_hold_s)
                    or now - self._glance_started > s.glance_timeout_s)
            if not done:
                return self._set(target)
            self.mode = "track"
            self._track_since = now
            self._last_glance_end = now
            self._recent.clear()
        if lost or not ball_ok:
            self.mode = "scan"
            return self._set(self._scan(world))
        if self.mode == "scan":
            self.mode = "track"
            self._track_since = now
        track = self._ball_angles(world)
        if self._needs_glance(world, now):
            glance = self._choose_glance(world, track)
            if glance is not None:
                self.mode = "glance"
                self._glance_target = glance
                self._glance_started = now
                self._arrived_at = None
                self.glances += 1
                return self._set(glance)
            self._last_glance_end = now  # nothing better to look at: try again later
        return self._set(track)

    def apply(self, targets: np.ndarray, world: "WorldModel") -> np.ndarray:
        """Joint targets with HeadYaw and HeadPitch set by :meth:`step` (a copy)."""
        yaw, pitch = self.step(world)
        out = np.array(targets, dtype=float)
        out[YAW], out[PITCH] = yaw, pitch
        return out

    # --- internals ------------------------------------------------------------------------

    def _set(self, target: tuple[float, float]) -> tuple[float, float]:
        """Clip to the joint range and move at most `max_speed_radps` from the last target (a
        fast head shakes a walking robot off its feet)."""
        s = self.spec
        limit = math.radians(s.max_yaw_deg)
        low, high = (math.radians(a) for a in s.pitch_limits_deg)
        yaw, pitch = min(max(target[0], -limit), limit), min(max(target[1], low), high)
        if self._previous_target is not None:
            step = s.max_speed_radps * self._cycle_s
            py, pp = self._previous_target
            yaw = py + min(max(yaw - py, -step), step)
            pitch = pp + min(max(pitch - pp, -step), step)
        self.target = self._previous_target = (yaw, pitch)
        return self.target

    def _camera_height(self, world: "WorldModel") -> float:
        state = world.body.state
        return float(state.camera.position[2]) if state is not None else 0.45

    def _ball_angles(self, world: "WorldModel") -> tuple[float, float]:
        x, y = world.ball.position
        distance = math.hypot(x, y)
        depression = math.atan2(self._camera_height(world) - world.ball.spec.radius,
                                max(distance, 1e-3))
        return math.atan2(y, x), depression - math.radians(self.spec.ball_pitch_offset_deg)

    def _needs_glance(self, world: "WorldModel", now: float) -> bool:
        s = self.spec
        if now - self._last_glance_end < s.glance_period_s:
            return False
        few = len(self._recent) == self._recent.maxlen and max(self._recent) < s.min_landmarks
        unsure = world.localisation.position_sigma_m > s.localisation_sigma_m
        return few or unsure

    def _choose_glance(self, world: "WorldModel", track: tuple[float, float]
                       ) -> tuple[float, float] | None:
        """The head yaw showing the most landmarks not in the tracking view (ball kept in view
        when it can be); None if no yaw shows more."""
        s = self.spec
        half = math.radians(s.view_half_angle_deg)
        limit = math.radians(s.max_yaw_deg)
        landmarks = np.array([p[:2] for p in world.field.landmarks.values()])
        local = transform_points(inverse(world.pose), landmarks)
        bearings = np.arctan2(local[:, 1], local[:, 0])
        candidates = np.clip(np.concatenate([bearings, bearings - half * 0.8,
                                             bearings + half * 0.8]), -limit, limit)

        def seen(yaw):
            return np.abs(np.angle(np.exp(1j * (bearings - yaw)))) < half

        in_track = seen(track[0])
        best, best_score = None, 0.0
        for yaw in candidates:
            view = seen(yaw)
            score = float(np.sum(view & ~in_track)) + 0.5 * float(np.sum(view & in_track))
            if abs(math.remainder(track[0] - yaw, 2 * math.pi)) < half:
                score += 0.75  # the ball stays in view
            if score > best_score:
                best, best_score = float(yaw), score
        if best is None or best_score <= 0.5 * float(np.sum(in_track)) + 0.75:
            return None
        return best, math.radians(s.scan_pitch_deg[1])

    def _scan(self, world: "WorldModel") -> tuple[float, float]:
        s = self.spec
        amplitude = math.radians(s.scan_yaw_deg)
        self._scan_phase += self._scan_direction * s.scan_speed_radps * world.cycle_s
        if abs(self._scan_phase) >= amplitude:
            self._scan_phase = math.copysign(amplitude, self._scan_phase)
            self._scan_direction *= -1.0
            self._scan_sweep += 1
        pitch = math.radians(s.scan_pitch_deg[self._scan_sweep % 2])
        return self._scan_phase, pitch


class WithHead(Behavior):
    """Any behavior, its head driven by a :class:`HeadControl`."""

    def __init__(self, inner: Behavior, head: HeadControl) -> None:
        self.inner, self.head = inner, head
        self.name = inner.name

    def start(self, world: "WorldModel", **arguments) -> None:
        self.inner.start(world, **arguments)

    def step(self, world: "WorldModel") -> np.ndarray:
        return self.head.apply(self.inner.step(world), world)

    def done(self) -> bool:
        return self.inner.done()

    def interruptible(self) -> bool:
        return self.inner.interruptible()
