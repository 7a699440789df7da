"""One kick experiment in the simulator: a standing robot, a ball, a kick, the ball's rest.

The robot stands at the origin facing +x on the `sim3d` field (room to roll); the ball is put at
(x, y) in the robot's pelvis-ground frame, optionally rolling. The agent perceives the ball with
its own noisy vision, decides to kick (agent.kick_decision.KickOnce) and kicks. The trial ends
when the ball has rested (the `trial` settings of configs/kick_bench.yaml). Ground truth (ball rest point,
contact time, fall) is read here, on the simulator side, for the result.
"""
from __future__ import annotations

import itertools
import math
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from agent.agent import Agent

from agent.keyframe_kick_decision import KeyframeKickOnce, preparation_summary
from agent.kick_decision import KickOnce, reposition_summary
from behaviors.kick.planner import wrap
from configs import CONFIG_DIR, dump, load, preset_path
from configs.bench_schema import KickBenchSpec, TrialSpec
from configs.keyframe_schema import KeyframeKickSpec
from configs.kick_schema import KickSpec
from configs.schema import FieldSpec, SimSpec
from sim.match import SIM_CONFIG, load_agent_config
from sim.nao_urdf import load_body
from sim.referee import Referee
from sim.simulation import Simulation

BENCH_CONFIG = CONFIG_DIR / "kick_bench.yaml"


@dataclass
class KickTrial:
    ball_xy: tuple[float, float]
    direction_deg: float
    distance_m: float | None = None
    foot: str = "auto"
    ball_velocity_xy: tuple[float, float] = (0.0, 0.0)
    seed: int = 0
    gui: bool = False
    field: str = "sim3d"
    noise: bool = True
    params_path: str | None = None
    reposition: bool = True  # walk to a ball spot when the kick cannot be done from here
    record: str | None = None
    bench_config: str | None = None  # the `trial` settings' file; configs/kick_bench.yaml if None
    kicker: str = "omni"  # omni: the omnidirectional kick; keyframe: the baseline


@contextmanager
def kick_params_files() -> Iterator[Callable[..., str]]:
    """For trials with changed kick parameters: yields `write(spec) -> path`, which writes a
    KickSpec to a fresh YAML file; every file written is removed on leaving the block (so
    run the trials inside it)."""
    with tempfile.TemporaryDirectory(prefix="kick_params_") as directory:
        names = itertools.count()

        def write(spec) -> str:
            path = Path(directory) / f"kick_params_{next(names)}.yaml"
            dump(spec, path)
            return str(path)

        yield write


@dataclass
class ExitSpeed:
    """The ball's exit speed (m/s): its speed `after_s` after its last touch of the robot, read
    once per cycle (so 0 to 15 ms later than that on a 5 ms physics step), read again after any
    later touch and None until then."""

    after_s: float
    mps: float | None = None
    _read_for_touch_s: float | None = None

    def update(self, now_s: float, last_touch_s: float | None, speed_mps: float) -> None:
        if last_touch_s is None or last_touch_s == self._read_for_touch_s:
            return
        if now_s - last_touch_s >= self.after_s - 1e-9:  # the clock sums 20 ms steps
            self.mps, self._read_for_touch_s = speed_mps, last_touch_s
        else:
            self.mps = None  # touched again since the last read: that read no longer stands


def trial_settings(trial: KickTrial) -> TrialSpec:
    """The `trial` section (settle, rest and timeout settings) of the trial's bench config."""
    return load(KickBenchSpec, trial.bench_config or BENCH_CONFIG).trial


def run_trial_job(trial: dict) -> dict:
    """A process-pool job: one trial from KickTrial's fields."""
    return run_kick_trial(KickTrial(**trial))


def run_kick_trial(trial: KickTrial, trace: bool = False) -> dict:
    """Run one kick and return its JSON-ready result (see the kick command for the keys)."""
    sim_spec = load(SimSpec, SIM_CONFIG)
    if not trial.noise:
        sim_spec = sim_spec.model_copy(update={"sensors": sim_spec.sensors.model_copy(
            update={"enabled": False})})
    field = load(FieldSpec, preset_path("field", trial.field))
    config = load_agent_config(sim_spec)
    if trial.params_path is not None:  # the kicker's own parameter file
        if trial.kicker == "keyframe":
            config.keyframe_kick = load(KeyframeKickSpec, trial.params_path)
        else:
            config.kick = load(KickSpec, trial.params_path)
    t = trial_settings(trial)
    timeout_s = t.timeout_for(trial.kicker)
    decision = _decision(trial, config, t)
    agent = Agent(config, decision=decision)
    simulation = Simulation(field, sim_spec, load_body(),
                            Referee(field, sim_spec.ball.radius, timeout_s + 1.0), seed=trial.seed,
                            gui=trial.gui)
    stand = config.stand.posture_rad
    player = simulation.add_player("blue", 1, "left", (0.0, 0.0, 0.0), stand, agent)
    robot, world = player.robot, simulation.world
    start = robot.link_pose("pelvis")
    start_xy, start_yaw = start.position[:2].copy(), math.atan2(start.rotation[1, 0], start.rotation[0, 0])
    to_world = np.array([[math.cos(start_yaw), -math.sin(start_yaw)],
                         [math.sin(start_yaw), math.cos(start_yaw)]])
    ball_world = start_xy + to_world @ np.asarray(trial.ball_xy, float)
    velocity_world = to_world @ np.asarray(trial.ball_velocity_xy, float)
    world.place_ball(ball_world, (0.0, 0.0))
    recorder = None
    if trial.record:
        from sim.recorder import Recorder

        recorder = Recorder(trial.record, world, 25.0, (640, 360))
        recorder.close_up(ball_world)
    contact = world.watch_contact(world.ball_id, robot.id)
    touches = []  # (cycle, world time s of its first touch, links that touched) for each
                  # cycle in which the robot touched the ball
    rest_since, kicked_at, estimate_error, timed_out = None, None, None, False
    exit_speed = ExitSpeed(t.exit_speed_after_s)
    trace_rows, soles = [], []
    rolling_started = not any(trial.ball_velocity_xy)
    while world.time_s < timeout_s:
        if not rolling_started and decision.ball_seen_since is not None:
            world.place_ball(world.ball_position()[:2], velocity_world)  # roll once it is seen
            rolling_started = True
        if trace:
            trace_rows.append(_trace_row(world, robot))
        if trial.kicker == "omni":
            soles.append(_sole_poses(world.time_s, robot))
        simulation.step()
        touch = contact.take()  # armed again: the next cycle's first touch
        if touch is not None:
            touches.append((simulation.cycle, *touch))
        if recorder is not None:
            recorder.maybe_capture()
        if decision.kick_time_s is not None and kicked_at is None:
            kicked_at = decision.kick_time_s
            estimate_error = _estimate_error(agent, robot, world)
        finished = decision.finished and agent.behaviors.current.done()
        speed = float(np.linalg.norm(world.ball_velocity()[:2]))
        exit_speed.update(world.time_s, contact.last_time_s, speed)
        if finished and speed < t.rest_speed_mps:
            rest_since = rest_since if rest_since is not None else world.time_s
            if world.time_s - rest_since >= t.rest_hold_s and agent.behaviors.current.done():
                break
        else:
            rest_since = None
    else:  # the timeout: the ball may still be rolling, and its distance is short
        timed_out = True
    if recorder is not None:
        recorder.close()
    kick = agent.behaviors.behaviors["kick"]
    rest_robot = to_world.T @ (world.ball_position()[:2] - start_xy)
    moved = rest_robot - np.asarray(trial.ball_xy, float)
    contact_time, touched_before = kick_contact(touches, kicked_at, decision.kick_request_s,
                                                leg_links(robot, decision.kicked_foot))
    outcome = _omni_outcome(kick, decision) if trial.kicker == "omni" else _keyframe_outcome(decision)
    result = _result(trial, outcome, rest_robot, moved, contact_time, player.falls > 0,
                     kicked_at, t.min_direction_distance_m)
    result["rest_time_s"] = (None if rest_since is None or kicked_at is None
                             else round(rest_since - kicked_at, 3))
    result["timed_out"] = timed_out
    result["touches_before_kick"] = touched_before
    result["ball_estimate_error_m"] = estimate_error
    result["ball_exit_speed_mps"] = None if exit_speed.mps is None else round(exit_speed.mps, 4)
    if trial.kicker == "omni":
        result.update(_support_slip(soles, kick.log))
    if trace:
        result["trace"] = trace_rows
    if trace and trial.kicker == "omni":
        result["planned_strike"] = [(t, p.tolist()) for t, p in kick.log.planned_strike]
        result["strike_offset_m"] = None if kick.log.plan is None else kick.log.plan.strike_offset.tolist()
        result["support"] = None if kick.log.plan is None else kick.log.plan.support
        result["phases"] = [(round(t, 3), name) for t, name in kick.log.phases]
    simulation.close()
    return result


def count_timed_out(results: list[dict]) -> int:
    """How many trials ended at their bench config's timeout_s (`timed_out`: the ball perhaps
    still rolling, its distance short)."""
    return sum(bool(r.get("timed_out")) for r in results)


def warn_timed_out(count: int) -> None:
    """The warning every benchmark built on kick trials prints when `count` of them timed out."""
    if count:
        print(f"warning: {count} trials ended at the timeout (configs/kick_bench.yaml "
              f"trial.timeout_s), their balls perhaps still rolling")


def kick_contact(touches: list[tuple[int, float, set[int]]], decided_s: float | None,
                 request_s: float | None, kicking_links: set[int] | None
                 ) -> tuple[float | None, int]:
    """(seconds from the kick's decision at `decided_s` to the kick's first touch of the ball;
    how many touches came before the kick played was asked for at `request_s`).

    `touches` holds, for each cycle in which the robot touched the ball, the cycle's index,
    the world time (s) of its first touch and the robot's links that touched; touches in
    consecutive cycles are one. The kick's touch is the first one that begins after the
    request (a touch's physics steps follow the cycle that asked) with a link of the kicking
    leg (`kicking_links`; None: any link). A walk to a ball spot may brush the ball before
    the kick (its first swing foot, lifting, moves 1.5 cm forward: 3 of bench kick's 74
    walked kicks on seed 0): that is not the kick's contact, nor a ball rolling into the
    support leg."""
    if decided_s is None or request_s is None:
        return None, 0
    episodes: list[list[tuple[int, float, set[int]]]] = []
    for touch in touches:
        if episodes and touch[0] == episodes[-1][-1][0] + 1:
            episodes[-1].append(touch)
        else:
            episodes.append([touch])
    before = sum(1 for episode in episodes if episode[0][1] <= request_s)
    for episode in episodes:
        if episode[0][1] <= request_s:
            continue
        for _, time_s, links in episode:
            if kicking_links is None or links & kicking_links:
                return time_s - decided_s, before
    return None, before


KICKING_LEG_LINKS = {  # the URDF's links of each leg, hip to sole (sim/nao_urdf.py)
    "left": ("LPelvis", "LHip", "LThigh", "LTibia", "LAnklePitch", "l_ankle", "l_sole"),
    "right": ("RPelvis", "RHip", "RThigh", "RTibia", "RAnklePitch", "r_ankle", "r_sole")}


def leg_links(robot, foot: str | None) -> set[int] | None:
    """PyBullet link indices of the `foot` side's leg, hip to sole (None for no foot)."""
    if foot not in KICKING_LEG_LINKS:
        return None
    return {robot.link_index[name] for name in KICKING_LEG_LINKS[foot]}


def _estimate_error(agent, robot, world) -> float | None:
    """Distance (m) between the agent's ball estimate and the true ball when it decided."""
    if not agent.world.ball.known:
        return None
    pelvis = robot.link_pose("pelvis")
    heading = math.atan2(pelvis.rotation[1, 0], pelvis.rotation[0, 0])
    c, s = math.cos(heading), math.sin(heading)
    offset = world.ball_position()[:2] - pelvis.position[:2]
    truth = np.array([c * offset[0] + s * offset[1], -s * offset[0] + c * offset[1]])
    return round(float(np.linalg.norm(truth - agent.world.ball.position[:2])), 4)


def _sole_poses(time_s: float, robot) -> tuple[float, np.ndarray, np.ndarray]:
    """(time s, left sole (x, y m, yaw rad), right sole) in the world frame: ground truth."""
    def planar(link):
        pose = robot.link_pose(link)
        return np.array([pose.position[0], pose.position[1],
                         math.atan2(pose.rotation[1, 0], pose.rotation[0, 0])])
    return time_s, planar("l_sole"), planar("r_sole")


def _support_slip(soles: list, log) -> dict:
    """How far the support sole slid (mm) and turned (deg) on the ground from the Lean's start
    to the Kick phase's end: the plan assumes it stays put (its frame S is the support sole
    at the kick's start), and a sole that spins under a fast swing moves the ball in S by the
    turn times the ball's distance from it. None for a kick that did not get that far."""
    starts = {}
    for time_s, name in log.phases:  # the last kick's phases (a refused kick has none)
        starts[name] = time_s
    none = {"support_slip_mm": None, "support_slip_deg": None}
    if log.plan is None or "Lean" not in starts or "Return" not in starts or not soles:
        return none
    side = 1 if log.plan.support == "left" else 2
    times = np.array([row[0] for row in soles])
    at = lambda t: soles[int(np.clip(np.searchsorted(times, t), 0, len(soles) - 1))][side]
    before, after = at(starts["Lean"]), at(starts["Return"])
    turn = math.degrees(wrap(float(after[2] - before[2])))
    return {"support_slip_mm": round(1000.0 * float(np.hypot(*(after[:2] - before[:2]))), 1),
            "support_slip_deg": round(turn, 2)}


def _trace_row(world, robot) -> dict:
    """Ground truth of one cycle: each sole's pose in the other sole's frame (4x4), the ball
    (world, and in the left sole's frame),
    the torso's tilt and z axis, the CoM (world, m), the joint angles and their targets (rad)."""
    left, right = robot.link_pose("l_sole"), robot.link_pose("r_sole")
    torso = robot.torso_pose().rotation

    def relative(a, b):
        m = np.eye(4)
        m[:3, :3] = a.rotation.T @ b.rotation
        m[:3, 3] = a.to_local(b.position)
        return m.tolist()

    return {"t": world.time_s, "ball": world.ball_position().tolist(),
            "ball_in_left_sole": left.to_local(world.ball_position()).tolist(),
            "right_in_left": relative(left, right), "left_in_right": relative(right, left),
            "tilt_deg": math.degrees(robot.torso_tilt()),
            "torso_yaw_deg": math.degrees(math.atan2(torso[1, 0], torso[0, 0])),
            "torso_z_axis": torso[:, 2].tolist(),
            "com": robot.centre_of_mass().tolist(),
            "joints": robot.joint_state()[0].tolist(), "targets": robot.joint_targets.tolist()}


def _decision(trial: KickTrial, config, settings: TrialSpec):
    """The kick experiment's decision for the trial's kicker."""
    common = (trial.direction_deg, trial.distance_m, trial.foot, settings.settle_s,
              settings.max_ball_sigma_m)
    if trial.kicker == "omni":
        return KickOnce(*common, reposition=config.kick_spec().reposition if trial.reposition
                        else None)
    if trial.kicker == "keyframe":
        return KeyframeKickOnce(*common, spec=config.keyframe_kick_spec())
    raise ValueError(f"kicker must be 'omni' or 'keyframe', got {trial.kicker!r}")


def _omni_outcome(kick, decision: KickOnce) -> dict:
    """The omnidirectional kick's own account: foot, why not kicked, plan and stability."""
    plan = kick.log.plan
    return {"foot": None if plan is None else plan.kick, "refused": kick.log.refused,
            "reason": kick.log.refused or kick.log.aborted,
            "foot_orientation_deg": None if plan is None else round(math.degrees(plan.foot_orientation)),
            "replans": kick.log.replans,
            "hip_yaw_pitch_held_cycles": kick.log.hip_yaw_pitch_held,
            "min_stability_margin_m": (round(min(m for _, m in kick.log.margins), 4)
                                       if kick.log.margins else None),
            "reposition": reposition_summary(decision),
            "plan": None if plan is None else _plan_facts(plan)}


def _plan_facts(plan) -> dict:
    """What the planner chose beyond the foot and its face: Table 1's lengths and Kick
    duration as planned (a curve shortened to fit, a phase slowed for the joints), where on
    its face the foot strikes, the Raise's carry time, and the planner's notes."""
    t1 = plan.table1
    return {"a_m": round(t1.a, 4), "b_m": round(t1.b, 4), "kick_duration_s": round(t1.duration_s, 4),
            "strike_shift_m": round(t1.strike_shift_m, 4), "raise_s": round(plan.raise_s, 4),
            "contact_after_s": round(plan.contact_time_s(), 4), "notes": list(plan.notes)}


def _keyframe_outcome(decision: KeyframeKickOnce) -> dict:
    """The keyframe kick's account: foot, why not kicked, the preparation's walks."""
    return {"foot": decision.kick_foot, "refused": decision.given_up, "reason": decision.given_up,
            "preparation": preparation_summary(decision)}


def _result(trial, outcome, rest, moved, contact_time, fell, kicked_at, min_distance) -> dict:
    distance = float(np.linalg.norm(moved))
    kicked = outcome["refused"] is None and kicked_at is not None and contact_time is not None
    direction = math.degrees(math.atan2(moved[1], moved[0])) if distance > min_distance else None
    error = None if direction is None else math.degrees(wrap(math.radians(direction - trial.direction_deg)))
    result = {
        "kicker": trial.kicker,
        "ball_start_m": list(trial.ball_xy), "direction_deg": trial.direction_deg,
        "distance_request_m": trial.distance_m, "foot": outcome["foot"], "kicked": bool(kicked),
        "reason": outcome["reason"],
        "ball_rest_m": [round(float(v), 4) for v in rest],
        "resulting_direction_deg": None if direction is None else round(direction, 3),
        "error_deg": None if error is None else round(error, 3),
        "distance_m": round(distance, 4), "fell": bool(fell),
        "contact_time_s": None if contact_time is None else round(contact_time, 3),
        "seed": trial.seed,
    }
    result.update({k: v for k, v in outcome.items() if k not in result and k != "refused"})
    return result
