"""The active player's walk to the ball with its kick in mind (agent/approach.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.approach import aimed_approach_pose, aimed_end_in_robot_frame, facing_ball_pose
from behaviors.walk.footsteps import relative
from configs.keyframe_schema import OrbitSpec

ORBIT = OrbitSpec(orbit_radius_m=0.3, direct_within_deg=30.0, orbit_step_deg=40.0)
STOP, TOLERANCE = 0.17, math.radians(35.0)
STRAIGHT_AHEAD = [(STOP, 0.0)]


def waypoint_in_robot_frame(pose_in_waypoint) -> np.ndarray:
    """The waypoint's pose in the robot frame, from the robot's pose in the waypoint's frame."""
    return relative(np.asarray(pose_in_waypoint, float), np.zeros(3))


def test_facing_the_ball_the_walk_ends_short_of_it_on_the_line_to_it():
    pose = facing_ball_pose(np.array([0.6, 0.8]), STOP)  # 1 m away, 53 deg to the left
    goal = waypoint_in_robot_frame(pose)
    assert np.hypot(*goal[:2]) == pytest.approx(1.0 - STOP)
    assert goal[2] == pytest.approx(math.atan2(0.8, 0.6))
    assert math.atan2(goal[1], goal[0]) == pytest.approx(goal[2])


@pytest.mark.parametrize("offset_deg", [0.0, 20.0, -35.0])
def test_a_kick_within_the_tolerance_of_the_facing_heading_changes_nothing(offset_deg):
    """Facing the ball at the walk's end, the robot's heading is the ball's bearing now: a
    kick within the tolerance of it is played from there."""
    ball = np.array([0.9, -0.3])
    direction = math.atan2(ball[1], ball[0]) + math.radians(offset_deg)
    aimed = aimed_approach_pose(ball, direction, STRAIGHT_AHEAD, TOLERANCE, ORBIT)
    assert np.allclose(aimed, facing_ball_pose(ball, STOP), atol=1e-12)


@pytest.mark.parametrize("direction_deg", [50.0, -50.0])
def test_a_kick_beyond_the_tolerance_turns_the_end_pose_round_the_ball(direction_deg):
    """Nearer its end than the orbit's direct_within_deg, the walk goes straight to the pose
    with the ball `stop` straight ahead and the kick exactly `tolerance` off the heading."""
    ball, direction = np.array([0.5, 0.0]), math.radians(direction_deg)
    goal = waypoint_in_robot_frame(aimed_approach_pose(ball, direction, STRAIGHT_AHEAD, TOLERANCE, ORBIT))
    ball_at_goal = relative(goal, [ball[0], ball[1], 0.0])
    assert ball_at_goal[:2] == pytest.approx([STOP, 0.0], abs=1e-12)
    assert direction - goal[2] == pytest.approx(math.copysign(TOLERANCE, direction))


def test_a_kick_far_round_the_ball_circles_it_on_the_orbit():
    """A pass 120 deg to the left: the walk's next waypoint is on the orbit, facing the ball,
    led round it toward the end pose (to the robot's right, seen from the ball)."""
    ball = np.array([0.6, 0.0])
    goal = waypoint_in_robot_frame(aimed_approach_pose(ball, math.radians(120.0),
                                                       STRAIGHT_AHEAD, TOLERANCE, ORBIT))
    from_ball = goal[:2] - ball
    assert np.hypot(*from_ball) == pytest.approx(ORBIT.orbit_radius_m)
    seen_from_ball = math.degrees(math.atan2(from_ball[1], from_ball[0]))
    assert seen_from_ball == pytest.approx(180.0 + ORBIT.orbit_step_deg - 360.0)
    assert relative(goal, [ball[0], ball[1], 0.0])[1] == pytest.approx(0.0, abs=1e-12)  # faces it


def test_a_far_kick_ends_with_the_ball_at_the_spot_ahead_of_the_nearer_foot():
    """A far kick wants the ball at its spot ahead of a foot (right: y < 0; left mirrored):
    the end pose puts it at the spot nearer the robot, facing along the kick."""
    spots = [(0.15, -0.05), (0.15, 0.05)]
    for side in (1.0, -1.0):  # the ball 0.1 m to the left of the heading, then to the right
        ball, direction = np.array([0.5, 0.1 * side]), math.radians(3.0 * side)
        end = aimed_end_in_robot_frame(ball, direction, spots, 0.0)
        assert end[2] == pytest.approx(direction)
        at_end = relative(end, [ball[0], ball[1], 0.0])[:2]
        assert at_end == pytest.approx([0.15, 0.05 * side], abs=1e-12)  # the nearer side's foot
    assert np.allclose(aimed_end_in_robot_frame(ball, 0.0, spots[:1], 0.0),
                       waypoint_in_robot_frame(aimed_approach_pose(ball, 0.0, spots[:1], 0.0,
                                                                   ORBIT)))


def test_a_robot_already_at_an_end_pose_within_the_tolerance_stays():
    """With the ball at an off-centre spot (a far kick's, ahead of the right foot) and the kick
    5 deg off the heading, inside a 10 deg tolerance, the end pose is where the robot is: the
    tolerance is measured from the heading, not from the bearing of the ball."""
    spot = (0.15, -0.05)
    end = aimed_end_in_robot_frame(np.array(spot), math.radians(5.0), [spot, (0.15, 0.05)],
                                   math.radians(10.0))
    assert end == pytest.approx([0.0, 0.0, 0.0], abs=1e-12)


def test_mirrored_spots_tie_on_the_kick_line_and_the_first_is_taken():
    """A robot on the kick's line is equally near both feet's spots: the first (the right
    foot's) is taken, whatever the rounding; well off the line the nearer one is."""
    spots = [(0.15, -0.05), (0.15, 0.05)]
    for wobble in (0.0, 1e-9, -1e-9):
        end = aimed_end_in_robot_frame(np.array([0.6, wobble]), 0.0, spots, 0.0)
        assert relative(end, [0.6, wobble, 0.0])[1] == pytest.approx(-0.05, abs=1e-6)
    end = aimed_end_in_robot_frame(np.array([0.6, 0.2]), 0.0, spots, 0.0)
    assert relative(end, [0.6, 0.2, 0.0])[1] == pytest.approx(0.05, abs=1e-12)
