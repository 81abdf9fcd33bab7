"""The transport layer: what a service needs from a network, behind one small interface.

A service publishes bytes on a key, receives bytes from subscriptions into one ordered
:class:`Inbox`, declares a liveliness token, watches its peers' tokens, and answers one
query (its counters). Two implementations:

* :class:`ZenohBus`: a Zenoh session (peer mode on loopback by default; routers, endpoints
  and other hosts come from a JSON5 file and flags, see :class:`ZenohSettings`).
* :class:`LocalBus`: the same semantics in memory, for services run as threads of one
  process (protocol tests, no network).

The services never touch Zenoh directly, so the same loop runs on either.
"""

from __future__ import annotations

import json
import logging
import queue
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from openheart.errors import ConfigError

log = logging.getLogger(__name__)

Publish = Callable[[bytes], None]
LivelinessCallback = Callable[[str, bool], None]

#: The default Zenoh configuration: peer mode, multicast scouting off, short lease.
DEFAULT_ZENOH_CONFIG = Path(__file__).resolve().parent / "services" / "zenoh_peer.json5"
#: Where the simulator listens and the other services connect unless told otherwise.
DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"


class Inbox:
    """One ordered queue of ``(tag, payload)`` from any number of subscriptions.

    Subscriptions push from the transport's threads; the service's own thread blocks in
    :meth:`get`, so all the service's logic runs on one thread in arrival order.
    """

    def __init__(self) -> None:
        self._q: queue.SimpleQueue[tuple[int, bytes]] = queue.SimpleQueue()
        #: Set by :meth:`request_stop` (a signal handler) at once, ahead of its item in the queue.
        self.stop_requested = False

    def put(self, tag: int, payload: bytes) -> None:
        self._q.put((tag, payload))

    def request_stop(self, tag: int, payload: bytes) -> None:
        """Queue the stop item ``(tag, payload)`` and mark the stop at once: items queued before
        it (a peer that the same Ctrl-C stopped first, say) can then be read as its effect."""
        self.stop_requested = True
        self._q.put((tag, payload))

    def get(self, timeout_s: float | None) -> tuple[int, bytes] | None:
        """The next item, or None after ``timeout_s`` (None = wait forever)."""
        try:
            return self._q.get(timeout=timeout_s)
        except queue.Empty:
            return None

    def pending(self) -> int:
        return self._q.qsize()


class Bus(Protocol):
    """A session on some network (Zenoh or in memory)."""

    def publisher(self, key: str) -> Publish: ...

    def subscribe(self, key: str, inbox: Inbox, tag: int) -> None: ...

    def declare_token(self, key: str) -> None: ...

    def watch_liveliness(self, key_expr: str, callback: LivelinessCallback) -> None: ...

    def serve(self, key: str, reply: Callable[[], bytes]) -> None: ...

    def query(self, key_expr: str, timeout_s: float) -> list[bytes]: ...

    def close(self) -> None: ...


class Liveliness:
    """The set of peers whose tokens are up, kept current from a bus's liveliness events.

    Args:
        bus: the session.
        key_expr: e.g. ``Keys.alive_any``.
        on_change: optional ``(service, alive)`` callback, called from the transport's thread.
    """

    def __init__(self, bus: Bus, key_expr: str, on_change: LivelinessCallback | None = None) -> None:
        self._alive: set[str] = set()
        self._cond = threading.Condition()
        self._on_change = on_change
        bus.watch_liveliness(key_expr, self._event)

    def _event(self, key: str, alive: bool) -> None:
        service = key.rsplit("/", 1)[-1]
        with self._cond:
            if alive:
                self._alive.add(service)
            else:
                self._alive.discard(service)
            self._cond.notify_all()
        if self._on_change is not None:
            self._on_change(service, alive)

    def alive(self) -> set[str]:
        with self._cond:
            return set(self._alive)

    def is_alive(self, service: str) -> bool:
        with self._cond:
            return service in self._alive

    def wait_for(self, services: Iterable[str], timeout_s: float) -> bool:
        """Wait until every one of ``services`` is up; False on timeout."""
        want = set(services)
        with self._cond:
            return self._cond.wait_for(lambda: want <= self._alive, timeout=timeout_s)

    def wait_gone(self, service: str, timeout_s: float) -> bool:
        """Wait until ``service`` is down; False on timeout."""
        with self._cond:
            return self._cond.wait_for(lambda: service not in self._alive, timeout=timeout_s)


# -- Zenoh ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ZenohSettings:
    """Where a session's Zenoh configuration comes from: a JSON5 file, then flags on top.

    Attributes:
        config_file: a Zenoh JSON5 configuration (None: :data:`DEFAULT_ZENOH_CONFIG`).
        listen: endpoints to listen on (None: the file's).
        connect: endpoints to connect to (None: the file's).
        mode: ``peer`` / ``client`` / ``router`` (None: the file's).
        lease_ms: link lease [ms]: how soon a dead peer's liveliness token disappears
            when its link is not closed cleanly (None: the file's).
    """

    config_file: Path | None = None
    listen: tuple[str, ...] | None = None
    connect: tuple[str, ...] | None = None
    mode: str | None = None
    lease_ms: int | None = None

    def with_endpoints(self, listen: Iterable[str] | None, connect: Iterable[str] | None) -> ZenohSettings:
        """A copy with the endpoints replaced (None keeps the current value)."""
        return ZenohSettings(
            self.config_file,
            tuple(listen) if listen is not None else self.listen,
            tuple(connect) if connect is not None else self.connect,
            self.mode,
            self.lease_ms,
        )

    def to_config(self) -> Any:
        import zenoh

        path = self.config_file or DEFAULT_ZENOH_CONFIG
        if not Path(path).is_file():
            raise ConfigError(f"Zenoh configuration not found: {path}")
        try:
            cfg = zenoh.Config.from_file(str(path))
            if self.mode is not None:
                cfg.insert_json5("mode", json.dumps(self.mode))
            if self.listen is not None:
                cfg.insert_json5("listen/endpoints", json.dumps(list(self.listen)))
            if self.connect is not None:
                cfg.insert_json5("connect/endpoints", json.dumps(list(self.connect)))
            if self.lease_ms is not None:
                cfg.insert_json5("transport/link/tx/lease", str(int(self.lease_ms)))
        except zenoh.ZError as e:
            raise ConfigError(f"bad Zenoh configuration ({path}): {e}") from e
        return cfg

    def cli_args(self) -> list[str]:
        """The ``openheart`` flags that reproduce these settings in another process."""
        out: list[str] = []
        if self.config_file is not None:
            out += ["--zenoh-config", str(self.config_file)]
        if self.listen is not None:
            out += ["--listen", ",".join(self.listen) or "none"]
        if self.connect is not None:
            out += ["--connect", ",".join(self.connect) or "none"]
        if self.mode is not None:
            out += ["--zenoh-mode", self.mode]
        if self.lease_ms is not None:
            out += ["--lease-ms", str(self.lease_ms)]
        return out


class ZenohBus:
    """A Zenoh session behind :class:`Bus`.

    Every publisher is reliable, blocks rather than drops under congestion, is sent
    immediately (``express``, no batching) and uses one priority, so messages from one
    session keep their order across keys.
    """

    def __init__(self, settings: ZenohSettings | None = None) -> None:
        import zenoh

        self._z = zenoh
        settings = settings or ZenohSettings()
        try:
            self.session = zenoh.open(settings.to_config())
        except zenoh.ZError as e:
            raise ConfigError(f"could not open a Zenoh session: {e}") from e
        self._entities: list[Any] = []
        self._lock = threading.Lock()
        self._closed = False

    def _keep(self, entity: Any) -> None:
        with self._lock:
            self._entities.append(entity)

    def publisher(self, key: str) -> Publish:
        z = self._z
        pub = self.session.declare_publisher(
            key,
            congestion_control=z.CongestionControl.BLOCK,
            priority=z.Priority.REAL_TIME,
            express=True,
            reliability=z.Reliability.RELIABLE,
        )
        self._keep(pub)
        put = pub.put
        return lambda payload: put(payload)

    def subscribe(self, key: str, inbox: Inbox, tag: int) -> None:
        put = inbox.put
        self._keep(self.session.declare_subscriber(key, lambda s: put(tag, s.payload.to_bytes())))

    def declare_token(self, key: str) -> None:
        self._keep(self.session.liveliness().declare_token(key))

    def watch_liveliness(self, key_expr: str, callback: LivelinessCallback) -> None:
        put_kind = self._z.SampleKind.PUT

        def on_sample(s: Any) -> None:
            callback(str(s.key_expr), s.kind == put_kind)

        self._keep(self.session.liveliness().declare_subscriber(key_expr, on_sample, history=True))

    def serve(self, key: str, reply: Callable[[], bytes]) -> None:
        def on_query(q: Any) -> None:
            q.reply(key, reply())

        self._keep(self.session.declare_queryable(key, on_query))

    def query(self, key_expr: str, timeout_s: float) -> list[bytes]:
        out = []
        for r in self.session.get(key_expr, timeout=timeout_s):
            if r.ok is not None:
                out.append(r.ok.payload.to_bytes())
        return out

    def close(self) -> None:
        """Undeclare everything and close the session (a session left open can hang the exit)."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            entities, self._entities = self._entities, []
        for e in reversed(entities):
            try:
                e.undeclare()
            except Exception as err:  # closing is best effort; the session close below still runs
                log.debug("undeclare failed: %s", err)
        self.session.close()

    def __enter__(self) -> ZenohBus:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# -- in memory -----------------------------------------------------------------------------------
def key_matches(key_expr: str, key: str) -> bool:
    """Zenoh's matching for the subset used here: ``*`` is one chunk, ``**`` any number."""
    pat, chunks = key_expr.split("/"), key.split("/")

    def match(i: int, j: int) -> bool:
        if i == len(pat):
            return j == len(chunks)
        if pat[i] == "**":
            return any(match(i + 1, k) for k in range(j, len(chunks) + 1))
        if j == len(chunks):
            return False
        return (pat[i] == "*" or pat[i] == chunks[j]) and match(i + 1, j + 1)

    return match(0, 0)


@dataclass
class LocalNetwork:
    """What several :class:`LocalBus` sessions share: subscriptions, tokens, queryables."""

    subs: list[tuple[str, Inbox, int]] = field(default_factory=list)
    tokens: dict[str, int] = field(default_factory=dict)
    watchers: list[tuple[str, LivelinessCallback]] = field(default_factory=list)
    queryables: dict[str, Callable[[], bytes]] = field(default_factory=dict)
    lock: threading.RLock = field(default_factory=threading.RLock)


class LocalBus:
    """A :class:`Bus` in memory: delivery is immediate and in order, nothing is dropped."""

    def __init__(self, network: LocalNetwork) -> None:
        self.net = network
        self._mine_subs: list[tuple[str, Inbox, int]] = []
        self._mine_tokens: list[str] = []
        self._mine_watch: list[tuple[str, LivelinessCallback]] = []
        self._mine_q: list[str] = []

    def publisher(self, key: str) -> Publish:
        def put(payload: bytes) -> None:
            with self.net.lock:
                targets = [(inbox, tag) for expr, inbox, tag in self.net.subs if key_matches(expr, key)]
            for inbox, tag in targets:
                inbox.put(tag, bytes(payload))

        return put

    def subscribe(self, key: str, inbox: Inbox, tag: int) -> None:
        entry = (key, inbox, tag)
        with self.net.lock:
            self.net.subs.append(entry)
        self._mine_subs.append(entry)

    def _notify(self, key: str, alive: bool) -> None:
        with self.net.lock:
            watchers = [cb for expr, cb in self.net.watchers if key_matches(expr, key)]
        for cb in watchers:
            cb(key, alive)

    def declare_token(self, key: str) -> None:
        with self.net.lock:
            self.net.tokens[key] = self.net.tokens.get(key, 0) + 1
        self._mine_tokens.append(key)
        self._notify(key, True)

    def watch_liveliness(self, key_expr: str, callback: LivelinessCallback) -> None:
        with self.net.lock:
            self.net.watchers.append((key_expr, callback))
            present = [k for k in self.net.tokens if key_matches(key_expr, k)]
        self._mine_watch.append((key_expr, callback))
        for k in present:
            callback(k, True)

    def serve(self, key: str, reply: Callable[[], bytes]) -> None:
        with self.net.lock:
            self.net.queryables[key] = reply
        self._mine_q.append(key)

    def query(self, key_expr: str, timeout_s: float) -> list[bytes]:
        del timeout_s
        with self.net.lock:
            replies = [fn for k, fn in self.net.queryables.items() if key_matches(key_expr, k)]
        return [fn() for fn in replies]

    def close(self) -> None:
        with self.net.lock:
            for entry in self._mine_subs:
                if entry in self.net.subs:
                    self.net.subs.remove(entry)
            for w in self._mine_watch:
                if w in self.net.watchers:
                    self.net.watchers.remove(w)
            for k in self._mine_q:
                self.net.queryables.pop(k, None)
            gone = []
            for k in self._mine_tokens:
                self.net.tokens[k] -= 1
                if self.net.tokens[k] == 0:
                    del self.net.tokens[k]
                    gone.append(k)
        self._mine_subs, self._mine_watch, self._mine_q, self._mine_tokens = [], [], [], []
        for k in gone:
            self._notify(k, False)


def wait_until(predicate: Callable[[], bool], timeout_s: float, poll_s: float = 0.01) -> bool:
    """Poll ``predicate`` until true or ``timeout_s`` passes."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(poll_s)
    return predicate()
