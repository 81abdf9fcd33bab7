"""``openheart demo``: the main job of the README's first command."""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="run the showcase episode and write pictures/videos")
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder")
    p.add_argument("--seconds", type=float, default=3.0, help="simulated duration [s]")
    p.set_defaults(handler=_demo)


def _demo(args: argparse.Namespace) -> int:
    import numpy as np

    from openheart.render import Renderer, write_png
    from openheart.standing import JointPD, standing_targets
    from openheart.world import World
    from robots.loaders import standing_configuration

    world = World()
    q0 = standing_configuration()
    world.set_q_pinocchio(q0)
    pd = JointPD.default()
    target = standing_targets()
    heights = []
    for _ in range(int(args.seconds / world.dt_s)):
        world.apply_torques(pd.torques(world, target))
        world.step()
        heights.append(world.base_height_m())
    with Renderer(world.model, 960, 720) as r:
        r.look_at(world.data.xpos[world.idx.base_body] + np.array([0.1, 0, 0.05]), distance=1.6)
        png = write_png(args.out / "demo_stand.png", r.frame(world.data))
    summary = {
        "image": str(png),
        "seconds": args.seconds,
        "base_height_nominal_m": float(q0[2]),
        "base_height_final_m": heights[-1],
    }
    print(json.dumps(summary))
    return 0
