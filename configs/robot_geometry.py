"""Geometry derived from the robot's figures and our body choices, shared by the URDF generator
(sim side) and the agent (which knows its own body, not the world)."""
from __future__ import annotations

import numpy as np

from configs.loader import CONFIG_DIR, load
from configs.schema import RobotBody, RobotFigures, ShapeSpec

FIGURES_PATH = CONFIG_DIR / "robot" / "nao_h25_v50.yaml"
BODY_PATH = CONFIG_DIR / "robot" / "nao_body.yaml"

SOLE_FRAMES = {"l_ankle": "l_sole", "r_ankle": "r_sole"}
FOOT_SENSOR_PREFIX = {"l_ankle": "L", "r_ankle": "R"}


def load_figures() -> RobotFigures:
    """The manufacturer's figures (configs/robot/nao_h25_v50.yaml)."""
    return load(RobotFigures, FIGURES_PATH)


def load_body() -> RobotBody:
    """Our body modelling choices (configs/robot/nao_body.yaml)."""
    return load(RobotBody, BODY_PATH)


def sole_box(figures: RobotFigures, body: RobotBody, ankle_link: str) -> ShapeSpec:
    """The sole collision box of a foot, in its ankle frame: front face at the bumpers, the same
    margin behind the rear force sensors, `side_margin` beyond the sensors at each side."""
    prefix = FOOT_SENSOR_PREFIX[ankle_link]
    fsr = [f.xyz for name, f in figures.frames.items() if name.startswith(prefix + "Fsr")]
    bumpers = [f.xyz for name, f in figures.frames.items() if name.startswith(prefix + "FootBumper")]
    front = max(b[0] for b in bumpers)
    margin_x = front - max(p[0] for p in fsr)
    back = min(p[0] for p in fsr) - margin_x
    left = max(p[1] for p in fsr) + body.sole.side_margin
    right = min(p[1] for p in fsr) - body.sole.side_margin
    bottom = figures.frames[SOLE_FRAMES[ankle_link]].xyz[2]
    t = body.sole.thickness
    return ShapeSpec(
        box={"size": (front - back, left - right, t)},
        xyz=((front + back) / 2, (left + right) / 2, bottom + t / 2),
    )


def sole_polygon(figures: RobotFigures, body: RobotBody, ankle_link: str) -> np.ndarray:
    """The sole's outline in its sole frame (z = 0 at the bottom face): (4, 2) corners in
    counter-clockwise order, metres."""
    box = sole_box(figures, body, ankle_link)
    sole_z = figures.frames[SOLE_FRAMES[ankle_link]].xyz
    cx, cy = box.xyz[0] - sole_z[0], box.xyz[1] - sole_z[1]
    hx, hy = box.box.size[0] / 2, box.box.size[1] / 2
    return np.array([[cx - hx, cy - hy], [cx + hx, cy - hy], [cx + hx, cy + hy], [cx - hx, cy + hy]])
