"""Bézier curves of degree 1, 2 and 3: the Path Planning module's curve (paper section 2.3).

    b(t) = sum_{i=0}^{n} C(n, i) t^i (1 - t)^(n - i) p_i,    t in [0, 1]

(the paper prints the exponent of (1 - t) as n - 1; it must be n - i). Points are in metres in
whatever frame the control points are given.
"""
from __future__ import annotations

from math import comb

import numpy as np

DEGREES = {"linear": 1, "quadratic": 2, "cubic": 3}


class BezierCurve:
    """A Bézier curve through control points `points` ((n + 1, d) array, n = 1, 2 or 3)."""

    def __init__(self, points) -> None:
        points = np.asarray(points, dtype=float)
        if points.ndim != 2 or not 2 <= len(points) <= 4:
            raise ValueError(f"a Bézier curve of degree 1 to 3 needs 2 to 4 control points, "
                             f"got an array of shape {points.shape}")
        if not np.all(np.isfinite(points)):
            raise ValueError("control points must be finite")
        self.points = points
        self.degree = len(points) - 1
        self._binomial = np.array([comb(self.degree, i) for i in range(self.degree + 1)], float)

    def _basis(self, t: np.ndarray, degree: int, binomial: np.ndarray) -> np.ndarray:
        i = np.arange(degree + 1)
        t = np.clip(np.asarray(t, dtype=float), 0.0, 1.0)[..., None]
        return binomial * t ** i * (1.0 - t) ** (degree - i)

    def __call__(self, t) -> np.ndarray:
        """Point(s) at parameter t (scalar or array), t clipped to [0, 1]."""
        return self._basis(t, self.degree, self._binomial) @ self.points

    def derivative(self, t) -> np.ndarray:
        """db/dt at t: a Bézier curve of degree n - 1 on the differences of the points."""
        n = self.degree
        differences = n * np.diff(self.points, axis=0)
        if n == 1:
            return np.broadcast_to(differences[0], np.shape(t) + differences[0].shape).copy()
        binomial = np.array([comb(n - 1, i) for i in range(n)], float)
        return self._basis(t, n - 1, binomial) @ differences

    def length(self, samples: int = 200) -> float:
        points = self(np.linspace(0.0, 1.0, samples))
        return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


class CompositePath:
    """Bézier curves joined end to end, run through by one parameter t in [0, 1]; each curve
    gets a share of t proportional to its length."""

    def __init__(self, curves: list[BezierCurve]) -> None:
        if not curves:
            raise ValueError("a composite path needs at least one curve")
        self.curves = curves
        lengths = np.array([max(c.length(), 1e-9) for c in curves])
        self._length = float(lengths.sum())
        self._breaks = np.concatenate([[0.0], np.cumsum(lengths) / lengths.sum()])

    def length(self) -> float:
        """The path's length (m, or the unit of its points)."""
        return self._length

    def __call__(self, t: float) -> np.ndarray:
        t = min(max(float(t), 0.0), 1.0)
        k = min(int(np.searchsorted(self._breaks, t, side="right")) - 1, len(self.curves) - 1)
        span = self._breaks[k + 1] - self._breaks[k]
        return self.curves[k]((t - self._breaks[k]) / span if span > 0 else 0.0)

    @property
    def points(self) -> np.ndarray:
        return np.concatenate([c.points for c in self.curves])
