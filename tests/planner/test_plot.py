"""planner.plot draws a DAgger run's rounds."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from planner.plot import main, plot_dagger


def test_a_dagger_report_becomes_a_png(tmp_path: Path) -> None:
    rounds = [
        {
            "round": 1,
            "student_success": 0.3,
            "student_success_fresh": 0.2,
            "expert_success": 0.8,
            "loss_val": 0.01,
            "loss_train": 0.009,
        },
        {"round": 2, "student_success": None, "expert_success": 0.7, "loss_val": 0.008, "loss_train": 0.008},
    ]
    (tmp_path / "dagger.json").write_text(json.dumps({"rounds": rounds}))
    out = tmp_path / "img" / "dagger.png"
    plot_dagger(tmp_path / "dagger.json", out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_cli_overlays_a_baseline_run(tmp_path: Path) -> None:
    for name, success in (("run", 0.4), ("base", None)):
        rounds = [{"round": 1, "student_success": success, "expert_success": 0.8, "loss_val": 0.01, "loss_train": 0.01}]
        (tmp_path / f"{name}.json").write_text(json.dumps({"rounds": rounds}))
    main([str(tmp_path / "run.json"), str(tmp_path / "out.png"), "--baseline", str(tmp_path / "base.json")])
    assert (tmp_path / "out.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(SystemExit):  # a PPO run directory has no rounds to overlay
        main([str(tmp_path), str(tmp_path / "ppo.png"), "--baseline", str(tmp_path / "base.json")])
