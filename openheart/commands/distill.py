"""``openheart distill``: train the learned low level from an expert (DAgger)."""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict, replace
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("distill", help="train the learned low level by imitating the whole-body QP (DAgger)")
    p.add_argument("--expert", default="qp", choices=("qp", "pd"), help="expert low level")
    p.add_argument("--iterations", type=int, default=8)
    p.add_argument("--episodes", type=int, default=4, help="episodes per iteration")
    p.add_argument("--episode-s", type=float, default=6.0)
    p.add_argument("--walk", action="store_true", help="random base velocities too")
    p.add_argument("--stand-share", type=float, default=0.25, help="with --walk: the share of segments that stand")
    p.add_argument("--epochs", type=int, default=40, help="fitting epochs per iteration")
    p.add_argument(
        "--gait-clock", action="store_true", help="the QP's trot clock, contacts and feet in the observation"
    )
    p.add_argument(
        "--swing-targets", action="store_true", help="the QP's swing-foot references as well (needs --gait-clock)"
    )
    p.add_argument("--beta-decay", type=float, default=0.75, help="the expert's share shrinks by this each iteration")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=None, help="checkpoint path (default: the committed one)")
    p.set_defaults(handler=_distill)


def _distill(args: argparse.Namespace) -> int:
    if args.swing_targets and not args.gait_clock:
        raise SystemExit("--swing-targets needs --gait-clock")
    from controllers.distill import DistillConfig, distill
    from controllers.learned import DEFAULT_CHECKPOINT, LearnedLowLevelConfig

    cfg = replace(
        DistillConfig(),
        expert=args.expert,
        iterations=args.iterations,
        episodes_per_iteration=args.episodes,
        episode_s=args.episode_s,
        walk=args.walk,
        stand_share=args.stand_share,
        epochs=args.epochs,
        beta_decay=args.beta_decay,
        net=LearnedLowLevelConfig.with_inputs(gait_clock=args.gait_clock, swing_targets=args.swing_targets),
        seed=args.seed,
    )
    result = distill(cfg, args.out or DEFAULT_CHECKPOINT)
    print(json.dumps(asdict(result)))
    return 0
