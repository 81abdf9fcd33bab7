"""The per-step rotation helpers agree with SciPy's."""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.rotations import axis_angle_matrix, quat_to_matrix, rot_z, rotvec_to_quat, yaw_of_quat, yaw_quat


def test_quat_to_matrix_matches_scipy() -> None:
    for q in Rotation.random(20, random_state=1).as_quat():
        np.testing.assert_allclose(quat_to_matrix(q), Rotation.from_quat(q).as_matrix(), atol=1e-12)


def test_yaw_of_a_yaw_quaternion_and_of_a_tilted_one() -> None:
    for yaw in (-3.0, -0.4, 0.0, 1.2, 3.1):
        assert math.isclose(yaw_of_quat(yaw_quat(yaw)), yaw, abs_tol=1e-12)
        tilted = Rotation.from_euler("ZYX", [yaw, 0.2, -0.1]).as_quat()
        assert math.isclose(yaw_of_quat(tilted), yaw, abs_tol=1e-12)


def test_rotvec_to_quat_matches_scipy_down_to_zero() -> None:
    for r in (np.array([0.3, -1.0, 2.0]), np.array([1e-14, 0.0, -1e-14]), np.zeros(3)):
        want = Rotation.from_rotvec(r).as_quat()
        np.testing.assert_allclose(rotvec_to_quat(r), want, atol=1e-12)


def test_axis_angle_matrix_matches_scipy_for_any_axis_length() -> None:
    rng = np.random.default_rng(2)
    for _ in range(10):
        axis, angle = rng.normal(size=3), float(rng.uniform(-3.0, 3.0))
        unit = axis / np.linalg.norm(axis)
        np.testing.assert_allclose(
            axis_angle_matrix(axis, angle), Rotation.from_rotvec(unit * angle).as_matrix(), atol=1e-12
        )


def test_rot_z_is_the_yaw_quaternions_rotation() -> None:
    for yaw in (-2.5, 0.0, 0.7, 4.0):
        np.testing.assert_allclose(rot_z(yaw), quat_to_matrix(yaw_quat(yaw)), atol=1e-12)
        np.testing.assert_allclose(rot_z(yaw), Rotation.from_euler("z", yaw).as_matrix(), atol=1e-12)
