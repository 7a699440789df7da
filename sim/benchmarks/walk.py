"""`bench walk`: the omnidirectional walk, its soak test and the get-up, on simulator ground truth.

* Speeds: for each direction (forward, backward, sideways, turning) the commands listed in
  configs/walk.yaml (`bench`) are walked from standing; after a ramp, the mean ground-truth
  velocity over `hold_s` (10 s) is measured in the robot's own frame (forward along the torso's
  heading, sideways across it, turn rate of the heading). The highest speed held without a fall
  is reported.
* Soak: `soak_s` (5 min) of random commands within the walk's limits (uniform direction in
  (vx, vy, omega), uniform fraction of the limit), changed every 2 to 5 s, "stand still" now and
  then; ground-truth falls are counted (the agent gets up by itself and carries on).
* Get-up: the robot, standing, is tipped over forward (then backward) by an angular velocity
  about its feet set on the simulator (the push); the agent detects the fall from its IMU, takes
  the safe-fall posture and gets up from its Perception only. Success: upright (torso tilt below
  `upright_tilt_deg`, torso height above `upright_height_fraction` of standing) for
  `upright_hold_s`, within `getup_timeout_s` of the fall; time from the fall (tilt 50 degrees) to
  upright.

The agent is `Agent(config, decision=FallGuard(...), behaviors=locomotion_behaviors)`.
"""
from __future__ import annotations

import argparse
import math
import time
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from agent.agent import Agent

from behaviors.walk.library import CommandedWalk, FallGuard, load_getup_config, load_walk_config, locomotion_behaviors
from configs import load, preset_path
from configs.schema import FieldSpec, SimSpec
from sim.commands.common import add_common, positive_float, write_json
from sim.match import SIM_CONFIG, load_agent_config
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.robot import SimRobot
from sim.simulation import Player, Simulation

BALL_AWAY_XY = (5.0, 5.0)  # the ball is parked out of the way


@dataclass
class Trial:
    simulation: Simulation
    player: Player
    agent: Agent
    guard: FallGuard

    @property
    def robot(self) -> SimRobot:
        return self.player.robot

    def close(self) -> None:
        self.simulation.close()


def build_trial(decision, seed: int = 0, field: str = "sim3d", gui: bool = False,
                pose=(0.0, 0.0, 0.0), sim_config=SIM_CONFIG, duration_s: float = 1e6) -> Trial:
    """One NAO standing at `pose` with a locomotion agent whose decision is `decision` wrapped in
    the fall reflexes."""
    sim_spec = load(SimSpec, sim_config)
    field_spec = load(FieldSpec, preset_path("field", field))
    agent_config = load_agent_config(sim_spec)
    stand = agent_config.stand.posture_rad
    simulation = Simulation(field_spec, sim_spec, load_body(),
                            Referee(field_spec, sim_spec.ball.radius, duration_s), seed=seed, gui=gui)
    guard = FallGuard(decision, load_getup_config().fall)
    agent = Agent(agent_config, decision=guard, behaviors=locomotion_behaviors)
    player = simulation.add_player("blue", 1, "left", pose, stand, agent)
    simulation.world.place_ball(BALL_AWAY_XY)
    return Trial(simulation, player, agent, guard)


def heading(robot: SimRobot) -> float:
    r = robot.torso_pose().rotation
    return math.atan2(r[1, 0], r[0, 0])


class VelocityMeter:
    """Mean ground-truth velocity in the robot's frame over a window (sampled every cycle)."""

    def __init__(self) -> None:
        self.samples: list[tuple[float, np.ndarray, float]] = []

    def sample(self, t: float, robot: SimRobot) -> None:
        self.samples.append((t, robot.torso_pose().position[:2].copy(), heading(robot)))

    def mean(self) -> tuple[float, float, float]:
        if len(self.samples) < 2:
            return 0.0, 0.0, 0.0
        forward = lateral = turn = 0.0
        for (t0, p0, h0), (t1, p1, h1) in zip(self.samples, self.samples[1:]):
            d = p1 - p0
            h = h0 + 0.5 * math.remainder(h1 - h0, 2 * math.pi)
            forward += math.cos(h) * d[0] + math.sin(h) * d[1]
            lateral += -math.sin(h) * d[0] + math.cos(h) * d[1]
            turn += math.remainder(h1 - h0, 2 * math.pi)
        span = self.samples[-1][0] - self.samples[0][0]
        return forward / span, lateral / span, turn / span


def speed_trial(command: tuple[float, float, float], bench, seed: int) -> dict:
    """Walk `command` from standing; measure the mean velocity over the hold window."""
    trial = build_trial(CommandedWalk(command, start_s=bench.settle_s), seed, bench.field)
    meter, fell = VelocityMeter(), False
    start = bench.settle_s + bench.ramp_s
    try:
        cycles = int(round((start + bench.hold_s) / trial.simulation.sim.physics.cycle_s))
        for _ in range(cycles):
            trial.simulation.step()
            t = trial.simulation.world.time_s
            if t >= start - 1e-9:
                meter.sample(t, trial.robot)
            if trial.player.falls:
                fell = True
                break
    finally:
        trial.close()
    forward, lateral, turn = meter.mean()
    return {"command": list(command), "fell": fell, "forward_mps": forward, "lateral_mps": lateral,
            "turn_radps": turn}


def max_speeds(bench, seed: int, progress=print) -> tuple[dict, list[dict]]:
    """The highest speed held without a fall in each direction, and every trial."""
    plans = {
        "forward_mps": ([(v, 0.0, 0.0) for v in bench.forward_commands_mps], lambda r: r["forward_mps"]),
        "backward_mps": ([(-v, 0.0, 0.0) for v in bench.backward_commands_mps], lambda r: -r["forward_mps"]),
        "lateral_mps": ([(0.0, v, 0.0) for v in bench.sideways_commands_mps], lambda r: r["lateral_mps"]),
        "turn_radps": ([(0.0, 0.0, w) for w in bench.turn_commands_radps], lambda r: r["turn_radps"]),
    }
    best, trials = {}, []
    for key, (commands, measure) in plans.items():
        best[key] = 0.0
        for command in commands:
            result = speed_trial(command, bench, seed)
            result["direction"] = key
            result["measured"] = measure(result)
            trials.append(result)
            progress(f"  {key:13s} command {command}  measured {result['measured']:+.3f}"
                     f"{'  FELL' if result['fell'] else ''}")
            if not result["fell"]:
                best[key] = max(best[key], result["measured"])
    return best, trials


def soak(bench, duration_s: float, seed: int, progress=print) -> dict:
    """Random commands for `duration_s`; ground-truth falls counted."""
    rng = np.random.default_rng(seed)
    limits = load_walk_config().walk.limits
    state = {"command": (0.0, 0.0, 0.0), "next_s": bench.settle_s}

    def command(t: float):
        if t >= state["next_s"]:
            if rng.random() < bench.soak_stop_probability:
                state["command"] = (0.0, 0.0, 0.0)
            else:  # uniform direction in (vx, vy, omega), magnitude up to the walk's limits
                direction = rng.normal(size=3)
                direction /= np.linalg.norm(direction)
                scale = np.array([limits.max_forward_mps if direction[0] >= 0 else limits.max_backward_mps,
                                  limits.max_sideways_mps, limits.max_turn_radps])
                state["command"] = tuple(float(v) for v in direction * scale * rng.uniform(0.0, 1.0))
            state["next_s"] = t + rng.uniform(bench.soak_change_min_s, bench.soak_change_max_s)
        return state["command"]

    trial = build_trial(CommandedWalk(command, start_s=bench.settle_s), seed, bench.field)
    changes, last, report = 0, None, 60.0
    try:
        cycles = int(round(duration_s / trial.simulation.sim.physics.cycle_s))
        for _ in range(cycles):
            trial.simulation.step()
            if state["command"] is not last:
                changes, last = changes + 1, state["command"]
            if trial.simulation.world.time_s >= report - 1e-9:
                report += 60.0
                progress(f"  soak t = {trial.simulation.world.time_s:5.0f} s  falls {trial.player.falls}")
        position = trial.robot.torso_pose().position
    finally:
        trial.close()
    return {"duration_s": duration_s, "falls": trial.player.falls, "command_changes": changes,
            "final_position_m": [float(position[0]), float(position[1])]}


def push_over(robot: SimRobot, direction: str, rng: np.random.Generator, bench) -> None:
    """Tip the robot over: an angular velocity about its feet (forward or backward, within
    push_spread_deg), set on the simulator."""
    speed = rng.uniform(bench.push_min_radps, bench.push_max_radps)
    yaw = heading(robot) + math.radians(rng.uniform(-bench.push_spread_deg, bench.push_spread_deg))
    sign = 1.0 if direction == "front" else -1.0
    axis = np.array([-math.sin(yaw), math.cos(yaw), 0.0])  # the robot's left: tips forward
    omega = sign * speed * axis
    feet = 0.5 * (robot.link_pose("l_sole").position + robot.link_pose("r_sole").position)
    com = robot.centre_of_mass()
    velocity = np.cross(omega, com - feet)
    pb.resetBaseVelocity(robot.id, velocity.tolist(), omega.tolist(), physicsClientId=robot.client)


def getup_trial(direction: str, bench, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    trial = build_trial(CommandedWalk((0.0, 0.0, 0.0)), seed, bench.field)
    sim, robot = trial.simulation, trial.robot
    cycle = sim.sim.physics.cycle_s
    try:
        sim.run(bench.settle_s)
        standing_height = robot.torso_pose().position[2]
        push_over(robot, direction, rng, bench)
        t_fall = t_up_candidate = None
        landed = None
        end = sim.world.time_s + bench.getup_timeout_s + bench.upright_hold_s + 2.0
        while sim.world.time_s < end:
            sim.step()
            t = sim.world.time_s
            if t_fall is None:
                if robot.is_fallen():
                    t_fall = t
                elif t > bench.settle_s + 2.0:
                    break  # it did not fall
                continue
            if landed is None and t - t_fall > 1.0:
                r = robot.torso_pose().rotation
                landed = ("side" if abs(r[2, 1]) > abs(r[2, 0]) else "back" if r[2, 0] > 0 else "front")
            pose = robot.torso_pose()
            up = (robot.torso_tilt() < math.radians(bench.upright_tilt_deg)
                  and pose.position[2] > bench.upright_height_fraction * standing_height)
            if up:
                t_up_candidate = t if t_up_candidate is None else t_up_candidate
                if t - t_up_candidate >= bench.upright_hold_s:
                    break
            else:
                t_up_candidate = None
            if t - t_fall > bench.getup_timeout_s and t_up_candidate is None:
                break
    finally:
        trial.close()
    success = (t_fall is not None and t_up_candidate is not None
               and t_up_candidate - t_fall <= bench.getup_timeout_s)
    return {"pushed": direction, "fell": t_fall is not None, "landed": landed, "success": success,
            "getup_s": (t_up_candidate - t_fall) if success else None,
            "attempts": trial.agent.behaviors.behaviors["getup"].attempts}


def getups(bench, seed: int, progress=print) -> tuple[dict, list[dict]]:
    results = []
    for direction in ("front", "back"):
        for k in range(bench.getup_trials_per_side):
            result = getup_trial(direction, bench, seed * 1000 + k + (0 if direction == "front" else 500))
            results.append(result)
        ok = [r for r in results if r["pushed"] == direction and r["success"]]
        progress(f"  get-up after {direction} pushes: {len(ok)}/{bench.getup_trials_per_side}")
    fallen = [r for r in results if r["fell"]]
    times = [r["getup_s"] for r in fallen if r["success"]]
    summary = {"trials": len(results), "falls": len(fallen),
               "success_rate": len(times) / len(fallen) if fallen else 0.0,
               "mean_s": float(np.mean(times)) if times else None,
               "max_s": float(np.max(times)) if times else None}
    return summary, results


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("walk", help="walk speeds, random-command soak and get-up",
                                   description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--soak-s", type=positive_float, default=None,
                        help="soak duration in simulated seconds (default from configs/walk.yaml: 300)")
    parser.add_argument("--getup-trials", type=int, default=None,
                        help="get-up trials per side (default from configs/walk.yaml: 20)")
    parser.add_argument("--skip", choices=("speeds", "soak", "getup"), action="append", default=[],
                        help="leave out a part (repeatable)")
    add_common(parser, gui=False)
    return parser


def run(args: argparse.Namespace) -> int:
    from sim.commands import CommandError

    bench = load_walk_config().bench
    if args.getup_trials is not None:
        if args.getup_trials < 0:
            raise CommandError(f"--getup-trials: expected a number of at least 0, got {args.getup_trials}")
        bench = bench.model_copy(update={"getup_trials_per_side": args.getup_trials})
    soak_s = args.soak_s or bench.soak_s
    wall0 = time.perf_counter()
    result: dict = {"benchmark": "walk", "seed": args.seed}
    summary: dict = {}
    print(f"bench walk: seed {args.seed}, ground truth; speeds held {bench.hold_s:g} s after a "
          f"{bench.ramp_s:g} s ramp")
    if "speeds" not in args.skip:
        best, trials = max_speeds(bench, args.seed)
        summary.update({k: round(v, 3) for k, v in best.items()})
        result["speed_trials"] = trials
    if "soak" not in args.skip:
        print(f"soak: {soak_s:g} s of random commands")
        s = soak(bench, soak_s, args.seed)
        summary.update({"soak_falls": s["falls"], "soak_duration_s": soak_s})
        result["soak"] = s
    if "getup" not in args.skip:
        print(f"get-up: {bench.getup_trials_per_side} pushes forward, {bench.getup_trials_per_side} backward")
        g, trials = getups(bench, args.seed)
        summary.update({"getup_success_rate": round(g["success_rate"], 3),
                        "getup_mean_s": None if g["mean_s"] is None else round(g["mean_s"], 2),
                        "getup_max_s": None if g["max_s"] is None else round(g["max_s"], 2),
                        "getup_falls": g["falls"]})
        result["getup_trials"] = trials
    summary["wall_s"] = round(time.perf_counter() - wall0, 1)
    result["summary"] = summary
    goals = {"forward_mps": (">=", 0.30), "lateral_mps": (">=", 0.15), "turn_radps": (">=", 1.0),
             "soak_falls": ("==", 0), "getup_success_rate": (">=", 0.95), "getup_mean_s": ("<=", 6.0)}
    print(f"{'measure':<20} {'value':>8}  goal")
    for key, value in summary.items():
        goal = goals.get(key)
        text = "" if goal is None else f"{goal[0]} {goal[1]:g}"
        shown = "-" if value is None else (f"{value:.3f}" if isinstance(value, float) else str(value))
        print(f"{key:<20} {shown:>8}  {text}")
    write_json(args.json, result)
    return 0
