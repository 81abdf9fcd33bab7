"""ArtIEst consolidation refits only the estimator and writes a loadable checkpoint."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest
import torch

from planner.consolidate import consolidate, fit
from planner.policy import DEFAULT_CHECKPOINT, ORACLE_STUDENT_CHECKPOINT, LearnedPlanner


def _copied_checkpoint(tmp_path: Path) -> Path:
    """The committed checkpoint and its config.json, copied to ``tmp_path/src``."""
    src = tmp_path / "src" / "planner.pt"
    src.parent.mkdir()
    shutil.copyfile(DEFAULT_CHECKPOINT, src)
    shutil.copyfile(DEFAULT_CHECKPOINT.parent / "config.json", src.parent / "config.json")
    return src


def _tiny_consolidation(tmp_path: Path, **options: object) -> tuple[dict, dict]:
    """(report, recorded metadata) of a consolidation of the committed checkpoint into
    ``tmp_path/dst.pt``: 2 envs in-process, 4 steps, one epoch, no test report, plus ``options``."""
    kwargs: dict = {"steps": 4, "epochs": 1, "workers": 0, "envs_per_worker": 2, "seed": 0, "test_starts": 0} | options
    out = consolidate(_copied_checkpoint(tmp_path), tmp_path / "dst.pt", **kwargs)
    meta = torch.load(tmp_path / "dst.pt", weights_only=False)["extra"]["artiest_consolidation"]
    return out, meta


def test_consolidation_moves_only_artiest(tmp_path: Path) -> None:
    src = _copied_checkpoint(tmp_path)
    dst = tmp_path / "dst" / "planner.pt"
    out = consolidate(src, dst, steps=12, epochs=2, workers=0, envs_per_worker=4, seed=0, test_starts=1)
    assert out["samples"] == 48
    assert "bank_samples" not in out
    assert 0.0 <= out["test_start_err_before_rad"] <= torch.pi
    assert 0.0 <= out["val_err_after_rad"] <= torch.pi
    a = torch.load(src, weights_only=False)["model"]
    b = torch.load(dst, weights_only=False)["model"]
    moved = {k for k in a if not torch.equal(a[k], b[k])}
    assert moved and all(k.startswith("artiest.") for k in moved)
    LearnedPlanner.from_checkpoint(dst)  # loads with the config copied beside it


def test_consolidation_with_a_geometry_bank(tmp_path: Path) -> None:
    out, meta = _tiny_consolidation(tmp_path, bank=3, bank_starts=2)
    assert out["bank_samples"] == 6  # 3 objects x 2 starts
    assert "test_start_err_before_rad" not in out
    assert meta["bank"] == 3 and meta["bank_starts"] == 2


def test_bank_fraction_is_checked() -> None:
    model = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    with pytest.raises(ValueError, match="bank_fraction"):
        fit(model, torch.zeros(4, model.layout.dim), epochs=1, lr=1e-4, seed=0, bank_fraction=1.0)


def test_consolidation_into_the_panel_frame(tmp_path: Path) -> None:
    """A fresh ArtIEst that reads the panel frame replaces the source's; the actor, critic, VAE
    and normaliser are the source's, the config beside the result says "panel", and it loads."""
    src = _copied_checkpoint(tmp_path)
    dst = tmp_path / "dst" / "planner.pt"
    consolidate(src, dst, steps=6, epochs=1, workers=0, envs_per_worker=2, seed=0, test_starts=0, artiest_frame="panel")
    a = torch.load(src, weights_only=False)["model"]
    b = torch.load(dst, weights_only=False)["model"]
    assert {k for k in a if not k.startswith("artiest.")} == {k for k in b if not k.startswith("artiest.")}
    assert all(torch.equal(a[k], b[k]) for k in a if not k.startswith("artiest."))
    assert a["artiest.ext.0.weight"].shape != b["artiest.ext.0.weight"].shape  # no EE pose in its input
    lp = LearnedPlanner.from_checkpoint(dst)
    assert lp.cfg.model.artiest_frame == "panel"
    assert LearnedPlanner.from_checkpoint(src).cfg.model.artiest_frame == "base"
    with pytest.raises(ValueError, match="own directory"):
        consolidate(
            dst,
            dst.parent / "again.pt",
            steps=2,
            epochs=1,
            workers=0,
            envs_per_worker=1,
            seed=0,
            test_starts=0,
            artiest_frame="base",
        )


def test_consolidation_into_the_place_frame_starts_from_the_source_artiest(tmp_path: Path) -> None:
    """Into ``"base_place"`` the source's ArtIEst is widened, not replaced: before any fitting
    (``epochs=0``) the result's estimates are the source's, and its config says so."""
    src = _copied_checkpoint(tmp_path)
    dst = tmp_path / "place" / "planner.pt"
    consolidate(
        src, dst, steps=4, epochs=0, workers=0, envs_per_worker=2, seed=0, test_starts=0, artiest_frame="base_place"
    )
    a, b = LearnedPlanner.from_checkpoint(src), LearnedPlanner.from_checkpoint(dst)
    assert b.cfg.model.artiest_frame == "base_place"
    obs = torch.randn(6, a.model.layout.dim)
    with torch.no_grad():
        torch.testing.assert_close(a.model.features(obs)[2].alpha_mix, b.model.features(obs)[2].alpha_mix)


def test_collection_can_act_on_the_true_alpha(tmp_path: Path) -> None:
    """``--collect-oracle-alpha``: from the same seed, with the actor fed the true alpha, the
    rollouts differ (the first step's observations agree, later ones do not)."""
    from planner.consolidate import collect

    lp = LearnedPlanner.from_checkpoint(ORACLE_STUDENT_CHECKPOINT)
    a = collect(lp.model, lp.cfg, steps=8, workers=0, envs_per_worker=2, seed=0)
    b = collect(lp.model, lp.cfg, steps=8, workers=0, envs_per_worker=2, seed=0, oracle_alpha=True)
    assert a.shape == b.shape == (16, lp.model.layout.dim)
    torch.testing.assert_close(a[:2], b[:2])
    assert not torch.allclose(a[-2:], b[-2:])


def test_bank_objects_are_the_bank_geometry_and_open_in_an_environment(tmp_path: Path) -> None:
    import numpy as np

    from planner.articulated import xi_norm
    from planner.env import OpeningEnv
    from planner.geometry_bank import bank_geometry, bank_objects

    objs = bank_objects(3, tmp_path)
    assert len(objs) == 3 and len(list(tmp_path.glob("*.json"))) == 3
    for obj, (handle, panel, alpha) in zip(objs, bank_geometry(3), strict=True):
        np.testing.assert_allclose(obj.handle_corners_world, handle)
        np.testing.assert_allclose(obj.panel_corners_world, panel)
        np.testing.assert_allclose(obj.alpha_world, alpha)
    cfg = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).cfg
    env = OpeningEnv(objs, cfg.env, seed=0)
    env.reset(1)
    assert env.sim.obj.name == objs[1].name
    env.step(np.zeros(10, dtype=np.float32))
    assert xi_norm(env.sim.obj, float(env.sim.tracker.data.qpos[env.sim.joint.qpos])) < 0.05  # closed at the start


def test_consolidation_with_pulls_on_generated_objects(tmp_path: Path) -> None:
    out, meta = _tiny_consolidation(tmp_path, pull_bank=2, pull_bank_steps=3)
    assert out["samples"] == 2 * 4 + 2 * 3  # the training objects' steps, then the generated objects'
    assert meta["pull_bank"] == 2 and meta["pull_bank_steps"] == 3
    assert math.isnan(out["val_opening_err_after_rad"])  # four steps open nothing: no held-out opening rows
    assert 0.0 <= out["val_err_after_rad"] <= torch.pi


def test_fit_reports_the_error_on_held_out_opening_rows() -> None:
    model = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    sl = model.layout.slices()
    obs = torch.zeros(40, model.layout.dim)
    obs[:, sl["alpha_gt"]] = torch.tensor([0.0, 0.3, 0.0])
    obs[:, sl["opening_mask"]] = 1.0  # every row is of an opening object
    out = fit(model, obs, epochs=1, lr=1e-4, seed=0)
    assert 0.0 <= out["val_opening_err_before_rad"] <= torch.pi
    assert out["val_opening_err_after_rad"] == out["val_err_after_rad"]  # the same rows
