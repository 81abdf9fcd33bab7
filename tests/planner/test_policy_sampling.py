"""A stochastic learned planner (``openheart eval --stochastic``) samples reproducibly per episode seed."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from controllers.ideal import IdealTracker
from openheart.contracts import ObjectPerception
from planner.articulated import procedural_objects
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner


def _actions(planner: LearnedPlanner, tr: IdealTracker, perc_of, seed: int, steps: int = 5) -> np.ndarray:
    s = tr.robot_state()
    perc = perc_of(s)
    planner.reset(s, perc, seed=seed)
    return np.stack([planner.decide(planner.observation(s, perc)) for _ in range(steps)])


def test_sampled_actions_repeat_per_seed_and_spread_around_the_mean(tmp_path: Path) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    tr = IdealTracker(obj.xml_path)
    tr.reset(np.array([-1.5, 0.3]), 0.4, np.random.default_rng(0))

    def perc_of(s):
        return ObjectPerception(obj.handle_corners_world, obj.panel_corners_world, s.base_pos_world, s.base_quat_xyzw)

    mean = _actions(LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT), tr, perc_of, seed=3, steps=1)[0]
    stoch = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT, deterministic=False)
    a = _actions(stoch, tr, perc_of, seed=3)
    b = _actions(stoch, tr, perc_of, seed=3)
    c = _actions(stoch, tr, perc_of, seed=4)
    assert np.array_equal(a, b)  # same episode seed, same draws
    assert not np.allclose(a, c)  # another seed, other draws
    std = stoch.model.log_std.exp().detach().numpy()
    # The first action of the episode is the mean plus std-scaled noise: within 5 std, not on it.
    dev = np.abs(a[0] - mean) / std
    assert np.all(dev < 5.0) and np.any(dev > 0.05)
