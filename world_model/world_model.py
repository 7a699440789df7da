"""What the agent believes, built only from its Perception.

The robot's own state (joint angles, torso orientation from the IMU, foot loads, fallen or not),
the game state and the messages heard; the body in the robot's ground frame
(:attr:`WorldModel.body`, world_model.body_frame); the ball (:attr:`WorldModel.ball`, a Kalman
filter in the robot frame, world_model.ball_tracker); the robot's pose on the field
(:attr:`WorldModel.localisation`, :attr:`WorldModel.pose`); other players
(:attr:`WorldModel.players`).

Frames: the **robot frame** (origin on the ground below the pelvis, x forward, y left, z up) and
the **field frame** (origin at the centre spot, x toward the right-hand goal, y left).
"""
from __future__ import annotations

import math
from collections import deque
from functools import lru_cache

import numpy as np

from agent.interface import JOINT_NAMES, GameState, Perception, Vision
from configs import CONFIG_DIR, load, preset_path
from configs.schema import AgentSpec, FieldSpec
from configs.world_model_schema import WorldModelSpec
from world_model.ball_tracker import BallTracker, RollingModel
from world_model.body_frame import BodyFrame, compose, inverse, transform_points, wrap_angle
from world_model.field import FieldGeometry
from world_model.localisation import Localisation
from world_model.orientation import OrientationFilter
from world_model.players import PlayerTracker
from world_model.team_messages import TeamMessage, encode

WORLD_MODEL_CONFIG = CONFIG_DIR / "world_model.yaml"
FIELD_MARGIN_M = 0.5  # a field is recognised when it fits this much better than any other


@lru_cache(maxsize=4)
def load_world_model_spec(path: str = str(WORLD_MODEL_CONFIG)) -> WorldModelSpec:
    return load(WorldModelSpec, path)


@lru_cache(maxsize=4)
def _default_field(name: str) -> FieldGeometry:
    return FieldGeometry(load(FieldSpec, preset_path("field", name)))


@lru_cache(maxsize=1)
def field_presets() -> tuple[FieldGeometry, ...]:
    """Every field preset of configs/field (for ``field: auto``)."""
    return tuple(FieldGeometry(load(FieldSpec, path))
                 for path in sorted((CONFIG_DIR / "field").glob("*.yaml")))


def match_field(landmarks: dict[str, np.ndarray], candidates) -> tuple[FieldGeometry, float] | None:
    """The field whose landmark layout best explains landmarks seen together (robot-frame
    points by name), by the RMS mismatch of their pairwise ground distances, and that mismatch;
    None when fewer than two landmarks or when no candidate fits clearly better than the others."""
    names = [n for n in landmarks if all(n in c.landmarks for c in candidates)]
    if len(names) < 2:
        return None
    seen = np.array([landmarks[n][:2] for n in names])
    i, j = np.triu_indices(len(names), 1)
    observed = np.hypot(*(seen[i] - seen[j]).T)
    scored = []
    for candidate in candidates:
        truth = np.array([candidate.landmarks[n][:2] for n in names])
        expected = np.hypot(*(truth[i] - truth[j]).T)
        scored.append((float(np.sqrt(np.mean((observed - expected) ** 2))), candidate))
    scored.sort(key=lambda item: item[0])
    if len(scored) > 1 and scored[1][0] - scored[0][0] < FIELD_MARGIN_M:
        return None  # these landmarks look alike on two fields (e.g. one goal's posts)
    return scored[0][1], scored[0][0]


_ROLLING: dict[tuple, RollingModel] = {}


def _rolling(spec) -> RollingModel:
    """One tabulated rolling model per distinct table (shared by the agents of a process)."""
    key = (tuple(spec.rolling.speeds_mps), tuple(spec.rolling.deceleration_mps2),
           spec.max_speed_mps)
    if key not in _ROLLING:
        _ROLLING[key] = RollingModel(spec.rolling, spec.max_speed_mps)
    return _ROLLING[key]


class WorldModel:
    """Updated once per cycle with :meth:`update`.

    Optional arguments: the world-model settings (default configs/world_model.yaml), the field
    (default: the preset named there) and a RobotModel to share (default: its own).
    """

    def __init__(self, spec: AgentSpec, cycle_s: float, world_spec: WorldModelSpec | None = None,
                 field: FieldGeometry | None = None, robot_model=None) -> None:
        self.spec, self.cycle_s = spec, cycle_s
        self.world_spec = world_spec or load_world_model_spec()
        # field: given, or the preset named in the settings, or ("auto") recognised from the
        # distances between the first landmarks seen together
        self._field_pending = field is None and self.world_spec.field == "auto"
        if field is None:
            field = (field_presets()[0] if self._field_pending
                     else _default_field(self.world_spec.field))
        self.field = field
        self.orientation = OrientationFilter(spec.orientation_filter)
        self.time_s = 0.0
        self.joint_angles = np.zeros(len(JOINT_NAMES))
        self.joint_rates = np.zeros(len(JOINT_NAMES))
        self.gyro_radps = np.zeros(3)
        self.foot_load_n = {"left": 0.0, "right": 0.0}
        self.game: GameState | None = None
        self.last_vision: Vision | None = None
        self.heard: list[tuple[int, str]] = []
        body_spec = self.world_spec.body_frame
        self.body = BodyFrame(robot_model, tilt_gain=body_spec.tilt_gain,
                              odometry_yaw=body_spec.odometry_yaw, yaw_gain=body_spec.yaw_gain,
                              deadband_m=body_spec.odometry_deadband_m,
                              deadband_rad=math.radians(body_spec.odometry_deadband_deg))
        self.ball = BallTracker(self.world_spec.ball, _rolling(self.world_spec.ball))
        self.localisation = Localisation(self.world_spec.localisation, self.field)
        self.players = PlayerTracker(self.world_spec.players)
        self.odometry = np.zeros(3)
        self._odometry_log: deque[tuple[float, np.ndarray]] = deque(maxlen=8)
        self._was_fallen = False

    def update(self, perception: Perception) -> None:
        self.time_s = perception.time_s
        self.joint_angles = perception.joint_angles
        self.joint_rates = perception.joint_rates
        self.orientation.update(perception.gyro_radps, perception.accelerometer_mps2, self.cycle_s)
        self.gyro_radps = perception.gyro_radps
        left, right = float(perception.left_foot.force_n[2]), float(perception.right_foot.force_n[2])
        self.foot_load_n = {"left": left, "right": right}
        self.game = perception.game
        self.heard = perception.heard
        body = self.body
        body.update(perception.joint_angles, self.orientation.rotation, left, right,
                    perception.time_s, perception.gyro_radps, self.cycle_s)
        fallen = self.fallen
        odometry = body.odometry if (body.odometry_valid and not fallen) else np.zeros(3)
        self.odometry = odometry
        self._odometry_log.append((perception.time_s, odometry))
        # 1. the pose: odometry, then vision
        localisation = self.localisation
        was_localised, pose_before = localisation.localised, localisation.pose.copy()
        localisation.predict(odometry, perception.time_s, perception.game)
        if self._was_fallen and not fallen:
            localisation.after_fall()
        self._was_fallen = fallen
        vision = perception.vision
        state = motion = None
        if vision is not None:
            self.last_vision = vision
            state = body.at(vision.time_s)
            motion = self._motion_since(vision.time_s)
            if self._field_pending and len(vision.landmarks) >= 2 and not fallen:
                self._recognise_field(vision, state)
            if not fallen:  # lying, the camera's pose is too uncertain for the pose estimate
                self.localisation.observe(vision, state, motion)
        # 2. the ball, its frame moved by the pose's change when localised (the odometry's
        # yaw misses the torso's wobble, which vision sees), by the odometry otherwise
        self.ball.predict(perception.time_s,
                          self._ball_frame_motion(odometry, was_localised, pose_before))
        if vision is not None:
            if vision.ball is not None:
                radius = self.world_spec.ball.radius
                position = state.ball_on_ground(vision.ball, radius,
                                                self.world_spec.ball.on_ground_method)
                self.ball.update(position[:2], vision.time_s,
                                 self.ball.measurement_covariance(position, state.camera.position))
            self.players.observe(vision, state, motion, self.pose, perception.time_s,
                                 self.localised)
        self.players.hear(perception.heard, perception.time_s, perception.game)
        self.players.predict(perception.time_s)

    def _motion_since(self, time_s: float) -> np.ndarray:
        """The robot frame's odometry motion from `time_s` to now."""
        motion = None
        for t, odometry in self._odometry_log:
            if t > time_s + 1e-9 and np.any(odometry):
                motion = odometry if motion is None else compose(motion, odometry)
        return np.zeros(3) if motion is None else np.asarray(motion, dtype=float)

    def _ball_frame_motion(self, odometry: np.ndarray, was_localised: bool,
                           pose_before: np.ndarray) -> np.ndarray:
        if not np.any(odometry) or not (was_localised and self.localisation.localised):
            return odometry  # standing still: exactly zero
        change = compose(inverse(pose_before), self.localisation.pose)
        jump = (math.hypot(change[0] - odometry[0], change[1] - odometry[1])
                > self.world_spec.ball.frame_jump_m
                or abs(float(wrap_angle(change[2] - odometry[2])))
                > math.radians(self.world_spec.ball.frame_jump_deg))
        return odometry if jump else change  # a relocalisation is not a motion

    def _recognise_field(self, vision: Vision, state) -> None:
        seen = {n: state.polar_to_robot(p) for n, p in vision.landmarks.items()}
        found = match_field(seen, field_presets())
        if found is None or found[1] > 0.2:
            return
        self._field_pending = False
        if found[0].spec.name != self.field.spec.name:
            self.field = found[0]
            self.localisation = Localisation(self.world_spec.localisation, self.field)

    # --- what the decisions read ----------------------------------------------------------

    @property
    def fallen(self) -> bool:
        return self.orientation.tilt > math.radians(self.spec.fallen_tilt_deg)

    @property
    def pose(self) -> np.ndarray:
        """The robot frame's pose on the field (x m, y m, theta rad)."""
        return self.localisation.pose

    @property
    def localised(self) -> bool:
        return self.localisation.localised

    @property
    def ball_field(self) -> np.ndarray | None:
        """The ball (x, y) in the field frame: own estimate carried by the pose, else the latest
        heard from a teammate; None if unknown."""
        if self.ball.known and self.localised:
            return self.ball.field_position(self.pose)
        heard = self.players.heard_ball(self.time_s)
        return None if heard is None else heard

    def team_message(self, intention: str = "none") -> str:
        """This robot's pose, ball and intention as a team message (world_model.team_messages),
        ready for Action.say."""
        ball = self.ball.known and self.localised
        return encode(TeamMessage(
            pose=tuple(float(v) for v in self.pose),
            ball=tuple(float(v) for v in self.ball.field_position(self.pose)) if ball else None,
            ball_velocity=(tuple(float(v) for v in self.ball.field_velocity(self.pose))
                           if ball else (0.0, 0.0)),
            ball_age_s=self.ball.age_s if ball else 0.0, intention=intention,
            fallen=self.fallen, localised=self.localised))

    def to_field(self, points_robot) -> np.ndarray:
        """Robot-frame points (N, 2+) -> field frame (x, y)."""
        return transform_points(self.pose, points_robot)[:, :2]

    def notify_beam(self, x: float, y: float, theta: float) -> None:
        """The agent beamed itself to (x, y, theta) (field frame): the pose is known; the ball
        estimate keeps its field position."""
        known = self.ball.initialised and self.localised
        ball_field = self.ball.field_position(self.pose) if known else None
        self.localisation.reset_to(np.array([x, y, theta]))
        self.body.reset()
        if ball_field is not None:
            self.ball.x[:2] = transform_points(inverse(self.pose), ball_field)[0, :2]
            self.ball.x[2:] = 0.0
        else:
            self.ball.reset()
