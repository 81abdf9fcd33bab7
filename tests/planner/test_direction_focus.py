"""Failure-driven sampling of the opening direction (``curriculum.direction_focus``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from openheart.errors import ConfigError
from planner.articulated import procedural_objects
from planner.config import CurriculumConfig, TrainConfig
from planner.env import EnvConfig, OpeningEnv, direction_probabilities
from planner.runner import Runner


def test_probabilities_by_hand() -> None:
    dirs = ["left", "left", "right", "pull"]  # object shares 0.5 / 0.25 / 0.25
    success = {"left": 0.8, "right": 0.0}  # pull has no record: failure 1
    p = direction_probabilities(dirs, success, focus=0.5)
    # failure rates 0.2 / 1 / 1 -> failure shares 0.2/2.2, 1/2.2, 1/2.2
    assert p["left"] == pytest.approx(0.5 * 0.5 + 0.5 * 0.2 / 2.2)
    assert p["right"] == pytest.approx(0.5 * 0.25 + 0.5 * 1 / 2.2)
    assert p["pull"] == pytest.approx(0.5 * 0.25 + 0.5 * 1 / 2.2)
    assert sum(p.values()) == pytest.approx(1.0)


def test_zero_focus_and_all_solved_are_uniform_over_objects() -> None:
    dirs = ["left", "left", "right", "pull"]
    uniform = {"left": 0.5, "pull": 0.25, "right": 0.25}
    assert direction_probabilities(dirs, {"left": 0.0}, focus=0.0) == pytest.approx(uniform)
    solved = {"left": 1.0, "right": 1.0, "pull": 1.0}
    assert direction_probabilities(dirs, solved, focus=1.0) == pytest.approx(uniform)


def test_bad_focus_is_rejected() -> None:
    with pytest.raises(ConfigError):
        direction_probabilities(["left"], {}, focus=1.5)
    with pytest.raises(ConfigError):
        CurriculumConfig(direction_focus=-0.1)


def test_full_focus_draws_only_the_failing_direction(tmp_path: Path) -> None:
    objs = procedural_objects("test", tmp_path)
    pair = [next(o for o in objs if o.opening_direction == d) for d in ("left", "right")]
    env = OpeningEnv(pair, EnvConfig(), seed=0)
    env.set_direction_focus({"left": 1.0, "right": 0.0}, focus=1.0)
    drawn = set()
    for _ in range(12):
        env.reset()
        drawn.add(env.sim.obj.opening_direction)
    assert drawn == {"right"}
    env.set_direction_focus(None, focus=1.0)  # no record yet: uniform
    drawn = {pair[env._draw_object()].opening_direction for _ in range(40)}
    assert drawn == {"left", "right"}


def test_direction_windows_survive_resume(tmp_path: Path, monkeypatch) -> None:
    objs = procedural_objects("test", tmp_path / "objs")[:2]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    cfg = dataclasses.replace(
        TrainConfig(),
        num_workers=0,
        envs_per_worker=1,
        num_steps_per_env=2,
        curriculum=CurriculumConfig(direction_focus=0.5),
    )
    runner = Runner(cfg, tmp_path / "run")
    try:
        runner.record_episodes([{"success": 1.0, "direction": "left"}, {"success": 0.0, "direction": "left"}])
        runner.learn(1, progress=False)  # the env gets the per-direction record
        assert runner.env._local is not None
        p = runner.env._local.envs[0].direction_p
        assert p is not None and p["left"] == pytest.approx(1.0)  # both objects open left
        runner.save()
        saved = {k: list(w) for k, w in runner.success_by_direction.items()}
    finally:
        runner.env.close()
    resumed = Runner(cfg, tmp_path / "run2", resume=tmp_path / "run" / "model_latest.pt")
    try:
        assert {k: list(w) for k, w in resumed.success_by_direction.items()} == saved
        assert saved["left"][:2] == [1.0, 0.0]
    finally:
        resumed.env.close()
