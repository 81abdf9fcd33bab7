"""The idealised tracker follows base velocity and EE commands; the arm IK reaches its target."""

from __future__ import annotations

import numpy as np
import pytest

from controllers.ideal import ArmIK, IdealConfig, IdealTracker
from openheart.contracts import Command
from openheart.errors import ConfigError


def test_control_period_must_be_multiple() -> None:
    with pytest.raises(ConfigError):
        IdealConfig(physics_dt_s=0.003)


def test_ik_reaches_target() -> None:
    ik = ArmIK()
    q0 = np.array([0.0, -0.6, 0.6, 0.0, 0.4, 0.0])
    p_t = np.array([0.45, 0.05, 0.3])
    q = q0
    for _ in range(30):
        q = ik.solve(q, p_t, np.eye(3), iters=1)
    p, _ = ik.fk(q)
    np.testing.assert_allclose(p, p_t, atol=5e-3)


def test_tracks_base_velocity_and_ee() -> None:
    tr = IdealTracker(None, IdealConfig(lag_s=(0.02, 0.02), ee_noise_m=0.0, ee_offset_m=0.0))
    tr.reset(np.array([0.0, 0.0]), 0.0, np.random.default_rng(0))
    cmd = Command(np.array([0.45, 0.05, 0.3]), np.array([0, 0, 0, 1.0]), np.array([0.4, 0.0, 0.0]), False)
    for _ in range(100):  # 2 s
        tr.step(cmd)
    pos, yaw = tr.base_pose()
    assert 0.7 < pos[0] < 0.85 and abs(yaw) < 0.02
    s = tr.robot_state()
    p, _ = tr.ik.fk(s.joint_pos[12:18])
    np.testing.assert_allclose(p, [0.45, 0.05, 0.3], atol=0.02)
