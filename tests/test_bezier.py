"""Bézier curves (the Path Planning module's equation (5), with the exponent n - i)."""
from __future__ import annotations

from math import comb

import numpy as np
import pytest

from behaviors.motion.bezier import BezierCurve, CompositePath


def reference(points, t):
    n = len(points) - 1
    return sum(comb(n, i) * t ** i * (1 - t) ** (n - i) * np.asarray(points[i]) for i in range(n + 1))


@pytest.mark.parametrize("points", [
    [[0, 0, 0], [1, 2, 3]],
    [[0, 0, 0], [1, 2, 0], [2, 0, 1]],
    [[0, 0, 0], [0.1, 0.3, 0.05], [0.2, -0.1, 0.05], [0.3, 0.0, 0.0]],
])
def test_matches_the_bernstein_form_and_its_endpoints(points):
    curve = BezierCurve(points)
    for t in np.linspace(0, 1, 11):
        assert curve(t) == pytest.approx(reference(points, t))
    assert curve(0.0) == pytest.approx(points[0]) and curve(1.0) == pytest.approx(points[-1])
    assert curve(np.array([0.0, 0.5])).shape == (2, 3)


def test_the_exponent_is_n_minus_i_not_n_minus_1():
    # With the paper's printed exponent the cubic would not end at its last control point.
    curve = BezierCurve([[0.0], [1.0], [2.0], [3.0]])
    assert curve(0.5) == pytest.approx([1.5])  # equally spaced points: b(t) = 3 t


def test_derivative_matches_finite_differences():
    curve = BezierCurve([[0, 0, 0], [0.1, 0.3, 0.05], [0.2, -0.1, 0.05], [0.3, 0.0, 0.0]])
    for t in (0.1, 0.5, 0.9):
        numeric = (curve(t + 1e-6) - curve(t - 1e-6)) / 2e-6
        assert curve.derivative(t) == pytest.approx(numeric, abs=1e-6)
    line = BezierCurve([[0, 0], [2, 1]])
    assert line.derivative(0.3) == pytest.approx([2, 1])
    assert line.length() == pytest.approx(np.sqrt(5))


def test_a_composite_path_runs_its_curves_in_turn_by_their_length():
    """Two legs of an L, 3 and 1 long: the first gets 3/4 of the parameter."""
    path = CompositePath([BezierCurve([[0, 0], [3, 0]]), BezierCurve([[3, 0], [3, 1]])])
    assert path.length() == pytest.approx(4.0)
    assert path(0.375) == pytest.approx([1.5, 0.0])
    assert path(0.75) == pytest.approx([3.0, 0.0])
    assert path(0.875) == pytest.approx([3.0, 0.5])


def test_bad_control_points_are_rejected():
    with pytest.raises(ValueError, match="2 to 4 control points"):
        BezierCurve([[0, 0]])
    with pytest.raises(ValueError, match="finite"):
        BezierCurve([[0, 0], [np.nan, 1]])
