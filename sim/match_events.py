"""The match's judge of play: passes, shots and their outcome, from the agents' own kick
decisions (`agent.soccer_decision.KickRecord`) and the simulator's ground truth.

A pass counts as attempted when its kick is played and as completed when the ball, on its way,
passes within `pass_success_m` of the receiver (ground truth) within `pass_watch_s` of the
kick's end (configs/match.yaml).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from agent.soccer_decision import KickRecord, SoccerDecision
from sim.agent_host import MirroredDecision


def soccer_decision(player) -> SoccerDecision | MirroredDecision | None:
    """The player's SoccerDecision (inside its FallGuard), if it has one; for an agent hosted
    in a worker process, the mirror of its kick records."""
    decision = getattr(player.agent, "decision", None)
    decision = getattr(decision, "inner", decision)
    return decision if isinstance(decision, (SoccerDecision, MirroredDecision)) else None


@dataclass
class WatchedPass:
    player: object
    record: KickRecord
    receiver: object | None
    nearest_m: float = np.inf
    judged: bool = False
    rolling: bool = False  # the ball has started rolling since the decision


@dataclass
class PlayJudge:
    pass_success_m: float
    pass_watch_s: float
    rolling_mps: float  # a kicked ball: faster than this
    passes: list[WatchedPass] = field(default_factory=list)
    shots: int = 0
    _seen: dict = field(default_factory=dict)

    def update(self, simulation) -> None:
        for player in simulation.players:
            decision = soccer_decision(player)
            if decision is None:
                continue
            key = (player.team, player.number)
            for record in decision.kicks[self._seen.get(key, 0):]:
                self._announce(simulation, player, record)
            self._seen[key] = len(decision.kicks)
        ball = simulation.world.ball_position()[:2]
        for watched in self.passes:
            self._watch(simulation, watched, ball)

    def _announce(self, simulation, player, record: KickRecord) -> None:
        who = f"{player.team} {player.number}"
        if record.kind == "pass":
            receiver = next((p for p in simulation.players if p.team == player.team
                             and p.number == record.receiver), None)
            self.passes.append(WatchedPass(player, record, receiver))
            simulation.log_event("pass_decided", f"{who} passes to #{record.receiver}: "
                                                 f"{record.reason[:120]}")
        else:
            if record.kind == "shot":
                self.shots += 1
            simulation.log_event(record.kind, f"{who} {record.kind}: {record.reason[:120]}")

    def _watch(self, simulation, watched: WatchedPass, ball) -> None:
        if watched.judged or watched.receiver is None:
            return
        record = watched.record
        if record.finished_s is not None and record.kicked is False:
            watched.judged = True  # not played: not an attempt
            if record.dropped:
                simulation.log_event("pass_dropped", f"{watched.player.team} {watched.player.number}"
                                     f" -> #{record.receiver}: pass dropped ({record.dropped})")
            return
        speed = float(np.linalg.norm(simulation.world.ball_velocity()[:2]))
        watched.rolling = watched.rolling or speed > self.rolling_mps
        if watched.rolling:  # measured once the ball rolls: the receiver may walk near it before
            receiver = watched.receiver.robot.link_pose("pelvis").position[:2]
            watched.nearest_m = min(watched.nearest_m, float(np.linalg.norm(ball - receiver)))
        t = simulation.world.time_s
        completed = record.finished_s is not None and watched.nearest_m <= self.pass_success_m
        expired = record.finished_s is not None and t - record.finished_s > self.pass_watch_s
        if completed or expired:
            watched.judged = True
            who = f"{watched.player.team} {watched.player.number}"
            outcome = "completed" if completed else f"missed (nearest {watched.nearest_m:.2f} m)"
            simulation.log_event("pass", f"{who} -> #{record.receiver}: pass {outcome}")

    @property
    def attempted(self) -> list[WatchedPass]:
        return [w for w in self.passes if w.record.kicked]

    @property
    def completed(self) -> list[WatchedPass]:
        return [w for w in self.attempted if w.nearest_m <= self.pass_success_m]
