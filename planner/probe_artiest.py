"""How well can ArtIEst's exteroceptive estimator generalise from the object geometry alone?

A supervised probe, separate from training: a fresh copy of a checkpoint's exteroceptive
estimator (same inputs, same normaliser, same width) is fitted by MSE to the GT alpha of
closed objects seen from the episode-start distribution, then its direction error is measured
on the training and the test objects. With ``--bank N`` it also sees N extra objects drawn by
the object generator from the *training* ranges (seeds 20000+k, never the test set's), which
tells whether more geometry would close the train/test gap.

``python -m planner.probe_artiest --bank 1500 --json``
"""

from __future__ import annotations

import argparse
import copy
import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from planner.networks import EE_POSE_IN_PROPRIO, PlannerModel, direction_error_rad


def bank_geometry(n: int, seed0: int = 20000) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(handle corners, panel corners, alpha) of ``n`` generated objects, cycling over the
    15 (articulation, handle) types, drawn from the training ranges."""
    from assets.build import build
    from assets.sampling import sample_object
    from openheart.objects_format import ARTICULATION_TYPES, HANDLE_TYPES

    out = []
    k = 0
    while len(out) < n:
        joint_type, direction = ARTICULATION_TYPES[k % len(ARTICULATION_TYPES)]
        handle = HANDLE_TYPES[(k // len(ARTICULATION_TYPES)) % len(HANDLE_TYPES)]
        try:
            _, ann = build(sample_object(f"bank_{k}", "train", seed0 + k, joint_type, direction, handle))
            out.append((ann.handle_corners_world, ann.panel_corners_world, ann.alpha_world))
        except RuntimeError:
            pass  # no valid draw for this seed
        k += 1
    return out


def bank_observations(model: PlannerModel, cfg: Any, geometry: list, per_object: int, seed: int) -> torch.Tensor:
    """Episode-start observations of each bank object from ``per_object`` random starts."""
    from controllers.ideal import IdealTracker
    from planner.env import sample_start
    from planner.features import FeatureBuilder

    tracker = IdealTracker(None, cfg.env.ideal)
    fb = FeatureBuilder(cfg.env.safe)
    rng = np.random.default_rng(seed)
    rows = []
    for handle, panel, alpha in geometry:
        for _ in range(per_object):
            xy, yaw = sample_start(cfg.env, rng, float(rng.uniform(0.0, 1.0)))
            tracker.reset(xy, yaw, rng)
            state = tracker.robot_state()
            pos, _ = tracker.base_pose()
            fb.reset(state, handle, panel, rng)
            c, s = np.cos(yaw), np.sin(yaw)
            rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
            priv = {
                "alpha_gt": rot.T @ alpha,
                "opening_mask": np.zeros(1),
                "contact": np.zeros(1),
                "privileged": np.zeros(9),
            }
            rows.append(fb.observe(state, pos, state.base_quat_xyzw, priv)[0])
    return torch.tensor(np.array(rows), dtype=torch.float32)


def split_observations(cfg: Any, split: str, per_object: int, seed: int) -> torch.Tensor:
    from planner.articulated import list_objects
    from planner.env import OpeningEnv

    objs = list_objects(split)
    env = OpeningEnv(objs, cfg.env, seed=seed)
    rows = []
    for k in range(len(objs)):
        for _ in range(per_object):
            env.start_scale = float(env.rng.uniform(0.0, 1.0))
            rows.append(env.reset(k))
    return torch.tensor(np.array(rows), dtype=torch.float32)


def probe(
    checkpoint: Path, bank: int, steps: int, seed: int, per_train: int = 20, per_test: int = 10
) -> dict[str, Any]:
    from planner.policy import LearnedPlanner

    torch.manual_seed(seed)
    t0 = time.time()
    lp = LearnedPlanner.from_checkpoint(checkpoint)
    model, cfg = lp.model, lp.cfg
    sl = model.layout.slices()

    def ext_inputs(x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        g = model.groups(x)
        inp = torch.cat(
            [g["safe_handle"], g["safe_panel"], g["orientation"], g["proprio"][..., EE_POSE_IN_PROPRIO]], -1
        )
        return inp, x[:, sl["alpha_gt"]]

    with torch.no_grad():
        i_tr, y_tr = ext_inputs(split_observations(cfg, "train", per_train, seed + 1))
        i_te, y_te = ext_inputs(split_observations(cfg, "test", per_test, seed + 2))
        i_fit, y_fit = i_tr, y_tr
        if bank > 0:
            i_b, y_b = ext_inputs(bank_observations(model, cfg, bank_geometry(bank), 4, seed + 3))
            i_fit, y_fit = torch.cat([i_b, i_tr]), torch.cat([y_b, y_tr])
        before = {
            "train": float(direction_error_rad(model.artiest.ext(i_tr), y_tr).mean()),
            "test": float(direction_error_rad(model.artiest.ext(i_te), y_te).mean()),
        }
    net = copy.deepcopy(model.artiest.ext)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.ppo.artiest_learning_rate)
    for _ in range(steps):
        idx = torch.randint(0, len(i_fit), (256,))
        loss = ((net(i_fit[idx]) - y_fit[idx]) ** 2).sum(-1).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    with torch.no_grad():
        after = {
            "train": float(direction_error_rad(net(i_tr), y_tr).mean()),
            "test": float(direction_error_rad(net(i_te), y_te).mean()),
        }
    return {
        "checkpoint": str(checkpoint),
        "bank_objects": bank,
        "fit_steps": steps,
        "checkpoint_ext_err_rad": before,
        "probe_ext_err_rad": after,
        "samples": {"train": len(i_tr), "test": len(i_te), "fit": len(i_fit)},
        "wall_s": time.time() - t0,
    }


def main(argv: list[str] | None = None) -> int:
    from planner.policy import DEFAULT_CHECKPOINT

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", type=Path, default=DEFAULT_CHECKPOINT)
    p.add_argument("--bank", type=int, default=0, help="extra generated training-range objects")
    p.add_argument("--steps", type=int, default=6000, help="Adam steps (batch 256)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    out = probe(a.checkpoint, a.bank, a.steps, a.seed)
    print(json.dumps(out, indent=None if a.json else 2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
