"""OracleAlphaPlanner (``openheart eval --oracle-alpha``): the actor sees the ground-truth alpha."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.evaluation import run_episode
from openheart.rotations import quat_to_matrix
from planner.articulated import procedural_objects
from planner.policy import DEFAULT_CHECKPOINT, ORACLE_STUDENT_CHECKPOINT, LearnedPlanner, OracleAlphaPlanner


def test_only_the_alpha_slice_of_the_actor_input_is_replaced() -> None:
    model = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    obs = torch.zeros(2, model.layout.dim)
    alpha = torch.tensor([[0.0, 0.0, -1.0], [0.6, 0.8, 0.0]])
    a0, art0, in0 = model.act(obs, deterministic=True)
    a1, art1, in1 = model.act(obs, deterministic=True, alpha=alpha)
    s = model.alpha_in_actor
    assert torch.equal(in0[:, s], art0.alpha_mix)  # the slice is where alpha_mix goes
    assert torch.equal(in1[:, s], alpha)
    keep = torch.ones(in0.shape[-1], dtype=torch.bool)
    keep[s] = False
    assert torch.equal(in0[:, keep], in1[:, keep])
    assert torch.equal(art0.alpha_mix, art1.alpha_mix)  # ArtIEst's own estimate is still reported
    assert not torch.allclose(a0, a1)


def test_the_oracle_feeds_the_true_alpha_in_the_base_frame(tmp_path: Path, on_send: Callable[..., None]) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    planner = OracleAlphaPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    seen: list[tuple[np.ndarray, np.ndarray]] = []

    def record(state):  # type: ignore[no-untyped-def]
        rot = quat_to_matrix(state.base_quat_xyzw)
        # the object stays closed in 0.1 s: the true alpha is its closed-pose one
        seen.append((planner.last_actor_in[planner.model.alpha_in_actor], rot.T @ obj.alpha_world))

    on_send(planner, record)
    run_episode(obj, planner, "ideal", seed=0, episode_s=0.1)
    assert len(seen) == 5
    for fed, truth in seen:
        np.testing.assert_allclose(fed, truth, atol=1e-5)
    fresh = OracleAlphaPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    state, perception = _state_and_perception(obj)
    fresh.reset(state, perception, seed=0)
    with pytest.raises(RuntimeError, match="see_privileged"):  # never used outside the simulator
        fresh.act(state, perception)


def _state_and_perception(obj):  # type: ignore[no-untyped-def]
    from controllers.ideal import IdealTracker
    from openheart.contracts import ObjectPerception

    tr = IdealTracker(obj.xml_path)
    tr.reset(np.array([-1.5, 0.3]), 0.4, np.random.default_rng(0))
    s = tr.robot_state()
    return s, ObjectPerception(obj.handle_corners_world, obj.panel_corners_world, s.base_pos_world, s.base_quat_xyzw)


def test_the_eval_cli_refuses_the_oracle_for_fixed_planners() -> None:
    from openheart.cli import main

    with pytest.raises(SystemExit, match="--alpha-track apply to --planner learned only"):
        main(["eval", "--planner", "teacher", "--oracle-alpha", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="needs --oracle-alpha"):
        main(["eval", "--oracle-alpha-error-deg", "10", "--objects", "1", "--episodes", "1"])


def test_a_dagger_student_with_the_oracle_records_the_true_alpha(tmp_path: Path, on_send: Callable[..., None]) -> None:
    """``planner.imitation --oracle-alpha``: the student that acts (beta 0), and the samples it
    leaves, see the true alpha (base frame) in the alpha slot."""
    from planner.imitation import DaggerPlanner

    obj = procedural_objects("test", tmp_path)[0]
    p = DaggerPlanner(OracleAlphaPlanner.from_checkpoint(DEFAULT_CHECKPOINT), beta=0.0, teacher="feedback")
    truths: list[np.ndarray] = []
    # the object stays closed in 0.2 s: the true alpha is its closed-pose one
    on_send(p.student, lambda state: truths.append(quat_to_matrix(state.base_quat_xyzw).T @ obj.alpha_world))
    run_episode(obj, p, "ideal", seed=0, episode_s=0.2)
    assert not p.expert_drives
    x = np.stack(p.inputs)
    assert len(x) == len(truths) == 10
    np.testing.assert_allclose(x[:, p.student.model.alpha_in_actor], np.stack(truths), atol=1e-5)
    state, _ = _state_and_perception(obj)
    assert LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).actor_alpha(state) is None


def test_the_committed_oracle_student_acts_with_the_true_alpha(tmp_path: Path) -> None:
    """``planner/checkpoints/oracle_alpha/`` (docs/planner.md, "Stage 23") loads and runs."""
    ckpt = ORACLE_STUDENT_CHECKPOINT
    obj = procedural_objects("test", tmp_path)[0]
    res = run_episode(obj, OracleAlphaPlanner.from_checkpoint(ckpt), "ideal", seed=0, episode_s=0.2)
    assert not res.fell


def test_the_oracle_can_turn_the_true_alpha_by_a_set_angle(tmp_path: Path) -> None:
    """``--oracle-alpha-error-deg``: the actor's alpha keeps its length and lies the set angle off
    the true one, about an axis fixed per episode."""
    from planner.teacher import Privileged

    obj = procedural_objects("test", tmp_path)[0]
    state, perception = _state_and_perception(obj)
    p = OracleAlphaPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    p.alpha_error_rad = 0.35
    truth = np.array([0.3, -0.4, 0.1])
    priv = Privileged(np.zeros(3), np.eye(3), np.array([1.0, 0.0, 0.0]), False, truth)
    turned = []
    for seed in (0, 0, 1):
        p.reset(state, perception, seed=seed)
        p.see_privileged(priv)
        turned.append(quat_to_matrix(state.base_quat_xyzw) @ p.actor_alpha(state))
    for a in turned:
        assert np.linalg.norm(a) == pytest.approx(np.linalg.norm(truth))
        cos = a @ truth / np.linalg.norm(truth) ** 2
        assert np.arccos(np.clip(cos, -1, 1)) == pytest.approx(0.35, abs=1e-6)
    np.testing.assert_allclose(turned[0], turned[1])  # the same episode seed, the same error
    assert not np.allclose(turned[0], turned[2])


def test_the_oracle_draws_a_half_normal_error_per_episode(tmp_path: Path) -> None:
    """``alpha_error_scale_rad`` (``planner.imitation --oracle-alpha-noise-deg``): each episode's
    alpha lies an angle off the truth that is fixed within the episode and drawn half-normal
    across episodes (mean 0.8 x scale)."""
    from planner.teacher import Privileged

    obj = procedural_objects("test", tmp_path)[0]
    state, perception = _state_and_perception(obj)
    p = OracleAlphaPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    p.alpha_error_scale_rad = 0.3
    truth = np.array([0.0, 0.0, -0.5])
    priv = Privileged(np.zeros(3), np.eye(3), np.array([1.0, 0.0, 0.0]), False, truth)
    angles = []
    for seed in range(200):
        p.reset(state, perception, seed=seed)
        p.see_privileged(priv)
        a = quat_to_matrix(state.base_quat_xyzw) @ p.actor_alpha(state)
        b = quat_to_matrix(state.base_quat_xyzw) @ p.actor_alpha(state)
        np.testing.assert_allclose(a, b)  # steady within the episode
        angles.append(np.arccos(np.clip(a @ truth / (truth @ truth), -1.0, 1.0)))
    assert min(angles) < 0.05 < 0.6 < max(angles)
    assert np.mean(angles) == pytest.approx(0.3 * np.sqrt(2 / np.pi), rel=0.15)


def test_imitation_refuses_oracle_noise_without_the_oracle(tmp_path: Path) -> None:
    from openheart.errors import ConfigError
    from planner.imitation import Round, run

    with pytest.raises(ConfigError, match="oracle-alpha-noise-deg"):
        run(DEFAULT_CHECKPOINT, tmp_path, [Round("ideal", 0.5, 1)], oracle_alpha_noise_deg=10.0)
