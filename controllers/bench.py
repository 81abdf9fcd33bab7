"""``openheart bench controller``: the whole-body QP on the full robot in MuJoCo, one JSON object.

Scenarios (all lockstep at the physics rate, 500 Hz, one QP per step):

* **stand**: 30 s (quick: 6 s) with the EE held at a sequence of targets; trunk height error and
  EE error, each after 1.5 s of settling per target.
* **trot**: 0.3 m/s forward with a fixed EE target; EE error after 1.5 s.
* **pull**: gripper closed, a horizontal force at the EE body for 5 s, for increasing forces;
  ``pull_n_held`` is the largest force toward -x of the heading frame (toward the trunk: as if
  the hand were dragged back, or pressed on something that gives) held without a fall, with the
  EE within 5 cm of its target and the trunk within 5 cm of where it started;
  ``pull_out_n_held`` the same toward +x (toward the object: the force a handle that resists
  being pulled out puts on the gripper while the robot opens it). The QP's force estimate
  compensates the second in full and the first not at all (``WbcConfig.ee_force_push_max_n``),
  so the first is held by the EE task's feedback alone.
* **episodes**: random piecewise-constant commands (vx in [-0.3, 0.6] m/s, vy in [-0.3, 0.3] m/s,
  yaw rate in [-0.8, 0.8] rad/s, EE targets across the reachable workspace, gripper open or
  closed; each held 1-3 s, some segments standing still) plus random trunk pushes.
  Velocity errors are the mean absolute difference between the command and the measured
  heading-frame base velocity averaged over one gait cycle, from 1 s after each command change
  and away from pushes.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from controllers.kinematics import ee_pose_heading
from controllers.simloop import SimLoop
from controllers.wbc import WbcConfig, WholeBodyQP
from openheart.contracts import Command
from openheart.errors import ConfigError
from openheart.provenance import machine, versions

#: Reachable EE workspace in the heading frame: position box [m] and orientation (roll, pitch, yaw) box [rad].
EE_POS_LOW = np.array([0.35, -0.2, 0.15])
EE_POS_HIGH = np.array([0.6, 0.2, 0.45])
EE_RPY_LOW = np.array([-0.3, -0.3, -0.4])
EE_RPY_HIGH = np.array([0.3, 0.6, 0.4])

VEL_LOW = np.array([-0.3, -0.3, -0.8])
VEL_HIGH = np.array([0.6, 0.3, 0.8])

SETTLE_S = 1.0
PUSH_QUIET_S = 1.0


@dataclass(frozen=True)
class BenchPlan:
    """How long each scenario runs."""

    stand_s: float
    trot_s: float
    pull_forces_n: tuple[float, ...]
    episodes: int
    episode_s: float = 10.0
    pull_s: float = 5.0


def plan(quick: bool, episodes: int | None) -> BenchPlan:
    if quick:
        return BenchPlan(stand_s=6.0, trot_s=4.0, pull_forces_n=(20.0,), episodes=3 if episodes is None else episodes)
    return BenchPlan(
        stand_s=30.0, trot_s=8.0, pull_forces_n=(20.0, 30.0, 40.0), episodes=100 if episodes is None else episodes
    )


def _command(ee_pos: np.ndarray, ee_quat: np.ndarray, vel: np.ndarray, close: bool) -> Command:
    return Command(ee_pos_m=ee_pos, ee_quat_xyzw=ee_quat, base_vel=vel, gripper_close=close)


def _random_ee(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    pos = rng.uniform(EE_POS_LOW, EE_POS_HIGH)
    quat = Rotation.from_euler("xyz", rng.uniform(EE_RPY_LOW, EE_RPY_HIGH)).as_quat()
    return pos, quat


def _new_loop(cfg: WbcConfig) -> SimLoop:
    return SimLoop(WholeBodyQP(control_dt_s=cfg.control_dt_s, config=cfg))


def bench_stand(cfg: WbcConfig, duration_s: float, rng: np.random.Generator) -> dict[str, float]:
    loop = _new_loop(cfg)
    state = loop.reset()
    h0 = float(state.q[2])
    hold_s = 3.0
    targets = [ee_pose_heading(state)] + [_random_ee(rng) for _ in range(int(duration_s // hold_s))]
    h_err, ee_err, ee_ang = [], [], []
    n = int(duration_s / loop.world.dt_s)
    for i in range(n):
        t = i * loop.world.dt_s
        pos, quat = targets[min(int(t // hold_s), len(targets) - 1)]
        rec = loop.step(_command(pos, quat, np.zeros(3), False))
        if t > 1.0:
            h_err.append(abs(rec.height_m - h0))
        if t % hold_s > 1.5:
            ee_err.append(rec.ee_err_m)
            ee_ang.append(rec.ee_err_rad)
    return {
        "stand_s": duration_s,
        "height_err_m_mean": float(np.mean(h_err)),
        "height_err_m_max": float(np.max(h_err)),
        "ee_err_stand_m": float(np.mean(ee_err)),
        "ee_err_stand_m_p95": float(np.percentile(ee_err, 95)),
        "ee_err_stand_rad": float(np.mean(ee_ang)),
        "stand_fell": bool(loop.fell),
    }


def bench_trot(cfg: WbcConfig, duration_s: float) -> dict[str, float]:
    loop = _new_loop(cfg)
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    ee, vx = [], []
    for i in range(int(duration_s / loop.world.dt_s)):
        t = i * loop.world.dt_s
        rec = loop.step(_command(pos, quat, np.array([0.3, 0.0, 0.0]), False))
        if t > 1.5:
            ee.append(rec.ee_err_m)
            vx.append(rec.base_vel_heading[0])
    return {
        "ee_err_trot_m": float(np.mean(ee)),
        "ee_err_trot_m_p95": float(np.percentile(ee, 95)),
        "trot_vx_mean_mps": float(np.mean(vx)),
        "trot_fell": bool(loop.fell),
    }


def pull_once(
    cfg: WbcConfig, force_n: float, duration_s: float, toward: str = "trunk"
) -> dict[str, float | bool | str]:
    """Grip, then pull the EE with ``force_n`` for ``duration_s``, ``toward`` the trunk (-x of the
    heading frame) or the ``object`` (+x)."""
    if toward not in ("trunk", "object"):
        raise ConfigError(f"pull toward {toward!r}: trunk or object")
    sign = -1.0 if toward == "trunk" else 1.0
    loop = _new_loop(cfg)
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    p0 = state.q[:2].copy()
    cmd = _command(pos, quat, np.zeros(3), True)
    dt = loop.world.dt_s
    ramp_s, grip_s = 0.5, 0.5
    ee_max, drift_max = 0.0, 0.0
    for i in range(int((grip_s + duration_s) / dt)):
        t = i * dt
        s = loop.world.robot_state()
        f = force_n * min(1.0, max(0.0, (t - grip_s) / ramp_s))
        loop.set_ee_force_heading(s, np.array([sign * f, 0.0, 0.0]))
        rec = loop.step(cmd)
        if t > grip_s + ramp_s + 0.5:
            ee_max = max(ee_max, rec.ee_err_m)
            drift_max = max(drift_max, float(np.linalg.norm(s.q[:2] - p0)))
        if loop.fell:
            break
    held = (not loop.fell) and ee_max < 0.05 and drift_max < 0.05
    return {"force_n": force_n, "toward": toward, "held": held, "ee_err_max_m": ee_max, "base_drift_max_m": drift_max}


def run_episode(
    cfg: WbcConfig, rng: np.random.Generator, duration_s: float
) -> tuple[SimLoop, list[np.ndarray], list[float]]:
    """One random-command episode; returns the loop, velocity errors (3,) and EE errors."""
    loop = _new_loop(cfg)
    loop.reset()
    dt = loop.world.dt_s
    n = int(duration_s / dt)
    period = cfg.gait.period_s
    window = max(1, round(period / dt))
    vel_hist: list[np.ndarray] = []
    vel_err: list[np.ndarray] = []
    ee_err: list[float] = []
    t_change, t_push_end = 0.0, -10.0
    next_push = rng.uniform(2.0, 4.0)
    push = np.zeros(3)
    cmd = _command(*_random_ee(rng), np.zeros(3), False)
    for i in range(n):
        t = i * dt
        if t >= t_change:
            stand = rng.random() < 0.25
            vel = np.zeros(3) if stand else rng.uniform(VEL_LOW, VEL_HIGH)
            cmd = _command(*_random_ee(rng), vel, bool(rng.random() < 0.3))
            t_seg = t
            t_change = t + rng.uniform(1.0, 3.0)
        if t >= next_push:
            ang = rng.uniform(0, 2 * np.pi)
            push = rng.uniform(20.0, 50.0) * np.array([np.cos(ang), np.sin(ang), 0.0])
            t_push_end = t + 0.1
            next_push = t + rng.uniform(2.0, 4.0)
        force = push if t < t_push_end else None
        rec = loop.step(cmd, base_force_world_n=force)
        vel_hist.append(rec.base_vel_heading)
        if loop.fell:
            break
        steady = t - t_seg > SETTLE_S and t - t_push_end > PUSH_QUIET_S and t > SETTLE_S
        if steady and len(vel_hist) >= window and t - t_seg > SETTLE_S + period:
            v_avg = np.mean(vel_hist[-window:], axis=0)
            vel_err.append(np.abs(v_avg - cmd.base_vel))
            ee_err.append(rec.ee_err_m)
    return loop, vel_err, ee_err


def episode_figures(
    steps: list[float], qps: list[float], vel_err: list[np.ndarray], ee_err: list[float]
) -> dict[str, float | None]:
    """The random-command episodes' figures: mean velocity and EE errors, the step's median and
    p99 and the QP's median [ms]; ``None`` (JSON null) where no episode measured them."""

    def mean(x: list[float] | np.ndarray) -> float | None:
        return float(np.mean(x)) if len(x) else None

    ve = np.array(vel_err).reshape(-1, 3)
    return {
        "vx_err_mps": mean(ve[:, 0]),
        "vy_err_mps": mean(ve[:, 1]),
        "yaw_err_radps": mean(ve[:, 2]),
        "ee_err_episodes_m": mean(ee_err),
        "step_ms_median": 1e3 * float(np.median(steps)) if steps else None,
        "step_ms_p99": 1e3 * float(np.percentile(steps, 99)) if steps else None,
        "qp_ms_median": 1e3 * float(np.median(qps)) if qps else None,
    }


def run(args: argparse.Namespace) -> int:
    """Entry point of ``openheart bench controller``; prints one JSON object to stdout."""
    from tqdm import tqdm

    p = plan(bool(args.quick), args.episodes)
    rng = np.random.default_rng(int(args.seed))
    cfg = WbcConfig()
    t0 = time.perf_counter()
    out: dict[str, object] = {"seed": int(args.seed), "quick": bool(args.quick)}
    out.update(bench_stand(cfg, p.stand_s, rng))
    out.update(bench_trot(cfg, p.trot_s))
    pulls = [pull_once(cfg, f, p.pull_s, toward) for toward in ("trunk", "object") for f in p.pull_forces_n]
    for key, toward in (("pull_n_held", "trunk"), ("pull_out_n_held", "object")):
        held = [float(r["force_n"]) for r in pulls if r["held"] and r["toward"] == toward]
        out[key] = max(held) if held else 0.0
    out["pull_runs"] = pulls

    steps: list[float] = []
    qps: list[float] = []
    vel_err: list[np.ndarray] = []
    ee_err: list[float] = []
    falls = violations = 0
    bar = tqdm(range(p.episodes), desc="episodes", file=sys.stderr, disable=p.episodes == 0)
    for _ in bar:
        loop, ve, ee = run_episode(cfg, rng, p.episode_s)
        steps += loop.step_s
        qps += loop.qp_s
        vel_err += ve
        ee_err += ee
        falls += int(loop.fell)
        violations += loop.violations
        bar.set_postfix(falls=falls)
    out.update(
        {
            "episodes": p.episodes,
            "episode_s": p.episode_s,
            "falls": falls,
            "torque_limit_violations": violations,
            **episode_figures(steps, qps, vel_err, ee_err),
            "control_hz": 1.0 / cfg.control_dt_s,
            "wall_s": time.perf_counter() - t0,
            "machine": machine(),
            "versions": versions(),
        }
    )
    if steps == [] and p.episodes == 0:
        out["step_ms_note"] = "no episodes: timings not measured"
    text = json.dumps(out, indent=None if args.json else 2)
    print(text)
    return 0


#: Velocity steps of ``openheart bench step-response``: (axis 0 vx / 1 vy / 2 yaw rate, from, to).
VELOCITY_STEPS: tuple[tuple[int, float, float], ...] = (
    (0, 0.0, 0.6),
    (0, 0.6, -0.3),
    (0, -0.3, 0.0),
    (1, 0.0, 0.3),
    (1, 0.3, -0.3),
    (2, 0.0, 0.8),
    (2, 0.8, -0.8),
)
_AXES = ("vx", "vy", "yaw")


def step_response(cfg: WbcConfig, axis: int, v_from: float, v_to: float, hold_s: float = 2.0) -> dict[str, object]:
    """Command ``v_from`` for ``hold_s``, then step to ``v_to``; how fast the trunk follows.

    The measured heading-frame velocity is averaged over 0.1 s (a trot half-cycle is 0.15 s);
    ``rise_s`` is the time from the step until that average has covered 90 % of the change,
    ``acc`` the change divided by ``rise_s`` ([m/s^2] or [rad/s^2]); ``rise_s`` is ``None`` and
    ``acc`` 0 where the average never gets there.
    """
    loop = _new_loop(cfg)
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    dt = loop.world.dt_s
    window = max(1, round(0.1 / dt))
    vel = np.zeros(3)
    trace: list[float] = []
    n = round(hold_s / dt)
    for i in range(2 * n):
        vel[:] = 0.0
        vel[axis] = v_from if i < n else v_to
        rec = loop.step(_command(pos, quat, vel.copy(), False))
        trace.append(float(rec.base_vel_heading[axis]))
    smooth = np.convolve(np.array(trace), np.ones(window) / window, mode="full")[: len(trace)]
    after = smooth[n:] - v_from
    change = v_to - v_from
    reached = np.flatnonzero(after * np.sign(change) >= 0.9 * abs(change))
    rise_s = float((reached[0] + 1) * dt) if reached.size else None  # None (JSON null): not reached
    peak = float(np.max(after * np.sign(change)))
    return {
        "axis": _AXES[axis],
        "from": v_from,
        "to": v_to,
        "rise_s": rise_s,
        "acc": abs(change) / rise_s if rise_s is not None else 0.0,
        "overshoot": max(0.0, peak - abs(change)),
        "fell": bool(loop.fell),
    }


def run_step_response(args: argparse.Namespace) -> int:
    """Entry point of ``openheart bench step-response``; prints one JSON object to stdout."""
    cfg = WbcConfig()
    t0 = time.perf_counter()
    steps = [step_response(cfg, a, f, t) for a, f, t in VELOCITY_STEPS]
    out: dict[str, object] = {"steps": steps}
    for name in _AXES:
        accs = [float(s["acc"]) for s in steps if s["axis"] == name]  # type: ignore[arg-type]
        out[f"{name}_acc_min"] = min(accs)
    out["falls"] = sum(bool(s["fell"]) for s in steps)
    out["wall_s"] = time.perf_counter() - t0
    print(json.dumps(out, indent=None if args.json else 2))
    return 0


def run_low_level(args: argparse.Namespace) -> int:
    """Entry point of ``openheart bench low-level``: one low level alone on random commands (the
    distillation's: EE targets, and with ``--walk`` base velocities, every 1-3 s). The same
    ``--seed`` gives every low level the same commands, so two runs compare the two."""
    from dataclasses import asdict

    from tqdm import tqdm

    from controllers.distill import DistillConfig, SegmentVelocity, drive
    from openheart.lowlevel import make_low_level
    from openheart.world import World

    if args.episodes < 1 or args.episode_s <= 0:
        raise ConfigError("--episodes must be >= 1 and --episode-s > 0")
    kwargs = {"checkpoint": args.checkpoint} if args.checkpoint is not None else {}
    if kwargs and args.low_level != "learned":
        raise ConfigError("--checkpoint is the learned low level's")
    low = make_low_level(args.low_level, **kwargs)
    cfg = DistillConfig(walk=bool(args.walk))
    world = World()
    t0 = time.perf_counter()
    runs = []
    bar = tqdm(range(args.episodes), desc=f"{args.low_level} episodes", file=sys.stderr)
    for ep in bar:
        runs.append(drive(low, world, float(args.episode_s), np.random.default_rng([int(args.seed), ep]), cfg))
        bar.set_postfix(falls=sum(r["fell"] for r in runs))
    vel_err, yaw_err, n_seg = SegmentVelocity.errors([s for r in runs for s in r["segments"]])
    step_ms = 1e3 * np.array([s for r in runs for s in r["step_s"]])
    out = {
        "low_level": args.low_level,
        "checkpoint": None if args.checkpoint is None else str(args.checkpoint),
        "walk": bool(args.walk),
        "episodes": args.episodes,
        "episode_s": float(args.episode_s),
        "seed": int(args.seed),
        "falls": int(sum(r["fell"] for r in runs)),
        "mean_s_before_fall": float(np.mean([r["seconds"] for r in runs if r["fell"]]))
        if any(r["fell"] for r in runs)
        else None,
        "ee_err_m": float(np.mean([r["ee_err_m"] for r in runs])),
        "vel_err_mps": vel_err,
        "yaw_rate_err_radps": yaw_err,
        "walking_segments": n_seg,
        "step_ms_median": float(np.median(step_ms)),
        "step_ms_p99": float(np.percentile(step_ms, 99)),
        "commands": asdict(cfg) | {"net": None},
        "wall_s": time.perf_counter() - t0,
        "machine": machine(),
        "versions": versions(),
    }
    print(json.dumps(out, indent=None if args.json else 2))
    return 0
