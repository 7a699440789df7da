"""The omnidirectional kick: Path Planning geometry, the kick's whole-body kinematics, the
planner's choices and refusals, the phases' time laws, kick power, and kicks in the simulator."""
from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from behaviors.kick.body import KickBody, rot_z, transform, yaw_of
from behaviors.kick.phases import ORDER, Phase, inverse_time_law, next_phase, time_law
from behaviors.kick.planner import (KickPlanner, KickTiming, Refusal, kick_curve,
                                    largest_slowdown, polygon_distance,
                                    raise_anchor_weight, strike_point, swing_rotation)
from behaviors.kick.power import table1_for, table1_for_direction, table1_for_distance
from configs import CONFIG_DIR, ConfigError, load
from configs.kick_schema import KickSpec
from agent.interface import JOINT_INDEX

BALL_RADIUS = 0.042


@pytest.fixture(scope="module")
def spec() -> KickSpec:
    return load(KickSpec, CONFIG_DIR / "kick.yaml")


@pytest.fixture(scope="module")
def body(spec) -> KickBody:
    return KickBody(twist_weight=spec.planning.ik_twist_weight)


@pytest.fixture(scope="module")
def lean(body, spec, stand_angles):
    """The support-frame state after the Lean phase, left foot supporting."""
    pelvis, home = body.frames_from_joints("left", stand_angles)
    pelvis[2, 3] = spec.phases.pelvis_height_m
    planner = KickPlanner(spec, body, BALL_RADIUS)
    posture = body.solve("left", pelvis, home, stand_angles, planner.com_target("left"))
    return planner, posture, home


def test_strike_point_picks_the_face_of_the_foot(body):
    sole = body.soles["right"]
    front, left, heel = (strike_point(sole, math.radians(a), 0.01) for a in (0, 90, 180))
    assert front[0] == pytest.approx(sole[:, 0].max()) and front[2] == 0.01
    assert left[1] == pytest.approx(sole[:, 1].max())
    assert heel[0] == pytest.approx(sole[:, 0].min())
    assert front[1] == pytest.approx(sole[:, 1].mean())


def test_strike_point_moves_along_its_face_and_stays_on_it(body):
    sole = body.soles["right"]
    side = strike_point(sole, math.radians(90), 0.01, shift_m=0.03)
    assert side[1] == pytest.approx(sole[:, 1].max())
    assert side[0] == pytest.approx(sole[:, 0].mean() + 0.03)
    to_the_end = strike_point(sole, math.radians(-90), 0.01, shift_m=1.0)
    assert to_the_end[0] == pytest.approx(sole[:, 0].max() - 0.01)  # kept on the face
    inner_right = strike_point(sole, 0.0, 0.01, shift_m=0.01, inner_side=1.0)
    inner_left = strike_point(body.soles["left"], 0.0, 0.01, shift_m=0.01, inner_side=-1.0)
    assert inner_right[1] == pytest.approx(sole[:, 1].mean() + 0.01)
    assert inner_left[1] == pytest.approx(body.soles["left"][:, 1].mean() - 0.01)
    assert inner_right[0] == pytest.approx(sole[:, 0].max())


def test_table1_by_direction_is_interpolated_and_held_beyond_the_last_entry(spec):
    by = {o.inward_deg: o for o in spec.table1_by_direction}
    assert table1_for_direction(spec, 0.0) == spec.table1
    lateral = table1_for_direction(spec, 90.0)
    assert lateral.a == pytest.approx(by[90.0].a)
    assert table1_for_direction(spec, 120.0).a == pytest.approx(by[90.0].a)
    halfway = table1_for_direction(spec, 22.5)
    expected = (spec.table1.a + (by[45.0].a if by[45.0].a is not None else spec.table1.a)) / 2
    assert halfway.a == pytest.approx(expected)
    # Values an entry leaves out are table1's.
    assert table1_for_direction(spec, 45.0).hP0 == pytest.approx(spec.table1.hP0 if by[45.0].hP0 is None else by[45.0].hP0)
    # Power scales a direction's values by a calibration's ratios: across the body, those of
    # power_across to the Table 1 it was measured with.
    across = spec.power_across
    top = across.points[-1]
    far = table1_for(spec, 90.0, top.distance_m)
    assert far.duration_s == pytest.approx(
        lateral.duration_s * top.duration_s / across.measured_with.duration_s)
    assert far.b == pytest.approx(lateral.b * top.b / across.measured_with.b)


def test_table1_by_direction_must_be_sorted_and_leave_0_to_table1(tmp_path, spec):
    import yaml

    data = spec.model_dump(mode="json")
    for bad in ([{"inward_deg": 45}, {"inward_deg": -45}], [{"inward_deg": 0, "a": 0.1}]):
        data["table1_by_direction"] = bad
        path = tmp_path / "kick.yaml"
        path.write_text(yaml.safe_dump(data))
        with pytest.raises(ConfigError, match="table1_by_direction"):
            load(KickSpec, path)


def test_kick_curve_runs_from_a_behind_the_ball_to_b_past_it(spec):
    ball = np.array([0.2, -0.1, BALL_RADIUS])
    direction = math.radians(30)
    curve, contact = kick_curve(ball, direction, spec.table1, 3, BALL_RADIUS)
    d = np.array([math.cos(direction), math.sin(direction)])
    start, end = curve(0.0), curve(1.0)
    assert start[:2] == pytest.approx(ball[:2] - (BALL_RADIUS + spec.table1.a) * d)
    assert end[:2] == pytest.approx(ball[:2] + (spec.table1.b - BALL_RADIUS) * d)
    assert (start[2], end[2]) == pytest.approx((spec.table1.hP0, spec.table1.hP3))
    touching = curve(contact)[:2]  # the striking point meets the ball's near surface
    assert np.linalg.norm(touching - ball[:2]) == pytest.approx(BALL_RADIUS, abs=1e-9)


def test_time_laws_and_phase_order():
    for law, ramp in (("linear", None), ("smoothstep", None), ("minimum_jerk", None),
                      ("cruise", 0.15), ("cruise", 0.5)):
        assert time_law(law, 0.0, ramp) == 0.0 and time_law(law, 1.0, ramp) == pytest.approx(1.0)
        assert time_law(law, inverse_time_law(law, 0.3, ramp=ramp), ramp) == pytest.approx(0.3, abs=1e-6)
    assert [p.value for p in ORDER] == ["Lean", "Raise", "Kick", "Return", "UnRaise", "Done"]
    assert next_phase(Phase.KICK) == Phase.RETURN and next_phase(Phase.DONE) == Phase.DONE
    with pytest.raises(ValueError):
        time_law("cubic", 0.5)
    for law, ramp in (("cruise", None), ("smoothstep", 0.2), ("cruise", 0.0), ("cruise", 0.6)):
        with pytest.raises(ValueError):
            time_law(law, 0.5, ramp)  # a cruise without its ramp, a ramp without the cruise


def test_the_cruise_law_holds_its_speed_between_its_ramps():
    """Ramp 0.2: the speed (d parameter / d fraction) climbs from 0 to 1 / 0.8 = 1.25 over the
    first fifth, holds exactly there (the contact falls in this stretch), and mirrors the rise
    at the end; position and speed are continuous where the ramps meet the cruise."""
    ramp, h = 0.2, 1e-6

    def speed(s):
        return (time_law("cruise", s + h, ramp) - time_law("cruise", s - h, ramp)) / (2 * h)

    assert speed(h) == pytest.approx(0.0, abs=1e-3) and speed(1 - h) == pytest.approx(0.0, abs=1e-3)
    for s in (0.2 + 1e-4, 0.3, 0.5, 0.7, 0.8 - 1e-4):
        assert speed(s) == pytest.approx(1.25, rel=1e-3)
    assert speed(0.1) == pytest.approx(0.625, rel=1e-3)  # half way up its smoothstep
    assert time_law("cruise", 0.2, ramp) == pytest.approx(1.25 * 0.1)  # the rise covers half
    assert time_law("cruise", 0.2 - 1e-9, ramp) == pytest.approx(1.25 * 0.1)  # ... from below
    assert time_law("cruise", 0.5, ramp) == pytest.approx(0.5)
    assert all(np.diff([time_law("cruise", s, ramp) for s in np.linspace(0, 1, 101)]) > 0)


def test_kick_power_interpolates_the_calibration(spec):
    lo, hi = spec.power[0], spec.power[1]
    middle = table1_for_distance(spec.table1, spec.power, (lo.distance_m + hi.distance_m) / 2)
    assert middle.duration_s == pytest.approx((lo.duration_s + hi.duration_s) / 2)
    assert table1_for_distance(spec.table1, spec.power, 99.0).duration_s == spec.power[-1].duration_s
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match="positive number of metres"):
            table1_for_distance(spec.table1, spec.power, bad)


def test_a_power_entry_changes_the_forward_table1_and_the_change_fades_toward_45_deg(spec):
    """The farthest entry sets heights and a sole swing for the forward kick; at 22.5 deg a
    kick takes half that change, from 45 deg on (either side) none: across the body the kick
    keeps its own Table 1."""
    far = spec.power[-1]
    assert far.sole_swing_deg and far.sole_swing_deg > 0
    top = far.distance_m
    forward = table1_for(spec, 0.0, top)
    assert forward.sole_swing_deg == pytest.approx(far.sole_swing_deg)
    assert forward.hP1 == pytest.approx(far.hP1)
    half = table1_for(spec, 22.5, top)
    own = table1_for(spec, 22.5)
    assert half.sole_swing_deg == pytest.approx(own.sole_swing_deg + 0.5 * far.sole_swing_deg)
    assert half.hP1 == pytest.approx(own.hP1 + 0.5 * (far.hP1 - spec.table1.hP1))
    across_top = spec.power_across.points[-1].distance_m
    for inward in (45.0, -45.0, 90.0):
        kick = table1_for(spec, inward, top)
        assert kick.sole_swing_deg == 0.0
        assert kick.hP1 == pytest.approx(table1_for(spec, inward).hP1)
        assert kick.duration_s == pytest.approx(table1_for(spec, inward, across_top).duration_s)
    # requests at or below the flat-sole entries do not swing
    flat_top = max(p.distance_m for p in spec.power if p.flat)
    assert table1_for(spec, 0.0, flat_top).sole_swing_deg == 0.0
    assert table1_for(spec, 0.0, flat_top + 0.1).sole_swing_deg > 0.0


def test_the_forward_kick_takes_its_own_power_and_kicks_across_the_body_power_across(spec):
    """The forward kick (7 cm follow-through) takes `power`; from 45 deg on a kick takes
    `power_across`, scaled against the Table 1 it was measured with (the 5 cm follow-through
    those kicks keep); in between the ratios are blended by forward_weight. Without
    `power_across`, the flat entries of `power` serve across the body, against `table1`."""
    distance = 1.0
    forward = table1_for(spec, 0.0, distance)
    point = table1_for_distance(spec.table1, spec.power, distance)
    assert (forward.duration_s, forward.b) == pytest.approx((point.duration_s, point.b))
    across = spec.power_across
    across_point = table1_for_distance(spec.table1, across.points, distance)
    at_45 = table1_for(spec, 45.0, distance)
    own_45 = table1_for_direction(spec, 45.0)
    assert at_45.duration_s == pytest.approx(
        own_45.duration_s * across_point.duration_s / across.measured_with.duration_s)
    assert at_45.b == pytest.approx(own_45.b)  # the calibration's b is the one it keeps
    own_half = table1_for_direction(spec, 22.5)
    ratio = 0.5 * (point.duration_s / spec.table1.duration_s
                   + across_point.duration_s / across.measured_with.duration_s)
    assert table1_for(spec, 22.5, distance).duration_s == pytest.approx(own_half.duration_s * ratio)
    alone = spec.model_copy(update={"power_across": None})
    flat = table1_for_distance(spec.table1, [p for p in spec.power if p.flat], distance)
    assert table1_for(alone, 45.0, distance).duration_s == pytest.approx(
        own_45.duration_s * flat.duration_s / spec.table1.duration_s)


def test_power_across_takes_only_flat_sorted_points(tmp_path, spec):
    import yaml

    for change, expected in (({"sole_swing_deg": 10.0}, r"power_across.*points\[1\]: sets sole_swing_deg"),
                             ({"distance_m": 0.1}, "power_across.*increasing distance_m")):
        data = spec.model_dump(mode="json", exclude_none=True)
        data["power_across"]["points"][1].update(change)
        path = tmp_path / "kick.yaml"
        path.write_text(yaml.safe_dump(data))
        with pytest.raises(ConfigError, match=expected):
            load(KickSpec, path)


def test_polygon_distance():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert polygon_distance(square + [2.0, 0.0], square) == pytest.approx(1.0)
    assert polygon_distance(square + [0.5, 0.0], square) == pytest.approx(-0.5)
    cross = np.array([[0.4, -1.0], [0.6, -1.0], [0.6, 2.0], [0.4, 2.0]])  # no corner inside
    assert polygon_distance(cross, square) < 0


def test_lean_puts_the_com_over_the_support_sole(lean, body):
    planner, posture, home = lean
    assert posture.reachable
    assert body.com_xy(posture.joints, posture.pelvis) == pytest.approx(planner.com_target("left"), abs=1e-3)
    assert abs(posture.legs.left.yaw_error_rad) < 2e-3  # the pelvis yaw is consistent


def test_turned_kicking_foot_turns_the_pelvis_about_the_support_foot(lean, body):
    """The shared HipYawPitch: a turned kicking foot needs a HipYawPitch that turns the support
    leg as well; the pelvis turns so that the support foot stays as it is on the ground."""
    planner, posture, home = lean
    turned = transform(rot_z(math.radians(-30)), home[:3, 3] + [0.03, 0.0, 0.04])
    p = body.solve("left", posture.pelvis, turned, posture.joints, planner.com_target("left"),
                   4, 6)
    assert p.reachable and abs(p.legs.left.yaw_error_rad) < 2e-3
    reached = body.reached_sole(p.legs.right, p.pelvis)
    assert math.degrees(yaw_of(reached)) == pytest.approx(-30, abs=0.5)
    assert abs(math.degrees(yaw_of(p.pelvis))) > 5  # the pelvis took part of the turn


def test_anchor_keeps_the_striking_point_on_its_path_when_the_sole_tilts(lean, body, spec):
    planner, posture, home = lean
    offset = strike_point(body.soles["right"], 0.0, body.sole_thickness / 2)
    far_out = transform(np.eye(3), [0.05, -0.17, 0.035])  # flat is out of reach here
    p = body.solve("left", posture.pelvis, far_out, posture.joints, planner.com_target("left"),
                   4, 6, anchor=offset)
    reached = body.reached_sole(p.legs.right, p.pelvis)
    assert p.legs.right.tilt_error_rad > math.radians(1)
    assert (reached @ np.append(offset, 1))[:3] == pytest.approx((far_out @ np.append(offset, 1))[:3], abs=1e-3)


def test_a_solve_started_from_a_settled_pelvis_still_holds_the_anchor(lean, spec):
    """Started from a pelvis whose yaw and CoM were already right (the warm start at one of the
    planner's check points, or the executed kick's last cycle), the solve used to stop before
    moving the ankle for the anchor: the striking point then missed its path by up to 6 mm
    (side kick from #1, the sole tilted 8 deg), the joint path jumped there and back (4.5 deg
    of knee), and the planner took the jump for a joint outrunning its speed limit and slowed
    the Kick phase just after contact."""
    planner, posture, plan = _plan_at(lean, spec, (0.147, -0.052), 90.0)
    p = spec.planning
    tilts = []
    for t in plan.kick_check_ts:
        q = planner.body.solve("left", plan.kick_warm_start(t), plan.sole_on_kick_curve(t),
                               posture.joints, plan.com_target, p.com_iterations,
                               p.yaw_iterations, anchor=plan.strike_offset)
        reached = planner.body.reached_sole(q.legs.right, q.pelvis)
        strike = (reached @ np.append(plan.strike_offset, 1.0))[:3]
        assert np.linalg.norm(strike - plan.kick_curve(t)) < 5e-4, t
        tilts.append(q.legs.right.tilt_error_rad)
    assert max(tilts) > math.radians(5)  # the anchor had work to do


def test_the_anchor_does_not_add_the_legs_shortfall_to_its_next_target(lean):
    """Out of reach, the ankle target moves only by what the sole's turn asks: it used to move
    by the leg's miss as well, every iteration, and ran away from the workspace (a pose at its
    edge was then refused or not with float noise deciding). Checked with the geodesic IK
    (twist weight 1): one that weighs the twist turns the sole differently from one iteration
    to the next far out of reach, and the bound below (one turn's worth) is not its."""
    planner, posture, home = lean
    body = KickBody()
    offset = strike_point(body.soles["right"], 0.0, body.sole_thickness / 2)
    far = transform(np.eye(3), home[:3, 3] + [0.25, -0.05, 0.0])
    p = body.solve("left", posture.pelvis, far, posture.joints, planner.com_target("left"),
                   4, 6, anchor=offset)
    assert not p.reachable
    target = np.eye(4)
    target[:3] = np.asarray(p.legs.right.target).reshape(3, 4)
    asked = np.linalg.inv(p.pelvis) @ far @ body.sole_to_ankle()
    lever = float(np.linalg.norm(offset - [0.0, 0.0, -body.sole_height]))
    shift = np.linalg.norm(target[:3, 3] - asked[:3, 3])
    assert shift <= lever * p.legs.right.orientation_error_rad + 1e-3


def test_a_cross_kick_contact_at_the_edge_of_the_workspace_is_reached(lean, spec, stand_angles):
    """#2 toward +90 (bench kick): the contact pose is reachable to the micrometre, and was
    refused as 7 mm out of reach while the anchor added the leg's shortfall to its target
    (checked with the geodesic IK, twist weight 1, on which it was found)."""
    _, _, home = lean
    planner = KickPlanner(spec, KickBody(), BALL_RADIUS)
    pelvis, _ = planner.body.frames_from_joints("left", stand_angles)
    pelvis[2, 3] = spec.phases.pelvis_height_m
    posture = planner.body.solve("left", pelvis, home, stand_angles, planner.com_target("left"),
                                 spec.planning.com_iterations, spec.planning.yaw_iterations)
    robot_in_s = transform(rot_z(yaw_of(pelvis)), [pelvis[0, 3], pelvis[1, 3], 0.0])
    ball = robot_in_s @ np.array([0.15, -0.05, 0.0, 1.0])  # #2, in the robot frame
    ball[2] = BALL_RADIUS
    for nudge in (0.0, 3e-5, -3e-5, 1e-4, -1e-4):  # the old answer flipped within these
        at = ball[:3] + [nudge, nudge, 0.0]
        plan = planner._plan_with("left", home, at, math.radians(90), table1_for(spec, 90.0),
                                  math.radians(90), yaw_of(home))
        assert planner._check_contact(plan, posture.pelvis, posture.joints) is None, nudge


def test_the_inner_side_strikes_only_kicks_far_enough_to_a_side(lean, spec):
    planner, posture, home = lean
    start_yaw = yaw_of(home)
    faces = [math.radians(c) for c in spec.planning.candidate_orientations_deg]
    side_min = spec.planning.side_face_min_deg
    near, far = (start_yaw + math.radians(side_min + k) for k in (-5, 5))
    # the inner side is the right foot's left side (+90) and the left foot's right side (-90)
    assert sorted(np.degrees(planner._allowed_faces(faces, near, start_yaw, "left")).round()) \
        == [-90, 0, 180]
    assert sorted(np.degrees(planner._allowed_faces(faces, -near, -start_yaw, "right")).round()) \
        == [0, 90, 180]
    assert len(planner._allowed_faces(faces, far, start_yaw, "left")) == len(faces)

    def kick_45(ball_xy):
        return planner.plan("left", posture.pelvis, home, posture.joints,
                            np.array([*ball_xy, BALL_RADIUS]), start_yaw + math.radians(45),
                            table1_for(spec, 45.0))

    # #2 (ahead of the kicking foot): only the inner side could reach it; it is refused, saying so
    refused = kick_45((0.151, -0.10))
    assert isinstance(refused, Refusal) and "inner side" in refused.reason
    front = kick_45((0.19, -0.035))  # the ball spot for 45 deg: the front face
    assert not isinstance(front, Refusal) and front.foot_orientation == 0.0


def test_giving_up_on_a_far_pose_ends_the_iterations_and_changes_no_reachable_posture(
        lean, body, monkeypatch):
    planner, posture, home = lean
    target = planner.com_target("left")
    near = transform(rot_z(math.radians(-30)), home[:3, 3] + [0.03, 0.0, 0.04])
    plain = body.solve("left", posture.pelvis, near, posture.joints, target, 4, 6)
    given_up = body.solve("left", posture.pelvis, near, posture.joints, target, 4, 6,
                          give_up_miss_m=0.03)
    assert np.array_equal(plain.joints, given_up.joints)
    passes = []
    solve_legs = body._solve_legs
    monkeypatch.setattr(body, "_solve_legs", lambda *a: passes.append(1) or solve_legs(*a))
    far = transform(np.eye(3), home[:3, 3] + [0.25, 0.0, 0.0])  # 25 cm beyond the toes
    result = body.solve("left", posture.pelvis, far, posture.joints, target, 4, 6,
                        give_up_miss_m=0.03)
    assert not result.reachable and len(passes) == 1


def test_planner_kicks_forward_with_the_front_of_the_foot(lean, spec):
    planner, posture, home = lean
    ball = np.array([0.16, -0.10, BALL_RADIUS])
    plan = planner.plan("left", posture.pelvis, home, posture.joints, ball, 0.0, spec.table1)
    assert not isinstance(plan, Refusal), plan
    assert plan.foot_orientation == 0.0 and plan.kick == "right"
    assert plan.check_margin_m >= spec.planning.foot_clearance_m


def test_planner_refuses_with_reasons(lean, spec):
    planner, posture, home = lean
    at_support = planner.plan("left", posture.pelvis, home, posture.joints,
                              np.array([0.02, 0.0, BALL_RADIUS]), 0.0, spec.table1)
    assert isinstance(at_support, Refusal) and "support foot" in at_support.reason
    far = planner.plan("left", posture.pelvis, home, posture.joints,
                       np.array([0.8, -0.1, BALL_RADIUS]), 0.0, spec.table1)
    assert isinstance(far, Refusal) and "out of reach" in far.reason


@pytest.mark.slow
def test_a_forward_kick_in_the_simulator_from_noisy_perception():
    from sim.kick_trial import KickTrial, run_kick_trial

    result = run_kick_trial(KickTrial(ball_xy=(0.16, -0.05), direction_deg=0.0, seed=1))
    assert result["kicked"] and not result["fell"]
    assert not result["timed_out"] and result["rest_time_s"] is not None  # the ball rested
    assert abs(result["error_deg"]) < 3.0
    assert result["distance_m"] > 0.8
    assert result["contact_time_s"] < 1.5
    assert abs(result["support_slip_deg"]) < 3.0 and result["support_slip_mm"] < 10.0
    # the ball left the foot at about the foot's cruise speed (0.45 m/s planned)
    assert 0.35 < result["ball_exit_speed_mps"] < 0.6
    plan = result["plan"]
    assert plan["a_m"] > 0.0 and plan["kick_duration_s"] >= 0.3 and plan["raise_s"] >= 0.35
    assert 0.0 < plan["contact_after_s"] < plan["kick_duration_s"]


def test_the_support_slip_is_the_support_soles_move_from_the_lean_to_the_kicks_end():
    """The support sole's slide (mm) and turn (deg) between the Lean's start and the Return's
    start, read from the sole poses the trial records; the kicking sole's moves do not count,
    and a kick that never reached the Return has none."""
    from types import SimpleNamespace

    from sim.kick_trial import _support_slip

    soles = []
    for k in range(100):  # 20 ms cycles; the right sole kicks, the left supports
        t = 0.02 * k
        spin = math.radians(4.0) if t >= 1.2 else 0.0  # the support sole turns at 1.2 s
        left = np.array([0.0, 0.05 + (0.003 if t >= 1.2 else 0.0), spin])
        right = np.array([0.1 * t, -0.05, math.radians(30.0) * t])
        soles.append((t, left, right))
    log = SimpleNamespace(plan=SimpleNamespace(support="left"),
                          phases=[(0.5, "Lean"), (1.0, "Raise"), (1.3, "Kick"), (1.5, "Return")])
    slip = _support_slip(soles, log)
    assert slip["support_slip_deg"] == pytest.approx(4.0, abs=1e-6)
    assert slip["support_slip_mm"] == pytest.approx(3.0, abs=1e-6)
    log.phases = log.phases[:3]  # aborted before the Return
    assert _support_slip(soles, log) == {"support_slip_mm": None, "support_slip_deg": None}


@pytest.mark.slow
def test_a_ball_out_of_reach_is_refused_and_the_robot_stands():
    from sim.kick_trial import KickTrial, run_kick_trial

    result = run_kick_trial(KickTrial(ball_xy=(0.6, 0.0), direction_deg=0.0, seed=2))
    assert not result["kicked"] and "out of reach" in result["reason"]
    assert result["distance_m"] < 0.01 and not result["fell"]


@pytest.mark.slow
def test_a_kick_is_repeatable_with_its_seed():
    from sim.kick_trial import KickTrial, run_kick_trial

    first, second = (run_kick_trial(KickTrial(ball_xy=(0.17, -0.04), direction_deg=0.0, seed=11))
                     for _ in range(2))
    assert first == second


def test_unraise_puts_the_foot_down_before_moving_the_com(spec, body):
    from behaviors.kick.omni_kick import OmniKick

    kick = OmniKick(spec, body, BALL_RADIUS)
    share = spec.phases.unraise_foot_share
    foot, com = kick._unraise_progress(share)
    assert foot == pytest.approx(1.0) and com == 0.0
    assert kick._unraise_progress(0.5 * share)[1] == 0.0
    assert kick._unraise_progress(1.0) == pytest.approx((1.0, 1.0))


def test_a_foot_that_meets_the_ground_early_ends_its_way_down_with_the_com_move(spec, body):
    """Touchdown (the kicking sole's load) before the planned end of the foot's way down:
    the CoM starts back at once, the foot goes the rest of its way with it, both end at 1."""
    from types import SimpleNamespace

    from behaviors.kick.omni_kick import OmniKick

    kick = OmniKick(spec, body, BALL_RADIUS)
    kick.plan = SimpleNamespace(kick="right")
    share = spec.phases.unraise_foot_share
    light = SimpleNamespace(foot_load_n={"left": 50.0, "right": 0.5 * spec.phases.touchdown_load_n},
                            time_s=1.0)
    kick._watch_touchdown(light, 0.3 * share)
    assert kick._touchdown is None  # the support foot's load does not count
    early = 0.6 * share
    foot_before = kick._unraise_progress(early)[0]
    loaded = SimpleNamespace(foot_load_n={"left": 40.0, "right": spec.phases.touchdown_load_n},
                             time_s=1.2)
    kick._watch_touchdown(loaded, early)
    assert kick._touchdown == (early, pytest.approx(foot_before)) and kick.log.touchdown_s == 1.2
    assert kick._unraise_progress(early) == pytest.approx((foot_before, 0.0))
    foot, com = kick._unraise_progress(0.5 * (early + 1.0))
    assert foot_before < foot < 1.0 and 0.0 < com < 1.0
    assert kick._unraise_progress(1.0) == pytest.approx((1.0, 1.0))
    kick._watch_touchdown(SimpleNamespace(foot_load_n={"left": 0.0, "right": 99.0}, time_s=1.3),
                          0.9 * share)
    assert kick._touchdown[0] == early  # only the first touchdown counts


def test_ankle_strategy_turns_the_support_ankle_against_the_torso_tilt(spec, body):
    """A torso rolled toward -y (positive roll) tipping over the support foot: the support
    ankle roll grows, which moves the body above it back toward +y; pitch likewise."""
    from types import SimpleNamespace

    from agent.interface import JOINT_INDEX, JOINT_NAMES
    from behaviors.kick.omni_kick import OmniKick

    kick = OmniKick(spec, body, BALL_RADIUS)
    kick.support = "left"
    tilted = SimpleNamespace(orientation=SimpleNamespace(roll_pitch=(0.05, -0.02)),
                             gyro_radps=np.array([0.1, 0.0, 0.0]))
    joints = kick._ankle_strategy(np.zeros(len(JOINT_NAMES)), tilted, 1.0)
    st = spec.stability
    assert joints[JOINT_INDEX["LAnkleRoll"]] == pytest.approx(st.ankle_gain * 0.05 + st.ankle_damping_s * 0.1)
    assert joints[JOINT_INDEX["LAnklePitch"]] == pytest.approx(st.ankle_gain * -0.02)
    assert joints[JOINT_INDEX["RAnkleRoll"]] == 0.0


def test_a_shortened_curve_keeps_its_follow_through_and_foot_speed(lean, spec):
    planner = lean[0]
    t1 = spec.table1
    kept = planner._shortened(t1, 0.25)
    assert kept.a == pytest.approx(0.25 * t1.a)
    assert kept.b == t1.b  # the follow-through is kept: the foot pushes the ball through it
    assert (kept.a + kept.b) / kept.duration_s == pytest.approx((t1.a + t1.b) / t1.duration_s)
    scales = spec.planning.run_scales
    # The 45 deg kick's b is the shortest follow-through allowed: no length shortens it.
    # The forward and side kicks' are longer, and are shortened only after every run-up has
    # been tried with all of it.
    at_45 = table1_for(spec, 45.0)
    assert at_45.b == spec.planning.min_follow_through_m
    assert [(scale, kept) for scale, kept, _ in planner._curve_lengths(at_45)] == [
        (scale, True) for scale in scales]
    side = table1_for(spec, 90.0)
    for longer in (t1, side):
        assert longer.b > spec.planning.min_follow_through_m
        assert [(scale, kept) for scale, kept, _ in planner._curve_lengths(longer)] == [
            (scale, True) for scale in scales] + [(scale, False) for scale in scales if scale < 1.0]
    # held to a minimum run-up (reposition.min_run_scale), the shorter scales are left out
    held = [scale for scale, _, _ in planner._curve_lengths(side, min_run_scale=0.5)]
    assert held and min(held) == 0.5 and set(held) == {s for s in scales if s >= 0.5}
    short = planner._shortened(side, 0.25, follow_through=False)
    assert short.a == pytest.approx(0.25 * side.a)
    assert short.b == pytest.approx(spec.planning.min_follow_through_m)
    # no length goes below min_follow_through_m: a kick that fits only so is refused
    assert min(t.b for table in (t1, side) for _, _, t in planner._curve_lengths(table)) \
        == pytest.approx(spec.planning.min_follow_through_m)
    speed = (side.a + side.b) / side.duration_s
    assert (short.a + short.b) / short.duration_s == pytest.approx(speed) or \
        short.duration_s == pytest.approx(min(side.duration_s, spec.planning.min_kick_duration_s))


def test_bench_kick_trials_use_the_trial_settings_of_the_given_bench_config(tmp_path):
    import yaml

    from configs import load
    from sim.benchmarks.kick import jobs_for
    from sim.kick_trial import BENCH_CONFIG, KickBenchSpec, KickTrial, trial_settings

    data = yaml.safe_load(BENCH_CONFIG.read_text())
    data["trial"]["timeout_s"] = 3.0
    data["directions_deg"] = [0]
    path = tmp_path / "bench.yaml"
    path.write_text(yaml.safe_dump(data))
    jobs = jobs_for(load(KickBenchSpec, path), seed=0, trials=1, params=None, bench_config=path)
    assert {job["trial"]["bench_config"] for job in jobs} == {str(path)}
    assert len(jobs) == len(data["positions"])
    assert trial_settings(KickTrial(**jobs[0]["trial"])).timeout_s == 3.0
    assert trial_settings(KickTrial((0.15, -0.05), 0.0)).timeout_s == load(
        KickBenchSpec, BENCH_CONFIG).trial.timeout_s


def test_a_trial_that_ends_at_its_timeout_says_so(tmp_path):
    """A trial stopped by the bench config's timeout_s before its ball rested is flagged: its
    distance may be short (a ball still rolling)."""
    import yaml

    from sim.kick_trial import BENCH_CONFIG, KickTrial, run_kick_trial

    data = yaml.safe_load(BENCH_CONFIG.read_text())
    data["trial"]["timeout_s"] = 1.0  # before the kick's contact (about 1.2 s)
    path = tmp_path / "bench.yaml"
    path.write_text(yaml.safe_dump(data))
    result = run_kick_trial(KickTrial((0.15, -0.05), 0.0, bench_config=str(path)))
    assert result["timed_out"] and result["rest_time_s"] is None


def test_the_benchmarks_count_and_warn_of_trials_that_timed_out(capsys):
    from sim.kick_trial import count_timed_out, warn_timed_out

    results = [{"timed_out": True}, {"timed_out": False}, {}, {"timed_out": True}]
    assert count_timed_out(results) == 2
    warn_timed_out(2)
    assert "warning: 2 trials ended at the timeout" in capsys.readouterr().out
    warn_timed_out(0)
    assert capsys.readouterr().out == ""


def test_changed_kick_parameter_files_load_as_written_and_are_removed_after_use(spec):
    """The benchmarks and the optimiser hand trials changed kick parameters as files; they
    used to stay in the temporary directory, one per curve, duration or rollout."""
    from pathlib import Path

    from sim.kick_trial import kick_params_files

    changed = spec.model_copy(update={"curve": "linear"})
    with kick_params_files() as write:
        paths = [Path(write(spec)), Path(write(changed))]
        assert paths[0] != paths[1]
        assert load(KickSpec, paths[1]) == changed
    assert not any(path.exists() for path in paths) and not paths[0].parent.exists()


def test_the_sensitivity_benchmarks_fixed_kick_loads_as_written():
    """bench sensitivity hands its trials a changed kick file; it must pass the checks on
    loading (the 25th session's min_run_scale check refused it, and no test saw it)."""
    from sim.benchmarks.sensitivity import fixed_kick_spec
    from sim.kick_trial import kick_params_files

    fixed = fixed_kick_spec()
    with kick_params_files() as write:
        assert load(KickSpec, write(fixed)) == fixed
    assert fixed.planning.run_scales == [1.0] and not fixed.reposition.enabled


def _plan_at(lean, spec, ball_s, direction_deg, distance_m=None, table1=None):
    """A plan (which must not be refused) for the ball at `ball_s` (S, m) toward
    `direction_deg`, with Table 1 as configured for it unless `table1` is given."""
    planner, posture, home = lean
    if table1 is None:
        table1 = table1_for(spec, direction_deg, distance_m)
    plan = planner.plan("left", posture.pelvis, home, posture.joints,
                        np.array([*ball_s, BALL_RADIUS]), math.radians(direction_deg), table1)
    assert not isinstance(plan, Refusal), plan
    return planner, posture, plan


def test_the_kick_phase_is_slowed_to_the_joints_speed_limits(lean, spec):
    """Across the body in a fast kick (1.4 m asked) the hip and ankle rolls would be asked for
    more than their 4.2 rad/s; the planner slows the Kick phase until they are not."""
    planner, posture, plan = _plan_at(lean, spec, (0.16, -0.07), 60.0, 1.4)
    limits = spec.planning.joint_speed_fraction * planner.body.model.max_velocity
    assert np.all(planner.kick_joint_speeds(plan, posture.joints) <= 1.02 * limits)
    asked = table1_for(spec, 60.0, 1.4).duration_s
    assert plan.table1.duration_s > 1.2 * asked and any("slowed" in n for n in plan.notes)
    fitted = plan.table1, plan.kick_timing
    plan.table1 = plan.table1.model_copy(update={"duration_s": asked})
    plan.kick_timing = KickTiming.of_time_law(spec.time_law, ramp=spec.cruise_ramp)
    try:
        rushed = planner.kick_joint_speeds(plan, posture.joints)
        assert np.any(rushed > limits)
    finally:
        plan.table1, plan.kick_timing = fitted
    # Only where a joint needs it: the phase is shorter than the time law stretched evenly
    # until its fastest joint keeps to its limit, and part of the curve runs as asked.
    assert plan.table1.duration_s < 0.95 * asked * float(np.max(rushed / limits))
    law = KickTiming.of_time_law(spec.time_law, ramp=spec.cruise_ramp)
    u = plan.kick_timing.parameters
    ratios = (np.diff(plan.kick_timing.fractions) * plan.table1.duration_s
              / np.diff([law.fraction_at(float(x)) * asked for x in u]))
    assert ratios.min() == pytest.approx(1.0, abs=0.02) and ratios.max() > 1.2


def test_largest_slowdown_finds_the_stretch_of_curve_run_slowest():
    """One interval run 5 times slower than asked, the others as asked: 5, there."""
    asked = KickTiming(np.linspace(0.0, 1.0, 5), np.linspace(0.0, 1.0, 5))
    taken = np.array([0.25, 0.25, 1.25, 0.25])  # seconds per interval; asked: 0.25 each
    slowed = KickTiming(np.concatenate([[0.0], np.cumsum(taken)]) / taken.sum(), np.linspace(0.0, 1.0, 5))
    slowdown, where = largest_slowdown(slowed, float(taken.sum()), asked, 1.0)
    assert slowdown == pytest.approx(5.0) and where == pytest.approx(0.625)


def test_the_kick_keeps_its_time_law_where_no_joint_limit_binds(lean, spec):
    """A slow kick (1 s) asks no joint for its limit: the timing is the time law's, and the
    planned contact comes when the time law reaches the contact's curve parameter."""
    planner, posture, home = lean
    table1 = table1_for(spec, 0.0).model_copy(update={"duration_s": 1.0})
    plan = planner.plan("left", posture.pelvis, home, posture.joints,
                        np.array([0.16, -0.09, BALL_RADIUS]), 0.0, table1)
    assert not isinstance(plan, Refusal), plan
    assert plan.table1.duration_s == pytest.approx(1.0)
    for s in (0.1, 0.3, 0.5, 0.7, 0.9):
        assert plan.kick_parameter(s) == pytest.approx(
            time_law(spec.time_law, s, spec.cruise_ramp), abs=1e-4)
    assert plan.contact_time_s() == pytest.approx(
        inverse_time_law(spec.time_law, plan.contact_fraction, ramp=spec.cruise_ramp), abs=1e-3)


@pytest.mark.parametrize("ball_s, direction_deg, distance_m", [
    ((0.15, -0.10), 0.0, None),   # the default forward kick from #2
    ((0.15, -0.02), 90.0, None),  # the side kick from its ball spot
    ((0.15, -0.10), 0.0, 2.9),    # the far kick
])
def test_the_configured_kicks_meet_the_ball_while_the_foot_cruises(lean, spec, ball_s,
                                                                   direction_deg, distance_m):
    """The cruise law holds the foot's speed only between its ramps: the planned contact
    (with the Kick phase as fitted to the joints' speed limits) falls there, a tenth of the
    phase in from either ramp (a ball 1 cm nearer or farther moves it by 0.06 to 0.12)."""
    _, _, plan = _plan_at(lean, spec, ball_s, direction_deg, distance_m)
    ramp = spec.cruise_ramp
    contact = plan.kick_timing.fraction_at(plan.contact_fraction)
    assert ramp + 0.1 < contact < 1.0 - ramp - 0.1


@pytest.mark.parametrize("ball_s, direction_deg", [
    ((0.15, -0.10), 0.0),      # forward from #2
    ((0.147, -0.052), 90.0),   # across the body from #1 (between the feet)
    ((0.152, -0.052), 90.0),
    ((0.15, -0.02), 90.0),     # the side kick's ball spot
])
def test_the_foot_keeps_its_speed_while_it_pushes_the_ball(lean, spec, ball_s, direction_deg):
    """The ball stays on the foot for 20 to 40 ms (bench kick's contacts, physics steps of
    5 ms): the planned striking point must not slow down over that time after contact. The
    side kick from #1 was slowed there (to 0.22 to 0.35 m/s from 0.46), the ball left the
    foot early, was struck again as the foot sped up, and went 0.3 to 1.3 m from the same
    cell; the slowdown was the joint path's jump where a solve had stopped early."""
    _, _, plan = _plan_at(lean, spec, ball_s, direction_deg)
    at_contact = _contact_speed(plan)
    contact_s = plan.kick_timing.fraction_at(plan.contact_fraction) * plan.table1.duration_s
    for after_s in (0.01, 0.02, 0.03, 0.04):
        assert _speed_at(plan, contact_s + after_s) > 0.95 * at_contact, after_s


def test_kick_timing_maps_fractions_to_curve_parameters_and_back():
    timing = KickTiming(np.array([0.0, 0.5, 1.0]), np.array([0.0, 0.2, 1.0]))
    assert timing.parameter_at(0.25) == pytest.approx(0.1)
    assert timing.parameter_at(0.75) == pytest.approx(0.6)
    assert timing.fraction_at(0.6) == pytest.approx(0.75)
    assert timing.fraction_at(timing.parameter_at(0.3)) == pytest.approx(0.3)


@pytest.mark.parametrize("ball_s, direction_deg", [((0.15, -0.06), 0.0), ((0.147, -0.052), 90.0)])
def test_kick_postures_do_not_flip_between_neighbouring_curve_points(lean, spec, ball_s,
                                                                    direction_deg):
    """Where the kicking leg works at a joint limit (the curve's start for a ball between the
    feet), solving each posture from the previous one's pelvis flipped the knee by 16 deg
    every step; from kick_warm_start the joint path is continuous (and was not at the check
    points, where the solve stopped before the anchor held: 4.5 deg of knee at the side
    kick's, see test_a_solve_started_from_a_settled_pelvis_still_holds_the_anchor)."""
    planner, posture, plan = _plan_at(lean, spec, ball_s, direction_deg)
    p = spec.planning
    path = [planner.body.solve("left", plan.kick_warm_start(t), plan.sole_on_kick_curve(t),
                               posture.joints, planner.com_target("left"), p.com_iterations,
                               p.yaw_iterations, anchor=plan.strike_offset).joints
            for t in np.linspace(0.0, 1.0, 81)]
    steps = np.degrees(np.abs(np.diff(np.array(path), axis=0))).max(axis=1)
    assert steps.max() < 2.5 * np.median(steps), np.round(steps, 1)  # no jump


@pytest.mark.parametrize("support, sign", [("left", 1.0), ("right", -1.0)])
def test_the_aim_offset_aims_the_kick_less_far_toward_the_support_foot(spec, body, support, sign):
    from behaviors.kick.omni_kick import OmniKick

    kick = OmniKick(spec, body, BALL_RADIUS)
    kick.support, kick.robot_in_s = support, transform(rot_z(0.1), [0.0, 0.05, 0.0])
    kick.direction_robot = sign * math.radians(45.0)
    kick.table1 = spec.table1.model_copy(update={"aim_offset_deg": 2.0})
    assert kick._direction_in_s() == pytest.approx(sign * math.radians(43.0) + 0.1)
    kick.table1 = spec.table1.model_copy(update={"aim_offset_deg": 0.0})
    assert kick._direction_in_s() == pytest.approx(sign * math.radians(45.0) + 0.1)


def _kick_in_phase(spec, body, posture, plan, phase: Phase, planner=None):
    """An OmniKick in `phase` of `plan`, left foot supporting from the `lean` posture (no start
    needed: the set-up start() and the Lean phase would make)."""
    from behaviors.kick.omni_kick import OmniKick

    kick = OmniKick(spec, body, BALL_RADIUS)
    kick.plan, kick.lean, kick.support = plan, posture, "left"
    kick.start_joints = posture.joints
    kick.com_target = (planner or KickPlanner(spec, body, BALL_RADIUS)).com_target("left")
    kick.phase = phase
    return kick


@pytest.mark.parametrize("phase_name", ["RAISE", "RETURN"])
def test_raise_and_return_postures_do_not_depend_on_the_last_cycles_pelvis(lean, spec, body,
                                                                          phase_name):
    """Solved from the last cycle's pelvis, the held pose at the curve start flipped between
    two solutions every cycle (HipYawPitch by 17 deg); the pelvis each posture is solved
    from now depends on its phase fraction only (HipYawPitch's window on the last cycle's
    value is tested apart)."""
    planner, posture, plan = _plan_at(lean, spec, (0.15, -0.06), 0.0)
    kick = _kick_in_phase(spec, body, posture, plan, getattr(Phase, phase_name), planner)
    kick.home = lean[2]
    answers = []
    for turn in (0.0, math.radians(10.0)):
        last = posture.pelvis.copy()
        last[:3, :3] = last[:3, :3] @ rot_z(turn)
        last[:2, 3] += [0.01 * math.cos(turn), 0.01]
        kick._last_pelvis = last
        kick._hip_yaw_pitch_history = []  # no motor-speed window: the pelvis alone is tested
        answers.append(kick._posture(0.9).joints)
    assert np.allclose(answers[0], answers[1])


@pytest.mark.parametrize("ball_s, direction_deg", [((0.16, -0.07), 60.0), ((0.20, -0.05), 45.0),
                                                  ((0.15, -0.06), 90.0), ((0.10, -0.10), 90.0)])
def test_the_contact_precheck_drops_only_candidates_the_full_check_drops(lean, spec, monkeypatch,
                                                                          ball_s, direction_deg):
    """The planner drops a face and striking point whose contact pose fails before checking
    its curves at every scale; the plan (or refusal) must be the one the full check gives."""
    planner, posture, home = lean

    def plan():
        return planner.plan("left", posture.pelvis, home, posture.joints,
                            np.array([*ball_s, BALL_RADIUS]), math.radians(direction_deg),
                            table1_for(spec, direction_deg))

    def summary(result):
        if isinstance(result, Refusal):
            return "refused"
        t1 = result.table1
        return (round(math.degrees(result.foot_orientation)), t1.strike_shift_m,
                round(t1.a, 6), round(t1.b, 6), round(t1.duration_s, 6))

    pruned = summary(plan())
    monkeypatch.setattr(KickPlanner, "_check_contact", lambda self, *args: None)
    assert pruned == summary(plan())


@pytest.mark.parametrize("ball_s, direction_deg, fewer", [((0.30, -0.12), 90.0, True),
                                                          ((0.25, 0.05), 0.0, False)])
def test_contact_poses_beyond_reach_of_a_far_miss_are_refused_as_a_solve_would(
        lean, spec, monkeypatch, ball_s, direction_deg, fewer):
    """A contact pose near one whose solve gave up in its first pass is refused unsolved;
    the plan or refusal, reasons included, is the one that solving every pose gives. (Far
    ahead every contact pose is given up so; at (0.25, 0.05) the poses go out of reach only
    as the pelvis is corrected, and all are solved.)"""
    planner, posture, home = lean
    checks = []
    check_poses = KickPlanner._check_poses
    monkeypatch.setattr(KickPlanner, "_check_poses",
                        lambda self, *a, **k: checks.append(1) or check_poses(self, *a, **k))

    def plan():
        checks.clear()
        result = planner.plan("left", posture.pelvis, home, posture.joints,
                              np.array([*ball_s, BALL_RADIUS]), math.radians(direction_deg),
                              table1_for(spec, direction_deg))
        if isinstance(result, Refusal):
            return result.reason, len(checks)
        return (result.foot_orientation, result.table1, result.notes,
                result.kick_curve(0.5).tolist()), len(checks)

    pruned, pruned_checks = plan()
    monkeypatch.setattr(KickPlanner, "_beyond_reach", lambda self, *a: False)
    solved, solved_checks = plan()
    assert pruned == solved
    assert pruned_checks < solved_checks / 3 if fewer else pruned_checks == solved_checks


@pytest.fixture(scope="module")
def near_ball_plan(lean, spec):
    """Between the feet toward +60 no raise route keeps ball_margin_m: the plan passes the
    ball with foot_clearance_m."""
    return _plan_at(lean, spec, (0.14, -0.06), 60.0)[2]


def test_a_raise_route_that_failed_for_no_ball_reason_is_not_solved_again(lean, spec,
                                                                          near_ball_plan,
                                                                          monkeypatch):
    """A route that failed at ball_margin_m for another reason than the ball fails at
    foot_clearance_m too and is not solved again; one that touched the ball is. The checks
    are stand-ins here: the first route is out of reach, the others touch the ball at the
    larger margin, and at the smaller the second passes."""
    planner, posture, _ = lean
    p = spec.planning
    solved = []

    def check_poses(self, plan, poses, *args, ball_margin_m=None, **kwargs):
        route = tuple(np.round(plan.raise_curve.points, 12).ravel())
        solved.append((route, ball_margin_m))
        order = [r for r, _ in dict.fromkeys(solved)]
        if order.index(route) == 0:
            return "point 3 is out of the leg's reach", posture.pelvis, 0.0
        if ball_margin_m == p.ball_margin_m or order.index(route) > 1:
            return "point 5 would touch the ball before the kick", posture.pelvis, 0.0
        return None, posture.pelvis, 0.02

    monkeypatch.setattr(KickPlanner, "_check_poses", check_poses)

    def route():
        solved.clear()
        plan = copy.deepcopy(near_ball_plan)
        start, end = plan.raise_curve(0.0), plan.sole_on_kick_curve(0.0)[:3, 3]
        problem, _, _ = planner._route(plan, "raise", start, end, posture.pelvis,
                                       posture.joints, [0.0] * len(plan.kick_check_ts),
                                       [(0.0, 0.0)])
        return problem, plan.raise_ball_margin_m, plan.raise_curve.points.tolist()

    skipped = route()
    first_route = solved[0][0]
    assert [m for r, m in solved if r == first_route] == [p.ball_margin_m]
    assert skipped[0] is None and skipped[1] == p.foot_clearance_m
    monkeypatch.setattr(KickPlanner, "_fails_at_any_margin", staticmethod(lambda *a: None))
    assert route() == skipped
    # solved again at the smaller margin (and here where a later route doubles it, too)
    assert [m for r, m in solved if r == first_route][-1] == p.foot_clearance_m


def test_a_pose_is_beyond_reach_only_turned_alike_and_nearer_than_the_miss_less_the_give_up(
        lean, spec):
    planner = lean[0]
    give_up = spec.planning.give_up_miss_m
    checked = transform(rot_z(0.3), [0.1, -0.1, 0.05])
    misses = [(checked, give_up + 0.02)]
    near = transform(rot_z(0.3), [0.1, -0.1, 0.05 + 0.019])
    assert planner._beyond_reach(near, misses)
    farther = transform(rot_z(0.3), [0.1, -0.1 + 0.021, 0.05])
    assert not planner._beyond_reach(farther, misses)
    turned = transform(rot_z(0.31), [0.1, -0.1, 0.05])
    assert not planner._beyond_reach(turned, misses)
    assert not planner._beyond_reach(near, [(checked, give_up)])


def test_striking_points_a_face_puts_at_one_place_are_planned_once(lean, spec, monkeypatch):
    """The heel's striking point is not shifted: its three shifts make one plan per length."""
    planner, posture, home = lean
    routed = []
    check = KickPlanner._check_and_route
    monkeypatch.setattr(KickPlanner, "_check_and_route", lambda self, plan, *a: routed.append(
        (plan.table1.a, plan.table1.b, plan.foot_orientation, *plan.strike_offset)) or
        check(self, plan, *a))
    monkeypatch.setattr(KickPlanner, "_check_contact", lambda self, *a: None)
    result = planner.plan("left", posture.pelvis, home, posture.joints,
                          np.array([0.02, -0.25, BALL_RADIUS]), math.radians(-170.0),
                          table1_for(spec, -170.0))
    heel = [r for r in routed if math.isclose(abs(r[2]), math.pi)]
    assert heel and len(heel) == len(set(heel)), result
    assert len(routed) == len(set(routed))


@pytest.mark.parametrize("direction_deg", [0.0, 45.0, -90.0, 150.0])
def test_the_sole_swing_keeps_the_striking_face_pointing_at_the_target(direction_deg):
    d = math.radians(direction_deg)
    normal = np.array([math.cos(d), math.sin(d), 0.0])
    for angle in (-0.5, 0.2, 0.6):
        swung = swing_rotation(d, angle) @ normal
        assert math.atan2(swung[1], swung[0]) == pytest.approx(d)
        assert swung[2] == pytest.approx(-math.sin(angle))  # the face's top leads: it looks down
    front = swing_rotation(0.0, 0.3) @ np.array([1.0, 0.0, 0.0])
    assert front[2] < 0  # a front kick swings toes down before contact


def _contact_speed(plan):
    """Speed (m/s) of the striking point at contact, through the plan's timing."""
    return _speed_at(plan, plan.kick_timing.fraction_at(plan.contact_fraction)
                     * plan.table1.duration_s)


def _speed_at(plan, time_s: float) -> float:
    """Speed (m/s) of the striking point `time_s` into the Kick phase, as the plan times it."""
    h = 1e-3
    s = time_s / plan.table1.duration_s
    step = np.linalg.norm(plan.kick_curve(plan.kick_parameter(s + h))
                          - plan.kick_curve(plan.kick_parameter(s - h)))
    return step / (2 * h * plan.table1.duration_s)


def test_the_sole_swing_lets_the_foot_strike_faster_within_the_joint_speed_limits(lean, spec):
    """Flat, the ankle must turn as fast as hip and knee together and binds first; swung, the
    Kick phase planned as fast as the joints allow strikes at least a quarter faster. The sole
    is flat at contact, turned by the swing elsewhere, and the Raise and Return phases join
    the kick curve's orientation without a jump."""
    planner, posture, home = lean
    speeds = {}
    for swing in (0.0, 30.0):
        t1 = table1_for(spec, 0.0).model_copy(update={"duration_s": 0.1, "sole_swing_deg": swing})
        # (0.14 m ahead and 7 cm outward, where the flat kick's curve keeps half its run-up:
        # at 6 cm, since the joint-speed fit solves the executed kick's branch (6224cfa), it
        # is shortened to 35 %, a run-up too short to reach the phase's speed, since
        # shortening keeps the follow-through)
        plan = planner.plan("left", posture.pelvis, home, posture.joints,
                            np.array([0.14, -0.07, BALL_RADIUS]), 0.0, t1)
        assert not isinstance(plan, Refusal), plan.reason
        if swing == 0.0:
            assert plan.table1.a >= 0.5 * t1.a - 1e-9
        speeds[swing] = _contact_speed(plan)
    assert speeds[30.0] > 1.25 * speeds[0.0], speeds
    contact = plan.sole_on_kick_curve(plan.contact_fraction)
    assert np.allclose(contact[:3, 2], [0.0, 0.0, 1.0])  # flat
    start = plan.sole_on_kick_curve(0.0)
    tilt = math.degrees(math.acos(start[2, 2]))
    assert tilt == pytest.approx(30.0 * plan.contact_fraction, abs=1e-6)
    assert np.allclose(plan.sole_on_raise_curve(1.0)[:3, :3], start[:3, :3], atol=1e-9)
    assert np.allclose(plan.sole_on_return_curve(0.0)[:3, :3],
                       plan.sole_on_kick_curve(1.0)[:3, :3], atol=1e-9)
    assert np.allclose(plan.sole_on_raise_curve(0.0)[:3, 2], [0.0, 0.0, 1.0])


def test_the_raise_keeps_its_margin_from_the_ball_where_a_route_can(lean, spec):
    """Between the feet toward +90 the diagonal raise passed the ball with 8 mm to spare and
    clipped it in execution; the planner prefers a route that keeps ball_margin_m."""
    planner, posture, plan = _plan_at(lean, spec, (0.154, -0.052), 90.0)
    home = plan.sole_on_raise_curve(0.0)
    margin = spec.planning.ball_margin_m
    assert margin > spec.planning.foot_clearance_m
    for t in np.linspace(0.0, 1.0, 41):
        assert not planner._touches_ball(plan, plan.sole_on_raise_curve(float(t)), home, margin)
    # 1 cm nearer the support foot the ball is still kicked
    _plan_at(lean, spec, (0.144, -0.052), 90.0)


def test_where_no_route_keeps_the_ball_margin_the_plan_passes_with_foot_clearance(
        spec, near_ball_plan):
    assert near_ball_plan.raise_ball_margin_m == spec.planning.foot_clearance_m


def test_bench_path_pools_the_kicks_samples_into_one_rms():
    from sim.benchmarks.path import tracking_errors_mm

    planned = np.zeros((4, 3))
    off_1mm, off_3mm = planned + [0.001, 0.0, 0.0], planned + [0.0, 0.0, 0.003]
    kicks = [{"planned_m": planned, "executed_m": off_1mm},
             {"planned_m": planned, "executed_m": off_3mm},
             {"planned_m": [], "executed_m": []}]  # refused: no samples
    errors = tracking_errors_mm(kicks)
    assert errors["rms_by_kick"] == [1.0, 3.0]
    assert errors["rms"] == pytest.approx(math.sqrt((1.0 + 9.0) / 2), abs=0.01)
    assert errors["max"] == pytest.approx(3.0)
    assert tracking_errors_mm(kicks[2:]) == {}


def test_an_aborted_kick_does_not_count_its_grounded_foot_as_a_touchdown(spec, body):
    from types import SimpleNamespace

    from behaviors.kick.omni_kick import OmniKick

    kick = OmniKick(spec, body, BALL_RADIUS)
    kick.plan = SimpleNamespace(kick="right")
    kick.log.aborted = "the ball moved out of reach"
    world = SimpleNamespace(foot_load_n={"left": 30.0, "right": 25.0}, time_s=2.0)
    kick._watch_touchdown(world, 0.0)
    assert kick._touchdown is None and kick.log.touchdown_s is None


def test_the_aim_offset_is_interpolated_by_direction_and_set_by_the_far_kick(spec):
    """Fitted on the flat-sole kick: the far kick's power entry sets its own (0), outward
    kicks have none, and between the entries it is interpolated."""
    at = {e.inward_deg: e.aim_offset_deg for e in spec.table1_by_direction}
    assert table1_for_direction(spec, 0.0).aim_offset_deg == spec.table1.aim_offset_deg
    assert table1_for_direction(spec, 45.0).aim_offset_deg == pytest.approx(at[45])
    assert table1_for_direction(spec, 67.5).aim_offset_deg == pytest.approx(0.5 * (at[45] + at[90]))
    assert table1_for_direction(spec, -60.0).aim_offset_deg == pytest.approx(at[-45])
    assert table1_for(spec, 0.0, 1.0).aim_offset_deg == pytest.approx(spec.table1.aim_offset_deg)
    far = spec.power[-1]
    assert table1_for(spec, 0.0, far.distance_m).aim_offset_deg == pytest.approx(far.aim_offset_deg)


def test_the_raise_anchor_weight_eases_from_the_ankle_to_the_striking_point():
    assert raise_anchor_weight(0.0, 0.6) == 0.0
    assert raise_anchor_weight(0.6, 0.6) == 0.0
    assert raise_anchor_weight(0.8, 0.6) == pytest.approx(0.5)
    assert raise_anchor_weight(1.0, 0.6) == pytest.approx(1.0)
    weights = [raise_anchor_weight(t, 0.6) for t in np.linspace(0.0, 1.0, 21)]
    assert np.all(np.diff(weights) >= 0.0)


def test_an_anchor_weight_of_zero_holds_the_ankle_as_no_anchor_does(lean, spec):
    planner, posture, plan = _plan_at(lean, spec, (0.16, -0.05), 0.0)
    p = spec.planning
    sole = plan.sole_on_kick_curve(0.0)
    args = ("left", posture.pelvis, sole, posture.joints, planner.com_target("left"),
            p.com_iterations, p.yaw_iterations)
    free = planner.body.solve(*args)
    held = planner.body.solve(*args, anchor=plan.strike_offset, anchor_weight=0.0)
    full = planner.body.solve(*args, anchor=plan.strike_offset)
    assert np.allclose(held.joints, free.joints, atol=1e-9)
    assert not np.allclose(full.joints, free.joints, atol=1e-4)  # the anchor does matter here


def test_a_long_carry_takes_longer_than_raise_s_at_the_carry_speed(lean, spec):
    """The forward kick's carry (about 9 cm) fits raise_s; the side kick's from between the
    feet (17 cm, sideways first, then forward) is slowed to carry_speed_mps, and the kick
    executes the Raise it planned."""
    _, posture, forward = _plan_at(lean, spec, (0.15, -0.10), 0.0)
    assert forward.raise_s == spec.phases.raise_s
    planner, posture, across = _plan_at(lean, spec, (0.15, -0.05), 90.0)
    points = np.array([across.raise_curve(t) for t in np.linspace(0.0, 1.0, 400)])
    length = float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))
    assert across.raise_s == pytest.approx(length / spec.phases.carry_speed_mps, rel=0.01)
    assert across.raise_s > 1.3 * spec.phases.raise_s
    kick = _kick_in_phase(spec, planner.body, posture, across, Phase.RAISE, planner)
    assert kick._duration(Phase.RAISE) == pytest.approx(across.raise_s + spec.phases.raise_hold_s)


def test_a_rolling_ball_is_planned_for_where_it_will_be_at_the_plans_own_contact(
        lean, spec, body, monkeypatch):
    """The first plan predicts the ball with a 0.35 s Raise; the side kick from #1 plans a
    longer one, so a rolling ball is planned for again where it will be at that plan's own
    contact time. A ball at rest is not."""
    from types import SimpleNamespace

    planner, posture, plan = _plan_at(lean, spec, (0.15, -0.05), 90.0)
    kick = _kick_in_phase(spec, body, posture, None, Phase.LEAN, planner)
    kick.table1, kick._time_s, kick._phase_start = table1_for(spec, 90.0), 0.0, 0.0
    assumed, own = kick._time_to_contact(), kick._time_to_contact(plan)
    assert own > assumed + 0.1
    speed, asked = 0.3, []
    monkeypatch.setattr(kick, "_ball_in_s", lambda world, ahead_s: np.array(
        [0.15 + speed * ahead_s, -0.05, BALL_RADIUS]))
    held = []
    monkeypatch.setattr(kick, "_plan_for", lambda ball, min_run_scale=None: held.append(
        min_run_scale) or asked.append(ball) or "planned again")
    rolling = SimpleNamespace(ball=SimpleNamespace(speed=speed))
    assert kick._on_its_own_timing(rolling, plan, assumed, 0.5) == "planned again"
    assert asked[0][0] == pytest.approx(0.15 + speed * own)
    assert held == [0.5]  # planned again with the first plan's minimum run-up
    asked.clear()
    at_rest = SimpleNamespace(ball=SimpleNamespace(speed=0.01))
    assert kick._on_its_own_timing(at_rest, plan, assumed) is plan and not asked


def _executed_raise_soles(planner, spec, posture, plan, ts):
    """The kicking soles (S) that OmniKick commands in its Raise phase where it is at raise
    curve parameters `ts` (left foot supporting, as after the `lean` fixture)."""
    kick = _kick_in_phase(spec, planner.body, posture, plan, Phase.RAISE, planner)
    carry = plan.raise_s / (plan.raise_s + spec.phases.raise_hold_s)
    soles = []
    for t in ts:
        kick._hip_yaw_pitch_history = []  # each point as the planner checks it, on its own
        executed = kick._posture(carry * inverse_time_law("smoothstep", float(t)))
        soles.append(planner.body.reached_sole(executed.legs.right, executed.pelvis))
    return soles


@pytest.mark.parametrize("ahead, inward, direction_deg",
                         [(0.14, 0.04, 60.0), (0.14, 0.05, 60.0), (0.15, 0.04, 90.0)])
def test_the_raise_is_executed_as_it_was_checked(lean, spec, ahead, inward, direction_deg):
    """Where the planner checked the Raise against the ball, OmniKick must put the foot where
    the check did: checked with the ankle on the raise curve but executed held by the
    striking point, a route over a ball just ahead of the toes passed the check and the
    executed foot, 10 mm nearer, clipped the ball (bench kick seed 2, #1 toward -90; balls just
    ahead of the toes here, for the right foot). Executed held by the striking point all the
    way, each of these comes nearer the ball than checked at 1 to 6 of the check points."""
    planner, posture, home = lean
    ball = np.array([home[0, 3] + ahead, home[1, 3] + inward, BALL_RADIUS])
    plan = planner.plan("left", posture.pelvis, home, posture.joints, ball,
                        math.radians(direction_deg), table1_for(spec, direction_deg))
    assert not isinstance(plan, Refusal), plan
    start = plan.sole_on_raise_curve(0.0)
    ts = np.linspace(0.0, 1.0, spec.planning.path_check_points)  # where the planner checks
    checked = [planner._touches_ball(plan, sole, start, plan.raise_ball_margin_m)
               for sole in _executed_raise_soles(planner, spec, posture, plan, ts)]
    assert not any(checked), np.flatnonzero(checked)


def test_a_carried_foot_may_fall_short_of_its_route_by_carry_miss_m_only(lean, spec):
    """The Raise and Return may end a little short of their route (the IK's nearest pose,
    whose clearances are checked); the kick curve and the support foot may not."""
    planner, posture, plan = _plan_at(lean, spec, (0.16, -0.05), 0.0)
    p = spec.planning
    start = plan.sole_on_kick_curve(0.0)

    def miss_at(dx: float) -> tuple[float, np.ndarray]:
        sole = start.copy()
        sole[0, 3] += dx
        solved = planner.body.solve("left", posture.pelvis, sole, posture.joints,
                                    planner.com_target("left"), p.com_iterations,
                                    p.yaw_iterations)
        return solved.legs.right.position_error_m, sole

    lo, hi = 0.0, 0.3  # the forward edge of the reach, by bisection
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if miss_at(mid)[0] < 1e-6 else (lo, mid)
    miss, beyond = miss_at(hi + 0.005)
    assert 0.002 < miss < p.carry_miss_m
    check = dict(on_kick_curve=False, miss_m=p.carry_miss_m)
    reach = "out of the leg's reach"
    problem, _, _ = planner._check_poses(plan, [beyond], posture.pelvis, posture.joints, **check)
    assert problem is None or reach not in problem
    problem, _, _ = planner._check_poses(plan, [beyond], posture.pelvis, posture.joints,
                                         on_kick_curve=False)
    assert problem is not None and reach in problem


CYCLE_S = 0.02  # the agent's cycle (configs/sim.yaml)


def _hip_yaw_pitch_steps(planner, spec, posture, plan, phase, windowed: bool,
                         signed: bool = False) -> np.ndarray:
    """HipYawPitch's change (rad) from cycle to cycle of `phase` as OmniKick commands it
    (its size, or with `signed` the change itself)."""
    from behaviors.kick.omni_kick import HIP_YAW_PITCH

    kick = _kick_in_phase(spec, planner.body, posture, plan, phase, planner)
    if not windowed:
        kick._hip_yaw_pitch_window = lambda: None
    cycles = int(round(kick._duration(phase) / CYCLE_S))
    angles = []
    for k in range(cycles + 1):
        kick._time_s = k * CYCLE_S
        angles.append(kick._posture(k / cycles).joints[HIP_YAW_PITCH])
    steps = np.diff(angles)
    return steps if signed else np.abs(steps)


def _cross_kick(lean, spec):
    """A demanding cross kick: toward +60 deg, the ball 16 cm ahead of the kicking foot and 6
    cm toward the support foot. The planner refuses it with the configured Table 1 (b 5.7 cm
    at 60 deg, shortened to 5 cm at the least); here Table 1's own b is set to 3.5 cm, which
    the planner keeps, and the whole run-up then fits. (Its Kick phase keeps the 60 deg
    duration, so the foot is slower than in a planned kick; these tests are about the Raise's
    and the Return's postures.)"""
    home = lean[2]
    short = table1_for(spec, 60.0).model_copy(update={"b": 0.035})
    return _plan_at(lean, spec, (home[0, 3] + 0.16, home[1, 3] + 0.06), 60.0, table1=short)[2]


def test_the_executed_hip_yaw_pitch_changes_its_speed_no_faster_than_allowed(lean, spec):
    """Two HipYawPitch values can orient the sole about as well; solved afresh every cycle,
    the Return's posture jumped between them (16 deg in one cycle in bench kick, and the robot
    fell); kept within the motor's speed alone, HipYawPitch went a full cycle's turn back and
    forth every cycle at a raise's end (the support sole spun under it). Its speed now stays
    within the motor's and changes by at most hip_yaw_pitch_max_acceleration_radps2 from
    cycle to cycle, in Raise and Return."""
    planner, posture, home = lean
    plan = _cross_kick(lean, spec)
    change = spec.planning.hip_yaw_pitch_max_acceleration_radps2 * CYCLE_S ** 2
    turn = planner.body.model.max_velocity[JOINT_INDEX["LHipYawPitch"]] * CYCLE_S
    free = _hip_yaw_pitch_steps(planner, spec, posture, plan, Phase.RETURN, windowed=False,
                                signed=True)
    assert np.abs(np.diff(free)).max() > 2.0 * change  # unconstrained, it does change faster
    for phase in (Phase.RAISE, Phase.RETURN):
        steps = _hip_yaw_pitch_steps(planner, spec, posture, plan, phase, windowed=True,
                                     signed=True)
        assert np.abs(steps).max() > 0.01  # the phase does turn the foot
        assert np.abs(np.diff(steps)).max() <= change + 1e-9
        assert abs(steps[0]) <= change + 1e-9  # from rest
        assert np.abs(steps).max() <= turn + 1e-9


def test_the_pelvis_turn_brackets_a_residual_that_half_steps_cannot_settle():
    """A residual four times as steep as the half step assumes sends the half steps back and
    forth across the root for ever; once the sign has changed, the secant lands on it."""
    from behaviors.kick.body import YAW_STEP, PelvisTurn

    root = 0.1
    residual = lambda x: 4.0 * (x - root)
    x = 0.0
    for _ in range(6):  # the half steps alone
        x -= YAW_STEP * residual(x)
    assert abs(x - root) == pytest.approx(root)
    turn = PelvisTurn()
    for _ in range(6):
        turn.step(residual(turn.total))
    assert turn.total == pytest.approx(root, abs=1e-9)
    # the root moves on a little every iteration (the pelvis also moves for the CoM): the
    # turn follows it instead of holding on to an end of an old bracket
    roots = [0.1, 0.09, 0.085, 0.083, 0.082, 0.0815, 0.0813, 0.0812]
    turn = PelvisTurn()
    for root in roots:
        turn.step(4.0 * (turn.total - root))
    assert abs(4.0 * (turn.total - roots[-1])) < 2e-3


def test_the_foot_turns_smoothly_in_time_within_its_window(spec):
    """The Raise's turn runs from none at raise_turn[0] of the carry's time to all of it at
    raise_turn[1], smooth in time: its speed at most 1.5 times the mean over that window
    (it was 2.7 times: smoothed over the curve parameter, itself smoothstep in time)."""
    from behaviors.kick.planner import turning

    window = tuple(spec.phases.raise_turn)
    times = np.linspace(0.0, 1.0, 2001)
    shares = np.array([turning(time_law("smoothstep", float(x)), window) for x in times])
    assert shares[times <= window[0]].max() == pytest.approx(0.0, abs=1e-6)
    assert shares[times >= window[1]].min() == pytest.approx(1.0, abs=1e-6)
    speed = np.diff(shares) / np.diff(times)
    assert speed.min() >= -1e-6
    assert speed.max() <= 1.5 / (window[1] - window[0]) + 1e-2


def test_turn_windows_must_be_ordered_phase_fractions(tmp_path):
    """A turn window that is not 0 <= start < end <= 1 is refused, naming the file and key."""
    import yaml

    data = yaml.safe_load((CONFIG_DIR / "kick.yaml").read_text())
    data["phases"]["raise_turn"] = [0.8, 0.2]
    path = tmp_path / "kick.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="raise_turn"):
        load(KickSpec, path)


def test_the_planner_checks_a_hip_yaw_pitch_its_motor_can_follow(lean, spec):
    """Checked pose by pose, a cross kick's Raise went from one HipYawPitch branch to another,
    about as good (0.40 rad between two check points, 18 ms apart), and the executed motion
    could not follow: the foot met the ball turned a few degrees off. The checked values now
    run from the Lean's through the Raise, the Kick and the Return within the motor's speed
    at the times the phases reach the check points."""
    from behaviors.kick.omni_kick import HIP_YAW_PITCH

    planner, posture, home = lean
    ball = np.array([home[0, 3] + 0.17, home[1, 3] + 0.04, BALL_RADIUS])
    plan = planner.plan("left", posture.pelvis, home, posture.joints, ball, math.radians(45.0),
                        table1_for(spec, 45.0))
    assert not isinstance(plan, Refusal), plan
    times = planner._check_times(plan, plan.kick_check_ts)
    t = np.concatenate([[-1.0]] + [times[c] for c in ("raise", "kick", "return")])
    yaws = np.concatenate([[posture.joints[HIP_YAW_PITCH]]]
                          + [plan.checked_hip_yaw_pitch[c] for c in ("raise", "kick", "return")])
    speed = planner.body.model.max_velocity[HIP_YAW_PITCH]
    assert np.all(np.abs(np.diff(yaws)) <= speed * np.diff(t) + 1e-9)
    assert np.ptp(plan.checked_hip_yaw_pitch["raise"]) > 0.2  # the foot does turn


def test_the_pelvis_turn_settles_the_support_legs_yaw_along_a_cross_kick(lean, spec):
    """The support leg's yaw residual is what the pelvis turn removes: left over, the support
    foot is asked to twist on the ground. Along a cross kick's raise, kick and return (each
    pose solved from the Lean's pelvis) it is within 0.3 deg; keeping an old bracket's end
    while the CoM shift moved the root left up to 0.9 deg."""
    planner, posture, home = lean
    plan = _cross_kick(lean, spec)
    p = spec.planning
    worst = 0.0
    for t in np.linspace(0.0, 1.0, 29):
        for sole, anchor in ((plan.sole_on_raise_curve(t), None),
                             (plan.sole_on_kick_curve(t), plan.strike_offset),
                             (plan.sole_on_return_curve(t), None)):
            solved = planner.body.solve("left", posture.pelvis, sole, posture.joints,
                                        planner.com_target("left"), p.com_iterations,
                                        p.yaw_iterations, anchor=anchor)
            worst = max(worst, abs(solved.legs.left.yaw_error_rad))
    assert math.degrees(worst) < 0.3


def test_a_far_kick_leans_toward_a_ball_off_its_spot_within_its_limits(spec, body):
    """The far kick's Lean shifts the CoM target along the support sole by the ball's offset
    from its spot (reposition.long_kick.lean_to_spot), up to its limits; flat kicks do not."""
    from behaviors.kick.omni_kick import OmniKick
    from behaviors.kick.reposition import long_kick_spot

    long = spec.reposition.long_kick
    limits = long.lean_to_spot
    kick = OmniKick(spec, body, BALL_RADIUS)
    kick.support, kick.direction_robot = "left", 0.0
    kick.robot_in_s = transform(rot_z(0.05), [-0.01, 0.05, 0.0])
    spot = long_kick_spot(spec.reposition, 0.0, "right")

    def lean_for(ahead_m: float, distance_m: float | None) -> float:
        kick.distance_m = distance_m
        ball_robot = np.array([spot[0] + ahead_m, spot[1], 0.0, 1.0])
        shift = kick._lean_to_spot(kick.robot_in_s @ ball_robot)
        assert shift[1] == 0.0
        return float(shift[0])

    far = long.beyond_m + 1.0
    assert lean_for(0.015, far) == pytest.approx(0.015 * math.cos(0.05), abs=1e-4)
    assert lean_for(-0.005, far) == pytest.approx(-0.005 * math.cos(0.05), abs=1e-4)
    assert lean_for(0.2, far) == pytest.approx(limits.ahead_max_m)
    assert lean_for(-0.2, far) == pytest.approx(-limits.behind_max_m)
    assert lean_for(0.02, long.beyond_m) == 0.0 and lean_for(0.02, None) == 0.0
    kick.direction_robot = math.radians(long.within_deg + 5.0)  # a far kick to a side
    assert lean_for(0.02, far) == 0.0


def test_the_plan_balances_its_checked_postures_on_the_com_target_given(lean, spec, body,
                                                                      stand_angles):
    """A CoM target shifted 2 cm forward moves the checked kick postures' pelvis forward (the
    plan's timing is fitted on those postures, as they will be executed)."""
    planner, posture, home = lean
    ball = np.array([0.16, -0.10, BALL_RADIUS])
    shifted_target = planner.com_target("left") + np.array([0.02, 0.0])
    pelvis = posture.pelvis.copy()
    shifted = body.solve("left", pelvis, home, stand_angles, shifted_target)
    plans = [planner.plan("left", p.pelvis, home, p.joints, ball, 0.0, spec.table1, com)
             for p, com in ((posture, None), (shifted, shifted_target))]
    assert not any(isinstance(p, Refusal) for p in plans), plans
    assert np.allclose(plans[0].com_target, planner.com_target("left"))
    assert np.allclose(plans[1].com_target, shifted_target)
    forward = [b[0, 3] - a[0, 3] for a, b in zip(plans[0].kick_pelvises, plans[1].kick_pelvises)]
    assert 0.015 < min(forward) and max(forward) < 0.04, np.round(forward, 4)


def test_the_cruise_ramp_comes_with_the_cruise_law_and_only_with_it(tmp_path):
    """A cruise law without its ramp, or a ramp given to another law, is refused on loading,
    naming the key."""
    import yaml

    for law, ramp in (("cruise", None), ("smoothstep", 0.2)):
        data = yaml.safe_load((CONFIG_DIR / "kick.yaml").read_text())
        data["time_law"] = law
        data.pop("cruise_ramp", None)
        if ramp is not None:
            data["cruise_ramp"] = ramp
        path = tmp_path / "kick.yaml"
        path.write_text(yaml.safe_dump(data))
        with pytest.raises(ConfigError, match="cruise_ramp"):
            load(KickSpec, path)


def test_a_bench_kick_cell_counts_kicks_and_gives_the_rest_points_and_exit_speeds_spread():
    """cell_summary (sim/benchmarks/kick.py): a trial whose ball moved less than the minimum
    is not kicked; the rest points' mean and spread (mm, per axis) and the exit speeds' mean
    and spread (m/s) are over the kicked trials only, an unmeasured exit speed left out."""
    from sim.benchmarks.kick import cell_summary

    def trial(rest_x, exit_speed, walks=0):
        return {"direction_deg": 0.0, "kicked": True, "distance_m": rest_x - 0.15,
                "ball_start_m": [0.15, -0.05], "ball_rest_m": [rest_x, -0.05],
                "contact_time_s": 1.3, "fell": False, "reason": None, "foot": "right",
                "reposition": {"walks": walks, "walk_m": 0.05 * walks},
                "support_slip_deg": 0.5, "ball_exit_speed_mps": exit_speed}

    results = [trial(1.15, 0.44), trial(1.25, 0.46, walks=1), trial(1.20, None),
               trial(0.20, 0.05)]  # the last moved 5 cm: not a kick
    row = cell_summary(results, min_distance=0.3)
    assert row["trials"] == 4 and row["kicked_trials"] == 3 and row["walked_trials"] == 1
    assert row["mean_mm"] == pytest.approx([1050.0, 0.0])
    assert row["std_mm"][0] == pytest.approx(1000.0 * np.std([1.0, 1.1, 1.05]), abs=0.1)
    assert row["exit_speed_mps"] == pytest.approx([0.45, 0.01])
    assert row["mean_distance_m"] == pytest.approx(1.05)


def test_the_kick_contact_is_the_first_touch_of_the_kick_played_not_a_walks_brush():
    """kick_contact (sim/kick_trial.py): touches in consecutive cycles are one; those that
    begin by the kick's request (a walk's step brushing the ball) are counted apart; the
    contact time runs from the decision to the first touch that begins after the request
    with a link of the kicking leg."""
    from sim.kick_trial import kick_contact

    leg, other = {7}, {3}
    touches = [(63, 1.245, other), (64, 1.28, other),  # a brush over two cycles: one touch
               (100, 2.0, other),                      # another
               (232, 4.645, leg), (233, 4.66, leg)]    # the kick
    assert kick_contact(touches, 0.0, 3.5, leg) == (pytest.approx(4.645), 2)
    assert kick_contact(touches, 1.0, 1.0, leg) == (pytest.approx(3.645), 0)  # no walk
    assert kick_contact(touches[:3], 0.0, 3.5, leg) == (None, 2)  # the kick never touched it
    assert kick_contact(touches, None, None, leg) == (None, 0)  # no kick decided
    # a touch in the request's cycle's last physics step is timed at the request: before it
    assert kick_contact([(50, 1.0, leg), (60, 1.3, leg)], 0.5, 1.0, leg) == (pytest.approx(0.8), 1)
    # a touch under way at the request is not the kick's, even where it goes on after it
    assert kick_contact([(50, 1.0, leg), (51, 1.005, leg)], 0.5, 1.0, leg) == (None, 1)
    # a ball rolling into the support leg after the request is not the kick's touch
    assert kick_contact([(70, 1.4, other), (90, 1.8, leg)], 1.0, 1.0, leg) == (pytest.approx(0.8), 0)
    assert kick_contact([(70, 1.4, other)], 1.0, 1.0, None) == (pytest.approx(0.4), 0)


def test_bench_kick_gives_the_standing_kicks_contact_times_and_counts_brushes():
    """summarise (sim/benchmarks/kick.py): the contact times of the kicks made without a walk
    first, and the trials whose robot touched the ball before its kick."""
    from configs import CONFIG_DIR, load
    from configs.bench_schema import KickBenchSpec
    from sim.benchmarks.kick import summarise

    spec = load(KickBenchSpec, CONFIG_DIR / "kick_bench.yaml")

    def trial(position, contact_s, walks=0, brushes=0):
        return {"position": position, "direction_deg": 0.0, "kicked": True, "distance_m": 1.0,
                "ball_start_m": [0.15, -0.05], "ball_rest_m": [1.15, -0.05],
                "contact_time_s": contact_s, "fell": False, "reason": None, "foot": "right",
                "reposition": {"walks": walks, "walk_m": 0.05 * walks},
                "touches_before_kick": brushes}

    results = [trial("pos1", 1.3), trial("pos2", 1.2), trial("pos3", 4.6, walks=1, brushes=1)]
    out = summarise(results, spec.model_copy(update={"directions_deg": [0.0]}))
    assert out["summary"]["standing_contact_time_s"] == [1.2, 1.3]
    assert out["summary"]["trials_touched_before_kick"] == 1
    assert [out["cells"][p]["0"]["touched_before_kick_trials"] for p in ("pos1", "pos2", "pos3")] \
        == [0, 0, 1]


def test_where_the_shortest_kick_phase_binds_the_faster_curve_lengths_go_first(lean, spec):
    """With the Kick phase at min_kick_duration_s, a shorter curve is a slower foot: the
    lengths are tried longest first there, and a length that repeats a curve is dropped."""
    planner = lean[0]
    fast = spec.table1.model_copy(update={"duration_s": spec.planning.min_kick_duration_s})
    lengths = planner._curve_lengths(fast)
    curves = [planner._shortened(fast, scale, kept) for scale, kept, _ in lengths]
    assert all(t1 == shortened for t1, (_, _, shortened) in zip(curves, lengths))
    totals = [t1.a + t1.b for t1 in curves]
    assert totals == sorted(totals, reverse=True)
    assert len({(round(t1.a, 9), round(t1.b, 9)) for t1 in curves}) == len(curves)
    short_b = spec.table1.model_copy(update={"b": spec.planning.min_follow_through_m / 2})
    assert all(kept for _, kept, _ in planner._curve_lengths(short_b))  # b already that short


def test_the_exit_speed_is_read_after_the_last_touch_and_again_after_a_later_one():
    from sim.kick_trial import ExitSpeed

    exit_speed = ExitSpeed(after_s=0.1)
    exit_speed.update(1.00, None, 0.0)  # not touched yet
    assert exit_speed.mps is None
    exit_speed.update(1.05, 1.00, 0.6)  # 50 ms after the touch: too soon
    assert exit_speed.mps is None
    exit_speed.update(1.10, 1.00, 0.45)  # 0.1 s after it (the clock's sums: within 1e-9)
    assert exit_speed.mps == 0.45
    exit_speed.update(1.20, 1.00, 0.40)  # the same touch: not read again
    assert exit_speed.mps == 0.45
    exit_speed.update(1.30, 1.25, 0.5)  # touched again at 1.25: the old read is void
    assert exit_speed.mps is None
    exit_speed.update(1.35 + 1e-12, 1.25, 0.48)
    assert exit_speed.mps == 0.48


def test_where_no_run_up_fits_with_the_whole_follow_through_it_is_shortened_too(lean, spec):
    """A side kick toward +90 deg, the ball 15 cm ahead of the kicking foot and 10.7 cm
    toward the support foot, has no feasible curve with its 7 cm follow-through at any
    run-up: it is planned with the follow-through shortened too (to 52.5 mm, with 75 % of
    the run-up)."""
    home = lean[2]
    plan = _plan_at(lean, spec, (home[0, 3] + 0.15, home[1, 3] + 0.107), 90.0)[2]
    t1 = table1_for(spec, 90.0)
    assert spec.planning.min_follow_through_m <= plan.table1.b < t1.b and plan.table1.a < t1.a
    assert any("follow-through" in note and "kept" not in note for note in plan.notes)


def test_the_joint_speed_fit_solves_the_kick_phase_on_the_executed_kicks_branch(lean, spec):
    """The fit to the joints' speed limits reads the Kick phase's joint path. Solved each on
    its own, the samples near the start of the half run-up's curve (toward +30 deg, the ball
    19 cm ahead of the kicking foot) took the leg's other branch, a step of 0.94 rad between
    samples 1/40 of the phase apart that the executed kick never makes, and the plan kept
    only 35 % of the run-up. Solved as the executed kick solves them
    (HipYawPitch within its motor's reach, held at the checked values), the path is smooth,
    starts at the checked HipYawPitch, and half the run-up is kept."""
    from behaviors.kick.body import HIP_YAW_PITCH

    planner, posture, home = lean
    ball = np.array([home[0, 3] + 0.19, home[1, 3], BALL_RADIUS])
    t1 = table1_for(spec, 30.0)
    plan = planner.plan("left", posture.pelvis, home, posture.joints, ball, math.radians(30), t1)
    assert not isinstance(plan, Refusal), plan.reason
    assert plan.table1.a == pytest.approx(0.5 * t1.a)
    path = planner._kick_joint_path(plan, posture.joints, 40)
    assert np.abs(np.diff(path, axis=0)).max() < 0.1
    assert path[0, HIP_YAW_PITCH] == pytest.approx(plan.planned_hip_yaw_pitch("kick", 0.0), abs=0.01)


def test_a_kick_held_to_a_minimum_run_up_is_refused_where_only_a_shorter_one_fits(lean, spec):
    """Toward +45 deg with the ball 15 cm ahead of the kicking foot and 8 cm toward the
    support foot, only 35 % of the run-up fits; held to half of it, the kick is refused and
    says so (the kick decision then walks: reposition.min_run_scale)."""
    planner, posture, home = lean
    ball = np.array([home[0, 3] + 0.15, home[1, 3] + 0.08, BALL_RADIUS])
    t1 = table1_for(spec, 45.0)
    plan = planner.plan("left", posture.pelvis, home, posture.joints, ball, math.radians(45), t1)
    assert not isinstance(plan, Refusal) and plan.table1.a < 0.5 * t1.a
    held = planner.plan("left", posture.pelvis, home, posture.joints, ball, math.radians(45), t1,
                        min_run_scale=0.5)
    assert isinstance(held, Refusal) and "run-up shortened to 50%" in held.reason


def test_the_kicks_first_plan_passes_its_minimum_run_up_to_the_planner(lean, spec, body,
                                                                     monkeypatch):
    """OmniKick hands `min_run_scale` to KickPlanner.plan, and a refusal held so reaches the
    kick's log (the kick decision walks, or asks again with any run-up, only then)."""
    planner, posture, plan = _plan_at(lean, spec, (0.15, -0.05), 0.0)
    kick = _kick_in_phase(spec, body, posture, None, Phase.LEAN, planner)
    kick.table1, kick.home, kick.direction_robot = table1_for(spec, 0.0), lean[2], 0.0
    kick.robot_in_s = np.eye(4)
    got = []
    monkeypatch.setattr(kick.planner, "plan", lambda *args, **kw: got.append(
        args[8] if len(args) > 8 else kw.get("min_run_scale")) or Refusal("no", held_run_up=True))
    assert kick._plan_for(np.array([0.15, -0.05, BALL_RADIUS]), 0.5).held_run_up
    assert kick._plan_for(np.array([0.15, -0.05, BALL_RADIUS])).held_run_up
    assert got == [0.5, None]


def test_the_kick_decision_records_the_foot_of_the_kick_played():
    """KickOnce takes the kicking foot from the kick behavior's plan (the pass drill times its
    kick by that leg's first touch); a refused kick has no plan and leaves it unknown."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce

    def after(plan, done):
        decision = KickOnce(0.0, None, "auto", 0.4, 0.02)
        decision._state = "kick"
        kick = SimpleNamespace(log=SimpleNamespace(plan=plan, refused=None if plan else "no",
                                                   refused_held_run_up=False),
                               done=lambda: done)
        behaviors = SimpleNamespace(current_name="kick", current=kick,
                                    request=lambda name, **kw: None)
        decision._after_kick(SimpleNamespace(), behaviors)
        return decision

    assert after(SimpleNamespace(kick="left"), done=False).kicked_foot == "left"
    played = after(SimpleNamespace(kick="right"), done=True)
    assert played.kicked_foot == "right" and played.finished
    assert after(None, done=True).kicked_foot is None
