"""Export a training checkpoint as the small, committed planner (weights + config + provenance).

``python -m planner.export RUN_DIR/model_N.pt planner/checkpoints/planner.pt --command "..."``
writes ``planner.pt`` (model weights only), ``config.json`` and ``planner.json`` (the command,
seed, iteration, wall-clock and the machine that produced it).

A checkpoint made in stages (PPO, then a fine-tune, then imitation, ...) keeps its chain: with
``--stage "what this stage did"`` the stages already in ``--prior`` (by default the
``planner.json`` being replaced) are kept, this one is appended with its wall-clock, and
``wall_clock_total_s`` is their sum, the time from scratch to this checkpoint.
"""

from __future__ import annotations

import argparse
import json
import platform
import shutil
from pathlib import Path
from typing import Any

import torch

from openheart.errors import ConfigError


def _stage_wall_s(src: Path, d: dict[str, Any]) -> float:
    """A PPO checkpoint records its wall-clock; an imitation student's is in its run's ``dagger.json``."""
    if "wall_s" in d.get("extra", {}):
        return float(d["extra"]["wall_s"])
    report = src.parent.parent / "dagger.json"
    if report.is_file():
        for r in json.loads(report.read_text()).get("rounds", []):
            if Path(r["checkpoint"]).resolve() == src.resolve():
                return float(r["wall_s"])
    return 0.0


def export(
    src: Path,
    dst: Path,
    command: str,
    stage: str | None = None,
    prior: Path | None = None,
    stage_wall_s: float | None = None,
) -> dict[str, Any]:
    d = torch.load(src, map_location="cpu", weights_only=False)
    cfg = json.loads((src.parent / "config.json").read_text())
    wall = _stage_wall_s(src, d) if stage_wall_s is None else float(stage_wall_s)
    stages: list[dict[str, Any]] = []
    if stage is not None:
        prior = prior if prior is not None else dst.parent / "planner.json"
        if not prior.is_file():
            raise ConfigError(f"--stage needs the chain so far, and {prior} does not exist (pass --prior)")
        stages = list(json.loads(prior.read_text()).get("stages", []))
        stages.append({"stage": stage, "wall_clock_s": round(wall, 1), "seed": cfg["seed"], "source": str(src)})
    dst.parent.mkdir(parents=True, exist_ok=True)
    # A PPO run's checkpoint holds the optimiser too; an imitation student (planner.imitation) only the model.
    weights = d["ppo"]["model"] if "ppo" in d else d["model"]
    torch.save({"model": weights, "iteration": d["iteration"]}, dst)
    if (src.parent / "config.json").resolve() != (dst.parent / "config.json").resolve():
        shutil.copyfile(src.parent / "config.json", dst.parent / "config.json")
    meta: dict[str, Any] = {
        "command": command,
        "seed": cfg["seed"],
        "iteration": int(d["iteration"]),
        "wall_clock_s": wall,
        "env_steps": int(d["iteration"]) * cfg["num_workers"] * cfg["envs_per_worker"] * cfg["num_steps_per_env"],
        "machine": f"{platform.machine()} CPU, {torch.get_num_threads()} torch threads, 2 cores (shared)",
        "source": str(src),
    }
    if stages:
        meta["stages"] = stages
        meta["wall_clock_total_s"] = round(sum(float(s["wall_clock_s"]) for s in stages), 1)
        meta["wall_clock_s_note"] = (
            "wall_clock_s is the last stage; wall_clock_total_s is from scratch to this checkpoint"
        )
    (dst.parent / "planner.json").write_text(json.dumps(meta, indent=2) + "\n")
    return meta


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("src", type=Path)
    p.add_argument("dst", type=Path)
    p.add_argument("--command", required=True, help="the command that produced SRC, recorded verbatim")
    p.add_argument("--stage", default=None, help="append this stage to the chain in --prior")
    p.add_argument("--prior", type=Path, default=None, help="planner.json holding the chain so far (default: DST's)")
    p.add_argument(
        "--stage-wall-s", type=float, default=None, help="this stage's wall-clock, if SRC does not record it"
    )
    a = p.parse_args(argv)
    print(json.dumps(export(a.src, a.dst, a.command, a.stage, a.prior, a.stage_wall_s), indent=2))


if __name__ == "__main__":
    main()
