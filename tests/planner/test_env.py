"""The training environment ends an episode when the trunk keeps touching the object."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from openheart.errors import ConfigError
from planner.articulated import procedural_objects
from planner.env import EnvConfig, OpeningEnv


def _drive_into_object(env: OpeningEnv, steps: int) -> tuple[bool, bool, dict]:
    action = np.zeros(10)
    action[0] = -1.0  # EE pulled back toward the trunk
    action[6] = 1.0  # full forward base velocity
    done = time_out = False
    info: dict = {}
    for _ in range(steps):
        _, _, done, time_out, info = env.step(action)
        if done:
            break
    return done, time_out, info


def test_trunk_collision_terminates(tmp_path: Path) -> None:
    obj = procedural_objects("train", tmp_path)[0]
    cfg = EnvConfig(start_center_m=0.8, start_box_m=0.0, heading_range_rad=0.0)
    env = OpeningEnv([obj], cfg, seed=0)
    env.reset()
    done, time_out, info = _drive_into_object(env, 400)
    assert done and not time_out
    assert info["episode"]["terminated"] == 1.0

    for quiet in (
        dataclasses.replace(cfg, collision_termination="none"),
        dataclasses.replace(cfg, collision_grace_s=60.0),
    ):
        env = OpeningEnv([obj], quiet, seed=0)
        env.reset()
        done, _, _ = _drive_into_object(env, 400)
        assert not done


def test_collision_termination_config_is_checked() -> None:
    with pytest.raises(ConfigError, match="collision_termination"):
        EnvConfig(collision_termination="arm")
    with pytest.raises(ConfigError, match="collision_grace_s"):
        EnvConfig(collision_grace_s=-1.0)
