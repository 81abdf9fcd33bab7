"""Zenoh key expressions, declared once.

Everything one robot exchanges lives under ``openheart/<robot>/``, so two robots (or two
simulations) can share a network by choosing different names::

    openheart/<robot>/state            RobotState        sim -> controller (every control period)
    openheart/<robot>/planner_state    RobotState        sim -> planner (the planner ticks only, 50 Hz)
    openheart/<robot>/perception       ObjectPerception  sim -> planner
    openheart/<robot>/command          Command           planner -> controller
    openheart/<robot>/joint_command    JointCommand      controller -> sim
    openheart/<robot>/episode          EpisodeControl    client <-> sim <-> controller, planner
    openheart/<robot>/summary          Summary           sim -> client
    openheart/<robot>/alive/<service>  liveliness token of each running service
    openheart/<robot>/stats/<service>  queryable: the service's counters as JSON
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from openheart.errors import ConfigError

ROOT = "openheart"
DEFAULT_ROBOT = "go2"
#: The three services of the stack, in start order.
SERVICES = ("sim", "controller", "planner")

_NAME = re.compile(r"^[A-Za-z0-9_-]+$")


def _check_name(what: str, name: str) -> str:
    if not _NAME.match(name):
        raise ConfigError(f"{what} {name!r} must be letters, digits, '_' or '-' (it becomes a Zenoh key chunk)")
    return name


@dataclass(frozen=True)
class Keys:
    """The key expressions of one robot.

    Args:
        robot: the robot's name, one key chunk (``[A-Za-z0-9_-]+``).
    """

    robot: str = DEFAULT_ROBOT

    def __post_init__(self) -> None:
        _check_name("robot name", self.robot)

    @property
    def prefix(self) -> str:
        return f"{ROOT}/{self.robot}"

    @property
    def state(self) -> str:
        return f"{self.prefix}/state"

    @property
    def planner_state(self) -> str:
        """The states of the planner ticks (a copy of those on :attr:`state`): the planner wakes at 50 Hz only."""
        return f"{self.prefix}/planner_state"

    @property
    def perception(self) -> str:
        return f"{self.prefix}/perception"

    @property
    def command(self) -> str:
        return f"{self.prefix}/command"

    @property
    def joint_command(self) -> str:
        return f"{self.prefix}/joint_command"

    @property
    def episode(self) -> str:
        return f"{self.prefix}/episode"

    @property
    def summary(self) -> str:
        return f"{self.prefix}/summary"

    def alive(self, service: str) -> str:
        """Liveliness token key of ``service``."""
        return f"{self.prefix}/alive/{_check_name('service name', service)}"

    @property
    def alive_any(self) -> str:
        return f"{self.prefix}/alive/*"

    def stats(self, service: str) -> str:
        """Queryable key of ``service``'s counters."""
        return f"{self.prefix}/stats/{_check_name('service name', service)}"

    def service_of(self, key: str) -> str:
        """The service name at the end of an ``alive/<service>`` or ``stats/<service>`` key."""
        return key.rsplit("/", 1)[-1]
