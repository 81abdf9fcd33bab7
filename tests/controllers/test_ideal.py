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


def _walk(tr: IdealTracker, base_vel: tuple[float, float, float], steps: int) -> tuple[np.ndarray, np.ndarray]:
    """(reported (vx, vy), true trunk (vx, vy)) per step, in the base frame, walking ``base_vel``."""
    cmd = Command(np.array([0.45, 0.0, 0.3]), np.array([0, 0, 0, 1.0]), np.array(base_vel), False)
    rep, true = [], []
    for _ in range(steps):
        tr.step(cmd)
        rep.append(tr.robot_state().v[:2].copy())
        yaw = tr.base_pose()[1]
        vb = tr.data.qvel[tr._base_dof[:2]]
        c, s = np.cos(yaw), np.sin(yaw)
        true.append([c * vb[0] + s * vb[1], -s * vb[0] + c * vb[1]])
    return np.array(rep), np.array(true)


def test_trot_sway_swings_the_reported_velocity_at_the_gait_period_only_while_walking() -> None:
    quiet = dict(lag_s=(0.02, 0.02), ee_noise_m=0.0, ee_offset_m=0.0)
    cfg = IdealConfig(**quiet, trot_sway_vel_mps=(0.05, 0.05), trot_period_s=0.4)
    tr = IdealTracker(None, cfg)
    tr.reset(np.zeros(2), 0.0, np.random.default_rng(3))
    rep, true = _walk(tr, (0.0, 0.0, 0.0), 50)  # standing: no sway
    np.testing.assert_allclose(rep, true, atol=1e-12)
    rep, true = _walk(tr, (0.3, 0.0, 0.0), 200)  # 4 s walking
    sway = rep - true
    np.testing.assert_allclose(np.max(np.abs(sway[20:]), axis=0), 0.05, atol=0.005)
    f = np.fft.rfftfreq(len(sway), cfg.control_dt_s)
    peak = f[np.argmax(np.abs(np.fft.rfft(sway[:, 1])))]
    assert peak == pytest.approx(1 / cfg.trot_period_s, abs=0.15)
    # Off (the default), the tracker reports its trunk's velocity and draws nothing more per episode.
    a, b = IdealTracker(None, IdealConfig(**quiet)), IdealTracker(None, IdealConfig(**quiet))
    a.reset(np.zeros(2), 0.0, rng_a := np.random.default_rng(5))
    b.reset(np.zeros(2), 0.0, rng_b := np.random.default_rng(5))
    assert rng_a.random() == rng_b.random()
    rep, true = _walk(a, (0.3, 0.1, 0.0), 50)
    np.testing.assert_allclose(rep, true, atol=1e-12)


def test_trot_sway_on_the_ee_target_moves_the_ee_and_bad_ranges_are_refused() -> None:
    quiet = dict(lag_s=(0.02, 0.02), ee_noise_m=0.0, ee_offset_m=0.0)
    ee = {}
    for amp in (0.0, 0.02):
        tr = IdealTracker(None, IdealConfig(**quiet, trot_sway_ee_m=(amp, amp)))
        tr.reset(np.zeros(2), 0.0, np.random.default_rng(1))
        _walk(tr, (0.2, 0.0, 0.0), 60)
        p = []
        for _ in range(40):
            _walk(tr, (0.2, 0.0, 0.0), 1)
            p.append(tr.ik.fk(tr.robot_state().joint_pos[12:18])[0])
        ee[amp] = np.ptp(np.array(p), axis=0)
    assert np.max(ee[0.02]) > 0.015 and np.max(ee[0.0]) < 0.005
    for bad in (dict(trot_sway_vel_mps=(0.1, 0.05)), dict(trot_sway_ee_m=(-0.01, 0.0)), dict(trot_period_s=0.0)):
        with pytest.raises(ConfigError):
            IdealConfig(**bad)
