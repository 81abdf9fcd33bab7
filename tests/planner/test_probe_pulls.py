"""The pull probe reads every candidate's ArtIEst on one collector's observations."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import torch

from planner.policy import DEFAULT_CHECKPOINT, ORACLE_STUDENT_CHECKPOINT
from planner.probe_pulls import (
    REVOLUTE_RADIUS_MAX_M,
    direction_kind,
    main,
    pulls,
    read,
    track_rotation,
    tracking,
)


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


def _door(theta: torch.Tensor, hinge: torch.Tensor, p0: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(handle positions, true alpha) of a door turning by ``theta`` about a vertical axis through ``hinge``."""
    r0 = p0 - hinge
    c, s = torch.cos(theta), torch.sin(theta)
    rot = torch.stack([c * r0[0] - s * r0[1], s * r0[0] + c * r0[1], torch.full_like(theta, float(r0[2]))], -1)
    p = hinge + rot
    return p, hinge - p


def test_track_rotation_carries_a_closed_estimate_round_the_hinge() -> None:
    """Two envs, step-major: a door opened by 0..1 rad, then shut (a new episode), then opened
    again; and a drawer pulled straight out. The closed-object alpha, carried by the handle's
    displacement, is the live alpha of the door at every step and the drawer's unchanged."""
    hinge, p0 = torch.tensor([1.0, 0.3, 0.8]), torch.tensor([1.0, -0.1, 0.8])
    theta = torch.tensor([0.0, 0.3, 0.6, 1.0, 0.0, 0.0, 0.5])
    p, alpha_true = _door(theta, hinge, p0)
    opening = theta > 0.0
    drawer_alpha = torch.tensor([0.0, 0.0, -1.0]).expand(len(theta), 3)
    drawer_disp = torch.stack(
        [-0.1 * torch.arange(len(theta), dtype=torch.float32), torch.zeros(7), torch.zeros(7)], -1
    )
    closed = alpha_true[0].expand(len(theta), 3)  # what the closed object's geometry tells
    alpha = torch.stack([closed, drawer_alpha], 1).reshape(-1, 3)
    disp = torch.stack([p - p0, drawer_disp], 1).reshape(-1, 3)
    mask = torch.stack([opening, torch.arange(7) > 0], 1).reshape(-1)
    out = track_rotation(alpha, disp, mask, num_envs=2).reshape(7, 2, 3)
    assert torch.allclose(out[:, 0], alpha_true, atol=1e-6)
    assert torch.equal(out[:, 1], drawer_alpha)
    assert float(alpha_true[0].norm()) < REVOLUTE_RADIUS_MAX_M <= 1.0
    # An estimate that does not follow the part is off by the angle turned.
    held = track_rotation(alpha, torch.zeros_like(disp), mask, num_envs=2).reshape(7, 2, 3)[:, 0]
    angle = torch.arccos((held * alpha_true).sum(-1) / (held.norm(dim=-1) * alpha_true.norm(dim=-1)))
    assert torch.allclose(angle, theta, atol=1e-3)
    with pytest.raises(ValueError, match="whole steps"):
        track_rotation(alpha[:-1], disp[:-1], mask[:-1], num_envs=2)


def test_tracking_readout_on_closed_pulls() -> None:
    obs = pulls(ORACLE_STUDENT_CHECKPOINT, "test", steps=3, seed=0, workers=0, envs_per_worker=2)
    r = tracking(DEFAULT_CHECKPOINT, obs, num_envs=2)
    assert r["opening_rows_by_band"] == [0, 0, 0]  # the objects start closed
    for name in ("mix", "mix_tracked", "truth_tracked", "anchored"):
        e = r[f"{name}_err_rad"]
        assert all(math.isnan(v) for k, v in e.items() if k.startswith("open")), name
        assert 0.0 <= e["closed"] == e["all"] <= math.pi
    # nothing opens, so the gripper has pulled nothing out: the anchored alpha is alpha_mix
    assert r["anchored_err_rad"]["all"] == r["mix_err_rad"]["all"]
    assert 0.0 <= r["closed_share_over_2rad"] <= r["closed_share_over_1rad"] <= 1.0
    assert sum(r["closed_over_1rad_by_kind"].values()) == pytest.approx(r["closed_share_over_1rad"])


def test_direction_kinds() -> None:
    alpha = torch.tensor([[0.0, 0.0, -1.0], [0.1, 0.0, 0.3], [0.2, -0.3, 0.05], [0.0, 0.0, 0.0]])
    assert direction_kind(alpha) == ["down", "up", "lateral", "lateral"]


def test_cli_tracking_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([str(DEFAULT_CHECKPOINT), "--steps", "2", "--workers", "0", "--tracking", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [r["checkpoint"] for r in out["tracking"]] == [str(DEFAULT_CHECKPOINT)]
    assert set(out["tracking"][0]["truth_tracked_err_rad"]) >= {"opening", "open_0.33_1.00"}
