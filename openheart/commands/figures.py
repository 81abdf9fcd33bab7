"""``openheart figures``: the paper's figures of what the planner reads (planner.paper_figures)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "figures",
        help="the paper's ArtIEst error-transition and SAFE saliency figures, from episodes of the committed planner",
    )
    figs = p.add_subparsers(dest="figure", metavar="FIGURE", required=True)
    for name, what, default in (
        (
            "transition",
            "error of alpha_ext / alpha_prop / alpha_mix and the gate over an episode",
            "artiest_transition",
        ),
        ("saliency", "gradient of the action with respect to each SAFE point, over 100 steps", "saliency"),
    ):
        f = figs.add_parser(name, help=what)
        f.add_argument("--object", nargs="+", required=True, metavar="NAME", help="one column per object")
        f.add_argument(
            "--episode", type=int, default=0, help="the eval's episode index (its seed, as `openheart eval`)"
        )
        f.add_argument("--low-level", default="qp", choices=("qp", "ideal"), help="qp: the full stack (default)")
        f.add_argument("--episode-s", type=float, default=15.0, help="episode length [s]")
        f.add_argument("--out", type=Path, default=Path("out") / f"{default}.png", help="PNG (a JSON beside it)")
        if name == "saliency":
            f.add_argument(
                "--start-step",
                type=int,
                default=None,
                help="first step of the window (default: the 100 before the first touch)",
            )
            f.add_argument("--steps", type=int, default=100, help="steps accumulated")
        f.set_defaults(handler=_figure)
    g = figs.add_parser(
        "gate",
        help="ArtIEst's three estimates, its gate and the best possible gate, by phase, over a split (JSON)",
    )
    g.add_argument("--split", default="test", choices=("train", "test"))
    g.add_argument("--episodes", type=int, default=1, help="episodes per object (the eval's first ones)")
    g.add_argument("--low-level", default="qp", choices=("qp", "ideal"))
    g.add_argument("--workers", type=int, default=2)
    g.add_argument("--out", type=Path, default=None, help="also write the JSON here")
    g.set_defaults(handler=_gate)


def _gate(args: argparse.Namespace) -> int:
    from planner.paper_figures import split_summary

    report = split_summary(args.split, args.episodes, args.low_level, args.workers)
    text = json.dumps(report, indent=2, allow_nan=False)
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
    print(text)
    return 0


def _figure(args: argparse.Namespace) -> int:
    from planner.paper_figures import saliency_figure, transition_figure

    if args.episode < 0 or args.episode_s <= 0:
        raise SystemExit("--episode must be >= 0 and --episode-s > 0")
    if args.figure == "transition":
        report = transition_figure(args.object, args.out, args.episode, args.low_level, args.episode_s)
    else:
        if args.steps < 1:
            raise SystemExit("--steps must be >= 1")
        report = saliency_figure(
            args.object, args.out, args.episode, args.low_level, args.start_step, args.steps, args.episode_s
        )
        for row in report["episodes"]:  # the per-point lists stay in the JSON file
            row.pop("handle_saliency")
            row.pop("panel_saliency")
    print(json.dumps(report, indent=2))
    return 0
