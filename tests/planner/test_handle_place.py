"""Where the handle sits on the panel (``planner.networks.handle_place``) and the ArtIEst that
reads it (``ModelConfig.artiest_frame = "base_place"``)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import torch

from planner.consolidate import widened_artiest, with_fresh_artiest
from planner.networks import HANDLE_PLACE_DIM, PANEL_FRAME_SCALE_M, ModelConfig, PlannerModel, handle_place
from planner.observations import ObsLayout

#: Stage 27's DAgger student, whose ArtIEst reads the place (docs/planner.md, "Stage 27").
STAGE27_CHECKPOINT = Path(__file__).resolve().parents[2] / "planner" / "checkpoints" / "stage27_place" / "student.pt"


def _yaw(points: torch.Tensor, yaw: float) -> torch.Tensor:
    c, s = math.cos(yaw), math.sin(yaw)
    rot = torch.tensor([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return points @ rot.T


def _scene(handle_yz: tuple[float, float], yaw: float = 0.0) -> tuple[torch.Tensor, torch.Tensor]:
    """SAFE points (flat) of a 0.6 m wide, 0.4 m tall panel 2 m in front of the robot (x), its
    face toward the robot, and of a small handle at (y, z) on it; all turned by ``yaw`` about
    the robot."""
    g = torch.Generator().manual_seed(0)
    panel = torch.rand(64, 3, generator=g) * torch.tensor([0.02, 0.6, 0.4]) + torch.tensor([2.0, -0.3, 0.3])
    # the panel's corners, so its extents are exact
    corners = torch.tensor([[2.0 + dx, y, z] for dx in (0.0, 0.02) for y in (-0.3, 0.3) for z in (0.3, 0.7)])
    panel = torch.cat([panel, corners])
    y, z = handle_yz
    handle = torch.rand(16, 3, generator=g) * torch.tensor([0.02, 0.02, 0.1]) + torch.tensor([1.95, y - 0.01, z - 0.05])
    return _yaw(handle, yaw).flatten(), _yaw(panel, yaw).flatten()


def test_a_handle_near_an_edge_reads_near_it() -> None:
    """u and v are the handle centre's offset over the half width / height: 0.25 m to the
    robot's left (+y) of a 0.6 m wide panel is u = -0.25 / 0.3 (the horizontal axis is up x the
    normal toward the robot, so it points to the robot's right), 0.15 m above the centre of a
    0.4 m tall one is v = 0.75; the half extents follow, over the length scale."""
    h, p = _scene((0.25, 0.65))
    u, v, hw, hh = handle_place(h, p).tolist()
    assert u == pytest.approx(-0.25 / 0.3, abs=0.02)
    assert v == pytest.approx(0.75, abs=0.02)
    assert hw == pytest.approx(0.3 / PANEL_FRAME_SCALE_M, abs=1e-3)
    assert hh == pytest.approx(0.2 / PANEL_FRAME_SCALE_M, abs=1e-3)
    u2, v2, _, _ = handle_place(*_scene((-0.2, 0.35))).tolist()
    assert u2 == pytest.approx(0.2 / 0.3, abs=0.02) and v2 == pytest.approx(-0.75, abs=0.02)


def test_the_place_does_not_depend_on_the_robot_turning_or_the_batch_shape() -> None:
    """Turning the whole scene about the robot (the robot turning the other way) leaves the
    place unchanged, sign of u included; a (2, 3, D) batch gives (2, 3, 4)."""
    ref = handle_place(*_scene((0.25, 0.65)))
    for yaw in (-0.8, 0.4, 2.5):
        torch.testing.assert_close(handle_place(*_scene((0.25, 0.65), yaw)), ref, atol=1e-4, rtol=0)
    h, p = _scene((0.1, 0.5))
    out = handle_place(h.expand(2, 3, -1), p.expand(2, 3, -1))
    assert out.shape == (2, 3, HANDLE_PLACE_DIM)
    torch.testing.assert_close(out[1, 2], handle_place(h, p))


def test_a_widened_artiest_starts_as_the_old_one_and_sees_the_place() -> None:
    """From the base frame, ``with_fresh_artiest(..., "base_place")`` keeps the old ArtIEst's
    weights, with zero columns for the place: its three estimates equal the old ones until it is
    trained, and its first layers read the place."""
    from dataclasses import dataclass

    layout = ObsLayout(safe_dim=3 * 8)
    torch.manual_seed(0)
    model = PlannerModel(ModelConfig(), layout)

    @dataclass
    class Cfg:
        model: ModelConfig

    new, new_cfg = with_fresh_artiest(model, Cfg(ModelConfig()), "base_place", seed=3)
    assert new_cfg.model.artiest_frame == "base_place"
    obs = torch.randn(5, layout.dim)
    a, b = model.features(obs)[2], new.features(obs)[2]
    for k in ("alpha_ext", "alpha_prop", "gamma", "alpha_mix"):
        torch.testing.assert_close(getattr(a, k), getattr(b, k))
    w = new.state_dict()["artiest.ext.0.weight"]
    assert w.shape[1] == model.state_dict()["artiest.ext.0.weight"].shape[1] + HANDLE_PLACE_DIM
    assert torch.equal(w[:, -HANDLE_PLACE_DIM:], torch.zeros(w.shape[0], HANDLE_PLACE_DIM))
    with torch.no_grad():
        new.artiest.ext[0].weight[:, -HANDLE_PLACE_DIM:] = 1.0
    assert not torch.allclose(new.features(obs)[2].alpha_ext, a.alpha_ext)


def test_widening_refuses_weights_it_cannot_carry() -> None:
    old = {"artiest.ext.0.weight": torch.zeros(4, 6)}
    with pytest.raises(RuntimeError, match="widening ArtIEst"):
        widened_artiest(old, {"artiest.ext.0.weight": torch.zeros(5, 7)})
    out = widened_artiest(old | {"vae.x": torch.ones(1)}, {"artiest.ext.0.weight": torch.zeros(4, 9)})
    assert set(out) == {"artiest.ext.0.weight"} and out["artiest.ext.0.weight"].shape == (4, 9)


def test_the_stage27_checkpoint_reads_the_place() -> None:
    """The committed stage-27 student loads with its ``base_place`` ArtIEst, whose refit gave the
    place inputs weight, and acts on a real episode-start observation."""
    import numpy as np

    from planner.articulated import list_objects
    from planner.env import OpeningEnv
    from planner.policy import LearnedPlanner

    lp = LearnedPlanner.from_checkpoint(STAGE27_CHECKPOINT)
    assert lp.cfg.model.artiest_frame == "base_place"
    w = lp.model.state_dict()["artiest.ext.0.weight"]
    assert w[:, -HANDLE_PLACE_DIM:].abs().amax() > 1e-3
    env = OpeningEnv(list_objects("test")[:1], lp.cfg.env, seed=0)
    obs = torch.tensor(np.array([env.reset(0)]), dtype=torch.float32)
    with torch.no_grad():
        art = lp.model.features(obs)[2]
    assert torch.isfinite(art.alpha_mix).all() and art.alpha_mix.shape == (1, 3)
