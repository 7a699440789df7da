"""Headless video of a simulation from a broadcast-style camera (MP4 or GIF).

Frames are rendered with PyBullet's software renderer (no display or GPU needed) and written
with imageio: `.gif` through Pillow, `.mp4` through the ffmpeg binary that imageio-ffmpeg ships.
"""
from __future__ import annotations

from pathlib import Path

import imageio.v2 as imageio
import numpy as np
import pybullet as pb

from sim.world import SimWorld

SUPPORTED = (".mp4", ".gif")


class Recorder:
    """Grab a frame every 1/fps seconds of simulated time; call :meth:`close` to finish the file."""

    def __init__(self, path: str | Path, world: SimWorld, fps: float, size: tuple[int, int]) -> None:
        self.path = Path(path)
        if self.path.suffix.lower() not in SUPPORTED:
            raise ValueError(f"--record: unsupported file type {self.path.suffix!r} "
                             f"(expected one of {', '.join(SUPPORTED)})")
        self.world, self.fps, self.size = world, fps, size
        self.path.parent.mkdir(parents=True, exist_ok=True)
        kwargs = {"fps": fps} if self.path.suffix.lower() == ".mp4" else {"duration": 1000 / fps,
                                                                          "loop": 0}
        if self.path.suffix.lower() == ".mp4":
            kwargs["macro_block_size"] = 8
        self._writer = imageio.get_writer(self.path, **kwargs)
        self._next_frame_s = 0.0
        self.frames = 0
        f = world.field
        self._view = pb.computeViewMatrix(
            cameraEyePosition=[0.0, -(f.width / 2 + f.border + 0.6 * f.width), 0.55 * f.length],
            cameraTargetPosition=[0.0, 0.0, 0.0], cameraUpVector=[0, 0, 1])
        self._projection = pb.computeProjectionMatrixFOV(
            fov=40.0, aspect=size[0] / size[1], nearVal=0.1, farVal=100.0)

    def close_up(self, target, distance_m: float = 1.2) -> None:
        """Film from `distance_m` away, front-left and above `target` (x, y) instead of the
        whole pitch: for a kick."""
        x, y = float(target[0]), float(target[1])
        self._view = pb.computeViewMatrix(
            cameraEyePosition=[x + 0.6 * distance_m, y + 0.6 * distance_m, 0.5 * distance_m],
            cameraTargetPosition=[x - 0.1, y, 0.15], cameraUpVector=[0, 0, 1])

    def maybe_capture(self) -> None:
        if self.world.time_s + 1e-9 < self._next_frame_s:
            return
        self._next_frame_s += 1.0 / self.fps
        width, height = self.size
        _, _, rgba, _, _ = pb.getCameraImage(width, height, self._view, self._projection,
                                             renderer=pb.ER_TINY_RENDERER,
                                             physicsClientId=self.world.client)
        frame = np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[:, :, :3]
        self._writer.append_data(frame)
        self.frames += 1

    def close(self) -> None:
        self._writer.close()
