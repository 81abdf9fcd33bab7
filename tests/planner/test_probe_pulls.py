"""The pull probe reads every candidate's ArtIEst on one collector's observations."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import torch

from planner.policy import DEFAULT_CHECKPOINT, ORACLE_STUDENT_CHECKPOINT
from planner.probe_pulls import main, pulls, read


def test_read_reports_each_estimate_on_the_same_rows() -> None:
    obs = pulls(ORACLE_STUDENT_CHECKPOINT, "test", steps=3, seed=0, workers=0, envs_per_worker=2)
    assert obs.shape[0] == 6
    a, b = read(DEFAULT_CHECKPOINT, obs), read(DEFAULT_CHECKPOINT, obs)
    same = [k for k in a if a[k] == b[k] or (isinstance(a[k], float) and math.isnan(a[k]) and math.isnan(b[k]))]
    assert same == list(a) == list(b)  # deterministic on identical rows
    assert a["rows"] == 6 and a["opening_rows"] == 0  # the objects start closed
    assert 0.0 <= a["mix_err_rad_closed"] <= math.pi and math.isnan(a["mix_err_rad_opening"])
    assert 0.0 <= a["gamma_closed"] <= 1.0


def test_pulls_are_reproducible() -> None:
    a = pulls(ORACLE_STUDENT_CHECKPOINT, "test", steps=3, seed=1, workers=0, envs_per_worker=2)
    b = pulls(ORACLE_STUDENT_CHECKPOINT, "test", steps=3, seed=1, workers=0, envs_per_worker=2)
    assert torch.equal(a, b)


def test_read_tells_estimators_apart(tmp_path: Path) -> None:
    """A checkpoint whose proprioceptive head is zeroed reads a different alpha_prop error, the
    same alpha_ext error."""
    obs = pulls(ORACLE_STUDENT_CHECKPOINT, "test", steps=2, seed=0, workers=0, envs_per_worker=2)
    d = torch.load(DEFAULT_CHECKPOINT, weights_only=False)
    state = d["ppo"]["model"] if "ppo" in d else d["model"]
    for k in [k for k in state if k.startswith("artiest.prop.")]:
        state[k] = torch.zeros_like(state[k])
    state["artiest.prop.4.bias"] = torch.tensor([0.0, 0.0, -1.0])  # alpha_prop: straight down
    dst = tmp_path / "planner.pt"
    torch.save(d, dst)
    (tmp_path / "config.json").write_text((DEFAULT_CHECKPOINT.parent / "config.json").read_text())
    a, b = read(DEFAULT_CHECKPOINT, obs), read(dst, obs)
    assert a["ext_err_rad_closed"] == b["ext_err_rad_closed"]
    assert a["prop_err_rad_closed"] != b["prop_err_rad_closed"]


def test_cli_refuses_a_missing_checkpoint(tmp_path: Path) -> None:
    with pytest.raises(SystemExit):
        main([str(tmp_path / "none.pt")])
