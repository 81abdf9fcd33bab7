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

import torch

from planner.geometry_bank import bank_geometry, bank_observations, ext_inputs, split_observations
from planner.networks import ARTIEST_FRAMES, direction_error_rad


def probe(
    checkpoint: Path,
    bank: int,
    steps: int,
    seed: int,
    per_train: int = 20,
    per_test: int = 10,
    frame: str | None = None,
    fresh: bool = False,
) -> dict[str, Any]:
    """``frame`` (``ModelConfig.artiest_frame``) other than the checkpoint's, or ``fresh``: the
    probe fits a freshly initialised estimator (reading ``frame``, default the checkpoint's)
    instead of the checkpoint's own; its ``checkpoint_ext_err_rad`` is then the untrained head's."""
    from planner.articulated import list_objects
    from planner.consolidate import with_fresh_artiest
    from planner.policy import LearnedPlanner

    torch.manual_seed(seed)
    t0 = time.time()
    lp = LearnedPlanner.from_checkpoint(checkpoint)
    model, cfg = lp.model, lp.cfg
    if fresh or (frame is not None and frame != cfg.model.artiest_frame):
        model, cfg = with_fresh_artiest(model, cfg, frame or cfg.model.artiest_frame, seed)

    with torch.no_grad():
        i_tr, y_tr = ext_inputs(model, split_observations(cfg, "train", per_train, seed + 1))
        i_te, y_te = ext_inputs(model, split_observations(cfg, "test", per_test, seed + 2))
        i_fit, y_fit = i_tr, y_tr
        if bank > 0:
            i_b, y_b = ext_inputs(model, bank_observations(cfg, bank_geometry(bank), 4, seed + 3))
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
        e_te = direction_error_rad(net(i_te), y_te)
        after = {"train": float(direction_error_rad(net(i_tr), y_tr).mean()), "test": float(e_te.mean())}
    names = [o.name for o in list_objects("test")]
    per_object = {n: round(float(e_te[k * per_test : (k + 1) * per_test].mean()), 4) for k, n in enumerate(names)}
    return {
        "checkpoint": str(checkpoint),
        "artiest_frame": cfg.model.artiest_frame,
        "fresh": fresh or cfg.model.artiest_frame != lp.cfg.model.artiest_frame,
        "bank_objects": bank,
        "fit_steps": steps,
        "checkpoint_ext_err_rad": before,
        "probe_ext_err_rad": after,
        "probe_test_median_rad": float(e_te.median()),
        "probe_ext_err_rad_per_test_object": per_object,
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
    p.add_argument(
        "--frame",
        choices=ARTIEST_FRAMES,
        default=None,
        help="fit a fresh estimator that reads this frame (ModelConfig.artiest_frame); default: the checkpoint's",
    )
    p.add_argument("--fresh", action="store_true", help="fit a freshly initialised estimator, not the checkpoint's")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    out = probe(a.checkpoint, a.bank, a.steps, a.seed, frame=a.frame, fresh=a.fresh)
    print(json.dumps(out, indent=None if a.json else 2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
