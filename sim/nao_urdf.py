"""Generate the project's NAO URDF from `configs/robot/nao_h25_v50.yaml` and `nao_body.yaml`.

Run ``python -m sim.nao_urdf`` after changing either file; a test checks that the committed
URDF is what this script produces. The URDF is loaded both by PyBullet (the simulator) and by
Pinocchio (the agent's model), so the model the agent reasons with is the model that moves.

Conventions: every link frame sits at the joint that moves it (URDF style); the manufacturer's
joint offsets become joint origins, its axes the joint axes, its centres of mass and inertias
(about the CoM, in link axes) the links' inertials. Frames needed by the software (soles,
cameras, IMU, pelvis) are fixed child links carrying a negligible inertial of
:data:`FRAME_LINK_MASS_KG`, because PyBullet gives a link without an inertial a mass of 1 kg.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from configs import CONFIG_DIR
from configs.robot_geometry import SOLE_FRAMES, load_body, load_figures, sole_box
from configs.schema import FrameSpec, RobotBody, RobotFigures, ShapeSpec

URDF_PATH = CONFIG_DIR / "robot" / "nao.urdf"

FRAME_LINK_MASS_KG = 1e-6
FRAME_LINK_INERTIA = 1e-12

# Frames from the manufacturer's list that become fixed links (the rest stay data only).
EXPORTED_FRAMES = (
    "l_sole", "r_sole", "CameraTop_frame", "CameraBottom_frame",
    "ImuTorsoAccelerometer_frame", "ImuTorsoGyrometer_frame",
)



def _f(x: float) -> str:
    return f"{x:.9g}"


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def _geometry(shape: ShapeSpec) -> str:
    if shape.box is not None:
        return f'<box size="{_vec(shape.box.size)}"/>'
    if shape.sphere is not None:
        return f'<sphere radius="{_f(shape.sphere.radius)}"/>'
    return f'<cylinder radius="{_f(shape.capsule.radius)}" length="{_f(shape.capsule.length)}"/>'


def _capsule_end_caps(shape: ShapeSpec) -> list[ShapeSpec]:
    """The two spheres that, with the cylinder, make a capsule (standard URDF has no capsule)."""
    half = np.array([0.0, 0.0, shape.capsule.length / 2])
    axis = _rotation_from_rpy(shape.rpy) @ half
    centre = np.asarray(shape.xyz)
    return [ShapeSpec(sphere={"radius": shape.capsule.radius}, xyz=tuple(centre + s * axis),
                      colour=shape.colour, visual_only=shape.visual_only) for s in (1.0, -1.0)]


def _rotation_from_rpy(rpy) -> np.ndarray:
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _shape_xml(shape: ShapeSpec, material: str) -> list[str]:
    origin = f'<origin xyz="{_vec(shape.xyz)}" rpy="{_vec(shape.rpy)}"/>'
    lines = [f"    <visual>{origin}<geometry>{_geometry(shape)}</geometry>"
             f'<material name="{material}"/></visual>']
    if not shape.visual_only:
        lines.append(f"    <collision>{origin}<geometry>{_geometry(shape)}</geometry></collision>")
    if shape.capsule is not None:
        for cap in _capsule_end_caps(shape):
            lines += _shape_xml(cap, material)
    return lines


def _inertial(mass: float, com, inertia) -> str:
    ixx, ixy, ixz, iyy, iyz, izz = inertia
    return (f'    <inertial><origin xyz="{_vec(com)}" rpy="0 0 0"/><mass value="{_f(mass)}"/>'
            f'<inertia ixx="{_f(ixx)}" ixy="{_f(ixy)}" ixz="{_f(ixz)}" iyy="{_f(iyy)}" '
            f'iyz="{_f(iyz)}" izz="{_f(izz)}"/></inertial>')


def _material_for(link: str, shape: ShapeSpec, body: RobotBody) -> str:
    if shape.colour is not None:
        return shape.colour
    return "team" if link in body.team_coloured_links else "body"


def _link_xml(name: str, figures: RobotFigures, body: RobotBody) -> list[str]:
    spec = figures.links[name]
    lines = [f"  <link name={quoteattr(name)}>", _inertial(spec.mass, spec.com, spec.inertia)]
    shapes = list(body.shapes.get(name, []))
    if name in SOLE_FRAMES:
        shapes.insert(0, sole_box(figures, body, name))
    for shape in shapes:
        lines += _shape_xml(shape, _material_for(name, shape, body))
    lines.append("  </link>")
    return lines


def _frame_link_xml(name: str, frame: FrameSpec) -> list[str]:
    i = FRAME_LINK_INERTIA
    return [
        f"  <link name={quoteattr(name)}>",
        _inertial(FRAME_LINK_MASS_KG, (0, 0, 0), (i, 0, 0, i, 0, i)),
        "  </link>",
        f'  <joint name={quoteattr(name + "_fixed")} type="fixed">'
        f'<parent link="{frame.parent_link}"/><child link="{name}"/>'
        f'<origin xyz="{_vec(frame.xyz)}" rpy="{_vec(frame.rpy)}"/></joint>',
    ]


def build_urdf(figures: RobotFigures, body: RobotBody, team_colour: str = "blue") -> str:
    """The URDF text for the NAO described by `figures` and `body`."""
    colours = {"body": body.body_colour, "joint": body.joint_colour,
               "team": body.team_colours[team_colour]}
    lines = ['<?xml version="1.0"?>',
             "<!-- Generated by `python -m sim.nao_urdf` from configs/robot/nao_h25_v50.yaml and"
             " nao_body.yaml. Do not edit by hand. -->",
             '<robot name="nao_h25_v50">']
    for name, rgba in colours.items():
        lines.append(f'  <material name="{name}"><color rgba="{_vec(rgba)}"/></material>')
    lines += _link_xml("torso", figures, body)
    for joint in figures.joints:
        lines += _link_xml(joint.child_link, figures, body)
        lines.append(
            f'  <joint name="{joint.name}" type="revolute">'
            f'<parent link="{joint.parent_link}"/><child link="{joint.child_link}"/>'
            f'<origin xyz="{_vec(joint.origin_xyz)}" rpy="0 0 0"/><axis xyz="{_vec(joint.axis)}"/>'
            f'<limit lower="{_f(joint.lower)}" upper="{_f(joint.upper)}" '
            f'effort="{_f(joint.max_torque)}" velocity="{_f(joint.max_velocity)}"/></joint>')
    for name in EXPORTED_FRAMES:
        lines += _frame_link_xml(name, figures.frames[name])
    for name, frame in body.extra_frames.items():
        lines += _frame_link_xml(name, frame)
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=URDF_PATH)
    args = parser.parse_args(argv)
    args.out.write_text(build_urdf(load_figures(), load_body()))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
