"""The agent: one method per 20 ms cycle, a Perception in and an Action out.

sense -> world model -> decide -> act. This foundation's decision is to stand; the decision
layer of the match issue replaces `decide`.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

from agent.interface import Action, Perception
from behaviors.base import BehaviorManager
from behaviors.motion.robot_model import RobotModel
from behaviors.stand import Stand
from configs.schema import AgentSpec, StandSpec
from world_model.world_model import WorldModel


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


class Agent:
    """One player. Holds its own robot model, world model and behaviors."""

    def __init__(self, config: AgentConfig, robot_model: RobotModel | None = None) -> None:
        self.robot_model = robot_model or RobotModel()
        self.world = WorldModel(config.agent, config.cycle_s)
        self.behaviors = BehaviorManager(
            {"stand": Stand(config.stand, self.robot_model.max_velocity)}, initial="stand")
        self.times = StageTimes()
        self.pending_say: str | None = None

    def decide(self) -> None:
        """Choose the behavior for this cycle (foundation: always stand)."""
        self.behaviors.request("stand")

    def step(self, perception: Perception) -> Action:
        t0 = time.perf_counter()
        self.world.update(perception)
        t1 = time.perf_counter()
        self.decide()
        t2 = time.perf_counter()
        targets = self.behaviors.step(self.world)
        action = Action(joint_targets=targets, say=self.pending_say)
        self.pending_say = None
        t3 = time.perf_counter()
        self.times.world_model_s += t1 - t0
        self.times.decide_s += t2 - t1
        self.times.act_s += t3 - t2
        self.times.cycles += 1
        return action
