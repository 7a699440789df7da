"""Body frame: camera, soles and pelvis in the robot's ground frame, against synthetic truth.

The truth is the Pinocchio model placed in a world frame with the support sole on the ground;
observations come from the simulator's camera model (sim.vision, allowed in tests).
"""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.motion.robot_model import RobotModel
from configs import CONFIG_DIR, load
from configs.schema import SimSpec, StandSpec
from sim.vision import Camera
from world_model.body_frame import BodyFrame, compose, inverse, wrap_angle

BALL_RADIUS = 0.042


@pytest.fixture(scope="module")
def model():
    return RobotModel()


@pytest.fixture(scope="module")
def stand():
    spec = load(StandSpec, CONFIG_DIR / "stand.yaml")
    return np.radians([spec.posture_deg[n] for n in JOINT_NAMES])


@pytest.fixture(scope="module")
def vision_spec():
    return load(SimSpec, CONFIG_DIR / "sim.yaml").sensors.vision


def random_posture(rng, stand):
    q = stand.copy()
    q[JOINT_INDEX["HeadYaw"]] = rng.uniform(-1.5, 1.5)
    q[JOINT_INDEX["HeadPitch"]] = rng.uniform(-0.6, 0.5)
    for side in "LR":
        bend = rng.uniform(-0.15, 0.15)
        q[JOINT_INDEX[f"{side}HipPitch"]] += -bend
        q[JOINT_INDEX[f"{side}KneePitch"]] += 2 * bend
        q[JOINT_INDEX[f"{side}AnklePitch"]] += -bend
        q[JOINT_INDEX[f"{side}HipRoll"]] = rng.uniform(-0.05, 0.05)
    return q


def place_in_world(model, q, roll, pitch, yaw, xy, support="left"):
    """Torso world pose putting the support sole's origin on z = 0 below... anywhere: the torso
    is rotated (roll, pitch, yaw) and shifted so the support sole origin sits on the ground."""
    rotation = pin.rpy.rpyToMatrix(roll, pitch, yaw)
    model.forward(q)
    sole = model.frame_pose("l_sole" if support == "left" else "r_sole").translation
    position = np.array([xy[0], xy[1], 0.0]) - rotation @ sole
    return pin.SE3(rotation, position)


def truth_robot_frame(model, q, torso_world, support):
    """World pose of the robot frame (x, y, yaw) and its ground height, from the definitions."""
    model.forward(q, torso_world)
    pelvis = model.frame_pose("pelvis").translation
    ground = model.frame_pose("l_sole" if support == "left" else "r_sole").translation[2]
    r = torso_world.rotation
    heading = math.atan2(r[1, 0] - r[2, 0] * r[1, 2], r[0, 0] - r[2, 0] * r[0, 2])
    return np.array([pelvis[0], pelvis[1], heading]), ground


def world_to_robot(points, robot_pose, ground):
    c, s = math.cos(robot_pose[2]), math.sin(robot_pose[2])
    d = np.atleast_2d(points) - np.array([robot_pose[0], robot_pose[1], ground])
    return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1], d[:, 2]], axis=1)


def test_noise_free_observations_are_exact(model, stand, vision_spec):
    rng = np.random.default_rng(1)
    camera = Camera(vision_spec, noise=False, rng=rng)
    body = BodyFrame(model)
    for _ in range(40):
        q = random_posture(rng, stand)
        support = rng.choice(["left", "right"])
        torso = place_in_world(model, q, rng.normal(0, 0.05), rng.normal(0, 0.05),
                               rng.uniform(-3, 3), rng.uniform(-4, 4, 2), support)
        loads = (30.0, 2.0) if support == "left" else (2.0, 30.0)
        state = body.update(q, torso.rotation, *loads)
        robot_pose, ground = truth_robot_frame(model, q, torso, support)
        model.forward(q, torso)
        cam = model.frame_pose("CameraTop_frame")
        points = np.column_stack([rng.uniform(-5, 5, (50, 2)) + robot_pose[:2],
                                  np.full(50, BALL_RADIUS)])
        polar, mask = camera.observe_points(points, cam.translation, cam.rotation)
        expected = world_to_robot(points[mask], robot_pose, ground)
        assert state.support == support
        np.testing.assert_allclose(state.polar_to_robot(polar), expected, atol=1e-9)
        for i in range(len(polar)):
            for method in ("sphere", "ray", "distance"):
                np.testing.assert_allclose(state.ball_on_ground(polar[i], BALL_RADIUS, method),
                                           expected[i], atol=1e-9)
        np.testing.assert_allclose(state.robot_to_polar(expected), polar, atol=1e-9)
        # the pelvis is above the origin, the support sole on the ground
        np.testing.assert_allclose(state.pelvis.position[:2], 0.0, atol=1e-12)
        assert abs(state.sole(support).position[2]) < 1e-12


def test_lower_sole_is_the_ground_without_forces(model, stand):
    q = stand.copy()
    q[JOINT_INDEX["RKneePitch"]] += 0.4  # right foot lifted
    q[JOINT_INDEX["RHipPitch"]] -= 0.2
    state = BodyFrame(model).update(q, np.eye(3))
    assert state.support == "left"
    assert state.right_sole.position[2] > 0.01
    # a tiny load says nothing: the lower sole still decides
    state = BodyFrame(model).update(q, np.eye(3), 0.5, 1.0)
    assert state.support == "left" and not state.support_known


def test_odometry_zero_standing_and_exact_while_moving(model, stand):
    rng = np.random.default_rng(2)
    body = BodyFrame(model)
    torso = place_in_world(model, stand, 0.0, 0.02, 0.7, (1.0, 2.0))
    for _ in range(5):
        body.update(stand, torso.rotation, 20.0, 20.0)
        assert np.abs(body.odometry).max() < 1e-12
    # The left sole stays fixed in the world while the legs and torso move.
    body = BodyFrame(model)
    q0 = stand.copy()
    torso0 = place_in_world(model, q0, 0.0, 0.0, 0.3, (0.5, -1.0), "left")
    model.forward(q0, torso0)
    sole_world = model.frame_pose("l_sole")
    body.update(q0, torso0.rotation, 30.0, 0.0)
    pose0, _ = truth_robot_frame(model, q0, torso0, "left")
    for _ in range(20):
        q1 = random_posture(rng, stand)
        q1[JOINT_INDEX["LHipYawPitch"]] = rng.uniform(-0.3, 0.0)
        model.forward(q1)
        torso1 = sole_world * model.frame_pose("l_sole").inverse()
        body.update(q1, torso1.rotation, 30.0, 0.0)
        pose1, _ = truth_robot_frame(model, q1, torso1, "left")
        expected = compose(inverse(pose0), pose1)
        np.testing.assert_allclose(body.odometry, expected, atol=1e-9)
        assert body.odometry_valid
        pose0 = pose1


def test_history_serves_late_vision(model, stand):
    body = BodyFrame(model)
    for k in range(5):
        q = stand.copy()
        q[JOINT_INDEX["HeadYaw"]] = 0.1 * k
        body.update(q, np.eye(3), time_s=0.02 * k)
    late = body.at(0.06)
    assert late.time_s == pytest.approx(0.06)
    assert late.camera.rotation[1, 0] == pytest.approx(math.sin(0.3), abs=0.02)
    np.testing.assert_allclose(body.motion_since(0.02), 0.0, atol=1e-12)


def test_ball_on_ground_method_comparison(model, stand, vision_spec):
    """With the league's noise (distance 0.1 %, angles 0.12-0.15 deg, 5 mm calibration error)
    plus joint noise (0.05 deg) and an IMU tilt error (0.3 deg), the measured point (the default,
    'distance') beats the viewing ray intersected with the ground ('ray') by far and is at least as
    good as the measured distance put on the ground plane ('sphere')."""
    rng = np.random.default_rng(3)
    body = BodyFrame(model)
    errors = {"sphere": [], "ray": [], "distance": []}
    for trial in range(120):
        camera = Camera(vision_spec, noise=True, rng=rng)
        q = random_posture(rng, stand)
        q[JOINT_INDEX["HeadPitch"]] = rng.uniform(0.0, 0.5)
        torso = place_in_world(model, q, rng.normal(0, 0.02), rng.normal(0, 0.02),
                               rng.uniform(-3, 3), (0.0, 0.0))
        robot_pose, ground = truth_robot_frame(model, q, torso, "left")
        model.forward(q, torso)
        cam = model.frame_pose("CameraTop_frame")
        distance = rng.uniform(0.2, 3.0, 30)
        bearing = robot_pose[2] + q[0] + rng.uniform(-0.8, 0.8, 30)
        points = np.column_stack([distance * np.cos(bearing), distance * np.sin(bearing),
                                  np.full(30, BALL_RADIUS)])
        polar, mask = camera.observe_points(points, cam.translation, cam.rotation)
        tilt_error = pin.rpy.rpyToMatrix(*rng.normal(0, math.radians(0.3), 2), 0.0)
        noisy_q = q + rng.normal(0, math.radians(0.05), len(q))
        state = body.update(noisy_q, tilt_error @ torso.rotation, 30.0, 30.0)
        truth = world_to_robot(points[mask], robot_pose, ground)
        for method in errors:
            for p, t in zip(polar, truth):
                errors[method].append(np.linalg.norm(state.ball_on_ground(p, BALL_RADIUS,
                                                                          method)[:2] - t[:2]))
    means = {m: float(np.mean(e)) for m, e in errors.items()}
    print("ball_on_ground mean xy error (m):", means)
    assert means["distance"] < means["ray"] / 3
    assert means["distance"] <= means["sphere"]
    assert means["distance"] < 0.01


def test_pose_helpers_round_trip():
    rng = np.random.default_rng(4)
    for _ in range(20):
        a = np.array([*rng.normal(0, 2, 2), rng.uniform(-3, 3)])
        identity = compose(a, inverse(a))
        np.testing.assert_allclose(identity, 0.0, atol=1e-12)
    assert float(wrap_angle(3 * math.pi)) == pytest.approx(-math.pi)


def test_standing_with_noisy_joints_gives_exactly_zero_odometry(model, stand):
    """The joint sensors' noise (0.05 deg) makes the kinematic odometry jitter; the dead band
    holds it back, while a real motion passes in full."""
    rng = np.random.default_rng(5)
    body = BodyFrame(model, deadband_m=0.0015, deadband_rad=math.radians(0.15))
    for _ in range(300):
        noisy = stand + rng.normal(0, math.radians(0.05), len(stand))
        body.update(noisy, np.eye(3), 20.0, 20.0)
        assert not np.any(body.odometry)
    # a real motion (the left sole fixed, the legs bending) passes, to within the dead band
    body2 = BodyFrame(model, deadband_m=0.0015, deadband_rad=math.radians(0.15))
    q0 = stand.copy()
    torso0 = place_in_world(model, q0, 0.0, 0.0, 0.0, (0.0, 0.0), "left")
    model.forward(q0, torso0)
    sole_world = model.frame_pose("l_sole")
    body2.update(q0, torso0.rotation, 30.0, 0.0)
    start, _ = truth_robot_frame(model, q0, torso0, "left")
    total = np.zeros(3)
    for k in range(1, 41):
        q = stand.copy()
        q[JOINT_INDEX["LHipRoll"]] = 0.004 * k  # the pelvis moves sideways over the foot
        q[JOINT_INDEX["LAnkleRoll"]] = -0.004 * k
        model.forward(q)
        torso = sole_world * model.frame_pose("l_sole").inverse()
        body2.update(q, torso.rotation, 30.0, 0.0)
        total = compose(total, body2.odometry)
    end, _ = truth_robot_frame(model, q, torso, "left")
    expected = compose(inverse(start), end)
    assert np.hypot(*expected[:2]) > 0.02
    assert np.hypot(*(total[:2] - expected[:2])) <= 0.0015 + 1e-9


def test_a_fused_tilt_left_far_off_comes_back_once_the_imu_says_upright(model, stand):
    """After a fall the fused tilt could stay 40 deg off: judged by itself it was never upright
    again, no sole correction ran, and the ball was seen 20 cm nearer than it lay."""
    frame = BodyFrame(model, tilt_gain=0.2)
    frame.update(stand, np.eye(3), 20.0, 20.0)
    frame._fused = pin.rpy.rpyToMatrix(math.radians(-26), math.radians(33), 0.0)  # as measured
    for _ in range(40):  # 0.8 s standing on both feet, the IMU filter upright
        state = frame.update(stand, np.eye(3), 20.0, 20.0)
    tilt = math.degrees(math.acos(min(1.0, state.torso.rotation[2, 2])))
    assert tilt < 0.5
