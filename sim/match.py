"""Set up and play a match: two teams of agents on a pitch, judged by the referee.

At this stage the agents stand and get up if they fall (the decision layer comes with the
match issue); the runner
places both teams at their formation positions, plays for the given duration, prints progress
and returns a summary with ground-truth measurements (falls, torso tilt, real-time factor).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from agent.agent import Agent, AgentConfig, StandStill
from behaviors.walk.library import FallGuard
from agent.interface import JOINT_NAMES
from configs import CONFIG_DIR, load, preset_path
from configs.kick_schema import KickSpec
from configs.schema import AgentSpec, FieldSpec, MatchSpec, SimSpec, StandSpec
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation

SIM_CONFIG = CONFIG_DIR / "sim.yaml"
MATCH_CONFIG = CONFIG_DIR / "match.yaml"
AGENT_CONFIG = CONFIG_DIR / "agent.yaml"
STAND_CONFIG = CONFIG_DIR / "stand.yaml"


@dataclass
class MatchSettings:
    field: str
    team_size: int
    duration_s: float
    seed: int = 0
    gui: bool = False
    record: Path | None = None
    sim_config: Path = SIM_CONFIG
    match_config: Path = MATCH_CONFIG
    with_agents: bool = True
    quiet: bool = False
    kick_params: Path | None = None  # the agents' KickSpec file (default configs/kick.yaml)


def load_agent_config(sim: SimSpec) -> AgentConfig:
    return AgentConfig(agent=load(AgentSpec, AGENT_CONFIG), stand=load(StandSpec, STAND_CONFIG),
                       cycle_s=sim.physics.cycle_s)


def formation_pose(spec: MatchSpec, field: FieldSpec, slot: int, side: str):
    """Kick-off pose (x, y, theta) of formation slot `slot` for the team on `side`."""
    s = spec.formation[slot]
    x, y = s.x_fraction * field.length, s.y_fraction * field.width
    theta = math.radians(s.theta_deg)
    if side == "right":
        x, y, theta = -x, -y, theta + math.pi
    return x, y, theta


def build(settings: MatchSettings) -> tuple[Simulation, MatchSpec]:
    match_spec = load(MatchSpec, settings.match_config)
    if settings.team_size > len(match_spec.formation):
        raise ValueError(f"--team-size: at most {len(match_spec.formation)} players per team "
                         f"(the formation in {settings.match_config.name} has that many slots)")
    field = load(FieldSpec, preset_path("field", settings.field))
    sim_spec = load(SimSpec, settings.sim_config)
    agent_config = load_agent_config(sim_spec)
    if settings.kick_params is not None:
        agent_config.kick = load(KickSpec, settings.kick_params)
    referee = Referee(field, sim_spec.ball.radius, settings.duration_s)
    simulation = Simulation(field, sim_spec, load_body(), referee, seed=settings.seed,
                            gui=settings.gui)
    start_angles = np.zeros(len(JOINT_NAMES))  # straight legs: Stand must bend them smoothly
    for team, side in zip(match_spec.teams, ("left", "right")):
        for slot in range(settings.team_size):
            agent = (Agent(agent_config, decision=FallGuard(StandStill()))
                     if settings.with_agents else None)
            simulation.add_player(team, slot + 1, side,
                                  formation_pose(match_spec, field, slot, side),
                                  start_angles, agent)
    if not settings.with_agents:  # raw stepping holds the start posture
        for player in simulation.players:
            player.robot.command(agent_config.stand.posture_rad)
    simulation.world.place_ball((0.0, 0.0))
    return simulation, match_spec


def play(settings: MatchSettings, progress=print) -> dict:
    """Play one match and return its JSON-ready result (events and summary)."""
    simulation, match_spec = build(settings)
    recorder = None
    if settings.record is not None:
        from sim.recorder import Recorder

        recorder = Recorder(settings.record, simulation.world, match_spec.record_fps,
                            tuple(match_spec.record_size))
    next_report = match_spec.progress_every_s
    wall_start = time.perf_counter()
    try:
        cycles = int(round(settings.duration_s / simulation.sim.physics.cycle_s))
        for _ in range(cycles):
            simulation.step()
            if recorder is not None:
                recorder.maybe_capture()
            if not settings.quiet and simulation.world.time_s >= next_report - 1e-9:
                next_report += match_spec.progress_every_s
                progress(_progress_line(simulation, time.perf_counter() - wall_start))
    finally:
        wall_s = time.perf_counter() - wall_start
        if recorder is not None:
            recorder.close()
        simulation.close()
    return _result(simulation, settings, wall_s, recorder)


def _progress_line(simulation: Simulation, wall_s: float) -> str:
    ref = simulation.referee
    t = simulation.world.time_s
    falls = sum(p.falls for p in simulation.players)
    return (f"  t = {t:6.1f} s  {ref.play_mode:<13s} score {ref.score['left']}-{ref.score['right']}"
            f"  falls {falls}  rtf {t / max(wall_s, 1e-9):.1f}")


def _result(simulation: Simulation, settings: MatchSettings, wall_s: float, recorder) -> dict:
    ref, t = simulation.referee, simulation.world.time_s
    players = [{"team": p.team, "number": p.number, "side": p.side, "falls": p.falls,
                "max_torso_tilt_deg": round(math.degrees(p.max_tilt_rad), 3),
                "errors": p.errors,
                "stage_times": p.agent.times.as_dict() if p.agent is not None else None}
               for p in simulation.players]
    summary = {
        "field": settings.field, "team_size": settings.team_size, "seed": settings.seed,
        "duration_s": round(t, 3), "wall_s": round(wall_s, 3), "rtf": round(t / max(wall_s, 1e-9), 3),
        "score": {"left": ref.score["left"], "right": ref.score["right"]},
        "goals": len(ref.goals), "falls": sum(p.falls for p in simulation.players),
        "max_torso_tilt_deg": max(pl["max_torso_tilt_deg"] for pl in players),
        "errors": sum(p.errors for p in simulation.players),
        "agent_wall_s": round(simulation.agent_wall_s, 3),
        "physics_wall_s": round(simulation.physics_wall_s, 3),
    }
    if recorder is not None:
        summary["recording"] = {"file": str(settings.record), "frames": recorder.frames}
    return {"summary": summary, "players": players,
            "events": [e.as_dict() for e in simulation.events]}
