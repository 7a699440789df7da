"""The referee: clock and halves, play modes, set plays, ball placement, last touch, events.

Pure logic on fake ball trajectories (no physics), and one short simulation: a ball rolled over a
touch line is given as a kick-in, with the ball held on the line where it left.
"""
from __future__ import annotations

import numpy as np
import pytest

from configs import CONFIG_DIR, ConfigError, load
from configs.schema import MatchSpec
from sim.referee import (BEFORE_KICK_OFF, GAME_OVER, HALF_TIME, PLAY_ON, PlayerState, Referee,
                         other)

R = 0.042  # ball radius
DT = 0.02


@pytest.fixture(scope="module")
def rules():
    return load(MatchSpec, CONFIG_DIR / "match.yaml").referee


def match_referee(field, rules, **overrides):
    """A referee with the shipped rules, some of them overridden (times kept short)."""
    settings = {"kick_off_delay_s": 0.1, "goal_pause_s": 0.2, "half_time_pause_s": 0.3}
    settings.update(overrides)
    halves = settings.pop("halves", 2)
    half_s = settings.pop("half_duration_s", 60.0)
    first = settings.pop("first_kick_off", None)
    return Referee.for_match(field, R, rules.model_copy(update=settings), halves=halves,
                             half_duration_s=half_s, first_kick_off=first)


def run(ref, ball, cycles=1, touches=(), players=()):
    """Update `cycles` times with the ball at `ball`; `touches` in the first cycle only."""
    events = []
    for k in range(cycles):
        events += ref.update(DT, np.array([ball[0], ball[1], ball[2] if len(ball) > 2 else R]),
                             touches if k == 0 else (), players)
    return events


def to_play_on(ref, side="left"):
    """From BeforeKickOff through the kick-off to PlayOn by a touch of the kicking team."""
    run(ref, (0, 0), cycles=10)
    assert ref.play_mode == f"KickOff_{side.capitalize()}"
    run(ref, (0, 0), touches=[(side, 3)])
    assert ref.play_mode == PLAY_ON


# --- goals -----------------------------------------------------------------------------------

def test_goal_needs_the_whole_ball_over_the_line_inside_the_mouth(spl_field):
    ref = Referee(spl_field, R, duration_s=60.0)
    half = spl_field.length / 2
    assert ref.goal_side(np.array([half + 0.03, 0.0, R])) is None  # on the line
    assert ref.goal_side(np.array([half + 0.05, 0.0, R])) == "right"
    assert ref.goal_side(np.array([-half - 0.05, 0.5, R])) == "left"
    assert ref.goal_side(np.array([half + 0.05, 1.0, R])) is None  # wide of the post
    assert ref.goal_side(np.array([half + 0.05, 0.0, 0.9])) is None  # over the bar


def test_free_play_referee_keeps_the_experiments_behaviour(spl_field):
    """Referee(field, radius, duration): PlayOn at once, goals counted, no set plays."""
    ref = Referee(spl_field, R, duration_s=1.0)
    assert ref.play_mode == BEFORE_KICK_OFF and ref.beam_allowed() and ref.ball_hold is None
    ref.update(DT, np.zeros(3))
    assert ref.play_mode == PLAY_ON and not ref.beam_allowed()
    events = ref.update(DT, np.array([spl_field.length / 2 + 0.1, 0.0, R]))
    assert [e.kind for e in events] == ["goal"] and events[0].scoring_side == "left"
    assert ref.score == {"left": 1, "right": 0} and ref.play_mode == PLAY_ON
    assert list(ref.ball_hold) == [0.0, 0.0]  # back to the centre spot, this cycle only
    ref.update(DT, np.array([0.0, spl_field.width / 2 + 0.5, R]))  # out: ignored
    assert ref.play_mode == PLAY_ON and ref.ball_hold is None
    for _ in range(60):
        ref.update(DT, np.zeros(3))
    assert ref.play_mode == GAME_OVER and ref.game_time_s == pytest.approx(1.0, abs=0.03)
    assert [e.kind for e in ref.events] == ["goal", "game_over"] and len(ref.goals) == 1


def test_goal_pause_then_kick_off_for_the_conceding_team(spl_field, rules):
    ref = match_referee(spl_field, rules)
    ref.team_names.update(left="blue", right="red")
    to_play_on(ref)
    events = run(ref, (spl_field.length / 2 + 0.1, 0.2))  # into the right-hand goal
    assert ref.play_mode == "Goal_Left" and ref.score == {"left": 1, "right": 0}
    goal = events[0].as_dict()
    assert goal["kind"] == "goal" and goal["side"] == "left" and goal["team"] == "blue"
    assert goal["score"] == {"left": 1, "right": 0} and goal["ball_xy_m"] == [0.0, 0.0]
    assert ref.beam_allowed() and list(ref.ball_hold) == [0.0, 0.0]
    events = run(ref, (0, 0), cycles=10)  # goal_pause_s 0.2 s
    assert ref.play_mode == "KickOff_Right" and [e.kind for e in events] == ["kick_off"]
    assert events[0].side == "right" and events[0].team == "red" and not ref.beam_allowed()
    run(ref, (0, 0), touches=[("right", 2)])
    assert ref.play_mode == PLAY_ON
    run(ref, (-spl_field.length / 2 - 0.1, 0.0))  # now the right side scores
    assert ref.play_mode == "Goal_Right" and ref.score == {"left": 1, "right": 1}
    run(ref, (0, 0), cycles=10)
    assert ref.play_mode == "KickOff_Left"


def test_no_goal_outside_play_on(spl_field, rules):
    ref = match_referee(spl_field, rules)
    run(ref, (0, 0), cycles=10)
    assert ref.play_mode == "KickOff_Left"
    run(ref, (spl_field.length / 2 + 0.1, 0.0))  # the ball is held at a kick-off: no goal
    assert ref.score == {"left": 0, "right": 0} and ref.play_mode == "KickOff_Left"


# --- clock, halves, kick-offs ----------------------------------------------------------------

def test_clock_halves_half_time_and_game_over(spl_field, rules):
    ref = match_referee(spl_field, rules, halves=2, half_duration_s=1.0, kick_off_delay_s=0.1)
    run(ref, (0, 0), cycles=5)  # BeforeKickOff: the clock stands still
    assert ref.play_mode == "KickOff_Left" and ref.game_time_s == 0.0 and ref.half == 1
    to_play_on(ref)
    cycles = 0
    while ref.play_mode == PLAY_ON and cycles < 100:
        run(ref, (0, 0))
        cycles += 1
    assert ref.play_mode == HALF_TIME and ref.game_time_s == pytest.approx(1.0)
    assert cycles == pytest.approx((1.0 - 11 * DT) / DT, abs=1)  # kick-off 10 cycles, touch 1
    assert ref.beam_allowed() and list(ref.ball_hold) == [0.0, 0.0]
    run(ref, (0, 0), cycles=10)  # half_time_pause_s 0.3: still half time, the clock stopped
    assert ref.play_mode == HALF_TIME and ref.game_time_s == pytest.approx(1.0)
    run(ref, (0, 0), cycles=6)
    # The second half: the side that did not kick off the first half kicks off.
    assert ref.play_mode == "KickOff_Right" and ref.half == 2
    run(ref, (0, 0), touches=[("right", 1)])
    run(ref, (0, 0), cycles=60)
    assert ref.play_mode == GAME_OVER and ref.game_time_s == pytest.approx(2.0)
    assert run(ref, (0, 0), cycles=5) == [] and ref.game_time_s == pytest.approx(2.0)
    kinds = [(e.kind, e.side, e.half) for e in ref.events]
    assert kinds == [("kick_off", "left", 1), ("half_time", None, 1), ("kick_off", "right", 2),
                     ("game_over", None, 2)]


def test_first_kick_off_and_alternation_follow_the_setting(spl_field, rules):
    ref = match_referee(spl_field, rules, halves=3, first_kick_off="right")
    assert [ref.kick_off_side(h) for h in (1, 2, 3)] == ["right", "left", "right"]
    run(ref, (0, 0), cycles=10)
    assert ref.play_mode == "KickOff_Right"


def test_the_clock_runs_in_set_plays_and_goal_pauses(spl_field, rules):
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    t = ref.game_time_s
    run(ref, (spl_field.length / 2 + 0.1, 0.0), cycles=5)
    assert ref.play_mode in ("Goal_Left",) and ref.game_time_s == pytest.approx(t + 5 * DT)


def test_beam_allowed_exactly_before_kick_off_after_goals_and_at_half_time(spl_field, rules):
    ref = match_referee(spl_field, rules, half_duration_s=0.5)
    seen = {}

    def note():
        seen.setdefault(ref.play_mode, ref.beam_allowed())

    note()
    for _ in range(10):
        run(ref, (0, 0))
        note()
    run(ref, (0, 0), touches=[("left", 1)])
    note()
    run(ref, (spl_field.length / 2 + 0.1, 0.0))
    note()
    for _ in range(12):
        run(ref, (0, 0))
        note()
    run(ref, (0, 0), touches=[("right", 1)])
    run(ref, (0, spl_field.width / 2 + 0.1))
    note()
    for _ in range(30):
        run(ref, (0, 0))
        note()
    assert seen == {BEFORE_KICK_OFF: True, "KickOff_Left": False, PLAY_ON: False,
                    "Goal_Left": True, "KickOff_Right": False, "KickIn_Left": False,
                    HALF_TIME: True}


# --- ball out: kick-in, corner, goal kick, by last touch -------------------------------------

def test_kick_in_for_the_team_that_did_not_touch_it_last_on_the_line_where_it_left(spl_field,
                                                                                  rules):
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    hw = spl_field.width / 2
    run(ref, (1.0, 2.5), touches=[("left", 2)])
    assert ref.last_touch == ("left", 2)
    run(ref, (1.0, hw - 0.01))  # on the line: in play
    assert ref.play_mode == PLAY_ON
    events = run(ref, (1.2, hw + 0.05))  # wholly over: crossed y = hw at x = 1.0 + 0.2 * 1/6
    assert ref.play_mode == "KickIn_Right" and events[0].kind == "kick_in"
    assert events[0].side == "right"
    assert ref.ball_hold == pytest.approx([1.0 + 0.2 * 0.01 / 0.06, hw])
    # The other touch line, touched last by the right side: a kick-in for the left.
    run(ref, (ref.ball_hold[0], ref.ball_hold[1]), touches=[("right", 1)])
    assert ref.play_mode == PLAY_ON
    run(ref, (-2.0, -hw + 0.2))
    run(ref, (-2.1, -hw - 0.1))
    assert ref.play_mode == "KickIn_Left" and ref.ball_hold[1] == pytest.approx(-hw)


def test_kick_in_inset_moves_the_ball_inside_the_touch_line(spl_field, rules):
    ref = match_referee(spl_field, rules, kick_in_inset_m=0.1)
    to_play_on(ref)
    run(ref, (0.5, spl_field.width / 2 + 0.1), touches=[("right", 1)])
    assert ref.play_mode == "KickIn_Left"
    assert ref.ball_hold[1] == pytest.approx(spl_field.width / 2 - 0.1)


def test_over_the_goal_line_goal_kick_or_corner_by_last_touch(spl_field, rules):
    hl, hw = spl_field.length / 2, spl_field.width / 2
    # The attackers (left) put it over the right-hand goal line, wide of the post: goal kick.
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    run(ref, (hl - 0.2, 1.5), touches=[("left", 3)])
    run(ref, (hl + 0.1, 1.6))
    assert ref.play_mode == "goal_kick_right"
    assert ref.ball_hold == pytest.approx([hl - rules.goal_kick_distance_m, 0.0])
    assert ref.events[-1].kind == "goal_kick" and ref.events[-1].side == "right"
    # The defenders (right) put it over their own goal line on the +y side: corner, left side.
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    run(ref, (hl - 0.2, 1.5), touches=[("right", 1)])
    run(ref, (hl + 0.1, 1.6))
    assert ref.play_mode == "corner_kick_left"
    assert ref.ball_hold == pytest.approx([hl, hw])
    assert ref.events[-1].kind == "corner" and ref.events[-1].side == "left"
    # Over the crossbar of the left goal, last touched by the left (its defenders): corner right,
    # on the -y side where it crossed.
    ref = match_referee(spl_field, rules, corner_inset_m=0.05)
    to_play_on(ref)
    run(ref, (-hl + 0.2, -0.3, 1.0), touches=[("left", 1)])
    run(ref, (-hl - 0.1, -0.35, 1.0))
    assert ref.play_mode == "corner_kick_right"
    assert ref.ball_hold == pytest.approx([-hl + 0.05, -hw + 0.05])


def test_last_touch_is_the_last_of_the_cycle_and_persists(spl_field, rules):
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    run(ref, (0.0, 1.0), touches=[("left", 1), ("right", 2)])
    assert ref.last_touch == ("right", 2)
    run(ref, (0.0, 2.0), cycles=5)  # nobody touches: it stays
    assert ref.last_touch == ("right", 2)
    run(ref, (0.0, spl_field.width / 2 + 0.1))
    assert ref.play_mode == "KickIn_Left"


# --- set plays: PlayOn on touch or timeout, the ball held, exclusion -------------------------

def test_set_play_goes_on_when_its_team_touches_the_ball(spl_field, rules):
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    run(ref, (0.0, spl_field.width / 2 + 0.1), touches=[("left", 1)])
    assert ref.play_mode == "KickIn_Right"
    run(ref, (0.0, spl_field.width / 2), touches=[("left", 2)])  # the opponents: no
    assert ref.play_mode == "KickIn_Right" and ref.ball_hold is not None
    run(ref, (0.0, spl_field.width / 2), touches=[("right", 3)])
    assert ref.play_mode == PLAY_ON and ref.ball_hold is None and ref.set_play is None
    assert ref.last_touch == ("right", 3)


@pytest.mark.parametrize("kind, timeout_key", [("kick_in", "kick_in_s"),
                                               ("kick_off", "kick_off_s")])
def test_set_play_goes_on_after_its_timeout(spl_field, rules, kind, timeout_key):
    timeouts = rules.set_play_timeout_s.model_copy(update={timeout_key: 0.5})
    ref = match_referee(spl_field, rules, set_play_timeout_s=timeouts)
    run(ref, (0, 0), cycles=5)
    assert ref.play_mode == "KickOff_Left"
    if kind == "kick_in":
        run(ref, (0, 0), touches=[("left", 1)])
        run(ref, (0.0, spl_field.width / 2 + 0.1))
        assert ref.play_mode == "KickIn_Right"
    run(ref, tuple(ref.ball_hold), cycles=24)
    assert ref.play_mode != PLAY_ON
    run(ref, tuple(ref.ball_hold))
    assert ref.play_mode == PLAY_ON and ref.ball_hold is None


def test_free_kick_opponents_inside_the_exclusion_radius_are_reported(spl_field, rules):
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    hw = spl_field.width / 2
    run(ref, (1.0, hw + 0.1), touches=[("left", 1)])
    assert ref.play_mode == "KickIn_Right"
    radius = rules.free_kick_exclusion_radius_m
    bx = ref.ball_hold[0]  # where the ball crossed the line from (0, 0)
    assert bx == pytest.approx(1.0 * 3.0 / 3.1)
    players = [PlayerState("left", 1, (bx, hw - 0.5)),  # too near
               PlayerState("left", 2, (bx, hw - radius - 0.1)),  # far enough
               PlayerState("right", 3, (bx, hw - 0.2))]  # the kicking team: may be near
    run(ref, tuple(ref.ball_hold), players=players)
    assert [(i.side, i.number, i.reason) for i in ref.intrusions] == \
        [("left", 1, "free_kick_distance")]
    target = np.array(ref.intrusions[0].target_xy)
    assert np.linalg.norm(target - ref.ball_hold) == pytest.approx(
        radius + rules.intruder_clearance_m)
    assert target[0] == pytest.approx(bx)  # straight away from the ball


def test_kick_off_placement_rules(spl_field, rules):
    ref = match_referee(spl_field, rules)
    run(ref, (0, 0), cycles=10)
    assert ref.play_mode == "KickOff_Left"
    radius, clear = spl_field.centre_circle_radius, rules.intruder_clearance_m
    players = [PlayerState("left", 1, (-0.3, 0.1)),  # kicking team in the circle: allowed
               PlayerState("left", 2, (0.2, 0.1)),  # ... also across the line inside it
               PlayerState("left", 3, (1.5, 1.0)),  # in the opponents' half outside it: no
               PlayerState("right", 1, (0.4, 0.0)),  # the other team in the circle: no
               PlayerState("right", 2, (-1.0, 1.0)),  # ... in the kicking team's half: no
               PlayerState("right", 3, (2.0, -1.0))]  # where it belongs
    run(ref, (0, 0), players=players)
    found = {(i.side, i.number): i for i in ref.intrusions}
    assert set(found) == {("left", 3), ("right", 1), ("right", 2)}
    assert found["left", 3].reason == "own_half" and found["left", 3].target_xy[0] == -clear
    assert found["right", 1].reason == "centre_circle"
    assert found["right", 1].target_xy == pytest.approx((radius + clear, 0.0))
    assert found["right", 2].target_xy == pytest.approx((clear, 1.0))


def test_the_ball_is_held_through_set_plays_and_released_in_play_on(spl_field, rules):
    ref = match_referee(spl_field, rules)
    assert list(ref.ball_hold) == [0.0, 0.0]  # BeforeKickOff: on the centre spot
    run(ref, (0, 0), cycles=10)
    assert list(ref.ball_hold) == [0.0, 0.0]  # KickOff
    run(ref, (0.01, 0), touches=[("left", 1)])
    assert ref.ball_hold is None


def test_new_events_returns_each_event_once(spl_field, rules):
    ref = match_referee(spl_field, rules)
    to_play_on(ref)
    assert [e.kind for e in ref.new_events()] == ["kick_off"]
    assert ref.new_events() == []
    run(ref, (spl_field.length / 2 + 0.1, 0.0))
    assert [e.kind for e in ref.new_events()] == ["goal"]
    assert [e.as_dict()["kind"] for e in ref.events] == ["kick_off", "goal"]


def test_other_side():
    assert other("left") == "right" and other("right") == "left"


# --- configuration ---------------------------------------------------------------------------

def test_a_mistyped_referee_key_names_the_file_and_the_key(tmp_path):
    text = (CONFIG_DIR / "match.yaml").read_text().replace("goal_pause_s:", "goal_paus_s:")
    path = tmp_path / "match.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"match\.yaml: key 'referee\.goal_paus_s': unknown key"):
        load(MatchSpec, path)


def test_a_bad_referee_value_names_the_key(tmp_path):
    text = (CONFIG_DIR / "match.yaml").read_text().replace("first_kick_off: left",
                                                           "first_kick_off: up")
    path = tmp_path / "match.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"key 'referee\.first_kick_off'"):
        load(MatchSpec, path)


# --- in the simulator ------------------------------------------------------------------------

def _simulation(spl_field, sim_spec, rules):
    """A match referee whose kick-off times out into PlayOn after 0.1 s (no kicker needed)."""
    from sim.nao_urdf import load_body
    from sim.simulation import Simulation

    timeouts = rules.set_play_timeout_s.model_copy(update={"kick_off_s": 0.1})
    ref = match_referee(spl_field, rules, kick_off_delay_s=0.0, set_play_timeout_s=timeouts)
    return Simulation(spl_field, sim_spec, load_body(), ref, seed=0), ref


def test_a_ball_rolled_over_a_touch_line_is_a_kick_in_on_the_line(spl_field, sim_spec, rules,
                                                                  stand_angles):
    simulation, ref = _simulation(spl_field, sim_spec, rules)
    try:
        near = simulation.add_player("blue", 1, "left", (-2.0, 0.0, 0.0), stand_angles, None)
        simulation.step()
        assert ref.play_mode == "KickOff_Left"
        assert simulation.world.ball_position()[:2] == pytest.approx([0.0, 0.0])
        for _ in range(5):
            simulation.step()
        assert ref.play_mode == PLAY_ON
        hw = spl_field.width / 2
        near.robot.place((1.0, hw - 0.6), 0.0, stand_angles)  # will be too near the kick-in
        simulation.world.place_ball((1.0, hw - 0.3), velocity_xy=(0.2, 1.5))
        for _ in range(100):
            simulation.step()
            if ref.play_mode != PLAY_ON:
                break
        assert ref.play_mode == "KickIn_Right"  # nobody touched it; it left the right half
        x_exit = ref.ball_hold[0]
        assert 1.0 < x_exit < 1.0 + 0.2 / 1.5 * 0.3 + 0.05 and ref.ball_hold[1] == hw
        for _ in range(5):  # held there until the right side plays it
            simulation.step()
        assert simulation.world.ball_position()[:2] == pytest.approx([x_exit, hw], abs=1e-3)
        assert np.linalg.norm(simulation.world.ball_velocity()) < 0.05
        # The left robot stood 0.6 m from the ball: moved out of the exclusion radius.
        distance = np.linalg.norm(near.robot.torso_pose().position[:2] - ref.ball_hold)
        assert distance > rules.free_kick_exclusion_radius_m
        assert any(e.kind == "kick_in" for e in simulation.events)
        assert ref.events[-1].kind == "kick_in" and ref.events[-1].side == "right"
    finally:
        simulation.close()


def test_the_last_touch_comes_from_the_ball_contacts(spl_field, sim_spec, rules, stand_angles):
    simulation, ref = _simulation(spl_field, sim_spec, rules)
    try:
        simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0), stand_angles, None)
        simulation.add_player("red", 2, "right", (1.0, 0.0, np.pi), stand_angles, None)
        for _ in range(6):
            simulation.step()
        assert ref.play_mode == PLAY_ON and ref.last_touch is None
        simulation.world.place_ball((1.5, 0.0), velocity_xy=(-1.2, 0.0))  # into red's feet
        for _ in range(50):
            simulation.step()
            if ref.last_touch is not None:
                break
        assert ref.last_touch == ("right", 2)
        simulation.world.place_ball((-1.5, 0.0), velocity_xy=(1.2, 0.0))  # into blue's heels
        for _ in range(50):
            simulation.step()
            if ref.last_touch != ("right", 2):
                break
        assert ref.last_touch == ("left", 1)
    finally:
        simulation.close()
