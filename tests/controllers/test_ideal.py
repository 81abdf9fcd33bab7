"""The idealised tracker follows base velocity and EE commands; the arm IK reaches its target."""

from __future__ import annotations

import numpy as np
import pytest

from controllers.ideal import LOOSE_TRUNK_LIMITS, ArmIK, IdealConfig, IdealTracker, blend_trunk_limits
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


def test_base_command_is_held_in_the_qp_range_and_rate_limited() -> None:
    cfg = IdealConfig(lag_s=(0.02, 0.02), ee_noise_m=0.0, ee_offset_m=0.0)
    tr = IdealTracker(None, cfg)
    tr.reset(np.array([0.0, 0.0]), 0.0, np.random.default_rng(0))
    cmd = Command(np.array([0.45, 0.0, 0.25]), np.array([0, 0, 0, 1.0]), np.array([2.0, -2.0, 3.0]), False)
    tr.step(cmd)
    v1 = tr.robot_state().v[[0, 1, 5]]
    assert np.all(np.abs(v1) <= np.array(cfg.base_acc_limit) * cfg.control_dt_s + 1e-3)
    for _ in range(150):  # 3 s
        tr.step(cmd)
    v = tr.robot_state().v[[0, 1, 5]]
    np.testing.assert_allclose(v, [cfg.base_vel_limit[0], cfg.base_vel_min[1], cfg.base_vel_limit[2]], atol=0.03)
    fr = tr.model.actuator_forcerange
    assert np.max(np.abs(fr[tr._base_act[:2]])) == cfg.base_force_n
    assert np.max(np.abs(fr[tr._base_act[2]])) == cfg.base_torque_nm


def test_trunk_limit_curriculum_blends_and_applies() -> None:
    cfg = IdealConfig()
    loose = blend_trunk_limits(cfg, 0.0)
    assert loose.base_force_n == LOOSE_TRUNK_LIMITS["base_force_n"]
    assert loose.base_vel_min == LOOSE_TRUNK_LIMITS["base_vel_min"]
    assert blend_trunk_limits(cfg, 1.0) == cfg
    half = blend_trunk_limits(cfg, 0.5)
    assert half.base_force_n == pytest.approx(0.5 * (cfg.base_force_n + LOOSE_TRUNK_LIMITS["base_force_n"]))
    assert half.base_vel_limit[1] == pytest.approx(0.5 * (cfg.base_vel_limit[1] + 0.5))
    assert half.lag_s == cfg.lag_s  # only the trunk limits move
    tr = IdealTracker(None, cfg)
    tr.set_config(loose)
    assert np.max(np.abs(tr.model.actuator_forcerange[tr._base_act[:2]])) == loose.base_force_n
    with pytest.raises(ConfigError, match="control_dt_s"):
        tr.set_config(IdealConfig(control_dt_s=0.04))
