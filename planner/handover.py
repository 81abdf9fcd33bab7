"""Which phase does the student lose? Hand the episode over between student and teacher.

``python -m planner.handover --drivers student teacher student-then-teacher teacher-then-student
--envs 24 --seeds 5 6 --json``

On the training environment (:class:`planner.env.OpeningEnv`, the idealised tracker, the training
objects, the paper's start distribution) with the state-feedback teacher's labels on
(``EnvConfig.teacher_labels``), one episode per env is run with each driver:

* ``student``: the actor's mean action throughout;
* ``teacher``: the teacher's label throughout;
* ``student-then-teacher``: the student until the teacher, reading the state, first counts the
  handle as held (its ``pull`` mode), the teacher from there on;
* ``teacher-then-student``: the other way round;
* ``student-teacher-gripper``: the student's EE and base commands with the teacher's gripper.

Success then splits the student's shortfall between the approach and grasp, and the pull. Each
step (until its env's first episode ends) also records the squared error of the student's action
against the teacher's label, per action dimension and teacher mode: what the student does
differently, where.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path
from typing import Any

import numpy as np
import torch

from openheart.errors import ConfigError
from planner.articulated import list_objects
from planner.env import BatchEnv
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner

DRIVERS = ("student", "teacher", "student-then-teacher", "teacher-then-student", "student-teacher-gripper")
ACTION_NAMES = ("ee_x", "ee_y", "ee_z", "ee_rx", "ee_ry", "ee_rz", "vx", "vy", "wz", "gripper")


def run(checkpoint: Path, driver: str, envs: int, seed: int, episode_s: float | None = None) -> dict[str, Any]:
    """One episode in each of ``envs`` training envs with ``driver`` (see the module doc);
    ``episode_s``: a shorter episode than the training env's 15 s (tests)."""
    if driver not in DRIVERS:
        raise ConfigError(f"unknown driver {driver!r}; choose from {', '.join(DRIVERS)}")
    if envs < 1:
        raise ConfigError(f"envs must be >= 1, got {envs}")
    p = LearnedPlanner.from_checkpoint(checkpoint)
    cfg = dataclasses.replace(p.cfg.env, teacher_labels=True)
    if episode_s is not None:
        cfg = dataclasses.replace(cfg, episode_s=episode_s)
    env = BatchEnv(list_objects("train"), cfg, envs, seed)
    obs = env.reset()
    held = np.zeros(envs, bool)
    finished = np.zeros(envs, bool)
    outcome: list[dict[str, Any] | None] = [None] * envs
    sq_err: dict[str, list[np.ndarray]] = {}
    for _ in range(cfg.max_steps):
        labels = env.labels()
        assert labels is not None
        label = labels[0]
        with torch.no_grad():
            actor_in, _, _, _ = p.model.features(torch.from_numpy(p.hold_frozen(obs)))
            mean = p.model.actor(actor_in).numpy()
        for i, e in enumerate(env.envs):
            assert e.teacher is not None
            held[i] |= e.teacher.mode == "pull"
            if not finished[i]:
                sq_err.setdefault(e.teacher.mode, []).append((np.clip(mean[i], -1.0, 1.0) - label[i]) ** 2)
        teacher_drives = {
            "student": np.zeros(envs, bool),
            "teacher": np.ones(envs, bool),
            "student-then-teacher": held,
            "teacher-then-student": ~held,
            "student-teacher-gripper": np.zeros(envs, bool),
        }[driver]
        action = np.where(teacher_drives[:, None], label, mean)
        if driver == "student-teacher-gripper":
            action[:, 9] = label[:, 9]
        nobs, _, done, _, _ = env.step(action)
        for i in np.flatnonzero(done):
            if not finished[i]:
                finished[i] = True
                outcome[i] = env.envs[i].last_episode
            held[i] = False
        obs = nobs
        if finished.all():
            break
    eps = [o for o in outcome if o is not None]
    return {
        "driver": driver,
        "seed": seed,
        "episodes": len(eps),
        "successes": int(sum(o["success"] for o in eps)),
        "by_direction": _by_direction(eps),
        "label_mse_by_mode": {
            mode: {
                "steps": len(v),
                "mse": float(np.mean(v)),
                **dict(zip(ACTION_NAMES, np.mean(v, 0).round(5).tolist())),
            }
            for mode, v in sorted(sq_err.items())
        },
    }


def _by_direction(eps: list[dict[str, Any]]) -> dict[str, list[int]]:
    out: dict[str, list[int]] = {}
    for o in eps:
        s = out.setdefault(str(o["direction"]), [0, 0])
        s[0] += int(o["success"])
        s[1] += 1
    return dict(sorted(out.items()))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m planner.handover", description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", type=Path, default=DEFAULT_CHECKPOINT)
    ap.add_argument("--drivers", nargs="+", default=list(DRIVERS), choices=DRIVERS)
    ap.add_argument("--envs", type=int, default=24, help="envs (one episode each) per driver and seed")
    ap.add_argument("--seeds", type=int, nargs="+", default=[5, 6])
    ap.add_argument("--json", action="store_true", help="one JSON line per driver and seed, then the totals")
    a = ap.parse_args(argv)
    rows = [run(a.checkpoint, d, a.envs, s) for d in a.drivers for s in a.seeds]
    totals = {
        d: [sum(r["successes"] for r in rows if r["driver"] == d), sum(r["episodes"] for r in rows if r["driver"] == d)]
        for d in a.drivers
    }
    if a.json:
        for r in rows:
            print(json.dumps(r))
        print(json.dumps({"totals": totals}))
        return
    for d, (s, n) in totals.items():
        print(f"{d:24s} {s:3d} / {n:3d} = {s / max(n, 1):.3f}")


if __name__ == "__main__":
    main()
