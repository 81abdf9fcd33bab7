"""Compare DAgger fitting settings offline, on the samples a run saved (``--save-data``).

Each setting fits a fresh copy of the initial actor to the pooled samples of the chosen rounds
(the same :func:`planner.imitation.fit_actor` as a DAgger round) and reports its train and
held-out loss and its wall-clock, one JSON line per setting:

``python -m planner.fit_study runs/dagger_cos_data --init planner/checkpoints/stage6/planner.pt
--rounds 1 2 3 --settings 20:1e-3 20:3e-3 20:3e-3:cos 20:1e-2 20:1e-2:cos 60:3e-3``

A setting is ``EPOCHS:LR`` or ``EPOCHS:LR:cos`` (cosine annealing to zero).
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from openheart.errors import ConfigError
from planner.imitation import fit_actor
from planner.policy import LearnedPlanner


@dataclass(frozen=True)
class FitSetting:
    epochs: int
    lr: float
    cosine: bool

    @classmethod
    def parse(cls, text: str) -> FitSetting:
        parts = text.split(":")
        try:
            if len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "cos"):
                raise ValueError(text)
            s = cls(int(parts[0]), float(parts[1]), len(parts) == 3)
        except ValueError as e:
            raise ConfigError(f"fit setting {text!r}: expected EPOCHS:LR or EPOCHS:LR:cos, e.g. 20:1e-2:cos") from e
        if s.epochs < 1 or not s.lr > 0:
            raise ConfigError(f"fit setting {text!r}: epochs >= 1 and lr > 0")
        return s


def load_pool(run_dir: Path, rounds: list[int]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The samples of ``rounds`` saved under ``run_dir/round_K/data.npz``, concatenated."""
    parts = []
    for k in rounds:
        f = run_dir / f"round_{k}" / "data.npz"
        if not f.is_file():
            raise ConfigError(f"{f} not found: run planner.imitation with --save-data")
        parts.append(np.load(f))
    cat = {key: torch.from_numpy(np.concatenate([p[key] for p in parts])) for key in ("inputs", "labels", "weights")}
    return cat["inputs"], cat["labels"], cat["weights"]


def study(
    init: Path, run_dir: Path, rounds: list[int], settings: list[FitSetting], batch: int = 1024, seed: int = 0
) -> list[dict[str, object]]:
    x, y, w = load_pool(run_dir, rounds)
    out: list[dict[str, object]] = []
    for s in settings:
        torch.manual_seed(seed)
        actor = LearnedPlanner.from_checkpoint(init).model.actor
        t0 = time.time()
        fit = fit_actor(actor, x, y, s.epochs, s.lr, seed, batch, w, cosine=s.cosine)
        row: dict[str, object] = {
            "epochs": s.epochs,
            "lr": s.lr,
            "cosine": s.cosine,
            "batch": batch,
            "samples": len(x),
            **fit,
        }
        row["wall_s"] = round(time.time() - t0, 1)
        print(json.dumps(row), flush=True)
        out.append(row)
    return out


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir", type=Path, help="a planner.imitation run made with --save-data")
    p.add_argument("--init", type=Path, default=Path("planner/checkpoints/stage6/planner.pt"))
    p.add_argument("--rounds", type=int, nargs="+", required=True)
    p.add_argument("--settings", nargs="+", required=True, help="EPOCHS:LR or EPOCHS:LR:cos")
    p.add_argument("--batch", type=int, default=1024)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    study(a.init, a.run_dir, a.rounds, [FitSetting.parse(s) for s in a.settings], a.batch, a.seed)


if __name__ == "__main__":
    main()
