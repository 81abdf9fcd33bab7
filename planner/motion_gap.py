"""How does the actor's proprioception move on each low level? The motion gap between the
idealised tracker and the legged robot.

``python -m planner.motion_gap --objects 4 --episodes 1 --json``

The feedback teacher drives (so each episode reaches, grasps and pulls as a good policy would);
the actor's observation is built every step as the actor would see it, and its proprioception
(:data:`planner.observations.PROPRIO_GROUPS`) is recorded. Per low level and channel group the
report gives the standard deviation of the proprioception's change over each lag (the history
taps of ``ModelConfig.actor_history_lags`` read these, normalised), and the fraction of the change's
power above 1 Hz (the trot's band: a first-order lag has little there) with the frequency
where most of it lies. The ratio ``qp / ideal``
per group and lag says which channels the tracker moves unlike the legged robot.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from openheart.contracts import ObjectPerception, RobotState
from openheart.errors import ConfigError
from planner.observations import PROPRIO_GROUPS
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner

#: Lags [50 Hz steps] of the report (those of stage 20's history taps, and one step).
LAGS = (1, 5, 12, 24)
#: Power above this frequency [Hz] counts as the trot's band.
HIGH_BAND_HZ = 1.0


class _Recording(LearnedPlanner):
    """The learned planner, keeping the proprioception part of each observation."""

    rows: list[np.ndarray]
    _proprio: slice

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        super().reset(state, perception, seed)
        self.rows = []
        self._proprio = self.model.layout.slices()["proprio"]

    def observation(self, state: RobotState, perception: ObjectPerception) -> np.ndarray:
        obs = super().observation(state, perception)
        self.rows.append(obs[self._proprio].copy())
        return obs


def record(
    checkpoint: Path,
    low_level: str,
    objects: int,
    episodes: int,
    split: str,
    seed: int,
    tracker_set: tuple[str, ...] = (),
) -> list[np.ndarray]:
    """Per episode, the (steps, proprio) array the actor saw with the feedback teacher driving;
    ``tracker_set``: overrides of the idealised tracker's ``IdealConfig`` (``ideal`` only)."""
    from openheart.evaluation import episode_seed, run_episode
    from planner.articulated import list_objects
    from planner.imitation import DaggerPlanner

    objs = list_objects(split)
    if not 1 <= objects <= len(objs):
        raise ConfigError(f"--objects {objects}: between 1 and {len(objs)} for the {split} split")
    pick = np.linspace(0, len(objs) - 1, objects).round().astype(int)
    base = _Recording.from_checkpoint(checkpoint)
    assert isinstance(base, _Recording)
    planner = DaggerPlanner(base, beta=1.0, teacher="feedback")
    out = []
    for i in pick:
        for e in range(episodes):
            s = episode_seed(seed, int(i), e)
            run_episode(objs[int(i)], planner, low_level, s, tracker_set=tracker_set if low_level == "ideal" else ())
            out.append(np.asarray(base.rows))
    return out


def motion_stats(episodes: list[np.ndarray], dt_s: float = 0.02) -> dict[str, dict[str, float]]:
    """Per channel group: ``lagK`` the std of ``x_t - x_{t-K}`` (pooled over channels and
    episodes), ``high_band`` the fraction of the one-step change's power above
    :data:`HIGH_BAND_HZ`, ``peak_hz`` the frequency above it with the most of that power."""
    out: dict[str, dict[str, float]] = {}
    for name, sl in PROPRIO_GROUPS.items():
        row: dict[str, float] = {}
        for lag in LAGS:
            d = np.concatenate([x[lag:, sl] - x[:-lag, sl] for x in episodes if len(x) > lag])
            row[f"lag{lag}"] = float(np.sqrt(np.mean(d**2)))
        hi = tot = 0.0
        spectrum: dict[float, float] = {}
        for x in episodes:
            d = np.diff(x[:, sl], axis=0)
            p = np.abs(np.fft.rfft(d - d.mean(axis=0), axis=0)) ** 2
            f = np.fft.rfftfreq(len(d), dt_s)
            hi += float(p[f > HIGH_BAND_HZ].sum())
            tot += float(p.sum())
            # Power per 0.1 Hz bin, so episodes of other lengths pool.
            for fk, pk in zip(np.round(f, 1), p.sum(axis=1), strict=True):
                if fk > HIGH_BAND_HZ:
                    spectrum[float(fk)] = spectrum.get(float(fk), 0.0) + float(pk)
        row["high_band"] = hi / tot if tot > 0 else 0.0
        row["peak_hz"] = max(spectrum, key=lambda k: spectrum[k]) if hi > 0 else 0.0
        out[name] = row
    return out


def compare(ideal: dict[str, dict[str, float]], qp: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    """``qp / ideal`` per group and statistic (inf where the tracker's is 0)."""
    return {
        g: {k: (qp[g][k] / v if v > 0 else float("inf")) for k, v in ideal[g].items() if k.startswith("lag")}
        for g in ideal
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m planner.motion_gap", description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", type=Path, default=DEFAULT_CHECKPOINT, help="whose observation is recorded")
    ap.add_argument("--split", default="train", choices=("train", "test"))
    ap.add_argument("--objects", type=int, default=4, help="objects spread over the split")
    ap.add_argument("--episodes", type=int, default=1, help="episodes per object")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--low-levels", nargs="+", default=["ideal", "qp"], choices=("ideal", "qp"))
    ap.add_argument(
        "--tracker-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="override fields of the idealised tracker's IdealConfig, e.g. trot_sway_vel_mps=0.04,0.09",
    )
    ap.add_argument("--json", action="store_true", help="print the report as one JSON line")
    a = ap.parse_args(argv)
    ts = tuple(a.tracker_set)
    stats = {
        ll: motion_stats(record(a.checkpoint, ll, a.objects, a.episodes, a.split, a.seed, ts)) for ll in a.low_levels
    }
    report: dict[str, Any] = {"objects": a.objects, "episodes": a.episodes, "split": a.split, "stats": stats}
    if ts:
        report["tracker_set"] = list(ts)
    if "ideal" in stats and "qp" in stats:
        report["qp_over_ideal"] = compare(stats["ideal"], stats["qp"])
    if a.json:
        print(json.dumps(report))
        return
    for ll, s in stats.items():
        print(f"{ll}:")
        for g, row in s.items():
            print(f"  {g:14s} " + " ".join(f"{k}={v:.4g}" for k, v in row.items()))
    if "qp_over_ideal" in report:
        print("qp / ideal:")
        for g, row in report["qp_over_ideal"].items():
            print(f"  {g:14s} " + " ".join(f"{k}={v:.3g}" for k, v in row.items()))


if __name__ == "__main__":
    main()
