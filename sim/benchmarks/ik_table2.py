"""The paper's Table 2 in the simulator: the right foot commanded to five targets.

The torso is held in place (a fixed constraint 0.6 m above the ground, so that neither foot
touches it): this is the only experiment of the project with outside help, as in the paper's
module test. Each target is an ankle position in the pelvis frame; it is commanded with the
sole parallel to the ground when that pose is reachable, and otherwise in the IK's
position-first mode (position exact, orientation as close as the joint limits allow). The left
leg holds the stand posture; both legs share HipYawPitch, the right (kicking) leg has priority.
Each of the 10 trials starts the leg from a different random posture and reads the reached
ankle position from the simulator's ground truth after it settles.
"""
from __future__ import annotations

import numpy as np
import pybullet as pb

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.motion.leg_ik import LegIK, pose12_from_xyz_rpy
from configs import CONFIG_DIR, load, preset_path
from configs.schema import FieldSpec, SimSpec, StandSpec
from sim.benchmarks.paper import table2_rows as paper_rows
from sim.nao_urdf import load_body
from sim.world import SimWorld

TORSO_HEIGHT_M = 0.6
PELVIS_IN_TORSO_M = np.array([0.0, 0.0, -0.085])
TRIALS = 10
SETTLE_S = 1.5
AVERAGE_OVER_S = 0.2
START_JITTER_RAD = 0.15

LEFT_LEG = [n for n in JOINT_NAMES if n.startswith("L") and ("Hip" in n or "Knee" in n or "Ankle" in n)]
RIGHT_LEG = [n for n in JOINT_NAMES if n.startswith("R") and ("Hip" in n or "Knee" in n or "Ankle" in n)]


def _held_robot(world: SimWorld, stand: np.ndarray):
    robot = world.add_robot("blue", 1, (0.0, 0.0), 0.0, stand)
    pose = robot.torso_pose()
    com = pose.position + np.array([0.0, 0.0, TORSO_HEIGHT_M - pose.position[2]])
    robot._reset_torso(com, (0, 0, 0, 1))  # sim-internal: lift the torso, then hold it
    held = robot.torso_pose()
    inertial = pb.getDynamicsInfo(robot.id, -1, physicsClientId=world.client)
    pb.createConstraint(robot.id, -1, -1, -1, pb.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                        (held.position + held.rotation @ np.array(inertial[3])).tolist(),
                        childFrameOrientation=pb.getQuaternionFromEuler((0, 0, 0)),
                        physicsClientId=world.client)
    return robot


def _targets_for(ik: LegIK, stand: np.ndarray, target_m: np.ndarray):
    """Joint targets (24,) for the right ankle at `target_m`, the left leg at its stand pose."""
    left_pose = ik.forward("left", [stand[JOINT_INDEX[n]] for n in LEFT_LEG])
    solution = ik.solve_legs(left_pose, pose12_from_xyz_rpy(*target_m), priority="right",
                             mode="position-first")
    targets = stand.copy()
    for name, angle in zip(LEFT_LEG + RIGHT_LEG, solution.angles):
        targets[JOINT_INDEX[name]] = angle
    return targets, solution


def table2_rows(seed: int = 0) -> list[dict]:
    """Measured rows of Table 2 with the paper's rows beside them (all in mm)."""
    sim = load(SimSpec, CONFIG_DIR / "sim.yaml")
    stand_spec = load(StandSpec, CONFIG_DIR / "stand.yaml")
    field = load(FieldSpec, preset_path("field", "spl"))
    stand = stand_spec.posture_rad
    ik, rng = LegIK(), np.random.default_rng(seed)
    rows = []
    for paper in paper_rows():
        target_m = np.array(paper["target_mm"], dtype=float) / 1000.0
        targets, solution = _targets_for(ik, stand, target_m)
        reached = [_one_trial(sim, field, stand, targets, rng) for _ in range(TRIALS)]
        reached_mm = 1000.0 * np.array(reached)
        mean = reached_mm.mean(axis=0)
        rows.append({
            "target_mm": paper["target_mm"],
            "commanded_orientation": ("sole flat" if solution.right.orientation_error_rad < 1e-6
                                      else "position-first (sole as flat as the limits allow)"),
            "reachable": bool(solution.right.position_reachable),
            "ik_position_error_mm": round(1000.0 * solution.right.position_error_m, 3),
            "mean_mm": np.round(mean, 2).tolist(),
            "std_mm": np.round(reached_mm.std(axis=0), 2).tolist(),
            "error_mm": np.round(mean - np.array(paper["target_mm"]), 2).tolist(),
            "paper_mean_mm": paper["mean_mm"], "paper_std_mm": paper["std_mm"],
            "paper_error_mm": paper["error_mm"],
        })
    return rows


def _one_trial(sim: SimSpec, field: FieldSpec, stand: np.ndarray, targets: np.ndarray,
               rng: np.random.Generator) -> np.ndarray:
    world = SimWorld(field, sim, load_body(), seed=int(rng.integers(2 ** 31)))
    try:
        start = stand.copy()
        for name in RIGHT_LEG:
            start[JOINT_INDEX[name]] += rng.uniform(-START_JITTER_RAD, START_JITTER_RAD)
        robot = _held_robot(world, np.clip(start, robot_lower(), robot_upper()))
        robot.command(targets)
        samples = []
        cycles = int(round(SETTLE_S / sim.physics.cycle_s))
        average_cycles = int(round(AVERAGE_OVER_S / sim.physics.cycle_s))
        for k in range(cycles):
            world.step_cycle()
            if k >= cycles - average_cycles:
                torso = robot.torso_pose()
                ankle = robot.link_pose("r_ankle").position
                samples.append(torso.to_local(ankle) - PELVIS_IN_TORSO_M)
        return np.mean(samples, axis=0)
    finally:
        world.close()


def robot_lower() -> np.ndarray:
    from behaviors.motion.robot_model import RobotModel

    return RobotModel().lower


def robot_upper() -> np.ndarray:
    from behaviors.motion.robot_model import RobotModel

    return RobotModel().upper
