"""The learned planner sends its base-velocity command inside the envelope it was trained in."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from controllers.ideal import IdealTracker
from openheart.contracts import ObjectPerception
from planner.articulated import procedural_objects
from planner.policy import DEFAULT_CHECKPOINT, BaseVelocityEnvelope, LearnedPlanner


def test_envelope_clips_then_slews_by_hand() -> None:
    env = BaseVelocityEnvelope(
        np.array([-0.3, -0.3, -0.8]), np.array([0.6, 0.3, 0.8]), np.array([3.0, 3.0, 6.0]), dt_s=0.02
    )
    # From rest, a bang-bang command moves 0.06 m/s (0.12 rad/s) per 20 ms step at most.
    assert np.allclose(env(np.array([1.0, -1.0, 1.0])), [0.06, -0.06, 0.12])
    for _ in range(20):
        v = env(np.array([1.0, -1.0, 1.0]))
    assert np.allclose(v, [0.6, -0.3, 0.8])  # held at the clip
    # A flip of vy from -0.3 to +0.3 takes 10 steps, not one.
    ys = [env(np.array([0.6, 0.3, 0.8]))[1] for _ in range(10)]
    assert ys[0] == pytest.approx(-0.24) and ys[-1] == pytest.approx(0.3)
    env.reset()
    assert np.allclose(env(np.zeros(3)), 0.0)


def test_learned_planner_commands_stay_in_the_envelope(tmp_path: Path) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    tr = IdealTracker(obj.xml_path)
    tr.reset(np.array([-1.5, 0.3]), 0.4, np.random.default_rng(0))
    ideal = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).cfg.env.ideal
    step = np.array(ideal.base_acc_limit) * LearnedPlanner.control_dt_s
    for shaped in (True, False):
        planner = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT, envelope=shaped)
        s = tr.robot_state()
        perc = ObjectPerception(obj.handle_corners_world, obj.panel_corners_world, s.base_pos_world, s.base_quat_xyzw)
        planner.reset(s, perc, seed=0)
        prev, jumps = np.zeros(3), []
        for _ in range(40):
            v = planner.act(s, perc).base_vel
            jumps.append(np.abs(v - prev))
            prev = v
            if shaped:
                assert np.all(v >= np.array(ideal.base_vel_min) - 1e-9) and np.all(
                    v <= np.array(ideal.base_vel_limit) + 1e-9
                )
        biggest = np.max(jumps, axis=0)
        if shaped:
            assert np.all(biggest <= step + 1e-9)
        else:
            assert np.any(biggest > step)  # the raw policy steps its command (this checkpoint is bang-bang)
