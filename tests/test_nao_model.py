"""The NAO URDF: generated from the figures, faithful to them, and the same model in both engines."""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest

from agent.interface import JOINT_NAMES
from behaviors.motion.robot_model import RobotModel
from configs.robot_geometry import sole_box
from sim.nao_urdf import URDF_PATH, build_urdf, load_body, load_figures


@pytest.fixture(scope="module")
def urdf():
    return ET.parse(URDF_PATH).getroot()


def test_committed_urdf_is_what_the_generator_writes():
    assert URDF_PATH.read_text() == build_urdf(load_figures(), load_body()), \
        "configs/robot/nao.urdf is stale: run `python -m sim.nao_urdf`"


def test_24_revolute_joints_with_manufacturer_names_and_limits(urdf):
    figures = {j.name: j for j in load_figures().joints}
    revolute = [j for j in urdf.iter("joint") if j.get("type") == "revolute"]
    assert sorted(j.get("name") for j in revolute) == sorted(JOINT_NAMES)
    for joint in revolute:
        spec, limit = figures[joint.get("name")], joint.find("limit")
        assert float(limit.get("lower")) == pytest.approx(spec.lower)
        assert float(limit.get("upper")) == pytest.approx(spec.upper)
        assert float(limit.get("effort")) == pytest.approx(spec.max_torque)
        assert float(limit.get("velocity")) == pytest.approx(spec.max_velocity)


def test_every_link_has_an_inertial_with_the_published_mass(urdf):
    figures = load_figures()
    for link in urdf.iter("link"):
        inertial = link.find("inertial")
        assert inertial is not None, f"link {link.get('name')} has no inertial"
        mass = float(inertial.find("mass").get("value"))
        if link.get("name") in figures.links:
            assert mass == pytest.approx(figures.links[link.get("name")].mass, rel=1e-9)
        else:
            assert mass < 1e-5  # a frame link
    assert pin.computeTotalMass(RobotModel().model) == pytest.approx(
        sum(l.mass for l in figures.links.values()), abs=1e-4)


def test_sole_box_spans_the_foot_sensors_and_reaches_the_bumpers():
    figures, body = load_figures(), load_body()
    for ankle, prefix in (("l_ankle", "L"), ("r_ankle", "R")):
        box = sole_box(figures, body, ankle)
        lo = np.array(box.xyz) - np.array(box.box.size) / 2
        hi = np.array(box.xyz) + np.array(box.box.size) / 2
        for name, frame in figures.frames.items():
            if name.startswith(prefix + "Fsr"):
                assert lo[0] < frame.xyz[0] < hi[0] and lo[1] < frame.xyz[1] < hi[1]
        bumper_x = max(f.xyz[0] for n, f in figures.frames.items() if n.startswith(prefix + "FootBumper"))
        assert hi[0] == pytest.approx(bumper_x)
        assert lo[2] == pytest.approx(figures.frames[ankle[0] + "_sole"].xyz[2])


def test_frames_for_soles_ankles_cameras_imu_and_pelvis():
    model = RobotModel()
    for frame in ("l_sole", "r_sole", "l_ankle", "r_ankle", "CameraTop_frame",
                  "CameraBottom_frame", "ImuTorsoAccelerometer_frame", "pelvis"):
        model.frame_id(frame)
    model.forward(np.zeros(len(JOINT_NAMES)))
    # Legs straight: sole 0.085 + 0.1 + 0.1029 + 0.04511 m below the torso origin, hips 0.05 m aside.
    assert model.frame_pose("r_sole").translation == pytest.approx([0.0, -0.05, -0.33301], abs=1e-9)
    assert model.frame_pose("pelvis").translation == pytest.approx([0.0, 0.0, -0.085], abs=1e-12)


def test_pinocchio_centre_of_mass_matches_the_simulator(world):
    """Random configurations and torso poses: within 0.5 mm (the issue's bound)."""
    model = RobotModel()
    robot = world.add_robot("blue", 1, (0.0, 0.0), 0.0, np.zeros(len(JOINT_NAMES)))
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(20):
        q = rng.uniform(model.lower, model.upper)
        robot.place(rng.uniform(-3, 3, 2), rng.uniform(-np.pi, np.pi), q)
        pose = robot.torso_pose()
        measured, _ = robot.joint_state()
        com = model.centre_of_mass(measured, pin.SE3(pose.rotation, pose.position))
        worst = max(worst, float(np.linalg.norm(com - robot.centre_of_mass())))
    assert worst < 0.5e-3
