"""The wire format: a fixed 24-byte header, then a fixed-layout little-endian payload.

Every message starts with::

    offset size  type  field
    0      2     2s    magic b"OH"
    2      1     u8    schema version (SCHEMA_VERSION)
    3      1     u8    kind (Kind)
    4      2     u16   flags (kind-specific bits; undefined bits must be 0)
    6      2     u16   payload length [bytes]
    8      8     u64   seq
    16     8     f64   stamp_s (sim time in simulation, robot time on hardware) [s]

The payloads of the four contracts (:class:`~openheart.contracts.Command`,
:class:`~openheart.contracts.RobotState`, :class:`~openheart.contracts.JointCommand`,
:class:`~openheart.contracts.ObjectPerception`) are float64 arrays in a fixed order, so a
decoded message is bit-identical to the one encoded. ``docs/wire-format.md`` is the
normative description (offsets, flags, sizes); this module is its implementation.

Decoding validates the size, magic, version, kind, flags and finiteness and raises
:class:`~openheart.errors.MessageError` naming what was wrong. :class:`RejectCounter`
counts and logs rejected messages so a service never dies on a bad one.
"""

from __future__ import annotations

import json
import logging
import math
import struct
import threading
from collections import Counter
from dataclasses import dataclass
from enum import IntEnum
from typing import Any, NamedTuple

import numpy as np

from openheart.contracts import N_ACTUATORS, N_JOINTS, Command, JointCommand, ObjectPerception, RobotState
from openheart.errors import MessageError

SCHEMA_VERSION = 1
MAGIC = b"OH"
HEADER = struct.Struct("<2sBBHHQd")
HEADER_SIZE = HEADER.size  # 24
_F64 = np.dtype("<f8")
_U64_MAX = 2**64 - 1


class Kind(IntEnum):
    """Message kinds (header byte 3)."""

    COMMAND = 1
    ROBOT_STATE = 2
    JOINT_COMMAND = 3
    PERCEPTION = 4
    EPISODE = 5
    SUMMARY = 6


# -- flags ---------------------------------------------------------------------------------
#: Command: close the gripper.
CMD_GRIPPER_CLOSE = 1 << 0
#: Robot state: bits 0..3 are the foot contacts (spec.FOOT_FRAMES order).
STATE_CONTACT_MASK = 0x0F
#: Robot state: the planner answers this state with a command of the same seq.
STATE_PLANNER_TICK = 1 << 4
#: Robot state: a perception with this state's seq was published just before it.
STATE_PERCEPTION_FRESH = 1 << 5
#: Perception: an object is present (otherwise both cuboids are zeros).
PERCEPTION_HAS_OBJECT = 1 << 0

_ALLOWED_FLAGS = {
    Kind.COMMAND: CMD_GRIPPER_CLOSE,
    Kind.ROBOT_STATE: STATE_CONTACT_MASK | STATE_PLANNER_TICK | STATE_PERCEPTION_FRESH,
    Kind.JOINT_COMMAND: 0,
    Kind.PERCEPTION: PERCEPTION_HAS_OBJECT,
}

# -- payload layouts (float64 counts) --------------------------------------------------------
N_Q = 7 + N_JOINTS  # 27
N_V = 6 + N_JOINTS  # 26
#: Command: ee_pos(3) ee_quat_xyzw(4) base_vel(3).
COMMAND_F64 = 10
#: Robot state: q(27) v(26) tau(19) imu_quat_xyzw(4) gyro(3) acc(3).
STATE_F64 = N_Q + N_V + N_ACTUATORS + 4 + 3 + 3
#: Joint command: tau_ff, q_des, qd_des, kp, kd (19 each).
JOINT_COMMAND_F64 = 5 * N_ACTUATORS
#: Perception: handle corners (8x3), panel corners (8x3), base_pos(3), base_quat_xyzw(4).
PERCEPTION_F64 = 24 + 24 + 3 + 4

_FIXED_F64 = {
    Kind.COMMAND: COMMAND_F64,
    Kind.ROBOT_STATE: STATE_F64,
    Kind.JOINT_COMMAND: JOINT_COMMAND_F64,
    Kind.PERCEPTION: PERCEPTION_F64,
}


def message_size(kind: Kind) -> int:
    """Total size [bytes] of a fixed-size message kind."""
    return HEADER_SIZE + 8 * _FIXED_F64[kind]


class Header(NamedTuple):
    """The decoded header of any message."""

    version: int
    kind: int
    flags: int
    payload_len: int
    seq: int
    stamp_s: float


def peek_header(buf: bytes) -> Header:
    """The header only (no payload check): for routing and cheap filtering.

    Raises:
        MessageError: too short, or not an OpenHEART message (magic).
    """
    if len(buf) < HEADER_SIZE:
        raise MessageError(f"message of {len(buf)} bytes is shorter than the {HEADER_SIZE}-byte header")
    magic, version, kind, flags, plen, seq, stamp = HEADER.unpack_from(buf, 0)
    if magic != MAGIC:
        raise MessageError(f"bad magic {magic!r} (expected {MAGIC!r}): not an OpenHEART message")
    return Header(version, kind, flags, plen, seq, stamp)


def _check(buf: bytes, kind: Kind) -> Header:
    if len(buf) < HEADER_SIZE:
        raise MessageError(f"message of {len(buf)} bytes is shorter than the {HEADER_SIZE}-byte header")
    magic, version, got_kind, flags, plen, seq, stamp = HEADER.unpack_from(buf, 0)
    if magic != MAGIC:
        raise MessageError(f"bad magic {magic!r} (expected {MAGIC!r}): not an OpenHEART message")
    if version != SCHEMA_VERSION:
        raise MessageError(
            f"{kind.name}: schema version {version}, this build speaks {SCHEMA_VERSION}; "
            "run the same OpenHEART version on every host"
        )
    if got_kind != kind:
        raise MessageError(f"expected a {kind.name} message, got kind {got_kind}")
    if plen != len(buf) - HEADER_SIZE:
        raise MessageError(f"{kind.name}: header says {plen} payload bytes, message has {len(buf) - HEADER_SIZE}")
    fixed = _FIXED_F64.get(kind)
    if fixed is not None and plen != 8 * fixed:
        raise MessageError(f"{kind.name}: payload of {plen} bytes, expected {8 * fixed}")
    allowed = _ALLOWED_FLAGS.get(kind)
    if allowed is not None and flags & ~allowed:
        raise MessageError(f"{kind.name}: undefined flag bits 0x{flags & ~allowed:04x} set")
    if not math.isfinite(stamp):
        raise MessageError(f"{kind.name}: non-finite stamp")
    return Header(version, got_kind, flags, plen, seq, stamp)


def _floats(buf: bytes, kind: Kind) -> np.ndarray:
    a = np.frombuffer(buf, dtype=_F64, count=_FIXED_F64[kind], offset=HEADER_SIZE).copy()
    if not np.isfinite(a).all():
        bad = int(np.flatnonzero(~np.isfinite(a))[0])
        raise MessageError(f"{kind.name}: non-finite value at payload float {bad}")
    return a


class _Writer:
    """A reusable buffer for one fixed-size kind: fill ``f64``, then :meth:`finish`."""

    def __init__(self, kind: Kind) -> None:
        self.kind = kind
        self.buf = bytearray(message_size(kind))
        self.f64 = np.frombuffer(self.buf, dtype=_F64, offset=HEADER_SIZE)

    def finish(self, flags: int, seq: int, stamp_s: float) -> bytes:
        if not 0 <= seq <= _U64_MAX:
            raise MessageError(f"{self.kind.name}: seq {seq} out of u64 range")
        HEADER.pack_into(
            self.buf, 0, MAGIC, SCHEMA_VERSION, self.kind, flags, len(self.buf) - HEADER_SIZE, seq, stamp_s
        )
        return bytes(self.buf)


# -- Command ---------------------------------------------------------------------------------
class CommandCodec:
    """Encode / decode :class:`Command` (kind 1, 104 bytes)."""

    def __init__(self) -> None:
        self._w = _Writer(Kind.COMMAND)

    def encode(self, c: Command) -> bytes:
        f = self._w.f64
        f[0:3] = c.ee_pos_m
        f[3:7] = c.ee_quat_xyzw
        f[7:10] = c.base_vel
        return self._w.finish(CMD_GRIPPER_CLOSE if c.gripper_close else 0, c.seq, c.stamp_s)

    @staticmethod
    def decode(buf: bytes) -> Command:
        h = _check(buf, Kind.COMMAND)
        a = _floats(buf, Kind.COMMAND)
        return Command(
            ee_pos_m=a[0:3],
            ee_quat_xyzw=a[3:7],
            base_vel=a[7:10],
            gripper_close=bool(h.flags & CMD_GRIPPER_CLOSE),
            seq=h.seq,
            stamp_s=h.stamp_s,
        )


# -- RobotState ------------------------------------------------------------------------------
_S_Q = slice(0, N_Q)
_S_V = slice(N_Q, N_Q + N_V)
_S_TAU = slice(N_Q + N_V, N_Q + N_V + N_ACTUATORS)
_o = N_Q + N_V + N_ACTUATORS
_S_IMU = slice(_o, _o + 4)
_S_GYRO = slice(_o + 4, _o + 7)
_S_ACC = slice(_o + 7, _o + 10)
_CONTACT_BITS = np.array([1, 2, 4, 8])


class StateCodec:
    """Encode / decode :class:`RobotState` (kind 2, 680 bytes).

    ``extra_flags`` carries the schedule bits (:data:`STATE_PLANNER_TICK`,
    :data:`STATE_PERCEPTION_FRESH`) that the simulator sets.
    """

    def __init__(self) -> None:
        self._w = _Writer(Kind.ROBOT_STATE)

    def encode(self, s: RobotState, extra_flags: int = 0) -> bytes:
        f = self._w.f64
        f[_S_Q] = s.q
        f[_S_V] = s.v
        f[_S_TAU] = s.tau
        f[_S_IMU] = s.imu_quat_xyzw
        f[_S_GYRO] = s.gyro
        f[_S_ACC] = s.acc
        contacts = int(_CONTACT_BITS[np.asarray(s.foot_contact, dtype=bool)].sum())
        return self._w.finish(contacts | extra_flags, s.seq, s.stamp_s)

    @staticmethod
    def decode(buf: bytes) -> RobotState:
        h = _check(buf, Kind.ROBOT_STATE)
        a = _floats(buf, Kind.ROBOT_STATE)
        return RobotState(
            stamp_s=h.stamp_s,
            q=a[_S_Q],
            v=a[_S_V],
            tau=a[_S_TAU],
            imu_quat_xyzw=a[_S_IMU],
            gyro=a[_S_GYRO],
            acc=a[_S_ACC],
            foot_contact=(h.flags & _CONTACT_BITS) != 0,
            seq=h.seq,
        )


# -- JointCommand ----------------------------------------------------------------------------
class JointCommandCodec:
    """Encode / decode :class:`JointCommand` (kind 3, 784 bytes)."""

    def __init__(self) -> None:
        self._w = _Writer(Kind.JOINT_COMMAND)
        self._rows = self._w.f64.reshape(5, N_ACTUATORS)

    def encode(self, j: JointCommand) -> bytes:
        r = self._rows
        r[0] = j.tau_ff
        r[1] = j.q_des
        r[2] = j.qd_des
        r[3] = j.kp
        r[4] = j.kd
        return self._w.finish(0, j.seq, j.stamp_s)

    @staticmethod
    def decode(buf: bytes) -> JointCommand:
        h = _check(buf, Kind.JOINT_COMMAND)
        r = _floats(buf, Kind.JOINT_COMMAND).reshape(5, N_ACTUATORS)
        return JointCommand(tau_ff=r[0], q_des=r[1], qd_des=r[2], kp=r[3], kd=r[4], stamp_s=h.stamp_s, seq=h.seq)


# -- ObjectPerception ------------------------------------------------------------------------
class PerceptionCodec:
    """Encode / decode :class:`ObjectPerception` (kind 4, 464 bytes).

    A world without an object sends zero cuboids and leaves :data:`PERCEPTION_HAS_OBJECT`
    clear; :func:`has_object` tells the two apart after decoding.
    """

    def __init__(self) -> None:
        self._w = _Writer(Kind.PERCEPTION)

    def encode(self, p: ObjectPerception) -> bytes:
        f = self._w.f64
        f[0:24] = np.asarray(p.handle_corners_world).reshape(24)
        f[24:48] = np.asarray(p.panel_corners_world).reshape(24)
        f[48:51] = p.base_pos_world
        f[51:55] = p.base_quat_xyzw
        flags = PERCEPTION_HAS_OBJECT if has_object(p) else 0
        return self._w.finish(flags, p.seq, p.stamp_s)

    @staticmethod
    def decode(buf: bytes) -> ObjectPerception:
        h = _check(buf, Kind.PERCEPTION)
        a = _floats(buf, Kind.PERCEPTION)
        has = bool(h.flags & PERCEPTION_HAS_OBJECT)
        if not has and np.any(a[0:48]):
            raise MessageError("PERCEPTION: cuboids are non-zero but the has-object flag is clear")
        return ObjectPerception(
            handle_corners_world=a[0:24].reshape(8, 3),
            panel_corners_world=a[24:48].reshape(8, 3),
            base_pos_world=a[48:51],
            base_quat_xyzw=a[51:55],
            stamp_s=h.stamp_s,
            seq=h.seq,
        )


def has_object(p: ObjectPerception) -> bool:
    """Whether a perception describes an object (a robot-only world sends zero cuboids)."""
    return bool(np.any(p.handle_corners_world) or np.any(p.panel_corners_world))


def no_object_perception(state: RobotState) -> ObjectPerception:
    """The perception of a robot-only world: zero cuboids, odometry from ``state``."""
    return ObjectPerception(
        handle_corners_world=np.zeros((8, 3)),
        panel_corners_world=np.zeros((8, 3)),
        base_pos_world=state.base_pos_world.copy(),
        base_quat_xyzw=state.base_quat_xyzw.copy(),
        stamp_s=state.stamp_s,
        seq=state.seq,
    )


# -- Episode control -------------------------------------------------------------------------
class EpisodeAction(IntEnum):
    """What an :class:`EpisodeControl` message asks or announces (carried in the header flags)."""

    RESET = 1  # client -> sim: start an episode
    BEGIN = 2  # sim -> all: an episode is starting (controller and planner reset)
    READY = 3  # controller / planner -> sim: reset done; period_s is my control period
    END = 4  # sim -> all: the episode is over (a SUMMARY follows)
    SHUTDOWN = 5  # anyone -> all: exit cleanly


class Role(IntEnum):
    NONE = 0
    SIM = 1
    CONTROLLER = 2
    PLANNER = 3
    CLIENT = 4


class Clock(IntEnum):
    UNSET = 0
    LOCKSTEP = 1
    REALTIME = 2


_EPISODE = struct.Struct("<QddBBH")  # seed, duration_s, period_s, sender, clock, text length
MAX_TEXT_BYTES = 4096


@dataclass(frozen=True)
class EpisodeControl:
    """Episode control (kind 5): reset, begin, ready, end, shutdown.

    Attributes:
        action: what it asks or announces.
        episode: episode number (the header's seq).
        seed: the episode's random seed.
        object_name: stored object name or path ("" = robot only).
        duration_s: episode length in sim time [s] (0 = until stopped).
        period_s: BEGIN: the physics step [s]; READY: the sender's control period [s].
        sender: who sent it.
        clock: lockstep or real time (BEGIN, RESET).
        stamp_s: sim time [s].
    """

    action: EpisodeAction
    episode: int
    seed: int = 0
    object_name: str = ""
    duration_s: float = 0.0
    period_s: float = 0.0
    sender: Role = Role.CLIENT
    clock: Clock = Clock.UNSET
    stamp_s: float = 0.0

    def encode(self) -> bytes:
        text = self.object_name.encode("utf-8")
        if len(text) > MAX_TEXT_BYTES:
            raise MessageError(f"EPISODE: object name of {len(text)} bytes exceeds {MAX_TEXT_BYTES}")
        if not 0 <= self.seed <= _U64_MAX:
            raise MessageError(f"EPISODE: seed {self.seed} out of u64 range")
        body = _EPISODE.pack(self.seed, self.duration_s, self.period_s, self.sender, self.clock, len(text)) + text
        head = HEADER.pack(MAGIC, SCHEMA_VERSION, Kind.EPISODE, self.action, len(body), self.episode, self.stamp_s)
        return head + body

    @staticmethod
    def decode(buf: bytes) -> EpisodeControl:
        h = _check(buf, Kind.EPISODE)
        if h.payload_len < _EPISODE.size:
            raise MessageError(f"EPISODE: payload of {h.payload_len} bytes, at least {_EPISODE.size} expected")
        seed, duration, period, sender, clock, n = _EPISODE.unpack_from(buf, HEADER_SIZE)
        if h.payload_len != _EPISODE.size + n or n > MAX_TEXT_BYTES:
            raise MessageError(f"EPISODE: text length {n} does not match the payload ({h.payload_len} bytes)")
        if not (np.isfinite(duration) and np.isfinite(period)) or duration < 0 or period < 0:
            raise MessageError("EPISODE: duration and period must be finite and >= 0")
        try:
            action, role, clk = EpisodeAction(h.flags), Role(sender), Clock(clock)
            text = bytes(buf[HEADER_SIZE + _EPISODE.size :]).decode("utf-8")
        except (ValueError, UnicodeDecodeError) as e:
            raise MessageError(f"EPISODE: {e}") from e
        return EpisodeControl(action, h.seq, seed, text, duration, period, role, clk, h.stamp_s)


# -- Summary ---------------------------------------------------------------------------------
MAX_SUMMARY_BYTES = 65535


def encode_summary(episode: int, summary: dict[str, Any], stamp_s: float = 0.0) -> bytes:
    """SUMMARY (kind 6): a UTF-8 JSON object describing episode ``episode``."""
    body = json.dumps(summary, allow_nan=False, separators=(",", ":")).encode("utf-8")
    if len(body) > MAX_SUMMARY_BYTES:
        raise MessageError(f"SUMMARY: {len(body)} bytes exceeds {MAX_SUMMARY_BYTES}")
    return HEADER.pack(MAGIC, SCHEMA_VERSION, Kind.SUMMARY, 0, len(body), episode, stamp_s) + body


def decode_summary(buf: bytes) -> tuple[int, dict[str, Any]]:
    """(episode, summary) of a SUMMARY message."""
    h = _check(buf, Kind.SUMMARY)
    try:
        obj = json.loads(bytes(buf[HEADER_SIZE:]).decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise MessageError(f"SUMMARY: not UTF-8 JSON ({e})") from e
    if not isinstance(obj, dict):
        raise MessageError("SUMMARY: payload is not a JSON object")
    return h.seq, obj


# -- counting rejects ------------------------------------------------------------------------
class RejectCounter:
    """Counts rejected messages per input and logs the first few of each, then every 100th.

    Thread-safe; ``counts()`` is what a service reports in its stats.
    """

    def __init__(self, logger: logging.Logger, log_first: int = 5) -> None:
        self._log = logger
        self._first = log_first
        self._counts: Counter[str] = Counter()
        self._lock = threading.Lock()

    def reject(self, source: str, error: Exception) -> None:
        with self._lock:
            self._counts[source] += 1
            n = self._counts[source]
        if n <= self._first or n % 100 == 0:
            self._log.warning("rejected message on %s (#%d): %s", source, n, error)

    @property
    def total(self) -> int:
        with self._lock:
            return sum(self._counts.values())

    def counts(self) -> dict[str, int]:
        with self._lock:
            return dict(self._counts)
