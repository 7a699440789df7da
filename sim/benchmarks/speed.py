"""`bench speed`: real-time factor of the full agent loop, against raw stepping of the same bodies.

For 1 and for 6 standing robots: the full loop (perception with noise and vision, agent, world
model, Stand behavior, motors, physics) and raw stepping (the same robots holding the stand
posture, physics and motors only). The ratio full / raw says what the agent loop costs.
"""
from __future__ import annotations

import argparse
import time


from agent.agent import Agent
from configs import load, preset_path
from configs.schema import FieldSpec, MatchSpec, SimSpec
from sim.commands.common import add_common, positive_float, write_json
from sim.match import MATCH_CONFIG, SIM_CONFIG, formation_pose, load_agent_config
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation

ROBOT_COUNTS = (1, 6)


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("speed", help="real-time factor with and without agents",
                                   description=__doc__)
    parser.add_argument("--duration", type=positive_float, default=20.0,
                        help="simulated seconds per run (default 20)")
    add_common(parser, gui=False)
    return parser


def measure(robots: int, with_agents: bool, duration_s: float, seed: int) -> float:
    """Real-time factor of `robots` standing robots over `duration_s` simulated seconds."""
    sim_spec = load(SimSpec, SIM_CONFIG)
    match_spec = load(MatchSpec, MATCH_CONFIG)
    field = load(FieldSpec, preset_path("field", match_spec.field))
    agent_config = load_agent_config(sim_spec)
    stand = agent_config.stand.posture_rad
    simulation = Simulation(field, sim_spec, load_body(),
                            Referee(field, sim_spec.ball.radius, duration_s + 1.0), seed=seed)
    for k in range(robots):
        team, side = (match_spec.teams[0], "left") if k % 2 == 0 else (match_spec.teams[1], "right")
        pose = formation_pose(match_spec, field, k // 2, side)
        agent = Agent(agent_config) if with_agents else None
        player = simulation.add_player(team, k // 2 + 1, side, pose, stand, agent)
        player.robot.command(stand)
    simulation.world.place_ball((0.0, 0.0))
    start = time.perf_counter()
    simulation.run(duration_s)
    wall = time.perf_counter() - start
    simulation.close()
    return duration_s / wall


def run(args: argparse.Namespace) -> int:
    summary, rows = {}, []
    for robots in ROBOT_COUNTS:
        full = measure(robots, True, args.duration, args.seed)
        raw = measure(robots, False, args.duration, args.seed)
        suffix = "robot" if robots == 1 else "robots"
        summary[f"rtf_{robots}_{suffix}"] = round(full, 3)
        summary[f"raw_rtf_{robots}_{suffix}"] = round(raw, 3)
        summary[f"ratio_{robots}_{suffix}"] = round(full / raw, 3)
        rows.append((robots, full, raw, full / raw))
    print(f"bench speed: {args.duration:g} s of simulated time per run, standing robots")
    print(f"{'robots':>6}  {'rtf (agents)':>12}  {'rtf (raw)':>9}  {'ratio':>5}")
    for robots, full, raw, ratio in rows:
        print(f"{robots:>6}  {full:>12.2f}  {raw:>9.2f}  {ratio:>5.2f}")
    print("goals: rtf_1_robot >= 10, rtf_6_robots >= 2, both ratios >= 0.8")
    write_json(args.json, {"benchmark": "speed", "duration_s": args.duration, "seed": args.seed,
                           "summary": summary})
    return 0
