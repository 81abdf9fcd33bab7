"""The EE-residual actor: its EE outputs are offsets from the EE position it reads in its input."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from controllers.ideal import IdealTracker
from openheart.contracts import DEFAULT_EE_POS_M, ObjectPerception
from planner.articulated import list_objects
from planner.networks import EEResidualActor, ModelConfig, PlannerModel
from planner.observations import EE_POS_SCALE_M, PROPRIO_GROUPS, action_to_command
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner


def _planner_at_a_state(residual: bool) -> tuple[LearnedPlanner, np.ndarray]:
    """The committed planner (made residual with the same weights, if asked) and one real
    observation of the robot on the tracker."""
    import dataclasses

    p = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    if residual:
        cfg = dataclasses.replace(p.cfg, model=dataclasses.replace(p.cfg.model, ee_residual=True))
        model = PlannerModel(cfg.model, p.model.layout)
        model.load_state_dict(p.model.state_dict())  # the same keys: the offset has no weights
        p = LearnedPlanner(model, cfg)
    obj = list_objects("train")[0]
    tr = IdealTracker(obj.xml_path)
    tr.reset(np.array([-1.0, 0.3]), 0.2, np.random.default_rng(0))
    s = tr.robot_state()
    perc = ObjectPerception(obj.handle_corners_world, obj.panel_corners_world, s.base_pos_world, s.base_quat_xyzw)
    p.reset(s, perc, seed=0)
    return p, p.observation(s, perc)


def test_the_offset_is_the_measured_ee_in_action_units() -> None:
    p, obs = _planner_at_a_state(residual=True)
    assert isinstance(p.model.actor, EEResidualActor)
    with torch.no_grad():
        actor_in, _, _, _ = p.model.features(torch.from_numpy(obs)[None])
        offset = p.model.actor.ee_offset(actor_in)[0].numpy()
    raw_ee = obs[p.model.sl["proprio"]][PROPRIO_GROUPS["ee_pos"]]  # measured, heading frame
    assert np.allclose(offset, (raw_ee - np.asarray(DEFAULT_EE_POS_M)) / EE_POS_SCALE_M, atol=1e-5)
    # An all-zero network output is then a command to hold the EE where it is.
    with torch.no_grad():
        for layer in p.model.actor:
            if isinstance(layer, torch.nn.Linear):
                layer.weight.zero_()
                layer.bias.zero_()
        action = p.model.actor(actor_in)[0].numpy()
    assert np.allclose(action_to_command(action).ee_pos_m, raw_ee, atol=1e-5)


def test_residual_and_absolute_actors_share_weights_and_differ_by_the_offset_only() -> None:
    p_abs, obs = _planner_at_a_state(residual=False)
    p_res, _ = _planner_at_a_state(residual=True)
    a_abs = p_abs.decide(obs)
    a_res = p_res.decide(obs)
    assert np.allclose(a_abs[3:], a_res[3:], atol=1e-6)
    with torch.no_grad():
        actor_in, _, _, _ = p_res.model.features(torch.from_numpy(obs)[None])
        off = p_res.model.actor.ee_offset(actor_in)[0].numpy()
    assert np.allclose(a_res[:3], a_abs[:3] + off, atol=1e-5)
    assert set(p_abs.model.state_dict()) == set(p_res.model.state_dict())


def test_a_residual_ensemble_is_refused() -> None:
    layout = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model.layout
    with pytest.raises(ValueError, match="single actor"):
        PlannerModel(ModelConfig(ee_residual=True, actor_members=2), layout)
