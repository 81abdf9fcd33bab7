"""The learned low level: distilled by DAgger, swappable by name."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from controllers.distill import DistillConfig, distill
from controllers.learned import (
    GAIT_OBS_DIM,
    LOWLEVEL_OBS_DIM,
    LearnedLowLevel,
    LearnedLowLevelConfig,
    ObservationBuilder,
)
from openheart.contracts import Command, LowLevelController
from openheart.errors import CheckpointError
from openheart.lowlevel import make_low_level
from openheart.world import World
from robots.loaders import standing_configuration


def test_observation_has_the_documented_size() -> None:
    world = World()
    world.set_q_pinocchio(standing_configuration())
    obs = ObservationBuilder()(world.robot_state(), Command.default())
    assert obs.shape == (LOWLEVEL_OBS_DIM,) and np.all(np.isfinite(obs))
    clocked = ObservationBuilder(gait_clock=True)
    obs = clocked(world.robot_state(), Command.default())
    assert obs.shape == (LOWLEVEL_OBS_DIM + GAIT_OBS_DIM,) == (clocked.dim,) and np.all(np.isfinite(obs))
    # Standing: the clock is stopped, every leg in stance, all four feet touching, feet below the base.
    gait = obs[LOWLEVEL_OBS_DIM:]
    assert gait[0] == 0.0 and np.all(gait[3:7] == 1.0) and np.all(gait[7:11] == 0.0) and np.all(gait[11:15] == 1.0)
    assert np.all(gait[15:].reshape(4, 3)[:, 2] < -0.2)
    with pytest.raises(ValueError, match="obs_dim"):
        LearnedLowLevelConfig(obs_dim=LOWLEVEL_OBS_DIM)  # the clock's inputs missing


def test_the_students_clock_is_the_experts() -> None:
    """The clock the learned low level observes runs as the whole-body QP's trot: it starts,
    swings the same legs and stops with the same commands."""
    from controllers.wbc import WholeBodyQP

    world = World()
    world.set_q_pinocchio(standing_configuration())
    qp = WholeBodyQP()
    qp.reset(world.robot_state())
    builder = ObservationBuilder(gait_clock=True, control_dt_s=qp.control_dt_s)
    walk = replace(Command.default(), base_vel=np.array([0.2, 0.0, 0.0]))
    walked = swung = 0
    for k in range(600):  # 0.4 s standing, 0.6 s trotting, 0.2 s asked to stop
        cmd = walk if 200 <= k < 500 else Command.default()
        state = world.robot_state(seq=k)
        obs = builder(state, cmd)
        world.apply_joint_command(qp.step(state, cmd))
        world.step(round(qp.control_dt_s / world.dt_s))
        assert bool(obs[LOWLEVEL_OBS_DIM]) == qp.last_info.walking
        scheduled = obs[LOWLEVEL_OBS_DIM + 3 : LOWLEVEL_OBS_DIM + 7] == 1.0
        # A leg the QP holds in stance is scheduled in stance (or touched down early, near its swing's end).
        early = obs[LOWLEVEL_OBS_DIM + 7 : LOWLEVEL_OBS_DIM + 11] > 0.7
        assert np.all(scheduled | ~qp.last_info.stance | early)
        assert not np.any(scheduled & ~qp.last_info.stance)  # and a scheduled stance is the QP's
        walked += qp.last_info.walking
        swung += int(not scheduled.all())
    assert walked > 200 and swung > 100


def test_missing_checkpoint_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="not found"):
        LearnedLowLevel(checkpoint=tmp_path / "none.pt")


def test_bad_checkpoint_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError):
        LearnedLowLevel(checkpoint=bad)


def test_dagger_student_of_a_standing_expert_stands(tmp_path: Path) -> None:
    """Distil the joint-PD stance (fast expert) and run the student alone."""
    cfg = replace(DistillConfig(), expert="pd", iterations=3, episodes_per_iteration=2, episode_s=2.0, epochs=25)
    out = tmp_path / "student.pt"
    result = distill(cfg, out, progress=False)
    assert out.is_file() and out.with_suffix(".json").is_file()
    assert result.student_falls == 0
    low = make_low_level("learned", checkpoint=out)
    assert isinstance(low, LowLevelController)
    world = World()
    q0 = standing_configuration()
    world.set_q_pinocchio(q0)
    low.reset(world.robot_state())
    for k in range(1000):
        world.apply_joint_command(low.step(world.robot_state(seq=k), Command.default()))
        world.step()
    assert abs(world.base_height_m() - q0[2]) < 0.05
