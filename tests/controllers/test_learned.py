"""The learned low level: distilled by DAgger, swappable by name."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from controllers.distill import DistillConfig, distill
from controllers.learned import LOWLEVEL_OBS_DIM, LearnedLowLevel, ObservationBuilder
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
