"""The training loop: rollouts, updates, logging, checkpoints, resume (owns all I/O).

Checkpoints: ``<log_dir>/model_<iter>.pt`` and ``model_latest.pt``, each with
``config.json`` beside it. TensorBoard scalars go to ``<log_dir>``; the same
scalars are appended to ``<log_dir>/metrics.csv`` (for plots without TensorBoard).
"""

from __future__ import annotations

import csv
import json
import time
from collections import deque
from pathlib import Path

import numpy as np
import torch

from openheart.errors import CheckpointError, ConfigError
from planner.articulated import list_objects, select_directions
from planner.config import TrainConfig, save_config
from planner.env import Curriculum
from planner.networks import PlannerModel, direction_error_rad
from planner.observations import ObsLayout
from planner.ppo import MIN_LEARNING_RATE, PPO
from planner.vecenv import VecEnv

#: Finished episodes averaged for each opening direction's logged success rate.
PER_DIRECTION_WINDOW = 100


def build_model(cfg: TrainConfig) -> PlannerModel:
    return PlannerModel(cfg.model, ObsLayout(cfg.env.safe.dim))


def save_checkpoint(path: Path, alg: PPO, cfg: TrainConfig, iteration: int, extra: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    torch.save({"iteration": iteration, "ppo": alg.state_dict(), "extra": extra}, tmp)
    tmp.replace(path)
    save_config(cfg, path.parent / "config.json")


class Runner:
    """Trains a :class:`PlannerModel` with :class:`PPO` on :class:`VecEnv`."""

    def __init__(
        self,
        cfg: TrainConfig,
        log_dir: Path,
        resume: Path | None = None,
        init_from: Path | None = None,
        init_std: float | None = None,
    ) -> None:
        """``init_std``: with ``init_from``, the action std the run starts at (default: the
        source's; a fitted actor's own error is far below PPO's std)."""
        torch.manual_seed(cfg.seed)
        torch.set_num_threads(1)
        self.cfg, self.log_dir = cfg, log_dir
        log_dir.mkdir(parents=True, exist_ok=True)
        self.objects = select_directions(list_objects(cfg.split), cfg.directions)
        self.model = build_model(cfg)
        self.env = VecEnv(self.objects, cfg.env, cfg.envs_per_worker, cfg.num_workers, cfg.seed)
        self.alg = PPO(self.model, cfg.ppo, cfg.num_steps_per_env, self.env.num_envs)
        self.iteration = 0
        self.wall_s = 0.0
        self.success: deque[float] = deque(maxlen=cfg.curriculum.success_window)
        #: Success of the last episodes per opening direction (logged; drives the object sampling
        #: when ``curriculum.direction_focus > 0``).
        self.success_by_direction: dict[str, deque[float]] = {}
        if resume is not None:
            self.load(resume)
        elif init_from is not None:
            self.init_from(init_from)
            if init_std is not None:
                if not init_std > 0:
                    raise ConfigError(f"init_std must be > 0, got {init_std}")
                with torch.no_grad():
                    self.model.log_std.fill_(float(np.log(init_std)))
        save_config(cfg, log_dir / "config.json")

    def load(self, path: Path) -> None:
        if not path.is_file():
            raise CheckpointError(f"checkpoint not found: {path}")
        d = torch.load(path, map_location="cpu", weights_only=False)
        self.alg.load_state_dict(d["ppo"])
        self.iteration = int(d["iteration"])
        self.wall_s = float(d["extra"].get("wall_s", 0.0))
        self.success.extend(d["extra"].get("success_history", []))
        for k, hist in d["extra"].get("success_by_direction", {}).items():
            self.success_by_direction[k] = deque(hist, maxlen=PER_DIRECTION_WINDOW)

    def init_from(self, path: Path) -> None:
        """Start from another run's weights (model, normaliser, optimisers, success history) with
        this run's config, at iteration 0 (fine-tuning in a changed environment).

        An exported checkpoint (``planner.export``: weights only) starts fresh optimisers and
        an empty success history. Its learning rate then starts at the adaptive schedule's
        floor, not at the config's: fresh Adam moves every weight by about the learning rate on
        its first steps, and at 1e-3 that threw a trained policy far off (KL ~ 26 on the first
        iteration); the KL rule raises it from there if the policy barely moves. With the fixed
        schedule the rate is the config's.
        """
        if not path.is_file():
            raise CheckpointError(f"checkpoint not found: {path}")
        d = torch.load(path, map_location="cpu", weights_only=False)
        try:
            if "ppo" in d:
                self.alg.load_state_dict(d["ppo"])
            else:
                self.model.load_state_dict(d["model"])
                if self.cfg.ppo.schedule == "adaptive":
                    self.alg.set_learning_rate(MIN_LEARNING_RATE)
        except (KeyError, RuntimeError, ValueError) as e:
            raise CheckpointError(f"{path}: does not match this run's model ({e})") from e
        self.success.extend(d.get("extra", {}).get("success_history", []))

    def record_episodes(self, episodes: list[dict]) -> None:
        """Add finished episodes to the success windows (overall, and per opening direction)."""
        for ep in episodes:
            self.success.append(float(ep["success"]))
            window = self.success_by_direction.setdefault(
                str(ep.get("direction", "unknown")), deque(maxlen=PER_DIRECTION_WINDOW)
            )
            window.append(float(ep["success"]))

    def success_per_direction(self) -> dict[str, float]:
        """Mean success of the last :data:`PER_DIRECTION_WINDOW` episodes of each direction seen."""
        return {d: float(np.mean(w)) for d, w in sorted(self.success_by_direction.items())}

    def curriculum(self) -> Curriculum:
        """This iteration's curriculum (lambda_t = the success rate)."""
        c = self.cfg.curriculum
        sr = float(np.mean(self.success)) if self.success else 0.0
        progress = self.iteration / max(self.cfg.max_iterations, 1)
        scale = float(np.clip(c.start_scale_min + c.success_gain * sr + c.time_gain * progress, c.start_scale_min, 1.0))
        blend = 1.0 if c.trunk_ramp_fraction <= 0 else float(min(1.0, progress / c.trunk_ramp_fraction))
        push_ramp = 1.0 if c.push_ramp_fraction <= 0 else float(min(1.0, progress / c.push_ramp_fraction))
        push_scale = c.push_scale_start + (1.0 - c.push_scale_start) * push_ramp
        focus = c.direction_focus
        return Curriculum(sr, scale, blend, push_scale, self.success_per_direction() if focus > 0 else None, focus)

    def learn(self, iterations: int, progress: bool = True) -> dict[str, float]:
        from torch.utils.tensorboard import SummaryWriter
        from tqdm import tqdm

        cfg = self.cfg
        writer = SummaryWriter(str(self.log_dir))
        csv_path = self.log_dir / "metrics.csv"
        sl = self.model.layout.slices()
        obs = torch.from_numpy(self.env.reset())
        if self.iteration == 0:
            if cfg.ppo.update_normalizer:
                self.model.normalizer.update(obs)
            self.env.desync()
        start_iter = self.iteration
        t_start = time.time()
        wall0 = self.wall_s
        bar = tqdm(total=iterations, disable=not progress, desc="train", unit="it")
        last: dict[str, float] = {}
        try:
            while self.iteration < start_iter + iterations:
                if self.wall_s >= cfg.max_wall_s:
                    break
                t0 = time.time()
                cur = self.curriculum()
                self.env.set_curriculum(cur)
                episodes: list[dict] = []
                err_before, err_during = [], []
                for _ in range(cfg.num_steps_per_env):
                    labels = self.env.labels
                    actions, est = self.alg.act(
                        obs, None if labels is None else (torch.from_numpy(labels[0]), torch.from_numpy(labels[1]))
                    )
                    nobs, rew, done, tout, eps = self.env.step(actions.numpy())
                    gt = obs[:, sl["alpha_gt"]]
                    e = direction_error_rad(est["alpha_mix"], gt)
                    contact = obs[:, sl["contact"]].squeeze(-1) > 0.5
                    err_before.append(e[~contact])
                    err_during.append(e[contact])
                    self.alg.process_env_step(torch.from_numpy(rew), torch.from_numpy(done), torch.from_numpy(tout))
                    obs = torch.from_numpy(nobs)
                    episodes += eps
                t_collect = time.time() - t0
                self.alg.compute_returns(obs)
                losses = self.alg.update()
                self.record_episodes(episodes)
                self.iteration += 1
                dt = time.time() - t0
                self.wall_s = wall0 + (time.time() - t_start)
                eb, ed = torch.cat(err_before), torch.cat(err_during)
                scalars = {f"loss/{k}": v for k, v in losses.items()}
                scalars.update(
                    {
                        "perf/steps_per_s": cfg.num_steps_per_env * self.env.num_envs / dt,
                        "perf/collect_s": t_collect,
                        "perf/update_s": dt - t_collect,
                        "curriculum/lambda": cur.shaping,
                        "curriculum/start_scale": cur.start_scale,
                        "curriculum/trunk_blend": cur.trunk_blend,
                        "curriculum/push_scale": cur.push_scale,
                        "train/success_rate": cur.shaping,
                        "artiest/err_before_rad": float(eb.mean()) if eb.numel() else float("nan"),
                        "artiest/err_during_rad": float(ed.mean()) if ed.numel() else float("nan"),
                        "artiest/err_entire_rad": float(torch.cat([eb, ed]).mean()),
                        "policy/action_std": float(self.model.log_std.detach().exp().mean()),
                        "train/wall_s": self.wall_s,
                    }
                )
                scalars.update({f"train/success_{d}": v for d, v in self.success_per_direction().items()})
                if episodes:
                    scalars["train/episode_success"] = float(np.mean([e["success"] for e in episodes]))
                    scalars["train/open_fraction"] = float(np.mean([e["open_fraction"] for e in episodes]))
                    scalars["train/terminated"] = float(np.mean([e.get("terminated", 0.0) for e in episodes]))
                    scalars["train/push_terminated"] = float(np.mean([e.get("push_terminated", 0.0) for e in episodes]))
                    for k in episodes[0]:
                        if k.startswith("rew_"):
                            scalars[f"reward/{k[4:]}"] = float(np.mean([e[k] for e in episodes]))
                    scalars["reward/total"] = float(
                        np.mean([sum(v for k, v in e.items() if k.startswith("rew_")) for e in episodes])
                    )
                for k, v in scalars.items():
                    writer.add_scalar(k, v, self.iteration)
                self._append_csv(csv_path, scalars)
                last = scalars
                bar.update(1)
                bar.set_postfix(
                    sr=f"{cur.shaping:.2f}",
                    scale=f"{cur.start_scale:.2f}",
                    trunk=f"{cur.trunk_blend:.2f}",
                    push=f"{cur.push_scale:.2f}",
                    sps=f"{scalars['perf/steps_per_s']:.0f}",
                )
                if self.iteration % cfg.save_interval == 0:
                    self.save()
        finally:
            self.save()
            bar.close()
            writer.close()
            self.env.close()
        return last

    def _append_csv(self, path: Path, scalars: dict[str, float]) -> None:
        row = {"iteration": self.iteration, **scalars}
        new = not path.is_file()
        with path.open("a", newline="") as f:
            w = csv.writer(f)
            if new:
                w.writerow(["iteration", "json"])
            w.writerow([self.iteration, json.dumps(row)])

    def save(self) -> None:
        extra = {
            "wall_s": self.wall_s,
            "success_history": list(self.success),
            "success_by_direction": {k: list(w) for k, w in self.success_by_direction.items()},
        }
        save_checkpoint(self.log_dir / f"model_{self.iteration}.pt", self.alg, self.cfg, self.iteration, extra)
        save_checkpoint(self.log_dir / "model_latest.pt", self.alg, self.cfg, self.iteration, extra)
