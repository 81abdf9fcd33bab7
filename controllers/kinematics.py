"""Pure-Pinocchio kinematics the planner, the tests and the controller share.

The heading frame (see :mod:`openheart.contracts`) has its origin at the base
position, z up, and x along the base's yaw. ``ee_pose_heading`` expresses the
end-effector pose in it, which is exactly what a :class:`~openheart.contracts.Command`
targets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.spatial.transform import Rotation

from openheart.contracts import RobotState
from openheart.rotations import rot_z, yaw_of_quat
from robots import spec
from robots.loaders import pinocchio_model


def T_world_heading(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R (3, 3), p (3,)) of the heading frame in the world for a Pinocchio ``q`` (27,)."""
    return rot_z(yaw_of_quat(q[3:7])), np.array(q[:3], dtype=np.float64)


def heading_to_world(q: np.ndarray, p_heading: np.ndarray, quat_heading_xyzw: np.ndarray) -> pin.SE3:
    """World pose of a pose expressed in the heading frame of configuration ``q``."""
    R_wh, p_wh = T_world_heading(q)
    R = R_wh @ Rotation.from_quat(quat_heading_xyzw).as_matrix()
    return pin.SE3(R, p_wh + R_wh @ np.asarray(p_heading, dtype=np.float64))


@dataclass
class _Cache:
    model: pin.Model
    data: pin.Data
    ee_frame: int


_CACHE: _Cache | None = None


def _cache() -> _Cache:
    global _CACHE
    if _CACHE is None:
        model = pinocchio_model()
        _CACHE = _Cache(model=model, data=model.createData(), ee_frame=model.getFrameId(spec.EE_FRAME))
    return _CACHE


def ee_pose_world(q: np.ndarray) -> pin.SE3:
    """World pose of the EE frame for a Pinocchio configuration ``q`` (27,)."""
    c = _cache()
    pin.forwardKinematics(c.model, c.data, q)
    return pin.SE3(pin.updateFramePlacement(c.model, c.data, c.ee_frame))


def ee_pose_heading_q(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """EE pose in the heading frame for a Pinocchio ``q``: (pos (3,) [m], quat_xyzw (4,))."""
    T_we = ee_pose_world(q)
    R_wh, p_wh = T_world_heading(q)
    pos = R_wh.T @ (T_we.translation - p_wh)
    quat = Rotation.from_matrix(R_wh.T @ T_we.rotation).as_quat()
    return pos, quat


def ee_pose_heading(state: RobotState) -> tuple[np.ndarray, np.ndarray]:
    """EE pose in the heading frame of ``state``: (pos (3,) [m], quat_xyzw (4,)).

    This is the pose a :class:`~openheart.contracts.Command` targets; sending it
    back as the EE target holds the arm where it is.
    """
    return ee_pose_heading_q(state.q)
