"""controllers.kinematics against MuJoCo's EE site."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.spatial.transform import Rotation

from controllers.kinematics import T_world_heading, ee_pose_heading, heading_to_world
from openheart.world import World
from robots.checks import random_configuration
from robots.loaders import pinocchio_model


def test_ee_pose_heading_matches_mujoco_site() -> None:
    world = World()
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = random_configuration(pinocchio_model(), rng)
        world.set_q_pinocchio(q)
        state = world.robot_state()
        pos, quat = ee_pose_heading(state)
        R_wh, p_wh = state.T_world_heading()
        site_p = world.data.site_xpos[world.idx.ee_site]
        site_R = world.data.site_xmat[world.idx.ee_site].reshape(3, 3)
        np.testing.assert_allclose(pos, R_wh.T @ (site_p - p_wh), atol=1e-9)
        np.testing.assert_allclose(Rotation.from_quat(quat).as_matrix(), R_wh.T @ site_R, atol=1e-9)


def test_heading_frame_is_yaw_only_and_round_trips() -> None:
    q = pin.neutral(pinocchio_model())
    q[3:7] = Rotation.from_euler("ZYX", [0.7, 0.2, -0.1]).as_quat()
    R, p = T_world_heading(q)
    np.testing.assert_allclose(R[2], [0.0, 0.0, 1.0])
    np.testing.assert_allclose(np.arctan2(R[1, 0], R[0, 0]), 0.7)
    T = heading_to_world(q, np.array([0.4, 0.1, 0.2]), np.array([0.0, 0.0, 0.0, 1.0]))
    np.testing.assert_allclose(R.T @ (T.translation - p), [0.4, 0.1, 0.2], atol=1e-12)
