"""The learned low level: distilled by DAgger, swappable by name."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from controllers.distill import DistillConfig, distill
from controllers.learned import (
    EE_ERROR_IN_OBS,
    GAIT_OBS_DIM,
    LOWLEVEL_OBS_DIM,
    SWING_OBS_DIM,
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
    assert np.allclose(obs[EE_ERROR_IN_OBS] + obs[49:52], Command.default().ee_pos_m)  # target - EE, after the EE
    clocked = ObservationBuilder(gait_clock=True)
    obs = clocked(world.robot_state(), Command.default())
    assert obs.shape == (LOWLEVEL_OBS_DIM + GAIT_OBS_DIM,) == (clocked.dim,) and np.all(np.isfinite(obs))
    # Standing: the clock is stopped, every leg in stance, all four feet touching, feet below the base.
    gait = obs[LOWLEVEL_OBS_DIM:]
    assert gait[0] == 0.0 and np.all(gait[3:7] == 1.0) and np.all(gait[7:11] == 0.0) and np.all(gait[11:15] == 1.0)
    assert np.all(gait[15:].reshape(4, 3)[:, 2] < -0.2)
    with pytest.raises(ValueError, match="obs_dim"):
        LearnedLowLevelConfig(obs_dim=LOWLEVEL_OBS_DIM, gait_clock=True)  # the clock's inputs missing
    assert LearnedLowLevelConfig.with_inputs(True, True).obs_dim == LOWLEVEL_OBS_DIM + GAIT_OBS_DIM + SWING_OBS_DIM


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


@pytest.mark.parametrize("clock", [False, True])
def test_dagger_student_of_a_standing_expert_stands(tmp_path: Path, clock: bool) -> None:
    """Distil the joint-PD stance (fast expert) and run the student alone, with and without the
    gait clock in its observation."""
    cfg = replace(
        DistillConfig(),
        expert="pd",
        iterations=3,
        episodes_per_iteration=2,
        episode_s=2.0,
        epochs=25,
        net=LearnedLowLevelConfig.with_inputs(gait_clock=clock),
    )
    out = tmp_path / "student.pt"
    result = distill(cfg, out, progress=False)
    assert out.is_file() and out.with_suffix(".json").is_file()
    assert result.student_falls == 0
    low = make_low_level("learned", checkpoint=out)
    assert isinstance(low, LearnedLowLevel) and isinstance(low, LowLevelController)
    assert low.config.gait_clock == clock and low.obs.dim == cfg.net.obs_dim
    world = World()
    q0 = standing_configuration()
    world.set_q_pinocchio(q0)
    low.reset(world.robot_state())
    for k in range(1000):
        world.apply_joint_command(low.step(world.robot_state(seq=k), Command.default()))
        world.step()
    assert abs(world.base_height_m() - q0[2]) < 0.05


def test_the_low_level_bench_drives_a_low_level_alone_and_refuses_a_checkpoint_for_the_qp() -> None:
    import json
    import subprocess
    import sys

    def bench(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "openheart.cli", "bench", "low-level", *args, "--json"],
            capture_output=True,
            text=True,
            timeout=300,
        )

    r = bench("--low-level", "pd", "--walk", "--episodes", "2", "--episode-s", "3")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["low_level"] == "pd" and out["episodes"] == 2 and out["walk"] is True
    assert out["falls"] == 0  # the stance PD stands, whatever it is told
    # It does not walk: where a segment asked to, the error is the command itself.
    assert out["walking_segments"] == 0 or out["vel_err_mps"] > 0.05
    assert out["step_ms_median"] > 0 and out["ee_err_m"] > 0
    r = bench("--low-level", "qp", "--checkpoint", "x.pt", "--episodes", "1")
    assert r.returncode == 2 and "--checkpoint" in r.stderr


def test_the_swing_targets_are_the_qps_swing_references() -> None:
    """With ``swing_targets`` the student sees, per swinging leg, the very foot target the
    whole-body QP's swing task tracks at that step (the QP's own task, read back)."""
    from controllers.wbc import WholeBodyQP

    world = World()
    world.set_q_pinocchio(standing_configuration())
    qp = WholeBodyQP()
    qp.reset(world.robot_state())
    builder = ObservationBuilder(gait_clock=True, control_dt_s=qp.control_dt_s, swing_targets=True)
    walk = replace(Command.default(), base_vel=np.array([0.25, 0.05, 0.3]))
    compared = 0
    for k in range(500):
        cmd = walk if k >= 100 else Command.default()
        state = world.robot_state(seq=k)
        obs = builder(state, cmd)
        world.apply_joint_command(qp.step(state, cmd))
        assert obs.shape == (builder.dim,) == (LOWLEVEL_OBS_DIM + GAIT_OBS_DIM + SWING_OBS_DIM,)
        errors = obs[-SWING_OBS_DIM:].reshape(4, 3)
        rot_wh, _ = state.T_world_heading()
        for leg in range(4):
            if qp.last_info.stance[leg]:
                continue
            foot = builder.data.oMf[builder.foot_frames[leg]].translation
            target = foot + rot_wh @ errors[leg]
            assert np.allclose(target, qp._foot_tasks[leg].target_world, atol=1e-9)
            compared += 1
        world.step(round(qp.control_dt_s / world.dt_s))
    assert compared > 200
    with pytest.raises(ValueError, match="needs gait_clock"):
        ObservationBuilder(swing_targets=True)
