"""The Perception/Action exchange: what agents receive, when, and what they may do."""
from __future__ import annotations

import numpy as np
import pytest

from agent.interface import JOINT_NAMES, Action
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation


class Scripted:
    """An agent that records its perceptions and replays fixed actions."""

    def __init__(self, targets, say=None, beam=None, fail_at=None):
        self.targets, self.say, self.beam, self.fail_at = targets, say, beam, fail_at
        self.perceptions = []

    def step(self, perception):
        self.perceptions.append(perception)
        if self.fail_at is not None and len(self.perceptions) == self.fail_at:
            raise RuntimeError("boom")
        return Action(self.targets, beam=self.beam, say=self.say)


@pytest.fixture
def simulation(spl_field, sim_spec):
    s = Simulation(spl_field, sim_spec, load_body(), Referee(spl_field, 0.042, 30.0), seed=1)
    yield s
    s.close()


def test_vision_every_third_cycle_one_cycle_late(simulation, stand_angles, sim_spec):
    agent = Scripted(stand_angles)
    simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles, agent)
    simulation.world.place_ball((0.0, 0.0))
    for _ in range(9):
        simulation.step()
    spec = sim_spec.sensors.vision
    with_vision = [i for i, p in enumerate(agent.perceptions) if p.vision is not None]
    assert with_vision == [k * spec.update_cycles + spec.latency_cycles for k in range(3)]
    seen = agent.perceptions[with_vision[-1]]
    assert seen.vision.time_s == pytest.approx(seen.time_s - 0.02 * spec.latency_cycles)
    # The ball is 1 m ahead of a robot looking straight: seen at about 1 m, below the horizon.
    distance, horizontal, vertical = seen.vision.ball
    assert 0.95 < distance < 1.15 and abs(horizontal) < 0.05 and vertical < 0
    assert {"G1R", "G2R"} <= set(seen.vision.landmarks)  # the far goal is in view
    assert "G1L" not in seen.vision.landmarks  # the own goal is behind
    assert len(seen.vision.lines) > 3
    assert seen.joint_angles.shape == (len(JOINT_NAMES),)
    assert seen.game.side == "left" and seen.game.number == 1


def test_messages_reach_teammates_only_cut_to_the_limit(simulation, stand_angles, sim_spec):
    talker = Scripted(stand_angles, say="x" * 40)
    mate, opponent = Scripted(stand_angles), Scripted(stand_angles)
    simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles, talker)
    simulation.add_player("blue", 2, "left", (-2.0, 1.0, 0.0), stand_angles, mate)
    simulation.add_player("red", 1, "right", (1.0, 0.0, np.pi), stand_angles, opponent)
    simulation.step()
    simulation.step()
    assert mate.perceptions[1].heard == [(1, "x" * sim_spec.say_max_chars)]
    assert opponent.perceptions[1].heard == [] and talker.perceptions[1].heard == []


def test_beam_only_before_kick_off(simulation, stand_angles):
    agent = Scripted(stand_angles, beam=(-2.0, 1.0, 0.5))
    player = simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles, agent)
    simulation.step()  # BeforeKickOff: the beam is honoured
    assert player.robot.torso_pose().position[:2] == pytest.approx([-2.0, 1.0], abs=0.01)
    agent.beam = (3.0, 0.0, 0.0)
    for _ in range(3):  # PlayOn: ignored
        simulation.step()
    assert player.robot.torso_pose().position[0] < 0


def test_a_failing_agent_is_logged_and_the_game_goes_on(simulation, stand_angles):
    good, bad = Scripted(stand_angles), Scripted(stand_angles, fail_at=2)
    simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles, good)
    faulty = simulation.add_player("red", 1, "right", (1.0, 0.0, np.pi), stand_angles, bad)
    for _ in range(5):
        simulation.step()
    assert faulty.errors == 1 and len(good.perceptions) == 5 and len(bad.perceptions) == 5
    assert any(e.kind == "error" for e in simulation.events)


def test_a_fall_is_counted_once_until_the_robot_is_up_again(sim_spec):
    """A robot whose tilt goes back and forth across fallen_tilt_deg (lying against a post)
    falls once; it falls again only after its torso was back within upright_tilt_deg."""
    import math
    from types import SimpleNamespace

    from sim.simulation import Simulation

    tilt = {"deg": 0.0}
    robot = SimpleNamespace(torso_tilt=lambda: math.radians(tilt["deg"]),
                            is_fallen=lambda: tilt["deg"] > sim_spec.fallen_tilt_deg)
    player = SimpleNamespace(robot=robot, falls=0, fallen=False, max_tilt_rad=0.0, team="blue",
                             number=1)
    events = []
    simulation = SimpleNamespace(players=[player], sim=sim_spec,
                                 log_event=lambda kind, text: events.append(kind))
    for deg in (10, 55, 45, 55, 48, 60, 35, 52, 20, 55):
        tilt["deg"] = deg
        Simulation._watch_falls(simulation)
    assert player.falls == 2 and events == ["fall", "fall"]
