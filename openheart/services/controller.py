"""The controller: a low level (whole-body QP by default) answering every state with a joint command.

:class:`ControllerNode` is the logic (used as is by the in-process runner);
:class:`ControllerService` runs it over a bus: it subscribes to ``state``, ``command`` and
``episode`` and publishes ``joint_command``.

Lockstep: a state flagged as a planner tick is answered only once the planner's command
for that same step (``command.seq == state.seq``) has arrived, so the pair is
deterministic. Real time: the latest command is used and, when states pile up, only the
newest is answered (the skipped ones are counted).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from openheart.contracts import N_ACTUATORS, Command, JointCommand, LowLevelController, RobotState
from openheart.errors import MessageError
from openheart.keys import Keys
from openheart.messages import (
    STATE_PLANNER_TICK,
    Clock,
    CommandCodec,
    EpisodeAction,
    EpisodeControl,
    JointCommandCodec,
    Role,
    StateCodec,
    peek_header,
)
from openheart.services.runtime import ServiceBase, Tag
from openheart.services.summary import Timings
from openheart.transport import Bus

log = logging.getLogger(__name__)

#: Joint damping of the fallback command sent when the low level returns non-finite values.
SAFE_KD = 2.0  # [N m s/rad]


def damping_command(state: RobotState) -> JointCommand:
    """Zero torque plus joint damping: what the motors get when the low level fails."""
    return JointCommand(
        tau_ff=np.zeros(N_ACTUATORS), kd=np.full(N_ACTUATORS, SAFE_KD), stamp_s=state.stamp_s, seq=state.seq
    )


def _finite(j: JointCommand) -> bool:
    return bool(np.isfinite(np.concatenate((j.tau_ff, j.q_des, j.qd_des, j.kp, j.kd))).all())


class ControllerNode:
    """A low level with timing and a guard against non-finite outputs.

    Args:
        low_level: any :class:`~openheart.contracts.LowLevelController`.
        rebuild: optional factory of the same low level: then every :meth:`reset` after the
            first builds a fresh one, so no state can leak from one episode into the next
            (what makes consecutive lockstep episodes bit-identical).
    """

    def __init__(self, low_level: LowLevelController, rebuild: Callable[[], LowLevelController] | None = None) -> None:
        self.low_level = low_level
        self._rebuild = rebuild
        self._used = False
        self.timings = Timings()
        self.nonfinite_outputs = 0
        self.errors = 0

    @property
    def control_dt_s(self) -> float:
        return float(self.low_level.control_dt_s)

    def reset(self, state: RobotState) -> None:
        if self._rebuild is not None and self._used:
            self.low_level = self._rebuild()
        self._used = True
        self.low_level.reset(state)
        self.timings.clear()

    def step(self, state: RobotState, command: Command) -> JointCommand:
        """The joint command answering ``state`` (seq and stamp copied from it)."""
        t = time.perf_counter()
        try:
            j = self.low_level.step(state, command)
        except Exception:  # a failing solve must not take the motors down with it: damp instead
            self.errors += 1
            if self.errors <= 3:
                log.exception("low level failed at step %d; sending a damping command", state.seq)
            return damping_command(state)
        self.timings.add(time.perf_counter() - t)
        if not _finite(j):
            self.nonfinite_outputs += 1
            return damping_command(state)
        if j.seq != state.seq or j.stamp_s != state.stamp_s:
            j = replace(j, seq=state.seq, stamp_s=state.stamp_s)
        return j

    def stats(self) -> dict[str, Any]:
        return {
            "low_level": getattr(self.low_level, "name", type(self.low_level).__name__),
            "control_dt_s": self.control_dt_s,
            "compute": self.timings.to_dict(limit_s=self.control_dt_s),
            "nonfinite_outputs": self.nonfinite_outputs,
            "errors": self.errors,
        }


class ControllerService(ServiceBase):
    """The controller process's loop.

    Args:
        bus: transport session.
        keys: the robot's keys.
        low_level: the controller to run.
        rebuild: optional factory of the same controller: a fresh one for every episode.
        command_timeout_s: lockstep: longest wait for the planner's command of a tick [s]
            (after that the last command is used and the miss is counted).
    """

    def __init__(
        self,
        bus: Bus,
        keys: Keys,
        low_level: LowLevelController,
        rebuild: Callable[[], LowLevelController] | None = None,
        command_timeout_s: float = 10.0,
    ) -> None:
        super().__init__("controller", bus, keys)
        self.node = ControllerNode(low_level, rebuild)
        self.command_timeout_s = command_timeout_s
        self._pub = bus.publisher(keys.joint_command)
        self._state_codec, self._cmd_codec, self._jc_codec = StateCodec(), CommandCodec(), JointCommandCodec()
        bus.subscribe(keys.state, self.inbox, Tag.STATE)
        bus.subscribe(keys.command, self.inbox, Tag.COMMAND)
        self.episode = -1
        self.clock = Clock.LOCKSTEP
        self._reset_pending = False
        self._command = Command.default()
        self._early: dict[int, Command] = {}
        self._pending: tuple[RobotState, float] | None = None
        self._last_seq = -1
        self.steps = 0
        self.skipped_states = 0
        self.stale_commands = 0
        self.command_timeouts = 0
        self.announce()

    def stats(self) -> dict[str, Any]:
        return {
            **super().stats(),
            **self.node.stats(),
            "episode": self.episode,
            "steps": self.steps,
            "skipped_states": self.skipped_states,
            "stale_commands": self.stale_commands,
            "command_timeouts": self.command_timeouts,
        }

    def run(self) -> int:
        return self.dispatch(
            {Tag.STATE: self._on_state, Tag.COMMAND: self._on_command, Tag.EPISODE: self._on_episode},
            on_idle=self._check_pending_timeout,
        )

    # -- handlers ----------------------------------------------------------------------------------
    def _on_episode(self, payload: bytes) -> bool:
        msg = self.decode_episode(payload)
        if msg is None:
            return True
        if msg.action == EpisodeAction.SHUTDOWN:
            self.log.info("shutdown requested")
            return False
        if msg.action == EpisodeAction.READY and msg.sender == Role.PLANNER and msg.episode == self.episode:
            # The planner sent everything of the last episode before this READY: drop it.
            self._early.clear()
        if msg.action == EpisodeAction.BEGIN and msg.sender == Role.SIM:
            self.episode = msg.episode
            self.clock = msg.clock
            self._reset_pending = True
            self._command = Command.default()
            self._early.clear()
            self._pending = None
            self._last_seq = -1
            self.episode_message(
                EpisodeControl(
                    EpisodeAction.READY, msg.episode, period_s=self.node.control_dt_s, sender=Role.CONTROLLER
                )
            )
        return True

    def _on_state(self, payload: bytes) -> None:
        if self.clock == Clock.REALTIME and self.inbox.pending():
            payload = self._newest_state(payload)
        try:
            flags = peek_header(payload).flags
            state = self._state_codec.decode(payload)
        except MessageError as e:
            self.rejects.reject("state", e)
            return
        if self._reset_pending:
            self.node.reset(state)
            self._reset_pending = False
        if self.clock == Clock.LOCKSTEP and flags & STATE_PLANNER_TICK:
            cmd = self._early.pop(state.seq, None)
            if cmd is None:
                self._pending = (state, time.monotonic())
                return
            self._command = cmd
        self._answer(state)

    def _newest_state(self, payload: bytes) -> bytes:
        """Real time: take everything queued; keep only the newest state (handle the rest)."""
        while self.inbox.pending():
            item = self.inbox.get(timeout_s=0)
            if item is None:
                break
            tag, p = item
            if tag == Tag.STATE:
                self.skipped_states += 1
                payload = p
            elif tag == Tag.COMMAND:
                self._on_command(p)
            else:  # keep episode/peer/stop items in order: re-queue them after this state
                self.inbox.put(tag, p)
                break
        return payload

    def _on_command(self, payload: bytes) -> None:
        try:
            cmd = self._cmd_codec.decode(payload)
        except MessageError as e:
            self.rejects.reject("command", e)
            return
        if self.clock == Clock.REALTIME:
            if cmd.seq >= self._command.seq:
                self._command = cmd
            else:
                self.stale_commands += 1
            return
        if self._pending is not None and cmd.seq == self._pending[0].seq:
            state = self._pending[0]
            self._pending = None
            self._command = cmd
            self._answer(state)
        elif cmd.seq > self._last_seq:
            if len(self._early) > 64:  # bounded: a planner far ahead is a protocol error
                self._early.pop(min(self._early))
            self._early[cmd.seq] = cmd
        else:
            self.stale_commands += 1

    def _check_pending_timeout(self) -> None:
        if self._pending is None:
            return
        state, since = self._pending
        if time.monotonic() - since < self.command_timeout_s:
            return
        self.command_timeouts += 1
        self.log.warning(
            "no command for step %d within %.1f s; holding the last one", state.seq, self.command_timeout_s
        )
        self._pending = None
        self._answer(state)

    def _answer(self, state: RobotState) -> None:
        self._pub(self._jc_codec.encode(self.node.step(state, self._command)))
        self._last_seq = state.seq
        self.steps += 1
