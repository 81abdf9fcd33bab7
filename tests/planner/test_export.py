"""planner.export keeps the provenance chain of a checkpoint made in stages."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from openheart.errors import ConfigError
from planner.export import export

CKPT = Path(__file__).resolve().parents[2] / "planner" / "checkpoints"


def _student(tmp_path: Path, wall_s: float) -> Path:
    """An imitation run's layout: ``run/round_1/student.pt`` beside ``config.json``, ``run/dagger.json``."""
    src = tmp_path / "run" / "round_1" / "student.pt"
    src.parent.mkdir(parents=True)
    shutil.copyfile(CKPT / "planner.pt", src)
    shutil.copyfile(CKPT / "config.json", src.parent / "config.json")
    report = {"rounds": [{"round": 1, "wall_s": wall_s, "checkpoint": str(src)}]}
    (tmp_path / "run" / "dagger.json").write_text(json.dumps(report))
    return src


def test_a_stage_is_appended_to_the_chain_and_the_total_is_their_sum(tmp_path: Path) -> None:
    prior = json.loads((CKPT / "planner.json").read_text())
    src = _student(tmp_path, wall_s=1234.5)
    dst = tmp_path / "out" / "planner.pt"
    meta = export(src, dst, "python -m planner.imitation ...", stage="DAgger", prior=CKPT / "planner.json")
    assert [s["stage"] for s in meta["stages"]] == [s["stage"] for s in prior["stages"]] + ["DAgger"]
    assert meta["stages"][-1]["wall_clock_s"] == 1234.5
    assert meta["wall_clock_s"] == 1234.5
    assert meta["wall_clock_total_s"] == pytest.approx(prior["wall_clock_total_s"] + 1234.5, abs=0.2)
    assert json.loads((dst.parent / "planner.json").read_text()) == meta
    assert (dst.parent / "config.json").is_file()


def test_a_stage_without_a_chain_to_extend_is_refused(tmp_path: Path) -> None:
    src = _student(tmp_path, wall_s=10.0)
    with pytest.raises(ConfigError, match="chain so far"):
        export(src, tmp_path / "out" / "planner.pt", "cmd", stage="DAgger")
    assert not (tmp_path / "out" / "planner.pt").exists()
