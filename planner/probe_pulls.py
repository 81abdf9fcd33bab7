"""Read ArtIEst's three estimates on the same pulls: where the error lies while an object opens.

The full-stack evaluation reports ``alpha_mix``'s error before and during the opening, on
episodes that depend on the planner that acts. This probe separates the two. One collector
(by default stage 23's student acting on the true alpha, which opens 0.66 of the test objects)
runs on the training tracker, so its episodes do not depend on the ArtIEst read; every
candidate checkpoint's ArtIEst then reads the same observations. For each it reports the
direction error of ``alpha_ext``, ``alpha_prop`` and ``alpha_mix`` while the object is opening
and while it is closed, and the belief gate's mean ``gamma`` in both.

``python -m planner.probe_pulls planner/checkpoints/planner.pt --split test --json``
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import torch

from planner.networks import direction_error_rad
from planner.policy import ORACLE_STUDENT_CHECKPOINT


def pulls(
    collector: Path, split: str, steps: int, seed: int, workers: int = 2, envs_per_worker: int = 24
) -> torch.Tensor:
    """Observations of ``steps`` steps per env of ``collector``'s actor on the true alpha (the
    sampling half of the envs draws from torch's generator, seeded with ``seed``)."""
    from planner.consolidate import collect
    from planner.policy import LearnedPlanner

    lp = LearnedPlanner.from_checkpoint(collector)
    torch.manual_seed(seed)
    return collect(lp.model, replace(lp.cfg, split=split), steps, workers, envs_per_worker, seed, oracle_alpha=True)


def read(checkpoint: Path, obs: torch.Tensor) -> dict[str, Any]:
    """The error [rad] of each estimate while opening and while closed, and the mean gate."""
    from planner.policy import LearnedPlanner

    model = LearnedPlanner.from_checkpoint(checkpoint).model
    est: dict[str, list[torch.Tensor]] = {"ext": [], "prop": [], "mix": [], "gamma": [], "opening": []}
    with torch.no_grad():
        for i in range(0, len(obs), 8192):
            _, _, art, g = model.features(obs[i : i + 8192])
            gt = g["raw_alpha_gt"]
            est["ext"].append(direction_error_rad(art.alpha_ext, gt))
            est["prop"].append(direction_error_rad(art.alpha_prop, gt))
            est["mix"].append(direction_error_rad(art.alpha_mix, gt))
            est["gamma"].append(art.gamma[:, 0])
            est["opening"].append(g["raw_opening_mask"][:, 0] > 0.5)
    cat = {k: torch.cat(v) for k, v in est.items()}
    opening = cat.pop("opening")
    out: dict[str, Any] = {"checkpoint": str(checkpoint)}
    for k, v in cat.items():
        name = "gamma" if k == "gamma" else f"{k}_err_rad"
        out[f"{name}_opening"] = float(v[opening].mean()) if opening.any() else float("nan")
        out[f"{name}_closed"] = float(v[~opening].mean()) if (~opening).any() else float("nan")
    out["opening_rows"], out["rows"] = int(opening.sum()), len(opening)
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoints", type=Path, nargs="+", help="checkpoints whose ArtIEst to read")
    p.add_argument(
        "--collector",
        type=Path,
        default=ORACLE_STUDENT_CHECKPOINT,
        help="checkpoint whose actor pulls (on the true alpha)",
    )
    p.add_argument("--split", choices=("train", "test"), default="test")
    p.add_argument("--steps", type=int, default=750, help="steps per env (750: one 15 s episode)")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    a = p.parse_args(argv)
    if a.steps < 1:
        p.error("--steps must be >= 1")
    for c in [a.collector, *a.checkpoints]:
        if not c.is_file():
            p.error(f"checkpoint not found: {c}")
    t0 = time.time()
    obs = pulls(a.collector, a.split, a.steps, a.seed, a.workers)
    out = {
        "collector": str(a.collector),
        "split": a.split,
        "steps_per_env": a.steps,
        "seed": a.seed,
        "read": [read(c, obs) for c in a.checkpoints],
        "wall_s": time.time() - t0,
    }
    if a.json:
        print(json.dumps(out))
    else:
        for r in out["read"]:
            print(
                f"{r['checkpoint']}: opening ext/prop/mix {r['ext_err_rad_opening']:.3f} / "
                f"{r['prop_err_rad_opening']:.3f} / {r['mix_err_rad_opening']:.3f} rad, gamma "
                f"{r['gamma_opening']:.2f}; closed mix {r['mix_err_rad_closed']:.3f} rad, gamma {r['gamma_closed']:.2f}"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
