"""History taps of the actor (``ModelConfig.actor_history_lags``, ``planner.imitation --actor-history-lags``)."""

from __future__ import annotations

from dataclasses import replace
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.errors import ConfigError
from planner.config import load_config
from planner.imitation import save_student, with_history_lags
from planner.networks import PlannerModel, with_history_taps
from planner.observations import HISTORY_LEN, PROPRIO_DIM, PROPRIO_GROUPS
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner


def _obs(model: PlannerModel, n: int = 6, seed: int = 0) -> torch.Tensor:
    return torch.randn(n, model.layout.dim, generator=torch.Generator().manual_seed(seed))


def test_taps_are_the_change_of_the_normalised_proprioception_over_each_lag() -> None:
    base = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    model = with_history_taps(base, (1, 7))
    obs = _obs(model)
    actor_in, _, _, g = model.features(obs)
    hist = g["history"].reshape(-1, HISTORY_LEN, PROPRIO_DIM)
    tail = actor_in[:, model.actor_base_dim :]
    assert tail.shape == (6, 2 * PROPRIO_DIM)
    assert torch.allclose(tail[:, :PROPRIO_DIM], hist[:, -1] - hist[:, -2])
    assert torch.allclose(tail[:, PROPRIO_DIM:], hist[:, -1] - hist[:, -8])
    # Without taps the actor's input is what it was, and it is the head of the tapped one.
    base_in, _, _, _ = base.features(obs)
    assert base.actor_dim == model.actor_base_dim == base_in.shape[1]
    assert torch.equal(actor_in[:, : model.actor_base_dim], base_in)


def test_the_history_of_an_observation_ends_with_its_proprioception() -> None:
    """So each tap is measured from this step's proprioception."""
    from planner.articulated import list_objects
    from planner.env import OpeningEnv

    lp = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    env = OpeningEnv(list_objects("train")[:1], lp.cfg.env, seed=0)
    env.reset(0)
    action = np.zeros(10)
    action[6] = 1.0  # walk, so the proprioception changes from step to step
    for _ in range(3):
        raw, *_ = env.step(action)
    obs = torch.from_numpy(raw)[None]
    sl = lp.model.layout.slices()
    hist = obs[:, sl["history"]].reshape(-1, HISTORY_LEN, PROPRIO_DIM)
    assert torch.equal(hist[:, -1], obs[:, sl["proprio"]])
    assert not torch.equal(hist[:, -2], hist[:, -1])


def test_the_widened_model_acts_as_the_one_it_came_from_until_refitted() -> None:
    base = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    model = with_history_taps(base, (5, 12, 24))
    assert model.actor_dim == base.actor_dim + 3 * PROPRIO_DIM
    assert model.critic_dim == base.critic_dim + 3 * PROPRIO_DIM
    obs = _obs(base, 8, 1)
    a0, _, _ = base.act(obs, deterministic=True)
    a1, _, in1 = model.act(obs, deterministic=True)
    assert torch.allclose(a0, a1, atol=1e-5)
    assert bool((in1[:, base.actor_dim :].abs() > 0).any())  # the taps are there, weighted zero
    with torch.no_grad():
        _, c0, _, _ = base.features(obs)
        _, c1, _, _ = model.features(obs)
        assert torch.allclose(base.critic(c0), model.critic(c1), atol=1e-5)
    with torch.no_grad():  # once the new columns carry weight, the action changes
        model.actor[0].weight[:, base.actor_dim :] = 0.1
    a2, _, _ = model.act(obs, deterministic=True)
    assert not torch.allclose(a0, a2, atol=1e-3)


@pytest.mark.parametrize("lags", [(0,), (HISTORY_LEN,), (3, -1)])
def test_lags_outside_the_history_are_refused(lags: tuple[int, ...]) -> None:
    base = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    with pytest.raises(ValueError, match="actor_history_lags"):
        PlannerModel(replace(base.cfg, actor_history_lags=lags), base.layout)


def test_taps_are_added_once_and_not_to_an_ensemble() -> None:
    base = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    with pytest.raises(ValueError, match="already has history taps"):
        with_history_taps(with_history_taps(base, (5,)), (5,))
    ens = PlannerModel(replace(base.cfg, actor_members=2), base.layout)
    with pytest.raises(ValueError, match="ensemble"):
        with_history_taps(ens, (5,))


def test_a_student_with_taps_is_saved_and_loads_with_them(tmp_path: Path) -> None:
    student = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    cfg_json = tmp_path / "round_0" / "config.json"
    tapped = with_history_lags(student, (5, 12), cfg_json)
    assert load_config(cfg_json).model.actor_history_lags == (5, 12)
    dst = tmp_path / "round_1" / "student.pt"
    save_student(tapped.model, cfg_json, dst)
    back = LearnedPlanner.from_checkpoint(dst)
    assert back.cfg.model.actor_history_lags == (5, 12)
    assert back.model.actor_dim == student.model.actor_dim + 2 * PROPRIO_DIM
    obs = _obs(back.model, 4, 2)
    assert torch.equal(back.model.act(obs, deterministic=True)[0], tapped.model.act(obs, deterministic=True)[0])
    with pytest.raises(ConfigError, match="actor-history-lags"):
        with_history_lags(student, (0,), tmp_path / "bad" / "config.json")


def test_taps_cover_only_the_chosen_groups() -> None:
    base = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    model = with_history_taps(base, (5, 12), ("prev_action", "finger"))
    assert model.actor_dim == base.actor_dim + 2 * (10 + 1)
    obs = _obs(model, 5, 3)
    actor_in, _, _, g = model.features(obs)
    hist = g["history"].reshape(-1, HISTORY_LEN, PROPRIO_DIM)
    channels = [*range(14, 24), 42]
    assert [int(c) for c in model.tap_channels] == channels
    assert PROPRIO_GROUPS["prev_action"] == slice(14, 24) and PROPRIO_GROUPS["finger"] == slice(42, 43)
    want = torch.cat([hist[:, -1, channels] - hist[:, -6, channels], hist[:, -1, channels] - hist[:, -13, channels]], 1)
    assert torch.allclose(actor_in[:, base.actor_dim :], want)
    a0, _, _ = base.act(obs, deterministic=True)
    assert torch.allclose(model.act(obs, deterministic=True)[0], a0, atol=1e-5)
    for bad in (("finger", "knee"), ()):
        with pytest.raises(ValueError, match="actor_history_groups"):
            with_history_taps(base, (5,), bad)


def test_the_proprioception_groups_tile_it_in_order() -> None:
    ends = [(sl.start, sl.stop) for sl in PROPRIO_GROUPS.values()]
    assert ends[0][0] == 0 and ends[-1][1] == PROPRIO_DIM
    assert all(a[1] == b[0] for a, b in pairwise(ends))


def test_history_groups_without_lags_are_refused(tmp_path: Path) -> None:
    from planner.imitation import Round, run

    with pytest.raises(ConfigError, match="needs --actor-history-lags"):
        run(Path(DEFAULT_CHECKPOINT), tmp_path / "run", [Round("ideal", 0.5, 1)], history_groups=("finger",))
    assert not (tmp_path / "run").exists()


def test_zeroed_taps_no_longer_move_the_action(tmp_path: Path) -> None:
    from planner.ablate_taps import ablate

    base = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    cfg_json = tmp_path / "run" / "round_0" / "config.json"
    tapped = with_history_lags(base, (5, 12), cfg_json, ("finger", "base_lin_vel"))
    with torch.no_grad():
        tapped.model.actor[0].weight[:, base.model.actor_dim :] = 0.2
    src = tmp_path / "run" / "round_1" / "student.pt"
    save_student(tapped.model, cfg_json, src)
    dst = tmp_path / "ablated" / "student.pt"
    assert ablate(src, dst, ("base_lin_vel",)) == 2 * 3
    out = LearnedPlanner.from_checkpoint(dst).model
    w = out.actor[0].weight[:, base.model.actor_dim :]
    # Tap columns per lag: finger (1), then base_lin_vel (3), in the model's group order.
    assert torch.all(w[:, [1, 2, 3, 5, 6, 7]] == 0) and torch.all(w[:, [0, 4]] == 0.2)
    with pytest.raises(ConfigError, match="not among the model's tapped groups"):
        ablate(src, tmp_path / "x" / "student.pt", ("ee_pos",))
    with pytest.raises(ConfigError, match="no history taps"):
        ablate(Path(DEFAULT_CHECKPOINT), tmp_path / "y" / "student.pt", ("finger",))
    with pytest.raises(ConfigError, match="overwrite"):
        ablate(src, src, ("finger",))
