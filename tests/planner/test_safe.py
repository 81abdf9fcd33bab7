"""SAFE: uniform sampling inside the cuboid, lateral sorting, base-frame expression, 10 Hz refresh."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from planner.articulated import box_corners
from planner.safe import SafeConfig, SafeFeatures, cuboid_points_world, lateral_axis, sample_cuboid, world_to_base


def _cuboid() -> np.ndarray:
    return box_corners(np.array([-0.05, 0.2, 0.8]), np.array([0.02, 0.15, 0.01]))


def test_points_inside_and_sorted_laterally() -> None:
    pts = sample_cuboid(_cuboid(), 64, np.random.default_rng(0))
    assert pts.shape == (64, 3)
    assert np.all(np.abs(pts - [-0.05, 0.2, 0.8]) <= [0.02 + 1e-9, 0.15 + 1e-9, 0.01 + 1e-9])
    assert np.all(np.diff(pts[:, 1]) >= 0)  # lateral = world y here
    np.testing.assert_allclose(lateral_axis(_cuboid()), [0, 1, 0], atol=1e-9)


def test_sampling_is_roughly_uniform() -> None:
    pts = sample_cuboid(_cuboid(), 4000, np.random.default_rng(1))
    np.testing.assert_allclose(pts.mean(0), [-0.05, 0.2, 0.8], atol=0.01)
    # Uniform on [-h, h]: std = h / sqrt(3)
    np.testing.assert_allclose(pts.std(0), np.array([0.02, 0.15, 0.01]) / np.sqrt(3), rtol=0.1)


def test_without_sampling_gives_corners() -> None:
    pts = cuboid_points_world(_cuboid(), SafeConfig(sampling=False), np.random.default_rng(0))
    assert pts.shape == (8, 3)
    assert SafeConfig(sampling=False).dim == 24


def test_world_to_base() -> None:
    # Base at (1, 0, 0.3) yawed +90 deg: the world point (1, 1, 0.3) is straight ahead (x = 1).
    q = Rotation.from_euler("z", np.pi / 2).as_quat()
    p = world_to_base(np.array([[1.0, 1.0, 0.3]]), np.array([1.0, 0.0, 0.3]), q)
    np.testing.assert_allclose(p, [[1.0, 0.0, 0.0]], atol=1e-12)


def test_refresh_at_10_hz() -> None:
    f = SafeFeatures(SafeConfig(n_points=4))
    f.reset(_cuboid(), _cuboid(), np.random.default_rng(0))
    q = np.array([0.0, 0.0, 0.0, 1.0])
    assert f.update(0.0, np.zeros(3), q)
    first = f.handle_base.copy()
    assert not f.update(0.04, np.array([0.5, 0, 0]), q)  # odometry not yet refreshed
    np.testing.assert_array_equal(f.handle_base, first)
    assert f.update(0.1, np.array([0.5, 0, 0]), q)
    np.testing.assert_allclose(f.handle_base, first - [0.5, 0, 0])
