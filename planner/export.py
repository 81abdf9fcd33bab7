"""Export a training checkpoint as the small, committed planner (weights + config + provenance).

``python -m planner.export RUN_DIR/model_N.pt planner/checkpoints/planner.pt --command "..."``
writes ``planner.pt`` (model weights only), ``config.json`` and ``planner.json`` (the command,
seed, iteration, wall-clock and the machine that produced it).
"""

from __future__ import annotations

import argparse
import json
import platform
import shutil
from pathlib import Path

import torch


def export(src: Path, dst: Path, command: str) -> dict:
    d = torch.load(src, map_location="cpu", weights_only=False)
    dst.parent.mkdir(parents=True, exist_ok=True)
    # A PPO run's checkpoint holds the optimiser too; an imitation student (planner.imitation) only the model.
    weights = d["ppo"]["model"] if "ppo" in d else d["model"]
    torch.save({"model": weights, "iteration": d["iteration"]}, dst)
    shutil.copyfile(src.parent / "config.json", dst.parent / "config.json")
    cfg = json.loads((src.parent / "config.json").read_text())
    meta = {
        "command": command,
        "seed": cfg["seed"],
        "iteration": int(d["iteration"]),
        "wall_clock_s": float(d.get("extra", {}).get("wall_s", 0.0)),
        "env_steps": int(d["iteration"]) * cfg["num_workers"] * cfg["envs_per_worker"] * cfg["num_steps_per_env"],
        "machine": f"{platform.machine()} CPU, {torch.get_num_threads()} torch threads, 2 cores (shared)",
        "source": str(src),
    }
    (dst.parent / "planner.json").write_text(json.dumps(meta, indent=2))
    return meta


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("src", type=Path)
    p.add_argument("dst", type=Path)
    p.add_argument("--command", required=True)
    a = p.parse_args()
    print(json.dumps(export(a.src, a.dst, a.command), indent=2))
