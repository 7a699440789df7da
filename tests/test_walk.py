"""The omnidirectional walk: preview control, footstep planning, the gait's ZMP plan,
walk-to-pose on a kinematic model, fall detection, and a short physics walk."""
from __future__ import annotations

import math

import numpy as np
import pytest

from behaviors.fall import BACK, FRONT, SIDE, FallDetector, lying_side
from behaviors.motion.robot_model import RobotModel
from behaviors.walk.footsteps import LEFT, RIGHT, FootstepPlanner, compose, relative
from behaviors.walk.gait import GaitGenerator
from behaviors.walk.library import load_getup_config, load_walk_config
from behaviors.walk.walk import lateral_step_shift
from behaviors.walk.zmp_preview import PreviewController, PreviewTracker, solve_dare
from behaviors.walk_to_pose import WalkToPoseController, keep_clear
from configs import CONFIG_DIR, ConfigError, load
from configs.walk_schema import WalkConfig


@pytest.fixture(scope="module")
def walk_config():
    return load_walk_config()


@pytest.fixture(scope="module")
def robot_model():
    return RobotModel()


def _controller(spec, dt=0.02):
    p = spec.preview
    return PreviewController(dt, 0.26, p.gravity_mps2, int(round(p.horizon_s / dt)), p.error_weight,
                             p.input_weight, p.riccati_max_iterations, p.riccati_tolerance)


# --- preview control -----------------------------------------------------------------------

def test_riccati_iteration_solves_the_dare():
    a = np.array([[1.0, 0.1], [0.0, 1.0]])
    b = np.array([[0.005], [0.1]])
    q, r = np.diag([1.0, 0.1]), np.array([[0.01]])
    p = solve_dare(a, b, q, r, 100000, 1e-12)
    residual = a.T @ p @ a - a.T @ p @ b @ np.linalg.solve(r + b.T @ p @ b, b.T @ p @ a) + q - p
    assert np.max(np.abs(residual)) < 1e-8
    assert np.all(np.linalg.eigvalsh(p) > 0)


def test_preview_control_tracks_a_zmp_reference(walk_config):
    controller = _controller(walk_config.walk)
    gains = controller.gains
    assert gains.gi > 0 and abs(gains.gd[-1]) < 0.01 * np.max(np.abs(gains.gd))  # horizon long enough
    tracker = PreviewTracker(controller, np.zeros(2))
    n = controller.horizon
    steps = 400
    t = np.arange(steps + n + 1) * 0.02
    # a staircase forward, a square wave sideways (steps of 0.25 s), with ramps between
    reference = np.stack([0.05 * np.floor(t / 0.25), 0.04 * np.sign(np.sin(np.pi * t / 0.25 + 0.1))], -1)
    reference = np.array([np.convolve(reference[:, i], np.ones(3) / 3, mode="same") for i in range(2)]).T
    errors = []
    for k in range(steps):
        tracker.step(reference[k:k + n + 1])
        errors.append(tracker.zmp - reference[k + 1])
    errors = np.abs(np.array(errors[100:-10]))
    assert errors[:, 0].max() < 0.01 and errors[:, 1].max() < 0.02
    assert np.mean(errors) < 0.004
    # the CoM stays within the ZMP's range sideways (smaller sway than the ZMP)
    assert abs(tracker.com[1]) < 0.04


# --- footstep planner ------------------------------------------------------------------------

def test_footstep_planner_respects_limits_and_never_crosses_feet(walk_config):
    spec = walk_config.walk
    lim = spec.limits
    planner = FootstepPlanner(lim, spec.stance.foot_separation_m, spec.timing.step_duration_s)
    rng = np.random.default_rng(1)
    feet = {LEFT: np.array([0.0, 0.05, 0.0]), RIGHT: np.array([0.0, -0.05, 0.0])}
    reference, swing = np.zeros(3), LEFT
    T = spec.timing.step_duration_s
    previous_velocity = np.zeros(3)
    for k in range(400):
        if k % 10 == 0:
            planner.set_command(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3))
        c = planner.command
        scale = np.array([lim.max_forward_mps if c[0] >= 0 else lim.max_backward_mps,
                          lim.max_sideways_mps, lim.max_turn_radps])
        assert np.sum(np.abs(c / scale) ** lim.combination_norm) <= 1.0 + 1e-9  # clipped into the ball
        step = planner.next_step(reference, swing)
        v = planner.velocity
        dv = np.abs(v - previous_velocity)
        accel = np.array([lim.acceleration_mps2, lim.acceleration_mps2, lim.angular_acceleration_radps2])
        assert np.all(dv <= accel * T * lim.deceleration_factor + 1e-9)
        previous_velocity = v.copy()
        support = feet[RIGHT if swing == LEFT else LEFT]
        rel = relative(support, step.pose)
        s = 1.0 if swing == LEFT else -1.0
        # on its own side, never much closer than the nominal stance (turning brings it in a
        # little: the soles, 0.054 m across their inner halves, stay well clear)
        assert s * rel[1] >= 0.85 * spec.stance.foot_separation_m
        assert abs(rel[0]) <= max(lim.max_forward_mps, lim.max_backward_mps) * T + 1e-9
        assert s * rel[1] <= spec.stance.foot_separation_m + 2 * lim.max_sideways_mps * T + 1e-9
        assert abs(rel[2]) <= 2 * lim.max_turn_radps * T + 1e-9
        feet[swing] = step.pose
        reference, swing = step.reference, RIGHT if swing == LEFT else LEFT


def test_footstep_planner_starts_and_stops_smoothly(walk_config):
    spec = walk_config.walk
    planner = FootstepPlanner(spec.limits, spec.stance.foot_separation_m, spec.timing.step_duration_s)
    planner.set_command(spec.limits.max_forward_mps, 0.0, 0.0)
    first = planner.next_step(np.zeros(3), LEFT)
    assert 0 < first.displacement[0] <= spec.limits.acceleration_mps2 * spec.timing.step_duration_s ** 2 + 1e-9
    planner.set_command(0.0, 0.0, 0.0)
    for _ in range(20):
        planner.next_step(first.reference, RIGHT)
    assert planner.at_rest()


# --- the gait's ZMP plan stays in the support polygon -------------------------------------------

def _sole_polygon():
    """The left sole box (the robot's support surface), corners in its sole frame."""
    from sim.nao_urdf import load_body, load_figures, sole_box

    box = sole_box(load_figures(), load_body(), "l_ankle")
    (cx, cy, _), (sx, sy, _) = box.xyz, box.box.size
    return np.array([(cx + ax * sx / 2, cy + ay * sy / 2) for ax, ay in ((1, 1), (1, -1), (-1, -1), (-1, 1))])


def _inside_convex_hull(point, polygon_points, margin=0.0):
    pts = np.asarray(polygon_points)
    # convex hull by monotone chain
    order = sorted(map(tuple, pts))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in order:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(order):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    for a, b in zip(hull, hull[1:] + hull[:1]):
        edge = np.subtract(b, a)
        normal = np.array([edge[1], -edge[0]]) / np.linalg.norm(edge)  # outward for CCW
        if np.dot(np.subtract(point, a), normal) > -margin:
            return False
    return True


@pytest.mark.parametrize("schedule", [
    [(0.3, 0.0, 0.0)], [(0.0, 0.15, 0.0)], [(0.0, 0.0, 1.0)], [(-0.2, 0.0, 0.0)],
    [(0.2, -0.1, 0.5), (0.0, 0.0, 0.0), (0.1, 0.1, -0.8)]])
def test_gait_zmp_plan_stays_inside_the_support_polygon(walk_config, robot_model, stand_angles, schedule):
    gait = GaitGenerator(walk_config.walk, 0.02, robot_model, stand_angles, record=True)
    sole = _sole_polygon()
    mirror = np.array([1.0, -1.0])
    cycles_per_command = 150
    for command in schedule:
        gait.set_command(*command)
        for _ in range(cycles_per_command):
            frame = gait.update()
            assert frame.ik.left.position_error_m < 1e-4 and frame.ik.right.position_error_m < 1e-4
    gait.set_command(0.0, 0.0, 0.0)
    for _ in range(100):
        gait.update()
    assert gait.at_rest
    log = gait.log
    for zmp, feet in zip(log.zmp_plan, log.support_polygon):
        points = []
        for side, pose in feet:
            local = sole if side == LEFT else sole * mirror
            points += [compose(pose, (p[0], p[1], 0.0))[:2] for p in local]
        assert _inside_convex_hull(zmp, points, margin=0.005), (zmp, feet)


def test_the_zmp_reference_blends_each_ramp_by_minimum_jerk_and_keeps_held_knots():
    from behaviors.stand import minimum_jerk
    from behaviors.walk.gait import RAMP_SAMPLES

    times = np.array([0.0, 0.1, 0.4, 0.4, 0.5])
    points = np.array([[0.0, 0.0], [0.0, 0.05], [0.0, 0.05], [0.02, -0.05], [0.02, -0.05]])
    t, p = GaitGenerator._smoothed(times, points)
    ramp = len(RAMP_SAMPLES) - 1
    # a ramp per change of the ZMP over time; a hold, or a change in no time, its end knot alone
    assert len(t) == 1 + ramp + 1 + 1 + 1
    assert np.all(np.diff(t) >= 0.0)
    for knot in range(len(times)):  # every knot is on the reference, exactly
        assert np.any((t == times[knot]) & np.all(p == points[knot], axis=1))
    s = RAMP_SAMPLES[1:]
    assert np.allclose(t[1:1 + ramp], 0.1 * s)
    assert np.allclose(p[1:1 + ramp, 1], 0.05 * np.array([minimum_jerk(x) for x in s]))
    assert np.allclose(p[1:1 + ramp, 0], 0.0)
    one_t, one_p = GaitGenerator._smoothed(times[:1], points[:1])
    assert np.array_equal(one_t, times[:1]) and np.array_equal(one_p, points[:1])


# --- walk to pose on a kinematic model -----------------------------------------------------------

@pytest.mark.parametrize("start,target", [
    ((0.0, 0.0, 0.0), (2.0, 1.0, 1.5)), ((0.0, 0.0, 0.0), (-1.0, 0.5, 0.0)),
    ((1.0, -1.0, 3.0), (0.0, 0.0, -1.0)), ((0.0, 0.0, 0.0), (0.1, 0.0, 0.0))])
def test_walk_to_pose_converges_on_a_kinematic_model(walk_config, start, target):
    spec, lim = walk_config.walk_to_pose, walk_config.walk.limits
    controller = WalkToPoseController(spec, lim)
    planner = FootstepPlanner(lim, walk_config.walk.stance.foot_separation_m,
                              walk_config.walk.timing.step_duration_s)
    pose, dt = np.array(start, float), 0.02
    steps_per_update = int(round(walk_config.walk.timing.step_duration_s / dt))
    speeds = []
    for k in range(int(60.0 / dt)):
        command = controller.command(pose, target)
        planner.set_command(*command)
        if k % steps_per_update == 0:  # the walk takes up commands step by step
            planner.velocity = planner.advance_velocity(planner.velocity)
        v = planner.velocity
        pose = compose(pose, (v[0] * dt, v[1] * dt, v[2] * dt))
        speeds.append(np.hypot(v[0], v[1]))
        if controller.arrived and not np.any(planner.velocity):
            break
    error = relative(pose, np.array(target, float))
    assert controller.arrived
    assert math.hypot(error[0], error[1]) < 1.5 * spec.position_tolerance_m
    assert abs(error[2]) < 1.5 * math.radians(spec.angle_tolerance_deg)
    # it slowed down before arriving
    assert speeds[-1] < 0.5 * max(speeds) or max(speeds) < 0.1


def test_keep_clear_turns_the_approach_into_a_sidestep():
    stop, reach = 0.4, 0.8
    # straight at a robot at the stop distance: no approach left, all of it sideways (left)
    assert np.allclose(keep_clear((0.2, 0.0), [(0.4, 0.0)], stop, reach), (0.0, 0.2))
    # halfway into the influence: half of the approach taken out and given as a sidestep
    assert np.allclose(keep_clear((0.2, 0.0), [(0.6, 0.0)], stop, reach), (0.1, 0.1))
    # leaning right already: the sidestep goes right
    assert keep_clear((0.2, -0.05), [(0.4, 0.0)], stop, reach)[1] < 0.0
    # beyond the influence, walking away, or passing by: untouched
    for obstacle, v in (((0.9, 0.0), (0.2, 0.0)), ((-0.5, 0.0), (0.2, 0.0)), ((0.0, 0.5), (0.2, 0.0))):
        assert np.allclose(keep_clear(v, [obstacle], stop, reach), v)
    # a robot beyond the target does not matter; one at the target is not circled round
    assert np.allclose(keep_clear((0.2, 0.0), [(0.5, 0.0)], stop, reach, (0.3, 0.0)), (0.2, 0.0))
    assert np.allclose(keep_clear((0.2, 0.0), [(0.4, 0.0)], stop, reach, (0.4, 0.1)), (0.0, 0.0))
    # the sidestep never makes the walk faster
    for v in ((0.2, 0.05), (0.1, -0.1), (0.3, 0.0)):
        out = keep_clear(v, [(0.5, 0.05), (0.45, -0.1)], stop, reach)
        assert np.hypot(*out) <= np.hypot(*v) + 1e-12


def test_walk_to_pose_goes_round_a_robot_in_its_way(walk_config):
    spec, lim = walk_config.walk_to_pose, walk_config.walk.limits
    controller = WalkToPoseController(spec, lim)
    planner = FootstepPlanner(lim, walk_config.walk.stance.foot_separation_m,
                              walk_config.walk.timing.step_duration_s)
    obstacle, target = np.array([1.0, 0.02, 0.0]), np.array([2.0, 0.0, 0.0])
    pose, dt = np.zeros(3), 0.02
    steps_per_update = int(round(walk_config.walk.timing.step_duration_s / dt))
    nearest = np.inf
    for k in range(int(60.0 / dt)):
        command = controller.command(pose, target)
        command[:2] = keep_clear(command[:2], [relative(pose, obstacle)[:2]],
                                 spec.obstacle_stop_m, spec.obstacle_influence_m,
                                 relative(pose, target)[:2])
        planner.set_command(*command)
        if k % steps_per_update == 0:
            planner.velocity = planner.advance_velocity(planner.velocity)
        v = planner.velocity
        pose = compose(pose, (v[0] * dt, v[1] * dt, v[2] * dt))
        nearest = min(nearest, float(np.hypot(*(pose[:2] - obstacle[:2]))))
        if controller.arrived and not np.any(planner.velocity):
            break
    assert controller.arrived
    # the walk's velocity follows the command a step late: a few centimetres inside
    assert nearest > spec.obstacle_stop_m - 0.05


# --- fall detection on synthetic IMU data -----------------------------------------------------------

class _Orientation:
    def __init__(self):
        self.rotation = np.eye(3)

    @property
    def tilt(self):
        return float(np.arccos(np.clip(self.rotation[2, 2], -1, 1)))


class _World:
    def __init__(self):
        self.orientation = _Orientation()
        self.time_s = 0.0


def _rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def test_lateral_step_adjustment_moves_the_landing_spot_outward_only():
    """A torso roll toward the swing foot's side moves its footstep outward (capped); a roll
    toward the support foot never moves it inward (the feet must not collide)."""
    gain, max_m = 0.1, 0.03
    roll = math.radians(5.0)  # +: toward the right
    right_out = lateral_step_shift(roll, 0.0, RIGHT, gain, 0.0, max_m)
    left_out = lateral_step_shift(-roll, 0.0, LEFT, gain, 0.0, max_m)
    assert right_out == pytest.approx(-gain * roll)
    assert left_out == pytest.approx(gain * roll)
    assert lateral_step_shift(-roll, 0.0, RIGHT, gain, 0.0, max_m) == 0.0
    assert lateral_step_shift(roll, 0.0, LEFT, gain, 0.0, max_m) == 0.0
    assert lateral_step_shift(math.radians(60.0), 0.0, RIGHT, gain, 0.0, max_m) == pytest.approx(-max_m)
    assert lateral_step_shift(0.0, 0.0, LEFT, gain, 0.0, max_m) == 0.0


def test_fall_detection_on_synthetic_imu_data():
    spec = load_getup_config().fall
    rng = np.random.default_rng(0)
    # standing and walking sway: small noisy tilts never count as a fall
    world, detector = _World(), FallDetector(spec)
    for k in range(1000):
        world.time_s = k * 0.02
        world.orientation.rotation = _rot_y(0.08 * math.sin(k * 0.3) + rng.normal(0, 0.01)) @ _rot_x(
            0.06 * math.sin(k * 0.5))
        detector.update(world)
        assert not detector.falling
    # tipping forward at 1.5 rad/s: detected before the torso passes 50 degrees
    world, detector = _World(), FallDetector(spec)
    angle, detected_at = 0.0, None
    for k in range(100):
        world.time_s = k * 0.02
        angle += 1.5 * 0.02
        world.orientation.rotation = _rot_y(angle)
        detector.update(world)
        if detector.falling and detected_at is None:
            detected_at = angle
    assert detected_at is not None and detected_at < math.radians(50.0)
    # lying still on the front: lying after lying_still_s
    for k in range(100, 100 + int(spec.lying_still_s / 0.02) + 5):
        world.time_s = k * 0.02
        world.orientation.rotation = _rot_y(math.pi / 2)
        detector.update(world)
    assert detector.lying
    assert lying_side(_rot_y(math.pi / 2)) == FRONT
    assert lying_side(_rot_y(-math.pi / 2)) == BACK
    assert lying_side(_rot_x(math.pi / 2)) == SIDE


# --- configuration ------------------------------------------------------------------------------------

def test_walk_config_rejects_an_unknown_key(tmp_path):
    text = (CONFIG_DIR / "walk.yaml").read_text().replace("step_duration_s:", "step_duration:")
    path = tmp_path / "walk.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match="step_duration"):
        load(WalkConfig, path)


# --- physics -------------------------------------------------------------------------------------------

def test_the_robot_walks_forward_in_the_simulator_without_falling():
    from behaviors.walk.library import CommandedWalk
    from sim.benchmarks.walk import build_trial

    trial = build_trial(CommandedWalk((0.2, 0.0, 0.0), start_s=0.5), seed=0)
    try:
        start = trial.robot.torso_pose().position.copy()
        trial.simulation.run(6.0)
        end = trial.robot.torso_pose().position
        assert trial.player.falls == 0
        assert end[0] - start[0] > 0.6
        assert abs(end[1] - start[1]) < 0.3
        walk = trial.agent.behaviors.behaviors["walk"]
        assert walk.odometry[0] == pytest.approx(end[0] - start[0], abs=0.3)
    finally:
        trial.close()
