"""The 3D-league camera model: polar coordinates, field of view, clipping of lines, noise."""
from __future__ import annotations

import math

import numpy as np
import pytest

from sim.vision import Camera, from_polar, to_polar


@pytest.fixture
def spec(sim_spec):
    return sim_spec.sensors.vision


def test_polar_round_trip_and_conventions():
    points = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [1.0, 1.0, math.sqrt(2.0)]])
    polar = to_polar(points)
    assert polar[0] == pytest.approx([1.0, 0.0, 0.0])
    assert polar[1] == pytest.approx([2.0, math.pi / 2, 0.0])  # left is a positive angle
    assert polar[2] == pytest.approx([2.0, math.pi / 4, math.pi / 4])  # up is positive
    assert from_polar(polar) == pytest.approx(points)


def test_field_of_view_is_120_degrees(spec):
    camera = Camera(spec, noise=False, rng=np.random.default_rng(0))
    angles = np.radians([0, 59, 61, 90, 180])
    points = np.stack([np.cos(angles), np.sin(angles), np.zeros(5)], axis=1)
    assert camera.visible(points).tolist() == [True, True, False, False, False]
    up = np.array([[math.cos(math.radians(61)), 0, math.sin(math.radians(61))]])
    assert not camera.visible(up)[0]


def test_segments_are_clipped_to_the_view(spec):
    camera = Camera(spec, noise=False, rng=np.random.default_rng(0))
    starts = np.array([[1.0, -5.0, -0.3], [1.0, 0.1, -0.3], [-1.0, 0.0, 0.0]])
    ends = np.array([[1.0, 5.0, -0.3], [2.0, 0.1, -0.3], [-2.0, 1.0, 0.0]])
    s, e = camera.clip_segments(starts, ends)
    assert len(s) == 2  # the segment behind the camera is gone
    assert s[0] == pytest.approx([1.0, -math.tan(math.radians(60)), -0.3])
    assert e[0] == pytest.approx([1.0, math.tan(math.radians(60)), -0.3])
    assert s[1] == pytest.approx(starts[1]) and e[1] == pytest.approx(ends[1])


def test_noise_matches_the_configured_sigmas(spec):
    camera = Camera(spec, noise=True, rng=np.random.default_rng(1))
    assert np.all(np.abs(camera.calibration_error) <= spec.calibration_error_m)
    camera.calibration_error = np.zeros(3)
    point = np.array([[4.0, 0.0, 0.0]])
    samples = np.array([camera.observe_points(point, np.zeros(3), np.eye(3))[0][0]
                        for _ in range(4000)])
    assert samples[:, 0].std() == pytest.approx(4.0 * spec.distance_sigma_percent / 100, rel=0.1)
    assert samples[:, 1].std() == pytest.approx(math.radians(spec.horizontal_sigma_deg), rel=0.1)
    assert samples[:, 2].std() == pytest.approx(math.radians(spec.vertical_sigma_deg), rel=0.1)
    assert samples[:, 0].mean() == pytest.approx(4.0, abs=2e-3)


def test_without_noise_observations_are_exact(spec):
    camera = Camera(spec, noise=False, rng=np.random.default_rng(0))
    rotation = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # camera faces +y
    polar, mask = camera.observe_points(np.array([[1.0, 3.0, 0.5], [3.0, 1.0, 0.5]]),
                                        np.array([1.0, 1.0, 0.5]), rotation)
    assert mask.tolist() == [True, False]
    assert polar[0] == pytest.approx([2.0, 0.0, 0.0])
