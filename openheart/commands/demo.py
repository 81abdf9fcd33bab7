"""``openheart demo``: the main job of the README's first command.

It launches the three services (simulator, whole-body QP controller, planner) as
separate processes over Zenoh, runs one door/drawer-opening episode in lockstep,
and writes the summary, an MP4 and a strip of keyframes.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

DEFAULT_OBJECT = "train_28_drawer_handle"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="open a drawer through the three services; write a video and pictures")
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder")
    p.add_argument("--object", default=DEFAULT_OBJECT, help="object name or path")
    p.add_argument("--seconds", type=float, default=10.0, help="simulated duration [s]")
    p.add_argument(
        "--planner",
        choices=("scripted", "learned"),
        default="learned",
        help="high level: the committed PPO checkpoint (default) or the scripted handle planner",
    )
    p.add_argument("--low-level", default="qp", help="qp (default) or learned")
    p.set_defaults(handler=_demo)


def _demo(args: argparse.Namespace) -> int:
    import imageio.v3 as iio
    import numpy as np

    from openheart.cli import main as cli_main
    from openheart.render import write_png

    out: Path = args.out
    run_dir = out / "demo"
    code = cli_main(
        [
            "run",
            "--object",
            args.object,
            "--seconds",
            str(args.seconds),
            "--planner",
            args.planner,
            "--low-level",
            args.low_level,
            "--out",
            str(run_dir),
            "--video",
        ]
    )
    if code != 0:
        return code
    summary = json.loads((run_dir / "summary.json").read_text())
    frames = iio.imread(run_dir / "video.mp4")
    picks = np.linspace(0, len(frames) - 1, 5).astype(int)
    strip = write_png(out / "demo_strip.png", np.concatenate([frames[i] for i in picks], axis=1))
    print(
        json.dumps(
            {
                "object": summary.get("object"),
                "success": summary.get("success"),
                "open_fraction_max": summary.get("open_fraction_max"),
                "fell": summary.get("fell"),
                "rtf": summary.get("rtf"),
                "video": str(run_dir / "video.mp4"),
                "strip": str(strip),
                "summary": str(run_dir / "summary.json"),
            }
        )
    )
    return 0
