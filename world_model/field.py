"""Geometry of the pitch derived from a field preset: landmarks and line segments.

Field frame: origin at the centre spot, x toward the right-hand goal (the goal the team playing
on the left side attacks), y to the left, z up; metres. Landmark names follow the RoboCup 3D
Simulation League: goal posts G1L, G2L (left goal, +y and -y posts), G1R, G2R; corner flags
F1L, F2L, F1R, F2R. Posts are seen at their top, flags at their base, as in the league.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from configs.schema import FieldSpec

Segment = tuple[np.ndarray, np.ndarray]


@dataclass(frozen=True)
class FieldGeometry:
    spec: FieldSpec

    @property
    def half_length(self) -> float:
        return self.spec.length / 2

    @property
    def half_width(self) -> float:
        return self.spec.width / 2

    @cached_property
    def landmarks(self) -> dict[str, np.ndarray]:
        """World positions (m) of the goal posts (top) and corner flags (base)."""
        hl, hw = self.half_length, self.half_width
        gw, gh = self.spec.goal.width / 2 + self.spec.goal.post_radius, self.spec.goal.height
        return {
            "G1L": np.array([-hl, gw, gh]), "G2L": np.array([-hl, -gw, gh]),
            "G1R": np.array([hl, gw, gh]), "G2R": np.array([hl, -gw, gh]),
            "F1L": np.array([-hl, hw, 0.0]), "F2L": np.array([-hl, -hw, 0.0]),
            "F1R": np.array([hl, hw, 0.0]), "F2R": np.array([hl, -hw, 0.0]),
        }

    @cached_property
    def lines(self) -> list[Segment]:
        """Centre lines of every field marking as ground segments (m)."""
        hl, hw = self.half_length, self.half_width
        segments = [
            ((-hl, hw), (hl, hw)), ((-hl, -hw), (hl, -hw)),  # touch lines
            ((-hl, -hw), (-hl, hw)), ((hl, -hw), (hl, hw)),  # goal lines
            ((0.0, -hw), (0.0, hw)),  # halfway line
        ]
        for area in (self.spec.goal_area, self.spec.penalty_area):
            if area is not None:
                segments += self._box_segments(area.length, area.width)
        segments += self._circle_segments()
        return [(np.array([a[0], a[1], 0.0]), np.array([b[0], b[1], 0.0])) for a, b in segments]

    def _box_segments(self, length: float, width: float) -> list:
        hl, w = self.half_length, width / 2
        segments = []
        for sign in (-1.0, 1.0):
            x_line, x_front = sign * hl, sign * (hl - length)
            segments += [((x_front, -w), (x_front, w)),
                         ((x_line, w), (x_front, w)), ((x_line, -w), (x_front, -w))]
        return segments

    def _circle_segments(self) -> list:
        n, r = self.spec.centre_circle_segments, self.spec.centre_circle_radius
        points = [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n))
                  for k in range(n + 1)]
        return list(zip(points[:-1], points[1:]))

    def goal_centre(self, side: str) -> np.ndarray:
        """Centre of the goal mouth on the ground for the goal on `side` ('left' or 'right')."""
        return np.array([-self.half_length if side == "left" else self.half_length, 0.0, 0.0])

    def inside_field(self, xy) -> bool:
        return abs(xy[0]) <= self.half_length and abs(xy[1]) <= self.half_width
