"""GAE against hand-computed numbers, ArtIEst gating and loss masking, the VAE loss."""

from __future__ import annotations

import math

import pytest
import torch

from planner.networks import ArtIEst, ArtiestOut, ModelConfig, PlannerModel, artiest_loss, direction_error_rad
from planner.ppo import RolloutStorage


def test_gae_by_hand() -> None:
    st = RolloutStorage(2, 1, 1, 1, 1, 1)
    st.rewards[:, 0] = torch.tensor([1.0, 2.0])
    st.values[:, 0] = torch.tensor([0.5, 1.0])
    st.dones[:, 0] = torch.tensor([0.0, 0.0])
    st.step = 2
    gamma, lam = 0.9, 0.8
    st.compute_returns(torch.tensor([2.0]), gamma, lam)
    d1 = 2.0 + 0.9 * 2.0 - 1.0  # 2.8
    d0 = 1.0 + 0.9 * 1.0 - 0.5  # 1.4
    a0 = d0 + 0.9 * 0.8 * d1  # 3.416
    assert math.isclose(float(st.advantages[1, 0]), d1, rel_tol=1e-6)
    assert math.isclose(float(st.advantages[0, 0]), a0, rel_tol=1e-6)
    assert math.isclose(float(st.returns[0, 0]), a0 + 0.5, rel_tol=1e-6)


def test_gae_stops_at_done() -> None:
    st = RolloutStorage(2, 1, 1, 1, 1, 1)
    st.rewards[:, 0] = torch.tensor([1.0, 2.0])
    st.values[:, 0] = torch.tensor([0.5, 1.0])
    st.dones[:, 0] = torch.tensor([1.0, 0.0])
    st.step = 2
    st.compute_returns(torch.tensor([0.0]), 0.9, 0.8)
    assert math.isclose(float(st.advantages[0, 0]), 1.0 - 0.5, rel_tol=1e-6)


def test_gate_mixes_between_estimates() -> None:
    cfg = ModelConfig()
    art = ArtIEst(cfg, safe_dim=6)
    b = 5
    # exteroceptive input: SAFE (12) + orientation (5) + EE pose (9); proprioceptive: proprio (43) + z + SAFE
    out = art(
        torch.randn(b, 26), torch.randn(b, 43 + cfg.latent_dim + 12), torch.randn(b, cfg.latent_dim), torch.randn(b, 5)
    )
    assert torch.all((out.gamma >= 0) & (out.gamma <= 1))
    expect = (1 - out.gamma) * out.alpha_ext + out.gamma * out.alpha_prop
    torch.testing.assert_close(out.alpha_mix, expect)


def test_prop_loss_only_while_opening() -> None:
    gt = torch.zeros(2, 3)
    ext = torch.zeros(2, 3)
    prop = torch.tensor([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
    out = ArtiestOut(ext, prop, torch.zeros(2, 1), ext)
    _, logs = artiest_loss(out, gt, torch.tensor([0.0, 1.0]), "gated")
    assert math.isclose(float(logs["artiest_prop_mse"]), 4.0)  # only the second (opening) sample
    _, logs = artiest_loss(out, gt, torch.tensor([0.0, 0.0]), "gated")
    assert float(logs["artiest_prop_mse"]) == 0.0


def test_ablation_variants() -> None:
    for mode in ("mono", "ext_only"):
        art = ArtIEst(ModelConfig(artiest_mode=mode), safe_dim=6)
        out = art(torch.randn(3, 26), torch.randn(3, 43 + 16 + 12), torch.randn(3, 16), torch.randn(3, 5))
        torch.testing.assert_close(out.alpha_mix, out.alpha_ext)


def test_panel_frame_estimate_does_not_depend_on_where_the_object_stands() -> None:
    """In the panel frame, moving the object (all SAFE points and the handle with them) leaves
    the exteroceptive estimate unchanged; in the base frame it does not."""
    from planner.observations import ObsLayout

    layout = ObsLayout(safe_dim=3 * 8)
    sl = layout.slices()
    obs = torch.randn(4, layout.dim)
    shift = torch.tensor([0.7, -0.4, 0.25]).repeat(8)
    moved = obs.clone()
    moved[:, sl["safe_handle"]] += shift
    moved[:, sl["safe_panel"]] += shift
    for frame, same in (("panel", True), ("base", False)):
        torch.manual_seed(0)
        model = PlannerModel(ModelConfig(artiest_frame=frame), layout)
        a = model.features(obs)[2].alpha_ext
        b = model.features(moved)[2].alpha_ext
        assert torch.allclose(a, b, atol=1e-5) is same, frame
    with pytest.raises(ValueError, match="artiest_frame"):
        ArtIEst(ModelConfig(artiest_frame="world"), safe_dim=6)


def test_direction_error() -> None:
    e = direction_error_rad(torch.tensor([[1.0, 0, 0], [0, 2.0, 0]]), torch.tensor([[1.0, 0, 0], [1.0, 0, 0]]))
    torch.testing.assert_close(e, torch.tensor([0.0, math.pi / 2]))


def test_bounds_loss_by_hand() -> None:
    from planner.ppo import bounds_loss

    mean = torch.tensor([[0.5, -1.0, 1.6, -3.1], [1.1, -1.1, 0.0, 2.1]])
    # Row 1: (1.6 - 1.1)^2 + (3.1 - 1.1)^2 = 0.25 + 4.0; row 2: (2.1 - 1.1)^2 = 1.0; mean 2.625.
    assert float(bounds_loss(mean, 1.1)) == pytest.approx(2.625)
    assert float(bounds_loss(torch.zeros(3, 10), 1.1)) == 0.0


def test_bounds_loss_pulls_a_drifted_mean_back_inside() -> None:
    from planner.ppo import bounds_loss

    torch.manual_seed(0)
    net = torch.nn.Linear(4, 2)
    with torch.no_grad():
        net.bias.copy_(torch.tensor([-4.0, 3.0]))  # both means far beyond the clip, as a drifted policy's
    x = torch.randn(256, 4)
    opt = torch.optim.Adam(net.parameters(), lr=0.05)
    for _ in range(200):
        loss = bounds_loss(net(x), 1.1)
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert net(x).abs().max() < 1.3


def test_update_reports_the_learning_rate_over_its_mini_batches() -> None:
    """The KL rule moves the rate every mini-batch: with a KL target far above any KL reached,
    it rises by 1.5 per mini-batch from the floor, and the update's mean rate lies below the
    last one (the last value alone is what was logged before)."""
    import dataclasses

    from planner.config import TrainConfig
    from planner.ppo import MIN_LEARNING_RATE, PPO
    from planner.runner import build_model

    torch.manual_seed(0)
    cfg = TrainConfig()
    model = build_model(cfg)
    ppo_cfg = dataclasses.replace(cfg.ppo, desired_kl=1e6, num_learning_epochs=1, num_mini_batches=4)
    alg = PPO(model, ppo_cfg, num_steps=4, num_envs=8)
    for _ in range(4):
        alg.act(torch.randn(8, model.layout.dim))
        alg.process_env_step(torch.randn(8), torch.zeros(8), torch.zeros(8))
    alg.compute_returns(torch.randn(8, model.layout.dim))
    alg.set_learning_rate(MIN_LEARNING_RATE)
    out = alg.update()
    assert out["learning_rate"] > MIN_LEARNING_RATE * 1.5**2  # rose on at least 3 of the 4 mini-batches
    assert MIN_LEARNING_RATE < out["learning_rate_mean"] < out["learning_rate"]
