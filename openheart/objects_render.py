"""Pictures of objects: one tile per object, and the contact sheet of a whole set.

Each tile shows the object part-way open, seen from the robot's side, with its
annotation drawn over it: the handle cuboid (green) and alpha (red arrow from
the handle centre; a drawer's unit alpha is drawn 15 cm long), both at the
pictured state.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco

from openheart.objects import ArticulatedObject, ObjectTracker
from openheart.objects_format import cuboid_of
from openheart.objects_model import object_scene_model

_HANDLE_RGBA = np.array([0.1, 0.9, 0.2, 0.45], dtype=np.float32)
_ALPHA_RGBA = np.array([0.95, 0.1, 0.1, 1.0], dtype=np.float32)


def _add_box(scene: mujoco.MjvScene, corners: np.ndarray, rgba: np.ndarray) -> None:
    if scene.ngeom >= scene.maxgeom:
        return
    box = cuboid_of(corners)
    mujoco.mjv_initGeom(
        scene.geoms[scene.ngeom],
        int(mujoco.mjtGeom.mjGEOM_BOX),
        box.half_extents + 1e-3,
        box.centre,
        box.rotation.flatten(),
        rgba,
    )
    scene.ngeom += 1


def _add_arrow(scene: mujoco.MjvScene, start: np.ndarray, end: np.ndarray, rgba: np.ndarray) -> None:
    if scene.ngeom >= scene.maxgeom:
        return
    g = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(g, int(mujoco.mjtGeom.mjGEOM_ARROW), np.zeros(3), np.zeros(3), np.eye(3).flatten(), rgba)
    mujoco.mjv_connector(g, int(mujoco.mjtGeom.mjGEOM_ARROW), 0.012, start, end)
    scene.ngeom += 1


def render_object(
    obj: ArticulatedObject, width: int = 240, height: int = 200, xi: float = 0.5, overlay: bool = True
) -> np.ndarray:
    """One RGB tile (height, width, 3) of the object opened to ``xi`` of its range."""
    model = object_scene_model(obj)
    data = mujoco.MjData(model)
    track = ObjectTracker(obj, model)
    joint = obj.annotation.joint
    data.qpos[track.qpos_adr] = joint.closed + joint.open_sign * xi * joint.range_of_motion
    mujoco.mj_forward(model, data)
    panel = obj.annotation.panel_cuboid
    size = float(2.0 * panel.half_extents.max())
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = panel.centre + np.array([0.1, 0.0, 0.0])
    cam.distance = 1.2 * size + 0.9
    # Look from the side the part swings away from, so the opening shows.
    cam.azimuth = -28.0 if obj.opening_direction == "right" else 28.0
    cam.elevation = -18.0
    renderer = mujoco.Renderer(model, height=height, width=width)
    try:
        renderer.update_scene(data, camera=cam)
        if overlay:
            scene = renderer.scene
            _add_box(scene, track.handle_corners_now(data), _HANDLE_RGBA)
            centre = track.handle_center_now(data)
            _add_arrow(
                scene,
                centre,
                centre + track.alpha_now(data) * (0.15 if joint.type == "prismatic" else 1.0),
                _ALPHA_RGBA,
            )
        return renderer.render().copy()
    finally:
        renderer.close()


def contact_sheet(
    objects: Sequence[ArticulatedObject],
    path: Path,
    cols: int = 10,
    tile: tuple[int, int] = (220, 180),
    xi: float = 0.5,
) -> Path:
    """Write one PNG grid of ``objects`` with each tile labelled by name and split."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    w, h = tile
    rows = (len(objects) + cols - 1) // cols
    dpi = 100
    label_px = 16
    fig = plt.figure(figsize=(cols * w / dpi, rows * (h + label_px) / dpi), dpi=dpi)
    for k, obj in enumerate(objects):
        r, c = divmod(k, cols)
        ax = fig.add_axes(
            (c / cols, 1.0 - (r + 1) / rows, 1.0 / cols, (h / (h + label_px)) / rows),
        )
        ax.imshow(render_object(obj, w, h, xi))
        ax.set_axis_off()
        colour = "#1b5e20" if obj.split == "train" else "#b71c1c"
        fig.text(
            (c + 0.5) / cols,
            1.0 - (r + 1) / rows + (h / (h + label_px)) / rows,
            obj.name,
            ha="center",
            va="bottom",
            fontsize=7.5,
            color=colour,
        )
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path
