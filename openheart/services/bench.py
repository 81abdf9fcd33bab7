"""``openheart bench transport``: Zenoh latency and the lockstep real-time factor, as one JSON object.

* ``cmd_latency_us_*``: planner -> controller, one way: a sender process publishes a
  :class:`~openheart.contracts.Command` every 20 ms (the planner's real rate, not a flood)
  stamped with ``time.monotonic()`` just before the put; this process (the controller's
  side: a session, an inbox, the codec) takes the difference once it has decoded it, while
  a second sender streams :class:`~openheart.contracts.RobotState` at 500 Hz into it, the
  traffic a controller receives. ``CLOCK_MONOTONIC`` is one clock for every process of a host.
* ``state_latency_us_*``: simulator -> controller, the 500 Hz states of the same run.
* ``cmd_idle_latency_us_*``: the commands alone, into a process that idles between them.
* ``lockstep_rtf``: the three services as processes (``openheart run``'s stack) in lockstep,
  robot standing under the low level; simulated seconds per wall second of the stepping
  loop. Two episodes with the same seed, whose final-state digests must agree.
* ``inprocess_rtf``: the same episode in this process (:mod:`openheart.services.inprocess`).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from typing import Any

import numpy as np

from openheart.contracts import Command, RobotState
from openheart.errors import ConfigError, MessageError
from openheart.messages import CommandCodec, StateCodec
from openheart.provenance import machine, versions
from openheart.transport import Inbox, ZenohBus, ZenohSettings

_KEY = "openheart/bench/{}"
#: Targets of the issue, next to what was measured.
TARGETS = {
    "cmd_latency_us_p50_max": 300.0,
    "cmd_latency_us_p99_max": 2000.0,
    "lockstep_rtf_min": 2.0,
    "inprocess_rtf_min": 5.0,
}


def _payload(kind: str) -> tuple[Any, Any]:
    if kind == "command":
        return CommandCodec(), Command.default()
    from robots.loaders import standing_configuration

    q = standing_configuration()
    return StateCodec(), RobotState(stamp_s=0.0, q=q, v=np.zeros(26))


def _send(kind: str, rate_hz: float, count: int, connect: str) -> None:
    """The sender process: ``count`` messages at ``rate_hz``, stamped with ``time.monotonic()``."""
    bus = ZenohBus(ZenohSettings(listen=(), connect=(connect,)))
    try:
        pub = bus.publisher(_KEY.format(kind))
        codec, msg = _payload(kind)
        time.sleep(1.0)  # let the link come up
        period = 1.0 / rate_hz
        t0 = time.monotonic()
        for i in range(count):
            wake = t0 + i * period
            now = time.monotonic()
            if wake > now:
                time.sleep(wake - now)
            m: Command | RobotState
            if kind == "command":
                m = Command(msg.ee_pos_m, msg.ee_quat_xyzw, msg.base_vel, False, seq=i, stamp_s=time.monotonic())
            else:
                m = RobotState(stamp_s=time.monotonic(), q=msg.q, v=msg.v, seq=i)
            pub(codec.encode(m))
        time.sleep(0.5)
    finally:
        bus.close()


def measure_latency(streams: dict[str, tuple[float, int]], warmup: int = 20) -> dict[str, Any]:
    """One-way latency [us] of message streams from sender processes to this one.

    Args:
        streams: kind (``command`` / ``state``) -> (rate [Hz], count); each kind has its own
            sender process, all run at once into one inbox, as the controller receives them.
    """
    from openheart.services.launcher import free_ports

    port = free_ports(1)[0]
    endpoint = f"tcp/127.0.0.1:{port}"
    bus = ZenohBus(ZenohSettings(listen=(endpoint,), connect=()))
    inbox = Inbox()
    kinds = list(streams)
    for tag, kind in enumerate(kinds):
        bus.subscribe(_KEY.format(kind), inbox, tag)
    decoders = [CommandCodec.decode if k == "command" else StateCodec.decode for k in kinds]
    procs = [
        subprocess.Popen(
            [sys.executable, "-m", "openheart.services.bench", "send", k, str(rate), str(n), endpoint],
            stdin=subprocess.DEVNULL,
        )
        for k, (rate, n) in streams.items()
    ]
    lat: list[list[float]] = [[] for _ in kinds]
    want = [n for _, n in streams.values()]
    try:
        deadline = time.monotonic() + 15.0 + max(n / rate for rate, n in streams.values())
        while any(len(x) < n for x, n in zip(lat, want)) and time.monotonic() < deadline:
            item = inbox.get(timeout_s=0.5)
            if item is None:
                if all(p.poll() is not None for p in procs):
                    break
                continue
            tag, payload = item
            try:
                m = decoders[tag](payload)
            except MessageError:
                continue
            lat[tag].append(time.monotonic() - m.stamp_s)
        for p in procs:
            p.wait(timeout=10)
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
        bus.close()
    out: dict[str, Any] = {}
    for kind, samples in zip(kinds, lat):
        us = np.array(samples[warmup:]) * 1e6
        if us.size == 0:
            raise ConfigError(f"no {kind} messages arrived from the sender")
        prefix = "cmd" if kind == "command" else "state"
        out |= {
            f"{prefix}_latency_us_p50": float(np.percentile(us, 50)),
            f"{prefix}_latency_us_p99": float(np.percentile(us, 99)),
            f"{prefix}_latency_us_max": float(us.max()),
            f"{prefix}_samples": int(us.size),
            f"{prefix}_rate_hz": streams[kind][0],
        }
    return out


def measure_lockstep(low_level: str, seconds: float, seed: int) -> dict[str, Any]:
    """Three processes in lockstep: rtf and reproducibility over two episodes."""
    from openheart.services.launcher import Stack, StackConfig

    with Stack(StackConfig(low_level=low_level, planner="scripted", planner_mode="stand")) as stack:
        stack.wait_ready(180)
        a = stack.episode(None, seed, seconds)
        b = stack.episode(None, seed, seconds)
    for s in (a, b):
        if s.get("aborted"):
            raise ConfigError(f"lockstep episode aborted: {s['aborted']}")
    return {
        "lockstep_rtf": min(a["rtf"], b["rtf"]),
        "lockstep_rtf_runs": [a["rtf"], b["rtf"]],
        "lockstep_sim_s": a["sim_s"],
        "lockstep_reproducible": a["final_digest"] == b["final_digest"],
        "lockstep_digest": a["final_digest"],
        "lockstep_step_us": {k: v["p50_us"] for k, v in a["extra"]["sim_timing"].items()},
        "lockstep_controller_us_p50": a["extra"].get("controller", {}).get("compute", {}).get("p50_us"),
        "lockstep_fell": a["fell"],
    }


def measure_inprocess(low_level: str, seconds: float, seed: int) -> dict[str, Any]:
    from openheart.lowlevel import make_low_level
    from openheart.planners import make_planner
    from openheart.services.inprocess import run_episode
    from openheart.services.simnode import SimNode

    s = run_episode(SimNode(), make_low_level(low_level), make_planner("scripted", mode="stand"), seconds, seed=seed)
    return {
        "inprocess_rtf": s.rtf,
        "inprocess_digest": s.final_digest,
        "inprocess_controller_us_p50": s.extra["controller"]["compute"]["p50_us"],
        "inprocess_fell": s.fell,
    }


def run(args: argparse.Namespace) -> int:
    """The benchmark behind ``openheart bench transport [--json] [--quick] [--seed N]``."""
    quick = bool(args.quick)
    low_level = getattr(args, "low_level", None) or "qp"
    seconds = 2.0 if quick else 10.0
    out: dict[str, Any] = {"low_level": low_level, "seed": args.seed, "quick": quick}
    n_cmd = 150 if quick else 1000
    # As the controller receives them: commands at 50 Hz while states stream in at 500 Hz.
    out |= measure_latency({"command": (50.0, n_cmd), "state": (500.0, 10 * n_cmd)})
    # Commands alone, into an otherwise idle process (every message wakes it up).
    idle = measure_latency({"command": (50.0, n_cmd)})
    out |= {k.replace("cmd_", "cmd_idle_"): v for k, v in idle.items()}
    out |= measure_lockstep(low_level, seconds, args.seed)
    out |= measure_inprocess(low_level, seconds, args.seed)
    out["lockstep_matches_inprocess"] = out["lockstep_digest"] == out["inprocess_digest"]
    out["targets"] = TARGETS
    out["meets"] = {
        "cmd_latency_us_p50": out["cmd_latency_us_p50"] <= TARGETS["cmd_latency_us_p50_max"],
        "cmd_latency_us_p99": out["cmd_latency_us_p99"] <= TARGETS["cmd_latency_us_p99_max"],
        "lockstep_rtf": out["lockstep_rtf"] >= TARGETS["lockstep_rtf_min"],
        "inprocess_rtf": out["inprocess_rtf"] >= TARGETS["inprocess_rtf_min"],
    }
    out["machine"] = {**machine(), "load_avg_1m": os.getloadavg()[0] if hasattr(os, "getloadavg") else None}
    out["versions"] = versions(("eclipse-zenoh", "mujoco", "numpy"))
    out["command"] = "openheart bench transport --json" + (" --quick" if quick else "") + f" --seed {args.seed}"
    if args.json:
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f"{k:>28}: {v}")
    return 0


def main(argv: list[str]) -> int:
    if len(argv) == 5 and argv[0] == "send":
        _send(argv[1], float(argv[2]), int(argv[3]), argv[4])
        return 0
    print("usage: python -m openheart.services.bench send command|state RATE_HZ COUNT ENDPOINT", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
