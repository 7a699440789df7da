"""The ball's contact with the ground, computed here instead of by Bullet.

Why: Bullet keeps up to four points in a contact manifold and drops a point only once it has
drifted more than the contact breaking threshold (for this ball 0.02 x 0.0727 m = 1.45 mm).
A rolling ball's stale points ride up its surface for a few steps and brake it, so the roll
depended on the manifold's history: from a 0.5 % faster start a ball went 2.7 % shorter, and
the distance grew as v^2.3 below 0.5 m/s and as v^0.6 above (configs/sim.yaml, ball).

The model (field frame, SI units), one contact point under the centre of the ball at
height 0 and lever arm z from the centre, evaluated each physics step before Bullet's step:

- normal force: a spring and damper on the penetration r - z, never pulling;
- friction: the force that cancels the contact point's slip within the step (the point's
  effective mass times the slip speed over the step), capped by Coulomb's mu N, mu the
  product of the ball's and the ground's lateral friction (as Bullet combines them);
- rolling resistance: a torque of c_rr N r against the rolling (an off-centre normal
  force), so a rolling hollow ball slows at 0.6 c_rr g;
- spinning friction: a torque of spinning_friction N about the vertical.

Each torque is capped at what stops its rotation within the step, so nothing reverses.
"""
from __future__ import annotations

import numpy as np
import pybullet as pb

from configs.schema import BallSpec

UP = np.array([0.0, 0.0, 1.0])


class BallGroundContact:
    """Applies the ground's forces on the ball (PyBullet body `ball_id`, a sphere of equal
    principal inertia) every physics step of `dt_s` seconds; Bullet's own ball-ground
    collision is switched off."""

    def __init__(self, client: int, ball_id: int, ground_id: int, spec: BallSpec,
                 ground_friction: float, dt_s: float) -> None:
        self.client, self.ball_id, self.spec, self.dt_s = client, ball_id, spec, dt_s
        self.friction = spec.lateral_friction * ground_friction
        self.mass, self.radius = spec.mass, spec.radius
        # (kg m^2) as the world built the ball: a hollow sphere
        self.inertia = float(pb.getDynamicsInfo(ball_id, -1, physicsClientId=client)[2][0])
        self.stiffness = spec.contact_stiffness_npm
        self.damping = spec.contact_damping_nspm
        pb.setCollisionFilterPair(ground_id, ball_id, -1, -1, 0, physicsClientId=client)

    def apply(self) -> None:
        """Push the ground's force and torques for the coming physics step."""
        c = self.client
        position = np.array(pb.getBasePositionAndOrientation(self.ball_id, physicsClientId=c)[0])
        linear, angular = (np.array(v) for v in pb.getBaseVelocity(self.ball_id,
                                                                   physicsClientId=c))
        normal_n = self.normal_force(position[2], linear[2])
        if normal_n <= 0.0:
            return
        contact = np.array([position[0], position[1], 0.0])
        lever = contact - position  # from the centre to the contact point (m)
        friction = self.friction_force(linear, angular, lever, normal_n)
        pb.applyExternalForce(self.ball_id, -1, (friction + normal_n * UP).tolist(),
                              contact.tolist(), pb.WORLD_FRAME, physicsClientId=c)
        torque = self.rolling_torque(angular, normal_n) + self.spinning_torque(angular, normal_n)
        if np.any(torque):
            pb.applyExternalTorque(self.ball_id, -1, torque.tolist(), pb.WORLD_FRAME,
                                   physicsClientId=c)

    def normal_force(self, height_m: float, vertical_mps: float) -> float:
        """Spring and damper on the penetration (N, >= 0; 0 above the ground)."""
        penetration = self.radius - height_m
        if penetration <= 0.0:
            return 0.0
        return max(0.0, self.stiffness * penetration - self.damping * vertical_mps)

    def friction_force(self, linear: np.ndarray, angular: np.ndarray, lever: np.ndarray,
                       normal_n: float) -> np.ndarray:
        """Horizontal force (N) at the contact point that stops its slip within the step,
        at most mu N."""
        slip = linear + np.cross(angular, lever)
        slip[2] = 0.0
        speed = float(np.linalg.norm(slip))
        if speed < 1e-9:
            return np.zeros(3)
        # a horizontal force at the contact point: 1/m of the centre plus the lever's turn
        effective_mass = 1.0 / (1.0 / self.mass + float(lever @ lever) / self.inertia)
        magnitude = min(self.friction * normal_n,
                        effective_mass * speed / self.dt_s)
        return -magnitude * slip / speed

    def rolling_torque(self, angular: np.ndarray, normal_n: float) -> np.ndarray:
        """Rolling resistance: c_rr N r against the horizontal rotation (N m)."""
        rolling = angular.copy()
        rolling[2] = 0.0
        return self._braking(rolling, self.spec.rolling_resistance * normal_n * self.radius)

    def spinning_torque(self, angular: np.ndarray, normal_n: float) -> np.ndarray:
        """Spinning friction: spinning_friction N against the rotation about the vertical."""
        return self._braking(angular[2] * UP, self.spec.spinning_friction * normal_n)

    def _braking(self, rotation: np.ndarray, torque_nm: float) -> np.ndarray:
        rate = float(np.linalg.norm(rotation))
        if rate < 1e-9:
            return np.zeros(3)
        magnitude = min(torque_nm, self.inertia * rate / self.dt_s)
        return -magnitude * rotation / rate
