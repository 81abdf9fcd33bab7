"""SAFE: Sampling-based Abstracted Feature Extraction.

A handle or panel is abstracted into its enveloping cuboid (8 corners). SAFE
replaces the corners by ``N`` points sampled uniformly inside the cuboid (a
post-processing that can only lower the train/test KL divergence), sorts them
along the cuboid's lateral axis (so the order is consistent), and expresses them
in the robot's base frame. The points are sampled once per episode (in the world
frame) and re-expressed from odometry at 10 Hz.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from openheart.rotations import quat_to_matrix
from planner.articulated import cuboid_axes

#: Odometry refresh period of the cuboid features [s] (10 Hz).
REFRESH_PERIOD_S = 0.1


@dataclass(frozen=True)
class SafeConfig:
    """Attributes:
    n_points: points per cuboid (ignored without sampling: 8 corners).
    sampling: sample inside the cuboid; ``False`` is the "w/o sampling" ablation.
    """

    n_points: int = 16
    sampling: bool = True

    @property
    def points_per_cuboid(self) -> int:
        return self.n_points if self.sampling else 8

    @property
    def dim(self) -> int:
        """Feature size of one cuboid (points x 3)."""
        return 3 * self.points_per_cuboid


def lateral_axis(corners: np.ndarray) -> np.ndarray:
    """(3,) unit edge direction of the cuboid closest to the world's lateral (y) axis, pointing +y.

    Objects face -x, so the lateral axis is the horizontal side across the
    object's front.
    """
    axes, _, _ = cuboid_axes(corners)
    k = int(np.argmax(np.abs(axes[1, :])))
    a = axes[:, k]
    return a if a[1] >= 0 else -a


def sort_lateral(points: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """Points (n, 3) sorted by their coordinate along ``axis`` (ascending)."""
    return points[np.argsort(points @ axis, kind="stable")]


def sample_cuboid(corners: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 3) points uniform inside the cuboid with these 8 corners, sorted laterally [m]."""
    axes, half, center = cuboid_axes(corners)
    u = rng.uniform(-1.0, 1.0, size=(n, 3))
    pts = center + (u * half) @ axes.T
    return sort_lateral(pts, lateral_axis(corners))


def cuboid_points_world(corners: np.ndarray, config: SafeConfig, rng: np.random.Generator) -> np.ndarray:
    """The cuboid's SAFE points in the world frame: sampled, or the 8 corners (sorted) without sampling."""
    if config.sampling:
        return sample_cuboid(corners, config.n_points, rng)
    return sort_lateral(np.asarray(corners, dtype=float), lateral_axis(corners))


def world_to_base(points_world: np.ndarray, base_pos: np.ndarray, base_quat_xyzw: np.ndarray) -> np.ndarray:
    """Express world points (n, 3) in the base frame: ``R^T (p - t)``."""
    rot = quat_to_matrix(base_quat_xyzw)
    return (points_world - base_pos) @ rot


class SafeFeatures:
    """Per-episode SAFE points of the handle and panel, re-expressed at 10 Hz.

    Call :meth:`reset` with the cuboids at episode start and :meth:`update` every
    control step; the base-frame features change only every
    :data:`REFRESH_PERIOD_S` (odometry rate).
    """

    def __init__(self, config: SafeConfig) -> None:
        self.config = config
        n = config.points_per_cuboid
        self.handle_world = np.zeros((n, 3))
        self.panel_world = np.zeros((n, 3))
        self.handle_base = np.zeros((n, 3))
        self.panel_base = np.zeros((n, 3))
        self._last_refresh_s = -np.inf

    def reset(self, handle_corners: np.ndarray, panel_corners: np.ndarray, rng: np.random.Generator) -> None:
        self.handle_world = cuboid_points_world(handle_corners, self.config, rng)
        self.panel_world = cuboid_points_world(panel_corners, self.config, rng)
        self._last_refresh_s = -np.inf

    def update(self, t_s: float, base_pos: np.ndarray, base_quat_xyzw: np.ndarray) -> bool:
        """Refresh the base-frame points if a period has elapsed; returns whether it did."""
        if t_s - self._last_refresh_s < REFRESH_PERIOD_S - 1e-9:
            return False
        self.handle_base = world_to_base(self.handle_world, base_pos, base_quat_xyzw)
        self.panel_base = world_to_base(self.panel_world, base_pos, base_quat_xyzw)
        self._last_refresh_s = t_s
        return True

    def handle_center_base(self) -> np.ndarray:
        return self.handle_base.mean(axis=0)
