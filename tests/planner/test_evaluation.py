"""An evaluation episode on the idealised tracker and the summary fields the CLI prints."""

from __future__ import annotations

from pathlib import Path

from openheart.evaluation import run_episode, summarize
from planner.articulated import procedural_objects
from planner.config import TrainConfig
from planner.policy import LearnedPlanner
from planner.runner import build_model


def test_short_ideal_episode(tmp_path: Path) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    cfg = TrainConfig()
    planner = LearnedPlanner(build_model(cfg), cfg)
    res = run_episode(obj, planner, "ideal", seed=0, episode_s=0.5)
    assert 0.0 <= res.open_fraction <= 1.0
    assert len(res.err_entire) == 25 and len(res.err_before) <= 25
    out = summarize([res], "ideal", "test")
    for k in (
        "success_rate",
        "episodes",
        "mean_open_fraction",
        "artiest_err_before_rad",
        "artiest_err_during_rad",
        "artiest_err_entire_rad",
        "low_level",
    ):
        assert k in out
    assert out["episodes"] == 1 and out["low_level"] == "ideal"


def test_eval_cli_scripted_baseline(capsys) -> None:
    import json

    from openheart.cli import main

    rc = main(["eval", "--planner", "scripted", "--low-level", "ideal", "--split", "train", "--objects", "1",
               "--episodes", "1", "--json"])  # fmt: skip
    assert rc == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["planner"] == "scripted" and out["episodes"] == 1 and out["low_level"] == "ideal"
    assert out["artiest_err_entire_rad"] is None  # the scripted planner estimates nothing
    assert 0.0 <= out["success_rate"] <= 1.0


def test_eval_cli_rejects_loose_trunk_on_the_legged_robot() -> None:
    import pytest

    from openheart.cli import main

    with pytest.raises(SystemExit, match="--low-level ideal only"):
        main(["eval", "--planner", "scripted", "--trunk-limits", "loose", "--objects", "1", "--episodes", "1"])
