"""The motion-gap report: how the actor's proprioception changes over each lag, per low level."""

from __future__ import annotations

import numpy as np
import pytest

from planner.motion_gap import LAGS, compare, motion_stats
from planner.observations import PROPRIO_DIM, PROPRIO_GROUPS


def _episode(hz: float, amp: float, steps: int = 750) -> np.ndarray:
    x = np.zeros((steps, PROPRIO_DIM))
    t = np.arange(steps) * 0.02
    x[:, PROPRIO_GROUPS["base_lin_vel"].start] = amp * np.sin(2 * np.pi * hz * t)
    return x


def test_lag_spread_and_band_of_a_sinusoid_by_hand() -> None:
    amp, hz = 0.05, 2.8
    s = motion_stats([_episode(hz, amp)])["base_lin_vel"]
    # x_t - x_{t-K} = 2 A sin(w K dt / 2) cos(...): RMS sqrt(2) A |sin(w K dt / 2)|, pooled over the
    # group's 3 channels (two of them still) -> divided by sqrt(3).
    for k in LAGS:
        want = np.sqrt(2) * amp * abs(np.sin(np.pi * hz * k * 0.02)) / np.sqrt(3)
        assert s[f"lag{k}"] == pytest.approx(want, rel=0.02)
    assert s["high_band"] > 0.99 and s["peak_hz"] == pytest.approx(hz, abs=0.1)
    assert motion_stats([_episode(0.2, amp)])["base_lin_vel"]["high_band"] < 0.01
    still = {**{f"lag{k}": 0.0 for k in LAGS}, "high_band": 0.0, "peak_hz": 0.0}
    assert motion_stats([_episode(hz, amp)])["finger"] == still


def test_the_ratio_is_per_group_and_lag() -> None:
    slow, fast = motion_stats([_episode(2.8, 0.02)]), motion_stats([_episode(2.8, 0.05)])
    r = compare(slow, fast)
    assert r["base_lin_vel"]["lag1"] == pytest.approx(2.5)
    assert set(r["base_lin_vel"]) == {f"lag{k}" for k in LAGS} and r["finger"]["lag1"] == float("inf")


def test_records_what_the_actor_sees_on_the_tracker_with_and_without_sway() -> None:
    from planner.motion_gap import record
    from planner.policy import DEFAULT_CHECKPOINT

    plain = record(DEFAULT_CHECKPOINT, "ideal", 1, 1, "train", 0)
    sway = record(DEFAULT_CHECKPOINT, "ideal", 1, 1, "train", 0, ("trot_sway_vel_mps=0.08,0.08",))
    assert len(plain) == 1 and plain[0].shape == (750, PROPRIO_DIM)
    v = PROPRIO_GROUPS["base_lin_vel"]
    hi = [motion_stats(x)["base_lin_vel"]["high_band"] for x in (plain, sway)]
    assert hi[1] > hi[0]  # the trot's sway lives above 1 Hz
    assert np.allclose(plain[0][0], sway[0][0])  # the same start
    assert not np.allclose(plain[0][:, v], sway[0][:, v])
