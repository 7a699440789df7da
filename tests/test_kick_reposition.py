"""The walk before a kick that cannot be done from here: ball spots, the choice of foot and
walk, the spots' feasibility for the planner, and a kick across the body in the simulator."""
from __future__ import annotations

import math

import numpy as np
import pytest

from behaviors.kick.body import KickBody, other, rot_z, transform, yaw_of
from behaviors.kick.planner import KickPlanner, Refusal
from behaviors.kick.power import table1_for
from behaviors.kick.reposition import ball_spot, plan_reposition
from configs import CONFIG_DIR, ConfigError, load
from configs.kick_schema import KickSpec

BALL_RADIUS = 0.042


@pytest.fixture(scope="module")
def spec() -> KickSpec:
    return load(KickSpec, CONFIG_DIR / "kick.yaml")


def test_ball_spots_are_mirrored_for_the_left_foot_and_interpolated(spec):
    r = spec.reposition
    right = ball_spot(r, 90.0, "right")
    left = ball_spot(r, -90.0, "left")  # the same inward kick, mirrored
    assert np.allclose(left, [right[0], -right[1]])
    between = ball_spot(r, 22.5, "right")
    assert np.allclose(between, 0.5 * (ball_spot(r, 0.0, "right") + ball_spot(r, 45.0, "right")))
    assert np.allclose(ball_spot(r, 170.0, "right"), ball_spot(r, 90.0, "right"))  # held


def test_the_shorter_walk_chooses_the_foot(spec):
    r = spec.reposition
    spot_right = ball_spot(r, 90.0, "right")
    ball = spot_right + [0.0, -0.08]
    walk = plan_reposition(r, ball, 90.0)
    assert walk.foot == "right"
    # walking by (ball - spot), heading kept, puts the ball at the spot
    assert np.allclose(walk.walk, [0.0, -0.08, 0.0])
    assert np.allclose(walk.ball_spot, spot_right)
    # kicked to the right, the left foot's inner side takes it; the right foot's outer side
    # is not walked to (its workspace is too small: min_inward_deg)
    assert plan_reposition(r, ball, -90.0).foot == "left"
    assert plan_reposition(r, ball, -90.0, foot="right") is None


def test_no_walk_when_at_a_spot_or_too_far(spec):
    r = spec.reposition
    spot = ball_spot(r, 0.0, "right")
    assert plan_reposition(r, spot, 0.0, foot="right") is None
    assert plan_reposition(r, spot + [r.max_walk_m + 0.01, 0.0], 0.0) is None
    with pytest.raises(ValueError, match="finite"):
        plan_reposition(r, spot, float("nan"))


@pytest.mark.parametrize("direction_deg", [135.0, -135.0, 180.0])
def test_a_kick_behind_the_robot_turns_it_first(spec, direction_deg):
    """Beyond max_direction_deg the walk also turns toward the target, so that the kick then
    goes at max_direction_deg; its target pose puts the ball at that kick's spot."""
    r = spec.reposition
    ball = np.array([0.2, 0.0])
    walk = plan_reposition(r, ball, direction_deg)
    excess = abs(direction_deg) - r.max_direction_deg
    sign = 1.0 if direction_deg > 0 else -1.0  # 180 turns left
    assert walk.turn_rad == pytest.approx(sign * math.radians(excess))
    kick_deg = direction_deg - math.degrees(walk.turn_rad)
    assert abs(kick_deg) == pytest.approx(r.max_direction_deg)
    assert np.allclose(walk.ball_spot, ball_spot(r, kick_deg, walk.foot))
    x, y, theta = walk.pose_from_ball()
    assert theta == pytest.approx(walk.turn_rad)
    # from the target pose (in a frame at the ball, the robot's heading now) the ball is at the spot
    c, s = math.cos(theta), math.sin(theta)
    seen = np.array([c * -x + s * -y, -s * -x + c * -y])
    assert np.allclose(seen, walk.ball_spot)
    # the walk's displacement, relative to the robot now, is the same target
    assert np.allclose(walk.walk, [ball[0] + x, ball[1] + y, theta])


def test_a_turn_round_the_ball_may_walk_farther_than_a_sidestep(spec):
    """Straight back with the ball 0.24 m ahead the turn's chord is about 0.33 m: more than a
    sidestep may walk (max_walk_m), within max_turn_walk_m."""
    r = spec.reposition
    ball = np.array([0.24, -0.02])
    walk = plan_reposition(r, ball, 177.0)
    assert walk is not None and walk.turn_rad != 0.0
    assert r.max_walk_m < walk.distance_m <= r.max_turn_walk_m
    tight = r.model_copy(update={"max_turn_walk_m": r.max_walk_m})
    assert plan_reposition(tight, ball, 177.0) is None


def test_unknown_walk_settings_are_a_config_error(tmp_path):
    text = (CONFIG_DIR / "kick.yaml").read_text().replace(
        "    position_gain_per_s: 3.0\n", "    position_gain: 3.0\n")
    path = tmp_path / "kick.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match="position_gain"):
        load(KickSpec, path)


def test_the_far_kick_walk_may_not_start_beyond_the_flat_kick(spec, tmp_path):
    """A far-kick walk that starts past the flat-sole kick's farthest power entry leaves kicks
    in between swinging the sole from the flat kick's spot: refused on loading, with the key."""
    flat_top = max(p.distance_m for p in spec.power if p.flat)
    text = (CONFIG_DIR / "kick.yaml").read_text()
    line = next(l for l in text.splitlines() if l.strip().startswith("beyond_m:"))
    path = tmp_path / "kick.yaml"
    path.write_text(text.replace(line, f"    beyond_m: {flat_top + 0.1:.2f}"))
    with pytest.raises(ConfigError, match=r"kick.yaml: reposition.long_kick.beyond_m"):
        load(KickSpec, path)
    assert spec.reposition.long_kick.beyond_m <= flat_top


def test_a_swinging_power_entry_below_a_flat_one_is_refused(tmp_path):
    """An entry that sets Table 1 values (here the sole swing) nearer than a flat-sole entry
    would put a swinging kick inside the flat kick's range, below the far kick's walk."""
    text = (CONFIG_DIR / "kick.yaml").read_text()
    entry = next(l for l in text.splitlines() if l.startswith("  - {distance_m: 1.0, "))
    assert entry.endswith("}") and "sole_swing_deg" not in entry
    path = tmp_path / "kick.yaml"
    path.write_text(text.replace(entry, entry[:-1] + ", sole_swing_deg: 10.0}"))
    with pytest.raises(ConfigError, match=r"kick.yaml: power\[2\]: the entry at 1 m sets sole_swing_deg \("):
        load(KickSpec, path)


@pytest.mark.parametrize("inward_deg", [0, 22.5, 45, 48.5, 52.5, 55, 60, 67.5, 75, 82.5, 90])
def test_the_planner_kicks_from_each_ball_spot(spec, stand_angles, inward_deg):
    """Each spot, and the interpolation between them, is inside the single-support workspace
    of the right foot from the standing posture, as the kick sees it."""
    body = KickBody(twist_weight=spec.planning.ik_twist_weight)
    planner = KickPlanner(spec, body, BALL_RADIUS)
    support = "left"
    pelvis, home = body.frames_from_joints(support, stand_angles)
    robot_in_s = transform(rot_z(yaw_of(pelvis)), [pelvis[0, 3], pelvis[1, 3], 0.0])
    lean_pelvis = pelvis.copy()
    lean_pelvis[2, 3] = spec.phases.pelvis_height_m
    lean = body.solve(support, lean_pelvis, home, stand_angles, planner.com_target(support),
                      spec.planning.com_iterations, spec.planning.yaw_iterations)
    spot = ball_spot(spec.reposition, inward_deg, "right")
    ball = (robot_in_s @ np.array([spot[0], spot[1], 0.0, 1.0]))[:2]
    plan = planner.plan(support, lean.pelvis, home, lean.joints,
                        np.array([ball[0], ball[1], BALL_RADIUS]),
                        math.radians(inward_deg) + yaw_of(robot_in_s), table1_for(spec, inward_deg))
    assert not isinstance(plan, Refusal), plan.reason
    assert plan.kick == other(support)


@pytest.mark.slow
def test_a_kick_across_the_body_walks_to_its_spot_first():
    """From position #2 the right foot cannot start on the ball's far side for a kick to the
    left: the robot sidesteps and kicks from the spot, toward the direction of the request."""
    from sim.kick_trial import KickTrial, run_kick_trial

    result = run_kick_trial(KickTrial(ball_xy=(0.15, -0.05), direction_deg=90.0, seed=3))
    assert result["reposition"]["walks"] >= 1 and "reach" in result["reposition"]["first_refusal"]
    assert result["kicked"] and not result["fell"]
    assert abs(result["error_deg"]) < 10.0


@pytest.mark.slow
def test_a_kick_behind_the_robot_turns_and_kicks():
    """+135 deg is refused from where the robot stands; it walks round by 45 deg and kicks the
    rest of the way across its body, toward the target."""
    from sim.kick_trial import KickTrial, run_kick_trial

    result = run_kick_trial(KickTrial(ball_xy=(0.2, 0.0), direction_deg=135.0, seed=0))
    assert result["reposition"]["walks"] >= 1
    assert result["kicked"] and not result["fell"]
    assert abs(result["error_deg"]) < 10.0


def test_a_far_kick_walks_to_its_ball_spot_first(spec):
    """A kick asked beyond the flat-sole kick's reach walks to the far kick's ball spot before
    its first request, turning round the ball when it is asked far to a side; a nearer one
    kicks from where it is, and without `turn_to_deg` so does one far to a side."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce

    world = SimpleNamespace(ball=SimpleNamespace(known=True, position=np.array([0.20, 0.0, 0.042]),
                                                 speed=0.0))
    long = spec.reposition.long_kick

    def walk(distance_m, direction_deg):
        decision = KickOnce(direction_deg, distance_m, "auto", 0.4, 0.02, reposition=spec.reposition)
        planned = decision._long_kick_walk(world)
        return None if planned is None else planned[0]

    far = walk(long.beyond_m + 0.5, 0.0)
    assert far is not None and far.turn_rad == 0.0
    def far_spot(foot):
        return [long.ball_spot[0], long.ball_spot[1] * (1.0 if foot == "right" else -1.0)]

    assert np.allclose(far.ball_spot, far_spot(far.foot))
    assert walk(long.beyond_m - 0.2, 0.0) is None
    for direction in (60.0, -90.0):  # across the body: turn round the ball, then the far kick
        turning = walk(long.beyond_m + 0.5, direction)
        assert turning is not None
        assert math.degrees(turning.turn_rad) == pytest.approx(
            direction - math.copysign(long.turn_to_deg, direction))
        assert np.allclose(turning.ball_spot, far_spot(turning.foot))
    spec_without_turn = spec.model_copy(update={"reposition": spec.reposition.model_copy(
        update={"long_kick": long.model_copy(update={"turn_to_deg": None})})})
    decision = KickOnce(long.within_deg + 10.0, long.beyond_m + 0.5, "auto", 0.4, 0.02,
                        reposition=spec_without_turn.reposition)
    assert decision._long_kick_walk(world) is None
    assert walk(None, 0.0) is None


def test_a_far_kick_left_off_its_spot_walks_again_keeping_its_heading(spec):
    """After the far kick's walk, a ball more than `spot_tolerance_m` from its spot is walked
    to again (within that tolerance, the turned heading kept), while attempts last, for kicks
    asked beyond `spot_tolerance_beyond_m`; a ball within the tolerance is kicked from where
    it is."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce
    from behaviors.ball_approach import robot_in_kick_frame
    from behaviors.kick.reposition import Reposition

    long = spec.reposition.long_kick
    tolerance = long.spot_tolerance_m
    spot = np.array(long.ball_spot)  # the right foot's
    turned = math.radians(25.0)

    def after_one_walk(ball_xy, walks=1, distance_m=long.spot_tolerance_beyond_m + 0.1):
        decision = KickOnce(0.0, distance_m, "auto", 0.4, 0.02, reposition=spec.reposition)
        decision.walks = [Reposition("right", spot, np.zeros(3))] * walks
        decision._kick_foot, decision._long_walked, decision.turned_rad = "right", True, turned
        world = SimpleNamespace(ball=SimpleNamespace(known=True, speed=0.0,
                                                     position=np.array([*ball_xy, 0.042])))
        return decision._long_kick_walk(world)

    off = spot + [1.5 * tolerance, 0.0]
    walk, walk_tolerance = after_one_walk(off)
    assert walk_tolerance == tolerance and walk.foot == "right" and walk.turn_rad == 0.0
    assert np.allclose(walk.walk[:2], off - spot)
    # the target puts the ball at the spot with the heading the robot had when it was planned
    # (the walk's own heading_rad, whatever heading is passed later)
    assert np.allclose(walk.pose_from_ball(turned), robot_in_kick_frame(spot, turned))
    assert np.allclose(walk.pose_from_ball(0.0), robot_in_kick_frame(spot, turned))
    assert after_one_walk(spot + [0.5 * tolerance, 0.0]) is None
    assert after_one_walk(off, walks=spec.reposition.attempts) is None
    # a far kick asked nearer than spot_tolerance_beyond_m walks once, with the usual tolerance
    nearer = 0.5 * (long.beyond_m + long.spot_tolerance_beyond_m)
    assert long.beyond_m < nearer and after_one_walk(off, distance_m=nearer) is None


def test_a_kick_refused_near_its_spot_walks_again_closer(spec):
    """A kick refused after a walk that left the ball within the walk's tolerance of its spot
    walks again with `retry_tolerance_m`, while attempts last; a ball within that is given up."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce
    from behaviors.kick.reposition import Reposition, ball_spot

    repo = spec.reposition
    assert repo.retry_tolerance_m < repo.position_tolerance_m
    spot = ball_spot(repo, 45.0, "right")

    def after_refusal(offset_m, walks=1, long_walked=False, any_run_up=True):
        decision = KickOnce(45.0, None, "right", 0.4, 0.02, reposition=repo)
        decision.walks = [Reposition("right", spot, np.zeros(3))] * walks
        decision._kick_foot, decision._state = "right", "kick"
        decision._long_walked = long_walked
        if any_run_up:  # asked again with any run-up already (held to one: the next test)
            decision.held_refusal = "held"
        requests = []
        kick = SimpleNamespace(done=lambda: True, log=SimpleNamespace(
            refused="out of reach", plan=None, refused_held_run_up=not any_run_up))
        behaviors = SimpleNamespace(current_name="kick", current=kick,
                                    request=lambda name, **kw: requests.append((name, kw)))
        world = SimpleNamespace(time_s=5.0, ball=SimpleNamespace(
            known=True, speed=0.0, position=np.array([spot[0] + offset_m, spot[1], 0.042])))
        decision._after_kick(world, behaviors)
        return decision, requests

    middle = 0.5 * (repo.retry_tolerance_m + repo.position_tolerance_m)
    decision, requests = after_refusal(middle)
    assert not decision.finished and len(decision.walks) == 2
    (name, arguments), = requests
    assert name == "walk_to_pose"
    assert arguments["settings"]["position_tolerance_m"] == repo.retry_tolerance_m
    decision, requests = after_refusal(0.5 * repo.retry_tolerance_m)
    assert decision.finished and requests[-1][0] == "stand"
    decision, _ = after_refusal(middle, walks=repo.attempts)
    assert decision.finished
    decision, _ = after_refusal(middle, long_walked=True)  # the far kick's spot is another
    assert decision.finished
    with pytest.raises(ValueError, match="retry_tolerance_m"):
        repo.model_validate({**repo.model_dump(), "retry_tolerance_m": repo.position_tolerance_m})


def test_a_kick_walks_rather_than_shorten_its_run_up_while_a_walk_can_help(spec):
    """While walks are left, the kick is asked with reposition.min_run_scale; refused so where
    no walk can help (the ball at its spot), it is asked again at once with any run-up, and
    only that kick's refusal gives it up. After the last walk any run-up is asked for."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce
    from behaviors.kick.reposition import Reposition, ball_spot

    repo = spec.reposition
    assert 0.0 < repo.min_run_scale < 1.0
    spot = ball_spot(repo, 45.0, "right")
    ball = np.array([spot[0], spot[1], 0.042])

    def kick_request(decision):
        requests = []
        behaviors = SimpleNamespace(current=SimpleNamespace(done=lambda: True),
                                    request=lambda name, **kw: requests.append((name, kw)))
        world = SimpleNamespace(time_s=9.0, ball=SimpleNamespace(
            known=True, speed=0.0, position=ball, position_sigma_m=0.0),
            orientation=SimpleNamespace(tilt=0.0), gyro_radps=np.zeros(3))
        decision._seen_since, decision._steady_since = 0.0, 0.0
        decision._settle(world, behaviors)
        (name, arguments), = requests
        assert name == "kick"
        return arguments.get("min_run_scale")

    def refused(decision, held=True):
        requests = []
        kick = SimpleNamespace(done=lambda: True, log=SimpleNamespace(
            refused="no path", plan=None, refused_held_run_up=held))
        behaviors = SimpleNamespace(current_name="kick", current=kick,
                                    request=lambda name, **kw: requests.append((name, kw)))
        world = SimpleNamespace(time_s=9.0, ball=SimpleNamespace(known=True, speed=0.0,
                                                                 position=ball))
        decision._after_kick(world, behaviors)
        return requests

    decision = KickOnce(45.0, None, "right", 0.4, 0.02, reposition=repo)
    decision.walks = [Reposition("right", spot, np.zeros(3))]
    decision._kick_foot = "right"
    assert kick_request(decision) == repo.min_run_scale
    assert refused(decision) == [] and not decision.finished  # no walk helps: ask again
    assert decision.held_refusal == "no path"
    assert kick_request(decision) is None
    assert refused(decision, held=False)[-1][0] == "stand" and decision.finished
    # a refusal the minimum did not cause (the ball unseen, at the support foot) is final
    other = KickOnce(45.0, None, "right", 0.4, 0.02, reposition=repo)
    other.walks, other._kick_foot = [Reposition("right", spot, np.zeros(3))], "right"
    assert kick_request(other) == repo.min_run_scale
    assert refused(other, held=False)[-1][0] == "stand" and other.finished
    last = KickOnce(45.0, None, "right", 0.4, 0.02, reposition=repo)
    last.walks = [Reposition("right", spot, np.zeros(3))] * repo.attempts
    assert kick_request(last) is None
    plain = KickOnce(45.0, None, "right", 0.4, 0.02)  # no reposition: no minimum
    assert kick_request(plain) is None


def test_min_run_scale_must_be_one_of_the_run_scales(tmp_path, spec):
    import yaml

    data = spec.model_dump(mode="json", exclude_none=True)
    data["reposition"]["min_run_scale"] = 0.6
    path = tmp_path / "kick.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="min_run_scale: 0.6 is not one of planning.run_scales"):
        load(KickSpec, path)


def test_a_given_spot_is_the_right_foots_and_mirrored_for_the_left(spec):
    ball = np.array([0.20, 0.0])
    for foot, y in (("right", -0.05), ("left", 0.05)):
        walk = plan_reposition(spec.reposition, ball, 0.0, foot, spot_right=(0.15, -0.05))
        assert np.allclose(walk.ball_spot, [0.15, y])
        assert np.allclose(walk.walk[:2], ball - walk.ball_spot)


def test_a_far_kick_to_a_side_is_walked_to_with_the_foot_it_goes_outward_for(spec):
    """Within `within_deg`, a far kick more than `inward_within_deg` to a side walks to the
    spot of the foot for which it goes away from the support foot (a kick toward it loses
    distance fast), nearer straight ahead to the nearer spot; a ball already at the outward
    foot's spot is kicked by that foot without a walk."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce
    from behaviors.kick.reposition import for_foot, long_kick_foot

    long = spec.reposition.long_kick
    assert 0 < long.inward_within_deg < long.within_deg
    side = 0.5 * (long.inward_within_deg + long.within_deg)
    assert long_kick_foot(spec.reposition, side) == "left"
    assert long_kick_foot(spec.reposition, -side) == "right"
    assert long_kick_foot(spec.reposition, 0.5 * long.inward_within_deg) == "auto"
    assert long_kick_foot(spec.reposition, side, "right") == "right"  # a foot asked for stays

    def decided(ball_xy, direction_deg):
        decision = KickOnce(direction_deg, long.beyond_m + 0.5, "auto", 0.4, 0.02,
                            reposition=spec.reposition)
        world = SimpleNamespace(ball=SimpleNamespace(known=True, speed=0.0,
                                                     position=np.array([*ball_xy, 0.042])))
        return decision, decision._long_kick_walk(world)

    at_right_spot = for_foot(long.ball_spot, "right")
    _, (walk, _) = decided(at_right_spot + [0.0, 0.01], side)  # nearer the right foot's spot
    assert walk.foot == "left"
    _, (walk, _) = decided(at_right_spot + [0.03, 0.0], 0.5 * long.inward_within_deg)
    assert walk.foot == "right"
    decision, planned = decided(for_foot(long.ball_spot, "left"), side)
    assert planned is None and decision._kick_foot == "left"
    # the left foot's spot beyond the walk's reach: the right foot's, kicked inward
    far_right = at_right_spot + [0.0, -(spec.reposition.max_walk_m - 0.05)]
    _, (walk, _) = decided(far_right, side)
    assert walk.foot == "right"
    with pytest.raises(ValueError, match="inward_within_deg"):
        long.model_validate({**long.model_dump(), "inward_within_deg": long.within_deg + 1.0})


def test_a_refused_outward_far_kick_walks_again_with_its_foot(spec):
    """A far kick refused after its walk, its foot kicking outward, walks again to the
    direction's spot for that foot (the spec's min_inward_deg would leave it none)."""
    from types import SimpleNamespace

    from agent.kick_decision import KickOnce
    from behaviors.kick.reposition import Reposition, for_foot

    long = spec.reposition.long_kick
    side = 0.5 * (long.inward_within_deg + long.within_deg)
    spot = for_foot(long.ball_spot, "left")
    decision = KickOnce(side, long.beyond_m + 0.5, "auto", 0.4, 0.02, reposition=spec.reposition)
    decision.walks = [Reposition("left", spot, np.zeros(3))]
    decision._kick_foot, decision._state, decision._long_walked = "left", "kick", True
    requests = []
    kick = SimpleNamespace(done=lambda: True, log=SimpleNamespace(refused="out of reach",
                                                                  plan=None))
    behaviors = SimpleNamespace(current_name="kick", current=kick,
                                request=lambda name, **kw: requests.append((name, kw)))
    world = SimpleNamespace(time_s=5.0, ball=SimpleNamespace(
        known=True, speed=0.0, position=np.array([spot[0] + 0.06, spot[1], 0.042])))
    decision._after_kick(world, behaviors)
    assert not decision.finished and len(decision.walks) == 2
    assert decision.walks[-1].foot == "left" and requests[-1][0] == "walk_to_pose"
