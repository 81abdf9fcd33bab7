"""Read ArtIEst's three estimates on the same pulls: where the error lies while an object opens.

The full-stack evaluation reports ``alpha_mix``'s error before and during the opening, on
episodes that depend on the planner that acts. This probe separates the two. One collector
(by default stage 23's student acting on the true alpha, which opens 0.66 of the test objects)
runs on the training tracker, so its episodes do not depend on the ArtIEst read; every
candidate checkpoint's ArtIEst then reads the same observations. For each it reports the
direction error of ``alpha_ext``, ``alpha_prop`` and ``alpha_mix`` while the object is opening
and while it is closed, and the belief gate's mean ``gamma`` in both.

With ``--tracking`` it also splits ``alpha_mix``'s error while opening by how far the part is
open, and reads it beside two references built from privileged facts: ``alpha_mix`` held at the
last closed step and carried through the opening by the handle's own displacement
(:func:`track_rotation`), which is what following the turning part from the closed-object
estimate would give, and the same from the true closed alpha (the reference's own error, from
the robot's turning and the SAFE handle centre). It also gives the share of closed rows whose
error passes 1 rad and 2 rad (a wrong kind of joint is about pi/2 off; a wrong hinge side, pi),
and which way those past 1 rad truly open and are read to open (down, up or lateral).

``python -m planner.probe_pulls planner/checkpoints/planner.pt --split test --json``
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import torch

from planner.hinge_anchor import REVOLUTE_RADIUS_MAX_M, HingeAnchor
from planner.networks import direction_error_rad
from planner.policy import ORACLE_STUDENT_CHECKPOINT

#: The grasp test of the ``anchored_line_settled`` row: the gripper closed this many steps.
SETTLE_STEPS = 10

#: Bands [lo, hi) of the open fraction in the ``--tracking`` readout (0.03: the opening mask's
#: threshold; 0.33: the success threshold).
OPEN_BANDS = ((0.03, 0.15), (0.15, 0.33), (0.33, 1.01))


def pulls(
    collector: Path, split: str, steps: int, seed: int, workers: int = 2, envs_per_worker: int = 24
) -> torch.Tensor:
    """Observations of ``steps`` steps per env of ``collector``'s actor on the true alpha (the
    sampling half of the envs draws from torch's generator, seeded with ``seed``)."""
    from planner.consolidate import collect
    from planner.policy import LearnedPlanner

    lp = LearnedPlanner.from_checkpoint(collector)
    torch.manual_seed(seed)
    return collect(lp.model, replace(lp.cfg, split=split), steps, workers, envs_per_worker, seed, oracle_alpha=True)


def read(checkpoint: Path, obs: torch.Tensor) -> dict[str, Any]:
    """The error [rad] of each estimate while opening and while closed, and the mean gate."""
    from planner.policy import LearnedPlanner

    model = LearnedPlanner.from_checkpoint(checkpoint).model
    est: dict[str, list[torch.Tensor]] = {"ext": [], "prop": [], "mix": [], "gamma": [], "opening": []}
    with torch.no_grad():
        for i in range(0, len(obs), 8192):
            _, _, art, g = model.features(obs[i : i + 8192])
            gt = g["raw_alpha_gt"]
            est["ext"].append(direction_error_rad(art.alpha_ext, gt))
            est["prop"].append(direction_error_rad(art.alpha_prop, gt))
            est["mix"].append(direction_error_rad(art.alpha_mix, gt))
            est["gamma"].append(art.gamma[:, 0])
            est["opening"].append(g["raw_opening_mask"][:, 0] > 0.5)
    cat = {k: torch.cat(v) for k, v in est.items()}
    opening = cat.pop("opening")
    out: dict[str, Any] = {"checkpoint": str(checkpoint)}
    for k, v in cat.items():
        name = "gamma" if k == "gamma" else f"{k}_err_rad"
        out[f"{name}_opening"] = float(v[opening].mean()) if opening.any() else float("nan")
        out[f"{name}_closed"] = float(v[~opening].mean()) if (~opening).any() else float("nan")
    out["opening_rows"], out["rows"] = int(opening.sum()), len(opening)
    return out


def track_rotation(
    alpha: torch.Tensor, handle_disp: torch.Tensor, opening: torch.Tensor, num_envs: int
) -> torch.Tensor:
    """``alpha`` (N, 3) held at each env's last closed row and carried through the opening.

    A revolute part turns about its axis, so the point ``closed handle centre + alpha`` stays
    put while the handle moves by ``handle_disp``; a held estimate shorter than
    :data:`REVOLUTE_RADIUS_MAX_M` becomes ``alpha_0 - handle_disp``. A longer (prismatic) one is
    kept. Rows are step-major over ``num_envs`` envs, as :func:`pulls` gives them; all vectors
    are in the base frame of each row (the robot's turning during the opening is not undone).
    """
    n = len(alpha)
    if n % num_envs:
        raise ValueError(f"{n} rows are not whole steps of {num_envs} envs")
    a, keep = alpha.reshape(n // num_envs, num_envs, 3), opening.reshape(n // num_envs, num_envs)
    held = a.clone()
    for t in range(1, len(a)):
        held[t] = torch.where(keep[t, :, None], held[t - 1], a[t])
    held = held.reshape(n, 3)
    revolute = held.norm(dim=-1, keepdim=True) < REVOLUTE_RADIUS_MAX_M
    return torch.where(revolute, held - handle_disp, held)


def anchored(
    groups: dict[str, torch.Tensor], alpha_mix: torch.Tensor, num_envs: int, mode: str = "point", settle_steps: int = 0
) -> torch.Tensor:
    """:class:`planner.hinge_anchor.HingeAnchor`'s alpha (its ``mode``) on step-major rows of
    ``num_envs`` envs (an env's episode starts where its history is one repeated frame, as after
    a reset)."""
    from planner.observations import HISTORY_LEN

    n = len(alpha_mix)
    hist = groups["raw_history"].reshape(n, HISTORY_LEN, -1)
    starts = (hist - hist[:, :1]).abs().amax(dim=(1, 2)) < 1e-7
    keys = ("raw_proprio", "raw_heading", "raw_ee_to_handle", "raw_safe_panel")
    anchor, out = HingeAnchor(num_envs, mode, settle_steps), []
    for i in range(0, n, num_envs):
        rows = slice(i, i + num_envs)
        anchor.reset(starts[rows])
        out.append(anchor({k: groups[k][rows] for k in keys}, alpha_mix[rows]))
    return torch.cat(out)


def direction_kind(alpha: torch.Tensor) -> list[str]:
    """(N,) ``"down"``, ``"up"`` or ``"lateral"`` for each alpha (base frame): the way the part
    opens (a prismatic joint's alpha points down, as a bottom-hinged flap's does)."""
    vertical = alpha[:, 2] / alpha.norm(dim=-1).clamp(min=1e-9)
    return ["down" if v < -0.7 else "up" if v > 0.7 else "lateral" for v in vertical.tolist()]


def tracking(checkpoint: Path, obs: torch.Tensor, num_envs: int) -> dict[str, Any]:
    """``alpha_mix``'s error [rad] while opening by open-fraction band, beside the references of
    :func:`track_rotation` (from ``alpha_mix`` and from the true alpha) and the deployable
    :class:`~planner.hinge_anchor.HingeAnchor` (``anchored``), over all rows as well; and the
    share of closed rows past 1 and 2 rad."""
    from planner.policy import LearnedPlanner

    model = LearnedPlanner.from_checkpoint(checkpoint).model
    with torch.no_grad():
        _, _, art, g = model.features(obs)
    gt, priv = g["raw_alpha_gt"], g["raw_privileged"]
    opening = g["raw_opening_mask"][:, 0] > 0.5
    # privileged: alpha (3), live handle centre - EE (3), open fraction, both fingers on the handle, ...
    disp = priv[:, 3:6] - g["raw_ee_to_handle"]  # live handle centre - closed handle centre
    open_frac, held = priv[:, 6], priv[:, 7] > 0.5
    revolute = (gt.norm(dim=-1) - 1.0).abs() > 1e-3
    estimates = {
        "mix": art.alpha_mix,
        "mix_tracked": track_rotation(art.alpha_mix, disp, opening, num_envs),
        "truth_tracked": track_rotation(gt, disp, opening, num_envs),
        "anchored": anchored(g, art.alpha_mix, num_envs),
        "anchored_line": anchored(g, art.alpha_mix, num_envs, "line"),
        "anchored_line_settled": anchored(g, art.alpha_mix, num_envs, "line", SETTLE_STEPS),
    }

    def mean(e: torch.Tensor, rows: torch.Tensor) -> float:
        return float(e[rows].mean()) if rows.any() else float("nan")

    out: dict[str, Any] = {"checkpoint": str(checkpoint)}
    errors = {name: direction_error_rad(est, gt) for name, est in estimates.items()}
    for name, e in errors.items():
        row: dict[str, Any] = {
            "all": float(e.mean()),
            "closed": mean(e, ~opening),
            "opening": mean(e, opening),
            "opening_revolute": mean(e, opening & revolute),
            "opening_prismatic": mean(e, opening & ~revolute),
            "opening_held": mean(e, opening & held),
            "opening_released": mean(e, opening & ~held),
        }
        for lo, hi in OPEN_BANDS:
            row[f"open_{lo:.2f}_{min(hi, 1.0):.2f}"] = mean(e, opening & (open_frac >= lo) & (open_frac < hi))
        out[f"{name}_err_rad"] = row
    closed_err = errors["mix"][~opening]
    out["closed_share_over_1rad"] = float((closed_err > 1.0).float().mean()) if len(closed_err) else float("nan")
    out["closed_share_over_2rad"] = float((closed_err > 2.0).float().mean()) if len(closed_err) else float("nan")
    wrong = closed_err > 1.0
    pairs = zip(direction_kind(gt[~opening][wrong]), direction_kind(art.alpha_mix[~opening][wrong]), strict=True)
    counts: dict[str, int] = {}
    for true_kind, read_kind in pairs:
        counts[f"{true_kind}->{read_kind}"] = counts.get(f"{true_kind}->{read_kind}", 0) + 1
    # Closed rows more than 1 rad off, by (true kind -> estimated kind), as shares of all closed rows.
    out["closed_over_1rad_by_kind"] = {k: v / max(len(closed_err), 1) for k, v in sorted(counts.items())}
    out["opening_rows_by_band"] = [int((opening & (open_frac >= lo) & (open_frac < hi)).sum()) for lo, hi in OPEN_BANDS]
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoints", type=Path, nargs="+", help="checkpoints whose ArtIEst to read")
    p.add_argument(
        "--collector",
        type=Path,
        default=ORACLE_STUDENT_CHECKPOINT,
        help="checkpoint whose actor pulls (on the true alpha)",
    )
    p.add_argument("--split", choices=("train", "test"), default="test")
    p.add_argument("--steps", type=int, default=750, help="steps per env (750: one 15 s episode)")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument(
        "--tracking",
        action="store_true",
        help="also read alpha_mix by open fraction beside references that follow the turning part",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    a = p.parse_args(argv)
    if a.steps < 1:
        p.error("--steps must be >= 1")
    for c in [a.collector, *a.checkpoints]:
        if not c.is_file():
            p.error(f"checkpoint not found: {c}")
    t0 = time.time()
    envs_per_worker = 24
    obs = pulls(a.collector, a.split, a.steps, a.seed, a.workers, envs_per_worker)
    out = {
        "collector": str(a.collector),
        "split": a.split,
        "steps_per_env": a.steps,
        "seed": a.seed,
        "read": [read(c, obs) for c in a.checkpoints],
    }
    if a.tracking:
        out["tracking"] = [tracking(c, obs, max(a.workers, 1) * envs_per_worker) for c in a.checkpoints]
    out["wall_s"] = time.time() - t0
    if a.json:
        print(json.dumps(out))
    else:
        for r in out["read"]:
            print(
                f"{r['checkpoint']}: opening ext/prop/mix {r['ext_err_rad_opening']:.3f} / "
                f"{r['prop_err_rad_opening']:.3f} / {r['mix_err_rad_opening']:.3f} rad, gamma "
                f"{r['gamma_opening']:.2f}; closed mix {r['mix_err_rad_closed']:.3f} rad, gamma {r['gamma_closed']:.2f}"
            )
        for r in out.get("tracking", []):
            bands = ", ".join(f"{k[5:]}: {v:.3f}" for k, v in r["mix_err_rad"].items() if k.startswith("open_"))
            tracked = ", ".join(
                f"{k[5:]}: {v:.3f}" for k, v in r["mix_tracked_err_rad"].items() if k.startswith("open_")
            )
            print(f"{r['checkpoint']}: alpha_mix by open fraction {bands}; carried by the handle {tracked}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
