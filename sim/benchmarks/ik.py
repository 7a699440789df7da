"""`bench ik`: exactness and speed of the analytic leg IK, and the paper's Table 2.

1. Exactness: random reachable ankle poses (Pinocchio FK of random joint angles within limits),
   analytic IK, then Pinocchio FK of the result: the largest position and orientation errors.
2. Speed: median microseconds per leg solve, side by side with a numerical IK (damped least
   squares on Pinocchio's frame Jacobian of the same NAO model) on a subset of the same targets.
3. Table 2 of the paper (IK targets tracked by the foot in the simulator): rows from
   `sim.benchmarks.ik_table2.table2_rows(seed)` when that module exists.
"""
from __future__ import annotations

import argparse
import importlib
import math
import time

import numpy as np
import pinocchio as pin

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.motion.leg_ik import LEG_JOINTS, LEGS, LegIK
from behaviors.motion.robot_model import RobotModel
from sim.commands.common import add_common, positive_int, write_json

ANKLE_FRAMES = {"left": "l_ankle", "right": "r_ankle"}
NEUTRAL_LEG = (0.0, 0.0, -0.4, 0.8, -0.4, 0.0)  # knees bent: the numerical IK's warm start
TABLE2_MODULE = "sim.benchmarks.ik_table2"
GOALS = {"max_position_error_m": 1e-6, "max_orientation_error_rad": 1e-6,
         "median_solve_us": 20.0, "speedup": 20.0}


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("ik", help="analytic leg IK: exactness, speed, Table 2",
                                   description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--samples", type=positive_int, default=10_000,
                        help="random reachable poses per leg (default 10000)")
    parser.add_argument("--numerical-samples", type=positive_int, default=500,
                        help="targets per leg for the numerical IK (default 500)")
    add_common(parser, gui=False)
    return parser


# ----------------------------------------------------------------------------------------------
# Targets and the Pinocchio reference


class PinocchioLegs:
    """Pinocchio FK of the ankle frames relative to the pelvis frame (the IK's frames)."""

    def __init__(self, model: RobotModel | None = None) -> None:
        self.robot = model or RobotModel()

    def ankle_in_pelvis(self, leg: str, leg_angles) -> pin.SE3:
        q = np.zeros(len(JOINT_NAMES))
        prefix = "L" if leg == "left" else "R"
        for name, angle in zip(_leg_joint_names(prefix), leg_angles):
            q[JOINT_INDEX[name]] = angle
        self.robot.forward(q)
        return self.robot.frame_pose("pelvis").actInv(self.robot.frame_pose(ANKLE_FRAMES[leg]))


def _leg_joint_names(prefix: str) -> list[str]:
    return [prefix + n for n in LEG_JOINTS]


def random_leg_angles(ik: LegIK, leg: str, count: int, rng: np.random.Generator) -> np.ndarray:
    """(count, 6) joint angles drawn uniformly within the leg's limits (rad)."""
    g = ik.geometry[leg]
    return rng.uniform(g.lower, g.upper, size=(count, 6))


def pose12(pose: pin.SE3) -> tuple[float, ...]:
    return tuple(pose.homogeneous[:3].ravel().tolist())


# ----------------------------------------------------------------------------------------------
# The numerical competitor


class NumericalLegIK:
    """Damped least squares IK of one leg on Pinocchio (RobotModel): the ankle frame in the
    pelvis frame, the torso fixed at the origin.

    Each iteration: forward kinematics, error e = log6(current^-1 target) in the ankle frame,
    J = -Jlog6 . (pin.computeFrameJacobian, LOCAL, the leg's six columns), step
    dq = -J^T (J J^T + damping I)^-1 e (a full Gauss-Newton step), clipped to the joint limits.
    Warm start from a neutral knees-bent pose; stop at |e| < tolerance or max_iterations."""

    def __init__(self, leg: str, robot: RobotModel | None = None, damping: float = 1e-10,
                 tolerance: float = 1e-6, max_iterations: int = 100) -> None:
        self.robot = robot or RobotModel()
        model = self.robot.model
        self.model, self.data = model, model.createData()
        prefix = "L" if leg == "left" else "R"
        joints = [model.joints[model.getJointId(n)] for n in _leg_joint_names(prefix)]
        self.q_index = [j.idx_q for j in joints]
        self.v_index = [j.idx_v for j in joints]
        self.lower = model.lowerPositionLimit[self.q_index]
        self.upper = model.upperPositionLimit[self.q_index]
        self.frame = self.robot.frame_id(ANKLE_FRAMES[leg])
        self.damping, self.tolerance, self.max_iterations = damping, tolerance, max_iterations
        self.q_start = pin.neutral(model)
        self.q_start[self.q_index] = NEUTRAL_LEG
        pin.framesForwardKinematics(model, self.data, self.q_start)
        self.pelvis_pose = pin.SE3(self.data.oMf[self.robot.frame_id("pelvis")])

    def solve(self, target_in_pelvis: pin.SE3) -> tuple[np.ndarray, int, bool]:
        """(leg angles in LEG_JOINTS order, iterations, converged)."""
        model, data, frame, index = self.model, self.data, self.frame, self.q_index
        goal = self.pelvis_pose * target_in_pelvis
        q = self.q_start.copy()
        eye = np.eye(6)
        for iteration in range(1, self.max_iterations + 1):
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacement(model, data, frame)
            error_pose = data.oMf[frame].actInv(goal)
            error = pin.log6(error_pose).vector
            if np.linalg.norm(error) < self.tolerance:
                return q[index], iteration, True
            jac = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL)[:, self.v_index]
            jac = -pin.Jlog6(error_pose.inverse()) @ jac
            dq = -jac.T @ np.linalg.solve(jac @ jac.T + self.damping * eye, error)
            q[index] = np.clip(q[index] + dq, self.lower, self.upper)
        return q[index], self.max_iterations, False

    def ankle_in_pelvis(self, leg_angles) -> pin.SE3:
        q = self.q_start.copy()
        q[self.q_index] = leg_angles
        pin.framesForwardKinematics(self.model, self.data, q)
        return self.pelvis_pose.actInv(self.data.oMf[self.frame])


# ----------------------------------------------------------------------------------------------
# Parts 1 and 2


def measure_ik(seed: int = 0, samples: int = 10_000, numerical_samples: int = 500) -> dict:
    """Exactness and speed of the analytic IK on `samples` random reachable poses per leg, and
    the numerical IK on the first `numerical_samples` of them. Returns a JSON-ready dict."""
    rng = np.random.default_rng(seed)
    ik, reference = LegIK(), PinocchioLegs()
    per_leg, all_times, all_numerical = {}, [], []
    for leg in LEGS:
        angles = random_leg_angles(ik, leg, samples, rng)
        targets = [reference.ankle_in_pelvis(leg, a) for a in angles]
        exact = _exactness(ik, reference, leg, targets)
        times = _analytic_times_us(ik, leg, [pose12(t) for t in targets])
        numerical = _numerical(leg, reference.robot, targets[:numerical_samples])
        all_times += times
        all_numerical += numerical["times_us"]
        per_leg[leg] = {**exact, "median_solve_us": float(np.median(times)),
                        "numerical_median_solve_us": float(np.median(numerical["times_us"])),
                        "numerical_converged_fraction": numerical["converged_fraction"],
                        "numerical_median_iterations": numerical["median_iterations"],
                        "numerical_max_position_error_m": numerical["max_position_error_m"]}
    median, numerical_median = float(np.median(all_times)), float(np.median(all_numerical))
    summary = {
        "samples_per_leg": samples,
        "numerical_samples_per_leg": min(numerical_samples, samples),
        "max_position_error_m": max(v["max_position_error_m"] for v in per_leg.values()),
        "max_orientation_error_rad": max(v["max_orientation_error_rad"] for v in per_leg.values()),
        "unreachable_count": sum(v["unreachable_count"] for v in per_leg.values()),
        "median_solve_us": median,
        "numerical_median_solve_us": numerical_median,
        "speedup": numerical_median / median,
        "numerical_converged_fraction": float(np.mean(
            [v["numerical_converged_fraction"] for v in per_leg.values()])),
    }
    summary["goals"] = GOALS
    summary["goals_met"] = {
        "max_position_error_m": summary["max_position_error_m"] <= GOALS["max_position_error_m"],
        "max_orientation_error_rad": (summary["max_orientation_error_rad"]
                                      <= GOALS["max_orientation_error_rad"]),
        "median_solve_us": median <= GOALS["median_solve_us"],
        "speedup": summary["speedup"] >= GOALS["speedup"],
    }
    return {"summary": summary, "legs": per_leg}


def _exactness(ik: LegIK, reference: PinocchioLegs, leg: str, targets) -> dict:
    worst_position, worst_orientation, unreachable = 0.0, 0.0, 0
    for target in targets:
        solution = ik.solve(leg, pose12(target))
        unreachable += not solution.reachable
        reached = reference.ankle_in_pelvis(leg, solution.angles)
        worst_position = max(worst_position, float(np.linalg.norm(reached.translation
                                                                  - target.translation)))
        worst_orientation = max(worst_orientation, float(np.linalg.norm(
            pin.log3(target.rotation.T @ reached.rotation))))
    return {"max_position_error_m": worst_position, "max_orientation_error_rad": worst_orientation,
            "unreachable_count": unreachable}


def _analytic_times_us(ik: LegIK, leg: str, targets) -> list[float]:
    solve, clock = ik.solve, time.perf_counter_ns
    for target in targets[:200]:  # warm up
        solve(leg, target)
    times = []
    for target in targets:
        start = clock()
        solve(leg, target)
        times.append((clock() - start) * 1e-3)
    return times


def _numerical(leg: str, robot: RobotModel, targets) -> dict:
    solver = NumericalLegIK(leg, robot)
    times, iterations, converged, worst = [], [], 0, 0.0
    for target in targets:
        start = time.perf_counter_ns()
        angles, count, ok = solver.solve(target)
        times.append((time.perf_counter_ns() - start) * 1e-3)
        iterations.append(count)
        converged += ok
        if ok:
            reached = solver.ankle_in_pelvis(angles)
            worst = max(worst, float(np.linalg.norm(reached.translation - target.translation)))
    return {"times_us": times, "converged_fraction": converged / len(targets),
            "median_iterations": float(np.median(iterations)), "max_position_error_m": worst}


# ----------------------------------------------------------------------------------------------
# Part 3 hook and the command


def table2_rows(seed: int) -> list[dict] | None:
    """Rows of the paper's Table 2 measured in the simulator, from `sim.benchmarks.ik_table2`,
    or None when that module does not exist yet."""
    try:
        module = importlib.import_module(TABLE2_MODULE)
    except ModuleNotFoundError as exc:
        if exc.name == TABLE2_MODULE:
            return None
        raise
    return module.table2_rows(seed)


def run(args: argparse.Namespace) -> int:
    start = time.perf_counter()
    result = measure_ik(args.seed, args.samples, args.numerical_samples)
    summary = result["summary"]
    print_summary(result, time.perf_counter() - start)
    rows = table2_rows(args.seed)
    if rows is None:
        print(f"part 3 (Table 2 in the simulator): skipped, {TABLE2_MODULE} does not exist yet")
    else:
        summary["table2"] = rows
        print_table2(rows)
    write_json(args.json, {"benchmark": "ik", "seed": args.seed, "summary": summary,
                           "legs": result["legs"]})
    return 0


def print_summary(result: dict, elapsed_s: float) -> None:
    s = result["summary"]
    print(f"bench ik: {s['samples_per_leg']} random reachable poses per leg "
          f"(Pinocchio FK of random joint angles within limits), {elapsed_s:.1f} s")
    print(f"  {'':<34}{'measured':>14}{'goal':>12}")
    rows = [("max position error (m)", s["max_position_error_m"], "<= 1e-06"),
            ("max orientation error (rad)", s["max_orientation_error_rad"], "<= 1e-06"),
            ("unreachable (should be 0)", s["unreachable_count"], "0"),
            ("median analytic solve (us)", s["median_solve_us"], "<= 20"),
            ("median numerical DLS solve (us)", s["numerical_median_solve_us"], ""),
            ("speedup (numerical / analytic)", s["speedup"], ">= 20")]
    for label, value, goal in rows:
        text = f"{value:.3g}" if isinstance(value, float) else str(value)
        print(f"  {label:<34}{text:>14}{goal:>12}")
    print(f"  numerical DLS: {s['numerical_samples_per_leg']} targets per leg, converged "
          f"{100 * s['numerical_converged_fraction']:.1f}% (tolerance 1e-6, <= 100 iterations)")


def print_table2(rows: list[dict]) -> None:
    print("part 3: the paper's Table 2 in the simulator, the torso HELD IN PLACE by a fixed "
          "constraint 0.6 m up (the only experiment with outside help), 10 trials per target "
          "from random leg postures; reached ankle positions from the simulator's ground truth")
    if not rows:
        print("  (no rows)")
        return
    keys = list(rows[0].keys())
    cells = [[_cell(row.get(k)) for k in keys] for row in rows]
    widths = [max(len(k), *(len(c[i]) for c in cells)) for i, k in enumerate(keys)]
    print("  " + "  ".join(k.ljust(w) for k, w in zip(keys, widths)))
    for c in cells:
        print("  " + "  ".join(v.ljust(w) for v, w in zip(c, widths)))


def _cell(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}" if math.isfinite(value) else str(value)
    if isinstance(value, (list, tuple)):
        return "(" + ", ".join(_cell(v) for v in value) + ")"
    return str(value)
