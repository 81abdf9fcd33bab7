"""The training environment ends an episode when the trunk keeps touching the object, or when
the object pushes the robot harder than the legged robot takes."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from openheart.errors import ConfigError
from planner.articulated import procedural_objects
from planner.env import EnvConfig, OpeningEnv, push_excess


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
    with pytest.raises(ConfigError, match="push limits"):
        EnvConfig(push_cop_m=(0.1, 0.0))


def test_push_excess_by_hand() -> None:
    cfg = EnvConfig(push_force_n=40.0, push_cop_m=(0.12, 0.08))
    w = 200.0
    # 30 N backwards at 0.6 m: force 30/40; CoP shift M_y/N = 18/200 = 0.09 m of 0.12.
    assert push_excess(np.array([-30.0, 0.0, 0.0]), np.array([0.0, -18.0, 0.0]), cfg, w) == pytest.approx(0.75)
    # A roll moment of 16 N m over 200 N: 0.08 m sideways, exactly the limit.
    assert push_excess(np.zeros(3), np.array([-16.0, 0.0, 0.0]), cfg, w) == pytest.approx(1.0)
    # Pressing down (F_z = -40 N on the robot) loads the feet more: N = 240, 0.0667 m of 0.08.
    assert push_excess(np.array([0.0, 0.0, -40.0]), np.array([16.0, 0.0, 0.0]), cfg, w) == pytest.approx(
        16.0 / 240.0 / 0.08
    )
    # A curriculum's loosening divides the excess.
    assert push_excess(np.array([80.0, 0.0, 0.0]), np.zeros(3), cfg, w, scale=4.0) == pytest.approx(0.5)
    # A wrench that lifts the robot (N below a fifth of its weight) is past any limit.
    assert push_excess(np.array([0.0, 0.0, 170.0]), np.zeros(3), cfg, w, scale=100.0) == float("inf")


def _shove_with_gripper(env: OpeningEnv, steps: int) -> tuple[bool, dict, float]:
    """EE reached forward, base driven forward: the fingers ram the closed part."""
    action = np.zeros(10)
    action[0] = 1.0
    action[6] = 1.0
    done, info, fx_min = False, {}, 0.0
    for _ in range(steps):
        _, _, done, _, info = env.step(action)
        if done:
            break
        fx_min = min(fx_min, float(env.sim.environment_wrench()[0][0]))
    return done, info, fx_min


def test_gripper_shove_ends_episode_under_push_limit(tmp_path: Path) -> None:
    obj = procedural_objects("train", tmp_path)[0]
    cfg = EnvConfig(
        start_center_m=0.9, start_box_m=0.0, heading_range_rad=0.0, collision_termination="none", push_limit=True
    )
    env = OpeningEnv([obj], cfg, seed=0)
    env.reset()
    done, info, _ = _shove_with_gripper(env, 300)
    assert done and info["episode"]["push_terminated"] == 1.0 and info["episode"]["terminated"] == 1.0

    # Without the limit (or loosened far past the trunk's force) the same shove runs on, and the
    # object pushes the robot back (-x in the trunk's frame, which faces the object).
    for quiet, scale in ((dataclasses.replace(cfg, push_limit=False), 1.0), (cfg, 50.0)):
        env = OpeningEnv([obj], quiet, seed=0)
        env.reset()
        env.push_scale = scale
        done, _, fx_min = _shove_with_gripper(env, 300)
        assert not done
        assert fx_min < -10.0
