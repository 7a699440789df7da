"""Set up and play a match: two teams of agents on a pitch, judged by the referee.

Each player runs the decision layer (`agent.soccer_decision`, inside a FallGuard: fallen
players get up); the runner places both teams at their formation positions, plays for the given
duration, prints the events as they happen (passes and their outcome, shots, goals, falls) and
returns a summary with ground-truth measurements (score, passes, falls, real-time factor).
"""
from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from agent.agent import Agent, AgentConfig
from agent.soccer_decision import SoccerDecision
from behaviors.walk.library import FallGuard
from agent.interface import JOINT_NAMES
from configs import CONFIG_DIR, load, preset_path
from configs.kick_schema import KickSpec
from configs.schema import AgentSpec, FieldSpec, MatchSpec, SimSpec, StandSpec
from configs.soccer_schema import SoccerSpec
from sim.agent_host import AgentHost
from sim.match_events import PlayJudge, soccer_decision
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation

SIM_CONFIG = CONFIG_DIR / "sim.yaml"
MATCH_CONFIG = CONFIG_DIR / "match.yaml"
AGENT_CONFIG = CONFIG_DIR / "agent.yaml"
STAND_CONFIG = CONFIG_DIR / "stand.yaml"
SOCCER_CONFIG = CONFIG_DIR / "soccer.yaml"


@dataclass
class MatchSettings:
    field: str
    team_size: int
    duration_s: float | None = None  # stop after this much game time (None: at GameOver)
    halves: int | None = None  # None: configs/match.yaml referee.halves
    half_duration_s: float | None = None  # None: the config's
    seed: int = 0
    gui: bool = False
    record: Path | None = None
    sim_config: Path = SIM_CONFIG
    match_config: Path = MATCH_CONFIG
    with_agents: bool = True
    quiet: bool = False
    opponent: str | None = None  # the second team's kicker; configs/match.yaml's if None
    params: Path | None = None  # the omnidirectional kick's parameter file
    kickers: tuple[str, str] | None = None  # both teams' kickers (left, right); overrides opponent
    # Processes stepping the agents, and whether the physics runs beside them (each Action one
    # cycle late); None: configs/match.yaml's.
    agent_processes: int | None = None
    pipelined: bool | None = None


def load_agent_config(sim: SimSpec) -> AgentConfig:
    return AgentConfig(agent=load(AgentSpec, AGENT_CONFIG), stand=load(StandSpec, STAND_CONFIG),
                       cycle_s=sim.physics.cycle_s)


def team_kickers(settings: MatchSettings, spec: MatchSpec) -> tuple[str, str]:
    """The kickers of the team on the left and of the one on the right (--opponent)."""
    if settings.kickers is not None:
        return settings.kickers
    return spec.kickers[0], settings.opponent or spec.kickers[1]


def formation_pose(spec: MatchSpec, field: FieldSpec, slot: int, side: str):
    """Kick-off pose (x, y, theta) of formation slot `slot` for the team on `side`."""
    s = spec.formation[slot]
    x, y = s.x_fraction * field.length, s.y_fraction * field.width
    theta = math.radians(s.theta_deg)
    if side == "right":
        x, y, theta = -x, -y, theta + math.pi
    return x, y, theta


def soccer_agent(agent_config: AgentConfig, soccer: SoccerSpec, number: int,
                 pose: tuple[float, float, float], kicker: str) -> Agent:
    """A match player: the decision layer inside a FallGuard (fallen players get up)."""
    return Agent(agent_config, decision=FallGuard(SoccerDecision(
        soccer, number, pose, kicker, agent_config.kick_spec().reposition,
        agent_config.keyframe_kick_spec())))


def build(settings: MatchSettings) -> tuple[Simulation, MatchSpec]:
    match_spec = load(MatchSpec, settings.match_config)
    if settings.team_size > len(match_spec.formation):
        raise ValueError(f"--team-size: at most {len(match_spec.formation)} players per team "
                         f"(the formation in {settings.match_config.name} has that many slots)")
    processes = (settings.agent_processes if settings.agent_processes is not None
                 else match_spec.agent_processes)
    if processes < 1:
        raise ValueError(f"--agent-processes: at least 1, got {processes}")
    pipelined = settings.pipelined if settings.pipelined is not None else match_spec.pipelined
    if pipelined and processes < 2:
        raise ValueError("--pipelined: the agents run in worker processes, so --agent-processes "
                         f"must be at least 2, got {processes}")
    field = load(FieldSpec, preset_path("field", settings.field))
    sim_spec = load(SimSpec, settings.sim_config)
    agent_config = load_agent_config(sim_spec)
    referee = Referee.for_match(field, sim_spec.ball.radius, match_spec.referee,
                                halves=settings.halves, half_duration_s=settings.half_duration_s)
    simulation = Simulation(field, sim_spec, load_body(), referee, seed=settings.seed,
                            gui=settings.gui)
    if settings.params is not None:
        agent_config.kick = load(KickSpec, settings.params)
    soccer = load(SoccerSpec, SOCCER_CONFIG)
    start_angles = np.zeros(len(JOINT_NAMES))  # straight legs: Stand must bend them smoothly
    seats = [(team, side, slot + 1, formation_pose(match_spec, field, slot, side), kicker)
             for team, side, kicker in zip(match_spec.teams, ("left", "right"),
                                           team_kickers(settings, match_spec))
             for slot in range(settings.team_size)]
    # The players are dealt to the processes in turn; process 0 is this one (pipelined: the
    # physics' only). The hosts start first and build their agents while this one builds its own.
    builds: list[dict[int, tuple]] = [{} for _ in range(processes - 1)]
    for k, (_, _, number, pose, kicker) in enumerate(seats):
        slot = k % (processes - 1) + 1 if pipelined else k % processes
        if settings.with_agents and slot:
            builds[slot - 1][k] = (soccer_agent, (agent_config, soccer, number, pose, kicker))
    hosts: list[AgentHost] = []
    try:
        for n, batch in enumerate(builds):
            if batch:
                hosts.append(AgentHost(batch, name=f"agents-{n + 1}"))
        hosted = {k: agent for host in hosts for k, agent in host.agents.items()}
        for k, (team, side, number, pose, kicker) in enumerate(seats):
            agent = hosted.get(k)
            if agent is None and settings.with_agents:
                agent = soccer_agent(agent_config, soccer, number, pose, kicker)
            simulation.add_player(team, number, side, pose, start_angles, agent)
        simulation.pipelined = pipelined and settings.with_agents
        if not settings.with_agents:  # raw stepping holds the start posture
            for player in simulation.players:
                player.robot.command(agent_config.stand.posture_rad)
        simulation.world.place_ball((0.0, 0.0))
    except BaseException:  # no worker process or PyBullet client left behind
        for host in hosts:
            host.close()
        simulation.close()
        raise
    return simulation, match_spec


def play(settings: MatchSettings, progress=print) -> dict:
    """Play one match and return its JSON-ready result (events and summary)."""
    simulation, match_spec = build(settings)
    recorder = None
    next_report = match_spec.progress_every_s
    judge = PlayJudge(match_spec.pass_success_m, match_spec.pass_watch_s, match_spec.rolling_mps)
    printed = 0
    memory = MemoryTrace(match_spec.memory_warm_up_s, pids=simulation.agent_process_ids())
    wall_start = time.perf_counter()
    try:
        if settings.record is not None:
            from sim.recorder import Recorder

            recorder = Recorder(settings.record, simulation.world, match_spec.record_fps,
                                tuple(match_spec.record_size))
        referee = simulation.referee
        while not referee.finished and (settings.duration_s is None
                                        or referee.game_time_s < settings.duration_s - 1e-9):
            simulation.step()
            judge.update(simulation)
            memory.sample(simulation.world.time_s)
            if recorder is not None:
                recorder.maybe_capture()
            if not settings.quiet:
                for event in simulation.events[printed:]:
                    if event.kind != "pass_decided":
                        progress(f"  {event.time_s:7.2f} s  {event.text}")
                printed = len(simulation.events)
            if not settings.quiet and simulation.world.time_s >= next_report - 1e-9:
                next_report += match_spec.progress_every_s
                progress(_progress_line(simulation, time.perf_counter() - wall_start))
    finally:
        wall_s = time.perf_counter() - wall_start
        if recorder is not None:
            recorder.close()
        simulation.close()
    result = _result(simulation, settings, wall_s, recorder, judge, team_kickers(settings, match_spec))
    result["summary"]["memory"] = memory.summary()
    return result


class MemoryTrace:
    """The resident memory (MB) of this process and of the agent processes `pids` through a
    match, sampled every `every_s` of simulated time: the growth is counted from the first
    sample after `warm_up_s`, once what fills only at the start (imports, the first plans and
    solves) is there."""

    def __init__(self, warm_up_s: float, every_s: float = 10.0, pids: tuple[int, ...] = ()) -> None:
        self.warm_up_s, self.every_s, self.pids = warm_up_s, every_s, pids
        self.samples: list[tuple[float, float]] = []
        self._next_s = 0.0

    def sample(self, time_s: float) -> None:
        if time_s + 1e-9 >= self._next_s:
            total = resident_mb() + sum(resident_mb(pid) for pid in self.pids)
            self.samples.append((round(time_s, 3), round(total, 2)))
            self._next_s += self.every_s

    def summary(self) -> dict:
        if not self.samples:
            return {}
        settled = [mb for t, mb in self.samples if t >= self.warm_up_s] or [self.samples[-1][1]]
        return {"start_mb": self.samples[0][1], "after_warm_up_mb": settled[0],
                "end_mb": self.samples[-1][1], "peak_mb": max(mb for _, mb in self.samples),
                "warm_up_s": self.warm_up_s, "growth_after_warm_up_mb": round(max(settled) - settled[0], 2),
                "samples": self.samples}


def resident_mb(pid: int | None = None) -> float:
    """The resident set size (MB) of process `pid` (default: this one): /proc on Linux; else
    this process's peak from getrusage, and 0 for another process."""
    try:
        with open(f"/proc/{pid or 'self'}/statm") as statm:
            pages = int(statm.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        if pid is not None:
            return 0.0
        import resource  # Unix only

        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        return peak / 2**20 if sys.platform == "darwin" else peak / 2**10


def _progress_line(simulation: Simulation, wall_s: float) -> str:
    ref = simulation.referee
    t = simulation.world.time_s
    falls = sum(p.falls for p in simulation.players)
    return (f"  t = {t:6.1f} s  {ref.play_mode:<13s} score {ref.score['left']}-{ref.score['right']}"
            f"  falls {falls}  rtf {t / max(wall_s, 1e-9):.1f}")


def _result(simulation: Simulation, settings: MatchSettings, wall_s: float, recorder,
            judge: PlayJudge, kickers: tuple[str, str]) -> dict:
    ref, t = simulation.referee, simulation.world.time_s  # t: simulated, pauses included
    players = [{"team": p.team, "number": p.number, "side": p.side, "falls": p.falls,
                "max_torso_tilt_deg": round(math.degrees(p.max_tilt_rad), 3),
                "errors": p.errors,
                "stage_times": p.agent.times.as_dict() if p.agent is not None else None}
               for p in simulation.players]
    summary = {
        "field": settings.field, "team_size": settings.team_size, "seed": settings.seed,
        "game_time_s": round(ref.game_time_s, 3), "halves": ref.halves,
        "duration_s": round(t, 3), "wall_s": round(wall_s, 3), "rtf": round(t / max(wall_s, 1e-9), 3),
        "score": {"left": ref.score["left"], "right": ref.score["right"]},
        "goals": len(ref.goals), "falls": sum(p.falls for p in simulation.players),
        "kickers": {"left": kickers[0], "right": kickers[1]},
        "passes_attempted": len(judge.attempted), "passes_completed": len(judge.completed),
        "passes_by_side": {side: {"attempted": sum(w.player.side == side for w in judge.attempted),
                                  "completed": sum(w.player.side == side for w in judge.completed)}
                           for side in ("left", "right")},
        "shots": judge.shots,
        "max_torso_tilt_deg": max(pl["max_torso_tilt_deg"] for pl in players),
        "errors": sum(p.errors + (p.agent.decision_errors if p.agent is not None else 0)
                      for p in simulation.players),
        "agent_wall_s": round(simulation.agent_wall_s, 3),
        "physics_wall_s": round(simulation.physics_wall_s, 3),
    }
    if recorder is not None:
        summary["recording"] = {"file": str(settings.record), "frames": recorder.frames}
    return {"summary": summary, "players": players,
            "events": [e.as_dict() for e in simulation.events],
            "referee_events": [e.as_dict() for e in ref.events],
            "kicks": [{"team": p.team, "number": p.number, **record.as_dict()}
                      for p in simulation.players if soccer_decision(p) is not None
                      for record in soccer_decision(p).kicks]}
