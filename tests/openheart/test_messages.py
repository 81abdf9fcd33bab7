"""The wire format: exact round trips, the documented layout, and every rejection."""

from __future__ import annotations

import json
import logging
import struct

import numpy as np
import pytest

from openheart.contracts import N_ACTUATORS, Command, JointCommand, ObjectPerception, RobotState
from openheart.errors import ConfigError, MessageError
from openheart.keys import Keys
from openheart.messages import (
    HEADER_SIZE,
    SCHEMA_VERSION,
    STATE_PERCEPTION_FRESH,
    STATE_PLANNER_TICK,
    Clock,
    CommandCodec,
    EpisodeAction,
    EpisodeControl,
    JointCommandCodec,
    Kind,
    PerceptionCodec,
    RejectCounter,
    Role,
    StateCodec,
    decode_summary,
    encode_summary,
    has_object,
    message_size,
    no_object_perception,
    peek_header,
)
from openheart.transport import Inbox, Liveliness, LocalBus, LocalNetwork, key_matches


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(7)


def _state(rng: np.random.Generator) -> RobotState:
    return RobotState(
        stamp_s=1.234,
        q=rng.normal(size=27),
        v=rng.normal(size=26),
        tau=rng.normal(size=19),
        imu_quat_xyzw=rng.normal(size=4),
        gyro=rng.normal(size=3),
        acc=rng.normal(size=3),
        foot_contact=np.array([True, False, True, True]),
        seq=12345,
    )


def _same(a: object, b: object) -> None:
    for name in a.__dataclass_fields__:  # type: ignore[attr-defined]
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, np.ndarray):
            assert x.shape == np.asarray(y).shape and np.array_equal(x, y), name
            assert np.asarray(x).tobytes() == np.asarray(y).tobytes(), name  # bit for bit
        else:
            assert x == y, name


def test_sizes_are_fixed() -> None:
    assert HEADER_SIZE == 24
    assert message_size(Kind.COMMAND) == 24 + 8 * 10 == 104
    assert message_size(Kind.ROBOT_STATE) == 24 + 8 * 82 == 680
    assert message_size(Kind.JOINT_COMMAND) == 24 + 8 * 95 == 784
    assert message_size(Kind.PERCEPTION) == 24 + 8 * 55 == 464


def test_command_round_trip_and_layout() -> None:
    c = Command(
        np.array([0.5, -0.1, 0.3]),
        np.array([0.0, 0.0, 0.38268343, 0.92387953]),
        np.array([0.2, 0.0, -0.1]),
        True,
        41,
        0.82,
    )
    buf = CommandCodec().encode(c)
    _same(c, CommandCodec.decode(buf))
    # The layout of docs/wire-format.md, read by hand.
    magic, ver, kind, flags, plen, seq, stamp = struct.unpack_from("<2sBBHHQd", buf, 0)
    assert (magic, ver, kind, flags, plen, seq, stamp) == (b"OH", SCHEMA_VERSION, 1, 1, 80, 41, 0.82)
    assert struct.unpack_from("<10d", buf, 24) == (0.5, -0.1, 0.3, 0.0, 0.0, 0.38268343, 0.92387953, 0.2, 0.0, -0.1)


def test_state_round_trip_keeps_contacts_and_schedule_flags(rng: np.random.Generator) -> None:
    s = _state(rng)
    buf = StateCodec().encode(s, STATE_PLANNER_TICK | STATE_PERCEPTION_FRESH)
    h = peek_header(buf)
    assert h.flags == 0b1101 | STATE_PLANNER_TICK | STATE_PERCEPTION_FRESH
    _same(s, StateCodec.decode(buf))
    # The offsets of docs/wire-format.md.
    for offset, field in ((24, s.q), (240, s.v), (448, s.tau), (600, s.imu_quat_xyzw), (632, s.gyro), (656, s.acc)):
        assert struct.unpack_from(f"<{len(field)}d", buf, offset) == tuple(field)


def test_joint_command_round_trip(rng: np.random.Generator) -> None:
    tau, q, qd, kp, kd = (rng.normal(size=N_ACTUATORS) for _ in range(5))
    j = JointCommand(tau, q, qd, kp, kd, stamp_s=3.5, seq=9)
    buf = JointCommandCodec().encode(j)
    _same(j, JointCommandCodec.decode(buf))
    assert struct.unpack_from(f"<{N_ACTUATORS}d", buf, 24 + 3 * 8 * N_ACTUATORS) == tuple(j.kp)


def test_perception_round_trip_with_and_without_object(rng: np.random.Generator) -> None:
    p = ObjectPerception(
        rng.normal(size=(8, 3)), rng.normal(size=(8, 3)), rng.normal(size=3), rng.normal(size=4), 0.1, 50
    )
    buf = PerceptionCodec().encode(p)
    assert peek_header(buf).flags == 1
    _same(p, PerceptionCodec.decode(buf))
    assert struct.unpack_from("<3d", buf, 216) == tuple(p.panel_corners_world[0])
    assert struct.unpack_from("<7d", buf, 408) == (*p.base_pos_world, *p.base_quat_xyzw)
    empty = no_object_perception(_state(rng))
    buf = PerceptionCodec().encode(empty)
    assert peek_header(buf).flags == 0
    assert not has_object(PerceptionCodec.decode(buf))


def test_episode_and_summary_round_trip() -> None:
    m = EpisodeControl(
        EpisodeAction.RESET, 7, 2**63 + 5, "train_00_left_bar", 15.0, 0.002, Role.CLIENT, Clock.REALTIME, 0.0
    )
    raw = m.encode()
    assert EpisodeControl.decode(raw) == m
    assert len(raw) == 52 + len("train_00_left_bar") and peek_header(raw).flags == EpisodeAction.RESET
    assert struct.unpack_from("<QddBBH", raw, 24) == (2**63 + 5, 15.0, 0.002, Role.CLIENT, Clock.REALTIME, 17)
    buf = encode_summary(7, {"rtf": 3.0, "object": "x"})
    assert decode_summary(buf) == (7, {"rtf": 3.0, "object": "x"})


def test_codecs_reuse_their_buffer_but_return_independent_bytes(rng: np.random.Generator) -> None:
    codec = StateCodec()
    a, b = codec.encode(_state(rng)), codec.encode(_state(rng))
    assert a != b and StateCodec.decode(a).q[0] != StateCodec.decode(b).q[0]


# -- rejections ----------------------------------------------------------------------------------
def _cmd() -> bytes:
    return CommandCodec().encode(Command.default())


@pytest.mark.parametrize(
    ("mutate", "match"),
    [
        (lambda b: b[:10], "shorter than"),
        (lambda b: b"XX" + b[2:], "magic"),
        (lambda b: b[:2] + bytes([SCHEMA_VERSION + 1]) + b[3:], "schema version"),
        (lambda b: b[:3] + bytes([Kind.ROBOT_STATE]) + b[4:], "expected a COMMAND"),
        (lambda b: b + b"\0" * 8, "payload"),
        (lambda b: b[:-8], "payload"),
        (lambda b: b[:4] + struct.pack("<H", 0x80) + b[6:], "undefined flag"),
        (lambda b: b[:16] + struct.pack("<d", float("nan")) + b[24:], "non-finite stamp"),
        (lambda b: b[:24] + struct.pack("<d", float("inf")) + b[32:], "non-finite value at payload float 0"),
    ],
)
def test_bad_commands_are_rejected(mutate, match: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(MessageError, match=match):
        CommandCodec.decode(bytes(mutate(bytearray(_cmd()))))


def test_perception_flag_must_match_the_cuboids(rng: np.random.Generator) -> None:
    p = ObjectPerception(rng.normal(size=(8, 3)), rng.normal(size=(8, 3)), np.zeros(3), np.array([0, 0, 0, 1.0]))
    buf = bytearray(PerceptionCodec().encode(p))
    buf[4:6] = struct.pack("<H", 0)
    with pytest.raises(MessageError, match="has-object"):
        PerceptionCodec.decode(bytes(buf))


def test_bad_episode_messages_are_rejected() -> None:
    good = EpisodeControl(EpisodeAction.BEGIN, 1, object_name="abc").encode()
    with pytest.raises(MessageError, match="payload bytes"):
        EpisodeControl.decode(good[:-1])
    wrong_len = bytearray(good)
    wrong_len[50:52] = struct.pack("<H", 2)  # the text-length field (offset 50)
    with pytest.raises(MessageError, match="text length"):
        EpisodeControl.decode(bytes(wrong_len))
    bad_action = bytearray(good)
    bad_action[4:6] = struct.pack("<H", 99)
    with pytest.raises(MessageError):
        EpisodeControl.decode(bytes(bad_action))
    bad_text = bytearray(good)
    bad_text[-1] = 0xFF
    with pytest.raises(MessageError):
        EpisodeControl.decode(bytes(bad_text))
    with pytest.raises(MessageError, match="SUMMARY"):
        decode_summary(encode_summary(1, {})[:24] + b"[1]")


def test_reject_counter_counts_and_logs(caplog: pytest.LogCaptureFixture) -> None:
    counter = RejectCounter(logging.getLogger("t"), log_first=2)
    with caplog.at_level(logging.WARNING):
        for _ in range(3):
            counter.reject("command", MessageError("bad"))
        counter.reject("state", MessageError("bad"))
    assert counter.counts() == {"command": 3, "state": 1} and counter.total == 4
    assert len(caplog.records) == 3  # the first two of "command", the first of "state"


# -- keys and the in-memory bus ------------------------------------------------------------------
def test_keys_have_a_prefix_per_robot() -> None:
    a, b = Keys("go2"), Keys("go2_b")
    assert a.state == "openheart/go2/state" and b.state == "openheart/go2_b/state"
    assert a.alive("sim") == "openheart/go2/alive/sim" and key_matches(a.alive_any, a.alive("planner"))
    assert not key_matches(a.alive_any, b.alive("planner"))
    assert not key_matches(a.state, a.planner_state)
    for bad in ("", "a/b", "a*", "x y"):
        with pytest.raises(ConfigError):
            Keys(bad)


def test_key_matching() -> None:
    assert key_matches("a/*/c", "a/b/c") and not key_matches("a/*", "a/b/c")
    assert key_matches("a/**", "a/b/c") and key_matches("a/**", "a")
    assert not key_matches("a/b", "a/c")


def test_local_bus_delivers_in_order_and_tracks_liveliness() -> None:
    net = LocalNetwork()
    a, b = LocalBus(net), LocalBus(net)
    inbox = Inbox()
    b.subscribe("k/x", inbox, 3)
    events: list[tuple[str, bool]] = []
    live = Liveliness(b, "k/alive/*", lambda s, up: events.append((s, up)))
    pub = a.publisher("k/x")
    for i in range(5):
        pub(bytes([i]))
    assert [inbox.get(0.1) for _ in range(5)] == [(3, bytes([i])) for i in range(5)]
    a.declare_token("k/alive/sim")
    assert live.is_alive("sim")
    a.serve("k/stats/sim", lambda: json.dumps({"n": 1}).encode())
    assert b.query("k/stats/*", 0.1) == [b'{"n": 1}']
    a.close()
    assert not live.is_alive("sim") and events == [("sim", True), ("sim", False)]


def test_a_stop_request_is_marked_at_once_and_queued_behind_earlier_items() -> None:
    """A signal handler's stop is seen by the service at once (``stop_requested``), while
    its item keeps its place in the queue: a peer's going down queued before it (the same
    Ctrl-C stopped the peer first) can be read as the stop it is."""
    inbox = Inbox()
    inbox.put(5, b"peer down")
    assert not inbox.stop_requested
    inbox.request_stop(8, b"2")
    assert inbox.stop_requested
    assert inbox.get(0.1) == (5, b"peer down") and inbox.get(0.1) == (8, b"2")
