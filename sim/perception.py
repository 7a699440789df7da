"""Build each robot's Perception from the simulator, with the sensor noise of `configs/sim.yaml`.

This is the only place where ground truth becomes what an agent may know.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from agent.interface import FootForce, GameState, Perception, SeenPlayer, Vision
from configs.schema import SimSpec
from sim.robot import CAMERA_LINK, SEEN_PARTS, SimRobot
from sim.vision import Camera
from world_model.field import FieldGeometry


@dataclass
class Sensors:
    """The sensor suite of one robot: noise sources, its camera, and the vision delay line."""

    robot: SimRobot
    sim: SimSpec
    side: str
    camera: Camera = field(init=False)
    _vision_queue: deque = field(init=False, default_factory=deque)

    def __post_init__(self) -> None:
        self.noise = self.sim.sensors.enabled
        self.camera = Camera(self.sim.sensors.vision, self.noise, self.robot.rng)

    def _gauss(self, sigma: float, size) -> np.ndarray:
        if not self.noise or sigma == 0.0:
            return np.zeros(size)
        return self.robot.rng.normal(0.0, sigma, size)

    def perceive(self, time_s: float, cycle: int, game: GameState, world_snapshot: "Snapshot",
                 heard: list[tuple[int, str]]) -> Perception:
        s = self.sim.sensors
        angles, rates = self.robot.joint_state()
        gyro, accel = self.robot.imu(self.sim.physics.cycle_s)
        feet = self.robot.foot_forces()
        vision_spec = s.vision
        if cycle % vision_spec.update_cycles == 0:
            self._vision_queue.append((cycle + vision_spec.latency_cycles,
                                       self._see(time_s, world_snapshot)))
        vision = None
        while self._vision_queue and self._vision_queue[0][0] <= cycle:
            vision = self._vision_queue.popleft()[1]
        return Perception(
            time_s=time_s,
            joint_angles=angles + self._gauss(math.radians(s.joint_angle_sigma_deg), angles.shape),
            joint_rates=rates,
            gyro_radps=gyro + self._gauss(s.gyro_sigma_radps, 3),
            accelerometer_mps2=accel + self._gauss(s.accelerometer_sigma_mps2, 3),
            left_foot=self._noisy_foot(feet["left"]),
            right_foot=self._noisy_foot(feet["right"]),
            vision=vision,
            game=game,
            heard=heard,
        )

    def _noisy_foot(self, foot: FootForce) -> FootForce:
        force = foot.force_n + self._gauss(self.sim.sensors.force_sigma_n, 3)
        return FootForce(force_n=force, centre_m=foot.centre_m)

    def _see(self, time_s: float, snapshot: "Snapshot") -> Vision:
        """One vision update: every object projected, filtered and made noisy in one batch."""
        camera_pose = self.robot.link_pose(CAMERA_LINK)
        me = (self.robot.team, self.robot.number)
        others = [(key, parts) for key, parts in snapshot.players.items() if key != me]
        labels = [("ball", None)] + [("landmark", n) for n in snapshot.landmarks]
        points = [snapshot.ball] + list(snapshot.landmarks.values())
        for key, parts in others:
            labels += [("player", (key, part)) for part in parts]
            points += list(parts.values())
        polar, mask = self.camera.observe_points(np.array(points), camera_pose.position,
                                                 camera_pose.rotation)
        ball, landmarks, seen_parts = None, {}, {}
        for (kind, name), observation in zip([l for l, m in zip(labels, mask) if m], polar):
            if kind == "ball":
                ball = observation
            elif kind == "landmark":
                landmarks[name] = observation
            else:
                seen_parts.setdefault(name[0], {})[name[1]] = observation
        players = [SeenPlayer("own" if team == self.robot.team else "opponent", number, parts)
                   for (team, number), parts in seen_parts.items()]
        lines = self.camera.observe_segments(snapshot.lines, camera_pose.position,
                                             camera_pose.rotation)
        return Vision(time_s=time_s, ball=ball, landmarks=landmarks, lines=lines, players=players)


@dataclass(frozen=True)
class Snapshot:
    """Ground-truth positions of what cameras can see, taken once per vision update."""

    ball: np.ndarray
    landmarks: dict[str, np.ndarray]
    lines: list
    players: dict[tuple[str, int], dict[str, np.ndarray]]

    @staticmethod
    def take(ball: np.ndarray, geometry: FieldGeometry, robots: list[SimRobot]) -> "Snapshot":
        players = {}
        for robot in robots:
            positions = robot.link_positions(list(SEEN_PARTS.values()))
            players[(robot.team, robot.number)] = dict(zip(SEEN_PARTS, positions))
        return Snapshot(ball, geometry.landmarks, geometry.lines, players)
