"""The head camera of the RoboCup 3D Simulation League, after SimSpark's RestrictedVisionPerceptor.

Objects are reported in polar coordinates relative to the camera frame (x forward, y left, z up):
distance (m), horizontal angle (rad, positive to the left) and vertical angle (rad, positive up),
only inside the field of view (a pyramid of `field_of_view_deg` horizontally and vertically), with
Gaussian noise (distance noise proportional to distance) and a fixed calibration error of the
camera position drawn once per robot. Line segments are clipped to the field of view and their
visible ends reported.
"""
from __future__ import annotations

import math

import numpy as np

from configs.schema import VisionNoiseSpec

Segment = tuple[np.ndarray, np.ndarray]


def to_polar(points_camera: np.ndarray) -> np.ndarray:
    """(N, 3) Cartesian points in the camera frame -> (N, 3) polar (distance, horizontal, vertical)."""
    x, y, z = points_camera[:, 0], points_camera[:, 1], points_camera[:, 2]
    distance = np.linalg.norm(points_camera, axis=1)
    return np.stack([distance, np.arctan2(y, x), np.arctan2(z, np.hypot(x, y))], axis=1)


def from_polar(polar: np.ndarray) -> np.ndarray:
    """Inverse of :func:`to_polar` for (N, 3) or (3,) arrays."""
    polar = np.atleast_2d(polar)
    d, h, v = polar[:, 0], polar[:, 1], polar[:, 2]
    points = np.stack([d * np.cos(v) * np.cos(h), d * np.cos(v) * np.sin(h), d * np.sin(v)], axis=1)
    return points


class Camera:
    """Projects world points into noisy polar observations for one robot."""

    def __init__(self, spec: VisionNoiseSpec, noise: bool, rng: np.random.Generator) -> None:
        self.spec, self.noise, self.rng = spec, noise, rng
        self.half_fov = math.radians(spec.field_of_view_deg) / 2
        # The frustum's side planes, as inward normals in the camera frame.
        s, c = math.sin(self.half_fov), math.cos(self.half_fov)
        self._planes = np.array([[s, c, 0.0], [s, -c, 0.0], [s, 0.0, c], [s, 0.0, -c]])
        self.calibration_error = (rng.uniform(-1, 1, 3) * spec.calibration_error_m
                                  if noise else np.zeros(3))

    def _to_camera(self, points_world: np.ndarray, position: np.ndarray,
                   rotation: np.ndarray) -> np.ndarray:
        return (np.atleast_2d(points_world) - (position + self.calibration_error)) @ rotation

    def visible(self, points_camera: np.ndarray) -> np.ndarray:
        """Boolean mask of points inside the field of view and range."""
        inside = np.all(points_camera @ self._planes.T >= 0.0, axis=1)
        in_range = np.linalg.norm(points_camera, axis=1) <= self.spec.max_distance_m
        return inside & in_range & (points_camera[:, 0] > 0.0)

    def _noisy(self, polar: np.ndarray) -> np.ndarray:
        if not self.noise or len(polar) == 0:
            return polar
        n = len(polar)
        noise = np.stack([
            polar[:, 0] * self.rng.normal(0.0, self.spec.distance_sigma_percent / 100.0, n),
            self.rng.normal(0.0, math.radians(self.spec.horizontal_sigma_deg), n),
            self.rng.normal(0.0, math.radians(self.spec.vertical_sigma_deg), n),
        ], axis=1)
        return polar + noise

    def observe_points(self, points_world: np.ndarray, position: np.ndarray,
                       rotation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Polar observations of the visible points and the mask of which were visible."""
        camera = self._to_camera(points_world, position, rotation)
        mask = self.visible(camera)
        return self._noisy(to_polar(camera[mask])), mask

    def observe_segments(self, segments: list[Segment], position: np.ndarray,
                         rotation: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """The visible part of each segment, both ends as noisy polar coordinates."""
        if not segments:
            return []
        starts = self._to_camera(np.array([s[0] for s in segments]), position, rotation)
        ends = self._to_camera(np.array([s[1] for s in segments]), position, rotation)
        clipped_starts, clipped_ends = self.clip_segments(starts, ends)
        if len(clipped_starts) == 0:
            return []
        polar = self._noisy(to_polar(np.concatenate([clipped_starts, clipped_ends])))
        n = len(clipped_starts)
        return [(polar[i], polar[n + i]) for i in range(n)]

    def clip_segments(self, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Clip segments a[i]-b[i] (camera frame, (N, 3)) to the frustum (Cyrus-Beck, all at
        once); returns the visible parts, segments with nothing visible dropped."""
        d = b - a
        num = a @ self._planes.T  # (N, 4): signed distance of the start to each plane
        den = d @ self._planes.T
        parallel = np.abs(den) < 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(parallel, 0.0, -num / np.where(parallel, 1.0, den))
        t0 = np.max(np.where(den > 0, t, 0.0), axis=1, initial=0.0)
        t1 = np.min(np.where(den < 0, t, 1.0), axis=1, initial=1.0)
        outside_parallel = np.any(parallel & (num < 0), axis=1)
        keep = (t0 < t1) & ~outside_parallel
        starts, ends = a + t0[:, None] * d, a + t1[:, None] * d
        keep &= np.linalg.norm(ends - starts, axis=1) > 1e-6
        return starts[keep], ends[keep]
