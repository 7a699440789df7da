"""The Walk behavior: omnidirectional walking commanded by (vx, vy, omega).

``behaviors.request("walk", vx=0.2, vy=0.0, omega=0.3)`` (m/s, m/s, rad/s in the robot frame).
Requesting new arguments while walking does not restart the gait: the new command is taken up
by the footstep planner within its acceleration limits. ``vx = vy = omega = 0`` brings the walk
to rest (feet side by side); :meth:`Walk.done` is then True.

Safe switching: the walk is interruptible at rest, in each double-support phase (where new
commands take effect) and when the torso tilts beyond ``balance.give_way_tilt_deg`` (a fall
is on its way and the fall behavior must take over). A decision that wants another behavior
should first bring the walk to rest (command zero until ``done()``).

Balance: the torso's angular rate (the world model's gyroscope if it carries one, otherwise the
rate of its IMU orientation estimate, which integrates the gyroscope) is low-pass filtered and
fed back to the ankles and hips, and the torso tilt beyond a dead band to the ankles. The foot
force sensors can end a step early when the swing foot meets the ground.

Odometry: :attr:`Walk.odometry` is the planned pelvis pose (x, y, theta) in a frame fixed where
the walk first started; it stays continuous when the walk is stopped and started again.
"""
from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from agent.interface import JOINT_INDEX
from behaviors.base import Behavior
from behaviors.fall import torso_rate
from behaviors.motion.leg_ik import LegIK, rpy_from_pose12
from behaviors.motion.robot_model import RobotModel
from behaviors.stand import minimum_jerk
from behaviors.walk.footsteps import LEFT, RIGHT, compose, relative, side_sign, wrap_angle
from behaviors.walk.gait import GaitFrame, GaitGenerator
from configs.walk_schema import WalkSpec

if TYPE_CHECKING:
    from world_model.world_model import WorldModel


class Walk(Behavior):
    name = "walk"

    def __init__(self, spec: WalkSpec, cycle_s: float, robot_model: RobotModel,
                 base_posture: np.ndarray, ik: LegIK | None = None) -> None:
        self.spec, self.cycle_s = spec, cycle_s
        self.ik = ik or LegIK()
        self.gait = GaitGenerator(spec, cycle_s, robot_model, base_posture, self.ik)
        self._odometry = np.zeros(3)
        self._user_command = np.zeros(3)
        self._heading = 0.0
        self._intended_heading = 0.0
        self._heading_correction = 0.0
        self._odometry_heading_ref = 0.0
        self._last_time: float | None = None
        self._command = np.zeros(3)
        self._blend_from: np.ndarray | None = None
        self._blend_t0 = 0.0
        self._gyro = np.zeros(3)
        self._previous_rotation: np.ndarray | None = None
        self._tilt = 0.0
        self._roll_pitch_now = (0.0, 0.0)
        self._planned_target = None
        self.frame: GaitFrame | None = None

    # --- Behavior interface -------------------------------------------------------------

    def start(self, world: "WorldModel", vx: float = 0.0, vy: float = 0.0, omega: float = 0.0,
              **_ignored) -> None:
        self._command = np.array([vx, vy, omega], float)
        if not np.all(np.isfinite(self._command)):
            raise ValueError(f"walk command must be finite, got {self._command}")
        self._user_command = self._command.copy()
        running = (self._last_time is not None
                   and abs(world.time_s - self._last_time - self.cycle_s) < 0.5 * self.cycle_s)
        if running and self._blend_from is None:
            self._apply_command()
            return
        if not running:
            self._fresh_start(world)

    def step(self, world: "WorldModel") -> np.ndarray:
        self._sense(world)
        if self._blend_from is not None and world.time_s - self._blend_t0 >= self.spec.timing.start_blend_s:
            self._blend_from = None
        self._hold_heading()
        self._foot_force_timing(world)
        self._adjust_step()
        previous = self.frame
        frame = self.gait.update()
        self.frame = frame
        self._integrate_odometry(previous, frame)
        q = self._balance(frame.joints.copy(), frame)
        if self._blend_from is not None:
            s = minimum_jerk((world.time_s - self._blend_t0) / max(self.spec.timing.start_blend_s, 1e-9))
            q = self._blend_from + s * (q - self._blend_from)
        self._last_time = world.time_s
        return q

    def done(self) -> bool:
        return self.gait.at_rest and not np.any(self._command) and self._blend_from is None

    def interruptible(self) -> bool:
        return (self.gait.at_rest or self.gait.in_double_support
                or self._tilt > math.radians(self.spec.balance.give_way_tilt_deg))

    # --- public helpers -----------------------------------------------------------------

    def set_command(self, vx: float, vy: float, omega: float) -> None:
        """Change the command without the behavior manager (used by WalkToPose)."""
        self._command = np.array([vx, vy, omega], float)
        self._user_command = self._command.copy()
        self._apply_command()

    @property
    def odometry(self) -> np.ndarray:
        """Pelvis pose (x, y, theta) in the odometry frame: the planned pelvis motion, turned
        by the IMU heading (so that the feet's slipping in yaw does not bend the estimate)."""
        return self._odometry.copy()

    def _apply_command(self) -> None:
        if self._blend_from is not None:
            return
        c = self._user_command
        if not np.any(c):
            self.gait.set_command(0.0, 0.0, 0.0)
            return
        self.gait.set_command(c[0], c[1], c[2] + self._heading_correction)

    def _hold_heading(self) -> None:
        """P control of the IMU heading toward the integral of the commanded turn rate."""
        b = self.spec.balance
        # only when walking (nearly) straight: turning, the IMU heading is not trusted enough
        walking = self.gait.mode == "walking" and not self.gait.in_start_delay
        holding = (walking and self._blend_from is None and np.any(self._user_command)
                   and abs(self._user_command[2]) <= b.heading_hold_max_turn_radps)
        if not holding:
            self._intended_heading = self._heading
        else:
            self._intended_heading += (self.gait.planner.velocity[2] - self._heading_correction) * self.cycle_s
        error = wrap_angle(self._intended_heading - self._heading)
        limit = b.heading_correction_max_radps
        self._heading_correction = min(max(b.heading_gain_per_s * error, -limit), limit)
        self._apply_command()

    def _integrate_odometry(self, previous: GaitFrame | None, frame: GaitFrame) -> None:
        if previous is None:
            return
        a, b = previous.pelvis, frame.pelvis
        delta = relative((a[0], a[1], a[3]), (b[0], b[1], b[3]))
        moved = compose(self._odometry, delta)
        heading_step = wrap_angle(self._heading - self._odometry_heading_ref)
        self._odometry_heading_ref = self._heading
        moved[2] = wrap_angle(self._odometry[2] + heading_step)
        self._odometry = moved

    @property
    def walking_velocity(self) -> np.ndarray:
        """The smoothed (vx, vy, omega) the planner is walking now."""
        return self.gait.planner.velocity.copy()

    # --- internals ----------------------------------------------------------------------

    def _fresh_start(self, world: "WorldModel") -> None:
        """Start from the measured joint angles: the feet where they are, at rest."""
        feet = {}
        for side, prefix in ((LEFT, "L"), (RIGHT, "R")):
            angles = [world.joint_angles[JOINT_INDEX[prefix + j]] for j in
                      ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")]
            pose = self.ik.forward(side, angles)
            feet[side] = np.array([pose[3], pose[7], rpy_from_pose12(pose)[2]])
        self.gait.reset(feet[LEFT], feet[RIGHT])
        self.frame = None
        self._heading = _imu_heading(world)
        self._intended_heading = self._heading
        self._odometry_heading_ref = self._heading
        self._blend_from = np.asarray(world.joint_angles, float).copy()
        self._blend_t0 = world.time_s
        self._gyro = np.zeros(3)
        self._previous_rotation = None

    def _sense(self, world: "WorldModel") -> None:
        rate = torso_rate(world, self._previous_rotation, self.cycle_s)
        self._previous_rotation = world.orientation.rotation.copy()
        a = self.spec.balance.gyro_filter
        self._gyro = (1.0 - a) * self._gyro + a * rate
        self._tilt = world.orientation.tilt
        self._heading = _imu_heading(world)
        self._roll_pitch_now = world.orientation.roll_pitch

    def _foot_force_timing(self, world: "WorldModel") -> None:
        ff = self.spec.foot_forces
        st = self.gait.step
        if not ff.enabled or st is None or self.gait.mode != "walking":
            return
        phase = st.single_support_phase(self.gait.t)
        if phase >= ff.earliest_landing_fraction and world.foot_load_n[st.swing] > ff.contact_n:
            self.gait.land()

    def _adjust_step(self) -> None:
        """Capture-point-like step adjustment of the swing foot's footstep, while it swings:
        forward (backward) along the walking direction while the torso pitches forward
        (backward), in proportion to the pitch beyond the lean and to the pitch rate; and
        outward (away from the support foot) while the torso rolls toward the swing foot's
        side, in proportion to the roll and the roll rate (never inward: the feet must not
        collide)."""
        b = self.spec.balance
        st = self.gait.step
        pitch_on = b.step_pitch_gain_m_per_rad != 0.0 or b.step_pitch_rate_gain_m_per_radps != 0.0
        roll_on = b.step_roll_gain_m_per_rad != 0.0 or b.step_roll_rate_gain_m_per_radps != 0.0
        if st is None or self.gait.mode != "walking" or not (pitch_on or roll_on):
            return
        phase = st.single_support_phase(self.gait.t)
        if not 0.0 <= phase < self.spec.swing.touchdown_fraction:
            return
        roll, pitch = self._roll_pitch_now
        lean = math.radians(self.spec.stance.torso_pitch_deg)
        pitch_err = _deadband(pitch - lean, math.radians(b.step_pitch_deadband_deg))
        dx = b.step_pitch_gain_m_per_rad * pitch_err + b.step_pitch_rate_gain_m_per_radps * self._gyro[1]
        dx = min(max(dx, -b.step_adjust_max_m), b.step_adjust_max_m)
        dy = self._lateral_weight() * lateral_step_shift(roll, self._gyro[0], st.swing, b.step_roll_gain_m_per_rad,
                                           b.step_roll_rate_gain_m_per_radps, b.step_adjust_max_lateral_m)
        if self._planned_target is None or self._planned_target[0] is not st:
            self._planned_target = (st, st.target.pose.copy())
        base = self._planned_target[1]
        if dx == 0.0 and dy == 0.0:  # no adjustment: the planned footstep exactly
            st.target = replace(st.target, pose=base.copy())
            return
        st.target = replace(st.target, pose=compose(base, (dx, dy, 0.0)))

    def _lateral_weight(self) -> float:
        """Weight (0..1) of the lateral step adjustment: the planned sideways speed (m/s, robot
        frame) over step_roll_full_sideways_mps, at most 1. Walking straight forward, backward
        or turning on the spot the lateral adjustment is off (those gaits are stable laterally,
        and the adjustment only disturbs them); the lateral sway grows in sideways walking.
        step_roll_full_sideways_mps = 0 gives the whole weight always."""
        b = self.spec.balance
        vy = abs(float(self.gait.planner.velocity[1]))
        if b.step_roll_full_sideways_mps <= 0.0:
            return 1.0
        return min(1.0, vy / b.step_roll_full_sideways_mps)

    def _balance(self, q: np.ndarray, frame: GaitFrame) -> np.ndarray:
        b = self.spec.balance
        gx, gy = self._gyro[0], self._gyro[1]
        roll, pitch = self._roll_pitch()
        dead = math.radians(b.tilt_deadband_deg)
        lean = math.radians(self.spec.stance.torso_pitch_deg)
        pitch_err = _deadband(pitch - lean, dead)
        roll_err = _deadband(roll, dead)
        sideways = min(1.0, abs(self.gait.planner.velocity[1]) / self.spec.limits.max_sideways_mps)
        ankle_roll_gain = b.ankle_roll_per_radps + b.ankle_roll_sideways_extra_per_radps * sideways
        sides = [frame.support] if frame.support is not None else [LEFT, RIGHT]
        for side in sides:
            p = "L" if side == LEFT else "R"
            q[JOINT_INDEX[p + "AnklePitch"]] += b.ankle_pitch_per_radps * gy + b.tilt_pitch_gain * pitch_err
            q[JOINT_INDEX[p + "AnkleRoll"]] += ankle_roll_gain * gx + b.tilt_roll_gain * roll_err
            q[JOINT_INDEX[p + "HipPitch"]] += b.hip_pitch_per_radps * gy
            q[JOINT_INDEX[p + "HipRoll"]] += b.hip_roll_per_radps * gx
        return q

    def _roll_pitch(self) -> tuple[float, float]:
        return self._roll_pitch_now


def lateral_step_shift(roll: float, roll_rate: float, swing: str, gain_m_per_rad: float,
                       rate_gain_m_per_radps: float, max_m: float) -> float:
    """Sideways move (m, +: left) of the swing foot's footstep for a torso roll (rad, +: toward
    the right) and roll rate (rad/s): toward the side the torso falls to, only outward (to the
    swing foot's side, away from the support foot), at most `max_m`."""
    shift = -(gain_m_per_rad * roll + rate_gain_m_per_radps * roll_rate)
    outward = shift * side_sign(swing)
    return side_sign(swing) * min(max(outward, 0.0), max_m)


def _imu_heading(world: "WorldModel") -> float:
    r = world.orientation.rotation
    return math.atan2(r[1, 0], r[0, 0])


def _deadband(x: float, width: float) -> float:
    if x > width:
        return x - width
    if x < -width:
        return x + width
    return 0.0
