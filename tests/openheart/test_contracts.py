"""The shared contracts: shapes, frames, the motor law."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from openheart.contracts import N_ACTUATORS, Command, JointCommand, RobotState
from openheart.errors import ConfigError
from openheart.lowlevel import make_low_level
from robots.loaders import standing_configuration


def test_command_rejects_wrong_shapes() -> None:
    with pytest.raises(ValueError, match="shape"):
        Command(ee_pos_m=np.zeros(2), ee_quat_xyzw=np.array([0, 0, 0, 1.0]), base_vel=np.zeros(3), gripper_close=False)


def test_command_finiteness_and_vector() -> None:
    c = Command.default()
    assert c.is_finite()
    assert c.as_vector().shape == (11,)
    bad = Command(
        ee_pos_m=np.array([np.nan, 0, 0]), ee_quat_xyzw=c.ee_quat_xyzw, base_vel=c.base_vel, gripper_close=True
    )
    assert not bad.is_finite()


def test_heading_frame_keeps_only_yaw() -> None:
    q = standing_configuration()
    q[3:7] = Rotation.from_euler("ZYX", [0.7, 0.2, -0.1]).as_quat()
    state = RobotState(stamp_s=0.0, q=q, v=np.zeros(26))
    rot, p = state.T_world_heading()
    assert state.yaw_rad() == pytest.approx(0.7)
    np.testing.assert_allclose(rot @ np.array([1.0, 0, 0]), [np.cos(0.7), np.sin(0.7), 0], atol=1e-12)
    np.testing.assert_allclose(rot[:, 2], [0, 0, 1])
    np.testing.assert_allclose(p, q[:3])


def test_joint_command_motor_law() -> None:
    jc = JointCommand(
        tau_ff=np.full(N_ACTUATORS, 1.0),
        q_des=np.full(N_ACTUATORS, 0.5),
        qd_des=np.zeros(N_ACTUATORS),
        kp=np.full(N_ACTUATORS, 10.0),
        kd=np.full(N_ACTUATORS, 2.0),
    )
    tau = jc.torques(np.zeros(N_ACTUATORS), np.full(N_ACTUATORS, 1.0))
    np.testing.assert_allclose(tau, 1.0 + 10.0 * 0.5 - 2.0 * 1.0)


def test_unknown_low_level_is_a_clear_error() -> None:
    with pytest.raises(ConfigError, match="unknown low level"):
        make_low_level("nope")
