"""Where the robot's body parts are, in the robot's own ground frame, from joints and the IMU.

Frames (SI units, radians):

* **torso frame**: the root of the Pinocchio model (x forward, y left, z up of the torso);
* **gravity frame**: the orientation filter's frame (z up, yaw arbitrary); the torso's rotation in
  it is :attr:`world_model.orientation.OrientationFilter.rotation`;
* **robot frame** (the frame of everything this module returns): origin on the ground directly
  below the pelvis-frame origin, z up (against gravity), x the torso's forward direction projected
  on the ground, y to the left. The ground is the plane through the origin of the support sole
  (the loaded one when foot forces are given, else the lower one);
* **camera frame**: ``CameraTop_frame`` (x along the optical axis, y left, z up), the frame vision's
  polar coordinates (distance m, horizontal rad +left, vertical rad +up) are relative to.

:class:`BodyFrame` is updated once per cycle and keeps a few past states, so that a vision update,
which describes the world at its own ``time_s`` (one cycle before it arrives), is converted with
the camera pose of that moment (:meth:`BodyFrame.at`). It also provides the robot frame's motion
between cycles (:attr:`BodyFrame.odometry`): translation from the leg kinematics of the support
foot (which does not move on the ground), rotation from the support sole's yaw, the IMU's heading,
or the gyroscope's yaw rate pulled toward the sole's yaw (``odometry_yaw``), with a dead band
that makes a robot standing still report exactly zero.

Options (configs/world_model.yaml, ``body_frame``): ``tilt_gain`` corrects the IMU's tilt toward
the loaded sole's, assumed flat on the ground (walking in the simulator the orientation filter
alone errs by 16 deg on average, corrected 1.4 deg).

A 2D pose or motion is an array ``(x m, y m, theta rad)``; :func:`compose`, :func:`inverse` and
:func:`transform_points` operate on them.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from behaviors.motion.robot_model import RobotModel
from world_model.orientation import nearest_rotation

FRAMES = {"camera": "CameraTop_frame", "pelvis": "pelvis", "left_sole": "l_sole",
          "right_sole": "r_sole"}
MIN_SUPPORT_LOAD_N = 5.0  # below this total sole load the forces do not pick the support foot
MAX_TILT_FOR_SOLE_RAD = math.radians(30.0)  # beyond, no sole is taken to be flat on the ground


# --- 2D poses ---------------------------------------------------------------------------------

def wrap_angle(angle):
    """Angle(s) wrapped to [-pi, pi) (a float for a float, an array for an array)."""
    if isinstance(angle, (float, int)):
        return (angle + math.pi) % (2 * math.pi) - math.pi
    return (np.asarray(angle) + math.pi) % (2 * math.pi) - math.pi


def compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pose a then motion b expressed in a's frame: a ∘ b (both (x, y, theta))."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1 = float(b[0]), float(b[1])
    c, s = math.cos(a2), math.sin(a2)
    return np.array([a0 + c * b0 - s * b1, a1 + s * b0 + c * b1,
                     (a2 + float(b[2]) + math.pi) % (2 * math.pi) - math.pi])


def inverse(a: np.ndarray) -> np.ndarray:
    """The inverse 2D transform of a (x, y, theta)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return np.array([-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2]])


def transform_points(pose: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Points (N, 2+) given in the frame `pose` -> the parent frame (x, y only; extra columns kept)."""
    points = np.array(points, dtype=float, ndmin=2)
    c, s = math.cos(pose[2]), math.sin(pose[2])
    x, y = points[:, 0].copy(), points[:, 1].copy()
    points[:, 0] = pose[0] + c * x - s * y
    points[:, 1] = pose[1] + s * x + c * y
    return points


# --- frames -----------------------------------------------------------------------------------

class Frame(NamedTuple):
    """A body frame's pose in the robot frame: rotation (3x3, columns = the frame's axes) and
    position (3,) m."""

    rotation: np.ndarray
    position: np.ndarray

    def to_robot(self, points_local: np.ndarray) -> np.ndarray:
        """Points (3,) or (N, 3) in this frame -> robot frame."""
        return np.asarray(points_local) @ self.rotation.T + self.position

    def to_local(self, points_robot: np.ndarray) -> np.ndarray:
        """Points (3,) or (N, 3) in the robot frame -> this frame."""
        return (np.asarray(points_robot) - self.position) @ self.rotation


@dataclass(frozen=True)
class BodyState:
    """The body at one instant, every pose in the robot frame (see the module docstring)."""

    time_s: float
    camera: Frame
    pelvis: Frame  # position (0, 0, pelvis height above the ground)
    torso: Frame
    left_sole: Frame
    right_sole: Frame
    support: str  # "left" or "right": the sole that defines the ground
    heading_rad: float  # the robot frame's x axis in the orientation filter's gravity frame
    support_known: bool  # True when a foot carries load (or no forces were given)

    def sole(self, side: str) -> Frame:
        return self.left_sole if side == "left" else self.right_sole

    def polar_to_robot(self, polar: np.ndarray) -> np.ndarray:
        """Vision polar (distance, horizontal, vertical) in the camera frame, (3,) or (N, 3)
        -> Cartesian (x, y, z) m in the robot frame, same shape."""
        return self.camera.to_robot(polar_to_camera(polar))

    def ball_on_ground(self, polar: np.ndarray, ball_radius: float,
                       method: str = "distance") -> np.ndarray:
        """Centre of a ball resting on the ground, robot frame (x, y, z=ball_radius), from one
        polar observation (3,) of it. Methods:

        * ``"distance"`` (default): the measured point (distance and both angles), z set to the
          radius. With the league's noise (distance 0.1 %, angles 0.12-0.15 deg, a 5 mm camera
          calibration error) and IMU tilt errors it is the most accurate: 4-8 mm mean in the
          plane from 0.2 to 5 m (tests/test_body_frame.py compares the three);
        * ``"sphere"``: the point at the measured distance from the camera on the plane
          z = ball_radius nearest to the measured point (as good beyond 1 m, worse nearer, where the
          camera's height error is amplified);
        * ``"ray"``: the viewing ray intersected with the plane z = ball_radius, ignoring the
          measured distance: its error grows with the square of the distance (30 mm at 1.5 m,
          75 mm at 2.5 m with a 0.3 deg tilt error): only for a camera without range.

        Falls back to the measured point when the geometry has no solution (the ball above the
        camera's horizon for "ray", nearer than the camera's height for "sphere").
        """
        measured = self.polar_to_robot(polar)
        if method == "distance":
            measured[2] = ball_radius
            return measured
        c = self.camera.position
        dz = ball_radius - c[2]
        if method == "ray":
            direction = measured - c
            if direction[2] >= -1e-6:
                return measured
            point = c + direction * (dz / direction[2])
            point[2] = ball_radius
            return point
        if method != "sphere":
            raise ValueError(f"unknown ball_on_ground method {method!r}")
        distance = float(polar[0])
        rho_sq = distance * distance - dz * dz
        horizontal = measured[:2] - c[:2]
        norm = math.hypot(horizontal[0], horizontal[1])
        if rho_sq <= 0.0 or norm < 1e-9:
            return measured
        xy = c[:2] + horizontal * (math.sqrt(rho_sq) / norm)
        return np.array([xy[0], xy[1], ball_radius])

    def robot_to_polar(self, points_robot: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`polar_to_robot`: where the camera would see robot-frame points."""
        return camera_to_polar(self.camera.to_local(points_robot))


def polar_to_camera(polar: np.ndarray) -> np.ndarray:
    """Polar (distance, horizontal, vertical), (3,) or (N, 3) -> Cartesian camera frame."""
    polar = np.asarray(polar, dtype=float)
    d, h, v = polar[..., 0], polar[..., 1], polar[..., 2]
    cv = np.cos(v)
    return np.stack([d * cv * np.cos(h), d * cv * np.sin(h), d * np.sin(v)], axis=-1)


def camera_to_polar(points: np.ndarray) -> np.ndarray:
    """Cartesian camera frame (3,) or (N, 3) -> polar (distance, horizontal, vertical)."""
    points = np.asarray(points, dtype=float)
    x, y, z = points[..., 0], points[..., 1], points[..., 2]
    return np.stack([np.sqrt(x * x + y * y + z * z), np.arctan2(y, x),
                     np.arctan2(z, np.hypot(x, y))], axis=-1)


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class BodyFrame:
    """Forward kinematics of the NAO into the robot frame, one :meth:`update` per cycle.

    ``update(joint_angles, torso_rotation, left_load_n, right_load_n, time_s)`` returns the new
    :class:`BodyState` (also :attr:`state`); :attr:`odometry` is the robot frame's motion since
    the previous update, (dx m, dy m, dtheta rad) in the previous robot frame.
    """

    def __init__(self, robot_model: RobotModel | None = None, history: int = 6,
                 tilt_gain: float = 0.0, odometry_yaw: str = "kinematic",
                 yaw_gain: float = 0.02, deadband_m: float = 0.0,
                 deadband_rad: float = 0.0) -> None:
        """`tilt_gain` (0..1): each update, the fraction by which the torso's tilt is pulled
        from the IMU's estimate (propagated by its rotation increments) toward the tilt given by
        the leg kinematics with the loaded sole flat on the ground (0: the IMU's tilt as is).
        The orientation filter's accelerometer correction suffers from a walking robot's
        accelerations; the support sole does not."""
        self.robot_model = robot_model or RobotModel()
        self.tilt_gain = tilt_gain
        if odometry_yaw not in ("kinematic", "imu", "fused"):
            raise ValueError("odometry_yaw must be 'kinematic', 'imu' or 'fused', "
                             f"got {odometry_yaw!r}")
        self.odometry_yaw = odometry_yaw
        self.yaw_gain = yaw_gain
        # Standing, the joint sensors' noise makes the kinematic odometry jitter (a fraction of
        # a millimetre, bounded: it telescopes). Motion is held back until it exceeds the dead
        # band, so that a robot standing still reports exactly zero.
        self.deadband_m, self.deadband_rad = deadband_m, deadband_rad
        self._pending = np.zeros(3)
        self._yaw_kinematic = self._yaw_fused = 0.0
        self._imu_previous: np.ndarray | None = None
        self._fused: np.ndarray | None = None
        model = self.robot_model.model
        self._model, self._data = model, model.createData()
        self._frame_ids = {key: self.robot_model.frame_id(name) for key, name in FRAMES.items()}
        self._frame_items = tuple(self._frame_ids.items())
        self._q = pin.neutral(model)
        self._q_index = self.robot_model._q_index  # noqa: SLF001 (the interface's joint order)
        self._history: deque[BodyState] = deque(maxlen=history)
        self.state: BodyState | None = None
        self.odometry = np.zeros(3)
        self.odometry_valid = False

    def reset(self) -> None:
        """Forget the history (after a beam: the next update gives zero odometry)."""
        self._history.clear()
        self._imu_previous = self._fused = None
        self._yaw_kinematic = self._yaw_fused = 0.0
        self._pending = np.zeros(3)
        self.state = None
        self.odometry = np.zeros(3)
        self.odometry_valid = False

    def update(self, joint_angles: np.ndarray, torso_rotation: np.ndarray,
               left_load_n: float | None = None, right_load_n: float | None = None,
               time_s: float = 0.0, gyro_radps: np.ndarray | None = None,
               dt_s: float | None = None) -> BodyState:
        """Compute the body state from 24 joint angles (rad, JOINT_NAMES order), the torso's
        rotation in the gravity frame (3x3) and, optionally, the normal loads of the soles (N)
        and the gyroscope (rad/s, torso frame, for ``odometry_yaw="fused"``) over `dt_s`."""
        state = self.compute(joint_angles, torso_rotation, left_load_n, right_load_n, time_s,
                             fuse_tilt=self.tilt_gain > 0.0)
        previous = self.state
        if previous is not None:
            self.odometry = self._motion(previous, state)
            if self.odometry_yaw == "fused" and gyro_radps is not None and dt_s:
                self.odometry = self._fused_motion(previous, state, gyro_radps, dt_s)
            self.odometry_valid = state.support_known and previous.support_known
            if self.deadband_m > 0.0 or self.deadband_rad > 0.0:
                pending = compose(self._pending, self.odometry)
                if (math.hypot(pending[0], pending[1]) > self.deadband_m
                        or abs(pending[2]) > self.deadband_rad):
                    self.odometry, self._pending = pending, np.zeros(3)
                else:
                    self.odometry, self._pending = np.zeros(3), pending
        else:
            self.odometry = np.zeros(3)
            self.odometry_valid = False
        self.state = state
        self._history.append(state)
        return state

    def compute(self, joint_angles: np.ndarray, torso_rotation: np.ndarray,
                left_load_n: float | None = None, right_load_n: float | None = None,
                time_s: float = 0.0, fuse_tilt: bool = False) -> BodyState:
        """The body state for these inputs (with `fuse_tilt`, the kinematic tilt correction,
        which keeps state between calls; without, a pure function)."""
        q = self._q
        q[self._q_index] = joint_angles
        model, data = self._model, self._data
        pin.forwardKinematics(model, data, q)
        placements = {key: (m.rotation, m.translation) for key, m in
                      ((key, pin.updateFramePlacement(model, data, fid))
                       for key, fid in self._frame_items)}
        r = np.asarray(torso_rotation, dtype=float)
        if fuse_tilt:
            r = self._fuse_tilt(r, placements, left_load_n, right_load_n)
        # Heading: the torso's x axis on the ground; when the torso lies (x axis vertical) the
        # z axis takes over continuously (x_h - x_z * z_h).
        hx = r[0, 0] - r[2, 0] * r[0, 2]
        hy = r[1, 0] - r[2, 0] * r[1, 2]
        heading = math.atan2(hy, hx)
        level = _rot_z(-heading) @ r  # torso rotation in the robot frame's axes
        rotated = {key: (level @ rot, level @ pos) for key, (rot, pos) in placements.items()}
        lz, rz = rotated["left_sole"][1][2], rotated["right_sole"][1][2]
        support_known = True
        if left_load_n is not None and right_load_n is not None:
            total = left_load_n + right_load_n
            if total >= MIN_SUPPORT_LOAD_N:
                support = "left" if left_load_n >= right_load_n else "right"
            else:
                support, support_known = ("left" if lz <= rz else "right"), False
        else:
            support = "left" if lz <= rz else "right"
        pelvis_position = rotated["pelvis"][1]
        origin = np.array([pelvis_position[0], pelvis_position[1],
                           rotated[f"{support}_sole"][1][2]])
        frames = {key: Frame(rot, pos - origin) for key, (rot, pos) in rotated.items()}
        return BodyState(time_s=time_s, camera=frames["camera"], pelvis=frames["pelvis"],
                         torso=Frame(level, -origin), left_sole=frames["left_sole"],
                         right_sole=frames["right_sole"], support=support,
                         heading_rad=heading, support_known=support_known)

    def _fuse_tilt(self, imu: np.ndarray, placements: dict, left_load_n, right_load_n
                   ) -> np.ndarray:
        """The torso rotation with its tilt corrected toward the support sole's (see __init__)."""
        if self._fused is None or self._imu_previous is None:
            predicted = imu
        else:
            predicted = self._fused @ (self._imu_previous.T @ imu)
        self._imu_previous = imu
        # Upright by the fused estimate or by the IMU filter's own: after a fall the fused
        # tilt could be left 40 deg off, and judged by itself alone it never came back (the
        # robot then saw the ball 20 cm nearer than it was and kicked the air).
        upright = max(predicted[2, 2], imu[2, 2]) > math.cos(MAX_TILT_FOR_SOLE_RAD)
        if upright and left_load_n is not None and right_load_n is not None and \
                left_load_n + right_load_n >= MIN_SUPPORT_LOAD_N:
            sole = placements["left_sole" if left_load_n >= right_load_n else "right_sole"][0]
            up = predicted @ sole[:, 2]  # the sole's normal, in the gravity frame
            axis = np.array([up[1], -up[0], 0.0])  # up x z
            sin_angle = math.hypot(up[0], up[1])
            if sin_angle > 1e-12:
                angle = math.atan2(sin_angle, up[2]) * self.tilt_gain
                predicted = pin.exp3(axis / sin_angle * angle) @ predicted
        self._fused = nearest_rotation(predicted)
        return self._fused

    def _fused_motion(self, previous: BodyState, current: BodyState, gyro: np.ndarray,
                      dt_s: float) -> np.ndarray:
        """Odometry whose rotation follows the gyroscope's yaw rate (mapped to the vertical by
        the tilt) from cycle to cycle and the kinematic yaw in the long run (a complementary
        filter of gain `yaw_gain` per cycle). In the simulator, walking: 0.7 deg error over
        3 cycles, 2 deg over 0.5 s (kinematic alone: 2.7 and 3.1; gyroscope alone 0.75 and 4.6:
        it is sampled at the end of each cycle, after the motors' fastest motion; measured while
        the motors' targets stepped at the cycle's start, configs/sim.yaml)."""
        kinematic = self._motion(previous, current, "kinematic")
        rotation = self._fused if self._fused is not None else current.torso.rotation
        yaw_rate = float(rotation[2] @ np.asarray(gyro, dtype=float))
        self._yaw_kinematic += kinematic[2]
        fused = self._yaw_fused + yaw_rate * dt_s
        fused += self.yaw_gain * (self._yaw_kinematic - fused)
        dtheta = fused - self._yaw_fused
        self._yaw_fused = fused
        if abs(self._yaw_kinematic) > 1e3:  # keep the running sums small
            self._yaw_fused -= self._yaw_kinematic
            self._yaw_kinematic = 0.0
        return self._translation(previous, current, dtheta)

    def _translation(self, previous: BodyState, current: BodyState, dtheta: float) -> np.ndarray:
        side = current.support
        f0, f1 = previous.sole(side).position, current.sole(side).position
        c, s = math.cos(dtheta), math.sin(dtheta)
        return np.array([f0[0] - (c * f1[0] - s * f1[1]), f0[1] - (s * f1[0] + c * f1[1]), dtheta])

    def _motion(self, previous: BodyState, current: BodyState, mode: str | None = None
                ) -> np.ndarray:
        """The robot frame's motion from `previous` to `current`, in the previous robot frame:
        the support sole of `current` is assumed fixed on the ground. The rotation is the
        change of that sole's yaw in the robot frame (``odometry_yaw="kinematic"``, default) or
        the IMU's heading change (``"imu"``: in the simulator the gyroscope is sampled, not
        integrated, and misses a third of a walking robot's turns)."""
        side = current.support
        s0, s1 = previous.sole(side), current.sole(side)
        f0, f1 = s0.position, s1.position
        if (mode or self.odometry_yaw) in ("kinematic", "fused"):
            dtheta = float(wrap_angle(math.atan2(s0.rotation[1, 0], s0.rotation[0, 0])
                                      - math.atan2(s1.rotation[1, 0], s1.rotation[0, 0])))
        else:
            dtheta = float(wrap_angle(current.heading_rad - previous.heading_rad))
        c, s = math.cos(dtheta), math.sin(dtheta)
        return np.array([f0[0] - (c * f1[0] - s * f1[1]), f0[1] - (s * f1[0] + c * f1[1]), dtheta])

    def at(self, time_s: float) -> BodyState | None:
        """The stored state nearest in time to `time_s` (for vision, which arrives late)."""
        if not self._history:
            return None
        return min(self._history, key=lambda s: abs(s.time_s - time_s))

    def motion_since(self, time_s: float) -> np.ndarray:
        """The robot frame's motion from the stored state nearest `time_s` to now, in that
        state's robot frame (zero if not stored)."""
        past = self.at(time_s)
        if past is None or self.state is None or past is self.state:
            return np.zeros(3)
        motion = np.zeros(3)
        states = list(self._history)
        start = states.index(past)
        for a, b in zip(states[start:-1], states[start + 1:]):
            motion = compose(motion, self._motion(a, b))
        return motion

    # Convenience on the latest state -------------------------------------------------------

    def polar_to_robot(self, polar: np.ndarray) -> np.ndarray:
        """See :meth:`BodyState.polar_to_robot` (latest state)."""
        return self.state.polar_to_robot(polar)

    def ball_on_ground(self, polar: np.ndarray, ball_radius: float,
                       method: str = "distance") -> np.ndarray:
        """See :meth:`BodyState.ball_on_ground` (latest state)."""
        return self.state.ball_on_ground(polar, ball_radius, method)
