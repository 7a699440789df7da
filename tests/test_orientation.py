"""The IMU complementary filter against synthetic data with known truth."""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from world_model.orientation import OrientationFilter, nearest_rotation


def _reading(rotation: np.ndarray) -> np.ndarray:
    return rotation.T @ np.array([0.0, 0.0, 9.81])  # at rest, the accelerometer reads up


def test_first_reading_gives_the_tilt(agent_spec):
    truth = pin.rpy.rpyToMatrix(0.2, -0.1, 0.0)
    f = OrientationFilter(agent_spec.orientation_filter)
    f.update(np.zeros(3), _reading(truth), 0.02)
    assert f.roll_pitch == pytest.approx((0.2, -0.1), abs=1e-9)


def test_gyro_drift_is_pulled_back_by_gravity(agent_spec):
    rng = np.random.default_rng(0)
    f = OrientationFilter(agent_spec.orientation_filter)
    truth = np.eye(3)
    f.update(np.zeros(3), _reading(truth), 0.02)
    bias = np.array([0.01, -0.01, 0.0])
    for _ in range(2000):  # 40 s with a biased gyro
        f.update(bias + rng.normal(0, 0.005, 3), _reading(truth) + rng.normal(0, 0.05, 3), 0.02)
    # Pure integration would be 0.57 rad off by now; the filter settles where the gravity pull
    # per cycle balances the drift per cycle.
    steady_error = np.linalg.norm(bias) * 0.02 / agent_spec.orientation_filter.accelerometer_gain
    assert f.tilt < 1.3 * steady_error


def test_rotation_is_tracked_by_the_gyro(agent_spec):
    f = OrientationFilter(agent_spec.orientation_filter)
    f.update(np.zeros(3), _reading(np.eye(3)), 0.02)
    rate = np.array([0.0, 0.5, 0.0])  # pitching forward at 0.5 rad/s for 1 s
    truth = np.eye(3)
    for _ in range(50):
        truth = truth @ pin.exp3(rate * 0.02)
        f.update(rate, _reading(truth), 0.02)
    assert f.roll_pitch[1] == pytest.approx(0.5, abs=0.01)
    assert np.allclose(f.rotation @ f.rotation.T, np.eye(3), atol=1e-9)


def test_nearest_rotation_removes_drift_and_keeps_the_rotation():
    truth = pin.rpy.rpyToMatrix(0.3, -0.2, 1.0)
    drifted = truth + 1e-4 * np.random.default_rng(1).normal(size=(3, 3))
    fixed = nearest_rotation(drifted)
    assert np.allclose(fixed.T @ fixed, np.eye(3), atol=1e-12)
    assert np.linalg.det(fixed) == pytest.approx(1.0, abs=1e-12)
    assert np.abs(fixed - truth).max() < 3e-4


def _resident_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096 / 1e6


@pytest.mark.skipif(not __import__("os").path.exists("/proc/self/statm"), reason="Linux only")
def test_filter_does_not_leak_native_memory(agent_spec):
    """pin.Quaternion(matrix) leaked 80 bytes a call (0.5 MB a minute per agent, filter and
    body frame): 100k updates, the 8 MB that leak would take, must not grow the process."""
    f = OrientationFilter(agent_spec.orientation_filter)
    gyro, up = np.array([0.01, -0.02, 0.03]), np.array([0.0, 0.0, 9.81])
    for _ in range(2000):
        f.update(gyro, up, 0.02)
    before = _resident_mb()
    for _ in range(100000):
        f.update(gyro, up, 0.02)
    assert _resident_mb() - before < 2.0


def test_nearest_rotation_of_a_reflection_is_a_proper_rotation():
    reflected = np.diag([1.0, 1.0, -1.0]) @ pin.rpy.rpyToMatrix(0.1, 0.2, 0.3)
    fixed = nearest_rotation(reflected)
    assert np.linalg.det(fixed) == pytest.approx(1.0)
    assert np.allclose(fixed.T @ fixed, np.eye(3))
    with pytest.raises(ValueError, match="not finite"):
        nearest_rotation(np.full((3, 3), np.nan))
