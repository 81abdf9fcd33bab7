"""Offscreen rendering to PNG / MP4 (headless with ``MUJOCO_GL=egl``)."""

from __future__ import annotations

import os
from pathlib import Path
from types import TracebackType

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco


class Renderer:
    """Renders frames of a model from a named or free camera.

    Args:
        model: compiled model.
        width, height: image size [px].
    """

    def __init__(self, model: mujoco.MjModel, width: int = 640, height: int = 480) -> None:
        self._r = mujoco.Renderer(model, height=height, width=width)
        self.model = model
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        self._cam.distance = 1.8
        self._cam.azimuth = 135.0
        self._cam.elevation = -20.0

    def look_at(
        self, target: np.ndarray, distance: float = 1.8, azimuth: float = 135.0, elevation: float = -20.0
    ) -> None:
        self._cam.lookat[:] = target
        self._cam.distance = distance
        self._cam.azimuth = azimuth
        self._cam.elevation = elevation

    def frame(self, data: mujoco.MjData, camera: str | None = None) -> np.ndarray:
        """One RGB frame, shape (height, width, 3), uint8."""
        self._r.update_scene(data, camera=camera if camera is not None else self._cam)
        return self._r.render().copy()

    def close(self) -> None:
        self._r.close()

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, et: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None) -> None:
        self.close()


def write_png(path: Path, image: np.ndarray) -> Path:
    import imageio.v3 as iio

    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, image)
    return path


def write_mp4(path: Path, frames: list[np.ndarray], fps: int = 30) -> Path:
    import imageio.v2 as iio2

    path.parent.mkdir(parents=True, exist_ok=True)
    with iio2.get_writer(path, fps=fps, codec="libx264", quality=7, macro_block_size=8) as w:  # type: ignore[attr-defined]
        for f in frames:
            w.append_data(f)  # type: ignore[attr-defined]
    return path


def grid(images: list[np.ndarray], cols: int) -> np.ndarray:
    """Tile equally-sized images into one (rows*h, cols*w, 3) image."""
    h, w, c = images[0].shape
    rows = (len(images) + cols - 1) // cols
    out = np.full((rows * h, cols * w, c), 255, dtype=np.uint8)
    for k, im in enumerate(images):
        r, cc = divmod(k, cols)
        out[r * h : (r + 1) * h, cc * w : (cc + 1) * w] = im
    return out
