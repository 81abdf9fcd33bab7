"""planner.fit_study: fitting settings compared on saved DAgger samples."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.contracts import DEFAULT_EE_POS_M
from openheart.errors import ConfigError
from planner.fit_study import (
    FitSetting,
    episode_lengths,
    history_taps,
    main,
    pull_mask,
    pull_metrics,
    run_pull_weight,
)
from planner.networks import EmpiricalNormalizer
from planner.policy import LearnedPlanner

STAGE6 = Path(__file__).resolve().parents[2] / "planner" / "checkpoints" / "stage6" / "planner.pt"


def _report(run_dir: Path, grasp_weight: float = 5.0, **extra: float) -> None:
    """The dagger.json a planner.imitation run leaves (only the keys fit_study reads)."""
    (run_dir / "dagger.json").write_text(json.dumps({"grasp_weight": grasp_weight, **extra, "rounds": []}))


def test_fit_setting_parse() -> None:
    assert FitSetting.parse("20:1e-2:cos") == FitSetting(20, 1e-2, True)
    assert FitSetting.parse("5:3e-3") == FitSetting(5, 3e-3, False)
    assert FitSetting.parse("10:1e-2:cos:b256") == FitSetting(10, 1e-2, True, 256)
    assert FitSetting.parse("10:1e-2:b512") == FitSetting(10, 1e-2, False, 512)
    assert FitSetting.parse("10:1e-2:cos:w0.05") == FitSetting(10, 1e-2, True, None, 0.05)
    assert FitSetting.parse("20:5e-3:cos:b512:p5") == FitSetting(20, 5e-3, True, 512, 0.0, 5.0)
    assert FitSetting.parse("20:5e-3:a512-256") == FitSetting(20, 5e-3, False, actor_hidden=(512, 256))
    assert FitSetting.parse("20:5e-3:cos:h5-12-24") == FitSetting(20, 5e-3, True, history_lags=(5, 12, 24))
    assert FitSetting.parse("20:5e-3:cos:r") == FitSetting(20, 5e-3, True, ee_residual=True)
    for bad in ("20", "20:x", "20:1e-3:lin", "0:1e-3", "5:0", "5:1e-3:b0", "5:1e-3:bx", "5:1e-3:cos:cos", "5:1e-3:w1",
                "5:1e-3:p0", "5:1e-3:p2:p3", "5:1e-3:a", "5:1e-3:a64-0", "5:1e-3:a64-x", "5:1e-3:h0", "5:1e-3:h25",
                "5:1e-3:h5:h6", "5:1e-3:r:r"):  # fmt: skip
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
    _report(tmp_path)
    main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "2", "--settings", "1:1e-3", "30:3e-3:cos",
          "30:3e-3:cos:b128", "1:1e-3:p3", "1:1e-3:a32", "--batch", "256", "--eval-round", "2"])  # fmt: skip
    rows = [json.loads(line) for line in capsys.readouterr().out.strip().splitlines()]
    assert [r["samples"] for r in rows] == [1200] * 5
    assert [r["batch"] for r in rows] == [256, 256, 128, 256, 256]
    assert [r["pull_weight"] for r in rows] == [None, None, None, 3.0, None]
    assert [r["actor_hidden"] for r in rows] == [None, None, None, None, [32]]
    assert all(r["eval_loss"] > 0 for r in rows)
    # A fresh one-layer actor of width 32 is not the warm initial actor: another fit, another loss.
    assert rows[4]["loss_train"] != rows[0]["loss_train"]
    assert all(r["eval_round"] == 2 and r["pull_samples"] > 0 for r in rows)
    # Reweighting the pull samples changes the fit (the same seed and setting otherwise).
    assert rows[3]["loss_train"] != rows[0]["loss_train"]
    assert [r["fit_steps"] for r in rows[1:3]] == [30 * -(-1140 // 256), 30 * -(-1140 // 128)]  # 1140 = 95 % of 1200
    assert rows[1]["cosine"] and rows[1]["lr_end"] == pytest.approx(0.0, abs=1e-12)
    assert rows[1]["loss_val"] < rows[0]["loss_val"]  # thirty annealed epochs beat one


def test_a_run_without_saved_samples_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="--save-data"):
        main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "1:1e-3"])


class _Fixed(torch.nn.Module):
    """An "actor" that answers the given rows whatever it is fed."""

    def __init__(self, out: torch.Tensor) -> None:
        super().__init__()
        self.out = out

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.out


def test_pull_metrics_by_hand() -> None:
    scale = 0.35  # EE_POS_SCALE_M
    norm = EmpiricalNormalizer(40)
    norm.var.fill_(1.0 - norm.eps)  # unit std: the input holds the EE position as it is
    base = torch.tensor(DEFAULT_EE_POS_M)
    x = torch.zeros(5, 40)
    x[:, 30:33] = base  # the EE at the default pose
    y = torch.zeros(5, 10)
    y[:, 0] = -0.06 / scale  # the label pulls 6 cm back along -x ...
    y[:, 9] = 1.0  # ... with the gripper closed
    y[2, 0] = -0.02 / scale  # a 2 cm lead: not the pull proper
    y[3, 9] = -1.0  # the gripper open: not a pull
    w = torch.tensor([1.0, 1.0, 1.0, 1.0, 5.0])  # weight 5: a close label
    pred = torch.zeros(5, 10)
    pred[:, 0], pred[:, 1] = -0.03 / scale, 0.03 / scale  # 3 cm back, 3 cm aside
    pred[:, 9] = 1.0
    pred[1, 9] = -1.0  # lets go
    assert pull_mask(y, w).tolist() == [True, True, True, False, False]
    m = pull_metrics(_Fixed(pred), norm, x, y, w)
    assert m["pull_samples"] == 2
    assert m["pull_lead_label_m"] == pytest.approx(0.06, abs=1e-6)
    assert m["pull_lead_fit_m"] == pytest.approx(0.03, abs=1e-6)
    assert m["pull_target_err_m"] == pytest.approx(np.hypot(0.03, 0.03), abs=1e-6)
    assert m["pull_gripper_agreement"] == 0.5
    with pytest.raises(ConfigError, match="no pull samples"):
        pull_metrics(_Fixed(pred), norm, x, y, torch.full((5,), 5.0))


def test_check_fits_flags_a_fit_that_ends_worse(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from planner.imitation import save_student

    model = LearnedPlanner.from_checkpoint(STAGE6).model
    config = STAGE6.parent / "config.json"
    rng = np.random.default_rng(0)
    x = torch.from_numpy(rng.normal(size=(300, model.actor_dim)).astype(np.float32))
    with torch.no_grad():
        y = model.actor(x)  # labels the saved actor meets exactly
    for k in (1, 2):
        (tmp_path / f"round_{k}").mkdir()
        np.savez(
            tmp_path / f"round_{k}" / "data.npz", inputs=x.numpy(), labels=y.numpy(), weights=np.ones(300, np.float32)
        )
    save_student(model, config, tmp_path / "round_0" / "student.pt")
    save_student(model, config, tmp_path / "round_1" / "student.pt")  # a fit that changed nothing
    with torch.no_grad():
        for prm in model.actor.parameters():
            prm.mul_(3.0)  # a fit thrown off
    save_student(model, config, tmp_path / "round_2" / "student.pt")
    main([str(tmp_path), "--rounds", "1", "2", "--check-fits"])
    rows = [json.loads(line) for line in capsys.readouterr().out.strip().splitlines()]
    assert [r["round"] for r in rows] == [1, 2]
    assert rows[0]["pool_loss_before"] == pytest.approx(0.0, abs=1e-10) and not rows[0]["fit_rejected"]
    assert rows[1]["pool_loss_after"] > rows[1]["pool_loss_before"] and rows[1]["fit_rejected"]
    with pytest.raises(SystemExit):
        main([str(tmp_path), "--rounds", "1"])  # neither --settings nor --check-fits


def test_a_pull_weight_without_pull_samples_is_refused(tmp_path: Path) -> None:
    n_in = LearnedPlanner.from_checkpoint(STAGE6).model.actor_dim
    (tmp_path / "round_1").mkdir()
    y = np.zeros((50, 10), np.float32)
    y[:, 9] = -1.0  # the gripper open throughout: nothing to reweight
    x = np.zeros((50, n_in), np.float32)
    np.savez(tmp_path / "round_1" / "data.npz", inputs=x, labels=y, weights=np.ones(50, np.float32))
    with pytest.raises(ConfigError, match=r"dagger\.json not found"):
        main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "1:1e-3:p5"])
    _report(tmp_path)
    with pytest.raises(ConfigError, match="no pull samples"):
        main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "1:1e-3:p5"])


def test_the_pull_samples_are_read_at_the_runs_pull_weight(tmp_path: Path) -> None:
    y = torch.tensor([[0.0] * 9 + [1.0]] * 3 + [[0.0] * 9 + [-1.0]])
    w = torch.tensor([3.0, 5.0, 1.0, 3.0])  # pull, close, (another weight), open
    _report(tmp_path, pull_weight=3.0)
    assert run_pull_weight(tmp_path) == 3.0
    assert pull_mask(y, w, run_pull_weight(tmp_path)).tolist() == [True, False, False, False]
    _report(tmp_path)  # a report from before --pull-weight: weight 1
    assert run_pull_weight(tmp_path) == 1.0
    _report(tmp_path, pull_weight=5.0)  # as the close samples: they can't be told apart
    with pytest.raises(ConfigError, match="can't be told apart"):
        run_pull_weight(tmp_path)
    (tmp_path / "dagger.json").write_text("[1, 2]")
    with pytest.raises(ConfigError, match="not a DAgger report"):
        run_pull_weight(tmp_path)


def test_history_taps_stay_inside_each_episode() -> None:
    # Two episodes, 4 and 6 steps; every proprioception channel counts the steps of the pool.
    x = torch.arange(10.0)[:, None].repeat(1, 50)
    out = history_taps(x, np.array([4, 6]), (1, 2))
    assert out.shape == (10, 50 + 2 * 43)
    assert torch.equal(out[:, :50], x)
    # Lag 1, then lag 2: from the episode's first step where the lag reaches before it.
    assert out[:, 50].tolist() == [0, 1, 1, 1, 0, 1, 1, 1, 1, 1]
    assert out[:, 50 + 43].tolist() == [0, 1, 2, 2, 0, 1, 2, 2, 2, 2]
    with pytest.raises(ConfigError, match="sum to 9"):
        history_taps(x, np.array([4, 5]), (1,))


def test_episode_lengths_saved_or_whole_episodes(tmp_path: Path) -> None:
    for k, n, saved in ((1, 12, [5, 7]), (2, 8, None), (3, 7, None)):
        (tmp_path / f"round_{k}").mkdir()
        extra = {} if saved is None else {"episode_lengths": np.array(saved)}
        np.savez(tmp_path / f"round_{k}" / "data.npz", labels=np.zeros((n, 10)), **extra)
    assert episode_lengths(tmp_path, [1, 2], 4).tolist() == [5, 7, 4, 4]
    with pytest.raises(ConfigError, match="not whole episodes of 4 steps"):
        episode_lengths(tmp_path, [3], 4)


def test_a_tapped_setting_fits_a_wider_fresh_actor(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    n_in = LearnedPlanner.from_checkpoint(STAGE6).model.actor_dim
    rng = np.random.default_rng(1)
    for k in (1, 2):
        (tmp_path / f"round_{k}").mkdir()
        x = rng.normal(size=(300, n_in)).astype(np.float32)
        np.savez(tmp_path / f"round_{k}" / "data.npz", inputs=x, labels=np.tanh(x[:, :10]).astype(np.float32),
                 weights=np.ones(300, np.float32), episode_lengths=np.array([100, 200]))  # fmt: skip
    _report(tmp_path)
    main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "1:1e-3", "1:1e-3:h2-5",
          "--batch", "64", "--eval-round", "2"])  # fmt: skip
    plain, tapped = (json.loads(line) for line in capsys.readouterr().out.strip().splitlines())
    assert plain["history_lags"] == [] and tapped["history_lags"] == [2, 5]
    assert tapped["samples"] == 300 and tapped["eval_loss"] > 0
    assert tapped["loss_train"] != plain["loss_train"]  # another actor: 115 + 2 x 43 inputs, fresh


def test_a_residual_setting_is_saved_as_a_planner_checkpoint(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``:r`` fits the initial actor's layers as an EE-residual actor; ``--save-dir`` writes a
    checkpoint whose config says so, and the planner loaded from it acts as the fitted actor."""
    from planner.config import load_config
    from planner.networks import EEResidualActor

    n_in = LearnedPlanner.from_checkpoint(STAGE6).model.actor_dim
    rng = np.random.default_rng(1)
    (tmp_path / "round_1").mkdir()
    x = rng.normal(size=(400, n_in)).astype(np.float32)
    y = np.tanh(x[:, :10]).astype(np.float32)
    np.savez(tmp_path / "round_1" / "data.npz", inputs=x, labels=y, weights=np.ones(400, np.float32))
    _report(tmp_path)
    out = tmp_path / "saved"
    main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "2:1e-3:r", "2:1e-3",
          "--batch", "128", "--save-dir", str(out)])  # fmt: skip
    rows = [json.loads(line) for line in capsys.readouterr().out.strip().splitlines()]
    assert [r["ee_residual"] for r in rows] == [True, False]
    assert rows[0]["loss_train"] != rows[1]["loss_train"]
    assert load_config(out / "setting_0" / "config.json").model.ee_residual
    assert not load_config(out / "setting_1" / "config.json").model.ee_residual
    res = LearnedPlanner.from_checkpoint(out / "setting_0" / "student.pt").model
    assert isinstance(res.actor, EEResidualActor)
    xt = torch.from_numpy(x[:5])
    with torch.no_grad():
        plain = torch.nn.Sequential(*res.actor)(xt)  # the same layers without the offset
        assert torch.allclose(res.actor(xt)[:, 3:], plain[:, 3:])
        assert torch.allclose(res.actor(xt)[:, :3], plain[:, :3] + res.actor.ee_offset(xt))
    with pytest.raises(ConfigError, match="warm actors"):
        main([str(tmp_path), "--init", str(STAGE6), "--rounds", "1", "--settings", "1:1e-3:a16",
              "--save-dir", str(tmp_path / "no")])  # fmt: skip
