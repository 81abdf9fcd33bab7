"""``openheart run``: start the three services, run an episode, stop them all.

Each service is a child process (``python -m openheart.cli sim|controller|planner``) on
its own loopback endpoint; the launcher opens its own session to drive the episode. The
children die with the launcher (``PR_SET_PDEATHSIG`` on Linux) and are stopped in order on
every exit path: SHUTDOWN message, then SIGTERM, then SIGKILL.
"""

from __future__ import annotations

import ctypes
import logging
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from openheart.errors import ConfigError, MessageError, OpenHeartError
from openheart.keys import SERVICES, Keys
from openheart.messages import Clock, EpisodeAction, EpisodeControl, Role, decode_summary
from openheart.transport import Bus, Inbox, Liveliness, ZenohBus, ZenohSettings

log = logging.getLogger(__name__)
_SUMMARY = 1


def free_ports(n: int) -> list[int]:
    """``n`` distinct free TCP ports on 127.0.0.1."""
    socks = []
    try:
        for _ in range(n):
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.bind(("127.0.0.1", 0))
            socks.append(s)
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def _die_with_parent() -> None:  # pragma: no cover - runs in the child before exec
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


@dataclass(frozen=True)
class StackConfig:
    """How to start the services.

    Attributes:
        robot: robot name (key prefix).
        zenoh: Zenoh settings; without explicit endpoints the launcher builds a loopback mesh.
        low_level: controller's low level (``qp`` / ``learned`` / ``pd``).
        planner: ``scripted`` / ``learned``; planner_mode: the scripted planner's mode.
        checkpoint: the learned planner's checkpoint.
        pull_assist: the learned planner sends its commands through :mod:`planner.pull_assist`
            (its default; ``False``: the actor's commands as they are).
        low_level_checkpoint: the learned low level's checkpoint.
        clock: ``lockstep`` / ``realtime``.
        start: start pose mode (``near`` / ``paper``).
        video: the simulator writes an MP4 here.
        log_dir: the services' logs (a temporary folder when None).
        verbose: debug logging in the services.
        step_timeout_s: lockstep wait bound of the simulator [s].
        extra_args: per-service extra flags, e.g. ``{"sim": ["--peers", "controller"]}``.
        services: which services to start.
    """

    robot: str = "go2"
    zenoh: ZenohSettings = field(default_factory=ZenohSettings)
    low_level: str = "qp"
    planner: str = "scripted"
    planner_mode: str = "handle"
    checkpoint: Path | None = None
    pull_assist: bool = True
    low_level_checkpoint: Path | None = None
    clock: str = "lockstep"
    start: str = "near"
    video: Path | None = None
    log_dir: Path | None = None
    verbose: bool = False
    step_timeout_s: float = 10.0
    extra_args: dict[str, list[str]] = field(default_factory=dict)
    services: tuple[str, ...] = SERVICES


class Stack:
    """The services as child processes plus a session to drive them.

    Use as a context manager; leaving it always stops every child::

        with Stack(StackConfig(low_level="qp")) as stack:
            stack.wait_ready(60)
            summary = stack.episode(object_name=None, seed=0, seconds=5.0)
    """

    def __init__(self, cfg: StackConfig) -> None:
        self.cfg = cfg
        self.keys = Keys(cfg.robot)
        self.procs: dict[str, subprocess.Popen[bytes]] = {}
        self._logs: dict[str, IO[bytes]] = {}
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self.log_dir = cfg.log_dir
        self.bus: Bus | None = None
        self.inbox = Inbox()
        self.peers: Liveliness | None = None
        self._episode = 0

    # -- start -------------------------------------------------------------------------------------
    def endpoints(self) -> tuple[dict[str, ZenohSettings], ZenohSettings]:
        """Per-service settings and the launcher's own."""
        z = self.cfg.zenoh
        if z.listen is not None or z.connect is not None:  # the user chose the topology
            return {s: z for s in self.cfg.services}, z.with_endpoints([], z.connect or z.listen or ())
        ports = dict(zip(self.cfg.services, free_ports(len(self.cfg.services))))
        ep = {s: f"tcp/127.0.0.1:{p}" for s, p in ports.items()}
        per: dict[str, ZenohSettings] = {}
        for i, s in enumerate(self.cfg.services):
            per[s] = z.with_endpoints([ep[s]], [ep[o] for o in self.cfg.services[:i]])
        return per, z.with_endpoints([], list(ep.values()))

    def _argv(self, service: str, zs: ZenohSettings) -> list[str]:
        c = self.cfg
        argv = [sys.executable, "-m", "openheart.cli"] + (["-v"] if c.verbose else []) + [service, "--robot", c.robot]
        argv += zs.cli_args()
        if service == "sim":
            argv += ["--clock", c.clock, "--start", c.start, "--step-timeout", str(c.step_timeout_s)]
            if c.video is not None:
                argv += ["--video", str(c.video)]
        elif service == "controller":
            argv += ["--low-level", c.low_level]
            if c.low_level_checkpoint is not None:
                argv += ["--checkpoint", str(c.low_level_checkpoint)]
        elif service == "planner":
            argv += ["--planner", c.planner, "--mode", c.planner_mode]
            if c.checkpoint is not None:
                argv += ["--checkpoint", str(c.checkpoint)]
            if c.planner == "learned" and not c.pull_assist:
                argv += ["--no-pull-assist"]
        return argv + c.extra_args.get(service, [])

    def start(self) -> None:
        if self.log_dir is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="openheart-run-")
            self.log_dir = Path(self._tmp.name)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        per, own = self.endpoints()
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        # One thread per service: OpenMP pools that spin between solves steal the other cores.
        env.setdefault("OMP_NUM_THREADS", "1")
        for service in self.cfg.services:
            f = open(self.log_dir / f"{service}.log", "wb")
            self._logs[service] = f
            self.procs[service] = subprocess.Popen(
                self._argv(service, per[service]),
                stdin=subprocess.DEVNULL,
                stdout=f,
                stderr=subprocess.STDOUT,
                env=env,
                preexec_fn=_die_with_parent if sys.platform.startswith("linux") else None,
            )
        self.bus = ZenohBus(own)
        self.bus.subscribe(self.keys.summary, self.inbox, _SUMMARY)
        self.peers = Liveliness(self.bus, self.keys.alive_any)
        self._publish_episode = self.bus.publisher(self.keys.episode)

    def log_tail(self, service: str, lines: int = 30) -> str:
        if self.log_dir is None:
            return ""
        path = self.log_dir / f"{service}.log"
        if not path.is_file():
            return ""
        return "\n".join(path.read_text(errors="replace").splitlines()[-lines:])

    def _check_children(self, only: str | None = None) -> None:
        for name, p in self.procs.items():
            if (only is None or name == only) and p.poll() is not None:
                raise ConfigError(f"the {name} service exited with code {p.returncode}:\n{self.log_tail(name)}")

    def wait_ready(self, timeout_s: float = 120.0) -> None:
        """Wait until every service's liveliness token is up."""
        assert self.peers is not None
        end = time.monotonic() + timeout_s
        while not self.peers.wait_for(self.cfg.services, timeout_s=0.2):
            self._check_children()
            if time.monotonic() > end:
                missing = sorted(set(self.cfg.services) - self.peers.alive())
                raise ConfigError(f"services not up within {timeout_s} s: {missing}")

    # -- episodes ----------------------------------------------------------------------------------
    def episode(
        self,
        object_name: str | None,
        seed: int,
        seconds: float,
        clock: str | None = None,
        timeout_s: float | None = None,
    ) -> dict[str, Any]:
        """Run one episode; returns the simulator's summary (a dict, see ``EpisodeSummary``)."""
        self._episode += 1
        ep = self._episode
        clk = {"lockstep": Clock.LOCKSTEP, "realtime": Clock.REALTIME}[clock or self.cfg.clock]
        msg = EpisodeControl(EpisodeAction.RESET, ep, seed, object_name or "", seconds, sender=Role.CLIENT, clock=clk)
        self._publish_episode(msg.encode())
        limit = timeout_s if timeout_s is not None else max(120.0, 40.0 * seconds)
        end = time.monotonic() + limit
        while time.monotonic() < end:
            item = self.inbox.get(timeout_s=0.5)
            if item is None:
                self._check_children(only="sim")  # the simulator reports a lost peer itself
                continue
            try:
                got, summary = decode_summary(item[1])
            except MessageError as e:
                log.warning("bad summary: %s", e)
                continue
            if got == ep:
                return summary
        raise ConfigError(f"episode {ep} did not finish within {limit:.0f} s")

    # -- stop --------------------------------------------------------------------------------------
    def stop(self, grace_s: float = 5.0) -> dict[str, int | None]:
        """Stop every child (SHUTDOWN, SIGTERM, SIGKILL); returns their exit codes."""
        if self.bus is not None:
            try:
                self._publish_episode(
                    EpisodeControl(EpisodeAction.SHUTDOWN, self._episode, sender=Role.CLIENT).encode()
                )
            except Exception as e:  # the session may already be gone; the signals below still work
                log.debug("shutdown message not sent: %s", e)
        end = time.monotonic() + grace_s
        for p in self.procs.values():
            try:
                p.wait(timeout=max(0.1, end - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.terminate()
        for p in self.procs.values():
            try:
                p.wait(timeout=3.0)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=3.0)
        if self.bus is not None:
            self.bus.close()
            self.bus = None
        for f in self._logs.values():
            f.close()
        codes = {n: p.returncode for n, p in self.procs.items()}
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None
            self.log_dir = None
        return codes

    def __enter__(self) -> Stack:
        try:
            self.start()
        except BaseException:
            self.stop(grace_s=0.5)
            raise
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


@dataclass(frozen=True)
class RunRequest:
    """One ``openheart run``: the stack, and the episode to run on it."""

    stack: StackConfig
    object_name: str | None = None
    seed: int = 0
    seconds: float = 5.0
    startup_timeout_s: float = 120.0
    episode_timeout_s: float | None = None


def run_stack(req: RunRequest) -> dict[str, Any]:
    """Start the services, run the episode, stop them; the summary with the services' exit codes."""
    with Stack(req.stack) as stack:
        t = time.perf_counter()
        stack.wait_ready(req.startup_timeout_s)
        startup_s = time.perf_counter() - t
        try:
            summary = stack.episode(req.object_name, req.seed, req.seconds, timeout_s=req.episode_timeout_s)
        except OpenHeartError:
            for s in stack.cfg.services:
                log.error("%s log:\n%s", s, stack.log_tail(s))
            raise
        logs = {s: stack.log_tail(s, 200) for s in stack.cfg.services} if req.stack.log_dir is None else {}
        codes = stack.stop()
    summary["services"] = {"exit_codes": codes, "startup_s": startup_s}
    if logs and any(c not in (0, None) for c in codes.values()):
        summary["services"]["log_tails"] = logs
    return summary


def attach(
    settings: ZenohSettings,
    robot: str,
    object_name: str | None,
    seed: int,
    seconds: float,
    clock: str,
    timeout_s: float,
) -> dict[str, Any]:
    """Drive one episode on services that are already running (any host)."""
    keys = Keys(robot)
    bus = ZenohBus(settings)
    try:
        inbox = Inbox()
        bus.subscribe(keys.summary, inbox, _SUMMARY)
        peers = Liveliness(bus, keys.alive_any)
        if not peers.wait_for(["sim"], timeout_s):
            raise ConfigError(f"no simulator on {keys.prefix} within {timeout_s} s (is `openheart sim` running?)")
        ep = int(time.time() * 1000) % 2**31
        clk = {"lockstep": Clock.LOCKSTEP, "realtime": Clock.REALTIME}[clock]
        pub = bus.publisher(keys.episode)
        pub(EpisodeControl(EpisodeAction.RESET, ep, seed, object_name or "", seconds, clock=clk).encode())
        end = time.monotonic() + max(timeout_s, 40.0 * seconds)
        while time.monotonic() < end:
            item = inbox.get(timeout_s=0.5)
            if item is None:
                continue
            got, summary = decode_summary(item[1])
            if got == ep:
                return summary
        raise ConfigError("the episode did not finish in time")
    finally:
        bus.close()


def shutdown_all(settings: ZenohSettings, robot: str) -> None:
    """Ask every service of ``robot`` to exit."""
    bus = ZenohBus(settings)
    try:
        time.sleep(0.5)  # let the session connect before the message goes out
        bus.publisher(Keys(robot).episode)(EpisodeControl(EpisodeAction.SHUTDOWN, 0).encode())
        time.sleep(0.2)
    finally:
        bus.close()
