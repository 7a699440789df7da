"""A decision for kick experiments with the keyframe kick: the classic preparation, walking
around the ball to the kick's ideal alignment, then the fixed kick.

Stand until the ball estimate has settled (as the omnidirectional kick's decision does; the
decision time is the same moment), walk around the ball to the aligned pose for the direction
asked (`behaviors.ball_approach`: circling it at a distance while on the wrong side, then
straight in), stop, let the ball estimate settle again and check the alignment (ball in the
window ahead of the kicking foot, heading within tolerance); kick if aligned, else approach
again, at most ``approach.max_attempts`` times and within ``approach.timeout_s``.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from agent.kick_decision import KickDecision
from behaviors.ball_approach import (aligned_pose, alignment_error, ball_seen_from,
                                     choose_foot, pose_from_waypoint, robot_in_kick_frame)
from behaviors.base import BehaviorManager
from behaviors.walk.footsteps import wrap_angle
from configs.keyframe_schema import KeyframeKickSpec
from world_model.world_model import WorldModel


@dataclass
class KeyframeKickOnce(KickDecision):
    """Prepare (walk to the alignment) and kick once with the keyframe kick; stand after.
    Steps: settle, approach, check, kick."""

    spec: KeyframeKickSpec | None = None
    approaches: int = 0  # walks to the aligned pose started
    walk_s: float = 0.0  # time spent walking (s)
    given_up: str | None = None  # why the kick was not done
    kick_foot: str | None = None
    _walk_started: float = field(default=0.0, repr=False)
    _stopping: bool = field(default=False, repr=False)  # aligned while walking: stop
    _poses: deque = field(default_factory=deque, repr=False)  # (time s, robot pose in K)

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        self._track_heading(world)
        if self.finished:
            if behaviors.current.done():
                behaviors.request("stand")
            return
        if self.kick_time_s is not None and self._state != "kick" \
                and world.time_s - self.kick_time_s > self.spec.approach.timeout_s:
            self._give_up(behaviors, f"not aligned within {self.spec.approach.timeout_s} s")
            return
        if self._state == "approach":
            self._approaching(world, behaviors)
        elif self._state == "kick":
            if behaviors.current_name == "keyframe_kick" and behaviors.current.done():
                self.finished = True
                behaviors.request("stand")
        elif self._ball_settled(world, behaviors) and self._steady(world, self.spec.steady):
            self._decide_from_here(world, behaviors)

    def _robot_in_k(self, world: WorldModel) -> np.ndarray:
        """The robot's pose in the kick frame K (`behaviors.ball_approach`)."""
        heading = self.turned_rad - math.radians(self.direction_deg)
        return robot_in_kick_frame(world.ball.position, heading)

    def _decide_from_here(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        """The ball has settled: kick if aligned, else (re)start the approach."""
        if self.kick_time_s is None:
            self.kick_time_s = world.time_s
            self._track_heading(world)
        robot_k = self._robot_in_k(world)
        if self.kick_foot is None:
            self.kick_foot = choose_foot(self.spec.alignment, robot_k, self.foot)
        error = alignment_error(self.spec.alignment, world.ball.position, robot_k[2],
                                self.kick_foot)
        if error is None:
            behaviors.request("keyframe_kick", foot=self.kick_foot)
            self.kick_request_s = world.time_s
            self.kicked_foot = self.kick_foot
            self._state = "kick"
            return
        if self.approaches >= self.spec.approach.max_attempts:
            self._give_up(behaviors, f"not aligned after {self.approaches} approaches: {error}")
            return
        self.approaches += 1
        behaviors.request("walk_to_pose", x=0.0, y=0.0, theta=0.0,
                          pose_estimate=self._pose_from_waypoint,
                          settings=dict(self.spec.approach.walk_to_pose))
        self._walk_started = world.time_s
        self._poses.clear()
        self._stopping = False
        self._state = "approach"

    def _smoothed_robot_in_k(self, world: WorldModel) -> np.ndarray:
        """The robot's pose in K averaged over the last `approach.smoothing_s`."""
        now = self._robot_in_k(world)
        self._poses.append((world.time_s, now))
        while world.time_s - self._poses[0][0] > self.spec.approach.smoothing_s:
            self._poses.popleft()
        poses = np.array([p for _, p in self._poses])
        mean = poses.mean(axis=0)
        mean[2] = now[2] + float(np.mean([wrap_angle(p[2] - now[2]) for p in poses]))
        return mean

    def _pose_from_waypoint(self, world: WorldModel) -> tuple[float, float, float]:
        """The robot's pose in the frame of the approach's current waypoint, from the ball
        estimate (vision) and the heading change (IMU), smoothed over the pelvis sway:
        walk_to_pose walks to that frame's origin."""
        robot_k = self._smoothed_robot_in_k(world)
        a = self.spec.alignment
        if self._stopping or alignment_error(a, ball_seen_from(robot_k), robot_k[2],
                                             self.kick_foot, self.spec.approach.stop_within_fraction) is None:
            self._stopping = True  # aligned: no error left, the walk stops
            return 0.0, 0.0, 0.0
        return pose_from_waypoint(self.spec.approach.orbit, robot_k, aligned_pose(a, self.kick_foot))

    def _approaching(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if behaviors.current_name == "walk_to_pose" and behaviors.current.done():
            self.walk_s += world.time_s - self._walk_started
            self._seen_since = None
            self._state = "settle"
            behaviors.request("stand")

    def _give_up(self, behaviors: BehaviorManager, reason: str) -> None:
        self.given_up = reason
        self.finished = True
        behaviors.request("stand")


def preparation_summary(decision: KeyframeKickOnce) -> dict:
    """JSON-ready account of the preparation before the keyframe kick."""
    return {"approaches": decision.approaches, "walk_s": round(decision.walk_s, 3),
            "given_up": decision.given_up}
