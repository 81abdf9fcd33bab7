"""Kickstarting: PPO with the state-feedback teacher's labels kept in the loss."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.errors import ConfigError
from planner.articulated import procedural_objects
from planner.config import TrainConfig
from planner.env import BatchEnv, EnvConfig, OpeningEnv
from planner.ppo import PPO, PPOConfig, RolloutStorage, kickstart_loss
from planner.runner import Runner, build_model


def test_kickstart_loss_by_hand() -> None:
    mean = torch.tensor([[0.1, 0.2], [0.0, -0.3]])
    labels = torch.tensor([[0.0, 0.0], [0.0, 0.0]])
    std = torch.tensor([[0.1, 0.2], [0.1, 0.2]])
    w = torch.tensor([1.0, 3.0])
    # Row 1: 0.5 ((0.1/0.1)^2 + (0.2/0.2)^2) = 1.0; row 2: 0.5 (0 + (0.3/0.2)^2) = 1.125.
    # Weighted: (1.0 + 3 * 1.125) / 4 = 1.09375.
    assert float(kickstart_loss(mean, std, labels, w)) == pytest.approx(1.09375)
    # The std is held fixed in the term: no gradient reaches it.
    s = std.clone().requires_grad_(True)
    m = mean.clone().requires_grad_(True)
    kickstart_loss(m, s, labels, w).backward()
    assert s.grad is None and m.grad is not None


def test_storage_gives_zero_weight_to_steps_without_labels() -> None:
    st = RolloutStorage(2, 3, obs_dim=4, action_dim=2, actor_dim=4, critic_dim=4)
    z = torch.zeros
    common = dict(
        obs=z(3, 4), actor_in=z(3, 4), critic_in=z(3, 4), actions=z(3, 2), log_prob=z(3), values=z(3),
        mean=z(3, 2), std=torch.ones(3, 2), rewards=z(3), dones=z(3),
    )  # fmt: skip
    from planner.ppo import Transition

    st.add(Transition(**common, labels=torch.ones(3, 2), label_weights=torch.full((3,), 5.0)))
    st.add(Transition(**common))
    assert torch.equal(st.label_weights, torch.tensor([[5.0, 5.0, 5.0], [0.0, 0.0, 0.0]]))
    assert torch.equal(st.labels[0], torch.ones(3, 2))


def _filled(alg: PPO, n_envs: int, steps: int, labels: bool) -> None:
    dim = alg.model.layout.dim
    for _ in range(steps):
        lab = (torch.rand(n_envs, 10) * 2 - 1, torch.ones(n_envs)) if labels else None
        alg.act(torch.randn(n_envs, dim), lab)
        alg.process_env_step(torch.randn(n_envs), torch.zeros(n_envs), torch.zeros(n_envs))
    alg.compute_returns(torch.randn(n_envs, dim))


def test_surrogate_warmup_leaves_the_actor_alone_without_labels() -> None:
    """With the surrogate off and no kickstarting, nothing moves the actor (its means stay inside
    the bounds), while the critic learns; once the warm-up is over the actor moves."""
    torch.manual_seed(0)
    cfg = TrainConfig()
    model = build_model(cfg)
    alg = PPO(model, dataclasses.replace(cfg.ppo, surrogate_warmup_updates=1, learning_rate=1e-3), 4, 8)
    actor0 = [p.detach().clone() for p in model.actor.parameters()]
    critic0 = [p.detach().clone() for p in model.critic.parameters()]
    _filled(alg, 8, 4, labels=False)
    alg.update()
    assert all(torch.equal(a, p) for a, p in zip(actor0, model.actor.parameters()))
    assert not all(torch.equal(c, p) for c, p in zip(critic0, model.critic.parameters()))
    _filled(alg, 8, 4, labels=False)
    alg.update()
    assert not all(torch.equal(a, p) for a, p in zip(actor0, model.actor.parameters()))


def test_kickstarting_pulls_the_actor_to_the_labels_and_can_freeze_the_estimators() -> None:
    torch.manual_seed(0)
    cfg = TrainConfig()
    model = build_model(cfg)
    ppo_cfg = dataclasses.replace(
        cfg.ppo,
        kickstart_coef=1.0,
        surrogate_warmup_updates=100,
        update_normalizer=False,
        train_estimators=False,
        desired_kl=1e6,  # let the rate climb: this checks the loss's direction, not the KL rule
    )
    alg = PPO(model, ppo_cfg, num_steps=4, num_envs=16)
    frozen = {
        k: v.clone() for k, v in model.state_dict().items() if k.split(".")[0] in ("vae", "artiest", "normalizer")
    }
    dim = model.layout.dim
    obs = torch.randn(16, dim)
    target = torch.rand(16, 10) * 1.6 - 0.8

    def label_mse() -> float:
        with torch.no_grad():
            actor_in, _, _, _ = model.features(obs)
            return float(((model.actor(actor_in) - target) ** 2).mean())

    before = label_mse()
    for _ in range(15):
        for _ in range(4):
            alg.act(obs, (target, torch.ones(16)))
            alg.process_env_step(torch.zeros(16), torch.zeros(16), torch.zeros(16))
        alg.compute_returns(obs)
        out = alg.update()
    assert label_mse() < 0.5 * before
    assert out["label_mse"] == pytest.approx(label_mse(), rel=0.5)
    for k, v in model.state_dict().items():
        if k in frozen:
            assert torch.equal(v, frozen[k]), k


def test_kickstarting_without_labels_is_refused() -> None:
    cfg = TrainConfig()
    alg = PPO(build_model(cfg), dataclasses.replace(cfg.ppo, kickstart_coef=1.0), 2, 2)
    with pytest.raises(ConfigError, match="teacher's labels"):
        alg.act(torch.randn(2, alg.model.layout.dim))
    with pytest.raises(ConfigError):
        PPOConfig(kickstart_coef=-1.0)
    with pytest.raises(ConfigError, match="teacher_grasp_weight"):
        EnvConfig(teacher_grasp_weight=0.0)


def test_the_teacher_driving_the_training_env_opens_the_object() -> None:
    """The labels are the teacher's commands: fed back as the actions, they walk the robot to
    the object, grasp the handle and open it, as the teacher does on the tracker."""
    from planner.articulated import list_objects

    obj = next(o for o in list_objects("train") if o.name == "train_13_drawer_handle")
    cfg = EnvConfig(teacher_labels=True, start_center_m=1.2, start_box_m=0.2, heading_range_rad=0.2)
    env = OpeningEnv([obj], cfg, seed=3)
    env.reset()
    assert env.label.shape == (10,) and np.all(np.abs(env.label) <= 1.0)
    assert env.label[9] == -1.0  # walking up, gripper open
    modes, info = set(), {}
    for _ in range(cfg.max_steps):
        _, _, done, _, info = env.step(env.label.copy())
        assert env.teacher is not None
        modes.add(env.teacher.mode)
        if done:
            break
    assert {"walk", "reach", "pull"} <= modes
    assert info["episode"]["success"] == 1.0, info["episode"]["open_fraction"]


def test_batch_env_and_runner_pass_the_labels(tmp_path: Path, monkeypatch) -> None:
    objs = procedural_objects("train", tmp_path / "objs")[:2]
    cfg = EnvConfig(teacher_labels=True, teacher_grasp_weight=5.0)
    env = BatchEnv(objs, cfg, 3, seed=0)
    env.reset()
    labels = env.labels()
    assert labels is not None and labels[0].shape == (3, 10) and labels[1].shape == (3,)
    assert BatchEnv(objs, EnvConfig(), 1, seed=0).labels() is None

    monkeypatch.setattr("planner.runner.list_objects", lambda split: objs)
    tc = TrainConfig()
    tc = dataclasses.replace(
        tc,
        num_workers=0,
        envs_per_worker=2,
        num_steps_per_env=4,
        save_interval=1,
        env=dataclasses.replace(tc.env, teacher_labels=True),
        ppo=dataclasses.replace(tc.ppo, kickstart_coef=1.0, surrogate_warmup_updates=1),
    )
    runner = Runner(tc, tmp_path / "run")
    last = runner.learn(2, progress=False)
    assert np.isfinite(last["loss/kickstart"]) and last["loss/kickstart"] > 0
    assert runner.alg.updates == 2


def test_a_fixed_schedule_keeps_the_learning_rate() -> None:
    """The KL rule would cut the rate of a policy at a small std (its KL grows as 1/std^2); the
    fixed schedule leaves it where it is set, adaptive moves it."""
    torch.manual_seed(0)
    cfg = TrainConfig()
    for schedule, moved in (("fixed", False), ("adaptive", True)):
        model = build_model(cfg)
        with torch.no_grad():
            model.log_std.fill_(float(np.log(0.05)))
        alg = PPO(model, dataclasses.replace(cfg.ppo, schedule=schedule, learning_rate=1e-4), 4, 8)
        _filled(alg, 8, 4, labels=False)
        out = alg.update()
        assert (out["learning_rate"] != 1e-4) == moved
    with pytest.raises(ConfigError, match="schedule"):
        PPOConfig(schedule="cosine")


def test_worker_processes_send_the_labels_with_each_step(tmp_path: Path) -> None:
    from planner.vecenv import VecEnv

    objs = procedural_objects("train", tmp_path)[:1]
    env = VecEnv(objs, EnvConfig(teacher_labels=True), envs_per_worker=2, num_workers=1, seed=0)
    try:
        env.reset()
        assert env.labels is not None and env.labels[0].shape == (2, 10)
        env.step(env.labels[0].copy())
        assert env.labels is not None and env.labels[1].shape == (2,) and np.all(env.labels[1] >= 1.0)
    finally:
        env.close()
    plain = VecEnv(objs, EnvConfig(), envs_per_worker=1, num_workers=0, seed=0)
    plain.reset()
    assert plain.labels is None
