"""Gait scheduler, swing trajectory (against finite differences) and foothold rule."""

from __future__ import annotations

import numpy as np
import pytest

from controllers.gait import GaitConfig, TrotScheduler, command_speed, foothold, swing_reference


def test_swing_reference_derivatives_match_finite_differences() -> None:
    p0, p1 = np.array([0.1, -0.05, 0.022]), np.array([0.25, 0.02, 0.03])
    T, h, eps = 0.144, 0.07, 1e-6
    for s in (0.1, 0.37, 0.5, 0.81):
        ref = swing_reference(p0, p1, s, T, h)
        plus = swing_reference(p0, p1, s + eps / T, T, h)
        minus = swing_reference(p0, p1, s - eps / T, T, h)
        np.testing.assert_allclose(ref.vel, (plus.pos - minus.pos) / (2 * eps), atol=1e-5)
        np.testing.assert_allclose(ref.acc, (plus.vel - minus.vel) / (2 * eps), atol=1e-3)


def test_swing_reference_endpoints_and_apex() -> None:
    p0, p1 = np.zeros(3), np.array([0.2, 0.0, 0.0])
    a, b, mid = (swing_reference(p0, p1, s, 0.15, 0.07) for s in (0.0, 1.0, 0.5))
    np.testing.assert_allclose(a.pos, p0)
    np.testing.assert_allclose(b.pos, p1)
    np.testing.assert_allclose(a.vel, 0.0, atol=1e-12)
    np.testing.assert_allclose(b.vel, 0.0, atol=1e-12)
    np.testing.assert_allclose(mid.pos, [0.1, 0.0, 0.07])


def test_scheduler_stands_still_and_switches_in_four_foot_windows() -> None:
    cfg = GaitConfig()
    sched = TrotScheduler(cfg)
    sched.advance(0.002, want_walk=False)
    assert all(leg.stance for leg in sched.legs())
    dt = 0.002
    swings = set()
    for _ in range(int(cfg.period_s / dt)):
        sched.advance(dt, want_walk=True)
        legs = sched.legs()
        # Diagonal pairs move together, never more than two feet in the air.
        assert legs[0].stance == legs[3].stance and legs[1].stance == legs[2].stance
        assert sum(not leg.stance for leg in legs) <= 2
        swings |= {k for k, leg in enumerate(legs) if not leg.stance}
    assert swings == {0, 1, 2, 3}
    # Asking to stop stops only once every foot is down.
    for _ in range(int(cfg.period_s / dt)):
        sched.advance(dt, want_walk=False)
        if not sched.walking:
            break
    assert not sched.walking
    assert all(leg.stance for leg in sched.legs())


def test_foothold_is_raibert_plus_capture_point() -> None:
    cfg = GaitConfig(capture_gain_s=0.2)
    nominal = np.array([0.19, 0.14, -0.3])
    base = np.array([1.0, 2.0, 0.33])
    v = np.array([0.4, 0.0, 0.0])
    cmd = np.array([0.3, 0.0, 0.0])
    p = foothold(nominal, base, v, 0.0, cmd, 0.1, cfg, 0.33)
    expected_xy = base[:2] + v[:2] * 0.1 + nominal[:2] + 0.5 * cfg.stance_s * cmd[:2] + 0.2 * (v[:2] - cmd[:2])
    np.testing.assert_allclose(p[:2], expected_xy)


def test_command_speed_adds_the_yaw_rate_at_a_30_cm_lever() -> None:
    assert command_speed(np.array([0.3, 0.4, 0.0])) == pytest.approx(0.5)
    assert command_speed(np.array([0.0, 0.0, -1.0])) == pytest.approx(0.3)
    assert command_speed(np.array([0.03, 0.04, 0.5])) == pytest.approx(0.2)


def test_trots_above_the_configs_own_start_speed() -> None:
    slow, fast = GaitConfig(start_speed=0.03), GaitConfig(start_speed=0.2)
    v = np.array([0.1, 0.0, 0.0])
    assert slow.trots(v) and not fast.trots(v)
    assert not slow.trots(np.zeros(3)) and not slow.trots(np.array([0.0, 0.0, 0.09]))  # 0.027 < 0.03
    assert fast.trots(np.array([0.0, 0.0, 0.7]))  # 0.21 > 0.2
