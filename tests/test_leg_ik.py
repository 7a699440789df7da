"""Tests of the analytic leg IK (behaviors/motion/leg_ik.py), its `ik` command and `bench ik`."""
from __future__ import annotations

import argparse
import json
import math

import numpy as np
import pinocchio as pin
import pytest

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.motion import leg_ik
from behaviors.motion.leg_ik import LEFT, LEGS, RIGHT, LegIK, forward_batch, pose12_from_xyz_rpy
from behaviors.motion.robot_model import RobotModel

ANKLE_FRAMES = {LEFT: "l_ankle", RIGHT: "r_ankle"}
MIRROR = np.diag([1.0, -1.0, 1.0])
ANGLE_SIGNS_LEFT_TO_RIGHT = np.array([1.0, -1.0, 1.0, 1.0, 1.0, -1.0])


@pytest.fixture(scope="module")
def ik() -> LegIK:
    return LegIK()


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return RobotModel()


def limits(ik: LegIK, leg: str) -> tuple[np.ndarray, np.ndarray]:
    g = ik.geometry[leg]
    return np.array(g.lower), np.array(g.upper)


def random_angles(ik: LegIK, leg: str, rng, count: int) -> np.ndarray:
    lower, upper = limits(ik, leg)
    return rng.uniform(lower, upper, size=(count, 6))


def pinocchio_ankle_in_pelvis(robot: RobotModel, leg: str, angles) -> np.ndarray:
    """4x4 ankle pose in the pelvis frame by Pinocchio on the URDF (the independent reference)."""
    q = np.zeros(len(JOINT_NAMES))
    prefix = "L" if leg == LEFT else "R"
    for name, angle in zip(leg_ik.LEG_JOINTS, angles):
        q[JOINT_INDEX[prefix + name]] = angle
    robot.forward(q)
    return robot.frame_pose("pelvis").actInv(robot.frame_pose(ANKLE_FRAMES[leg])).homogeneous


def as_pose12(matrix: np.ndarray) -> tuple[float, ...]:
    return tuple(np.asarray(matrix)[:3].ravel().tolist())


def pose_errors(target: np.ndarray, reached: np.ndarray) -> tuple[float, float]:
    """(position m, geodesic angle rad) between two 4x4 poses."""
    position = float(np.linalg.norm(reached[:3, 3] - target[:3, 3]))
    angle = float(np.linalg.norm(pin.log3(target[:3, :3].T @ reached[:3, :3])))
    return position, angle


def assert_within_limits(ik: LegIK, leg: str, angles) -> None:
    lower, upper = limits(ik, leg)
    a = np.asarray(angles)
    assert a.shape == (6,) and np.all(np.isfinite(a)), a
    assert np.all(a >= lower) and np.all(a <= upper), (a, lower, upper)


def random_rotation(rng) -> np.ndarray:
    return pin.exp3(rng.normal(size=3) * rng.uniform(0, math.pi) / math.sqrt(3))


# ----------------------------------------------------------------------------------------------
# Forward kinematics


@pytest.mark.parametrize("leg", LEGS)
def test_forward_kinematics_matches_pinocchio(ik, robot, leg):
    rng = np.random.default_rng(1)
    for angles in random_angles(ik, leg, rng, 300):
        mine = leg_ik.matrix_from_pose12(ik.forward(leg, tuple(angles)))
        assert np.abs(mine - pinocchio_ankle_in_pelvis(robot, leg, angles)).max() < 1e-9


@pytest.mark.parametrize("leg", LEGS)
def test_batch_forward_kinematics_matches_scalar(ik, leg):
    angles = random_angles(ik, leg, np.random.default_rng(2), 50)
    rotations, positions = forward_batch(ik.geometry[leg], angles)
    for a, r, p in zip(angles, rotations, positions):
        pose = np.array(ik.forward(leg, tuple(a))).reshape(3, 4)
        assert np.abs(pose[:, :3] - r).max() < 1e-12 and np.abs(pose[:, 3] - p).max() < 1e-12


def test_zero_angles_hang_the_legs_straight_down(ik):
    for leg, y in ((LEFT, 0.05), (RIGHT, -0.05)):
        pose = leg_ik.matrix_from_pose12(ik.forward(leg, (0.0,) * 6))
        assert np.allclose(pose[:3, :3], np.eye(3), atol=1e-15)
        assert np.allclose(pose[:3, 3], (0.0, y, -0.2029), atol=1e-12)


# ----------------------------------------------------------------------------------------------
# Round trips


@pytest.mark.parametrize("leg", LEGS)
def test_round_trip_on_random_reachable_poses(ik, robot, leg):
    """Pinocchio FK of random angles within limits -> IK -> Pinocchio FK: 1e-6 m / 1e-6 rad."""
    rng = np.random.default_rng(3)
    for angles in random_angles(ik, leg, rng, 1500):
        target = pinocchio_ankle_in_pelvis(robot, leg, angles)
        solution = ik.solve(leg, as_pose12(target))
        assert solution.reachable, (angles, solution)
        assert_within_limits(ik, leg, solution.angles)
        reached = pinocchio_ankle_in_pelvis(robot, leg, solution.angles)
        position, angle = pose_errors(target, reached)
        assert position < 1e-6 and angle < 1e-6
        assert solution.position_error_m < 1e-9 and solution.orientation_error_rad < 1e-9


@pytest.mark.parametrize("leg", LEGS)
def test_round_trip_at_joint_limits_and_hyperextended_knee(ik, leg):
    """Corners of the joint box, and the knee's small negative (hyper-extended) range."""
    rng = np.random.default_rng(4)
    lower, upper = limits(ik, leg)
    corners = np.where(rng.random((300, 6)) < 0.5, lower, upper)
    knee_back = random_angles(ik, leg, rng, 300)
    knee_back[:, 3] = rng.uniform(lower[3], 0.0, 300)
    for angles in np.vstack([corners, knee_back]):
        target = ik.forward(leg, tuple(angles))
        solution = ik.solve(leg, target)
        assert_within_limits(ik, leg, solution.angles)
        assert solution.reachable, (angles, solution)


def test_numpy_convenience_wrappers(ik):
    angles = np.array([0.1, 0.2, -0.5, 0.9, -0.3, -0.1])
    matrix = leg_ik.forward_leg(LEFT, angles)
    assert matrix.shape == (4, 4)
    by_matrix = leg_ik.solve_leg(LEFT, matrix)
    by_parts = leg_ik.solve_leg(LEFT, matrix[:3, 3], rotation=matrix[:3, :3])
    by_twelve = leg_ik.solve_leg(LEFT, matrix[:3].ravel())
    for solution in (by_matrix, by_parts, by_twelve):
        assert solution.reachable
        np.testing.assert_allclose(solution.angles, angles, atol=1e-9)
    assert set(by_matrix.joint_angles()) == {"L" + n for n in leg_ik.LEG_JOINTS}
    flat = leg_ik.solve_leg(RIGHT, (0.0, -0.055, -0.15))  # position only: sole flat
    assert flat.reachable and np.allclose(np.array(flat.reached).reshape(3, 4)[:, :3], np.eye(3))


def test_rpy_convention_is_rz_ry_rx():
    roll, pitch, yaw = 0.3, -0.2, 0.5
    pose = pose12_from_xyz_rpy(0.01, 0.02, -0.15, roll, pitch, yaw)
    expected = pin.utils.rpyToMatrix(roll, pitch, yaw)  # Rz(yaw) Ry(pitch) Rx(roll)
    np.testing.assert_allclose(np.array(pose).reshape(3, 4)[:, :3], expected, atol=1e-15)
    np.testing.assert_allclose(leg_ik.rpy_from_pose12(pose), (roll, pitch, yaw), atol=1e-12)


# ----------------------------------------------------------------------------------------------
# Symmetry


def test_left_right_mirror_symmetry(ik):
    """Mirroring a left target in the sagittal plane gives the mirrored right angles."""
    rng = np.random.default_rng(5)
    lower_l, upper_l = limits(ik, LEFT)
    lower_r, upper_r = limits(ik, RIGHT)
    a, b = lower_r * ANGLE_SIGNS_LEFT_TO_RIGHT, upper_r * ANGLE_SIGNS_LEFT_TO_RIGHT
    lower = np.maximum(lower_l, np.minimum(a, b))  # within both legs' (mirrored) limits
    upper = np.minimum(upper_l, np.maximum(a, b))
    for angles in rng.uniform(lower, upper, size=(300, 6)):
        left = leg_ik.matrix_from_pose12(ik.forward(LEFT, tuple(angles)))
        right_target = left.copy()
        right_target[:3, :3] = MIRROR @ left[:3, :3] @ MIRROR
        right_target[:3, 3] = MIRROR @ left[:3, 3]
        left_solution = ik.solve(LEFT, as_pose12(left))
        solution = ik.solve(RIGHT, as_pose12(right_target))
        assert solution.reachable and left_solution.reachable
        np.testing.assert_allclose(solution.angles,
                                   np.array(left_solution.angles) * ANGLE_SIGNS_LEFT_TO_RIGHT,
                                   atol=1e-9)
        if angles[3] > 0.0:  # the bent-knee branch is the one returned
            np.testing.assert_allclose(solution.angles, angles * ANGLE_SIGNS_LEFT_TO_RIGHT,
                                       atol=1e-9)


# ----------------------------------------------------------------------------------------------
# The shared HipYawPitch


@pytest.mark.parametrize("priority", LEGS)
def test_solve_legs_shares_hip_yaw_pitch_and_keeps_the_other_foot_position(ik, robot, priority):
    rng = np.random.default_rng(6)
    other = RIGHT if priority == LEFT else LEFT
    checked = 0
    for _ in range(200):
        angles = {leg: np.array([0.0, 0.0, -0.4, 0.8, -0.4, 0.0]) + rng.uniform(-0.25, 0.25, 6)
                  for leg in LEGS}
        angles[other][0] = angles[priority][0] + rng.uniform(-0.3, 0.3)  # disagreeing yaws
        targets = {leg: pinocchio_ankle_in_pelvis(robot, leg, angles[leg]) for leg in LEGS}
        both = ik.solve_legs(as_pose12(targets[LEFT]), as_pose12(targets[RIGHT]), priority)
        first, second = getattr(both, priority), getattr(both, other)
        assert first.angles[0] == second.angles[0] == both.hip_yaw_pitch
        assert first.reachable
        for leg in LEGS:
            assert_within_limits(ik, leg, getattr(both, leg).angles)
        reached = pinocchio_ankle_in_pelvis(robot, other, second.angles)
        position, angle = pose_errors(targets[other], reached)
        assert abs(position - second.position_error_m) < 1e-9
        assert abs(angle - second.orientation_error_rad) < 1e-9
        sole_normal_error = math.acos(min(1.0, reached[:3, 2] @ targets[other][:3, 2]))
        if second.position_reachable and second.tilt_error_rad < 1e-6:
            checked += 1
            assert position < 1e-6 and sole_normal_error < 1e-6
            # what is left is a twist about the sole normal, reported as the yaw error
            twist = targets[other][:3, :3].T @ reached[:3, :3]
            assert abs(math.atan2(twist[1, 0], twist[0, 0]) - second.yaw_error_rad) < 1e-9
            assert abs(abs(second.yaw_error_rad) - angle) < 1e-6
    assert checked > 150  # most of these targets are reachable with the shared yaw


def test_fixed_hip_yaw_pitch_with_tilted_target_keeps_position(ik):
    target = pose12_from_xyz_rpy(0.02, 0.06, -0.17, 0.1, -0.2, 0.3)
    solution = ik.solve_fixed_hip_yaw_pitch(LEFT, target, -0.2)
    assert solution.angles[0] == -0.2
    assert solution.position_error_m < 1e-9 and solution.tilt_error_rad < 1e-9
    assert abs(solution.yaw_error_rad) > 0.01 and not solution.reachable


# ----------------------------------------------------------------------------------------------
# Unreachable targets: the nearest solution within limits


def brute_force(ik: LegIK, leg: str, rng, count: int = 300_000):
    """Random angles within limits, a third of the coordinates on a bound: (angles, R, p)."""
    lower, upper = limits(ik, leg)
    angles = rng.uniform(lower, upper, size=(count, 6))
    on_bound = rng.random(angles.shape) < 0.33
    angles = np.where(on_bound, np.where(rng.random(angles.shape) < 0.5, lower, upper), angles)
    rotations, positions = forward_batch(ik.geometry[leg], angles)
    return angles, rotations, positions


def test_table2_far_target_reaches_the_nearest_point(ik):
    """Target (500, -55, -10) mm of the paper's Table 2 is beyond reach: the right leg stretches
    toward it and stops at the nearest reachable point (checked by brute force)."""
    target = pose12_from_xyz_rpy(0.5, -0.055, -0.01)
    point = np.array((0.5, -0.055, -0.01))
    _, _, positions = brute_force(ik, RIGHT, np.random.default_rng(7))
    best = float(np.min(np.linalg.norm(positions - point, axis=1)))
    for mode in leg_ik.MODES:
        solution = ik.solve(RIGHT, target, mode)
        assert not solution.reachable and not solution.position_reachable
        assert_within_limits(ik, RIGHT, solution.angles)
        reached = np.array(solution.reached).reshape(3, 4)[:, 3]
        assert abs(np.linalg.norm(reached - point) - solution.position_error_m) < 1e-12
        assert solution.position_error_m <= best + (1e-9 if mode == "position-first" else 1e-6)
        assert reached[0] > 0.2 and abs(solution.angles[3]) < 0.01  # stretched, knee straight


@pytest.mark.parametrize("leg", LEGS)
def test_random_unreachable_positions_get_the_nearest_point(ik, leg):
    rng = np.random.default_rng(8)
    _, _, positions = brute_force(ik, leg, rng)
    hip = np.array((0.0, ik.geometry[leg].hip_offset_y, 0.0))
    for _ in range(6):
        direction = rng.normal(size=3)
        point = hip + direction / np.linalg.norm(direction) * rng.uniform(0.21, 0.6)
        solution = ik.solve(leg, pose12_from_xyz_rpy(*point), "position-first")
        best = float(np.min(np.linalg.norm(positions - point, axis=1)))
        assert_within_limits(ik, leg, solution.angles)
        assert not solution.reachable
        assert solution.position_error_m <= best + 1e-9, (point, solution.position_error_m, best)


@pytest.mark.parametrize("leg", LEGS)
def test_full_mode_minimises_the_weighted_pose_distance(ik, leg):
    """Full mode returns the pose nearest in |dp|^2 + (w angle)^2 (brute force cannot do better)."""
    rng = np.random.default_rng(9)
    _, rotations, positions = brute_force(ik, leg, rng)
    w = leg_ik.ORIENTATION_WEIGHT_M_PER_RAD
    for _ in range(4):
        target = np.eye(4)
        target[:3, :3] = random_rotation(rng)
        target[:3, 3] = (0.0, ik.geometry[leg].hip_offset_y, 0.0) + rng.uniform(-0.25, 0.25, 3)
        solution = ik.solve(leg, as_pose12(target), "full")
        cosines = np.clip((np.einsum("ij,nij->n", target[:3, :3], rotations) - 1) / 2, -1, 1)
        costs = np.sum((positions - target[:3, 3]) ** 2, axis=1) + (w * np.arccos(cosines)) ** 2
        mine = solution.position_error_m ** 2 + (w * solution.orientation_error_rad) ** 2
        assert_within_limits(ik, leg, solution.angles)
        assert mine <= float(costs.min()) + 1e-12


@pytest.mark.parametrize("leg", LEGS)
def test_position_first_reaches_the_position_and_the_best_orientation(ik, leg):
    """Feet far forward, back or out, sole flat: not reachable as poses, but position-first
    reaches the position exactly, and no nearby configuration that reaches it (random samples
    around the answer) has a better orientation."""
    rng = np.random.default_rng(10)
    lower, upper = limits(ik, leg)
    y = ik.geometry[leg].hip_offset_y
    spread = np.array([0.03, 0.03, 0.03, 0.03, 0.15, 0.15])
    for point in ((0.18, y, -0.05), (-0.1, y, -0.1), (0.1, y, -0.1), (0.0, 2 * y, -0.1)):
        target = pose12_from_xyz_rpy(*point)
        pose_only = ik.solve(leg, target, "full")
        solution = ik.solve(leg, target, "position-first")
        assert_within_limits(ik, leg, solution.angles)
        assert not solution.reachable and solution.position_reachable
        assert solution.position_error_m < 1e-9
        # full mode trades a little position for orientation, position-first does not
        w = leg_ik.ORIENTATION_WEIGHT_M_PER_RAD
        assert solution.position_error_m <= pose_only.position_error_m + 1e-12
        assert (pose_only.position_error_m ** 2 + (w * pose_only.orientation_error_rad) ** 2
                <= (w * solution.orientation_error_rad) ** 2 + 1e-15)
        samples = np.clip(solution.angles + rng.uniform(-1, 1, (300_000, 6)) * spread, lower, upper)
        rotations, positions = forward_batch(ik.geometry[leg], samples)
        near = np.linalg.norm(positions - point, axis=1) < 1e-4
        angles = np.arccos(np.clip((np.trace(rotations[near], axis1=1, axis2=2) - 1) / 2, -1, 1))
        assert near.sum() > 0
        assert solution.orientation_error_rad <= angles.min() + 2e-3


def test_position_first_uses_the_hip_yaw_pitch(ik):
    """Far forward and flat, the position needs a HipYawPitch other than 0 within the limits."""
    target = pose12_from_xyz_rpy(0.18, 0.05, -0.05)
    assert ik.solve_fixed_hip_yaw_pitch(LEFT, target, 0.0).position_error_m > 1e-4
    solution = ik.solve(LEFT, target, "position-first")
    assert solution.position_error_m < 1e-9 and abs(solution.angles[0]) > 0.01


def test_a_yaw_window_keeps_hip_yaw_pitch_within_it(ik):
    """Far forward and flat (the best HipYawPitch is not 0): within a window that can still
    reach the position, the answer stays in it, the position exact; where the position cannot
    be reached within it, HipYawPitch stays at the held value (the window's middle) unless
    another value in the window misses by YAW_HOLD_MISS_M less, and then goes to the one
    that misses least, not to the far solution."""
    target = pose12_from_xyz_rpy(0.18, 0.05, -0.05)
    free = ik.solve(LEFT, target, "position-first")
    best = free.angles[0]
    window = (best - 0.3, best - 0.2) if best > 0 else (best + 0.2, best + 0.3)
    kept = ik.solve(LEFT, target, "position-first", yaw_window=window)
    assert window[0] - 1e-12 <= kept.angles[0] <= window[1] + 1e-12
    if kept.position_error_m < 1e-9:
        assert kept.orientation_error_rad >= free.orientation_error_rad - 1e-9

    def miss(yaw):
        return ik.solve_fixed_hip_yaw_pitch(LEFT, target, yaw).position_error_m

    toward = 1.0 if best > 0 else -1.0
    narrow = (-0.005, 0.005)  # 0 cannot reach the position (the test above): within 1 mm
    assert abs(miss(0.005) - miss(-0.005)) < leg_ik.YAW_HOLD_MISS_M
    held = ik.solve(LEFT, target, "position-first", yaw_window=narrow)
    assert held.angles[0] == pytest.approx(0.0, abs=1e-12)
    assert held.position_error_m == pytest.approx(miss(0.0))
    wide = (-0.05, 0.05)  # its edge toward the solution misses by more than 1 mm less
    assert miss(0.05 * toward) < miss(0.0) - leg_ik.YAW_HOLD_MISS_M
    edge = ik.solve(LEFT, target, "position-first", yaw_window=wide)
    assert edge.angles[0] == pytest.approx(0.05 * toward)
    assert 0.0 < edge.position_error_m < miss(0.0)
    kept_hold = ik.solve(LEFT, target, "position-first", yaw_window=wide, yaw_hold=0.05 * toward)
    assert kept_hold.angles[0] == pytest.approx(0.05 * toward)
    with pytest.raises(ValueError):
        ik.solve(LEFT, target, "full", yaw_window=narrow)
    with pytest.raises(ValueError):
        ik.solve(LEFT, target, "position-first", yaw_window=(0.1, -0.1))


def test_a_yaw_window_goes_downhill_from_the_held_value(ik, monkeypatch):
    """Where two HipYawPitch values orient the sole about equally well (an error with two
    valleys, here a synthetic one), the answer within a window is the bottom of the held
    value's valley, not the window's best: a motion solved pose by pose stays in its valley
    instead of jumping between them as one or the other gets deeper."""
    valleys = (0.30, 0.40)

    def error(g, t, yaw, extra_starts=True, twist_weight=1.0):
        depth = 0.010 if abs(yaw - valleys[1]) < abs(yaw - valleys[0]) else 0.0
        return min(abs(yaw - v) for v in valleys) + depth, np.full(6, yaw)

    monkeypatch.setattr(leg_ik, "_orientation_error_for_yaw", error)
    g = ik.geometry[LEFT]
    yaws = np.linspace(0.27, 0.43, leg_ik.YAW_WINDOW_GRID_POINTS).tolist()
    spacing = yaws[1] - yaws[0]
    for held, valley in ((0.39, valleys[1]), (0.42, valleys[1]), (0.32, valleys[0])):
        _, q = leg_ik._local_exact_position_yaw(g, None, yaws, held, spacing, 1.0)
        assert q[0] == pytest.approx(valley, abs=1e-4)


def test_limits_respected_and_residuals_honest_for_random_targets(ik):
    """Random targets, most unreachable: angles within limits, finite, residuals = FK truth."""
    rng = np.random.default_rng(11)
    for k in range(40):
        leg, mode = LEGS[k % 2], leg_ik.MODES[(k // 2) % 2]
        target = np.eye(4)
        target[:3, :3] = random_rotation(rng)
        target[:3, 3] = rng.uniform(-0.35, 0.35, 3)
        solution = ik.solve(leg, as_pose12(target), mode)
        assert_within_limits(ik, leg, solution.angles)
        reached = leg_ik.matrix_from_pose12(ik.forward(leg, solution.angles))
        position, angle = pose_errors(target, reached)
        assert abs(position - solution.position_error_m) < 1e-12
        assert abs(angle - solution.orientation_error_rad) < 1e-9
        assert solution.reachable == (position <= 1e-6 and angle <= 1e-6)


def test_naive_clipping_is_beaten(ik):
    """For a slightly unreachable pose the answer beats clipping the analytic angles."""
    target = pose12_from_xyz_rpy(0.18, -0.05, -0.05)  # needs HipPitch beyond its limit
    g = ik.geometry[RIGHT]
    naive = leg_ik._clipped(g, leg_ik._analytic(g, target, 1.0))
    naive_reached = np.array(ik.forward(RIGHT, naive))[[3, 7, 11]]
    naive_error = np.linalg.norm(naive_reached - (0.18, -0.05, -0.05))
    solution = ik.solve(RIGHT, target, "position-first")
    assert naive_error > 1e-3 and solution.position_error_m < 1e-9


def test_huge_finite_target_gives_a_finite_answer(ik):
    for point in ((1e300, 0.0, 0.0), (0.0, -1e12, 3e10), (1e-300, 0.05, -1e-300)):
        for mode in leg_ik.MODES:
            solution = ik.solve(LEFT, pose12_from_xyz_rpy(*point), mode)
            assert_within_limits(ik, LEFT, solution.angles)
            assert math.isfinite(solution.orientation_error_rad)
    far = ik.solve(LEFT, pose12_from_xyz_rpy(1e300, 0.0, 0.0))
    assert not far.reachable and far.position_error_m == pytest.approx(1e300)
    assert far.reached[3] > 0.19  # stretched forward


@pytest.mark.parametrize("leg", LEGS)
def test_fixed_hip_yaw_pitch_unreachable_position_is_nearest(ik, leg):
    """With HipYawPitch fixed, an unreachable position gets the nearest point the other five
    joints allow (brute force over HipRoll, HipPitch, KneePitch)."""
    rng = np.random.default_rng(12)
    lower, upper = limits(ik, leg)
    cases = ((-0.6, (0.0, 0.0, -0.2)), (0.3, (0.25, 0.0, -0.05)), (-1.0, (-0.1, 0.1, 0.0)))
    for yaw, point in cases:
        solution = ik.solve_fixed_hip_yaw_pitch(leg, pose12_from_xyz_rpy(*point), yaw)
        assert solution.angles[0] == yaw
        assert_within_limits(ik, leg, solution.angles)
        samples = rng.uniform(lower, upper, size=(200_000, 6))
        samples = np.where(rng.random(samples.shape) < 0.33,
                           np.where(rng.random(samples.shape) < 0.5, lower, upper), samples)
        samples[:, 0] = yaw
        _, positions = forward_batch(ik.geometry[leg], samples)
        best = float(np.min(np.linalg.norm(positions - point, axis=1)))
        assert solution.position_error_m <= best + 1e-9


def test_hyperextended_knee_is_solved_analytically(ik):
    """Poses that need the knee slightly behind straight are found by the analytic branch."""
    rng = np.random.default_rng(13)
    g = ik.geometry[LEFT]
    hyperextended = 0
    for angles in random_angles(ik, LEFT, rng, 400):
        angles[3] = rng.uniform(g.lower[3], 0.0)
        target = ik.forward(LEFT, tuple(angles))
        q = leg_ik._analytic_within_limits(g, target)
        assert q is not None  # one of the two knee branches is within limits: the given one
        np.testing.assert_allclose(ik.forward(LEFT, q), target, atol=1e-12)
        if q[3] < 0.0:
            hyperextended += 1
            np.testing.assert_allclose(q, angles, atol=1e-7)
    assert hyperextended > 10


# ----------------------------------------------------------------------------------------------
# Bad input


@pytest.mark.parametrize("target", [
    (math.nan, 0.0, -0.15), (0.0, math.inf, -0.15), (0.0, 0.0), (0.0, 0.0, 0.0, 0.0), "abc",
    None, [[1, 0, 0], [0, 1, 0]], np.eye(3), np.zeros((4, 4)), np.full(12, np.nan),
    [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -math.inf],
    np.diag([1.0, 1.0, -1.0, 1.0]),  # reflection, not a rotation
    np.diag([2.0, 1.0, 1.0, 1.0]),
])
def test_bad_targets_raise_value_error(target):
    with pytest.raises(ValueError):
        leg_ik.solve_leg(LEFT, target)


def test_bad_targets_on_the_fast_path_raise_value_error(ik):
    good = ik.forward(LEFT, (0.0, 0.0, -0.4, 0.8, -0.4, 0.0))
    for bad in (good[:11], good + (0.0,), good[:3] + (math.nan,) + good[4:],
                good[:7] + (math.inf,) + good[8:], good[:3] + ("x",) + good[4:], 5.0):
        with pytest.raises(ValueError):
            ik.solve(LEFT, bad)
    with pytest.raises(ValueError, match="leg"):
        ik.solve("middle", good)
    with pytest.raises(ValueError, match="mode"):
        ik.solve(LEFT, pose12_from_xyz_rpy(0.5, 0.05, 0.0), "sideways")
    with pytest.raises(ValueError, match="priority"):
        ik.solve_legs(good, good, priority="both")
    with pytest.raises(ValueError, match="finite"):
        ik.solve_fixed_hip_yaw_pitch(LEFT, good, math.nan)


# ----------------------------------------------------------------------------------------------
# The `ik` command and `bench ik`


def ik_args(tmp_path, leg, target, mode="full"):
    return argparse.Namespace(leg=leg, target=target, mode=mode, json=tmp_path / "ik.json")


def test_ik_command_reachable(tmp_path, capsys):
    from sim.commands import ik as command

    assert command.run(ik_args(tmp_path, "right", "0,-55,-150")) == 0
    out = capsys.readouterr().out
    assert "RKneePitch" in out and "reachable: yes" in out
    data = json.loads((tmp_path / "ik.json").read_text())
    assert set(data) >= {"leg", "target_mm", "target_rpy_deg", "joints_deg", "reachable",
                         "reached_mm", "error_mm"}
    assert data["reachable"] and data["error_mm"] < 1e-6
    np.testing.assert_allclose(data["reached_mm"], (0, -55, -150), atol=1e-6)


def test_ik_command_unreachable_and_bad_target(tmp_path, capsys):
    from sim.commands import CommandError
    from sim.commands import ik as command

    assert command.run(ik_args(tmp_path, "right", "500,-55,-10,0,0,0")) == 3
    captured = capsys.readouterr()
    assert "not reachable" in captured.err and "reachable: no" in captured.out
    assert json.loads((tmp_path / "ik.json").read_text())["error_mm"] > 250
    for bad in ("1,2", "1,2,3,4", "a,b,c", "nan,0,0", "0,0,-100,inf,0,0"):
        with pytest.raises(CommandError) as info:
            command.run(ik_args(tmp_path, "left", bad))
        assert info.value.code == 2


def test_ik_command_rotation_from_rpy(tmp_path):
    from sim.commands import ik as command

    assert command.run(ik_args(tmp_path, "left", "20,60,-170,5,-10,15")) == 0
    data = json.loads((tmp_path / "ik.json").read_text())
    np.testing.assert_allclose(data["reached_rpy_deg"], (5, -10, 15), atol=1e-6)


def test_bench_ik_small_run():
    from sim.benchmarks import ik as bench

    result = bench.measure_ik(seed=1, samples=200, numerical_samples=20)
    s = result["summary"]
    assert s["max_position_error_m"] < 1e-6 and s["max_orientation_error_rad"] < 1e-6
    assert s["unreachable_count"] == 0
    assert s["speedup"] > 1.0 and s["numerical_converged_fraction"] > 0.5


def test_position_first_can_weigh_the_soles_twist_above_its_tilt():
    """A flat sole 12.5 cm outward of the pelvis centre (the kick from #1 toward +90 at
    contact): the orientation cannot be met, the position can. With the geodesic angle the
    sole is twisted about 3.5 deg; weighing the twist 10 times the tilt keeps the twist
    within 0.2 deg and takes more tilt instead."""
    c, s = math.cos(math.radians(1.28)), math.sin(math.radians(1.28))
    target = (c, -s, 0.0, 0.1027, s, c, 0.0, -0.1256, 0.0, 0.0, 1.0, -0.1297)
    plain = LegIK().solve(RIGHT, target, mode="position-first")
    weighted = LegIK(twist_weight=10.0).solve(RIGHT, target, mode="position-first")
    for solution in (plain, weighted):
        assert solution.position_error_m < 1e-6
    assert abs(math.degrees(plain.yaw_error_rad)) > 2.0
    assert abs(math.degrees(weighted.yaw_error_rad)) < 0.2
    assert weighted.tilt_error_rad > plain.tilt_error_rad
    with pytest.raises(ValueError, match="twist_weight"):
        LegIK(twist_weight=0.0)
