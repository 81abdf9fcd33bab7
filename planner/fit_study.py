"""Compare DAgger fitting settings offline, on the samples a run saved (``--save-data``).

Each setting fits a fresh copy of the initial actor to the pooled samples of the chosen rounds
(the same :func:`planner.imitation.fit_actor` as a DAgger round) and reports its train and
held-out loss and its wall-clock, one JSON line per setting:

``python -m planner.fit_study runs/dagger_cos_data --init planner/checkpoints/stage6/planner.pt
--rounds 1 2 3 --settings 20:1e-3 20:3e-3 20:3e-3:cos 20:1e-2 20:1e-2:cos 60:3e-3``

A setting is ``EPOCHS:LR``, optionally followed by ``:cos`` (cosine annealing to zero) and
``:bBATCH`` (its own mini-batch size instead of ``--batch``) and ``:wWARMUP`` (a linear warm-up
over that fraction of the steps), e.g. ``10:1e-2:cos:b256:w0.05``.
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
    batch: int | None = None  # None: the study's --batch
    warmup: float = 0.0

    @classmethod
    def parse(cls, text: str) -> FitSetting:
        parts = text.split(":")
        try:
            if len(parts) < 2:
                raise ValueError(text)
            cosine, batch, warmup = False, None, None
            for extra in parts[2:]:
                if extra == "cos" and not cosine:
                    cosine = True
                elif extra.startswith("b") and batch is None:
                    batch = int(extra[1:])
                elif extra.startswith("w") and warmup is None:
                    warmup = float(extra[1:])
                else:
                    raise ValueError(text)
            s = cls(int(parts[0]), float(parts[1]), cosine, batch, warmup or 0.0)
        except ValueError as e:
            raise ConfigError(
                f"fit setting {text!r}: expected EPOCHS:LR[:cos][:bBATCH][:wWARMUP], e.g. 20:1e-2:cos or 10:1e-2:cos:b256:w0.05"
            ) from e
        if s.epochs < 1 or not s.lr > 0 or (s.batch is not None and s.batch < 1) or not 0 <= s.warmup < 1:
            raise ConfigError(f"fit setting {text!r}: epochs >= 1, lr > 0, batch >= 1 and warmup in [0, 1)")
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
        b = batch if s.batch is None else s.batch
        fit = fit_actor(actor, x, y, s.epochs, s.lr, seed, b, w, cosine=s.cosine, warmup=s.warmup)
        row: dict[str, object] = {
            "epochs": s.epochs,
            "lr": s.lr,
            "cosine": s.cosine,
            "warmup": s.warmup,
            "batch": b,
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
    p.add_argument("--settings", nargs="+", required=True, help="EPOCHS:LR[:cos][:bBATCH][:wWARMUP]")
    p.add_argument("--batch", type=int, default=1024, help="mini-batch size of settings without :bBATCH")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    study(a.init, a.run_dir, a.rounds, [FitSetting.parse(s) for s in a.settings], a.batch, a.seed)


if __name__ == "__main__":
    main()
