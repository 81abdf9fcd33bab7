"""The planner: answers every planner-tick state with a command (50 Hz).

:class:`PlannerNode` is the logic (used as is by the in-process runner);
:class:`PlannerService` runs it over a bus: it subscribes to ``planner_state`` (the states of
the planner ticks only, so it wakes at 50 Hz), ``perception`` and ``episode``, and publishes
``command``. In lockstep it waits for the perception the simulator published for the same
step, so its inputs are the ones it would get in one process.
"""

from __future__ import annotations

import logging
import time
from typing import Any

from openheart.contracts import Command, ObjectPerception, Planner, RobotState
from openheart.errors import MessageError
from openheart.keys import Keys
from openheart.messages import (
    STATE_PERCEPTION_FRESH,
    STATE_PLANNER_TICK,
    Clock,
    CommandCodec,
    EpisodeAction,
    EpisodeControl,
    PerceptionCodec,
    Role,
    StateCodec,
    no_object_perception,
    peek_header,
)
from openheart.services.runtime import ServiceBase, Tag
from openheart.services.summary import Timings
from openheart.transport import Bus

log = logging.getLogger(__name__)


class PlannerNode:
    """A planner with timing and a guard against non-finite commands.

    Every command is stamped with the state it answers (``seq`` = state seq, ``stamp_s`` =
    state stamp), which is how the controller pairs them in lockstep.
    """

    def __init__(self, planner: Planner) -> None:
        self.planner = planner
        self.timings = Timings()
        self.nonfinite_outputs = 0
        self.errors = 0
        self._last = Command.default()

    @property
    def control_dt_s(self) -> float:
        return float(self.planner.control_dt_s)

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        self.planner.reset(state, perception, seed)
        self.timings.clear()
        self._last = Command.default()

    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        t = time.perf_counter()
        try:
            c = self.planner.act(state, perception)
        except Exception:  # hold the last command rather than leave the controller without one
            self.errors += 1
            if self.errors <= 3:
                log.exception("planner failed at step %d; holding the last command", state.seq)
            c = self._last
        self.timings.add(time.perf_counter() - t)
        if not c.is_finite():
            self.nonfinite_outputs += 1
            c = self._last
        c = Command(c.ee_pos_m, c.ee_quat_xyzw, c.base_vel, c.gripper_close, seq=state.seq, stamp_s=state.stamp_s)
        self._last = c
        return c

    def stats(self) -> dict[str, Any]:
        return {
            "planner": type(self.planner).__name__,
            "control_dt_s": self.control_dt_s,
            "compute": self.timings.to_dict(limit_s=self.control_dt_s),
            "nonfinite_outputs": self.nonfinite_outputs,
            "errors": self.errors,
        }


class PlannerService(ServiceBase):
    """The planner process's loop.

    Args:
        bus: transport session.
        keys: the robot's keys.
        planner: the planner to run.
    """

    def __init__(self, bus: Bus, keys: Keys, planner: Planner) -> None:
        super().__init__("planner", bus, keys)
        self.node = PlannerNode(planner)
        self._pub = bus.publisher(keys.command)
        self._state_codec, self._perc_codec, self._cmd_codec = StateCodec(), PerceptionCodec(), CommandCodec()
        bus.subscribe(keys.planner_state, self.inbox, Tag.STATE)
        bus.subscribe(keys.perception, self.inbox, Tag.PERCEPTION)
        self.episode = -1
        self.seed = 0
        self.clock = Clock.LOCKSTEP
        self._reset_pending = False
        self._perception: ObjectPerception | None = None
        self._waiting: RobotState | None = None
        self.steps = 0
        self.announce()

    def stats(self) -> dict[str, Any]:
        return {**super().stats(), **self.node.stats(), "episode": self.episode, "steps": self.steps}

    def run(self) -> int:
        return self.dispatch(
            {Tag.STATE: self._on_state, Tag.PERCEPTION: self._on_perception, Tag.EPISODE: self._on_episode}
        )

    def _on_episode(self, payload: bytes) -> bool:
        msg = self.decode_episode(payload)
        if msg is None:
            return True
        if msg.action == EpisodeAction.SHUTDOWN:
            self.log.info("shutdown requested")
            return False
        if msg.action == EpisodeAction.BEGIN and msg.sender == Role.SIM:
            self.episode, self.seed, self.clock = msg.episode, msg.seed, msg.clock
            self._reset_pending = True
            self._perception = None
            self._waiting = None
            self.episode_message(
                EpisodeControl(EpisodeAction.READY, msg.episode, period_s=self.node.control_dt_s, sender=Role.PLANNER)
            )
        return True

    def _on_perception(self, payload: bytes) -> None:
        try:
            p = self._perc_codec.decode(payload)
        except MessageError as e:
            self.rejects.reject("perception", e)
            return
        if self._perception is None or p.seq >= self._perception.seq:
            self._perception = p
        if self._waiting is not None and p.seq == self._waiting.seq:
            state, self._waiting = self._waiting, None
            self._act(state)

    def _on_state(self, payload: bytes) -> None:
        try:
            flags = peek_header(payload).flags
        except MessageError as e:
            self.rejects.reject("state", e)
            return
        if not flags & STATE_PLANNER_TICK:
            return
        try:
            state = self._state_codec.decode(payload)
        except MessageError as e:
            self.rejects.reject("state", e)
            return
        fresh_missing = self._perception is None or self._perception.seq != state.seq
        if self.clock == Clock.LOCKSTEP and flags & STATE_PERCEPTION_FRESH and fresh_missing:
            self._waiting = state  # its perception is on the way (published just before it)
            return
        self._act(state)

    def _act(self, state: RobotState) -> None:
        perception = self._perception if self._perception is not None else no_object_perception(state)
        if self._reset_pending:
            self.node.reset(state, perception, self.seed)
            self._reset_pending = False
        self._pub(self._cmd_codec.encode(self.node.act(state, perception)))
        self.steps += 1
