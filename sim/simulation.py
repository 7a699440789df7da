"""Run agents in the PyBullet world: every 20 ms each agent gets a Perception and returns an Action.

The simulation owns the world, the referee and each player's sensors; agents are plain objects
with a ``step(perception) -> Action`` method and never see the simulator. An exception inside one
agent is logged and that player's last joint targets are held; the game goes on.
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from agent.interface import Action, GameState, Perception
from configs.schema import FieldSpec, RobotBody, SimSpec
from sim.agent_host import AgentHost, RemoteAgent, Reply
from sim.perception import Sensors, Snapshot
from sim.referee import PlayerState, Referee
from sim.robot import SimRobot
from sim.world import ContactWatch, SimWorld

log = logging.getLogger(__name__)


class AgentLike(Protocol):
    def step(self, perception: Perception) -> Action: ...


@dataclass
class Player:
    robot: SimRobot
    agent: AgentLike | None
    sensors: Sensors
    side: str
    falls: int = 0
    fallen: bool = False
    max_tilt_rad: float = 0.0
    errors: int = 0
    inbox: list[tuple[int, str]] = field(default_factory=list)
    ball_contact: ContactWatch | None = None  # ground truth for the referee's last touch

    @property
    def team(self) -> str:
        return self.robot.team

    @property
    def number(self) -> int:
        return self.robot.number


@dataclass
class Event:
    time_s: float
    kind: str
    text: str

    def as_dict(self) -> dict:
        return {"time_s": round(self.time_s, 3), "kind": self.kind, "text": self.text}


class Simulation:
    """The world, the referee and the players, stepped one agent cycle at a time."""

    def __init__(self, field_spec: FieldSpec, sim: SimSpec, body: RobotBody, referee: Referee,
                 seed: int = 0, gui: bool = False) -> None:
        """`referee`: ``Referee(field, ball_radius, duration_s)`` for free play (experiments) or
        ``Referee.for_match(field, ball_radius, rules)`` for the league's rules; its events are
        also logged here (``events``, with the referee's ``kind``)."""
        self.sim, self.referee = sim, referee
        self.world = SimWorld(field_spec, sim, body, gui=gui, seed=seed)
        self.players: list[Player] = []
        self.events: list[Event] = []
        self.cycle = 0
        self.pipelined = False  # see step(); set by the match runner when every agent is hosted
        self.agent_wall_s = 0.0
        self.physics_wall_s = 0.0

    def add_player(self, team: str, number: int, side: str, pose: tuple[float, float, float],
                   joint_angles: np.ndarray, agent: AgentLike | None) -> Player:
        robot = self.world.add_robot(team, number, pose[:2], pose[2], joint_angles)
        player = Player(robot, agent, Sensors(robot, self.sim, side), side,
                        ball_contact=self.world.watch_contact(self.world.ball_id, robot.id))
        self.players.append(player)
        self.referee.team_names.setdefault(side, team)
        return player

    def log_event(self, kind: str, text: str) -> None:
        self.events.append(Event(self.world.time_s, kind, text))
        log.info("%7.2f s  %s", self.world.time_s, text)

    def _game_state(self, player: Player) -> GameState:
        ref = self.referee
        own, other = (player.side, "right" if player.side == "left" else "left")
        return GameState(play_mode=ref.play_mode, game_time_s=ref.game_time_s,
                         score_own=ref.score[own], score_opponent=ref.score[other],
                         team=player.team, side=player.side, number=player.number)

    def step(self) -> None:
        """One agent cycle: sense, think and act for every player, then the physics.

        Players whose agent is hosted in a worker process (:class:`sim.agent_host.RemoteAgent`)
        are perceived first and their Perceptions sent off; the others are stepped here
        meanwhile. Every player's sensors draw from its own robot's random generator, so the
        order of perceiving does not change what anyone perceives.

        With `pipelined` (every agent hosted), the physics of this cycle runs while the hosted
        agents think, on the targets they sent the cycle before: each Action then acts one
        cycle (20 ms) after its Perception, instead of at once; a different game, faster. (A
        beam asked in the last cycle of a play mode that allows it arrives when the next one
        does not, and is refused.)"""
        t0 = time.perf_counter()
        snapshot = self._snapshot()
        hosted = self._send_hosted(snapshot)
        actions: dict[int, Action | None] = {}
        local = [(k, player) for k, player in enumerate(self.players)
                 if player.agent is not None and not isinstance(player.agent, RemoteAgent)]
        if self.pipelined:
            perceived = [(k, player, self._perceive(player, snapshot)) for k, player in local]
            t1 = time.perf_counter()
            self._physics()
            t2 = time.perf_counter()
            for k, player, perception in perceived:
                actions[k] = self._act(player, perception)
            self._collect_hosted(hosted, actions)
            self._apply_all(actions)
            self.agent_wall_s += (t1 - t0) + (time.perf_counter() - t2)
            self.physics_wall_s += t2 - t1
            return
        for k, player in local:
            actions[k] = self._act(player, self._perceive(player, snapshot))
        self._collect_hosted(hosted, actions)
        self._apply_all(actions)
        t1 = time.perf_counter()
        self._physics()
        t2 = time.perf_counter()
        self.agent_wall_s += t1 - t0
        self.physics_wall_s += t2 - t1

    def _snapshot(self) -> Snapshot | None:
        if self.cycle % self.sim.sensors.vision.update_cycles != 0:
            return None
        return Snapshot.take(self.world.ball_position(), self.world.geometry, self.world.robots)

    def _send_hosted(self, snapshot: Snapshot | None) -> list[AgentHost]:
        batches: dict[AgentHost, dict[int, Perception]] = {}
        for player in self.players:
            if isinstance(player.agent, RemoteAgent):
                batch = batches.setdefault(player.agent.host, {})
                batch[player.agent.key] = self._perceive(player, snapshot)
        for host, batch in batches.items():
            host.send(batch)
        return list(batches)

    def _collect_hosted(self, hosts: list[AgentHost], actions: dict[int, Action | None]) -> None:
        replies = {host: host.receive() for host in hosts}
        for k, player in enumerate(self.players):
            if isinstance(player.agent, RemoteAgent):
                actions[k] = self._hosted_action(player, replies[player.agent.host][player.agent.key])

    def _apply_all(self, actions: dict[int, Action | None]) -> None:
        outgoing: list[tuple[Player, str]] = []
        for k, player in enumerate(self.players):
            if actions.get(k) is not None:
                self._apply(player, actions[k], outgoing)
        self._deliver(outgoing)

    def _physics(self) -> None:
        self.world.step_cycle()
        self.cycle += 1
        self._referee_step()
        self._watch_falls()

    def _perceive(self, player: Player, snapshot: Snapshot | None) -> Perception:
        perception = player.sensors.perceive(self.world.time_s, self.cycle,
                                             self._game_state(player), snapshot, player.inbox)
        player.inbox = []
        return perception

    def _touches(self) -> list[tuple[str, int]]:
        """Who touched the ball during the last cycle (any physics step), earliest first."""
        touched = []
        for player in self.players:
            touch = None if player.ball_contact is None else player.ball_contact.take()
            if touch is not None:  # the watch is armed again: it fires at the next contact
                touched.append((touch[0], player.side, player.number))
        return [(side, number) for _, side, number in sorted(touched)]

    def _referee_step(self) -> None:
        """The referee judges the cycle from ground truth; the ball is held where it says, and
        opponents inside a set play's exclusion zone are moved out if the rules say so."""
        ref = self.referee
        players = ([PlayerState(p.side, p.number, tuple(p.robot.torso_pose().position[:2]))
                    for p in self.players] if ref.set_play is not None else [])
        for event in ref.update(self.sim.physics.cycle_s, self.world.ball_position(),
                                self._touches(), players):
            self.log_event(event.kind, event.text())
        if ref.ball_hold is not None:
            self.world.place_ball(ref.ball_hold)
        if ref.rules is not None and ref.rules.move_intruders:
            for intrusion in ref.intrusions:
                self._move_intruder(intrusion)

    def _move_intruder(self, intrusion) -> None:
        player = next((p for p in self.players if p.side == intrusion.side
                       and p.number == intrusion.number), None)
        if player is None or player.robot.is_fallen():  # a fallen robot is not stood up for free
            return
        pose = player.robot.torso_pose()
        yaw = float(np.arctan2(pose.rotation[1, 0], pose.rotation[0, 0]))
        angles, _ = player.robot.joint_state()
        player.robot.place(intrusion.target_xy, yaw, angles)

    def _act(self, player: Player, perception: Perception) -> Action | None:
        try:
            return player.agent.step(perception)
        except Exception:  # one faulty agent must not stop the game
            log.exception("agent %s %d raised; holding its last targets", player.team,
                          player.number)
            self._count_error(player)
            return None

    def _hosted_action(self, player: Player, reply: Reply) -> Action | None:
        if reply.error is not None:
            log.error("agent %s %d raised; holding its last targets\n%s", player.team,
                      player.number, reply.error)
            self._count_error(player)
        return reply.action

    def _count_error(self, player: Player) -> None:
        player.errors += 1
        if player.errors == 1:
            self.log_event("error", f"{player.team} {player.number}: agent raised an exception")

    def _apply(self, player: Player, action: Action, outgoing: list) -> None:
        player.robot.command(action.joint_targets)
        if action.beam is not None and self.referee.beam_allowed():
            x, y, theta = action.beam
            angles, _ = player.robot.joint_state()
            player.robot.place((x, y), theta, angles)
        if action.say:
            outgoing.append((player, action.say[: self.sim.say_max_chars]))

    def _deliver(self, outgoing: list[tuple[Player, str]]) -> None:
        for speaker, message in outgoing:
            for listener in self.players:
                if listener.team == speaker.team and listener is not speaker:
                    listener.inbox.append((speaker.number, message))

    def _watch_falls(self) -> None:
        for player in self.players:
            tilt = player.robot.torso_tilt()
            player.max_tilt_rad = max(player.max_tilt_rad, tilt)
            if not player.fallen and player.robot.is_fallen():
                player.falls += 1
                player.fallen = True
                self.log_event("fall", f"{player.team} {player.number} fell")
            elif player.fallen and tilt < math.radians(self.sim.upright_tilt_deg):
                player.fallen = False  # up again: the next fall counts

    def run(self, duration_s: float, on_cycle=None) -> None:
        cycles = int(round(duration_s / self.sim.physics.cycle_s))
        for _ in range(cycles):
            self.step()
            if on_cycle is not None:
                on_cycle(self)

    def agent_process_ids(self) -> tuple[int, ...]:
        """The process ids of the worker processes hosting agents."""
        return tuple(sorted({p.agent.host.process.pid for p in self.players
                             if isinstance(p.agent, RemoteAgent)}))

    def close(self) -> None:
        """Stop the agent processes (their agents' stage times are fetched first) and the
        world, each whatever happens to the others."""
        hosts = sorted({p.agent.host for p in self.players if isinstance(p.agent, RemoteAgent)},
                       key=lambda host: host.process.name)
        try:
            for host in hosts:
                host.close()
        finally:
            self.world.close()
