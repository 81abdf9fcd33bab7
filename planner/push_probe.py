"""How hard does a checkpoint's policy push on the objects, measured on the idealised tracker?

The legged robot holds a 40 N pull at the EE under the whole-body QP, and no object needs more
than 12 N to open (``docs/objects.md``); the idealised trunk cannot tip, so in training a shove
costs nothing unless ``EnvConfig.push_limit`` is on. This probe runs the policy (its mean
action, as in evaluation) for one episode on each of ``--objects`` objects of a split, from the
paper's start distribution, and reports per push-limit scale:

* ``push_terminated``: the fraction of episodes the push limit (:func:`planner.env.push_excess`,
  loosened ``scale`` times) would end;
* ``success_rate`` of those episodes under that limit;
* ``contact_force_p95_n``: the 95th percentile of the horizontal force the object and the floor
  exert on the robot, over the steps with any such contact (scale-independent: measured in the
  run without the limit).

``python -m planner.push_probe --objects 12 --scales 1 2 3 --json``
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch


def _episode(model: Any, env: Any, obj_index: int) -> tuple[dict, list[float]]:
    obs = env.reset(obj_index=obj_index)
    forces: list[float] = []
    while True:
        with torch.no_grad():
            actor_in, _, _, _ = model.features(torch.from_numpy(obs).float()[None])
            action = model.distribution(actor_in).mean[0].numpy()
        obs, _, done, _, info = env.step(action)
        if done:
            return info["episode"], forces
        f, _ = env.sim.environment_wrench()
        if np.any(f != 0.0):
            forces.append(float(np.hypot(f[0], f[1])))


def probe(checkpoint: Path, split: str, objects: int, scales: list[float], seed: int) -> dict[str, Any]:
    from planner.articulated import list_objects
    from planner.env import OpeningEnv
    from planner.policy import LearnedPlanner

    t0 = time.time()
    lp = LearnedPlanner.from_checkpoint(checkpoint)
    model, cfg = lp.model, lp.cfg
    objs = list_objects(split)
    picks = np.linspace(0, len(objs) - 1, min(objects, len(objs))).round().astype(int)
    out: dict[str, Any] = {"checkpoint": str(checkpoint), "split": split, "episodes": len(picks), "by_scale": {}}
    runs: list[tuple[float | None, bool]] = [(None, False)] + [(s, True) for s in scales]
    for scale, limited in runs:
        torch.manual_seed(seed)
        env = OpeningEnv(objs, dataclasses.replace(cfg.env, push_limit=limited), seed=seed)
        env.push_scale = 1.0 if scale is None else scale
        eps, forces = [], []
        for k in picks:
            ep, f = _episode(model, env, int(k))
            eps.append(ep)
            forces += f
        row = {
            "success_rate": float(np.mean([e["success"] for e in eps])),
            "push_terminated": float(np.mean([e["push_terminated"] for e in eps])),
        }
        if scale is None:
            out["no_limit"] = row
            out["contact_force_p95_n"] = float(np.percentile(forces, 95)) if forces else 0.0
            out["contact_steps"] = len(forces)
        else:
            out["by_scale"][f"{scale:g}"] = row
    out["wall_s"] = time.time() - t0
    return out


def main(argv: list[str] | None = None) -> int:
    from planner.policy import DEFAULT_CHECKPOINT

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", type=Path, default=DEFAULT_CHECKPOINT)
    p.add_argument("--split", choices=("train", "test"), default="train")
    p.add_argument("--objects", type=int, default=12, help="objects spread over the split, one episode each")
    p.add_argument("--scales", type=float, nargs="+", default=[1.0, 2.0, 3.0], help="push-limit loosenings")
    p.add_argument("--seed", type=int, default=5)
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    if a.objects < 1 or any(s < 1.0 for s in a.scales):
        p.error("--objects must be >= 1 and every scale >= 1")
    out = probe(a.checkpoint, a.split, a.objects, a.scales, a.seed)
    print(json.dumps(out, indent=None if a.json else 2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
