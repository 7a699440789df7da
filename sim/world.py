"""The PyBullet pitch: ground, markings, goals, corner flags, the ball and the NAO robots.

PyBullet runs in DIRECT mode (headless) unless `gui=True`. The world advances one agent cycle
(20 ms) at a time in `steps_per_cycle` fixed physics steps. Field frame as in
`world_model.field`: origin at the centre spot, x toward the right-hand goal, z up. The
ball's contact with the ground is computed by `sim.ball_ground` (configs/sim.yaml
`ball.ground_contact: own`) or by Bullet (`bullet`); its other contacts are Bullet's.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb

from configs.schema import FieldSpec, RobotBody, SimSpec
from sim.ball_ground import BallGroundContact
from sim.robot import SimRobot
from world_model.field import FieldGeometry

GRASS = (0.18, 0.55, 0.22, 1.0)
WHITE = (0.97, 0.97, 0.97, 1.0)
GOAL_COLOURS = {"left": (0.95, 0.85, 0.2, 1.0), "right": (0.95, 0.85, 0.2, 1.0)}
FLAG = (0.95, 0.3, 0.8, 1.0)
BALL_COLOUR = (1.0, 0.45, 0.05, 1.0)
MARKING_HEIGHT = 0.001


@dataclass
class ContactWatch:
    """When bodies a and b touched (s, world time; None: not yet): `first_time_s` the first
    touch since the watch was armed (re-armed by `take`: the referee's every cycle,
    sim/simulation.py, and the kick trial's and pass drill's), `last_time_s` the latest
    touch."""

    body_a: int
    body_b: int
    first_time_s: float | None = None
    last_time_s: float | None = None
    # body b's links (PyBullet indices, -1 the base) that touched since first_time_s was set
    links_b: set[int] = field(default_factory=set)

    def take(self) -> tuple[float, set[int]] | None:
        """(first_time_s, links_b) of the touch since the watch was last armed, or None; the
        watch is armed again."""
        if self.first_time_s is None:
            return None
        touch = (self.first_time_s, set(self.links_b))
        self.first_time_s = None
        return touch


def touching_links(body_a: int, body_b: int, client: int) -> set[int]:
    """Body b's links that pushed on body a in the last physics step (empty: no touch). Bullet
    also reports contact points of bodies that are near but apart (within its contact
    breaking threshold, with no force); those are no touch: a walking foot that passed 1 mm
    from the ball counted as the kick's contact (bench kick) and as a touch for the referee."""
    return {point[4] for point in pb.getContactPoints(body_a, body_b, physicsClientId=client)
            if point[9] > 0.0}


class SimWorld:
    """One PyBullet client holding the pitch, the ball and the robots."""

    def __init__(self, field: FieldSpec, sim: SimSpec, body: RobotBody, gui: bool = False,
                 seed: int = 0) -> None:
        self.field, self.sim, self.body = field, sim, body
        self.geometry = FieldGeometry(field)
        self.rng = np.random.default_rng(seed)
        self.client = pb.connect(pb.GUI if gui else pb.DIRECT)
        c = self.client
        pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0, 0, sim.physics.gravity, physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=sim.physics.time_step_s,
                                     numSolverIterations=sim.physics.solver_iterations,
                                     contactERP=sim.physics.contact_erp,
                                     physicsClientId=c)
        if gui:
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=c)
        self.time_s = 0.0
        self.robots: list[SimRobot] = []
        self._watches: list[ContactWatch] = []
        self._build_ground()
        self._build_markings()
        for side in ("left", "right"):
            self._build_goal(side)
        self._build_flags()
        self.ball_id = self._build_ball()
        self.ball_ground: BallGroundContact | None = None
        if sim.ball.ground_contact == "own":
            self.ball_ground = BallGroundContact(c, self.ball_id, self.ground_id, sim.ball,
                                                 sim.ground.lateral_friction,
                                                 sim.physics.time_step_s)

    # --- building the pitch ---------------------------------------------------------------

    def _static_body(self, collision: int, visual: int, position, orientation=(0, 0, 0, 1)) -> int:
        return pb.createMultiBody(0.0, collision, visual, list(position), list(orientation),
                                  physicsClientId=self.client)

    def _build_ground(self) -> None:
        c, f = self.client, self.field
        half = [f.length / 2 + f.border, f.width / 2 + f.border, 0.01]
        collision = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c)
        visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=GRASS,
                                      visualFramePosition=[0, 0, -0.01], physicsClientId=c)
        self.ground_id = self._static_body(collision, visual, (0, 0, 0))
        pb.changeDynamics(self.ground_id, -1, lateralFriction=self.sim.ground.lateral_friction,
                          restitution=self.sim.ground.restitution, physicsClientId=c)

    def _build_markings(self) -> None:
        """Lines as thin white boxes without collision (visible in the GUI and recordings)."""
        c, w = self.client, self.field.line_width
        for a, b in self.geometry.lines:
            length = float(np.linalg.norm(b - a)) + w
            centre = (a + b) / 2 + np.array([0, 0, MARKING_HEIGHT])
            yaw = math.atan2(b[1] - a[1], b[0] - a[0])
            visual = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[length / 2, w / 2, 0.0005],
                                          rgbaColor=WHITE, physicsClientId=c)
            self._static_body(-1, visual, centre, pb.getQuaternionFromEuler((0, 0, yaw)))

    def _cylinder(self, radius: float, length: float, position, orientation, rgba,
                  collide: bool = True) -> int:
        c = self.client
        collision = (pb.createCollisionShape(pb.GEOM_CYLINDER, radius=radius, height=length,
                                             physicsClientId=c) if collide else -1)
        visual = pb.createVisualShape(pb.GEOM_CYLINDER, radius=radius, length=length,
                                      rgbaColor=rgba, physicsClientId=c)
        body = self._static_body(collision, visual, position, orientation)
        if collide:
            pb.changeDynamics(body, -1, restitution=self.sim.goal_post.restitution,
                              lateralFriction=self.sim.goal_post.lateral_friction,
                              physicsClientId=c)
        return body

    def _build_goal(self, side: str) -> None:
        """Two posts and a crossbar on the goal line, and a back frame behind them."""
        g, sign = self.field.goal, (-1.0 if side == "left" else 1.0)
        x, r, y = sign * self.geometry.half_length, g.post_radius, g.width / 2 + g.post_radius
        upright, rgba = (0, 0, 0, 1), GOAL_COLOURS[side]
        across = pb.getQuaternionFromEuler((math.pi / 2, 0, 0))
        along_x = pb.getQuaternionFromEuler((0, math.pi / 2, 0))
        for post_y in (y, -y):
            self._cylinder(r, g.height + r, (x, post_y, (g.height + r) / 2), upright, rgba)
            back_x = x + sign * g.depth
            self._cylinder(r / 2, g.height, (back_x, post_y, g.height / 2), upright, WHITE)
            self._cylinder(r / 2, g.depth, (x + sign * g.depth / 2, post_y, g.height), along_x, WHITE)
        self._cylinder(r, 2 * y, (x, 0.0, g.height + r), across, rgba)
        self._cylinder(r / 2, 2 * y, (x + sign * g.depth, 0.0, g.height), across, WHITE)

    def _build_flags(self) -> None:
        h = self.field.corner_flag_height
        for name, position in self.geometry.landmarks.items():
            if name.startswith("F"):
                self._cylinder(0.02, h, (position[0], position[1], h / 2), (0, 0, 0, 1), FLAG,
                               collide=False)

    def _build_ball(self) -> int:
        """The ball, parked beyond the touch line until `place_ball` puts it in play."""
        c, spec = self.client, self.sim.ball
        collision = pb.createCollisionShape(pb.GEOM_SPHERE, radius=spec.radius, physicsClientId=c)
        visual = pb.createVisualShape(pb.GEOM_SPHERE, radius=spec.radius, rgbaColor=BALL_COLOUR,
                                      physicsClientId=c)
        parked = [0.0, -(self.field.width / 2 + self.field.border / 2), spec.radius]
        ball = pb.createMultiBody(spec.mass, collision, visual, parked, physicsClientId=c)
        inertia = 2.0 / 3.0 * spec.mass * spec.radius ** 2  # a hollow sphere
        pb.changeDynamics(ball, -1, lateralFriction=spec.lateral_friction,
                          rollingFriction=spec.rolling_friction,
                          spinningFriction=spec.spinning_friction, restitution=spec.restitution,
                          linearDamping=spec.linear_damping, angularDamping=spec.angular_damping,
                          localInertiaDiagonal=[inertia] * 3, maxJointVelocity=spec.max_spin_radps,
                          physicsClientId=c)
        if spec.contact_stiffness_npm is not None:
            pb.changeDynamics(ball, -1, contactStiffness=spec.contact_stiffness_npm,
                              contactDamping=spec.contact_damping_nspm, physicsClientId=c)
        return ball

    # --- robots and ball ------------------------------------------------------------------

    def add_robot(self, team: str, number: int, position_xy, yaw: float,
                  joint_angles: np.ndarray) -> SimRobot:
        robot = SimRobot(self.client, self.sim, self.body, team, number, position_xy, yaw,
                         joint_angles, np.random.default_rng(self.rng.integers(2 ** 63)),
                         self.ground_id)
        self.robots.append(robot)
        return robot

    def place_ball(self, position_xy, velocity_xy=(0.0, 0.0)) -> None:
        r = self.sim.ball.radius
        pb.resetBasePositionAndOrientation(self.ball_id, [position_xy[0], position_xy[1], r],
                                           [0, 0, 0, 1], physicsClientId=self.client)
        spin = [-velocity_xy[1] / r, velocity_xy[0] / r, 0.0]  # rolling without slipping
        pb.resetBaseVelocity(self.ball_id, [velocity_xy[0], velocity_xy[1], 0.0], spin,
                             physicsClientId=self.client)

    def ball_position(self) -> np.ndarray:
        return np.array(pb.getBasePositionAndOrientation(self.ball_id,
                                                         physicsClientId=self.client)[0])

    def ball_velocity(self) -> np.ndarray:
        return np.array(pb.getBaseVelocity(self.ball_id, physicsClientId=self.client)[0])

    # --- stepping -------------------------------------------------------------------------

    def watch_contact(self, body_a: int, body_b: int) -> "ContactWatch":
        """Record the first and the last physics step at which bodies a and b touch (ground
        truth; :func:`touching_links`)."""
        watch = ContactWatch(body_a, body_b)
        self._watches.append(watch)
        return watch

    def step_cycle(self) -> None:
        """Advance one agent cycle: `steps_per_cycle` physics steps, motors updated each step."""
        dt, steps = self.sim.physics.time_step_s, self.sim.physics.steps_per_cycle
        for k in range(steps):
            for robot in self.robots:
                robot.apply_motors((k + 1) / steps)
            if self.ball_ground is not None:
                self.ball_ground.apply()
            pb.stepSimulation(physicsClientId=self.client)
            for robot in self.robots:
                robot.sample_gyro()
            for watch in self._watches:
                links = touching_links(watch.body_a, watch.body_b, self.client)
                if links:
                    watch.last_time_s = self.time_s + (k + 1) * dt
                    if watch.first_time_s is None:
                        watch.first_time_s = watch.last_time_s
                        watch.links_b = set()
                    watch.links_b |= links
        self.time_s += self.sim.physics.cycle_s

    def close(self) -> None:
        if pb.isConnected(self.client):
            pb.disconnect(self.client)
