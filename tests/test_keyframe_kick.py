"""The keyframe kick baseline: the keyframe format (interpolation, mirroring), the kick
behavior, the walk around the ball to the kick's alignment, and kicks in the simulator."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.ball_approach import (aim_rad, aligned_pose, alignment_error, ball_seen_from, ball_spot,
                                     bearing_gap, choose_foot, robot_in_kick_frame, waypoint)
from behaviors.keyframe_kick import KeyframeKick
from behaviors.motion.keyframes import (KeyframeMotion, interpolate, mirror_keyframes,
                                        mirrored_joint)
from behaviors.walk.footsteps import compose
from configs import CONFIG_DIR, ConfigError, load
from configs.keyframe_schema import KeyframeKickSpec, KeyframeSpec
from configs.schema import StandSpec

KEYFRAME_YAML = CONFIG_DIR / "keyframe_kick.yaml"


@pytest.fixture(scope="module")
def spec() -> KeyframeKickSpec:
    return load(KeyframeKickSpec, KEYFRAME_YAML)


class _Orientation:
    roll_pitch = (0.0, 0.0)


class _World:
    def __init__(self):
        self.time_s = 0.0
        self.joint_angles = load(StandSpec, CONFIG_DIR / "stand.yaml").posture_rad
        self.orientation = _Orientation()
        self.gyro_radps = np.zeros(3)


# --- the keyframe format -----------------------------------------------------------------

def test_interpolations_run_from_0_to_1_and_differ_inside():
    for kind in ("linear", "minimum_jerk"):
        assert interpolate(kind, 0.0) == 0.0 and interpolate(kind, 1.0) == 1.0
        assert interpolate(kind, -1.0) == 0.0 and interpolate(kind, 2.0) == 1.0
    assert interpolate("linear", 0.25) == pytest.approx(0.25)
    assert interpolate("minimum_jerk", 0.25) < 0.25  # starts slowly


def test_a_linear_keyframe_moves_at_constant_speed():
    frames = [KeyframeSpec(duration_s=0.4, interpolation="linear", joints_deg={"RKneePitch": 40.0})]
    motion = KeyframeMotion(frames, np.zeros(len(JOINT_NAMES)))
    knee = JOINT_INDEX["RKneePitch"]
    steps = np.diff([motion.at(t)[knee] for t in np.arange(0.0, 0.41, 0.05)])
    assert np.allclose(steps, steps[0])
    assert motion.keyframe_index(0.2) == 0


def test_mirroring_swaps_sides_and_flips_rolls_and_yaws_only():
    assert mirrored_joint("LHipRoll") == ("RHipRoll", -1.0)
    assert mirrored_joint("RAnklePitch") == ("LAnklePitch", 1.0)
    assert mirrored_joint("LHipYawPitch") == ("RHipYawPitch", 1.0)  # one motor, one sign
    assert mirrored_joint("HeadYaw") == ("HeadYaw", -1.0)
    assert mirrored_joint("RElbowYaw") == ("LElbowYaw", -1.0)
    # the stand posture is symmetric: mirrored, it is itself (this checks every sign rule
    # against the manufacturer's conventions used in configs/stand.yaml)
    stand = load(StandSpec, CONFIG_DIR / "stand.yaml").posture_deg
    (mirrored,) = mirror_keyframes([KeyframeSpec(duration_s=1.0, joints_deg=stand)])
    assert mirrored.joints_deg == pytest.approx(stand)


def test_the_left_kick_is_the_right_kick_mirrored(spec):
    right, left = spec.motion, mirror_keyframes(spec.motion)
    assert [f.duration_s for f in left] == [f.duration_s for f in right]
    strike = max(range(len(right)), key=lambda i: -right[i].joints_deg["RHipPitch"])
    assert left[strike].joints_deg["LHipPitch"] == right[strike].joints_deg["RHipPitch"]
    assert left[strike].joints_deg["LHipRoll"] == -right[strike].joints_deg["RHipRoll"]
    assert mirror_keyframes(left) == list(right)


def test_bad_keyframe_files_are_config_errors(tmp_path):
    bad = tmp_path / "kick.yaml"
    bad.write_text(KEYFRAME_YAML.read_text().replace("RKneePitch", "RKneePich", 1))
    with pytest.raises(ConfigError, match=r"kick.yaml.*motion\.0\.joints_deg.*RKneePich"):
        load(KeyframeKickSpec, bad)
    bad.write_text(KEYFRAME_YAML.read_text().replace("interpolation: linear",
                                                     "interpolation: spline", 1))
    with pytest.raises(ConfigError, match="interpolation"):
        load(KeyframeKickSpec, bad)
    bad.write_text(KEYFRAME_YAML.read_text().replace("slow_down_distance_m", "slowdown_m", 1))
    with pytest.raises(ConfigError, match="slowdown_m"):
        load(KeyframeKickSpec, bad)


# --- the kick behavior -------------------------------------------------------------------

def test_the_kick_plays_its_motion_for_the_foot_asked_and_holds_on_until_done(spec):
    kick, world = KeyframeKick(spec), _World()
    kick.start(world, foot="left")
    assert not kick.done() and not kick.interruptible()
    strike_time = sum(f.duration_s + f.hold_s for f in spec.motion[:3])
    world.time_s = strike_time
    targets = kick.step(world)
    strike = spec.motion[2].joints_deg
    assert math.degrees(targets[JOINT_INDEX["LHipPitch"]]) == pytest.approx(strike["RHipPitch"])
    assert math.degrees(targets[JOINT_INDEX["RKneePitch"]]) == pytest.approx(strike["LKneePitch"])
    world.time_s = kick.motion.duration_s
    kick.step(world)
    assert kick.done() and kick.interruptible()
    with pytest.raises(ValueError, match="foot"):
        kick.start(world, foot="both")


# --- the walk around the ball --------------------------------------------------------------

def test_aligned_the_robot_sees_the_ball_at_the_spot_facing_the_aim(spec):
    a = spec.alignment
    for foot in ("right", "left"):
        pose = aligned_pose(a, foot)
        assert pose[2] == pytest.approx(aim_rad(a, foot))
        # the ball (K's origin) seen from the aligned pose is at the spot
        ball = ball_seen_from(pose)
        assert ball == pytest.approx(ball_spot(a, foot))
        assert robot_in_kick_frame(ball, pose[2]) == pytest.approx(pose)
        assert alignment_error(a, ball, pose[2], foot) is None
    assert aim_rad(a, "left") == -aim_rad(a, "right")


def test_alignment_errors_say_what_is_off(spec):
    a = spec.alignment
    spot, aim = ball_spot(a, "right"), aim_rad(a, "right")
    assert "in x" in alignment_error(a, spot + [a.window_x_m + 0.005, 0.0], aim, "right")
    assert "in y" in alignment_error(a, spot + [0.0, -a.window_y_m - 0.005], aim, "right")
    off = aim + math.radians(a.angle_tolerance_deg + 1.0)
    assert "heading" in alignment_error(a, spot, off, "right")
    inside = spot + [0.8 * a.window_x_m, 0.0]
    assert alignment_error(a, inside, aim, "right") is None
    assert "in x" in alignment_error(a, inside, aim, "right", fraction=0.5)


def test_the_support_ankle_balances_except_during_the_strike(spec):
    kick, world = KeyframeKick(spec), _World()
    kick.start(world, foot="right")
    world.orientation.roll_pitch = (0.05, 0.0)  # tilted: the left (support) ankle answers
    calm = kick.motion.at(0.1)[JOINT_INDEX["LAnkleRoll"]]
    world.time_s = 0.1
    assert kick.step(world)[JOINT_INDEX["LAnkleRoll"]] == pytest.approx(
        calm + spec.balance.ankle_gain * 0.05)
    strike = sum(f.duration_s + f.hold_s for f in spec.motion[:2]) + 0.01
    assert not spec.motion[2].balance
    world.time_s = strike
    assert kick.step(world)[JOINT_INDEX["LAnkleRoll"]] == pytest.approx(
        kick.motion.at(strike)[JOINT_INDEX["LAnkleRoll"]])


def test_the_foot_is_the_one_nearer_around_the_ball(spec):
    a = spec.alignment
    start = robot_in_kick_frame(np.array([0.2, 0.0]), -math.radians(90))  # kick to the left
    assert choose_foot(a, start) == "right"
    start = robot_in_kick_frame(np.array([0.2, 0.0]), math.radians(90))  # kick to the right
    assert choose_foot(a, start) == "left"
    assert choose_foot(a, start, "right") == "right"


@pytest.mark.parametrize("direction_deg", [0.0, 90.0, -135.0, 180.0])
def test_following_the_waypoints_reaches_the_alignment_without_touching_the_ball(spec, direction_deg):
    """A robot that moves a little toward the waypoint each cycle ends aligned, and while it
    is on the wrong side it keeps at the orbit's distance from the ball."""
    a, approach = spec.alignment, spec.approach.orbit
    robot = robot_in_kick_frame(np.array([0.2, 0.0]), -math.radians(direction_deg))
    foot = choose_foot(a, robot)
    target = aligned_pose(a, foot)
    nearest_while_orbiting = np.inf
    for _ in range(2000):
        goal = waypoint(approach, robot, target)
        if goal is not target and abs(bearing_gap(robot, target)) > math.radians(60):
            nearest_while_orbiting = min(nearest_while_orbiting, math.hypot(robot[0], robot[1]))
        step = goal[:2] - robot[:2]
        turn = math.atan2(math.sin(goal[2] - robot[2]), math.cos(goal[2] - robot[2]))
        robot = robot + np.append(step * min(1.0, 0.004 / max(np.linalg.norm(step), 1e-9)),
                                  np.clip(turn, -0.02, 0.02))
    assert robot == pytest.approx(target, abs=1e-3)
    if abs(direction_deg) > 60:
        assert nearest_while_orbiting >= 0.2 - 1e-6  # never nearer than the start


def test_a_waypoint_on_the_orbit_faces_the_ball(spec):
    approach = spec.approach.orbit
    robot = np.array([0.25, 0.0, math.pi])  # ahead of the ball, facing it: the wrong side
    goal = waypoint(approach, robot, aligned_pose(spec.alignment, "right"))
    assert math.hypot(goal[0], goal[1]) == pytest.approx(approach.orbit_radius_m)
    facing = compose(goal, [0.05, 0.0, 0.0])  # a point just ahead of the waypoint
    assert math.hypot(facing[0], facing[1]) < math.hypot(goal[0], goal[1])


# --- the comparison's bookkeeping ----------------------------------------------------------

def _result(kicker, direction, contact, error, fell=False, distance=1.0, part="compare"):
    return {"kicker": kicker, "direction_deg": direction, "contact_time_s": contact,
            "rest_time_s": None if contact is None else contact + 5.0, "error_deg": error,
            "distance_m": distance if error is not None else 0.0, "fell": fell,
            "kicked": contact is not None, "reason": None if contact else "refused", "part": part}


def test_the_comparison_counts_success_by_the_rest_direction_and_divides_times():
    from configs.bench_schema import KickBenchSpec
    from sim.benchmarks.compare_kicks import summarise

    bench = load(KickBenchSpec, CONFIG_DIR / "kick_bench.yaml")
    results = [_result("omni", 90.0, 4.0, 1.0), _result("omni", 90.0, 6.0, 12.0),
               _result("keyframe", 90.0, 15.0, 3.0), _result("keyframe", 90.0, None, None),
               _result("omni", 0.0, 1.0, 0.5), _result("keyframe", 0.0, 2.0, 0.5, fell=True)]
    out = summarise(results, bench, [0.0, 90.0])
    omni90, key90 = out["by_direction"]["omni"]["90"], out["by_direction"]["keyframe"]["90"]
    assert omni90["success_rate"] == 0.5  # 12 deg off is a miss
    assert key90["success_rate"] == 0.5 and key90["kicked"] == 1  # never reached: a miss
    assert omni90["mean_contact_time_s"] == 5.0 and key90["mean_contact_time_s"] == 15.0
    s = out["summary"]
    assert s["time_ratio_by_direction"] == {"0": 2.0, "90": 3.0}
    assert s["claim"]["directions"] == ["90"] and s["claim"]["speedup_reached"] == ["90"]
    assert s["claim"]["falls"] == {"omni": 0, "keyframe": 1}
    assert s["omni"]["trials"] == 3 and s["keyframe"]["falls"] == 1


# --- in the simulator ------------------------------------------------------------------------

@pytest.mark.slow
def test_aligned_the_keyframe_kick_goes_straight_and_far(spec):
    """From its ideal alignment (ball at the spot, the robot facing the aim) the baseline goes
    toward the target and at least as far as the omnidirectional kick's default (1.5 m)."""
    from sim.kick_trial import KickTrial, run_kick_trial

    target = -math.degrees(aim_rad(spec.alignment, "right"))
    result = run_kick_trial(KickTrial(ball_xy=tuple(ball_spot(spec.alignment, "right")),
                                      direction_deg=target, seed=1, kicker="keyframe"))
    assert result["kicked"] and not result["fell"], result["reason"]
    assert result["preparation"]["approaches"] == 0  # aligned already: no walk
    assert abs(result["error_deg"]) <= 3.0
    assert result["distance_m"] >= 1.5
