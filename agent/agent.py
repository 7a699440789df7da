"""The agent: one method per 20 ms cycle, a Perception in and an Action out.

sense -> world model -> decide -> act. A :class:`Decision` chooses, every cycle, which behavior
of the library runs (and with which arguments); the behavior manager switches at safe moments.
The default decision stands; benchmarks plug in their own, and the match's decision layer is
one more Decision.
"""
from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Callable, Protocol

from agent.interface import Action, Perception
from behaviors.base import Behavior, BehaviorManager
from behaviors.head_control import HeadControl
from behaviors.kick.body import KickBody
from behaviors.keyframe_kick import KeyframeKick
from behaviors.kick.omni_kick import OmniKick
from behaviors.motion.robot_model import RobotModel
from behaviors.stand import Stand
from behaviors.walk.library import locomotion_behaviors
from configs import CONFIG_DIR, load
from configs.keyframe_schema import KeyframeKickSpec
from configs.kick_schema import KickSpec
from configs.schema import AgentSpec, StandSpec
from world_model.world_model import WorldModel

log = logging.getLogger(__name__)

KICK_CONFIG = CONFIG_DIR / "kick.yaml"
KEYFRAME_KICK_CONFIG = CONFIG_DIR / "keyframe_kick.yaml"


@dataclass
class StageTimes:
    """Wall-clock seconds spent in each stage of the loop, summed over cycles."""

    world_model_s: float = 0.0
    decide_s: float = 0.0
    act_s: float = 0.0
    cycles: int = 0

    def as_dict(self) -> dict:
        n = max(self.cycles, 1)
        return {"cycles": self.cycles, "world_model_us": 1e6 * self.world_model_s / n,
                "decide_us": 1e6 * self.decide_s / n, "act_us": 1e6 * self.act_s / n}


@dataclass
class AgentConfig:
    agent: AgentSpec
    stand: StandSpec
    cycle_s: float
    kick: KickSpec | None = None  # default: configs/kick.yaml
    keyframe_kick: KeyframeKickSpec | None = None  # default: configs/keyframe_kick.yaml

    def kick_spec(self) -> KickSpec:
        if self.kick is None:
            self.kick = load(KickSpec, KICK_CONFIG)
        return self.kick

    def keyframe_kick_spec(self) -> KeyframeKickSpec:
        if self.keyframe_kick is None:
            self.keyframe_kick = load(KeyframeKickSpec, KEYFRAME_KICK_CONFIG)
        return self.keyframe_kick


class Decision(Protocol):
    """Chooses the behavior for this cycle: calls ``behaviors.request(name, **arguments)``.
    A decision may also have ``outgoing() -> (say, beam)``: a team message (str or None) and a
    beam pose (x, y, theta field frame, or None) for this cycle's Action."""

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None: ...


class StandStill:
    """The simplest decision: stand."""

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        behaviors.request("stand")


BehaviorFactory = Callable[[AgentConfig, RobotModel, WorldModel], dict[str, Behavior]]


LOCOMOTION = ("walk", "walk_to_pose", "fall", "getup")


def default_behaviors(config: AgentConfig, robot_model: RobotModel, world: WorldModel
                      ) -> dict[str, Behavior]:
    """The behavior library every agent carries: stand, the omnidirectional kick, the keyframe
    kick (the baseline), and the walk, walk-to-pose, safe fall and get-up of
    `behaviors.walk.library`."""
    locomotion = locomotion_behaviors(config, robot_model, world)
    kick_spec = config.kick_spec()
    return {
        "stand": Stand(config.stand, robot_model.max_velocity),
        "kick": OmniKick(kick_spec, KickBody(model=robot_model,
                                             twist_weight=kick_spec.planning.ik_twist_weight),
                         world.world_spec.ball.radius),
        "keyframe_kick": KeyframeKick(config.keyframe_kick_spec()),
        **{name: locomotion[name] for name in LOCOMOTION},
    }


class Agent:
    """One player: its own robot model, world model, behavior library and decision."""

    def __init__(self, config: AgentConfig, decision: Decision | None = None,
                 behaviors: BehaviorFactory = default_behaviors,
                 robot_model: RobotModel | None = None) -> None:
        self.robot_model = robot_model or RobotModel()
        self.world = WorldModel(config.agent, config.cycle_s, robot_model=self.robot_model)
        self.behaviors = BehaviorManager(behaviors(config, self.robot_model, self.world),
                                         initial="stand")
        self.head = HeadControl(self.world.world_spec.head)
        self.decision = decision or StandStill()
        self.times = StageTimes()
        self.pending_say: str | None = None
        self.decision_errors = 0

    def step(self, perception: Perception) -> Action:
        t0 = time.perf_counter()
        self.world.update(perception)
        t1 = time.perf_counter()
        try:
            self.decision.decide(self.world, self.behaviors)
        except Exception:  # a faulty decision: this player stands, the game goes on
            self.decision_errors += 1
            log.exception("decision raised; standing")
            self.behaviors.request("stand")
        t2 = time.perf_counter()
        targets = self.behaviors.step(self.world)
        if not self.behaviors.current.owns_head:
            targets = self.head.apply(targets, self.world)
        say, beam = self.pending_say, None
        outgoing = getattr(self.decision, "outgoing", None)
        if outgoing is not None:
            said, beam = outgoing()
            say = said or say
        action = Action(joint_targets=targets, say=say, beam=beam)
        self.pending_say = None
        t3 = time.perf_counter()
        self.times.world_model_s += t1 - t0
        self.times.decide_s += t2 - t1
        self.times.act_s += t3 - t2
        self.times.cycles += 1
        return action
