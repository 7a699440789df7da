"""Agents stepped in a worker process (sim/agent_host.py): the same game, errors reported."""
from __future__ import annotations

import dataclasses
import pickle

import numpy as np
import pytest

from agent.interface import Action
from sim.agent_host import AgentHost, AgentHostError, pack, unpack
from sim.match import MatchSettings, play
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation


class Replay:
    """Holds fixed targets; raises at its `fail_at`-th cycle; counts what it perceived."""

    def __init__(self, targets, fail_at=None):
        self.targets, self.fail_at, self.cycles = np.asarray(targets), fail_at, 0
        self.times, self.decision_errors = None, 0

    def step(self, perception):
        self.cycles += 1
        if self.cycles == self.fail_at:
            raise RuntimeError("boom")
        return Action(self.targets, say=f"c{self.cycles}")


class Counting(Replay):
    """Turns its head by 0.01 rad more each cycle: the physics shows whose Action it used."""

    def step(self, perception):
        self.cycles += 1
        targets = self.targets.copy()
        targets[0] = 0.01 * self.cycles
        return Action(targets)


def unbuildable():
    raise ValueError("no such robot")


def _comparable(result: dict) -> dict:
    timing = {"wall_s", "rtf", "agent_wall_s", "physics_wall_s", "memory"}
    return {"summary": {k: v for k, v in result["summary"].items() if k not in timing},
            "events": result["events"], "kicks": result["kicks"],
            "players": [{k: v for k, v in p.items() if k != "stage_times"}
                        for p in result["players"]]}


@pytest.mark.slow
def test_hosted_agents_play_the_same_game_to_the_bit():
    def game(processes):
        return play(MatchSettings(field="spl", team_size=2, seed=3, quiet=True, duration_s=3.0,
                                  agent_processes=processes), progress=lambda *a: None)

    local, hosted = game(1), game(2)
    assert _comparable(hosted) == _comparable(local)
    # the hosted players' stage times come back from the worker: every cycle counted
    cycles = round(hosted["summary"]["duration_s"] / 0.02)
    assert [p["stage_times"]["cycles"] for p in hosted["players"]] == [cycles] * 4


def test_a_hosted_agent_that_raises_is_counted_and_the_game_goes_on(spl_field, sim_spec,
                                                                    stand_angles):
    simulation = Simulation(spl_field, sim_spec, load_body(), Referee(spl_field, 0.042, 30.0))
    host = AgentHost({0: (Replay, (stand_angles, 2))})
    try:
        player = simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles,
                                       host.agents[0])
        mate = simulation.add_player("blue", 2, "left", (-1.0, 1.0, 0.0), stand_angles,
                                     Replay(stand_angles))
        for _ in range(4):
            simulation.step()
        assert player.errors == 1 and mate.errors == 0
        assert [e.kind for e in simulation.events].count("error") == 1
        # what the hosted agent said in the last cycle waits in its teammate's inbox
        assert mate.inbox == [(1, "c4")] and mate.agent.cycles == 4
    finally:
        simulation.close()
    assert not host.process.is_alive()


def test_an_agent_that_cannot_be_built_is_reported():
    host = AgentHost({0: (unbuildable, ())})
    try:
        with pytest.raises(AgentHostError, match="no such robot"):
            host.send({0: None})
    finally:
        host.close()


def test_a_dead_agent_process_is_reported_not_waited_for(stand_angles):
    host = AgentHost({0: (Replay, (stand_angles,))})
    host.process.kill()
    host.process.join()
    with pytest.raises(AgentHostError, match="exited"):
        host.send({0: None})
        host.receive()
    host.close()


def test_match_rejects_zero_agent_processes():
    with pytest.raises(ValueError, match="--agent-processes"):
        play(MatchSettings(field="spl", team_size=1, duration_s=0.1, agent_processes=0))


def _identical(a, b) -> bool:
    """Equal to the bit, with the same types (arrays: same dtype and shape)."""
    if isinstance(a, np.ndarray):
        return (isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape
                and a.tobytes() == b.tobytes())
    if dataclasses.is_dataclass(a):
        return type(a) is type(b) and all(_identical(getattr(a, f.name), getattr(b, f.name))
                                          for f in dataclasses.fields(a))
    if isinstance(a, dict):
        return (isinstance(b, dict) and list(a) == list(b)
                and all(_identical(a[k], b[k]) for k in a))
    if isinstance(a, (list, tuple)):
        return (type(a) is type(b) and len(a) == len(b)
                and all(_identical(x, y) for x, y in zip(a, b)))
    return type(a) is type(b) and a == b


def test_a_perception_travels_to_the_worker_exactly(spl_field, sim_spec, stand_angles):
    simulation = Simulation(spl_field, sim_spec, load_body(), Referee(spl_field, 0.042, 30.0))
    try:
        seer = Replay(stand_angles)
        seer.perceptions = []
        seer.step = lambda p: seer.perceptions.append(p) or Action(stand_angles)
        simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles, seer)
        simulation.add_player("red", 1, "right", (-0.3, 0.2, np.pi), stand_angles, None)
        simulation.world.place_ball((-0.6, 0.1))
        for _ in range(8):
            simulation.step()
    finally:
        simulation.close()
    with_vision = [p for p in seer.perceptions if p.vision is not None]
    assert with_vision and with_vision[-1].vision.lines and with_vision[-1].vision.players
    for perception in seer.perceptions:
        packed = pack(perception)
        assert isinstance(packed, tuple)  # packed, not passed through
        assert _identical(unpack(pickle.loads(pickle.dumps(packed))), perception)


@pytest.mark.parametrize("pipelined", [False, True])
def test_pipelined_actions_act_one_cycle_late(spl_field, sim_spec, stand_angles, pipelined):
    simulation = Simulation(spl_field, sim_spec, load_body(), Referee(spl_field, 0.042, 30.0))
    simulation.pipelined = pipelined
    host = AgentHost({0: (Counting, (stand_angles,))})
    try:
        hosted = simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles,
                                       host.agents[0])
        local = simulation.add_player("blue", 2, "left", (-1.0, 1.0, 0.0), stand_angles,
                                      Counting(stand_angles))
        hosted.robot.command(stand_angles)
        local.robot.command(stand_angles)
        seen = []  # the head targets each physics step ran with: (hosted, local)
        step_cycle = simulation.world.step_cycle
        simulation.world.step_cycle = lambda: (seen.append(
            (hosted.robot.joint_targets[0], local.robot.joint_targets[0])), step_cycle())
        for _ in range(3):
            simulation.step()
    finally:
        simulation.close()
    expected = [stand_angles[0], 0.01, 0.02] if pipelined else [0.01, 0.02, 0.03]
    assert seen == [(pytest.approx(e), pytest.approx(e)) for e in expected]


def test_closing_between_send_and_receive_still_fetches_the_stage_times(stand_angles):
    host = AgentHost({0: (Replay, (stand_angles,))})
    host.send({0: None})  # the agent gets None: it only counts
    host.close()  # e.g. interrupted before the replies were read
    assert host.agents[0].decision_errors == 0 and host.agents[0].times is None
    assert not host.process.is_alive()


class NoStats(Replay):
    def __getattribute__(self, name):
        if name == "times":
            raise AttributeError("no stage times here")
        return super().__getattribute__(name)


def test_a_failure_outside_the_agents_step_is_reported_not_raised_on_close(stand_angles, caplog):
    host = AgentHost({0: (NoStats, (stand_angles,))})
    host.send({0: None})
    assert host.receive()[0].error is None
    host.close()
    assert "no stage times here" in caplog.text and not host.process.is_alive()


class Kicker(Replay):
    """Decides a pass at its 2nd cycle and sees it played at its 4th (as SoccerDecision does)."""

    def __init__(self, targets):
        super().__init__(targets)
        from agent.soccer_decision import KickRecord

        self.decision = type("Decision", (), {})()
        self.decision.kicks = []
        self._record = KickRecord(0.04, "pass", (1.0, 0.0), 2, 1.0, 0.0, "pass to #2")

    def step(self, perception):
        action = super().step(perception)
        if self.cycles == 2:
            self.decision.kicks.append(self._record)
        if self.cycles == 4:
            self._record.finished_s, self._record.kicked = 0.08, True
        return action


def test_kick_records_are_mirrored_and_keep_their_identity(stand_angles):
    host = AgentHost({0: (Kicker, (stand_angles,))})
    try:
        mirror = host.agents[0].decision.kicks
        seen, watched = [], None
        for _ in range(5):
            host.send({0: None})
            host.receive()
            seen.append([(r.kind, r.kicked) for r in mirror])
            watched = watched or (mirror[0] if mirror else None)  # as the judge holds a pass
        assert seen == [[], [("pass", None)], [("pass", None)], [("pass", True)], [("pass", True)]]
        assert watched.kicked is True and watched.finished_s == 0.08  # updated in place
    finally:
        host.close()
