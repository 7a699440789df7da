"""The match decision layer: set plays, roles and places, and the active player's choice."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.ball_play import (DRIBBLE, PASS, SHOT, choose, kick_direction_deg, line_clear,
                             pass_options, shot_option)
from agent.roles import (ACTIVE, GOALKEEPER, SUPPORTER, active_player, goalkeeper_target,
                         role_of, supporter_target, time_to_ball)
from agent.situation import Mate, Situation, segment_distance
from agent.soccer_decision import set_play_owner
from configs import CONFIG_DIR, ConfigError, load
from configs.soccer_schema import SoccerSpec


@pytest.fixture(scope="module")
def spec() -> SoccerSpec:
    return load(SoccerSpec, CONFIG_DIR / "soccer.yaml")


@pytest.fixture(scope="module")
def aimed(spec) -> SoccerSpec:
    """The config with the aimed approach (approach.aim) enabled, as configs/soccer.yaml ships
    it: the tests of the aim do not depend on the shipped default."""
    a = spec.approach
    return spec.model_copy(update={"approach": a.model_copy(update={
        "aim": a.aim.model_copy(update={"enabled": True})})})


def situation(pose=(0.0, 0.0, 0.0), ball=(0.5, 0.0), mates=(), opponents=(), side="left", number=2):
    return Situation(number=number, pose=np.array(pose, float), ball=np.array(ball, float),
                     mates={m.number: m for m in mates},
                     opponents=[np.array(o, float) for o in opponents],
                     attack=1.0 if side == "left" else -1.0, half_length=4.5, half_width=3.0,
                     goal_width=1.5, side=side)


def mate(number, xy, heading=0.0, fallen=False):
    return Mate(number, np.array(xy, float), heading, fallen)


def test_set_plays_belong_to_the_side_named_in_the_mode():
    assert set_play_owner("KickOff_Left", "left") == "own"
    assert set_play_owner("corner_kick_right", "left") == "opponent"
    assert set_play_owner("KickIn_Right", "right") == "own"
    assert set_play_owner("PlayOn", "left") is None
    assert set_play_owner("Goal_Left", "left") is None  # a beam mode, not a set play


def test_the_player_soonest_at_the_ball_is_active_and_keeps_it(spec):
    r = spec.roles
    s = situation(pose=(0.0, 0.0, 0.0), ball=(1.0, 0.0), mates=[mate(3, (0.5, 0.0))])
    assert active_player(s, r) == 3
    assert role_of(s, r, 3) == SUPPORTER
    # the previous active player keeps the ball unless another is clearly sooner
    s = situation(pose=(0.3, 0.0, 0.0), ball=(1.0, 0.0), mates=[mate(3, (0.5, 0.0))])
    assert active_player(s, r, previous=2) == 2
    # a fallen teammate is slower by its get-up
    s = situation(pose=(0.0, 0.0, 0.0), ball=(1.0, 0.0), mates=[mate(3, (0.5, 0.0), fallen=True)])
    assert active_player(s, r) == 2
    assert time_to_ball((0, 0, math.pi), (1, 0), r) > time_to_ball((0, 0, 0.0), (1, 0), r)


def test_the_goalkeeper_plays_the_ball_only_near_its_goal(spec):
    r = spec.roles
    keeper = r.goalkeeper_number
    s = situation(pose=(-4.2, 0.0, 0.0), ball=(-2.0, 0.0), number=keeper,
                  mates=[mate(2, (1.0, 0.0))])
    assert active_player(s, r) == 2 and role_of(s, r, 2) == GOALKEEPER
    s = situation(pose=(-4.2, 0.0, 0.0), ball=(-3.9, 0.2), number=keeper,
                  mates=[mate(2, (1.0, 0.0))])
    assert active_player(s, r) == keeper and role_of(s, r, keeper) == ACTIVE


def test_supporters_stand_clear_inside_the_field_facing_the_ball(spec):
    s = situation(ball=(4.2, 2.8), mates=[mate(3, (4.0, 2.0))])
    for index in range(len(spec.support.offsets_m)):
        x, y, heading = supporter_target(s, spec.support, index)
        assert abs(x) <= 4.5 - spec.support.field_margin_m + 1e-9
        assert abs(y) <= 3.0 - spec.support.field_margin_m + 1e-9
        to_ball = math.atan2(2.8 - y, 4.2 - x)
        assert abs(math.remainder(heading - to_ball, 2 * math.pi)) < 1e-9
    x, y, _ = supporter_target(situation(ball=(0.0, 0.0)), spec.support, 0)
    assert math.hypot(x, y) >= spec.support.keep_from_ball_m - 1e-9
    assert x > 0  # the first supporter is ahead of the ball (attacking +x)
    x, _, _ = supporter_target(situation(ball=(0.0, 0.0), side="right"), spec.support, 0)
    assert x < 0


def test_the_goalkeeper_stands_before_its_goal_within_the_posts(spec):
    x, y, _ = goalkeeper_target(situation(ball=(-2.0, 2.5)), spec.support)
    assert x == pytest.approx(-4.5 + spec.support.goalkeeper_line_m)
    assert 0 < y <= 0.75
    x, _, _ = goalkeeper_target(situation(ball=(0.0, 0.0), side="right"), spec.support)
    assert x == pytest.approx(4.5 - spec.support.goalkeeper_line_m)


def test_a_shot_needs_range_and_an_open_goal(spec):
    b = spec.ball_play
    near = situation(ball=(3.0, 0.3))
    shot = shot_option(near, b)
    assert shot is not None and shot.kind == SHOT and shot.target[0] == 4.5
    # kicked past the line by the margin, at most the farthest kick
    to_target = float(np.linalg.norm(shot.target - near.ball))
    assert shot.distance_m == pytest.approx(b.shot_power_margin * to_target)
    far = shot_option(situation(ball=(4.5 - 0.99 * b.shot_range_m, 0.0)), b)
    assert far.distance_m == pytest.approx(min(b.shot_power_margin * 0.99 * b.shot_range_m,
                                               b.max_kick_distance_m))
    assert choose(near, b)[0].kind == SHOT
    assert shot_option(situation(ball=(-1.0, 0.0)), b) is None  # out of range
    # a wall of defenders on the goal line closes every point of the mouth
    wall = [(4.4, y) for y in np.linspace(-0.75, 0.75, 6)]
    assert shot_option(situation(ball=(3.0, 0.0), opponents=wall), b) is None


def test_an_open_goal_in_range_beats_the_carry_and_a_sideways_pass(spec):
    """At the edge of the range, a wide open goal is shot at rather than carried toward or
    passed beside; an opponent closing part of the mouth makes the shot worth less."""
    b = spec.ball_play
    edge = (4.5 - 0.95 * b.shot_range_m, 0.0)
    beside = mate(3, (edge[0], 1.5))
    best, _ = choose(situation(ball=edge, mates=[beside]), b)
    assert best.kind == SHOT
    open_goal = shot_option(situation(ball=edge), b)
    half_closed = shot_option(situation(ball=edge, opponents=[(4.3, 0.4)]), b)
    assert half_closed is not None and half_closed.utility < open_goal.utility
    nearer = shot_option(situation(ball=(edge[0] + 1.0, 0.0)), b)
    assert nearer.utility > open_goal.utility
    assert shot_option(situation(ball=(4.5 - 1.05 * b.shot_range_m, 0.0)), b) is None


def test_a_shot_range_beyond_the_kicks_reach_is_refused(tmp_path):
    bad = tmp_path / "soccer.yaml"
    text = (CONFIG_DIR / "soccer.yaml").read_text()
    assert "  shot_range_m: 2.7\n" in text
    reach = load(SoccerSpec, CONFIG_DIR / "soccer.yaml").ball_play.max_kick_distance_m
    beyond = str(reach + 0.5)
    bad.write_text(text.replace("  shot_range_m: 2.7\n", f"  shot_range_m: {beyond}\n"))
    with pytest.raises(ConfigError, match=rf"soccer.yaml: .*shot_range_m \({beyond} m\) must be "
                                          r"at most max_kick_distance_m"):
        load(SoccerSpec, bad)


def test_passes_go_forward_to_open_teammates(spec):
    b = spec.ball_play
    forward, back = mate(3, (1.5, 1.0)), mate(4, (-1.5, 0.0))
    s = situation(ball=(0.0, 0.0), mates=[forward, back])
    best, options = choose(s, b)
    assert best.kind == PASS and best.receiver == 3
    assert {o.kind for o in options} >= {PASS, DRIBBLE}
    assert best.distance_m == pytest.approx(b.kick_power_margin * math.hypot(1.5, 1.0))
    blocked = situation(ball=(0.0, 0.0), mates=[forward], opponents=[(0.75, 0.5)])
    assert pass_options(blocked, b) == []
    assert choose(blocked, b)[0].kind == DRIBBLE
    assert pass_options(situation(ball=(0.0, 0.0), mates=[mate(3, (1.5, 1.0), fallen=True)]), b) == []


def test_an_opponent_behind_the_ball_does_not_block_its_line(spec):
    b = spec.ball_play
    receiver = mate(3, (2.0, 0.0))
    close = 0.5 * b.open_m
    behind = situation(ball=(0.0, 0.0), mates=[receiver], opponents=[(-close, 0.0)])
    assert line_clear(behind, behind.ball, receiver.xy, b.open_m)
    assert [o.receiver for o in pass_options(behind, b)] == [3]
    for in_the_way in ((close, 0.0), (0.0, close), (1.0, close)):  # ahead of or beside the ball
        s = situation(ball=(0.0, 0.0), mates=[receiver], opponents=[in_the_way])
        assert not line_clear(s, s.ball, receiver.xy, b.open_m), in_the_way
        assert pass_options(s, b) == []
    # at the ball (within contest_m), an opponent blocks only in the ball's way
    near = dict(near_m=b.contest_m, near_clearance_m=b.contest_clearance_m)
    beside = situation(ball=(0.0, 0.0), mates=[receiver], opponents=[(0.05, 0.15)])
    assert not line_clear(beside, beside.ball, receiver.xy, b.blocked_m)
    assert line_clear(beside, beside.ball, receiver.xy, b.blocked_m, **near)
    ahead = situation(ball=(0.0, 0.0), mates=[receiver], opponents=[(0.1, 0.05)])
    assert not line_clear(ahead, ahead.ball, receiver.xy, b.blocked_m, **near)


def test_the_kick_direction_is_the_targets_bearing_from_the_ball_in_the_robot_frame():
    s = situation(pose=(0.0, 0.0, math.pi / 2), ball=(0.0, 0.2))
    assert kick_direction_deg(s, (1.0, 0.2)) == pytest.approx(-90.0)
    assert segment_distance((0.5, 1.0), (0, 0), (1, 0)) == pytest.approx(1.0)
    assert segment_distance((2.0, 0.0), (0, 0), (1, 0)) == pytest.approx(1.0)


def test_a_mistyped_soccer_key_is_named(tmp_path):
    bad = tmp_path / "soccer.yaml"
    bad.write_text((CONFIG_DIR / "soccer.yaml").read_text().replace("shot_range_m", "shot_rang_m"))
    with pytest.raises(ConfigError, match=r"soccer.yaml: key 'ball_play.shot_rang_m': unknown key"):
        load(SoccerSpec, bad)


def test_supporters_hold_their_places_while_a_teammate_passes(spec, monkeypatch):
    """The pass is aimed at where the receiver stood at the decision: supporters stand still
    while a teammate says it is passing, and walk to their places otherwise."""
    import agent.soccer_decision as soccer_decision
    from types import SimpleNamespace

    requests = []
    behaviors = SimpleNamespace(request=lambda name, **kwargs: requests.append(name))
    world = SimpleNamespace(time_s=0.0, team_message=lambda intention: intention)
    for intention, expected in (("pass", "stand"), ("go_to_ball", "walk_to_pose")):
        passer = Mate(2, np.array([0.3, 0.0]), 0.0, False, intention)
        s = situation(pose=(-2.0, 1.5, 0.0), ball=(0.5, 0.0), mates=[passer], number=3)
        monkeypatch.setattr(soccer_decision, "situation_from", lambda world, number, s=s: s)
        decision = soccer_decision.SoccerDecision(spec, 3, (-2.0, 1.5, 0.0))
        requests.clear()
        decision.decide(world, behaviors)
        assert decision.role == "supporter" and requests == [expected]
        assert decision.intention == ("receive" if intention == "pass" else "support")


def test_a_pass_not_kicked_yet_is_dropped_when_an_opponent_walks_into_its_line(spec):
    """Walking round the ball before a far pass takes seconds: an opponent that has come within
    blocked_m of the line meanwhile drops the pass (not an attempt); once the kick behavior is
    asked for, or with the line clear, the pass goes on."""
    from types import SimpleNamespace

    from agent.soccer_decision import KickRecord, SoccerDecision

    requests = []
    behaviors = SimpleNamespace(request=lambda name, **kwargs: requests.append(name))
    world = SimpleNamespace(time_s=12.0)
    for opponent, kicking, dropped in (((1.0, 0.1), False, True), ((1.0, 0.1), True, False),
                                       ((1.0, 0.3), False, False)):
        decision = SoccerDecision(spec, 3, (0.0, 0.0, 0.0))
        decision.kicks.append(KickRecord(10.0, "pass", (2.0, 0.0), 2, 2.2, 0.0, "pass to #2"))
        decision._situation = situation(ball=(0.0, 0.0), opponents=[opponent], number=3)
        decision._state = "kick"
        decision._sub = SimpleNamespace(kicking=kicking, finished=False, kick_request_s=None,
                                        kicked_foot=None,
                                        decide=lambda world, behaviors: None)
        requests.clear()
        decision._kicking(world, behaviors)
        record = decision.kicks[-1]
        assert (record.kicked is False and record.finished_s == 12.0) == dropped
        assert (record.dropped is not None) == dropped
        assert (decision._state == "play" and requests == ["stand"]) == dropped
    with pytest.raises(ValueError, match="blocked_m"):
        spec.ball_play.model_validate({**spec.ball_play.model_dump(), "blocked_m": 0.5})


def test_a_fall_ends_the_kick_in_progress(spec):
    """FallGuard tells the decision of a fall: a kick not yet asked for (still walking to its
    ball spot), or asked for but not started or refused, is dropped; one running and not
    refused was played; either way the player plays again once up, not waiting out
    give_up_s."""
    from types import SimpleNamespace

    from agent.soccer_decision import KickRecord, SoccerDecision
    from behaviors.walk.library import FallGuard

    world = SimpleNamespace(time_s=20.0)
    kick_log = SimpleNamespace(refused=None)
    behaviors = SimpleNamespace(behaviors={"kick": SimpleNamespace(log=kick_log)},
                                current_name="walk_to_pose", request=lambda name, **kw: None)
    # (asked for, the behavior running, refused) -> played
    for kicking, current, refused, played in ((False, "walk_to_pose", None, False),
                                              (True, "kick", None, True),
                                              (True, "stand", None, False),  # taken next cycle
                                              (True, "kick", "out of reach", False)):
        kick_log.refused, behaviors.current_name = refused, current
        decision = SoccerDecision(spec, 3, (0.0, 0.0, 0.0))
        decision.kicks.append(KickRecord(10.0, "shot", (4.5, 0.0), None, 2.8, 0.0, "shot"))
        decision._state, decision.intention = "kick", "kick"
        decision._sub = SimpleNamespace(kicking=kicking, kick_request_s=15.0 if kicking else None,
                                        kicked_foot="right" if kicking else None)
        guard = FallGuard(decision)
        guard.detector = SimpleNamespace(update=lambda world: None, falling=True)
        guard.decide(world, behaviors)
        record = decision.kicks[-1]
        assert guard.state == "falling" and decision._state == "play" and decision._sub is None
        assert decision.intention == "none"  # teammates are not told to wait for a pass
        assert record.finished_s == 20.0 and record.kicked is played
        assert (record.dropped == "the player fell") is not played
        assert record.requested_s == (15.0 if kicking else None)  # when the kick was asked for
        assert record.foot == ("right" if played else None)  # the foot, of a kick played


def test_players_walk_clear_of_the_other_robots_they_see(spec, monkeypatch):
    """Every walk of the decision layer gives the walk the other robots (teammates and
    opponents), in the robot frame, to keep clear of."""
    import agent.soccer_decision as soccer_decision
    from types import SimpleNamespace

    requests = []
    behaviors = SimpleNamespace(request=lambda name, **kwargs: requests.append((name, kwargs)))
    world = SimpleNamespace(time_s=0.0, team_message=lambda intention: intention,
                            pose=np.array([-2.0, 1.5, math.pi / 2]))
    s = situation(pose=tuple(world.pose), ball=(3.0, 0.0),
                  mates=[mate(2, (-2.0, 2.5)), mate(4, (2.8, 0.0))], opponents=[(-3.0, 1.5)],
                  number=3)  # number 4 plays the ball, number 3 supports
    monkeypatch.setattr(soccer_decision, "situation_from", lambda world, number: s)
    decision = soccer_decision.SoccerDecision(spec, 3, (-2.0, 1.5, 0.0))
    decision.decide(world, behaviors)
    (name, kwargs), = requests
    assert name == "walk_to_pose"
    seen = kwargs["obstacles"](world)
    # facing +y: a teammate 1 m to the field's +y is 1 m ahead, the opponent at -x on the left
    assert np.allclose(seen, [(1.0, 0.0), (-1.5, -4.8), (0.0, 1.0)], atol=1e-9)


def test_a_kick_just_refused_from_here_is_not_decided_again(spec):
    """With the ball already at its spot no walk helps, and the same kick decided again is
    refused again: within refusal_memory_s, the ball not moved, the best other option is
    decided (a carry straight ahead among them); a carry straight ahead refused as well leaves
    nothing: the player waits. Once the ball has moved, or the memory has passed, the choice
    is the usual one again."""
    from types import SimpleNamespace

    from agent.soccer_decision import SoccerDecision

    requests = []
    behaviors = SimpleNamespace(request=lambda name, **kwargs: requests.append(name))
    world = SimpleNamespace(time_s=30.0)
    s = situation(pose=(0.0, 0.0, math.radians(-50.0)), ball=(0.13, -0.15), number=3)
    decision = SoccerDecision(spec, 3, (0.0, 0.0, 0.0))
    decision._kicking = lambda world, behaviors: None
    decision._situation = s

    def decide_at(time_s, situation_now=s):
        world.time_s = time_s
        decision._situation = situation_now
        before = len(decision.kicks)
        decision._start_kick(world, behaviors, situation_now)
        return decision.kicks[-1] if len(decision.kicks) > before else None

    toward_goal = 50.0 + math.degrees(math.atan2(0.15, 4.5 - 0.13))
    first = decide_at(30.0)
    assert first.kind == "dribble" and first.direction_deg == pytest.approx(toward_goal, abs=0.1)
    decision._end_kick(world, kicked=False)  # refused
    second = decide_at(31.0)
    assert second.direction_deg == pytest.approx(0.0, abs=1e-9)
    assert "straight ahead: 52 deg just refused" in second.reason
    decision._end_kick(world, kicked=False)  # refused too: nothing left, the player waits
    requests.clear()
    assert decide_at(31.5) is None and requests == ["stand"]
    # the ball moved: the usual choice
    moved = situation(pose=s.pose, ball=(0.3, -0.15), number=3)
    assert abs(decide_at(32.0, moved).direction_deg) > 10.0
    decision._end_kick(world, kicked=False)
    # the memory passed: the usual choice
    later = decide_at(32.0 + spec.kick.refusal_memory_s + 0.1, moved)
    assert later.direction_deg == pytest.approx(decision.kicks[-2].direction_deg, abs=0.5)


def test_a_carry_straight_ahead_is_no_option_when_it_goes_back(spec):
    from types import SimpleNamespace

    from agent.soccer_decision import SoccerDecision

    world = SimpleNamespace(time_s=10.0)
    s = situation(pose=(-3.0, 0.0, math.pi), ball=(-3.2, 0.0), number=3)  # facing its own goal
    decision = SoccerDecision(spec, 3, (0.0, 0.0, 0.0))
    decision._kicking = lambda world, behaviors: None
    decision._situation = s
    decision._refusals.append((9.5, np.array([-3.2, 0.0]), 180.0))
    decision._start_kick(world, SimpleNamespace(request=lambda name, **kw: None), s)
    assert not decision.kicks or "straight ahead" not in decision.kicks[-1].reason


def test_the_walk_to_the_ball_ends_turned_toward_the_kick_it_plans(aimed, monkeypatch):
    """Within approach.aim.within_m the active player plans its kick each cycle and walks to
    where the kick's direction lies within the tolerance of its heading (agent/approach.py);
    farther, or without `aim`, it walks straight at the ball, facing it."""
    import agent.soccer_decision as soccer_decision
    from types import SimpleNamespace

    from agent.approach import aimed_approach_pose, facing_ball_pose

    a = aimed.approach
    requests = []
    behaviors = SimpleNamespace(request=lambda name, **kwargs: requests.append((name, kwargs)))
    # a teammate open 2 m to the robot's left: the pass is 90 deg off the heading
    disabled = a.aim.model_copy(update={"enabled": False})  # aim switched off
    for ball_x, aimed_spec, aims in ((0.8, a.aim, True), (1.5, a.aim, False), (0.8, None, False),
                                     (0.8, disabled, False)):
        ball = np.array([ball_x, 0.0])
        world = SimpleNamespace(time_s=0.0, team_message=lambda intention: intention,
                                pose=np.zeros(3),
                                ball=SimpleNamespace(known=True, position=np.array([*ball, 0.0])))
        s = situation(ball=tuple(ball), mates=[mate(2, (ball_x, 2.0))], number=3)
        monkeypatch.setattr(soccer_decision, "situation_from", lambda world, number, s=s: s)
        local = aimed.model_copy(update={"approach": a.model_copy(update={"aim": aimed_spec})})
        decision = soccer_decision.SoccerDecision(local, 3, (0.0, 0.0, 0.0))
        requests.clear()
        decision.decide(world, behaviors)
        (name, kwargs), = requests
        assert name == "walk_to_pose" and decision.intention == "go_to_ball"
        pose = kwargs["pose_estimate"](world)
        facing = facing_ball_pose(ball, a.stop_distance_m)
        if aims:
            assert choose(s, aimed.ball_play)[0].kind == PASS
            assert pose == pytest.approx(aimed_approach_pose(
                ball, math.pi / 2, [(a.stop_distance_m, 0.0)], math.radians(a.aim.tolerance_deg),
                a.aim.orbit))
            assert not np.allclose(pose, facing)
        else:
            assert pose == pytest.approx(facing)


def test_an_aimed_walk_is_over_at_its_end_pose_not_in_the_ready_window(aimed):
    """The ball 0.2 m straight ahead is in the ready window; with the pass planned 90 deg to
    the left the walk goes on round the ball, unless it has arrived; at the end pose (the ball
    straight ahead, the pass the tolerance off the heading) it is over."""
    from agent.soccer_decision import SoccerDecision

    a = aimed.approach
    s = situation(ball=(0.2, 0.0), mates=[mate(2, (0.2, 2.0))], number=3)
    decision = SoccerDecision(aimed, 3, (0.0, 0.0, 0.0))
    decision._aim = choose(s, aimed.ball_play)[0]
    assert decision._aim.kind == PASS
    assert not decision._ready(np.array([0.2, 0.0]), 0.2, s)
    # arrived (the walk stands until its error exceeds its hysteresis): over if the ball is
    # in the ready window, not if it is not (an earlier walk's arrival, far from the ball)
    assert decision._ready(np.array([0.2, 0.0]), 0.2, s, arrived=True)
    far = situation(ball=(0.6, 0.0), mates=[mate(2, (0.6, 2.0))], number=3)
    assert not decision._ready(np.array([0.6, 0.0]), 0.6, far, arrived=True)
    turn = math.radians(90.0 - a.aim.tolerance_deg)  # the end heading, field frame
    pose = (0.2 - a.stop_distance_m * math.cos(turn), -a.stop_distance_m * math.sin(turn), turn)
    at_end = situation(pose=pose, ball=(0.2, 0.0), mates=[mate(2, (0.2, 2.0))], number=3)
    assert decision._ready(np.array([a.stop_distance_m, 0.0]), a.stop_distance_m, at_end)
    unaimed = SoccerDecision(aimed.model_copy(update={"approach": a.model_copy(
        update={"aim": None})}), 3, (0.0, 0.0, 0.0))
    assert unaimed._ready(np.array([0.2, 0.0]), 0.2, s)


def test_a_far_pass_is_walked_to_with_the_ball_at_the_far_kicks_spot(aimed):
    """A pass asked beyond the flat-sole kick (reposition.long_kick.beyond_m) ends its walk
    with the ball at the far kick's spot ahead of either foot and the heading along the kick
    (the far kick's own walk has then at most centimetres to correct); a nearer pass with the
    ball stop_distance_m straight ahead. The keyframe kicker has no such spot."""
    from agent.approach import aimed_end_in_robot_frame
    from agent.soccer_decision import SoccerDecision
    from behaviors.walk.footsteps import relative
    from configs.kick_schema import KickSpec

    reposition = load(KickSpec, CONFIG_DIR / "kick.yaml").reposition
    long, a = reposition.long_kick, aimed.approach
    ball = np.array([0.5, 0.0])
    for mate_m, kicker, far in ((2.0, "omni", True), (1.0, "omni", False), (2.0, "keyframe", False)):
        s = situation(ball=tuple(ball), mates=[mate(2, (ball[0] + mate_m, 0.0))], number=3)
        decision = SoccerDecision(aimed, 3, (0.0, 0.0, 0.0), kicker, reposition)
        decision._aim = choose(s, aimed.ball_play)[0]
        assert decision._aim.kind == PASS and (decision._aim.distance_m > long.beyond_m) == (mate_m > 1.5)
        direction, spots, tolerance = decision._aimed_end_inputs(ball, s)
        assert direction == pytest.approx(0.0)
        x, y = long.ball_spot
        if far:
            assert spots == [(x, y), (x, -y)] and tolerance == 0.0
            # on the kick's line: the ball ends at the first (right foot's) spot, facing the kick
            end = aimed_end_in_robot_frame(ball, direction, spots, tolerance)
            assert end[2] == pytest.approx(0.0)
            assert relative(end, [*ball, 0.0])[:2] == pytest.approx([x, y], abs=1e-12)
        else:
            assert spots == [(a.stop_distance_m, 0.0)]
            assert tolerance == pytest.approx(math.radians(a.aim.tolerance_deg))


def test_only_the_kinds_of_kick_in_aim_kinds_are_aimed_for(aimed):
    """With aim.kinds [pass, shot], a carry (no teammate to pass to, the goal out of range) is
    walked to facing the ball."""
    from agent.soccer_decision import SoccerDecision

    a = aimed.approach
    local = aimed.model_copy(update={"approach": a.model_copy(update={
        "aim": a.aim.model_copy(update={"kinds": [PASS, SHOT]})})})
    decision = SoccerDecision(local, 3, (0.0, 0.0, 0.0))
    alone = situation(ball=(0.8, 0.0), number=3)
    assert choose(alone, aimed.ball_play)[0].kind == DRIBBLE
    assert decision._approach_aim(alone, 0.8) is None
    passing = situation(ball=(0.8, 0.0), mates=[mate(2, (0.8, 2.0))], number=3)
    assert decision._approach_aim(passing, 0.8).kind == PASS
    shooting = situation(pose=(2.6, 0.0, 0.0), ball=(3.4, 0.0), number=3)
    assert decision._approach_aim(shooting, 0.8).kind == SHOT


def test_a_shot_is_walked_to_like_a_pass_of_its_power(aimed):
    """A shot kicked beyond the flat-sole kick (its distance_m: shot_power_margin times the
    way to the goal point) ends its walk with the ball at the far kick's spot, heading along
    the shot; a nearer one with the ball stop_distance_m ahead, within aim.tolerance_deg."""
    from agent.soccer_decision import SoccerDecision
    from configs.kick_schema import KickSpec

    reposition = load(KickSpec, CONFIG_DIR / "kick.yaml").reposition
    long, a = reposition.long_kick, aimed.approach
    for ball_x, far in ((2.9, True), (3.7, False)):  # the goal line at x 4.5
        s = situation(pose=(ball_x - 0.5, 0.0, 0.0), ball=(ball_x, 0.0), number=3)
        decision = SoccerDecision(aimed, 3, (0.0, 0.0, 0.0), "omni", reposition)
        decision._aim = decision._approach_aim(s, 0.5)
        assert decision._aim is not None and decision._aim.kind == SHOT
        assert (decision._aim.distance_m > long.beyond_m) == far
        direction, spots, tolerance = decision._aimed_end_inputs(np.array([0.5, 0.0]), s)
        target = decision._aim.target
        assert direction == pytest.approx(math.atan2(target[1], target[0] - ball_x))
        if far:
            x, y = long.ball_spot
            assert spots == [(x, y), (x, -y)] and tolerance == 0.0
        else:
            assert spots == [(a.stop_distance_m, 0.0)]
            assert tolerance == pytest.approx(math.radians(a.aim.tolerance_deg))
