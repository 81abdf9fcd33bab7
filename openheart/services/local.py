"""The service loops as threads of one process over an in-memory bus.

The same :class:`~openheart.services.sim.SimService`, :class:`ControllerService` and
:class:`PlannerService` code that runs as processes over Zenoh, on a
:class:`~openheart.transport.LocalBus`: a check of the protocol without a network. (For
speed, training and evaluation use :mod:`openheart.services.inprocess`, which skips the
messages altogether.)
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from openheart.contracts import LowLevelController, Planner
from openheart.errors import ConfigError
from openheart.keys import Keys
from openheart.messages import Clock, EpisodeAction, EpisodeControl, Role, decode_summary
from openheart.services.controller import ControllerService
from openheart.services.planner import PlannerService
from openheart.services.runtime import Stopped
from openheart.services.sim import SimService, SimServiceConfig
from openheart.transport import Inbox, LocalBus, LocalNetwork


class LocalStack:
    """Simulator, controller and planner services, each on its own thread and bus.

    Args:
        low_level: factory of the controller's low level.
        planner: factory of the planner (None: no planner service).
        sim_config: the simulator's settings (its ``peers`` follow from ``planner``).
        robot: key prefix.
    """

    def __init__(
        self,
        low_level: Callable[[], LowLevelController],
        planner: Callable[[], Planner] | None,
        sim_config: SimServiceConfig | None = None,
        robot: str = "local",
    ) -> None:
        from dataclasses import replace

        self.net = LocalNetwork()
        self.keys = Keys(robot)
        peers = ("controller", "planner") if planner is not None else ("controller",)
        cfg = replace(sim_config or SimServiceConfig(), peers=peers)
        self._client = LocalBus(self.net)
        self._inbox = Inbox()
        self._client.subscribe(self.keys.summary, self._inbox, 0)
        self._publish = self._client.publisher(self.keys.episode)
        self.services: list[Any] = [
            SimService(LocalBus(self.net), self.keys, cfg),
            ControllerService(LocalBus(self.net), self.keys, low_level(), low_level),
        ]
        if planner is not None:
            self.services.append(PlannerService(LocalBus(self.net), self.keys, planner()))
        self._threads = [threading.Thread(target=self._run, args=(s,), daemon=True) for s in self.services]
        for t in self._threads:
            t.start()
        self._episode = 0

    @staticmethod
    def _run(service: Any) -> None:
        try:
            service.run()
        except Stopped:
            pass
        finally:
            service.bus.close()

    def episode(
        self, object_name: str | None, seed: int, seconds: float, clock: Clock = Clock.LOCKSTEP
    ) -> dict[str, Any]:
        """Run one episode through the messages; the simulator's summary."""
        self._episode += 1
        msg = EpisodeControl(
            EpisodeAction.RESET, self._episode, seed, object_name or "", seconds, sender=Role.CLIENT, clock=clock
        )
        self._publish(msg.encode())
        end = time.monotonic() + 60.0 + 40.0 * seconds
        while time.monotonic() < end:
            item = self._inbox.get(timeout_s=0.5)
            if item is not None:
                ep, summary = decode_summary(item[1])
                if ep == self._episode:
                    return summary
        raise ConfigError(f"local episode {self._episode} did not finish")

    def close(self) -> None:
        self._publish(EpisodeControl(EpisodeAction.SHUTDOWN, self._episode).encode())
        for t in self._threads:
            t.join(timeout=10.0)
        self._client.close()

    def __enter__(self) -> LocalStack:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
