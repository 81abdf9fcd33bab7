"""planner.plot draws a DAgger run's rounds."""

from __future__ import annotations

import json
from pathlib import Path

from planner.plot import plot_dagger


def test_a_dagger_report_becomes_a_png(tmp_path: Path) -> None:
    rounds = [
        {"round": 1, "student_success": 0.3, "expert_success": 0.8, "loss_val": 0.01, "loss_train": 0.009},
        {"round": 2, "student_success": None, "expert_success": 0.7, "loss_val": 0.008, "loss_train": 0.008},
    ]
    (tmp_path / "dagger.json").write_text(json.dumps({"rounds": rounds}))
    out = tmp_path / "img" / "dagger.png"
    plot_dagger(tmp_path / "dagger.json", out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
