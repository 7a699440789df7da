"""Fall detection wiring, the safe fall and the get-up: keyframe playback, side detection,
retries, and get-ups in the simulator from the front and from the back."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.fall import BACK, FRONT, SafeFall, falling_direction
from behaviors.getup import GetUp
from behaviors.motion.keyframes import KeyframeMotion
from behaviors.walk.library import load_getup_config
from configs.walk_schema import KeyframeSpec


class _Orientation:
    def __init__(self, rotation=None):
        self.rotation = np.eye(3) if rotation is None else rotation

    @property
    def tilt(self):
        return float(np.arccos(np.clip(self.rotation[2, 2], -1, 1)))


class _World:
    def __init__(self, rotation=None):
        self.orientation = _Orientation(rotation)
        self.time_s = 0.0
        self.joint_angles = np.zeros(len(JOINT_NAMES))


def _rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def test_keyframe_motion_blends_from_the_start_posture_through_each_frame():
    frames = [KeyframeSpec(duration_s=0.5, joints_deg={"LKneePitch": 90.0}),
              KeyframeSpec(duration_s=0.5, hold_s=0.2, joints_deg={"LKneePitch": 0.0, "RKneePitch": 30.0})]
    start = np.zeros(len(JOINT_NAMES))
    start[JOINT_INDEX["HeadYaw"]] = 0.3
    motion = KeyframeMotion(frames, start)
    knee, right = JOINT_INDEX["LKneePitch"], JOINT_INDEX["RKneePitch"]
    assert motion.duration_s == pytest.approx(1.2)
    assert motion.at(0.0)[knee] == pytest.approx(0.0)
    assert motion.at(0.5)[knee] == pytest.approx(math.radians(90.0))
    assert motion.at(1.0)[knee] == pytest.approx(0.0) and motion.at(1.0)[right] == pytest.approx(math.radians(30))
    assert motion.at(5.0)[JOINT_INDEX["HeadYaw"]] == pytest.approx(0.3)  # untouched joints kept
    # smooth: no jump between consecutive 20 ms samples
    samples = np.array([motion.at(t) for t in np.arange(0, 1.3, 0.02)])
    assert np.max(np.abs(np.diff(samples, axis=0))) < math.radians(10)


def test_getup_picks_the_motion_for_the_side_it_lies_on_and_retries(stand_spec):
    spec = load_getup_config().getup
    getup = GetUp(spec, stand_spec, np.full(len(JOINT_NAMES), 5.0))
    world = _World(_rot_y(math.pi / 2))  # chest down
    getup.start(world)
    assert getup.side == FRONT
    world = _World(_rot_y(-math.pi / 2))  # chest up
    getup.start(world)
    assert getup.side == BACK and not getup.interruptible()
    # still lying at the end of the motion: it tries again, then gives up after retry_limit
    for _ in range(spec.retry_limit + 1):
        world.time_s += getup.motion.duration_s + 0.02
        getup.step(world)
    assert getup.done() and not getup.succeeded
    assert getup.attempts == spec.retry_limit + 1


def test_a_motion_that_rolls_the_robot_over_is_followed_by_the_motion_for_the_new_side(stand_spec):
    spec = load_getup_config().getup
    getup = GetUp(spec, stand_spec, np.full(len(JOINT_NAMES), 5.0))
    world = _World(_rot_y(-math.pi / 2))  # chest up
    getup.start(world)
    assert getup.side == BACK and getup.attempts == 1
    world.orientation.rotation = _rot_y(math.pi / 2)  # the back motion left it on its front
    world.time_s += getup.motion.duration_s + 0.02
    getup.step(world)
    assert getup.side == FRONT and getup.attempts == 1 and getup.chained == 1
    assert not getup.done()
    # the front get-up fails (still on the front): that is the next attempt, not a follow-up
    world.time_s += getup.motion.duration_s + 0.02
    getup.step(world)
    assert getup.side == FRONT and getup.attempts == 2 and getup.chained == 0


def _duration(frames):
    return sum(f.duration_s + f.hold_s for f in frames)


def test_flat_on_the_chest_the_front_getup_first_lifts_onto_the_forearms(stand_spec):
    spec = load_getup_config().getup
    getup = GetUp(spec, stand_spec, np.full(len(JOINT_NAMES), 5.0))
    threshold = math.radians(spec.front_flat_tilt_deg)
    # propped on the forearms, as a front fall lands the robot: the front motion alone
    getup.start(_World(_rot_y(threshold - math.radians(10))))
    assert getup.side == FRONT and not getup.flat
    assert getup.motion.duration_s == pytest.approx(_duration(spec.front))
    # flat on the chest (a failed attempt): the front_flat lead-in, then the front motion
    world = _World(_rot_y(threshold + math.radians(5)))
    getup.start(world)
    assert getup.side == FRONT and getup.flat
    assert getup.motion.duration_s == pytest.approx(_duration(spec.front_flat) + _duration(spec.front))
    first = getup.motion.at(spec.front_flat[0].duration_s)
    for name, value in spec.front_flat[0].joints_deg.items():
        assert first[JOINT_INDEX[name]] == pytest.approx(math.radians(value))
    # a failed attempt that ends flat on the chest: the retry starts with the lead-in
    getup.start(_World(_rot_y(threshold - math.radians(10))))
    world = _World(_rot_y(threshold + math.radians(5)))
    world.time_s = getup.motion.duration_s + 0.02
    getup.step(world)
    assert getup.attempts == 2 and getup.flat
    # the back get-up (its roll ends flat on the chest) ends with the same lead-in
    getup.start(_World(_rot_y(-math.pi / 2)))
    assert getup.side == BACK and not getup.flat
    assert getup.motion.duration_s == pytest.approx(_duration(spec.back) + _duration(spec.front_flat))


def test_getup_config_errors_name_the_key():
    from pydantic import ValidationError

    from configs.walk_schema import GetupSpec

    data = load_getup_config().getup.model_dump()
    with pytest.raises(ValidationError, match="getup.front_flat"):
        GetupSpec.model_validate({**data, "front_flat": []})
    with pytest.raises(ValidationError, match="front_flat_tilt_deg"):
        GetupSpec.model_validate({k: v for k, v in data.items() if k != "front_flat_tilt_deg"})


def test_safe_fall_takes_the_posture_for_the_direction_and_waits_until_still():
    spec = load_getup_config().fall
    fall = SafeFall(spec, np.full(len(JOINT_NAMES), 5.0))
    world = _World(_rot_y(0.9))  # tipping forward
    assert falling_direction(world.orientation.rotation) == FRONT
    fall.start(world)
    assert fall.direction == FRONT and not fall.done()
    for k in range(int(1.0 / 0.02)):
        world.time_s = k * 0.02
        world.orientation.rotation = _rot_y(math.pi / 2)
        targets = fall.step(world)
    for name, value in spec.front_posture_deg.items():
        assert targets[JOINT_INDEX[name]] == pytest.approx(math.radians(value))
    assert fall.done() and fall.interruptible()


@pytest.mark.slow
@pytest.mark.parametrize("direction", ["front", "back"])
def test_the_robot_gets_up_after_a_push_in_the_simulator(direction):
    from behaviors.walk.library import load_walk_config
    from sim.benchmarks.walk import getup_trial

    bench = load_walk_config().bench
    result = getup_trial(direction, bench, seed=3)
    assert result["fell"]
    assert result["success"], result
    assert result["getup_s"] < bench.getup_timeout_s
