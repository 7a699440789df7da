"""Torso orientation from the IMU: a complementary filter of gyroscope and accelerometer.

The gyroscope (rad/s, torso frame) is integrated every cycle; the accelerometer's reading of
gravity (torso frame) pulls roll and pitch back when the robot is not being shaken. Yaw is not
observable from the IMU and drifts with the gyroscope's noise (localisation corrects it).
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from configs.schema import OrientationFilterSpec


def nearest_rotation(matrix: np.ndarray) -> np.ndarray:
    """The rotation matrix nearest to a 3x3 `matrix` (Frobenius norm): removes the drift that
    repeated products of rotations accumulate. (Not ``pin.Quaternion(matrix)``: Pinocchio 4.1's
    quaternion built from a matrix leaks 80 bytes each time, 0.5 MB a minute per agent.)"""
    if not np.all(np.isfinite(matrix)):
        raise ValueError(f"a rotation estimate is not finite: {matrix!r}")
    u, _, vt = np.linalg.svd(matrix)
    if np.linalg.det(u @ vt) < 0.0:
        u[:, -1] = -u[:, -1]
    return u @ vt


class OrientationFilter:
    """Estimate of the torso rotation in a gravity-aligned frame (z up), as a rotation matrix."""

    GRAVITY_MPS2 = 9.81

    def __init__(self, spec: OrientationFilterSpec) -> None:
        self.spec = spec
        self.rotation = np.eye(3)
        self._initialised = False

    def reset(self, rotation: np.ndarray | None = None) -> None:
        self.rotation = np.eye(3) if rotation is None else np.array(rotation)
        self._initialised = rotation is not None

    def update(self, gyro_radps: np.ndarray, accelerometer_mps2: np.ndarray, dt_s: float) -> None:
        if not self._initialised:
            self._align_to(accelerometer_mps2, gain=1.0)
            self._initialised = True
            return
        self.rotation = self.rotation @ pin.exp3(np.asarray(gyro_radps) * dt_s)
        deviation = abs(np.linalg.norm(accelerometer_mps2) - self.GRAVITY_MPS2)
        if deviation < self.spec.max_accelerometer_deviation_mps2:
            self._align_to(accelerometer_mps2, self.spec.accelerometer_gain)
        self.rotation = nearest_rotation(self.rotation)

    def _align_to(self, accelerometer_mps2: np.ndarray, gain: float) -> None:
        """Rotate the estimate by `gain` of the angle between the estimated and measured up."""
        norm = np.linalg.norm(accelerometer_mps2)
        if norm < 1e-6:
            return
        up = self.rotation @ (accelerometer_mps2 / norm)  # measured up, in the world
        axis = np.array([up[1], -up[0], 0.0])  # up x z: turns the measured up onto z
        sin_angle = float(np.hypot(up[0], up[1]))
        if sin_angle < 1e-12:
            return
        angle = np.arctan2(sin_angle, up[2])
        self.rotation = pin.exp3(axis / sin_angle * angle * gain) @ self.rotation

    @property
    def tilt(self) -> float:
        """Angle (rad) between the torso's z axis and the vertical."""
        return float(np.arccos(np.clip(self.rotation[2, 2], -1.0, 1.0)))

    @property
    def roll_pitch(self) -> tuple[float, float]:
        r = self.rotation
        return float(np.arctan2(r[2, 1], r[2, 2])), float(-np.arcsin(np.clip(r[2, 0], -1, 1)))
