"""planner.handover: the episode handed between student and teacher on the training env."""

from __future__ import annotations

import pytest

from openheart.errors import ConfigError
from planner.handover import ACTION_NAMES, main, run
from planner.policy import DEFAULT_CHECKPOINT


def test_each_env_runs_one_episode_and_the_error_is_kept_per_teacher_mode() -> None:
    r = run(DEFAULT_CHECKPOINT, "teacher", envs=2, seed=5, episode_s=3.0)
    assert r["episodes"] == 2 and 0 <= r["successes"] <= 2
    assert sum(n for _, n in r["by_direction"].values()) == 2
    modes = r["label_mse_by_mode"]
    assert "walk" in modes  # every episode starts walking up to the object
    # Until its env's first episode ends, every step is counted once, under one mode.
    assert sum(m["steps"] for m in modes.values()) <= 2 * 150
    for m in modes.values():
        assert set(ACTION_NAMES) <= set(m)
        assert m["mse"] == pytest.approx(sum(m[n] for n in ACTION_NAMES) / len(ACTION_NAMES), abs=1e-4)


def test_unknown_drivers_are_refused() -> None:
    with pytest.raises(ConfigError, match="driver"):
        run(DEFAULT_CHECKPOINT, "nobody", envs=1, seed=0)
    with pytest.raises(ConfigError, match="envs"):
        run(DEFAULT_CHECKPOINT, "student", envs=0, seed=0)
    with pytest.raises(SystemExit):
        main(["--drivers", "nobody"])
