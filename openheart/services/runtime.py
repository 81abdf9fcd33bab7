"""What every service process shares: its inbox, liveliness, counters and a clean stop."""

from __future__ import annotations

import json
import logging
import signal
import threading
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from enum import IntEnum
from typing import Any

from openheart.errors import MessageError, OpenHeartError
from openheart.keys import Keys
from openheart.messages import EpisodeAction, EpisodeControl, RejectCounter
from openheart.transport import Bus, Inbox, Liveliness


class Tag(IntEnum):
    """What an inbox item is."""

    STATE = 1
    COMMAND = 2
    JOINT_COMMAND = 3
    PERCEPTION = 4
    EPISODE = 5
    SUMMARY = 6
    PEER = 7  # payload: b"+name" (up) or b"-name" (down)
    STOP = 8  # a signal asked the service to stop


class Stopped(OpenHeartError):
    """The service was asked to stop (signal or SHUTDOWN)."""


class ServiceBase:
    """A service's connection to the others.

    Declares the ``alive/<name>`` token, watches every peer's token (changes arrive in the
    inbox as :attr:`Tag.PEER` items, in order with the messages), and answers
    ``stats/<name>`` queries with :meth:`stats` as JSON.

    Args:
        name: ``sim``, ``controller`` or ``planner``.
        bus: the transport session.
        keys: the robot's keys.
    """

    def __init__(self, name: str, bus: Bus, keys: Keys) -> None:
        self.name = name
        self.bus = bus
        self.keys = keys
        self.log = logging.getLogger(f"openheart.{name}")
        self.inbox = Inbox()
        self.rejects = RejectCounter(self.log)
        self.peer_events: list[tuple[str, bool]] = []
        self.peers = Liveliness(bus, keys.alive_any, self._on_peer)
        self.publish_episode = bus.publisher(keys.episode)
        bus.subscribe(keys.episode, self.inbox, Tag.EPISODE)
        bus.serve(keys.stats(name), lambda: json.dumps(self.stats()).encode())

    def announce(self) -> None:
        """Declare this service's liveliness token (call once it is ready to work)."""
        self.bus.declare_token(self.keys.alive(self.name))
        self.log.info("%s up on %s", self.name, self.keys.prefix)

    def _on_peer(self, service: str, alive: bool) -> None:
        if service != self.name:
            self.inbox.put(Tag.PEER, (b"+" if alive else b"-") + service.encode())

    def handle_peer(self, payload: bytes) -> tuple[str, bool]:
        service, alive = payload[1:].decode(), payload[:1] == b"+"
        self.peer_events.append((service, alive))
        self.log.info("peer %s is %s", service, "up" if alive else "DOWN")
        return service, alive

    def decode_episode(self, payload: bytes) -> EpisodeControl | None:
        try:
            return EpisodeControl.decode(payload)
        except MessageError as e:
            self.rejects.reject("episode", e)
            return None

    def episode_message(self, msg: EpisodeControl) -> None:
        self.publish_episode(msg.encode())

    def stats(self) -> dict[str, Any]:
        """Counters for ``stats/<name>`` queries (subclasses add theirs)."""
        return {
            "service": self.name,
            "rejected": self.rejects.counts(),
            "rejected_total": self.rejects.total,
            "peers_alive": sorted(self.peers.alive() - {self.name}),
            "peer_events": [[s, a] for s, a in self.peer_events],
        }

    def dispatch(
        self, handlers: Mapping[int, Callable[[bytes], Any]], on_idle: Callable[[], None] | None = None
    ) -> int:
        """The service loop: hand each inbox item to the handler of its tag.

        :attr:`Tag.PEER` and :attr:`Tag.STOP` are handled here (a stop raises :class:`Stopped`);
        the loop returns 0 when the :attr:`Tag.EPISODE` handler returns False (SHUTDOWN). Items
        of tags without a handler are dropped. ``on_idle`` runs when the inbox stays empty for
        half a second."""
        while True:
            item = self.inbox.get(timeout_s=0.5)
            if item is None:
                if on_idle is not None:
                    on_idle()
                continue
            tag, payload = item
            if tag == Tag.PEER:
                self.handle_peer(payload)
            elif tag == Tag.STOP:
                raise Stopped("signal")
            elif tag == Tag.EPISODE:
                if not handlers[Tag.EPISODE](payload):
                    return 0
            elif (handle := handlers.get(tag)) is not None:
                handle(payload)

    def is_shutdown(self, msg: EpisodeControl | None) -> bool:
        return msg is not None and msg.action == EpisodeAction.SHUTDOWN


@contextmanager
def stop_on_signals(inbox: Inbox) -> Iterator[None]:
    """While inside, SIGINT and SIGTERM put a :attr:`Tag.STOP` item in ``inbox``.

    The service's loop then ends its episode and returns; the caller closes the session.
    Only the main thread may install handlers; elsewhere (threads in tests) this is a no-op.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: object) -> None:
        del frame
        inbox.request_stop(Tag.STOP, str(signum).encode())

    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def run_service(make: Callable[[], Any], bus: Bus) -> int:
    """Build a service on ``bus``, run it until it stops, close the bus; returns the exit code."""
    try:
        service = make()
        with stop_on_signals(service.inbox):
            return int(service.run())
    except Stopped:
        return 0
    finally:
        bus.close()
