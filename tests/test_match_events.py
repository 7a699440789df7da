"""The judge of passes: a pass is completed when the ball, once rolling, passes near the
receiver in time; one not played is no attempt."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from agent.soccer_decision import KickRecord, SoccerDecision
from configs import CONFIG_DIR, load
from configs.soccer_schema import SoccerSpec
from sim.match_events import PlayJudge


class _World:
    def __init__(self):
        self.time_s, self.ball, self.velocity = 0.0, np.zeros(3), np.zeros(3)

    def ball_position(self):
        return self.ball

    def ball_velocity(self):
        return self.velocity


def _player(team, number, xy, decision=None):
    pose = SimpleNamespace(position=np.array([*xy, 0.3]))
    robot = SimpleNamespace(link_pose=lambda name: pose)
    agent = SimpleNamespace(decision=SimpleNamespace(inner=decision)) if decision else None
    return SimpleNamespace(team=team, number=number, side="left", robot=robot, agent=agent)


def _simulation(players):
    world = _World()
    events = []
    return SimpleNamespace(world=world, players=players, events=events,
                           log_event=lambda kind, text: events.append((kind, text)))


def _decision():
    spec = load(SoccerSpec, CONFIG_DIR / "soccer.yaml")
    return SoccerDecision(spec, 2, (0.0, 0.0, 0.0))


def _roll(simulation, judge, points, speed=1.0):
    for xy in points:
        simulation.world.time_s += 0.1
        simulation.world.ball = np.array([*xy, 0.04])
        simulation.world.velocity = np.array([speed, 0.0, 0.0])
        judge.update(simulation)


def test_a_pass_that_rolls_by_the_receiver_is_completed():
    passer = _decision()
    simulation = _simulation([_player("blue", 2, (0, 0), passer), _player("blue", 3, (2.0, 0.2))])
    judge = PlayJudge(pass_success_m=0.3, pass_watch_s=6.0, rolling_mps=0.3)
    passer.kicks.append(KickRecord(0.0, "pass", (2.0, 0.2), 3, 2.2, 0.0, "pass to #3"))
    judge.update(simulation)
    passer.kicks[0].finished_s, passer.kicks[0].kicked = 0.5, True
    _roll(simulation, judge, [(x, 0.0) for x in np.linspace(0.2, 2.2, 12)])
    assert len(judge.attempted) == 1 and len(judge.completed) == 1
    assert any("pass completed" in text for _, text in simulation.events)


def test_a_pass_that_stops_short_is_missed_and_one_not_played_is_no_attempt():
    passer = _decision()
    simulation = _simulation([_player("blue", 2, (0, 0), passer), _player("blue", 3, (3.0, 0.0))])
    judge = PlayJudge(pass_success_m=0.3, pass_watch_s=1.0, rolling_mps=0.3)
    passer.kicks.append(KickRecord(0.0, "pass", (3.0, 0.0), 3, 3.0, 0.0, "pass to #3"))
    judge.update(simulation)
    passer.kicks[0].finished_s, passer.kicks[0].kicked = 0.1, True
    _roll(simulation, judge, [(x, 0.0) for x in np.linspace(0.2, 1.5, 20)])
    assert len(judge.attempted) == 1 and not judge.completed
    assert judge.passes[0].nearest_m > 1.4
    passer.kicks.append(KickRecord(3.0, "pass", (3.0, 0.0), 3, 3.0, 0.0, "pass to #3",
                                   finished_s=3.5, kicked=False))
    judge.update(simulation)
    assert len(judge.attempted) == 1  # the refused one is not an attempt
    passer.kicks.append(KickRecord(4.0, "pass", (3.0, 0.0), 3, 3.0, 0.0, "pass to #3",
                                   finished_s=4.5, kicked=False, dropped="an opponent in the line"))
    judge.update(simulation)
    assert len(judge.attempted) == 1
    assert [text for _, text in simulation.events if "dropped" in text] == [
        "blue 2 -> #3: pass dropped (an opponent in the line)"]


def test_shots_are_counted():
    passer = _decision()
    simulation = _simulation([_player("blue", 2, (0, 0), passer)])
    judge = PlayJudge(pass_success_m=0.3, pass_watch_s=6.0, rolling_mps=0.3)
    passer.kicks.append(KickRecord(0.0, "shot", (4.5, 0.0), None, 2.0, 0.0, "shot"))
    judge.update(simulation)
    assert judge.shots == 1 and simulation.events[0][0] == "shot"
