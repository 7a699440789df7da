"""`ik`: solve the leg inverse kinematics for one ankle target and print the joint angles.

    python run_agent.py ik --leg right --target 0,-55,-150
    python run_agent.py ik --leg left --target 180,50,-50 --mode position-first --json out.json

The target is the ankle frame (the ankle-roll link) in the pelvis frame (origin midway between the
hip joint centres, x forward, y left, z up): X,Y,Z in millimetres, optionally ROLL,PITCH,YAW in
degrees with R = Rz(yaw) Ry(pitch) Rx(roll); the default orientation is the identity: the sole
parallel to the pelvis frame's xy plane (the ground when the torso is upright). A pose the leg cannot reach within its joint limits prints the nearest
solution (see --mode), a 'not reachable' line on stderr, and exits with status 3; a malformed
target exits with status 2.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from behaviors.motion.leg_ik import LEGS, MODES, LegSolution, pose12_from_xyz_rpy, rpy_from_pose12
from behaviors.motion.leg_ik import default_solver
from sim.commands import parse_floats
from sim.commands.common import write_json

UNREACHABLE_EXIT_STATUS = 3


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "ik", help="leg inverse kinematics for one ankle target (mm, deg, pelvis frame)",
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--leg", required=True, choices=LEGS, help="which leg")
    parser.add_argument("--target", required=True, metavar="X,Y,Z[,ROLL,PITCH,YAW]",
                        help="ankle position in mm and optional roll, pitch, yaw in degrees")
    parser.add_argument("--mode", choices=MODES, default="full",
                        help="full: nearest whole pose (default); position-first: exact position "
                             "when reachable, then the best orientation")
    parser.add_argument("--json", type=Path, metavar="FILE", help="write the result as JSON")
    return parser


def parse_target(text: str) -> tuple[list[float], list[float]]:
    """(position mm, rpy deg) from 'X,Y,Z[,ROLL,PITCH,YAW]'; CommandError (code 2) when
    malformed or not finite."""
    values = parse_floats(text, "--target", (3, 6))
    return values[:3], (values[3:] or [0.0, 0.0, 0.0])


def run(args: argparse.Namespace) -> int:
    position_mm, rpy_deg = parse_target(args.target)
    target = pose12_from_xyz_rpy(*(v / 1000.0 for v in position_mm),
                                 *(math.radians(v) for v in rpy_deg))
    solution = default_solver().solve(args.leg, target, args.mode)
    result = describe(args.leg, args.mode, position_mm, rpy_deg, solution)
    print_result(result)
    write_json(args.json, result)
    if not solution.reachable:
        print(f"ik: target not reachable by the {args.leg} leg within its joint limits: the nearest "
              f"solution is {result['error_mm']:.3f} mm and {result['orientation_error_deg']:.3f} "
              f"deg from it{' (position reached)' if solution.position_reachable else ''}",
              file=sys.stderr)
        return UNREACHABLE_EXIT_STATUS
    return 0


def describe(leg: str, mode: str, position_mm, rpy_deg, solution: LegSolution) -> dict:
    """The JSON-ready result: units in every key (mm, deg)."""
    reached = solution.reached
    return {
        "leg": leg,
        "mode": mode,
        "target_mm": list(position_mm),
        "target_rpy_deg": list(rpy_deg),
        "joints_deg": {name: math.degrees(a) for name, a in solution.joint_angles().items()},
        "reachable": bool(solution.reachable),
        "position_reachable": bool(solution.position_reachable),
        "reached_mm": [reached[3] * 1000.0, reached[7] * 1000.0, reached[11] * 1000.0],
        "reached_rpy_deg": [math.degrees(a) for a in rpy_from_pose12(reached)],
        "error_mm": solution.position_error_m * 1000.0,
        "orientation_error_deg": math.degrees(solution.orientation_error_rad),
    }


def print_result(result: dict) -> None:
    print(f"ik {result['leg']} leg, mode {result['mode']}: ankle frame in the pelvis frame")
    print(f"  target   {_xyz(result['target_mm'])} mm   rpy {_xyz(result['target_rpy_deg'])} deg")
    print(f"  reached  {_xyz(result['reached_mm'])} mm   rpy {_xyz(result['reached_rpy_deg'])} deg")
    print(f"  {'joint':<16}{'angle (deg)':>12}")
    for name, angle in result["joints_deg"].items():
        print(f"  {name:<16}{_tidy(angle):>12.3f}")
    print(f"  reachable: {'yes' if result['reachable'] else 'no'}   "
          f"residual {result['error_mm']:.6f} mm, {result['orientation_error_deg']:.6f} deg")


def _xyz(values) -> str:
    return "(" + ", ".join(f"{_tidy(v):9.3f}" for v in values) + ")"


def _tidy(value: float) -> float:
    """Value with rounding noise that would print as -0.000 made 0."""
    return 0.0 if abs(value) < 5e-7 else value
