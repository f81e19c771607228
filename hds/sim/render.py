"""Off-screen pictures of a scene (PNG) and of an execution (GIF), headless."""

from __future__ import annotations

import io
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet
from numpy.typing import NDArray

from hds.figures import LETTERING_KEY, NO_LETTERING
from hds.io import write_atomic
from hds.sim.world import Simulation


@dataclass(frozen=True)
class Camera:
    """A look-at camera: target point, distance (m), yaw and pitch (deg), image size (px)."""

    target_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    distance_m: float = 1.0
    yaw_deg: float = 45.0
    pitch_deg: float = -30.0
    width_px: int = 640
    height_px: int = 480
    fov_deg: float = 45.0


def capture(sim: Simulation, camera: Camera) -> NDArray[np.uint8]:
    """An RGB image (H × W × 3) from the CPU renderer."""
    view = pybullet.computeViewMatrixFromYawPitchRoll(
        list(camera.target_m),
        camera.distance_m,
        camera.yaw_deg,
        camera.pitch_deg,
        0.0,
        2,
        physicsClientId=sim.client,
    )
    projection = pybullet.computeProjectionMatrixFOV(
        camera.fov_deg,
        camera.width_px / camera.height_px,
        0.01,
        10.0,
        physicsClientId=sim.client,
    )
    _, _, rgba, _, _ = pybullet.getCameraImage(
        camera.width_px,
        camera.height_px,
        view,
        projection,
        renderer=pybullet.ER_TINY_RENDERER,
        physicsClientId=sim.client,
    )
    return np.asarray(rgba, dtype=np.uint8).reshape(camera.height_px, camera.width_px, 4)[..., :3]


def render_png(sim: Simulation, path: str | os.PathLike[str], camera: Camera) -> Path:
    """Write one picture of the scene, atomically (recorded as lettered with no text:
    :data:`hds.figures.NO_LETTERING`)."""
    from PIL import Image, PngImagePlugin

    info = PngImagePlugin.PngInfo()
    info.add_text(LETTERING_KEY, NO_LETTERING)
    buffer = io.BytesIO()
    Image.fromarray(capture(sim, camera)).save(buffer, format="PNG", pnginfo=info)
    return write_atomic(path, buffer.getvalue())


def write_gif(
    frames: Sequence[NDArray[np.uint8]], path: str | os.PathLike[str], fps: float = 10.0
) -> Path:
    """Write captured frames as an animated GIF, atomically."""
    from PIL import Image

    if not frames:
        raise ValueError("no frames to write")
    images = [Image.fromarray(frame) for frame in frames]
    buffer = io.BytesIO()
    images[0].save(
        buffer,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        duration=int(1000 / fps),
        loop=0,
    )
    return write_atomic(path, buffer.getvalue())
