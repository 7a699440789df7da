"""The IMU complementary filter against synthetic data with known truth."""
from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from world_model.orientation import OrientationFilter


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
