"""ArtIEst consolidation refits only the estimator and writes a loadable checkpoint."""

from __future__ import annotations

import shutil
from pathlib import Path

import torch

from planner.consolidate import consolidate
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner


def test_consolidation_moves_only_artiest(tmp_path: Path) -> None:
    src = tmp_path / "src" / "planner.pt"
    src.parent.mkdir()
    shutil.copyfile(DEFAULT_CHECKPOINT, src)
    shutil.copyfile(DEFAULT_CHECKPOINT.parent / "config.json", src.parent / "config.json")
    dst = tmp_path / "dst" / "planner.pt"
    out = consolidate(src, dst, steps=12, epochs=2, workers=0, envs_per_worker=4, seed=0)
    assert out["samples"] == 48
    assert 0.0 <= out["val_err_after_rad"] <= torch.pi
    a = torch.load(src, weights_only=False)["model"]
    b = torch.load(dst, weights_only=False)["model"]
    moved = {k for k in a if not torch.equal(a[k], b[k])}
    assert moved and all(k.startswith("artiest.") for k in moved)
    LearnedPlanner.from_checkpoint(dst)  # loads with the config copied beside it
