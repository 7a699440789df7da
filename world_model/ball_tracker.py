"""Ball tracking: a Kalman filter of the ball's position and velocity on the ground.

The filter runs in the **robot frame** (see world_model.body_frame: origin on the ground below the
pelvis, x forward, y left), the frame the kick plans in: every cycle :meth:`BallTracker.predict`
moves the ball by the rolling-friction model and moves the frame by the robot's odometry (with
zero odometry nothing is added: a standing robot's estimate only sharpens). Vision arrives late:
:meth:`BallTracker.update` takes the time the observation describes and brings it into the
current frame with the odometry recorded since. **Field-frame** estimates are the robot-frame ones
carried by the robot's pose on the field (:meth:`field_position`, :meth:`field_velocity`,
:meth:`field_state`), so that a relocalisation jump never corrupts the ball filter itself.

The rolling model (:class:`RollingModel`) is the deceleration of a freely rolling ball as a
function of its speed (measured in the simulator, configs/world_model.yaml): it predicts where
and when the ball stops (:meth:`BallTracker.stop`) and where and when it crosses a line
(:meth:`BallTracker.crossing`). Velocity is the ball's velocity over the ground, expressed in the
robot frame's axes. Outliers are rejected by a Mahalanobis gate; after a few consecutive
rejections (the ball was kicked or moved) the filter restarts from the newest observation.
"""
from __future__ import annotations

import bisect
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from configs.world_model_schema import BallTrackerSpec, RollingSpec
from world_model.body_frame import compose, inverse, transform_points


class RollingModel:
    """Straight-line rolling with a speed-dependent deceleration a(v) > 0 (piecewise linear).

    Tabulates, on a fine speed grid, the time T(v) and the distance S(v) a ball rolling at speed v
    takes to stop (dT/dv = 1/a, dS/dv = v/a), so that every prediction is two interpolations.
    """

    def __init__(self, spec: RollingSpec, max_speed_mps: float = 12.0,
                 resolution_mps: float = 0.001) -> None:
        self.knots = np.array(spec.speeds_mps)
        self.decelerations = np.array(spec.deceleration_mps2)
        n = int(math.ceil(max_speed_mps / resolution_mps)) + 1
        v = np.linspace(0.0, max_speed_mps, n)
        a = self.deceleration(v)
        dv = np.diff(v)
        self._v = v
        self._t = np.concatenate([[0.0], np.cumsum(dv * 0.5 * (1 / a[1:] + 1 / a[:-1]))])
        self._s = np.concatenate([[0.0], np.cumsum(dv * 0.5 * (v[1:] / a[1:] + v[:-1] / a[:-1]))])
        self.max_speed = max_speed_mps
        self._dv = float(v[1] - v[0])
        self._t_list, self._s_list = self._t.tolist(), self._s.tolist()

    def deceleration(self, speed):
        """a(v) in m/s^2 (beyond the last knot: the last value)."""
        return np.interp(speed, self.knots, self.decelerations)

    def stop_time(self, speed: float) -> float:
        """Seconds until a ball rolling at `speed` stops."""
        return float(np.interp(speed, self._v, self._t))

    def stop_distance(self, speed: float) -> float:
        """Metres a ball rolling at `speed` still travels."""
        return float(np.interp(speed, self._v, self._s))

    def _on_grid(self, table: list[float], speed: float) -> float:
        """Linear interpolation of a table over the uniform speed grid (pure Python: fast)."""
        k = speed / self._dv
        i = min(int(k), len(table) - 2)
        f = k - i
        return table[i] + f * (table[i + 1] - table[i])

    def advance(self, speed: float, dt: float) -> tuple[float, float]:
        """(distance travelled, new speed) after `dt` seconds from `speed`."""
        if speed <= 0.0:
            return 0.0, 0.0
        speed = min(speed, self.max_speed)
        t_list, s_list = self._t_list, self._s_list
        remaining = self._on_grid(t_list, speed) - dt
        s0 = self._on_grid(s_list, speed)
        if remaining <= 0.0:
            return s0, 0.0
        j = bisect.bisect_right(t_list, remaining)  # T is increasing in v
        j = min(max(j, 1), len(t_list) - 1)
        f = (remaining - t_list[j - 1]) / (t_list[j] - t_list[j - 1])
        new_speed = (j - 1 + f) * self._dv
        return s0 - self._on_grid(s_list, new_speed), new_speed

    def time_to_travel(self, speed: float, distance: float) -> float:
        """Seconds a ball at `speed` takes to travel `distance` (inf if it stops before)."""
        speed = min(speed, self.max_speed)
        s0 = float(np.interp(speed, self._v, self._s))
        if distance > s0:
            return math.inf
        if distance <= 0.0:
            return 0.0
        v_then = float(np.interp(s0 - distance, self._s, self._v))
        return float(np.interp(speed, self._v, self._t)) - float(np.interp(v_then, self._v, self._t))


@dataclass(frozen=True)
class Crossing:
    """Where (x, y, in the frame asked) and in how many seconds the ball crosses a line."""

    position: np.ndarray
    time_s: float


def path_crossing(rolling: RollingModel, position: np.ndarray, velocity: np.ndarray,
                  point: np.ndarray, direction: np.ndarray) -> Crossing | None:
    """Crossing of the rolling path from (position, velocity) with the line through `point` along
    `direction` (all 2D, one frame), or None if the ball stops first or moves away."""
    speed = float(np.hypot(velocity[0], velocity[1]))
    if speed < 1e-6:
        return None
    u = velocity / speed
    w = np.asarray(direction, dtype=float)[:2]
    det = -u[0] * w[1] + u[1] * w[0]  # solve position + s u = point + t w
    if abs(det) < 1e-12:
        return None
    d = np.asarray(point, dtype=float)[:2] - position
    s = (-d[0] * w[1] + d[1] * w[0]) / det
    if s < 0.0:
        return None
    time_s = rolling.time_to_travel(speed, s)
    if not math.isfinite(time_s):
        return None
    return Crossing(position + s * u, time_s)


class BallTracker:
    """Kalman filter of the ball (x, y, vx, vy) in the robot frame. Call :meth:`predict` once per
    cycle (with the cycle's odometry), then :meth:`update` with each observation."""

    def __init__(self, spec: BallTrackerSpec, rolling: RollingModel | None = None) -> None:
        self.spec = spec
        self.rolling = rolling or RollingModel(spec.rolling, spec.max_speed_mps)
        self._odometry_log: deque[tuple[float, np.ndarray]] = deque(maxlen=16)
        self._J = np.zeros((4, 4))
        self._q_dt, self._q_unit = None, np.zeros((4, 4))
        self.time_s: float | None = None
        self.reset()

    def reset(self) -> None:
        """Forget the ball (keeps the clock)."""
        self.x = np.zeros(4)
        self.P = np.eye(4)
        self.initialised = False
        self.last_seen_s = -math.inf
        self.rejections = 0
        self.observations = 0
        self._rejected: list[tuple[float, np.ndarray]] = []

    # --- state ----------------------------------------------------------------------------

    @property
    def position(self) -> np.ndarray:
        """Ball centre on the ground (x, y) m, robot frame, now."""
        return self.x[:2].copy()

    @property
    def position3d(self) -> np.ndarray:
        """Ball centre (x, y, radius) m, robot frame, now."""
        return np.array([self.x[0], self.x[1], self.spec.radius])

    @property
    def velocity(self) -> np.ndarray:
        """Ball velocity over the ground (vx, vy) m/s, in the robot frame's axes."""
        return self.x[2:].copy()

    @property
    def speed(self) -> float:
        return float(np.hypot(self.x[2], self.x[3]))

    @property
    def covariance(self) -> np.ndarray:
        """4x4 covariance of (x, y, vx, vy)."""
        return self.P.copy()

    @property
    def position_sigma_m(self) -> float:
        """Root of the largest eigenvalue of the position covariance."""
        p = self.P[:2, :2]
        tr, det = p[0, 0] + p[1, 1], p[0, 0] * p[1, 1] - p[0, 1] ** 2
        return math.sqrt(max(tr / 2 + math.sqrt(max(tr * tr / 4 - det, 0.0)), 0.0))

    @property
    def age_s(self) -> float:
        """Seconds since the last accepted observation (inf if never seen)."""
        if self.time_s is None:
            return math.inf
        return self.time_s - self.last_seen_s

    @property
    def known(self) -> bool:
        """An estimate exists and was confirmed within `lost_after_s`."""
        return self.initialised and self.age_s <= self.spec.lost_after_s

    # --- filter ---------------------------------------------------------------------------

    def predict(self, time_s: float, odometry: np.ndarray | None = None) -> None:
        """Advance to `time_s`: the ball rolls (friction model), the robot frame moves by
        `odometry` = (dx, dy, dtheta), the new frame's pose in the previous one."""
        if self.time_s is None:
            self.time_s = time_s
        dt = time_s - self.time_s
        self.time_s = time_s
        if odometry is not None and not (odometry[0] == 0.0 and odometry[1] == 0.0
                                         and odometry[2] == 0.0):
            odometry = np.asarray(odometry, dtype=float)
            self._odometry_log.append((time_s, odometry))
        else:
            odometry = None
        if not self.initialised:
            return
        if dt > 0.0:
            self._roll(dt)
        if odometry is not None:
            self._move_frame(odometry)

    def _roll(self, dt: float) -> None:
        x, spec = self.x, self.spec
        speed = math.hypot(x[2], x[3])
        if speed > 0.0:
            distance, new_speed = self.rolling.advance(speed, dt)
            u = x[2:] / speed
            x[:2] += distance * u
            x[2:] = new_speed * u
        sigma_a = spec.acceleration_sigma_mps2 + spec.acceleration_sigma_per_speed * speed
        q = sigma_a * sigma_a
        P = self.P
        # F = [[I, dt I], [0, I]] applied blockwise, then white-acceleration noise.
        P[:2, :] += dt * P[2:, :]
        P[:, :2] += dt * P[:, 2:]
        if dt != self._q_dt:  # the white-acceleration noise pattern, cached per time step
            self._q_dt = dt
            a, b, c = dt ** 3 / 3, dt ** 2 / 2, dt
            self._q_unit = np.array([[a, 0, b, 0], [0, a, 0, b], [b, 0, c, 0], [0, b, 0, c]])
        P += q * self._q_unit

    def _move_frame(self, odometry: np.ndarray) -> None:
        dx, dy, dtheta = float(odometry[0]), float(odometry[1]), float(odometry[2])
        c, s = math.cos(dtheta), math.sin(dtheta)
        x = self.x
        px, py, vx, vy = x[0] - dx, x[1] - dy, x[2], x[3]
        x[0], x[1] = c * px + s * py, -s * px + c * py  # R(-dtheta)
        x[2], x[3] = c * vx + s * vy, -s * vx + c * vy
        for k, (t, z) in enumerate(self._rejected):  # kept in the current frame too
            zx, zy = z[0] - dx, z[1] - dy
            self._rejected[k] = (t, np.array([c * zx + s * zy, -s * zx + c * zy]))
        J = self._J
        J[0, 0] = J[1, 1] = J[2, 2] = J[3, 3] = c
        J[0, 1] = J[2, 3] = s
        J[1, 0] = J[3, 2] = -s
        self.P = J @ self.P @ J.T
        spec = self.spec
        var = ((spec.odometry_translation_fraction * math.hypot(dx, dy)) ** 2
               + (spec.odometry_rotation_fraction * abs(dtheta) * math.hypot(x[0], x[1])) ** 2)
        self.P[0, 0] += var
        self.P[1, 1] += var

    def motion_since(self, time_s: float) -> np.ndarray:
        """The robot frame's motion from `time_s` to now (pose of now in the frame of then)."""
        recent = []
        for t, odometry in reversed(self._odometry_log):
            if t <= time_s + 1e-9:
                break
            recent.append(odometry)
        if not recent:
            return np.zeros(3)
        motion = recent[-1]
        for odometry in reversed(recent[:-1]):
            motion = compose(motion, odometry)
        return np.array(motion, dtype=float)

    def measurement_covariance(self, position: np.ndarray, camera_position: np.ndarray) -> np.ndarray:
        """2x2 covariance of a ball position derived from vision, robot frame: radial distance
        noise, tangential angle noise, the torso tilt error (times the camera height) and a floor
        for calibration and kinematics."""
        spec = self.spec
        delta = np.asarray(position[:2]) - np.asarray(camera_position[:2])
        horizontal = float(np.hypot(delta[0], delta[1]))
        distance = math.hypot(horizontal, float(camera_position[2]) - spec.radius)
        base = spec.floor_sigma_m ** 2 + (math.radians(spec.tilt_sigma_deg)
                                          * float(camera_position[2])) ** 2
        radial = base + (spec.distance_sigma_percent / 100 * distance) ** 2
        tangential = base + (math.radians(spec.angle_sigma_deg) * distance) ** 2
        if horizontal < 1e-6:
            return np.eye(2) * max(radial, tangential)
        u = delta / horizontal
        return radial * np.outer(u, u) + tangential * np.outer((-u[1], u[0]), (-u[1], u[0]))

    def update(self, position: np.ndarray, time_s: float | None = None,
               covariance: np.ndarray | None = None) -> bool:
        """Fuse a ball observation: `position` (x, y) m in the robot frame of `time_s` (the time
        the vision update describes; default now), with its 2x2 `covariance` (default: the
        floor). Returns False if it was rejected as an outlier."""
        now = self.time_s if self.time_s is not None else (time_s or 0.0)
        if self.time_s is None:
            self.time_s = now
        time_s = now if time_s is None else time_s
        z = np.asarray(position, dtype=float)[:2]
        motion = self.motion_since(time_s)
        if np.any(motion != 0.0):
            z = transform_points(inverse(motion), z)[0]
        R = (np.eye(2) * self.spec.floor_sigma_m ** 2 if covariance is None
             else np.asarray(covariance, dtype=float))
        lag = max(now - time_s, 0.0)
        if not self.initialised:
            self._start(z, R, lag)
            return True
        H = np.zeros((2, 4))
        H[0, 0] = H[1, 1] = 1.0
        H[0, 2] = H[1, 3] = -lag
        innovation = z - H @ self.x
        S = H @ self.P @ H.T + R
        S_inv = np.linalg.inv(S)
        if float(innovation @ S_inv @ innovation) > self.spec.gate_chi2:
            self.rejections += 1
            self._rejected.append((time_s, z))
            if self.rejections >= self.spec.max_rejections:
                self._start(z, R, lag, self._rejected)
                return True
            return False
        K = self.P @ H.T @ S_inv
        self.x = self.x + K @ innovation
        IKH = np.eye(4) - K @ H
        self.P = IKH @ self.P @ IKH.T + K @ R @ K.T
        speed = self.speed
        if speed > self.spec.max_speed_mps:
            self.x[2:] *= self.spec.max_speed_mps / speed
        self.rejections = 0
        self._rejected = []
        self.last_seen_s = time_s
        self.observations += 1
        return True

    def _start(self, z: np.ndarray, R: np.ndarray, lag: float,
               recent: list[tuple[float, np.ndarray]] | None = None) -> None:
        """Restart at observation z; with the recent (rejected) observations of the same ball
        its velocity is their mean velocity."""
        velocity, speed_var = np.zeros(2), self.spec.initial_speed_sigma_mps ** 2
        if recent and len(recent) >= 2 and recent[-1][0] - recent[0][0] > 0.03:
            (t0, z0), (t1, z1) = recent[0], recent[-1]
            velocity = (z1 - z0) / (t1 - t0)
            speed = float(np.hypot(*velocity))
            if speed > self.spec.max_speed_mps:
                velocity *= self.spec.max_speed_mps / speed
            speed_var = 2 * float(np.trace(R)) / (t1 - t0) ** 2 + 0.2 ** 2
        self.x = np.array([z[0] + velocity[0] * lag, z[1] + velocity[1] * lag, *velocity])
        self.P = np.zeros((4, 4))
        self.P[:2, :2] = R
        self.P[2:, 2:] = np.eye(2) * speed_var
        self._rejected = []
        self.initialised = True
        self.rejections = 0
        self.last_seen_s = (self.time_s or 0.0) - lag
        self.observations = 1

    # --- predictions (robot frame) --------------------------------------------------------

    def predicted(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """(position, velocity) `dt` seconds ahead, robot frame of now (the robot's own future
        motion not included)."""
        speed = self.speed
        if speed <= 0.0:
            return self.position, np.zeros(2)
        distance, new_speed = self.rolling.advance(speed, dt)
        u = self.x[2:] / speed
        return self.x[:2] + distance * u, new_speed * u

    def stop(self) -> tuple[np.ndarray, float]:
        """Where (x, y, robot frame) and in how many seconds the ball comes to rest."""
        speed = self.speed
        if speed <= 0.0:
            return self.position, 0.0
        u = self.x[2:] / speed
        return (self.x[:2] + self.rolling.stop_distance(speed) * u,
                self.rolling.stop_time(speed))

    def crossing(self, point, direction) -> Crossing | None:
        """Where and when the ball's path crosses the line through `point` along `direction`
        (robot frame), None if it stops first or rolls away from it."""
        return path_crossing(self.rolling, self.x[:2], self.x[2:], point, direction)

    # --- field frame ----------------------------------------------------------------------

    def field_position(self, robot_pose) -> np.ndarray:
        """Ball (x, y) in the field frame, for the robot at `robot_pose` = (x, y, theta)."""
        return transform_points(np.asarray(robot_pose, dtype=float), self.x[:2])[0, :2]

    def field_velocity(self, robot_pose) -> np.ndarray:
        c, s = math.cos(robot_pose[2]), math.sin(robot_pose[2])
        return np.array([c * self.x[2] - s * self.x[3], s * self.x[2] + c * self.x[3]])

    def field_state(self, robot_pose, pose_covariance: np.ndarray | None = None
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(position, velocity, 2x2 position covariance) in the field frame; the covariance
        adds the robot pose's (3x3, x y theta) when given."""
        c, s = math.cos(robot_pose[2]), math.sin(robot_pose[2])
        rot = np.array([[c, -s], [s, c]])
        cov = rot @ self.P[:2, :2] @ rot.T
        if pose_covariance is not None:
            p = rot @ self.x[:2]
            J = np.array([[1.0, 0.0, -p[1]], [0.0, 1.0, p[0]]])
            cov = cov + J @ np.asarray(pose_covariance) @ J.T
        return self.field_position(robot_pose), self.field_velocity(robot_pose), cov

    def field_stop(self, robot_pose) -> tuple[np.ndarray, float]:
        """Where (field frame) and in how many seconds the ball comes to rest."""
        position, time_s = self.stop()
        return transform_points(np.asarray(robot_pose, dtype=float), position)[0, :2], time_s

    def field_crossing(self, robot_pose, point, direction) -> Crossing | None:
        """:meth:`crossing` with the line given in the field frame (e.g. a goal line: point
        (x_goal, 0), direction (0, 1)); the crossing is returned in the field frame."""
        return path_crossing(self.rolling, self.field_position(robot_pose),
                             self.field_velocity(robot_pose), point, direction)
