"""Put one checkpoint's ArtIEst into another's planner, everything else unchanged.

ArtIEst candidates are best compared on identical trajectories. A student evaluated with
``openheart eval --oracle-alpha`` acts on the true alpha, so its episodes do not depend on its
ArtIEst, whose readouts (``artiest_err_*``) the eval still reports. Grafting each candidate's
ArtIEst into that student and evaluating it with ``--oracle-alpha`` measures every candidate on
the same episodes, the opening phase included (docs/planner.md, "Stage 24")::

    python -m planner.graft_artiest planner/checkpoints/oracle_alpha/student.pt CANDIDATE.pt runs/g/planner.pt
    openheart eval --checkpoint runs/g/planner.pt --oracle-alpha --split test --episodes 3 --workers 2 --json
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path

import torch

from planner.config import save_config


def graft(student: Path, artiest_from: Path, dst: Path) -> dict[str, str]:
    """Write ``dst`` (and its config.json): ``student``'s weights with ``artiest_from``'s ArtIEst
    (and its ``artiest_frame``/``artiest_mode``/widths). Refuses to write into either source's
    directory (their config.json)."""
    from openheart.errors import ConfigError
    from planner.networks import PlannerModel
    from planner.policy import LearnedPlanner

    if dst.parent.resolve() in (student.parent.resolve(), artiest_from.parent.resolve()):
        raise ConfigError(f"{dst}: write the grafted planner to a directory of its own")
    s, a = LearnedPlanner.from_checkpoint(student), LearnedPlanner.from_checkpoint(artiest_from)
    if s.model.layout != a.model.layout:
        raise ConfigError(f"{artiest_from}: its observation layout differs from {student}'s")
    keys = ("artiest_mode", "artiest_frame", "artiest_hidden", "gate_hidden")
    model_cfg = replace(s.cfg.model, **{k: getattr(a.cfg.model, k) for k in keys})
    cfg = replace(s.cfg, model=model_cfg)
    model = PlannerModel(model_cfg, s.model.layout)
    state = {k: v for k, v in s.model.state_dict().items() if not k.startswith("artiest.")}
    state |= {k: v for k, v in a.model.state_dict().items() if k.startswith("artiest.")}
    model.load_state_dict(state)
    dst.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"model": model.state_dict(), "extra": {"grafted_artiest": str(artiest_from)}}, dst)
    save_config(cfg, dst.parent / "config.json")
    return {
        "student": str(student),
        "artiest_from": str(artiest_from),
        "dst": str(dst),
        "artiest_frame": cfg.model.artiest_frame,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("student", type=Path, help="checkpoint whose actor, critic, VAE and normaliser are kept")
    p.add_argument("artiest_from", type=Path, help="checkpoint whose ArtIEst is taken")
    p.add_argument("dst", type=Path, help="where to write the result (a directory of its own)")
    a = p.parse_args(argv)
    print(json.dumps(graft(a.student, a.artiest_from, a.dst)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
