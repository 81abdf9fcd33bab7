"""Distil an expert low level (the whole-body QP) into ``LearnedLowLevel`` with DAgger.

Each iteration rolls out episodes in the full MuJoCo world with random
piecewise-constant commands. At every control step the expert labels the
visited state with its motor torques; the executed torques come from the expert
with probability ``beta_i`` (decaying over iterations) and from the student
otherwise, so the data set covers the states the student itself reaches. The
student is then refit on everything gathered so far.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from controllers.learned import (
    EE_ERROR_IN_OBS,
    RESIDUAL_RANGE,
    LearnedLowLevelConfig,
    ObservationBuilder,
    TorquePolicy,
    save_policy,
)
from openheart.contracts import DEFAULT_EE_POS_M, Command, JointCommand, LowLevelController, RobotState
from openheart.standing import JointPD, standing_targets
from openheart.world import ACTUATED_IN_JOINTS, World
from robots import spec
from robots.loaders import standing_configuration

_PD = JointPD.default()
_PD_TARGET = standing_targets()

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DistillConfig:
    """DAgger settings. Times in [s]; ``beta0`` is the expert's share in iteration 0."""

    expert: str = "qp"
    iterations: int = 8
    episodes_per_iteration: int = 4
    episode_s: float = 6.0
    beta0: float = 1.0
    beta_decay: float = 0.75
    epochs: int = 40
    batch_size: int = 2048
    lr: float = 1e-3
    seed: int = 0
    walk: bool = False  # random base velocities too (needs an expert that trots)
    stand_share: float = 0.25  # with walk: the share of command segments that stand still
    ee_box_m: tuple[tuple[float, float], ...] = ((0.35, 0.6), (-0.2, 0.2), (0.1, 0.4))
    net: LearnedLowLevelConfig = field(default_factory=LearnedLowLevelConfig)


@dataclass(frozen=True)
class DistillResult:
    samples: int
    wall_s: float
    student_falls: int
    student_episodes: int
    student_ee_err_m: float
    train_mse: float
    #: With walk: over the student's evaluation episodes, the mean of |segment-mean base velocity
    #: - command| (vx, vy [m/s]) over the command segments it walked >= 1 s of (from 1 s after
    #: the change; the trot's sway averages out), and yaw rate [rad/s]; ``None`` without walk.
    student_vel_err_mps: float | None = None
    student_yaw_err_radps: float | None = None
    student_segments: int = 0


class CommandSampler:
    """Random piecewise-constant commands (a change every 1–3 s)."""

    def __init__(self, cfg: DistillConfig, rng: np.random.Generator) -> None:
        self.cfg, self.rng = cfg, rng
        self.next_change_s = 0.0
        self.current = Command.default()

    def __call__(self, t_s: float) -> Command:
        if t_s >= self.next_change_s:
            lo, hi = np.array(self.cfg.ee_box_m).T
            ee = self.rng.uniform(lo, hi) if t_s > 0 else np.array(DEFAULT_EE_POS_M)
            vel = np.zeros(3)
            if self.cfg.walk and t_s > 0 and self.rng.random() >= self.cfg.stand_share:
                vel = self.rng.uniform([-0.3, -0.3, -0.8], [0.6, 0.3, 0.8])
            self.current = Command(
                ee_pos_m=ee,
                ee_quat_xyzw=np.array([0.0, 0.0, 0.0, 1.0]),
                base_vel=vel,
                gripper_close=bool(self.rng.random() < 0.5),
            )
            self.next_change_s = t_s + self.rng.uniform(1.0, 3.0)
        return self.current


def _fallen(world: World) -> bool:
    up = world.data.xmat[world.idx.base_body].reshape(3, 3)[2, 2]
    return world.base_height_m() < 0.18 or up < 0.6


def _pd_torques(world: World) -> np.ndarray:
    """The student's fixed joint PD to the nominal stance, actuator order [N m]."""
    return _PD.torques(world, _PD_TARGET)


def _residual_label(jc: JointCommand, world: World, limits: np.ndarray) -> np.ndarray:
    """The expert's applied torques as a normalised residual over the student's PD."""
    q = world.data.qpos[world.idx.joint_qpos][ACTUATED_IN_JOINTS]
    qd = world.data.qvel[world.idx.joint_dof][ACTUATED_IN_JOINTS]
    tau = np.clip(jc.torques(q, qd), -limits, limits)
    bound = 0.995 * RESIDUAL_RANGE
    return np.clip((tau - _pd_torques(world)) / limits, -bound, bound)


class SegmentVelocity:
    """Per command segment that lasts past its first second: (command, the mean measured
    (vx, vy [m/s] base frame, yaw rate [rad/s]) from 1 s after the change on), so the trot's sway
    averages out."""

    SETTLE_S = 1.0

    def __init__(self) -> None:
        self.segments: list[tuple[np.ndarray, np.ndarray]] = []
        self._cmd: np.ndarray | None = None
        self._start = 0.0
        self._v: list[np.ndarray] = []

    def add(self, state: RobotState, base_vel: np.ndarray) -> None:
        if self._cmd is None or not np.array_equal(base_vel, self._cmd):
            self.close()
            self._cmd, self._start, self._v = base_vel.copy(), state.stamp_s, []
        elif state.stamp_s - self._start >= self.SETTLE_S:
            self._v.append(np.array([state.v[0], state.v[1], state.v[5]]))

    def close(self) -> None:
        """End the current segment (at a change, or the episode's end)."""
        if self._cmd is not None and self._v:
            self.segments.append((self._cmd, np.mean(self._v, axis=0)))
        self._cmd, self._v = None, []

    @staticmethod
    def errors(segments: list[tuple[np.ndarray, np.ndarray]]) -> tuple[float | None, float | None, int]:
        """(mean |v - v_cmd| over (vx, vy) [m/s], mean |yaw rate error| [rad/s], segments) of the
        segments that walk (a non-zero command)."""
        walked = [(c, v) for c, v in segments if np.any(c != 0.0)]
        if not walked:
            return None, None, 0
        return (
            float(np.mean([np.linalg.norm(v[:2] - c[:2]) for c, v in walked])),
            float(np.mean([abs(v[2] - c[2]) for c, v in walked])),
            len(walked),
        )


def rollout(
    world: World,
    expert: LowLevelController,
    student: Callable[[np.ndarray], np.ndarray] | None,
    beta: float,
    seconds: float,
    rng: np.random.Generator,
    cfg: DistillConfig,
    builder: ObservationBuilder,
) -> tuple[np.ndarray, np.ndarray, bool, float, list[tuple[np.ndarray, np.ndarray]]]:
    """One episode. Returns (observations, expert labels, fell, mean EE error [m], and the
    :class:`SegmentVelocity` segments of an episode that did not fall)."""
    limits = np.array([j.effort_limit for j in spec.ACTUATED_JOINTS])
    world.set_q_pinocchio(standing_configuration())
    state = world.robot_state()
    expert.reset(state)
    builder.reset()
    sampler = CommandSampler(cfg, rng)
    decim = max(1, round(expert.control_dt_s / world.dt_s))
    obs_l, lab_l, ee_err = [], [], []
    speed = SegmentVelocity()
    fell = False
    for k in range(int(seconds / expert.control_dt_s)):
        state = world.robot_state(seq=k)
        cmd = sampler(state.stamp_s)
        speed.add(state, cmd.base_vel)
        label = _residual_label(expert.step(state, cmd), world, limits)
        obs = builder(state, cmd)
        obs_l.append(obs)
        lab_l.append(label)
        ee_err.append(float(np.linalg.norm(obs[EE_ERROR_IN_OBS])))
        use_expert = student is None or rng.random() < beta
        act = label if use_expert else student(obs)  # type: ignore[misc]
        world.apply_torques(act * limits + _pd_torques(world))
        world.step(decim)
        if _fallen(world):
            fell = True
            break
    speed.close()
    segments = [] if fell else speed.segments
    return np.array(obs_l), np.array(lab_l), fell, float(np.mean(ee_err[len(ee_err) // 3 :])), segments


def drive(
    low: LowLevelController, world: World, seconds: float, rng: np.random.Generator, cfg: DistillConfig
) -> dict[str, Any]:
    """One episode of random commands (:class:`CommandSampler`) with ``low`` alone driving: fell,
    mean EE error [m] over its last two thirds, :class:`SegmentVelocity` segments and step times [s]."""
    world.set_q_pinocchio(standing_configuration())
    low.reset(world.robot_state())
    builder = ObservationBuilder()
    sampler = CommandSampler(cfg, rng)
    decim = max(1, round(low.control_dt_s / world.dt_s))
    speed = SegmentVelocity()
    ee_err, step_s = [], []
    fell = False
    for k in range(int(seconds / low.control_dt_s)):
        state = world.robot_state(seq=k)
        cmd = sampler(state.stamp_s)
        speed.add(state, cmd.base_vel)
        ee_err.append(float(np.linalg.norm(builder(state, cmd)[EE_ERROR_IN_OBS])))
        t0 = time.perf_counter()
        jc = low.step(state, cmd)
        step_s.append(time.perf_counter() - t0)
        world.apply_joint_command(jc)
        world.step(decim)
        if _fallen(world):
            fell = True
            break
    speed.close()
    return {
        "fell": fell,
        "seconds": len(ee_err) * low.control_dt_s,
        "ee_err_m": float(np.mean(ee_err[len(ee_err) // 3 :])),
        "segments": [] if fell else speed.segments,
        "step_s": step_s,
    }


def distill(cfg: DistillConfig, out: Path, progress: bool = True) -> DistillResult:
    """Run DAgger and write the checkpoint to ``out`` (and its JSON beside it)."""
    from openheart.lowlevel import make_low_level

    t0 = time.perf_counter()
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    world = World()
    expert = make_low_level(cfg.expert)
    builder = ObservationBuilder(cfg.net.gait_clock, expert.control_dt_s, cfg.net.swing_targets)
    policy = TorquePolicy(cfg.net)
    opt = torch.optim.Adam(policy.parameters(), lr=cfg.lr)

    def student(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return policy(torch.as_tensor(obs, dtype=torch.float32)[None])[0].numpy().astype(np.float64)

    all_obs: list[np.ndarray] = []
    all_lab: list[np.ndarray] = []
    mse = float("nan")
    bar = tqdm(range(cfg.iterations), desc="DAgger", disable=not progress)
    for it in bar:
        beta = cfg.beta0 * cfg.beta_decay**it
        for _ in range(cfg.episodes_per_iteration):
            o, lab, *_ = rollout(world, expert, None if it == 0 else student, beta, cfg.episode_s, rng, cfg, builder)
            all_obs.append(o)
            all_lab.append(lab)
        obs_t = torch.as_tensor(np.concatenate(all_obs), dtype=torch.float32)
        lab_t = torch.as_tensor(np.concatenate(all_lab), dtype=torch.float32)
        policy.obs_mean.copy_(obs_t.mean(0))
        policy.obs_std.copy_(obs_t.std(0).clamp_min(0.05))  # no blow-up of near-constant inputs
        mse = _fit(policy, opt, obs_t, lab_t, cfg)
        bar.set_postfix(samples=len(obs_t), mse=f"{mse:.4f}", beta=f"{beta:.2f}")
    # Evaluate the student alone.
    falls, errs = 0, []
    segments: list[tuple[np.ndarray, np.ndarray]] = []
    n_eval = max(2, cfg.episodes_per_iteration)
    for _ in range(n_eval):
        _, _, fell, err, segs = rollout(world, expert, student, 0.0, cfg.episode_s, rng, cfg, builder)
        falls += int(fell)
        errs.append(err)
        segments += segs
    vel_err, yaw_err, n_seg = SegmentVelocity.errors(segments)
    result = DistillResult(
        samples=int(sum(len(o) for o in all_obs)),
        wall_s=time.perf_counter() - t0,
        student_falls=falls,
        student_episodes=n_eval,
        student_ee_err_m=float(np.mean(errs)),
        train_mse=mse,
        student_vel_err_mps=vel_err,
        student_yaw_err_radps=yaw_err,
        student_segments=n_seg,
    )
    save_policy(out, policy, cfg.net, {"distill_config": asdict(cfg), "result": asdict(result)})
    log.info("wrote %s: %s", out, json.dumps(asdict(result)))
    return result


def _fit(
    policy: TorquePolicy, opt: torch.optim.Optimizer, obs: torch.Tensor, lab: torch.Tensor, cfg: DistillConfig
) -> float:
    n = len(obs)
    loss_v = float("nan")
    for _ in range(cfg.epochs):
        perm = torch.randperm(n)
        for s in range(0, n, cfg.batch_size):
            idx = perm[s : s + cfg.batch_size]
            loss = torch.mean((policy(obs[idx]) - lab[idx]) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
            loss_v = float(loss.detach())
    return loss_v
