"""`bench world-model`: belief against ground truth while a robot walks a route and balls roll by.

One robot walks a fixed route around the field (the walk of behaviors/walk, steered by its own
pose estimate), its head driven by behaviors/head_control.py, while the benchmark rolls a ball
across its path every few seconds. Every cycle the agent's belief (world model after the cycle's
update) is compared with the simulator's truth at the same instant: the robot frame's pose (the
pelvis on the ground, the torso's heading) and the ball. Then the robot is beamed (by the
simulator, unknown to the agent) to a few random poses: the time until its estimate is back
within 0.1 m and 5 deg (and stays there 1 s) is the relocalisation time.

Movers: ``walk`` (default) or ``stand`` (no walking: the robot is beamed along the route's
corners and turns its head; use it when the walk is unavailable).

`--measure-ball` instead rolls the simulator's ball at several speeds and fits the
deceleration-vs-speed table of configs/world_model.yaml (ball.rolling).
"""
from __future__ import annotations

import argparse
import math
import time

import numpy as np

from agent.agent import Agent

from behaviors.stand import Stand
from configs import load, preset_path
from configs.schema import FieldSpec, SimSpec
from sim.commands.common import add_common, non_negative_int, positive_float, write_json
from sim.match import SIM_CONFIG, load_agent_config
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation
from sim.world import SimWorld
from world_model.body_frame import inverse, transform_points, wrap_angle

GOALS = {"position_error_mean_m": 0.05, "position_error_p95_m": 0.15,
         "heading_error_mean_deg": 2.0, "ball_error_mean_m": 0.05, "relocalisation_s": 5.0}
# The route: a loop through these corners, as fractions of the half length and half width
# (on the SPL field: (-3, -1.5), (3, -1.5), (3, 1.5), (-3, 1.5) m).
ROUTE_FRACTIONS = [(-2 / 3, -0.5), (2 / 3, -0.5), (2 / 3, 0.5), (-2 / 3, 0.5)]
RELOCALISED_M, RELOCALISED_DEG, RELOCALISED_HOLD_S = 0.10, 5.0, 1.0
STOP_BEFORE_BEAM_S = 1.5
ROLL_SPEEDS = (0.3, 0.8, 1.5, 2.5, 4.0, 6.0)
MAX_ROLL_CYCLES = 6000  # 120 s: a 6 m/s ball on the shipped pitch stops well within it
TABLE_KNOTS = (0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0)


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("world-model", help="localisation and ball tracking vs truth",
                                   description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration", type=positive_float, default=60.0,
                        help="simulated seconds on the route (default 60)")
    parser.add_argument("--kidnaps", type=non_negative_int, default=3,
                        help="beams to unknown poses after the route (default 3)")
    parser.add_argument("--kidnap-s", type=positive_float, default=8.0,
                        help="seconds watched after each beam (default 8)")
    parser.add_argument("--ball-every", type=positive_float, default=5.0,
                        help="seconds between rolled balls (default 5)")
    parser.add_argument("--mover", choices=("walk", "stand"), default="walk")
    parser.add_argument("--field", default="spl", help="field preset (default spl)")
    parser.add_argument("--fall-guard", action="store_true",
                        help="wrap the route in the fall/get-up reflexes (behaviors/walk/library)")
    parser.add_argument("--measure-ball", action="store_true",
                        help="fit the rolling ball's deceleration instead")
    add_common(parser, gui=True, plot=True)
    return parser


def truth_pose(robot) -> np.ndarray:
    """The robot frame's true pose: pelvis on the ground, torso heading (world_model.body_frame)."""
    pelvis = robot.link_pose("pelvis").position
    r = robot.torso_pose().rotation
    heading = math.atan2(r[1, 0] - r[2, 0] * r[1, 2], r[0, 0] - r[2, 0] * r[0, 2])
    return np.array([pelvis[0], pelvis[1], heading])


class RouteFollower:
    """Decision: walk through the waypoints in a loop, steering by the believed pose; stand
    still while not localised."""

    def __init__(self, route, reach_m: float = 0.3) -> None:
        self.route, self.reach_m, self.index = [np.array(p) for p in route], reach_m, 0
        self.enabled = True

    def decide(self, world, behaviors) -> None:
        if not self.enabled or not world.localised or "walk" not in behaviors.behaviors:
            behaviors.request("walk", vx=0.0, vy=0.0, omega=0.0) \
                if "walk" in behaviors.behaviors else behaviors.request("stand")
            return
        target = self.route[self.index]
        local = transform_points(inverse(world.pose), target)[0, :2]
        distance = float(np.hypot(*local))
        if distance < self.reach_m:
            self.index = (self.index + 1) % len(self.route)
            return
        bearing = math.atan2(local[1], local[0])
        omega = float(np.clip(0.8 * bearing, -0.3, 0.3))
        vx = 0.2 * max(math.cos(bearing), 0.0) if abs(bearing) < 0.5 else 0.0
        vy = 0.0
        # quantised, so that the walk is not re-requested every cycle
        behaviors.request("walk", vx=round(vx, 2), vy=round(vy, 2), omega=round(omega, 1))


def _behaviors(with_walk: bool, fall_guard: bool):
    """stand, and the walk (with the fall guard: the locomotion library with fall and getup).
    The agent's own head control drives the head."""
    def factory(config, robot_model, world):
        library = {"stand": Stand(config.stand, robot_model.max_velocity)}
        if with_walk and fall_guard:
            from behaviors.walk.library import locomotion_behaviors
            return locomotion_behaviors(config, robot_model)
        if with_walk:
            from behaviors.walk.library import load_walk_config
            from behaviors.walk.walk import Walk

            stand_posture = config.stand.posture_rad
            library["walk"] = Walk(load_walk_config().walk, config.cycle_s, robot_model,
                                   stand_posture)
        return library
    return factory


def _walk_available() -> bool:
    try:
        from behaviors.walk.library import load_walk_config  # noqa: F401
        from behaviors.walk.walk import Walk  # noqa: F401
        load_walk_config()
    except Exception:  # noqa: BLE001 (any failure means: not usable)
        return False
    return True


def _roll_ball(simulation: Simulation, robot_pose: np.ndarray, rng: np.random.Generator,
               half_length: float, half_width: float) -> None:
    """A ball rolled past the robot: from 2-2.8 m ahead, toward a point 0.6-1 m to its side,
    at 0.6-1.4 m/s (it passes beside the robot without hitting it)."""
    side = rng.choice([-1.0, 1.0])
    start_local = np.array([rng.uniform(2.0, 2.8), side * rng.uniform(-0.5, 0.8)])
    end_local = np.array([-1.0, side * rng.uniform(0.6, 1.0)])
    start = transform_points(robot_pose, start_local)[0, :2]
    end = transform_points(robot_pose, end_local)[0, :2]
    start = np.clip(start, [-half_length + 0.2, -half_width + 0.2],
                    [half_length - 0.2, half_width - 0.2])
    direction = (end - start) / max(np.linalg.norm(end - start), 1e-6)
    simulation.world.place_ball(start, direction * rng.uniform(0.6, 1.4))


def _relocalisation_time(errors: list[tuple[float, float, float]], beam_s: float) -> float | None:
    """Seconds from the beam until the pose error stays within the bounds for the hold time."""
    good_since = None
    for t, position, heading in errors:
        ok = position <= RELOCALISED_M and heading <= RELOCALISED_DEG
        if ok and good_since is None:
            good_since = t
        elif not ok:
            good_since = None
        if good_since is not None and t - good_since >= RELOCALISED_HOLD_S:
            return good_since - beam_s
    return None


def run_benchmark(args) -> dict:
    sim_spec = load(SimSpec, SIM_CONFIG)
    field = load(FieldSpec, preset_path("field", args.field))
    agent_config = load_agent_config(sim_spec)
    rng = np.random.default_rng(args.seed)
    mover = args.mover
    walk_ok = mover == "walk" and _walk_available()
    if mover == "walk" and not walk_ok:
        print("bench world-model: the walk is not usable; falling back to --mover stand")
        mover = "stand"
    total_s = args.duration + args.kidnaps * args.kidnap_s
    simulation = Simulation(field, sim_spec, load_body(), Referee(field, sim_spec.ball.radius,
                                                                 total_s + 10.0),
                            seed=args.seed, gui=getattr(args, "gui", False))
    half_l, half_w = field.length / 2, field.width / 2
    route = [(fx * half_l, fy * half_w) for fx, fy in ROUTE_FRACTIONS]
    follower = RouteFollower(route)
    decision = follower
    if walk_ok and args.fall_guard:
        try:
            from behaviors.walk.library import FallGuard
            decision = FallGuard(follower)
        except Exception:  # noqa: BLE001 (no fall reflexes yet)
            pass
    agent = Agent(agent_config, decision=decision, behaviors=_behaviors(walk_ok, args.fall_guard))
    head = agent.head
    stand = agent_config.stand.posture_rad
    start_pose = (route[-1][0], route[-1][1] - 0.5, -math.pi / 2)
    player = simulation.add_player("blue", 1, "left", start_pose, stand, agent)
    robot, world = player.robot, agent.world
    simulation.world.place_ball((0.0, half_w + 0.6))  # beside the field until the first roll

    cycle_s = sim_spec.physics.cycle_s
    # Beams by the simulator, unknown to the agent: along the route for the stand mover, then
    # the kidnaps to random poses.
    events = []
    if mover == "stand":
        events += [(i * args.duration / len(route), "route", route[i]) for i in range(len(route))]
    for i in range(args.kidnaps):
        xy = rng.uniform([-half_l + 1.0, -half_w + 0.8], [half_l - 1.0, half_w - 0.8])
        events.append((args.duration + i * args.kidnap_s, "kidnap", tuple(xy)))
    position_errors, heading_errors, ball_errors, ball_robot_errors = [], [], [], []
    ball_velocity_errors: list[float] = []
    beams: list[dict] = []  # time, kind, errors after it
    series: list[tuple[float, float, float, float]] = []  # t, position, heading, ball errors
    settled_since = 0.0 if mover == "walk" else None
    next_ball, ball_placed_s = 2.0, math.inf
    walked, last_xy = 0.0, None
    wall_start = time.perf_counter()
    next_progress = 10.0
    cycles = int(round(total_s / cycle_s))
    for k in range(cycles):
        t = k * cycle_s
        in_route = t < args.duration
        # --- the benchmark's own actions (ground truth side) -------------------------------
        # The walk is brought to rest before a beam (a robot beamed mid-step falls).
        follower.enabled = not (events and events[0][0] - STOP_BEFORE_BEAM_S <= t)
        while events and t >= events[0][0] - 1e-9:
            _, kind, xy = events.pop(0)
            robot.place(xy, rng.uniform(-math.pi, math.pi), stand)
            beams.append({"time_s": t, "kind": kind, "errors": []})
            if kind == "route":
                settled_since = None
        if t >= next_ball:
            _roll_ball(simulation, truth_pose(robot), rng, half_l, half_w)
            next_ball = t + args.ball_every
            ball_placed_s = t
        # --- truth now, belief after this cycle's update ------------------------------------
        truth = truth_pose(robot)
        ball_truth = simulation.world.ball_position()[:2]
        ball_velocity_truth = simulation.world.ball_velocity()[:2]
        simulation.step()
        belief = world.pose
        position_error = float(np.hypot(*(belief[:2] - truth[:2])))
        heading_error = abs(math.degrees(float(wrap_angle(belief[2] - truth[2]))))
        if last_xy is not None and not (beams and beams[-1]["time_s"] == t):
            walked += float(np.hypot(*(truth[:2] - last_xy)))
        last_xy = truth[:2]
        series.append((t, position_error, heading_error, math.nan))
        if beams and t - beams[-1]["time_s"] < args.kidnap_s:
            beams[-1]["errors"].append((t, position_error, heading_error))
        if settled_since is None:  # stand mover: count once relocalised after a route beam
            if _relocalisation_time(beams[-1]["errors"], beams[-1]["time_s"]) is not None:
                settled_since = t
        if in_route and settled_since is not None and t > 1.0:
            position_errors.append(position_error)
            heading_errors.append(heading_error)
            # the ball compared within 3 m, once the robot has seen it since it was placed
            if (np.hypot(*(ball_truth - truth[:2])) <= 3.0 and world.ball.known
                    and world.ball.last_seen_s >= ball_placed_s):
                ball_errors.append(float(np.hypot(*(world.ball.field_position(belief)
                                                    - ball_truth))))
                series[-1] = (*series[-1][:3], ball_errors[-1])
                ball_local = transform_points(inverse(truth), ball_truth)[0, :2]
                ball_robot_errors.append(float(np.hypot(*(world.ball.position - ball_local))))
                ball_velocity_errors.append(float(np.hypot(*(world.ball.field_velocity(belief)
                                                             - ball_velocity_truth))))
        if t >= next_progress:
            print(f"  {t:5.0f} s simulated  pose error {position_error:.3f} m "
                  f"{heading_error:.1f} deg  ({time.perf_counter() - wall_start:.0f} s wall)",
                  flush=True)
            next_progress += 10.0
    simulation.close()
    kidnaps = [b for b in beams if b["kind"] == "kidnap"]
    route_beams = [b for b in beams if b["kind"] == "route"]
    relocalisations = [_relocalisation_time(b["errors"], b["time_s"]) for b in kidnaps]
    relocalisation = (max((r if r is not None else math.inf) for r in relocalisations)
                      if relocalisations else None)

    def mean(values):
        return float(np.mean(values)) if values else None

    summary = {
        "position_error_mean_m": mean(position_errors),
        "position_error_p95_m": float(np.percentile(position_errors, 95)) if position_errors else None,
        "heading_error_mean_deg": mean(heading_errors),
        "heading_error_p95_deg": (float(np.percentile(heading_errors, 95))
                                  if heading_errors else None),
        "ball_error_mean_m": mean(ball_errors),
        "ball_error_p95_m": float(np.percentile(ball_errors, 95)) if ball_errors else None,
        "ball_error_robot_frame_mean_m": mean(ball_robot_errors),
        "ball_velocity_error_mean_mps": mean(ball_velocity_errors),
        "relocalisation_s": relocalisation,
    }
    return {
        "_series": series, "_beams": [b["time_s"] for b in beams],
        "benchmark": "world-model", "seed": args.seed, "mover": mover,
        "route_s": args.duration, "field": field.name,
        "summary": summary,
        "details": {
            "relocalisation_each_s": relocalisations,
            "route_beams_relocalisation_s": [_relocalisation_time(b["errors"], b["time_s"])
                                             for b in route_beams],
            "cycles_compared": len(position_errors), "ball_cycles_compared": len(ball_errors),
            "walked_m": walked, "falls": player.falls, "head_glances": head.glances,
            "world_model_us_per_cycle": agent.times.as_dict()["world_model_us"],
            "localisation_relocalisations": world.localisation.relocalisations,
            "wall_s": time.perf_counter() - wall_start,
        },
        "goals": {key: {"limit": limit, "value": summary[key],
                        "met": summary[key] is not None and summary[key] <= limit}
                  for key, limit in GOALS.items()},
    }


def measure_ball(args) -> dict:
    """Roll the simulator's ball at several speeds; fit deceleration vs speed."""
    sim_spec = load(SimSpec, SIM_CONFIG)
    field = load(FieldSpec, preset_path("field", "spl"))
    world = SimWorld(field, sim_spec, load_body(), seed=args.seed)
    cycle = sim_spec.physics.cycle_s
    speeds, decelerations, stops = [], [], {}
    for v0 in ROLL_SPEEDS:
        world.place_ball((-4.0, -2.0), (0.8 * v0, 0.6 * v0))
        path = []
        while len(path) < MAX_ROLL_CYCLES:
            world.step_cycle()
            path.append(world.ball_position()[:2].copy())
            if len(path) > 10 and np.linalg.norm(world.ball_velocity()) < 1e-3:
                break  # at rest
        path = np.array(path)
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
        v = np.gradient(s, cycle)
        a = -np.gradient(v, cycle)
        moving = v > 0.02
        speeds += list(v[moving][2:-2])
        decelerations += list(a[moving][2:-2])
        stops[v0] = float(s[-1] + np.linalg.norm(path[0] - (-4.0, -2.0)))
    world.close()
    speeds, decelerations = np.array(speeds), np.array(decelerations)
    knots = np.array(TABLE_KNOTS)
    basis = np.stack([np.interp(speeds, knots, np.eye(len(knots))[j])
                      for j in range(len(knots))], axis=1)
    table, *_ = np.linalg.lstsq(basis, decelerations, rcond=None)
    table = np.maximum(table, 1e-3)
    from configs.world_model_schema import RollingSpec
    from world_model.ball_tracker import RollingModel
    model = RollingModel(RollingSpec(speeds_mps=list(knots), deceleration_mps2=list(table)))
    predicted = {v0: model.stop_distance(v0) for v0 in ROLL_SPEEDS}
    return {"benchmark": "world-model --measure-ball",
            "rolling": {"speeds_mps": [round(float(k), 4) for k in knots],
                        "deceleration_mps2": [round(float(d), 4) for d in table]},
            "stopping_distance_m": {f"{v0:g}": {"measured": stops[v0], "model": predicted[v0]}
                                    for v0 in ROLL_SPEEDS}}


def run(args: argparse.Namespace) -> int:
    if args.measure_ball:
        result = measure_ball(args)
        print("bench world-model --measure-ball: the simulator's rolling ball")
        print(f"{'speed m/s':>10} {'decel m/s^2':>12}")
        for v, d in zip(result["rolling"]["speeds_mps"], result["rolling"]["deceleration_mps2"]):
            print(f"{v:>10.2f} {d:>12.4f}")
        print(f"{'v0 m/s':>8} {'stops after (m)':>16} {'model (m)':>10}")
        for v0, row in result["stopping_distance_m"].items():
            print(f"{v0:>8} {row['measured']:>16.3f} {row['model']:>10.3f}")
        write_json(args.json, result)
        return 0
    preset_path("field", args.field)  # a bad name fails before anything runs
    print(f"bench world-model: {args.duration:g} s route on the {args.field} field, then "
          f"{args.kidnaps} beams to unknown poses (seed {args.seed})", flush=True)
    result = run_benchmark(args)
    s, d = result["summary"], result["details"]

    def fmt(value, digits=3):
        return "n/a" if value is None else (f"{value:.{digits}f}" if math.isfinite(value)
                                            else "never")
    print(f"mover: {result['mover']}" + ("  (robot beamed along the route and standing: the walk "
                                         "was not used)" if result["mover"] == "stand" else ""))
    print(f"{'measure':<34} {'value':>9} {'goal':>7}  met")
    for key, goal in result["goals"].items():
        print(f"{key:<34} {fmt(goal['value']):>9} {goal['limit']:>7g}  "
              f"{'yes' if goal['met'] else 'NO'}")
    print(f"{'heading_error_p95_deg':<34} {fmt(s['heading_error_p95_deg']):>9}")
    print(f"{'ball_error_p95_m':<34} {fmt(s['ball_error_p95_m']):>9}")
    print(f"{'ball_error_robot_frame_mean_m':<34} {fmt(s['ball_error_robot_frame_mean_m']):>9}")
    print(f"{'ball_velocity_error_mean_mps':<34} {fmt(s['ball_velocity_error_mean_mps']):>9}")
    print(f"relocalisation after each beam (s): "
          f"{', '.join(fmt(r, 2) if r is not None else 'never' for r in d['relocalisation_each_s'])}")
    print(f"walked {d['walked_m']:.1f} m, {d['falls']} falls, {d['head_glances']} glances, "
          f"world model {d['world_model_us_per_cycle']:.0f} us/cycle, {d['wall_s']:.0f} s wall")
    series, beams = result.pop("_series"), result.pop("_beams")
    if getattr(args, "plot", None):
        _plot(args.plot, series, beams, result)
    write_json(args.json, result)
    return 0


def _plot(path, series, beams, result) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = np.array(series)
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    labels = ("position error (m)", "heading error (deg)", "ball error (m, within 3 m)")
    for ax, column, label in zip(axes, (1, 2, 3), labels):
        ax.plot(data[:, 0], data[:, column], lw=0.8)
        ax.set_ylabel(label)
        ax.set_yscale("log")
        for b in beams:
            ax.axvline(b, color="red", lw=0.8, ls="--")
    axes[0].set_title(f"bench world-model ({result['mover']}, seed {result['seed']}): "
                      "belief vs truth; dashed: beams to unknown poses")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")
