"""One simulated NAO in PyBullet: its body, motors, proprioceptive sensors and ground truth.

Motors: every joint tracks a position target with the torque limit of its motor (the URDF's
effort) and its speed limit (the URDF's velocity): see :meth:`SimRobot.apply_motors`. Sensors follow the interface of
`agent.interface`: joint angles and rates, torso gyroscope and accelerometer, and the contact
force under each sole. Ground truth (`torso_pose`, `link_position`, ...) is for `sim/` only.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from agent.interface import JOINT_NAMES, FootForce
from configs.schema import RobotBody, SimSpec
from sim.nao_urdf import URDF_PATH

SOLE_LINKS = {"left": "l_sole", "right": "r_sole"}
FOOT_LINKS = {"left": "l_ankle", "right": "r_ankle"}
IMU_LINK = "ImuTorsoGyrometer_frame"
CAMERA_LINK = "CameraTop_frame"
# Body parts of a player reported by vision, as in the 3D league (head and feet).
SEEN_PARTS = {"head": "Head", "lfoot": "l_sole", "rfoot": "r_sole"}


def quat_to_matrix(quaternion) -> np.ndarray:
    return np.array(pb.getMatrixFromQuaternion(quaternion)).reshape(3, 3)


@dataclass(frozen=True)
class Pose:
    """A rigid pose in the world frame: position (m) and rotation matrix (columns = body axes)."""

    position: np.ndarray
    rotation: np.ndarray

    def to_local(self, point: np.ndarray) -> np.ndarray:
        return self.rotation.T @ (np.asarray(point) - self.position)


class SimRobot:
    """A NAO body in a PyBullet client. Created by `sim.world.SimWorld.add_robot`."""

    def __init__(self, client: int, sim: SimSpec, body: RobotBody, team: str, number: int,
                 position_xy, yaw: float, joint_angles: np.ndarray, rng: np.random.Generator,
                 ground_id: int):
        self.client, self.sim, self.team, self.number = client, sim, team, number
        self.ground_id = ground_id
        self.rng = rng
        self.id = pb.loadURDF(str(URDF_PATH), flags=pb.URDF_USE_INERTIA_FROM_FILE,
                              physicsClientId=client)
        self._index_joints_and_links()
        self._gain = sim.motors.position_gain_per_s
        self._interpolate = sim.motors.target_interpolation == "linear"
        self._max_torque = np.array([self._limits[n][2] for n in JOINT_NAMES])
        self._max_speed = np.array([self._limits[n][3] for n in JOINT_NAMES])
        self._lower = np.array([self._limits[n][0] for n in JOINT_NAMES])
        self._upper = np.array([self._limits[n][1] for n in JOINT_NAMES])
        # PyBullet's base frame is the torso's inertial frame (at its CoM, along its principal
        # axes); these convert between it and the torso link frame of the URDF.
        inertial = pb.getDynamicsInfo(self.id, -1, physicsClientId=client)
        self._base_com_offset = np.array(inertial[3])
        self._base_inertial_rotation = quat_to_matrix(inertial[4])
        self._base_inertial_quat = inertial[4]
        self._configure_dynamics(body)
        self._colour(body, team)
        self.place(position_xy, yaw, joint_angles)

    # --- set-up ---------------------------------------------------------------------------

    def _index_joints_and_links(self) -> None:
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {"torso": -1}
        self._limits: dict[str, tuple[float, float, float, float]] = {}
        for i in range(pb.getNumJoints(self.id, physicsClientId=self.client)):
            info = pb.getJointInfo(self.id, i, physicsClientId=self.client)
            name, link = info[1].decode(), info[12].decode()
            self.link_index[link] = i
            if info[2] == pb.JOINT_REVOLUTE:
                self.joint_index[name] = i
                self._limits[name] = (info[8], info[9], info[10], info[11])
        missing = set(JOINT_NAMES) - set(self.joint_index)
        if missing:
            raise RuntimeError(f"the NAO URDF lacks joints {sorted(missing)}")
        self._joint_ids = [self.joint_index[n] for n in JOINT_NAMES]
        self._foot_ids = {side: self.link_index[l] for side, l in FOOT_LINKS.items()}

    def _configure_dynamics(self, body: RobotBody) -> None:
        c = self.client
        for link in self.link_index.values():
            pb.changeDynamics(self.id, link, linearDamping=0.0, angularDamping=0.0,
                              lateralFriction=self.sim.ground.lateral_friction, physicsClientId=c)
        for foot in self._foot_ids.values():
            # Friction anchors keep a standing foot from creeping (without them a standing NAO
            # turned by a degree in its first two seconds).
            pb.changeDynamics(self.id, foot, lateralFriction=self.sim.foot.lateral_friction,
                              restitution=self.sim.foot.restitution, frictionAnchor=1,
                              physicsClientId=c)

    def _colour(self, body: RobotBody, team: str) -> None:
        rgba = body.team_colours.get(team)
        if rgba is None:
            return
        for link in body.team_coloured_links:
            pb.changeVisualShape(self.id, self.link_index[link], shapeIndex=0, rgbaColor=rgba,
                                 physicsClientId=self.client)

    # --- placing (beam) -------------------------------------------------------------------

    def place(self, position_xy, yaw: float, joint_angles: np.ndarray) -> None:
        """Put the robot upright at (x, y, yaw) with the given joint angles, lowest sole on the
        ground, at rest."""
        c = self.client
        for name, angle in zip(JOINT_NAMES, joint_angles):
            pb.resetJointState(self.id, self.joint_index[name], float(angle), 0.0, physicsClientId=c)
        orientation = pb.getQuaternionFromEuler((0.0, 0.0, yaw))
        self._reset_torso(np.array([position_xy[0], position_xy[1], 1.0]), orientation)
        lowest = min(self.link_pose(l).position[2] for l in SOLE_LINKS.values())
        self._reset_torso(np.array([position_xy[0], position_xy[1], 1.0 - lowest + 1e-4]),
                          orientation)
        self._target = np.array(joint_angles, dtype=float)
        self._previous_target = self._target.copy()
        self._prev_velocity = np.zeros(3)
        self._gyro_sum, self._gyro_samples = np.zeros(3), 0

    def _reset_torso(self, torso_position: np.ndarray, orientation) -> None:
        rotation = quat_to_matrix(orientation)
        com = torso_position + rotation @ self._base_com_offset
        _, inertial_orientation = pb.multiplyTransforms(
            [0, 0, 0], orientation, [0, 0, 0], self._base_inertial_quat)
        pb.resetBasePositionAndOrientation(self.id, com.tolist(), inertial_orientation,
                                           physicsClientId=self.client)
        pb.resetBaseVelocity(self.id, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)

    # --- motors ---------------------------------------------------------------------------

    def command(self, joint_targets: np.ndarray) -> None:
        """Set the position targets (rad, JOINT_NAMES order), clipped to the joint limits, for
        the cycle to come (see :meth:`apply_motors` for how they reach the motors: from the
        last cycle's target, which :meth:`apply_motors` keeps)."""
        self._target = np.clip(joint_targets, self._lower, self._upper)

    @property
    def joint_targets(self) -> np.ndarray:
        """The motors' current targets (rad, JOINT_NAMES order), after clipping to the limits."""
        return self._target.copy()

    def apply_motors(self, cycle_share: float) -> None:
        """Drive every motor toward its target for one physics step: a velocity command
        proportional to the position error, clamped to the joint's speed limit, applied with at
        most the motor's torque (as SimSpark's hinge motors are driven).

        `cycle_share` (0..1] is how far into the agent cycle this step ends. With
        `motors.target_interpolation: linear` the target the motor tracks runs from the last
        cycle's target to this one's over the cycle, as the NAO's DCM interpolates between
        timed commands and as a SimSpark agent's per-cycle joint speeds move a joint: with the
        whole step at once (`step`) the stiff motors reach the target in a few milliseconds
        and wait, and a kicking foot's speed went 0.35 to 0.9 m/s and back every 20 ms
        cycle, the speed it met the ball with drawn from that saw by the contact's instant."""
        target = self._target
        if self._interpolate:
            target = self._previous_target + cycle_share * (self._target - self._previous_target)
            if cycle_share >= 1.0:  # reached: a cycle without a new command holds it
                self._previous_target = self._target
        states = pb.getJointStates(self.id, self._joint_ids, physicsClientId=self.client)
        angles = np.fromiter((s[0] for s in states), float, len(states))
        velocity = np.clip(self._gain * (target - angles), -self._max_speed, self._max_speed)
        pb.setJointMotorControlArray(
            self.id, self._joint_ids, pb.VELOCITY_CONTROL, targetVelocities=velocity.tolist(),
            forces=self._max_torque.tolist(), physicsClientId=self.client)

    # --- ground truth (sim/ only) ---------------------------------------------------------

    def torso_pose(self) -> Pose:
        com, orientation = pb.getBasePositionAndOrientation(self.id, physicsClientId=self.client)
        rotation = quat_to_matrix(orientation) @ self._base_inertial_rotation.T
        return Pose(np.array(com) - rotation @ self._base_com_offset, rotation)

    def link_pose(self, link: str) -> Pose:
        index = self.link_index[link]
        if index == -1:
            return self.torso_pose()
        state = pb.getLinkState(self.id, index, computeForwardKinematics=True,
                                physicsClientId=self.client)
        return Pose(np.array(state[4]), quat_to_matrix(state[5]))

    def link_positions(self, links: list[str]) -> list[np.ndarray]:
        indices = [self.link_index[l] for l in links]
        states = pb.getLinkStates(self.id, indices, computeForwardKinematics=True,
                                  physicsClientId=self.client)
        return [np.array(s[4]) for s in states]

    def torso_tilt(self) -> float:
        """Angle (rad) between the torso's z axis and the vertical."""
        return float(np.arccos(np.clip(self.torso_pose().rotation[2, 2], -1.0, 1.0)))

    def is_fallen(self) -> bool:
        """The referee's view (ground truth): the torso tilted past `fallen_tilt_deg`."""
        return self.torso_tilt() > np.radians(self.sim.fallen_tilt_deg)

    def centre_of_mass(self) -> np.ndarray:
        """Mass-weighted mean of the links' centres of mass (world frame, m)."""
        c = self.client
        base_com, _ = pb.getBasePositionAndOrientation(self.id, physicsClientId=c)
        masses = [pb.getDynamicsInfo(self.id, -1, physicsClientId=c)[0]]
        centres = [np.array(base_com)]
        indices = list(range(pb.getNumJoints(self.id, physicsClientId=c)))
        for i, state in zip(indices, pb.getLinkStates(self.id, indices,
                                                      computeForwardKinematics=True,
                                                      physicsClientId=c)):
            masses.append(pb.getDynamicsInfo(self.id, i, physicsClientId=c)[0])
            centres.append(np.array(state[0]))
        masses = np.array(masses)
        return (masses[:, None] * np.array(centres)).sum(axis=0) / masses.sum()

    # --- sensors --------------------------------------------------------------------------

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        states = pb.getJointStates(self.id, self._joint_ids, physicsClientId=self.client)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def sample_gyro(self) -> None:
        """Called after every physics step: the gyroscope integrates over the cycle."""
        _, angular = pb.getBaseVelocity(self.id, physicsClientId=self.client)
        self._gyro_sum += self.torso_pose().rotation.T @ np.array(angular)
        self._gyro_samples += 1

    def imu(self, cycle_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Gyroscope (rad/s) and accelerometer (m/s^2, proper acceleration) in the torso frame,
        both averaged over the last cycle: the rate over its physics steps, the acceleration
        from the torso's velocity change."""
        velocity, angular = pb.getBaseVelocity(self.id, physicsClientId=self.client)
        rotation = self.torso_pose().rotation
        velocity = np.array(velocity)
        acceleration = (velocity - self._prev_velocity) / cycle_s
        self._prev_velocity = velocity
        gravity = np.array([0.0, 0.0, self.sim.physics.gravity])
        gyro = (self._gyro_sum / self._gyro_samples if self._gyro_samples
                else rotation.T @ np.array(angular))
        self._gyro_sum, self._gyro_samples = np.zeros(3), 0
        return gyro, rotation.T @ (acceleration - gravity)

    def foot_forces(self) -> dict[str, FootForce]:
        """Normal contact force on each sole and its centre of pressure, in the sole frame.

        Like the NAO's force sensitive resistors, only the normal load from the ground is
        measured (a ball or a robot stepped on is not). PyBullet's contact normal on the ground
        (body B) points toward the foot (body A)."""
        contacts = pb.getContactPoints(bodyA=self.id, bodyB=self.ground_id,
                                       physicsClientId=self.client)
        sums = {foot_id: np.zeros(7) for foot_id in self._foot_ids.values()}
        for contact in contacts:  # (force vector, force-weighted point, total normal force)
            total = sums.get(contact[3])
            if total is not None:
                normal, position, f = contact[7], contact[5], contact[9]
                total += (f * normal[0], f * normal[1], f * normal[2],
                          f * position[0], f * position[1], f * position[2], f)
        result = {}
        for side, foot_id in self._foot_ids.items():
            total = sums[foot_id]
            sole = self.link_pose(SOLE_LINKS[side])
            centre = sole.to_local(total[3:6] / total[6]) if total[6] > 0 else np.zeros(3)
            result[side] = FootForce(force_n=sole.rotation.T @ total[:3], centre_m=centre)
        return result
