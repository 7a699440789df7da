"""The agent's kinematic and mass model of the NAO: Pinocchio on the project's URDF.

The same URDF is loaded by the simulator, so the model the agent reasons with is the model that
moves. The root is a free flyer at the torso frame; the configuration is built from the 24 joint
angles of the interface (JOINT_NAMES order) and an optional torso pose in the world.
"""
from __future__ import annotations

from functools import cached_property
from pathlib import Path

import numpy as np
import pinocchio as pin

from agent.interface import JOINT_NAMES
from configs import CONFIG_DIR

URDF_PATH = CONFIG_DIR / "robot" / "nao.urdf"


class RobotModel:
    """Pinocchio model and data of one NAO; not thread-safe (one per agent)."""

    def __init__(self, urdf_path: Path = URDF_PATH) -> None:
        self.model = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
        self.data = self.model.createData()
        # q index of each interface joint (the free flyer takes q[0:7]).
        self._q_index = np.array(
            [self.model.joints[self.model.getJointId(n)].idx_q for n in JOINT_NAMES])
        self.lower = np.array([self.model.lowerPositionLimit[i] for i in self._q_index])
        self.upper = np.array([self.model.upperPositionLimit[i] for i in self._q_index])
        self.max_velocity = np.array([self.model.velocityLimit[i - 1] for i in self._q_index])

    @cached_property
    def total_mass(self) -> float:
        return float(pin.computeTotalMass(self.model))

    def configuration(self, joint_angles: np.ndarray,
                      torso_pose: pin.SE3 | None = None) -> np.ndarray:
        """Pinocchio q from 24 joint angles (rad) and the torso pose in the world (default identity)."""
        q = pin.neutral(self.model)
        if torso_pose is not None:
            q[:7] = pin.SE3ToXYZQUAT(torso_pose)
        q[self._q_index] = joint_angles
        return q

    def frame_id(self, name: str) -> int:
        if not self.model.existFrame(name):
            raise KeyError(f"the NAO model has no frame {name!r}")
        return self.model.getFrameId(name)

    def forward(self, joint_angles: np.ndarray, torso_pose: pin.SE3 | None = None) -> None:
        """Update all frame placements for the given joint angles and torso pose."""
        q = self.configuration(joint_angles, torso_pose)
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)

    def frame_pose(self, name: str) -> pin.SE3:
        """Placement of frame `name` in the world after :meth:`forward` (a copy)."""
        return pin.SE3(self.data.oMf[self.frame_id(name)])

    def centre_of_mass(self, joint_angles: np.ndarray,
                       torso_pose: pin.SE3 | None = None) -> np.ndarray:
        """Whole-body centre of mass (m) in the world frame (the torso frame by default)."""
        q = self.configuration(joint_angles, torso_pose)
        return np.array(pin.centerOfMass(self.model, self.data, q))
