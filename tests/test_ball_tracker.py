"""Ball tracker: rolling model and Kalman filter against synthetic truth."""
from __future__ import annotations

import math

import numpy as np
import pytest

from configs import CONFIG_DIR, load
from configs.world_model_schema import WorldModelSpec
from world_model.ball_tracker import BallTracker, RollingModel, path_crossing
from world_model.body_frame import compose, inverse, transform_points

CYCLE = 0.02
CAMERA = np.array([0.05, 0.0, 0.45])  # camera position in the robot frame for synthetic vision


@pytest.fixture(scope="module")
def spec():
    return load(WorldModelSpec, CONFIG_DIR / "world_model.yaml").ball


@pytest.fixture(scope="module")
def rolling(spec):
    return RollingModel(spec.rolling, spec.max_speed_mps)


def euler_roll(rolling, position, velocity, duration, dt=1e-4):
    """Independent truth: fine Euler integration of the deceleration table."""
    p, v = np.array(position, float), np.array(velocity, float)
    for _ in range(int(round(duration / dt))):
        speed = np.hypot(*v)
        if speed <= 0:
            break
        new_speed = max(speed - rolling.deceleration(speed) * dt, 0.0)
        p += v / speed * (speed + new_speed) / 2 * dt
        v *= new_speed / speed
    return p, v


def observe(rng, ball_robot, noise=True):
    """A ball observation as vision would give it (0.1 % distance, 0.12-0.15 deg angle noise,
    a camera at CAMERA), converted back to a robot-frame ground point."""
    d = np.array([ball_robot[0], ball_robot[1], 0.042]) - CAMERA
    r, h, v = np.linalg.norm(d), math.atan2(d[1], d[0]), math.atan2(d[2], math.hypot(d[0], d[1]))
    if noise:
        r *= 1 + rng.normal(0, 0.000965)
        h += rng.normal(0, math.radians(0.1225))
        v += rng.normal(0, math.radians(0.148))
    p = CAMERA + r * np.array([math.cos(v) * math.cos(h), math.cos(v) * math.sin(h), math.sin(v)])
    return p[:2]


def test_rolling_model_matches_integration(rolling):
    for v0 in (0.05, 0.3, 1.0, 2.5, 5.0):
        p, v = euler_roll(rolling, (0, 0), (v0, 0), 60.0)
        assert v[0] == 0.0
        assert rolling.stop_distance(v0) == pytest.approx(p[0], rel=2e-3, abs=1e-4)
        for t in (0.1, 0.7, 2.0):
            s, speed = rolling.advance(v0, t)
            p_t, v_t = euler_roll(rolling, (0, 0), (v0, 0), t)
            assert s == pytest.approx(p_t[0], rel=2e-3, abs=1e-4)
            assert speed == pytest.approx(v_t[0], rel=2e-3, abs=1e-3)
            if s < rolling.stop_distance(v0):
                assert rolling.time_to_travel(v0, s) == pytest.approx(t, rel=1e-3, abs=1e-3)
        # advancing in steps equals advancing at once
        s1, v1 = rolling.advance(v0, 0.3)
        s2, v2 = rolling.advance(v1, 0.5)
        s12, v12 = rolling.advance(v0, 0.8)
        assert s1 + s2 == pytest.approx(s12, abs=1e-4) and v2 == pytest.approx(v12, abs=1e-4)
    assert rolling.time_to_travel(1.0, 100.0) == math.inf


def test_rolling_model_matches_the_simulated_ball_measurements(rolling):
    # Stopping distances measured in the simulator (bench world-model --measure-ball) for balls
    # started rolling at these speeds (the own ball-ground contact, configs/sim.yaml).
    for v0, measured in ((0.3, 0.528), (0.8, 3.131), (1.5, 8.373), (4.0, 26.167)):
        assert rolling.stop_distance(v0) == pytest.approx(measured, rel=0.03)


def test_static_ball_static_robot_converges_and_never_drifts(spec):
    rng = np.random.default_rng(0)
    tracker = BallTracker(spec)
    truth = np.array([1.2, -0.4])
    for k in range(150):
        t = k * CYCLE
        tracker.predict(t, np.zeros(3))
        if k % 3 == 1:
            z = observe(rng, truth)
            tracker.update(z, t - CYCLE, tracker.measurement_covariance(z, CAMERA))
    assert np.linalg.norm(tracker.position - truth) < 0.004
    assert tracker.speed < 0.02
    before = tracker.position
    for k in range(150, 300):  # unseen, robot still: the small velocity estimate dies out
        tracker.predict(k * CYCLE, np.zeros(3))
    assert np.linalg.norm(tracker.position - before) < 0.01
    assert tracker.speed == 0.0
    stopped = tracker.position
    for k in range(300, 400):  # and then nothing moves at all
        tracker.predict(k * CYCLE, np.zeros(3))
    np.testing.assert_array_equal(tracker.position, stopped)
    assert tracker.age_s == pytest.approx(400 * CYCLE - 148 * CYCLE, abs=3 * CYCLE)
    assert tracker.known


def test_rolling_ball_tracked_and_stop_predicted(spec, rolling):
    rng = np.random.default_rng(1)
    errors, stop_errors = [], []
    for trial in range(6):
        tracker = BallTracker(spec)
        p0 = np.array([rng.uniform(1.5, 3.0), rng.uniform(-1.5, 1.5)])
        heading = rng.uniform(0, 2 * math.pi)
        v0 = rng.uniform(0.4, 1.5) * np.array([math.cos(heading), math.sin(heading)])
        final, _ = euler_roll(rolling, p0, v0, 15.0, dt=1e-3)
        truth_p, truth_v = p0.copy(), v0.copy()
        for k in range(120):
            t = k * CYCLE
            tracker.predict(t, np.zeros(3))
            if k % 3 == 1:
                z = observe(rng, previous_p)
                tracker.update(z, t - CYCLE, tracker.measurement_covariance(z, CAMERA))
            if k > 30:
                errors.append(np.linalg.norm(tracker.position - truth_p))
            if k == 60:
                stop, _ = tracker.stop()
                stop_errors.append(np.linalg.norm(stop - final))
            previous_p = truth_p.copy()
            truth_p, truth_v = euler_roll(rolling, truth_p, truth_v, CYCLE, dt=1e-3)
    print(f"rolling ball error mean {np.mean(errors):.4f} m, stop point error "
          f"{np.mean(stop_errors):.3f} m")
    assert np.mean(errors) < 0.015
    assert np.mean(stop_errors) < 0.10


def test_walking_robot_static_ball_via_odometry(spec):
    """The robot walks and turns (odometry exact); the ball, still in the world, stays put in the
    world while its robot-frame estimate follows the robot's motion."""
    rng = np.random.default_rng(2)
    tracker = BallTracker(spec)
    ball_world = np.array([2.0, 1.0])
    pose = np.array([0.0, 0.0, 0.3])
    errors = []
    previous = ball_world
    for k in range(250):
        t = k * CYCLE
        motion = np.array([0.004, 0.001 * math.sin(k / 10), 0.006])
        pose = compose(pose, motion)
        tracker.predict(t, motion)
        truth_robot = transform_points(inverse(pose), ball_world)[0, :2]
        if k % 3 == 1:
            z = observe(rng, previous)  # the view of one cycle ago
            tracker.update(z, t - CYCLE, tracker.measurement_covariance(z, CAMERA))
        previous = truth_robot
        if k > 20:
            errors.append(np.linalg.norm(tracker.position - truth_robot))
            np.testing.assert_allclose(tracker.field_position(pose),
                                       transform_points(pose, tracker.position)[0, :2])
    print(f"walking: robot-frame ball error mean {np.mean(errors):.4f} m")
    assert np.mean(errors) < 0.01
    assert np.linalg.norm(tracker.field_position(pose) - ball_world) < 0.02


def test_outlier_rejected_and_moved_ball_reacquired(spec):
    rng = np.random.default_rng(3)
    tracker = BallTracker(spec)
    truth = np.array([1.0, 0.0])
    for k in range(60):
        tracker.predict(k * CYCLE)
        if k % 3 == 0:
            tracker.update(observe(rng, truth), k * CYCLE, np.eye(2) * 1e-4)
    assert not tracker.update(np.array([3.0, 2.0]), 60 * CYCLE, np.eye(2) * 1e-4)
    assert np.linalg.norm(tracker.position - truth) < 0.01
    moved = np.array([-0.5, 1.5])  # the ball was picked up and placed elsewhere
    accepted = [tracker.update(observe(rng, moved), 60 * CYCLE, np.eye(2) * 1e-4)
                for _ in range(spec.max_rejections)]
    assert accepted[-1] and np.linalg.norm(tracker.position - moved) < 0.01


def test_crossing_of_a_line(spec, rolling):
    tracker = BallTracker(spec)
    tracker.predict(0.0)
    tracker.update(np.array([2.0, 0.5]), 0.0)
    tracker.x[2:] = (-1.5, 0.0)  # rolling toward the robot at 1.5 m/s
    crossing = tracker.crossing((0.0, 0.0), (0.0, 1.0))  # the robot's lateral axis
    assert crossing.position == pytest.approx([0.0, 0.5])
    assert crossing.time_s == pytest.approx(rolling.time_to_travel(1.5, 2.0))
    assert tracker.crossing((5.0, 0.0), (0.0, 1.0)) is None  # behind the ball
    stop, t_stop = tracker.stop()
    assert stop[0] == pytest.approx(2.0 - rolling.stop_distance(1.5))
    assert tracker.crossing((stop[0] - 0.1, 0.0), (0.0, 1.0)) is None  # stops before
    # field frame: robot at (1, 0) facing -x; the ball rolls toward +x in the field
    pose = (1.0, 0.0, math.pi)
    c = tracker.field_crossing(pose, (0.0, 0.0), (0.0, 1.0))
    assert c is not None and c.position[0] == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(tracker.field_velocity(pose), [1.5, 0.0], atol=1e-12)
    assert path_crossing(rolling, np.zeros(2), np.zeros(2), (1, 0), (0, 1)) is None


def test_kicked_ball_reacquired_with_its_velocity(spec, rolling):
    """A still ball is kicked at 2 m/s: after `max_rejections` gated observations the filter
    restarts with the velocity of those observations, and tracks the roll."""
    rng = np.random.default_rng(5)
    tracker = BallTracker(spec)
    truth_p, truth_v = np.array([0.3, 0.0]), np.zeros(2)
    errors = []
    for k in range(150):
        t = k * CYCLE
        if k == 45:
            truth_v = np.array([1.6, 1.2])
        tracker.predict(t)
        if k % 3 == 0:
            z = observe(rng, truth_p)
            tracker.update(z, t, tracker.measurement_covariance(z, CAMERA))
        if k > 45 + 3 * spec.max_rejections + 6:
            errors.append(np.linalg.norm(tracker.position - truth_p))
        truth_p, truth_v = euler_roll(rolling, truth_p, truth_v, CYCLE, dt=1e-3)
    print(f"kicked ball: error mean after reacquisition {np.mean(errors):.4f} m")
    assert np.mean(errors) < 0.03


def test_the_ball_radius_is_the_simulated_balls(spec):
    from configs.schema import SimSpec

    assert spec.radius == load(SimSpec, CONFIG_DIR / "sim.yaml").ball.radius
