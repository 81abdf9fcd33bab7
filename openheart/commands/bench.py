"""``openheart bench controller|step-response|low-level|transport``: benchmarks that print one JSON object.

Each benchmark's code lives beside what it measures; this module only wires
the CLI (``controllers.bench`` and ``openheart.services.bench``).
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks (print one JSON object)")
    bsub = p.add_subparsers(dest="bench_command", metavar="BENCHMARK", required=True)

    c = bsub.add_parser("controller", help="whole-body QP: timing, tracking, falls, pull")
    c.add_argument("--json", action="store_true", help="print one JSON object only")
    c.add_argument("--quick", action="store_true", help="short run (<= 60 s)")
    c.add_argument("--episodes", type=int, default=None, help="random-command episodes (default 100, quick 3)")
    c.add_argument("--seed", type=int, default=0)
    c.set_defaults(handler=_controller)

    s = bsub.add_parser("step-response", help="whole-body QP: how fast the trunk follows base-velocity steps")
    s.add_argument("--json", action="store_true", help="print one JSON object only")
    s.set_defaults(handler=_step_response)

    lo = bsub.add_parser(
        "low-level", help="one low level alone on random EE and base-velocity commands: falls, tracking, step time"
    )
    lo.add_argument("--low-level", default="learned", choices=("qp", "learned", "pd"))
    lo.add_argument("--checkpoint", type=Path, default=None, help="learned: a checkpoint (default: the committed one)")
    lo.add_argument("--walk", action="store_true", help="random base velocities too (a quarter of segments stand)")
    lo.add_argument("--episodes", type=int, default=10)
    lo.add_argument("--episode-s", type=float, default=6.0)
    lo.add_argument("--seed", type=int, default=0)
    lo.add_argument("--json", action="store_true", help="print one JSON object only")
    lo.set_defaults(handler=_low_level)

    t = bsub.add_parser("transport", help="Zenoh latency and lockstep real-time factor")
    t.add_argument("--json", action="store_true", help="print one JSON object only")
    t.add_argument("--quick", action="store_true", help="short run")
    t.add_argument("--seed", type=int, default=0)
    t.set_defaults(handler=_transport)


def _controller(args: argparse.Namespace) -> int:
    from controllers.bench import run

    return run(args)


def _step_response(args: argparse.Namespace) -> int:
    from controllers.bench import run_step_response

    return run_step_response(args)


def _low_level(args: argparse.Namespace) -> int:
    from controllers.bench import run_low_level

    return run_low_level(args)


def _transport(args: argparse.Namespace) -> int:
    from openheart.services.bench import run

    return run(args)
