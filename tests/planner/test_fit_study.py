"""planner.fit_study: fitting settings compared on saved DAgger samples."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from openheart.errors import ConfigError
from planner.fit_study import FitSetting, main
from planner.policy import LearnedPlanner

STAGE6 = Path(__file__).resolve().parents[2] / "planner" / "checkpoints" / "stage6" / "planner.pt"


def test_fit_setting_parse() -> None:
    assert FitSetting.parse("20:1e-2:cos") == FitSetting(20, 1e-2, True)
    assert FitSetting.parse("5:3e-3") == FitSetting(5, 3e-3, False)
    assert FitSetting.parse("10:1e-2:cos:b256") == FitSetting(10, 1e-2, True, 256)
    assert FitSetting.parse("10:1e-2:b512") == FitSetting(10, 1e-2, False, 512)
    assert FitSetting.parse("10:1e-2:cos:w0.05") == FitSetting(10, 1e-2, True, None, 0.05)
    for bad in ("20", "20:x", "20:1e-3:lin", "0:1e-3", "5:0", "5:1e-3:b0", "5:1e-3:bx", "5:1e-3:cos:cos", "5:1e-3:w1"):
        with pytest.raises(ConfigError):
            FitSetting.parse(bad)


def test_settings_are_fitted_to_the_saved_pool(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # A pool the actor can learn: labels from a fixed linear map of its own inputs.
    n_in = LearnedPlanner.from_checkpoint(STAGE6).model.actor_dim
    rng = np.random.default_rng(0)
    m = rng.normal(0, 0.1, (n_in, 10))
    for k in (1, 2):
        (tmp_path / f"round_{k}").mkdir()
        x = rng.normal(size=(600, n_in)).astype(np.float32)
        y = np.tanh(x @ m).astype(np.float32)
        np.savez(tmp_path / f"round_{k}" / "data.npz", inputs=x, labels=y, weights=np.ones(600, np.float32))
    main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "2", "--settings", "1:1e-3", "30:3e-3:cos",
          "30:3e-3:cos:b128", "--batch", "256"])  # fmt: skip
    rows = [json.loads(line) for line in capsys.readouterr().out.strip().splitlines()]
    assert [r["samples"] for r in rows] == [1200, 1200, 1200]
    assert [r["batch"] for r in rows] == [256, 256, 128]
    assert [r["fit_steps"] for r in rows[1:]] == [30 * -(-1140 // 256), 30 * -(-1140 // 128)]  # 1140 = 95 % of 1200
    assert rows[1]["cosine"] and rows[1]["lr_end"] == pytest.approx(0.0, abs=1e-12)
    assert rows[1]["loss_val"] < rows[0]["loss_val"]  # thirty annealed epochs beat one


def test_a_run_without_saved_samples_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="--save-data"):
        main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "1:1e-3"])
