"""Grafting one checkpoint's ArtIEst into another planner keeps everything else bit for bit."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch

from openheart.errors import ConfigError
from planner.graft_artiest import graft
from planner.policy import DEFAULT_CHECKPOINT, ORACLE_STUDENT_CHECKPOINT, LearnedPlanner

ORACLE = ORACLE_STUDENT_CHECKPOINT


def test_graft_takes_the_estimator_from_one_and_the_rest_from_the_other(tmp_path: Path) -> None:
    src = tmp_path / "src" / "planner.pt"
    src.parent.mkdir()
    d = torch.load(DEFAULT_CHECKPOINT, weights_only=False)
    d["model"] = {k: v + 1.0 if k.startswith("artiest.") else v for k, v in d["model"].items()}
    torch.save(d, src)
    (src.parent / "config.json").write_text((Path(DEFAULT_CHECKPOINT).parent / "config.json").read_text())
    dst = tmp_path / "g" / "planner.pt"
    graft(ORACLE, src, dst)
    got = LearnedPlanner.from_checkpoint(dst).model.state_dict()
    oracle = LearnedPlanner.from_checkpoint(ORACLE).model.state_dict()
    for k, v in got.items():
        want = d["model"][k] if k.startswith("artiest.") else oracle[k]
        assert torch.equal(v, want), k
    with pytest.raises(ConfigError, match="directory of its own"):
        graft(ORACLE, src, ORACLE.parent / "other.pt")
    with pytest.raises(ConfigError, match="directory of its own"):
        graft(ORACLE, src, src.parent / "other.pt")
