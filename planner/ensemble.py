"""Combine several students of one DAgger run into one planner that averages their actions.

The rounds of a :mod:`planner.imitation` run refit only the actor, so their students share
normaliser, history encoder, ArtIEst and critic. This writes one checkpoint whose actor is
:class:`planner.networks.MeanOfActors` over the students' actors (``actor_members`` in the
config beside it): every step it feeds the same actor input to each and commands the mean
action. It loads and runs as any planner checkpoint. Unlike :mod:`planner.average`, which
averages weights, the members stay the policies they were fitted as.

``python -m planner.ensemble runs/dagger_bank_fresh/round_{10,11,12}/student.pt runs/ens/student.pt``
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import torch

from openheart.errors import ConfigError
from planner.average import ACTOR_PREFIX, load_students, students_cli
from planner.config import load_config, save_config

MEMBER_PREFIX = ACTOR_PREFIX + "members."


def ensemble_students(srcs: list[Path], dst: Path) -> dict[str, object]:
    """Write to ``dst`` a student whose actor averages the actions of ``srcs``' actors, with
    everything else and ``config.json`` (``actor_members`` set) from the first."""
    states = load_students(srcs)
    cfg = load_config(srcs[0].parent / "config.json")
    if cfg.model.actor_members != 1 or any(k.startswith(MEMBER_PREFIX) for k in states[0]):
        raise ConfigError(f"{srcs[0]}: already an ensemble; combine single-actor students")
    first = states[0]
    out = {k: v for k, v in first.items() if not k.startswith(ACTOR_PREFIX)}
    for i, sd in enumerate(states):
        for k, v in sd.items():
            if k.startswith(ACTOR_PREFIX):
                out[f"{MEMBER_PREFIX}{i}.{k[len(ACTOR_PREFIX) :]}"] = v.clone()
    dst.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"model": out, "iteration": 0}, dst)
    model_cfg = dataclasses.replace(cfg.model, actor_members=len(srcs))
    save_config(dataclasses.replace(cfg, model=model_cfg), dst.parent / "config.json")
    return {"students": [str(s) for s in srcs], "dst": str(dst), "actor_members": len(srcs)}


def main(argv: list[str] | None = None) -> None:
    students_cli(ensemble_students, __doc__, argv)


if __name__ == "__main__":
    main()
