"""The locomotion behavior library and decisions that drive it.

:func:`locomotion_behaviors` is a behavior factory for ``agent.agent.Agent`` (same signature as
``agent.agent.default_behaviors``): stand, walk, walk_to_pose, fall and getup.

:class:`FallGuard` wraps any decision with the reflexes every player needs: when the fall
detector (IMU) says the robot is falling it requests ``fall`` (safe-fall posture), once lying
still ``getup``, then ``stand``, and hands control back to the wrapped decision.
:class:`CommandedWalk` walks with a fixed or time-varying (vx, vy, omega) command.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable


from behaviors.base import Behavior, BehaviorManager
from behaviors.motion.leg_ik import LegIK
from behaviors.motion.robot_model import RobotModel
from behaviors.stand import Stand
from behaviors.walk.walk import Walk
from configs import CONFIG_DIR, load
from configs.walk_schema import GetupConfig, WalkConfig

WALK_CONFIG = CONFIG_DIR / "walk.yaml"
GETUP_CONFIG = CONFIG_DIR / "getup.yaml"


def load_walk_config(path: str | Path = WALK_CONFIG) -> WalkConfig:
    return load(WalkConfig, path)


def load_getup_config(path: str | Path = GETUP_CONFIG) -> GetupConfig:
    return load(GetupConfig, path)


def locomotion_behaviors(config, robot_model: RobotModel, world=None,
                         walk_config: WalkConfig | None = None,
                         getup_config: GetupConfig | None = None,
                         pose_estimate=None) -> dict[str, Behavior]:
    """stand, walk, walk_to_pose, fall, getup: a behavior factory with the signature of
    ``agent.agent.default_behaviors`` (config: AgentConfig; the world model is not needed).
    `pose_estimate(world) -> (x, y, theta)` is walk_to_pose's default pose estimate (default:
    the walk's odometry; :func:`behaviors.walk_to_pose.field_pose` uses the localisation)."""
    from behaviors.fall import SafeFall
    from behaviors.getup import GetUp
    from behaviors.walk_to_pose import WalkToPose

    walk_config = walk_config or load_walk_config()
    getup_config = getup_config or load_getup_config()
    stand_posture = config.stand.posture_rad
    walk = Walk(walk_config.walk, config.cycle_s, robot_model, stand_posture, LegIK())
    return {
        "stand": Stand(config.stand, robot_model.max_velocity),
        "walk": walk,
        "walk_to_pose": WalkToPose(walk_config.walk_to_pose, walk, pose_estimate),
        "fall": SafeFall(getup_config.fall, robot_model.max_velocity),
        "getup": GetUp(getup_config.getup, config.stand, robot_model.max_velocity),
    }


class FallGuard:
    """Decision wrapper: fall -> getup -> stand reflexes around an inner decision. An inner
    decision with a `fell(world, behaviors)` method is told when a fall takes its behaviors
    over (what it was doing, e.g. a walk toward a ball spot, will not finish)."""

    def __init__(self, inner, fall_spec=None) -> None:
        from behaviors.fall import FallDetector

        self.inner = inner
        self.detector = FallDetector((fall_spec or load_getup_config().fall))
        self.state = "normal"  # normal, falling, getting_up, recovering
        self.falls = 0

    def outgoing(self):
        """The inner decision's team message and beam (see agent.agent.Decision)."""
        inner = getattr(self.inner, "outgoing", None)
        return inner() if inner is not None else (None, None)

    @property
    def down(self) -> bool:
        """Falling or getting up: the inner decision is not running."""
        return self.state != "normal"

    def decide(self, world, behaviors: BehaviorManager) -> None:
        self.detector.update(world)
        current = behaviors.current_name
        if self.state == "normal":
            if self.detector.falling:
                self.state, self.falls = "falling", self.falls + 1
                fell = getattr(self.inner, "fell", None)
                if fell is not None:
                    fell(world, behaviors)
            else:
                self.inner.decide(world, behaviors)
                return
        if self.state == "falling":
            behaviors.request("fall")
            if current == "fall" and behaviors.current.done():
                self.state = "getting_up"
        if self.state == "getting_up":
            behaviors.request("getup")
            if current == "getup" and behaviors.current.done():
                # up: stand and hand back; still down after its retries: lie still, try again
                up = getattr(behaviors.current, "succeeded", True)
                self.state = "recovering" if up else "falling"
                self.detector.reset()
                if not up:
                    behaviors.request("fall")
        if self.state == "recovering":
            behaviors.request("stand")
            if current == "stand" and behaviors.current.done():
                self.state = "normal"


class CommandedWalk:
    """Walk with command(t) -> (vx, vy, omega), or a constant command; stand before `start_s`."""

    def __init__(self, command: Callable[[float], tuple] | tuple = (0.0, 0.0, 0.0),
                 start_s: float = 0.0) -> None:
        self.command = command
        self.start_s = start_s

    def decide(self, world, behaviors: BehaviorManager) -> None:
        if world.time_s < self.start_s:
            behaviors.request("stand")
            return
        c = self.command(world.time_s) if callable(self.command) else self.command
        behaviors.request("walk", vx=float(c[0]), vy=float(c[1]), omega=float(c[2]))
