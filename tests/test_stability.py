"""The Stability module: CoM ground projection, sole polygons, the arm/roll feedback; the generic
Pinocchio code is also checked on a humanoid shipped by example-robot-data (Talos)."""
from __future__ import annotations

import importlib.metadata

import numpy as np
import pinocchio as pin
import pytest

from agent.interface import JOINT_NAMES
from behaviors.motion.robot_model import RobotModel
from behaviors.motion.stability import (StabilityController, StabilityLimits,
                                        com_in_support_frame, convex_hull, polygon_margin)
from configs.robot_geometry import load_body, load_figures, sole_polygon

SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


def test_polygon_margin_inside_and_outside():
    assert polygon_margin([0.5, 0.5], SQUARE) == pytest.approx(0.5)
    assert polygon_margin([0.9, 0.5], SQUARE) == pytest.approx(0.1)
    assert polygon_margin([1.5, 0.5], SQUARE) == pytest.approx(-0.5)
    assert polygon_margin([2.0, 2.0], SQUARE) == pytest.approx(-np.sqrt(2))


def test_convex_hull_is_counter_clockwise_and_drops_inner_points():
    hull = convex_hull(np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.2, 0.7]]))
    assert len(hull) == 4
    area = 0.5 * np.sum(hull[:, 0] * np.roll(hull[:, 1], -1) - np.roll(hull[:, 0], -1) * hull[:, 1])
    assert area == pytest.approx(1.0)  # positive: counter-clockwise


def test_nao_standing_com_is_over_the_double_support_polygon(stand_angles):
    model = RobotModel()
    q = model.configuration(stand_angles)
    left = com_in_support_frame(model.model, model.data, q, model.frame_id("l_sole"))
    polygon = sole_polygon(load_figures(), load_body(), "l_ankle")
    both = convex_hull(np.vstack([polygon, polygon + [0.0, -0.1]]))
    assert polygon_margin(left[:2], both) > 0.02  # well inside the two feet
    assert polygon_margin(left[:2], polygon) < 0  # but not over the left foot alone
    assert left[1] == pytest.approx(-0.05, abs=0.005)  # midway between the soles


def test_com_projection_follows_the_torso_tilt(stand_angles):
    model = RobotModel()
    frame = model.frame_id("l_sole")
    upright = com_in_support_frame(model.model, model.data, model.configuration(stand_angles), frame)
    tilted = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.1, 0.0), np.zeros(3))  # pitched forward
    forward = com_in_support_frame(model.model, model.data,
                                   model.configuration(stand_angles, tilted), frame)
    assert forward[0] > upright[0] + 0.01


def _talos():
    dist = importlib.metadata.distribution("example-robot-data")
    urdf = next(f for f in dist.files if str(f).endswith("talos_reduced.urdf"))
    return pin.buildModelFromUrdf(str(dist.locate_file(urdf)), pin.JointModelFreeFlyer())


def test_the_same_code_works_on_talos_from_example_robot_data():
    model = _talos()
    data = model.createData()
    q = pin.neutral(model)
    left = com_in_support_frame(model, data, q, model.getFrameId("left_sole_link"))
    right = com_in_support_frame(model, data, q, model.getFrameId("right_sole_link"))
    assert left[1] == pytest.approx(-right[1], abs=0.02)  # midway between Talos's feet
    foot = np.array([[-0.1, -0.065], [0.1, -0.065], [0.1, 0.065], [-0.1, 0.065]])
    both = convex_hull(np.vstack([foot, foot + [0.0, left[1] - right[1]]]))
    assert polygon_margin(left[:2], both) > 0.0


LIMITS = StabilityLimits(required_margin_m=0.015, release_margin_m=0.025, arm_step_rad=0.05,
                         arm_max_rad=0.2, tilt_step_rad=0.01, tilt_max_rad=0.05,
                         release_fraction=0.5)


def test_arm_opens_first_then_hip_and_ankle_roll_tilt():
    controller = StabilityController(LIMITS)
    near_edge = np.array([0.5, 0.005])  # 5 mm inside the square's edge
    for _ in range(4):
        c = controller.update(near_edge, SQUARE, toward=1.0)
    assert c.arm_opening_rad == pytest.approx(0.2) and c.tilt_rad == 0.0
    for _ in range(3):
        c = controller.update(near_edge, SQUARE, toward=1.0)
    assert c.tilt_rad == pytest.approx(0.03)
    assert c.margin_m == pytest.approx(0.005)
    c = controller.update(np.array([0.5, 0.5]), SQUARE, toward=1.0)  # safe again: release
    assert c.arm_opening_rad == pytest.approx(0.1) and c.tilt_rad == pytest.approx(0.015)


def test_com_past_the_outer_edge_opens_the_other_arm_and_tilts_back_inward():
    """Left foot supporting (outer side +y): a CoM thrown past the outer edge must move -y, so
    the support-side arm (which would push it further out) stays in and the other one opens."""
    controller = StabilityController(LIMITS)
    past_outer_edge = np.array([0.5, 1.01])
    for _ in range(4):
        c = controller.update(past_outer_edge, SQUARE, toward=-1.0, outward=1.0)
    assert c.arm_opening_rad == pytest.approx(-0.2) and c.tilt_rad == 0.0
    for _ in range(2):
        c = controller.update(past_outer_edge, SQUARE, toward=-1.0, outward=1.0)
    assert c.tilt_rad == pytest.approx(-0.02)
    # The CoM then needs to move outward again: the arm swings back through zero first.
    c = controller.update(np.array([0.5, 0.005]), SQUARE, toward=1.0, outward=1.0)
    assert c.arm_opening_rad == pytest.approx(-0.15) and c.tilt_rad == pytest.approx(-0.02)
