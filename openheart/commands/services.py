"""``openheart sim | controller | planner | run``: the services and the one command that runs them all.

Zenoh settings come from ``--zenoh-config FILE`` (JSON5; default: peer mode on loopback,
multicast scouting off) with ``--listen`` / ``--connect`` / ``--zenoh-mode`` /
``--lease-ms`` on top. Without endpoints, the simulator listens on ``tcp/127.0.0.1:7447``
and the other services connect there.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

from openheart.keys import DEFAULT_ROBOT
from openheart.transport import ZenohSettings

log = logging.getLogger(__name__)


PULL_ASSIST_HELP = (
    "the learned planner lengthens a held pull's EE lead and turns it toward the way the handle moves "
    "(planner.pull_assist; on by default for --planner learned; --no-pull-assist: the actor's commands as they are)"
)


def _endpoints(text: str | None) -> tuple[str, ...] | None:
    if text is None:
        return None
    if text.strip().lower() == "none":
        return ()
    return tuple(e.strip() for e in text.split(",") if e.strip())


def _add_common(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("network")
    g.add_argument("--robot", default=DEFAULT_ROBOT, help="robot name: the key prefix openheart/<robot>/ (default go2)")
    g.add_argument("--zenoh-config", type=Path, default=None, help="Zenoh JSON5 configuration file")
    g.add_argument("--listen", default=None, help="comma-separated endpoints to listen on, or 'none'")
    g.add_argument("--connect", default=None, help="comma-separated endpoints to connect to, or 'none'")
    g.add_argument("--zenoh-mode", choices=("peer", "client", "router"), default=None)
    g.add_argument("--lease-ms", type=int, default=None, help="link lease [ms]: how soon a silent peer counts as gone")


def _settings(
    args: argparse.Namespace, default_listen: tuple[str, ...] | None, default_connect: tuple[str, ...] | None
) -> ZenohSettings:

    listen, connect = _endpoints(args.listen), _endpoints(args.connect)
    if listen is None and connect is None and args.zenoh_config is None:
        listen, connect = default_listen, default_connect
    return ZenohSettings(args.zenoh_config, listen, connect, args.zenoh_mode, args.lease_ms)


def register(sub: argparse._SubParsersAction) -> None:
    from openheart.planners import PLANNERS

    s = sub.add_parser("sim", help="simulator service: MuJoCo physics, publishes state and perception")
    s.add_argument("--clock", choices=("lockstep", "realtime"), default="lockstep", help="default clock of episodes")
    s.add_argument("--object", default=None, help="object to preload (a RESET names the episode's object)")
    s.add_argument(
        "--start", choices=("near", "paper"), default="near", help="start pose: near the object, or the paper's box"
    )
    s.add_argument("--peers", default="controller,planner", help="services that must be up before an episode starts")
    s.add_argument("--step-timeout", type=float, default=10.0, help="lockstep: longest wait for a joint command [s]")
    s.add_argument("--start-timeout", type=float, default=60.0, help="longest wait for the peers at episode start [s]")
    s.add_argument("--video", type=Path, default=None, help="write an MP4 of each episode")
    _add_common(s)
    s.set_defaults(handler=_sim)

    c = sub.add_parser("controller", help="controller service: low level at its rate, publishes joint commands")
    c.add_argument("--low-level", default="qp", help="qp (whole-body QP, default), learned, or pd (joint PD stand)")
    c.add_argument("--checkpoint", type=Path, default=None, help="learned low level's checkpoint")
    c.add_argument(
        "--command-timeout", type=float, default=10.0, help="lockstep: longest wait for a planner command [s]"
    )
    _add_common(c)
    c.set_defaults(handler=_controller)

    p = sub.add_parser("planner", help="planner service: 50 Hz commands from state and perception")
    p.add_argument("--planner", choices=PLANNERS, default="scripted")
    p.add_argument("--mode", choices=("stand", "reach", "handle"), default="handle", help="scripted planner's mode")
    p.add_argument("--checkpoint", type=Path, default=None, help="learned planner's checkpoint")
    p.add_argument("--pull-assist", action=argparse.BooleanOptionalAction, default=None, help=PULL_ASSIST_HELP)
    _add_common(p)
    p.set_defaults(handler=_planner)

    r = sub.add_parser("run", help="start sim, controller and planner, run one episode, stop them")
    r.add_argument("--object", default=None, help="object name or path (default: robot only)")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--seconds", type=float, default=5.0, help="episode length in sim time [s]")
    r.add_argument("--clock", choices=("lockstep", "realtime"), default="lockstep")
    r.add_argument("--start", choices=("near", "paper"), default="near")
    r.add_argument("--low-level", default="qp", help="qp (default), learned, or pd")
    r.add_argument("--low-level-checkpoint", type=Path, default=None)
    r.add_argument(
        "--planner",
        choices=PLANNERS,
        default=None,
        help="high level (default: the learned checkpoint with --object, the scripted planner without)",
    )
    r.add_argument("--mode", choices=("stand", "reach", "handle"), default="handle", help="scripted planner's mode")
    r.add_argument("--checkpoint", type=Path, default=None, help="learned planner's checkpoint")
    r.add_argument("--pull-assist", action=argparse.BooleanOptionalAction, default=None, help=PULL_ASSIST_HELP)
    r.add_argument("--out", type=Path, default=None, help="write summary.json (and logs/, video.mp4) here")
    r.add_argument("--video", action="store_true", help="record an MP4 (needs --out)")
    r.add_argument("--inprocess", action="store_true", help="run the same episode in this process, without Zenoh")
    r.add_argument(
        "--attach", action="store_true", help="drive services that are already running instead of starting them"
    )
    r.add_argument("--shutdown", action="store_true", help="with --attach: ask the services to exit afterwards")
    r.add_argument("--startup-timeout", type=float, default=120.0, help="longest wait for the services to come up [s]")
    r.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    _add_common(r)
    r.set_defaults(handler=_run)


def _sim(args: argparse.Namespace) -> int:
    from openheart.keys import Keys
    from openheart.services.runtime import run_service
    from openheart.services.sim import CLOCKS, SimService, SimServiceConfig
    from openheart.transport import DEFAULT_ENDPOINT, ZenohBus

    cfg = SimServiceConfig(
        clock=CLOCKS[args.clock],
        peers=tuple(x for x in args.peers.split(",") if x),
        start=args.start,
        step_timeout_s=args.step_timeout,
        start_timeout_s=args.start_timeout,
        video=args.video,
    )
    keys = Keys(args.robot)
    bus = ZenohBus(_settings(args, (DEFAULT_ENDPOINT,), ()))
    return run_service(lambda: SimService(bus, keys, cfg, args.object), bus)


def _controller(args: argparse.Namespace) -> int:
    from openheart.keys import Keys
    from openheart.lowlevel import make_low_level
    from openheart.services.controller import ControllerService
    from openheart.services.runtime import run_service
    from openheart.transport import DEFAULT_ENDPOINT, ZenohBus

    kwargs = {"checkpoint": args.checkpoint} if args.checkpoint is not None else {}

    def fresh_low_level():  # type: ignore[no-untyped-def]
        return make_low_level(args.low_level, **kwargs)

    low_level = fresh_low_level()  # fails now on a bad name or checkpoint, not at the first episode
    keys = Keys(args.robot)
    bus = ZenohBus(_settings(args, None, (DEFAULT_ENDPOINT,)))
    return run_service(lambda: ControllerService(bus, keys, low_level, fresh_low_level, args.command_timeout), bus)


def _pull_assist(name: str, pull_assist: bool | None) -> bool:
    """Whether the planner ``name`` gets the pull assist: on for the learned planner unless
    ``--no-pull-assist``; asked for the scripted planner, an error."""
    from openheart.errors import ConfigError

    if name == "scripted":
        if pull_assist:
            raise ConfigError("--pull-assist applies to --planner learned only")
        return False
    return pull_assist is not False


def _make_planner(name: str, mode: str, checkpoint: Path | None, pull_assist: bool | None = None):  # type: ignore[no-untyped-def]
    from openheart.planners import make_planner

    assist = _pull_assist(name, pull_assist)
    if name == "scripted":
        return make_planner("scripted", mode=mode)
    return make_planner(name, checkpoint=checkpoint, pull_assist=assist)


def _planner(args: argparse.Namespace) -> int:
    from openheart.keys import Keys
    from openheart.services.planner import PlannerService
    from openheart.services.runtime import run_service
    from openheart.transport import DEFAULT_ENDPOINT, ZenohBus

    planner = _make_planner(args.planner, args.mode, args.checkpoint, args.pull_assist)
    keys = Keys(args.robot)
    bus = ZenohBus(_settings(args, None, (DEFAULT_ENDPOINT,)))
    return run_service(lambda: PlannerService(bus, keys, planner), bus)


def _run(args: argparse.Namespace) -> int:
    from openheart.errors import ConfigError

    if args.video and args.out is None:
        raise ConfigError("--video needs --out DIR")
    if args.planner is None and not args.attach:
        # An object to open goes to the committed checkpoint; a robot-only run has no handle
        # for it to see, so the scripted planner stands or reaches. (With --attach the running
        # planner service is whatever it was started as.)
        args.planner = "learned" if args.object is not None else "scripted"
    if args.pull_assist is not None and args.attach:
        raise ConfigError("--pull-assist is set where the planner service starts; drop --attach")
    if not args.attach:
        args.pull_assist = _pull_assist(args.planner, args.pull_assist)
    if args.video and (args.inprocess or args.attach):
        raise ConfigError("--video is recorded by the simulator that `openheart run` starts; drop --inprocess/--attach")
    if args.inprocess:
        summary = _run_inprocess(args)
    elif args.attach:
        from openheart.services.launcher import attach, shutdown_all
        from openheart.transport import DEFAULT_ENDPOINT

        settings = _settings(args, (), (DEFAULT_ENDPOINT,))
        summary = attach(settings, args.robot, args.object, args.seed, args.seconds, args.clock, args.startup_timeout)
        if args.shutdown:
            shutdown_all(settings, args.robot)
    else:
        from openheart.services.launcher import RunRequest, StackConfig, run_stack

        stack = StackConfig(
            robot=args.robot,
            zenoh=_settings(args, None, None),
            low_level=args.low_level,
            planner=args.planner,
            planner_mode=args.mode,
            checkpoint=args.checkpoint,
            pull_assist=args.pull_assist,
            low_level_checkpoint=args.low_level_checkpoint,
            clock=args.clock,
            start=args.start,
            video=(args.out / "video.mp4").resolve() if args.video else None,
            log_dir=(args.out / "logs") if args.out is not None else None,
            verbose=args.verbose,
        )
        summary = run_stack(RunRequest(stack, args.object, args.seed, args.seconds, args.startup_timeout))
    summary["command"] = {
        k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items() if k not in ("handler",)
    }
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "summary.json").write_text(json.dumps(summary, indent=2))
    if args.json:
        print(json.dumps(summary))
    else:
        _print_summary(summary, args.out)
    from openheart.services.summary import ABORTED_BY_SIGNAL

    if summary.get("aborted") == ABORTED_BY_SIGNAL:
        # Ctrl-C reached the services before this process: the same exit as an interrupt here.
        print("openheart: interrupted", file=sys.stderr)
        return 130
    ok = summary.get("aborted") is None
    return 0 if ok else 1


def _run_inprocess(args: argparse.Namespace) -> dict:  # type: ignore[type-arg]
    from openheart.lowlevel import make_low_level
    from openheart.services.inprocess import Episode
    from openheart.services.simnode import SimNode

    kwargs = {"checkpoint": args.low_level_checkpoint} if args.low_level_checkpoint is not None else {}
    ep = Episode(
        SimNode(args.object),
        make_low_level(args.low_level, **kwargs),
        _make_planner(args.planner, args.mode, args.checkpoint, args.pull_assist),
    )
    ep.reset(args.seed, args.start)
    return ep.run(args.seconds).to_dict()


def _print_summary(s: dict, out: Path | None) -> None:  # type: ignore[type-arg]
    keys = (
        "object",
        "clock",
        "seed",
        "sim_s",
        "wall_s",
        "rtf",
        "fell",
        "base_height_final_m",
        "open_fraction_max",
        "success",
        "missed_deadlines",
        "rejected_messages",
        "aborted",
        "final_digest",
    )
    for k in keys:
        v = s.get(k)
        print(f"{k:>20}: {round(v, 4) if isinstance(v, float) else v}")
    if out is not None:
        print(f"{'summary':>20}: {out / 'summary.json'}")
