"""`walk`: one NAO walks with a fixed command (vx m/s, vy m/s, omega rad/s) for a duration.

Prints the ground-truth progress every second and a summary: mean velocity in the robot's frame
(after the acceleration), distance, falls, and the walk's odometry beside the ground truth.
The agent is `Agent(config, decision=FallGuard(CommandedWalk(...)), behaviors=locomotion_behaviors)`:
it gets up by itself after a fall.
"""
from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

from sim.commands import CommandError
from sim.commands.common import add_common, finite_float, positive_float, write_json


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("walk", help="walk with a (vx, vy, omega) command",
                                   description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--vx", type=finite_float, default=0.2, help="forward speed, m/s (default 0.2)")
    parser.add_argument("--vy", type=finite_float, default=0.0, help="sideways speed, m/s, left > 0")
    parser.add_argument("--omega", type=finite_float, default=0.0, help="turn rate, rad/s, left > 0")
    parser.add_argument("--duration", type=positive_float, default=10.0,
                        help="simulated seconds of walking (default 10)")
    parser.add_argument("--field", default="sim3d", help="field preset (default sim3d)")
    parser.add_argument("--record", type=Path, metavar="FILE",
                        help="write a video (.mp4 or .gif) rendered headless")
    add_common(parser)
    return parser


def run(args: argparse.Namespace) -> int:
    from behaviors.walk.library import CommandedWalk, load_walk_config
    from configs import load, preset_path
    from configs.schema import MatchSpec
    from sim.benchmarks.walk import VelocityMeter, build_trial
    from sim.match import MATCH_CONFIG

    if args.record is not None and args.record.suffix.lower() not in (".mp4", ".gif"):
        raise CommandError(f"--record: expected a .mp4 or .gif file, got {args.record}")
    preset_path("field", args.field)
    walk_config = load_walk_config()
    settle = walk_config.bench.settle_s
    ramp = walk_config.bench.ramp_s
    command = (args.vx, args.vy, args.omega)
    trial = build_trial(CommandedWalk(command, start_s=settle), args.seed, args.field, gui=args.gui)
    sim, robot = trial.simulation, trial.robot
    recorder = None
    if args.record is not None:
        from sim.recorder import Recorder

        match = load(MatchSpec, MATCH_CONFIG)
        recorder = Recorder(args.record, sim.world, match.record_fps, tuple(match.record_size))
    walk = trial.agent.behaviors.behaviors["walk"]
    print(f"walk: command vx {args.vx:g} m/s, vy {args.vy:g} m/s, omega {args.omega:g} rad/s for "
          f"{args.duration:g} s (after {settle:g} s standing), seed {args.seed}")
    meter = VelocityMeter()
    start = robot.torso_pose().position.copy()
    wall0 = time.perf_counter()
    try:
        cycles = int(round((settle + args.duration) / sim.sim.physics.cycle_s))
        next_report = 1.0
        for _ in range(cycles):
            sim.step()
            t = sim.world.time_s
            if recorder is not None:
                recorder.maybe_capture()
            if t >= settle + min(ramp, 0.5 * args.duration) - 1e-9:
                meter.sample(t, robot)
            if t >= next_report - 1e-9:
                next_report += 1.0
                p = robot.torso_pose().position
                v = walk.walking_velocity
                print(f"  t = {t:5.1f} s  x {p[0]:+6.2f} m  y {p[1]:+6.2f} m  heading "
                      f"{math.degrees(_heading(robot)):+7.1f} deg  walking {v[0]:+.2f} {v[1]:+.2f} "
                      f"{v[2]:+.2f}  {trial.agent.behaviors.current_name}  falls {trial.player.falls}")
        end = robot.torso_pose().position
        heading = _heading(robot)
    finally:
        wall = time.perf_counter() - wall0
        if recorder is not None:
            recorder.close()
        trial.close()
    forward, lateral, turn = meter.mean()
    odometry = walk.odometry
    summary = {
        "command": {"vx_mps": args.vx, "vy_mps": args.vy, "omega_radps": args.omega},
        "clipped_command": dict(zip(("vx_mps", "vy_mps", "omega_radps"),
                                    walk.gait.planner.clip_command(*command).tolist())),
        "duration_s": args.duration, "seed": args.seed,
        "forward_mps": round(forward, 3), "lateral_mps": round(lateral, 3), "turn_radps": round(turn, 3),
        "distance_m": round(float(np.linalg.norm(end[:2] - start[:2])), 3),
        "final_pose": {"x_m": round(float(end[0]), 3), "y_m": round(float(end[1]), 3),
                       "theta_deg": round(math.degrees(heading), 1)},
        "odometry": {"x_m": round(float(odometry[0]), 3), "y_m": round(float(odometry[1]), 3),
                     "theta_deg": round(math.degrees(odometry[2]), 1)},
        "falls": trial.player.falls, "rtf": round((settle + args.duration) / max(wall, 1e-9), 1),
    }
    if recorder is not None:
        summary["recording"] = {"file": str(args.record), "frames": recorder.frames}
    print(f"measured (ground truth, robot frame, after the ramp): forward {forward:+.3f} m/s, "
          f"sideways {lateral:+.3f} m/s, turn {turn:+.3f} rad/s; distance {summary['distance_m']:.2f} m; "
          f"falls {trial.player.falls}")
    print(f"odometry x {odometry[0]:+.2f} y {odometry[1]:+.2f} theta {math.degrees(odometry[2]):+.1f} deg;"
          f" ground truth x {end[0] - start[0]:+.2f} y {end[1] - start[1]:+.2f} theta "
          f"{math.degrees(heading):+.1f} deg")
    write_json(args.json, {"summary": summary})
    return 0


def _heading(robot) -> float:
    r = robot.torso_pose().rotation
    return math.atan2(r[1, 0], r[0, 0])
