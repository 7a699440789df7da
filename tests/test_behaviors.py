"""The behavior interface, the manager's switching rules, and Stand."""
from __future__ import annotations

import numpy as np
import pytest

from agent.interface import JOINT_NAMES
from behaviors.base import Behavior, BehaviorManager
from behaviors.stand import Stand, minimum_jerk


class FakeWorld:
    def __init__(self, angles=None):
        self.time_s = 0.0
        self.joint_angles = np.zeros(len(JOINT_NAMES)) if angles is None else angles


class Recording(Behavior):
    def __init__(self, name, interruptible=True):
        self.name, self._interruptible, self.starts = name, interruptible, []

    def start(self, world, **arguments):
        self.starts.append(arguments)

    def step(self, world):
        return np.full(len(JOINT_NAMES), float(len(self.starts)))

    def interruptible(self):
        return self._interruptible


def test_manager_waits_for_an_interruptible_moment():
    kick, stand = Recording("kick", interruptible=False), Recording("stand")
    manager = BehaviorManager({"kick": kick, "stand": stand}, initial="kick")
    world = FakeWorld()
    manager.step(world)
    manager.request("stand")
    manager.step(world)
    assert manager.current_name == "kick"  # not interruptible: still kicking
    kick._interruptible = True
    manager.step(world)
    assert manager.current_name == "stand" and len(stand.starts) == 1


def test_repeated_requests_do_not_restart_and_new_arguments_do():
    walk = Recording("walk")
    manager = BehaviorManager({"walk": walk}, initial="walk")
    world = FakeWorld()
    for _ in range(3):
        manager.request("walk", vx=0.1)
        manager.step(world)
    assert walk.starts == [{"vx": 0.1}]  # the request came before the first start
    manager.request("walk", vx=0.2)
    manager.step(world)
    assert walk.starts[-1] == {"vx": 0.2}
    with pytest.raises(KeyError, match="unknown behavior 'fly'"):
        manager.request("fly")


def test_minimum_jerk_profile():
    assert minimum_jerk(0.0) == 0.0 and minimum_jerk(1.0) == 1.0
    assert minimum_jerk(0.5) == pytest.approx(0.5)
    assert minimum_jerk(-1.0) == 0.0 and minimum_jerk(2.0) == 1.0
    s = np.linspace(0, 1, 1001)
    speed = np.gradient([minimum_jerk(x) for x in s], s)
    assert speed.max() == pytest.approx(1.875, rel=1e-3)  # the factor Stand times with


def test_stand_reaches_the_posture_smoothly_within_its_speed_budget(stand_spec):
    max_velocity = np.full(len(JOINT_NAMES), 4.0)
    stand = Stand(stand_spec, max_velocity)
    world = FakeWorld(np.zeros(len(JOINT_NAMES)))
    stand.start(world)
    previous, peak = world.joint_angles, 0.0
    while not stand.done():
        world.time_s += 0.02
        targets = stand.step(world)
        peak = max(peak, np.max(np.abs(targets - previous)) / 0.02)
        previous = targets
    assert targets == pytest.approx(stand.posture)
    assert peak <= stand_spec.transition_speed_fraction * 4.0 * 1.01
    assert world.time_s >= stand_spec.min_transition_s
