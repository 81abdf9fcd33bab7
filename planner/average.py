"""Average the actor weights of several students of one DAgger run (stochastic weight averaging).

The rounds of a :mod:`planner.imitation` run refit one actor in sequence, each from the one
before, so their weights lie close together and their mean is itself a policy (Izmailov et al.,
"Averaging Weights Leads to Wider Optima and Better Generalization", 2018). Everything but the
actor (normaliser, history encoder, ArtIEst, critic) is held fixed by DAgger and must be equal in
every student; a student that differs there, or in shape, is refused.

``python -m planner.average runs/dagger_bank_fresh/round_{10,11,12}/student.pt runs/swa/student.pt``
"""

from __future__ import annotations

import argparse
import json
import pickle
import shutil
from collections.abc import Callable
from pathlib import Path

import torch

from openheart.errors import ConfigError

ACTOR_PREFIX = "actor."


def load_students(srcs: list[Path]) -> list[dict[str, torch.Tensor]]:
    """The model state of each student in ``srcs``, after checking that they differ in the
    actor's values only."""
    if len(srcs) < 2:
        raise ConfigError(f"combining students needs two or more, got {len(srcs)}")
    states = []
    for src in srcs:
        if not src.is_file():
            raise ConfigError(f"{src} not found")
        try:
            states.append(torch.load(src, map_location="cpu", weights_only=True)["model"])
        except (RuntimeError, KeyError, EOFError, pickle.UnpicklingError) as e:
            raise ConfigError(f"{src}: not a planner checkpoint ({e})") from e
    first = states[0]
    for src, sd in zip(srcs[1:], states[1:], strict=True):
        if sd.keys() != first.keys():
            raise ConfigError(f"{src}: its parameters are not {srcs[0]}'s")
        for k, v in sd.items():
            if v.shape != first[k].shape:
                raise ConfigError(f"{src}: {k} has shape {tuple(v.shape)}, {srcs[0]} {tuple(first[k].shape)}")
            if not k.startswith(ACTOR_PREFIX) and not torch.equal(v, first[k]):
                raise ConfigError(f"{src}: {k} differs from {srcs[0]}'s; only the actor may differ")
    return states


def average_students(srcs: list[Path], dst: Path) -> dict[str, object]:
    """Write to ``dst`` the first student with its actor weights replaced by the mean over
    ``srcs``; ``config.json`` is copied from beside the first."""
    states = load_students(srcs)
    first = states[0]
    out = {
        k: (torch.stack([sd[k].double() for sd in states]).mean(0).to(v.dtype) if k.startswith(ACTOR_PREFIX) else v)
        for k, v in first.items()
    }
    dst.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"model": out, "iteration": 0}, dst)
    config = srcs[0].parent / "config.json"
    if config.is_file() and config.resolve() != (dst.parent / "config.json").resolve():
        shutil.copyfile(config, dst.parent / "config.json")
    return {
        "students": [str(s) for s in srcs],
        "dst": str(dst),
        "actor_tensors": sum(k.startswith(ACTOR_PREFIX) for k in out),
    }


def students_cli(
    combine: Callable[[list[Path], Path], dict[str, object]], doc: str, argv: list[str] | None = None
) -> None:
    """``STUDENT.pt ... OUT.pt`` on the command line: ``combine`` the students into ``OUT.pt``
    and print its report (the CLI of this module and of :mod:`planner.ensemble`)."""
    p = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    p.add_argument("students", type=Path, nargs="+", help="student.pt files of one DAgger run, then the output path")
    a = p.parse_args(argv)
    if len(a.students) < 3:
        p.error("give two or more students and the output path")
    print(json.dumps(combine(a.students[:-1], a.students[-1])))


def main(argv: list[str] | None = None) -> None:
    students_cli(average_students, __doc__, argv)


if __name__ == "__main__":
    main()
