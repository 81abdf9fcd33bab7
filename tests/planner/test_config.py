"""The training config's JSON round trip and how it reads configs saved by older code."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from openheart.errors import CheckpointError
from planner.config import TrainConfig, from_dict, load_config, save_config, to_dict


def test_round_trip_keeps_every_field(tmp_path: Path) -> None:
    cfg = TrainConfig(seed=3, max_iterations=7)
    save_config(cfg, tmp_path / "config.json")
    assert load_config(tmp_path / "config.json") == cfg


def test_config_saved_before_the_bounds_loss_resumes_without_it(caplog: pytest.LogCaptureFixture) -> None:
    d = to_dict(TrainConfig())
    del d["ppo"]["bounds_loss_coef"]
    with caplog.at_level(logging.WARNING, logger="planner.config"):
        cfg = from_dict(d)
    assert cfg.ppo.bounds_loss_coef == 0.0
    assert "bounds_loss_coef" in caplog.text
    assert TrainConfig().ppo.bounds_loss_coef > 0.0  # today's default is unchanged


def test_a_saved_bounds_loss_is_kept() -> None:
    d = to_dict(TrainConfig())
    d["ppo"]["bounds_loss_coef"] = 0.25
    assert from_dict(d).ppo.bounds_loss_coef == 0.25


def test_unknown_key_is_a_checkpoint_error() -> None:
    d = to_dict(TrainConfig())
    d["ppo"]["learning_rte"] = 1e-3
    with pytest.raises(CheckpointError, match="learning_rte"):
        from_dict(d)


def test_missing_config_is_a_checkpoint_error(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="not found"):
        load_config(tmp_path / "config.json")


def test_config_saved_before_the_direction_filter_trains_on_every_direction(tmp_path: Path) -> None:
    d = to_dict(TrainConfig(directions=("out",)))
    del d["directions"]
    assert from_dict(d).directions == ()
    cfg = TrainConfig(directions=("out", "left"))
    save_config(cfg, tmp_path / "config.json")
    assert load_config(tmp_path / "config.json").directions == ("out", "left")
