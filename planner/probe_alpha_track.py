"""Where is the articulation estimate wrong on the full stack, and what would a tracker mend?

``python -m planner.probe_alpha_track --split test --episodes 2 --workers 2 --json``

The committed planner runs as ``openheart eval`` runs it (its actor fed ArtIEst's own alpha, the
pull assist on, the QP's base-velocity range, the same seeds: the outcomes are the eval's), and
beside it, read out at every step without changing what the actor sees, two
:class:`planner.alpha_track.AlphaTracker` estimates:

* ``tracker``: the deployable one (``openheart eval --alpha-track``): ArtIEst's alpha snapped
  onto the perceived object's five possible joints, carried round the hinge by the EE;
* ``tracker_identified``: the deployable tracker that also names the joint from the held EE's
  path (``AlphaTrackConfig.identify_m``, ``--identify-m``): once the EE, holding, has moved that
  far, the joint whose path fits it best replaces the snap's;
* ``tracker_true_joint``: the tracker's angles, on the object's own joint (an oracle for the kind
  of joint only): what is left once the joint is named right is the angle the EE does not see.

Each is measured as ``openheart eval`` measures ArtIEst (the direction error against the GT
alpha, by phase: before the first contact, during a contact, after a touch), and the after
phase also by how far the part is open then (closed, below a third, at least a third):
a part the EE let go of may have sprung back shut, swung further, or stayed. ``joint_right``:
the share of the steps on which each tracker takes the object's own joint.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from openheart.contracts import Command, ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.evaluation import StepView, angle_between, episode_seed, run_episode
from planner.alpha_track import AlphaTrackConfig, AlphaTracker, joint_of_direction

#: ``--identify-m``'s default [m].
IDENTIFY_M = 0.06

PHASES = ("before", "during", "after")
#: The estimates compared, in each row's order.
ESTIMATES = ("artiest", "tracker", "tracker_identified", "tracker_true_joint")
#: The trackers whose joint choice ``joint_right`` counts.
TRACKERS = ("tracker", "tracker_identified")
#: Bins of the after phase by the part's open fraction: [lo, hi).
AFTER_BINS = ((0.0, 0.05), (0.05, 0.33), (0.33, np.inf))


class TrackerReadout:
    """A learned planner whose actor sees ArtIEst's own alpha, with the tracker read beside it.

    ``act`` records, per step, the tracker's alpha, the identifying tracker's, the tracker's on
    ``joint`` (world frame), and the joint each tracker took; everything else is the wrapped
    planner's.
    """

    def __init__(self, planner: Any, joint: int, identify_m: float = IDENTIFY_M) -> None:
        self.planner = planner
        self.joint = joint
        self.tracker = AlphaTracker()
        self.identifier = AlphaTracker(AlphaTrackConfig(identify_m=identify_m))
        self.tracked_w: list[np.ndarray] = []
        self.identified_w: list[np.ndarray] = []
        self.true_joint_w: list[np.ndarray] = []
        self.joints: list[tuple[int, int]] = []

    def __getattr__(self, name: str) -> Any:
        return getattr(self.planner, name)

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        self.planner.reset(state, perception, seed)
        for t in (self.tracker, self.identifier):
            t.reset(perception.handle_corners_world, perception.panel_corners_world, state.base_pos_world[:2])
        self.tracked_w, self.identified_w, self.true_joint_w, self.joints = [], [], [], []

    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        from openheart.rotations import quat_to_matrix
        from planner.policy import tracked_alpha

        p = self.planner
        obs = p.observation(state, perception)
        rot = quat_to_matrix(state.base_quat_xyzw)
        tracked = tracked_alpha(self.tracker, state)
        identified = tracked_alpha(self.identifier, state)

        def readout(art: Any, g: dict[str, Any]) -> Any:
            self.tracked_w.append(rot @ tracked(art, g))
            self.identified_w.append(rot @ identified(art, g))
            self.true_joint_w.append(self.tracker.joint_alpha_w(self.joint))
            self.joints.append((self.tracker.joint, self.identifier.joint))
            return art.alpha_mix

        return p.send(p.decide(obs, alpha=readout), state)


@dataclass(frozen=True)
class Row:
    """One planner step: its phase, the part's open fraction, each estimate's error [rad], and
    whether each of :data:`TRACKERS` took the object's own joint."""

    phase: str
    open_fraction: float
    errors: tuple[float, ...]
    joint_right: tuple[bool, ...]


def probe_episode(
    split: str, index: int, episode: int, seed: int = 0, identify_m: float = IDENTIFY_M
) -> tuple[str, int, bool, list[Row]]:
    """(object name, episode, success, the rows of every step) of one eval episode."""
    import torch

    from planner.articulated import list_objects
    from planner.policy import DEFAULT_CHECKPOINT, QP_BASE_VEL_LIMIT, LearnedPlanner
    from planner.pull_assist import PullAssist

    torch.set_num_threads(1)
    obj = list_objects(split)[index]
    learned = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT, base_vel_limit=QP_BASE_VEL_LIMIT)
    learned.pull_assist = PullAssist()
    joint = joint_of_direction(obj.opening_direction)
    planner = TrackerReadout(learned, joint, identify_m)
    views: list[StepView] = []
    res = run_episode(obj, planner, "qp", episode_seed(seed, index, episode), on_step=views.append)  # type: ignore[arg-type]
    if len(views) != len(planner.tracked_w):
        raise RuntimeError(f"{obj.name}: {len(views)} steps measured, {len(planner.tracked_w)} read out")
    rows = []
    for v, trk, idf, tj, js in zip(
        views, planner.tracked_w, planner.identified_w, planner.true_joint_w, planner.joints, strict=True
    ):
        truth = v.base_rot @ v.truth_b
        est = v.base_rot @ v.estimate_b
        errors = tuple(angle_between(e, truth) for e in (est, trk, idf, tj))
        rows.append(Row(v.phase, v.open_fraction, errors, tuple(j == joint for j in js)))
    return obj.name, episode, res.success, rows


def _means(rows: list[Row]) -> dict[str, float | None]:
    if not rows:
        return dict.fromkeys(ESTIMATES)
    e = np.array([r.errors for r in rows])
    return {name: float(e[:, i].mean()) for i, name in enumerate(ESTIMATES)}


def _joint_right(rows: list[Row]) -> dict[str, float | None]:
    if not rows:
        return dict.fromkeys(TRACKERS)
    j = np.array([r.joint_right for r in rows], dtype=float)
    return {name: float(j[:, i].mean()) for i, name in enumerate(TRACKERS)}


def summarize(rows: list[Row]) -> dict[str, Any]:
    """Share of the steps and mean error of each estimate, per phase, over the episode, and in
    the after phase per open-fraction bin."""
    out: dict[str, Any] = {"steps": len(rows), "entire": _means(rows), "joint_right": {"entire": _joint_right(rows)}}
    for phase in PHASES:
        sel = [r for r in rows if r.phase == phase]
        out[phase] = {"share": len(sel) / max(len(rows), 1), **_means(sel)}
        out["joint_right"][phase] = _joint_right(sel)
    after = [r for r in rows if r.phase == "after"]
    out["after_by_open_fraction"] = {
        f"[{lo:g}, {hi:g})": {
            "share_of_after": sum(lo <= r.open_fraction < hi for r in after) / max(len(after), 1),
            **_means([r for r in after if lo <= r.open_fraction < hi]),
        }
        for lo, hi in AFTER_BINS
    }
    return out


def _job(job: tuple[str, int, int, int, float]) -> tuple[str, int, bool, list[Row]]:
    return probe_episode(*job)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m planner.probe_alpha_track", description=__doc__.split("\n")[0])
    ap.add_argument("--split", choices=("train", "test"), default="test")
    ap.add_argument("--episodes", type=int, default=2, help="episodes per object (the eval's first ones)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument(
        "--identify-m", type=float, default=IDENTIFY_M, help="tracker_identified's AlphaTrackConfig.identify_m [m]"
    )
    ap.add_argument("--json", action="store_true", help="one line of JSON, no progress bar")
    ap.add_argument("--out", type=Path, default=None, help="also write the summary here")
    a = ap.parse_args(argv)
    if a.episodes < 1 or a.workers < 1:
        raise SystemExit("--episodes and --workers must be at least 1")
    try:
        AlphaTrackConfig(identify_m=a.identify_m)  # a bad --identify-m fails here, not in a worker
    except ConfigError as e:
        raise SystemExit(f"--identify-m: {e}") from e
    from multiprocessing import get_context

    from tqdm import tqdm

    from planner.articulated import list_objects

    jobs = [(a.split, i, e, 0, a.identify_m) for i in range(len(list_objects(a.split))) for e in range(a.episodes)]
    t0 = time.time()
    results = []
    with get_context("spawn").Pool(a.workers) as pool:
        for r in tqdm(pool.imap_unordered(_job, jobs), total=len(jobs), disable=a.json, unit="episode"):
            results.append(r)
    results.sort(key=lambda r: (r[0], r[1]))
    rows = [row for r in results for row in r[3]]
    out = {
        "split": a.split,
        "identify_m": a.identify_m,
        "episodes": len(results),
        "success_rate": sum(r[2] for r in results) / len(results),
        **summarize(rows),
        "per_episode": [{"object": n, "episode": e, "success": s, **_means(rs)} for n, e, s, rs in results],
        "wall_s": time.time() - t0,
    }
    text = json.dumps(out, indent=None if a.json else 2)
    if a.out is not None:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(json.dumps(out, indent=2))
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
