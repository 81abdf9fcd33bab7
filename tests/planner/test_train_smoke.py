"""A tiny training run (two PPO iterations, in-process) writes checkpoints a planner can load."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from openheart.contracts import ObjectPerception
from openheart.errors import ConfigError
from planner.articulated import procedural_objects
from planner.config import CurriculumConfig, TrainConfig, load_config
from planner.policy import LearnedPlanner
from planner.runner import Runner


def test_two_iterations_and_reload(tmp_path: Path, monkeypatch) -> None:
    objs = procedural_objects("test", tmp_path / "objs")[:2]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    cfg = dataclasses.replace(TrainConfig(), num_workers=0, envs_per_worker=2, num_steps_per_env=4, save_interval=1)
    runner = Runner(cfg, tmp_path / "run")
    last = runner.learn(2, progress=False)
    assert runner.iteration == 2
    assert "loss/surrogate" in last
    ck = tmp_path / "run" / "model_latest.pt"
    assert ck.is_file() and (tmp_path / "run" / "config.json").is_file()
    assert load_config(tmp_path / "run" / "config.json") == cfg
    planner = LearnedPlanner.from_checkpoint(ck)
    from controllers.ideal import IdealTracker

    tr = IdealTracker(objs[0].xml_path)
    tr.reset(np.array([-1.0, 0.0]), 0.0, np.random.default_rng(0))
    s = tr.robot_state()
    perc = ObjectPerception(
        objs[0].handle_corners_world, objs[0].panel_corners_world, s.base_pos_world, s.base_quat_xyzw
    )
    planner.reset(s, perc, seed=0)
    cmd = planner.act(s, perc)
    assert cmd.is_finite()


def test_init_from_loads_weights_at_iteration_zero(tmp_path: Path, monkeypatch) -> None:
    import torch

    objs = procedural_objects("test", tmp_path / "objs")[:2]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    cfg = dataclasses.replace(TrainConfig(), num_workers=0, envs_per_worker=2, num_steps_per_env=4, save_interval=1)
    src = Runner(cfg, tmp_path / "src")
    src.learn(1, progress=False)
    ft = Runner(dataclasses.replace(cfg, seed=1), tmp_path / "ft", init_from=tmp_path / "src" / "model_latest.pt")
    assert ft.iteration == 0
    for a, b in zip(src.model.state_dict().values(), ft.model.state_dict().values()):
        assert torch.equal(a, b)
    ft.learn(1, progress=False)
    assert ft.iteration == 1 and (tmp_path / "ft" / "model_1.pt").is_file()


def test_init_from_an_exported_checkpoint_starts_at_the_lowest_learning_rate(tmp_path: Path, monkeypatch) -> None:
    from planner.export import export
    from planner.ppo import MIN_LEARNING_RATE

    objs = procedural_objects("test", tmp_path / "objs")[:2]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    cfg = dataclasses.replace(TrainConfig(), num_workers=0, envs_per_worker=2, num_steps_per_env=4, save_interval=1)
    Runner(cfg, tmp_path / "src").learn(1, progress=False)
    export(tmp_path / "src" / "model_latest.pt", tmp_path / "exp" / "planner.pt", "test")
    ft = Runner(cfg, tmp_path / "ft", init_from=tmp_path / "exp" / "planner.pt")
    assert ft.alg.learning_rate == MIN_LEARNING_RATE
    assert all(pg["lr"] == MIN_LEARNING_RATE for pg in ft.alg.optimizer.param_groups)


def test_push_limit_curriculum_tightens_to_one(tmp_path: Path, monkeypatch) -> None:
    objs = procedural_objects("test", tmp_path / "objs")[:1]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    base = TrainConfig()
    cfg = dataclasses.replace(
        base,
        num_workers=0,
        envs_per_worker=1,
        max_iterations=100,
        env=dataclasses.replace(base.env, push_limit=True),
        curriculum=CurriculumConfig(push_scale_start=4.0, push_ramp_fraction=0.5),
    )
    runner = Runner(cfg, tmp_path / "run")
    scales = []
    for it in (0, 25, 50, 90):
        runner.iteration = it
        scales.append(runner.curriculum().push_scale)
    assert scales == [4.0, 2.5, 1.0, 1.0]
    runner.env.close()
    with pytest.raises(ConfigError, match="push_scale_start"):
        CurriculumConfig(push_scale_start=0.5)


def test_success_is_logged_per_opening_direction(tmp_path: Path, monkeypatch) -> None:
    objs = procedural_objects("test", tmp_path / "objs")[:2]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    cfg = dataclasses.replace(TrainConfig(), num_workers=0, envs_per_worker=1, num_steps_per_env=2)
    runner = Runner(cfg, tmp_path / "run")
    try:
        runner.record_episodes(
            [
                {"success": 1.0, "direction": "left"},
                {"success": 0.0, "direction": "left"},
                {"success": 0.0, "direction": "drawer"},
            ]
        )
        assert runner.success_per_direction() == {"drawer": 0.0, "left": 0.5}
        assert list(runner.success) == [1.0, 0.0, 0.0]  # the curriculum's window sees all three
    finally:
        runner.env.close()


def test_train_cli_resume_can_extend_the_wall_clock_limit(tmp_path: Path, monkeypatch) -> None:
    from openheart.cli import main

    objs = procedural_objects("test", tmp_path / "objs")[:2]
    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    run = tmp_path / "run"
    small = [
        "--workers",
        "0",
        "--envs-per-worker",
        "2",
        "--steps-per-env",
        "4",
        "--save-interval",
        "1",
        "--no-progress",
    ]
    assert main(["train", "--run-dir", str(run), "--iterations", "1", "--max-wall-h", "0.5", *small]) == 0
    assert load_config(run / "config.json").max_wall_s == 1800.0
    ck = str(run / "model_latest.pt")
    # Without --max-wall-h a resumed run keeps its own limit; with it, the limit is the new one.
    assert main(["train", "--run-dir", str(run), "--resume", ck, "--iterations", "1", "--no-progress"]) == 0
    assert load_config(run / "config.json").max_wall_s == 1800.0
    assert (
        main(
            ["train", "--run-dir", str(run), "--resume", ck, "--iterations", "1", "--max-wall-h", "2", "--no-progress"]
        )
        == 0
    )
    assert load_config(run / "config.json").max_wall_s == 7200.0
    with pytest.raises(SystemExit, match="positive"):
        main(["train", "--run-dir", str(run), "--resume", ck, "--max-wall-h", "0"])


def test_training_on_some_opening_directions_only(tmp_path: Path, monkeypatch) -> None:
    from planner.articulated import select_directions

    objs = procedural_objects("test", tmp_path / "objs")
    assert select_directions(objs, ()) == objs
    drawers = select_directions(objs, ("pull",))
    assert drawers and all(o.opening_direction == "pull" for o in drawers)
    assert len(select_directions(objs, ("pull", "left"))) == len(drawers) + sum(
        o.opening_direction == "left" for o in objs
    )
    with pytest.raises(ConfigError, match="no objects open out"):
        select_directions(objs, ("out",))

    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    cfg = dataclasses.replace(
        TrainConfig(), num_workers=0, envs_per_worker=2, num_steps_per_env=4, save_interval=1, directions=("pull",)
    )
    runner = Runner(cfg, tmp_path / "run")
    try:
        assert [o.name for o in runner.objects] == [o.name for o in drawers]
        assert load_config(tmp_path / "run" / "config.json").directions == ("pull",)
    finally:
        runner.env.close()
