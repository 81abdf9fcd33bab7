"""Sim-in-loop over Zenoh: the real services as separate processes, real sessions on loopback.

One stack (simulator, controller, planner) serves the first tests; the liveliness and
shutdown tests start their own, since they kill services.
"""

from __future__ import annotations

import importlib.util
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from openheart.contracts import Command, JointCommand
from openheart.keys import Keys
from openheart.lowlevel import make_low_level
from openheart.messages import SCHEMA_VERSION, CommandCodec, JointCommandCodec
from openheart.planners import make_planner
from openheart.services.inprocess import run_episode
from openheart.services.launcher import Stack, StackConfig
from openheart.services.simnode import SimNode
from openheart.transport import Liveliness, ZenohSettings, wait_until

pytestmark = pytest.mark.timeout(240)

#: The whole-body QP when it is installed, else the joint-PD stand.
LOW_LEVEL = "qp" if importlib.util.find_spec("controllers.wbc") is not None else "pd"
LEASE_MS = 500
DRAWER = "train_12_drawer_bar"


def _stats(stack: Stack, service: str) -> dict:  # type: ignore[type-arg]
    assert stack.bus is not None
    replies = stack.bus.query(Keys(stack.cfg.robot).stats(service), timeout_s=2.0)
    assert replies, f"no stats from {service}"
    return json.loads(replies[0])


@pytest.fixture(scope="module")
def stack() -> Iterator[Stack]:
    cfg = StackConfig(low_level=LOW_LEVEL, planner_mode="stand", zenoh=ZenohSettings(lease_ms=LEASE_MS))
    with Stack(cfg) as st:
        st.wait_ready(120)
        yield st


def test_three_processes_stand_for_5_s_in_lockstep(stack: Stack) -> None:
    s = stack.episode(None, seed=0, seconds=5.0)
    assert s["aborted"] is None, s
    assert s["clock"] == "lockstep" and s["physics_steps"] == 2500 and s["planner_steps"] == 250
    assert not s["fell"] and s["base_height_min_m"] > 0.25
    assert s["extra"]["controller"]["steps"] == 2500 and s["extra"]["planner"]["steps"] == 250
    assert s["extra"]["controller"]["low_level"] == LOW_LEVEL
    assert s["rejected_messages"] == 0 and s["stale_messages"] == 0
    assert len({p.pid for p in stack.procs.values()}) == 3 and all(p.poll() is None for p in stack.procs.values())


def test_lockstep_is_reproducible_and_equals_in_process(stack: Stack) -> None:
    a = stack.episode(None, seed=4, seconds=1.0)
    b = stack.episode(None, seed=4, seconds=1.0)
    ref = run_episode(SimNode(), make_low_level(LOW_LEVEL), make_planner("scripted", mode="stand"), 1.0, seed=4)
    assert a["final_digest"] == b["final_digest"] == ref.final_digest


def test_malformed_and_wrong_version_messages_are_rejected_and_counted(stack: Stack) -> None:
    assert stack.bus is not None
    keys = Keys(stack.cfg.robot)
    before_ctrl = _stats(stack, "controller")["rejected"]
    before_sim = _stats(stack, "sim")["rejected"]
    good = CommandCodec().encode(Command.default())
    wrong_version = good[:2] + bytes([SCHEMA_VERSION + 1]) + good[3:]
    nan = good[:24] + b"\xff" * 8 + good[32:]
    cmd_pub = stack.bus.publisher(keys.command)
    for bad in (b"garbage", wrong_version, nan, good[:-1]):
        cmd_pub(bad)
    stack.bus.publisher(keys.state)(b"OH" + b"\0" * 40)
    stack.bus.publisher(keys.joint_command)(JointCommandCodec().encode(JointCommand(np.zeros(19)))[:100])

    def counted() -> bool:
        ctrl, sim = _stats(stack, "controller")["rejected"], _stats(stack, "sim")["rejected"]
        return (
            ctrl.get("command", 0) - before_ctrl.get("command", 0) == 4
            and ctrl.get("state", 0) - before_ctrl.get("state", 0) == 1
            and sim.get("joint_command", 0) - before_sim.get("joint_command", 0) == 1
        )

    assert wait_until(counted, timeout_s=10.0), (_stats(stack, "controller"), _stats(stack, "sim"))
    # ... and nobody crashed: the next episode runs.
    s = stack.episode(None, seed=0, seconds=0.2)
    assert s["aborted"] is None and all(p.poll() is None for p in stack.procs.values())


def test_realtime_clock_runs_on_the_wall_clock(stack: Stack) -> None:
    s = stack.episode(None, seed=0, seconds=1.0, clock="realtime")
    assert s["aborted"] is None and s["clock"] == "realtime"
    assert s["wall_s"] >= 0.95 * s["sim_s"]
    assert isinstance(s["missed_deadlines"], int) and 0 <= s["missed_deadlines"] <= s["physics_steps"]
    # Standing needs the controller to keep up with 500 Hz: on a machine too slow for that the
    # deadlines are missed (and counted) and the robot may fall; only a kept-up run must stand.
    if s["missed_deadlines"] <= 0.05 * s["physics_steps"]:
        assert not s["fell"]


def test_an_episode_with_an_object(stack: Stack) -> None:
    pytest.importorskip("openheart.objects")
    s = stack.episode(DRAWER, seed=0, seconds=0.5)
    assert s["aborted"] is None and s["object"] == DRAWER
    assert s["open_fraction_max"] is not None and s["success"] is False


@pytest.mark.slow
def test_the_scripted_planner_opens_a_drawer_over_zenoh() -> None:
    pytest.importorskip("openheart.objects")
    with Stack(StackConfig(low_level=LOW_LEVEL, planner_mode="handle")) as st:
        st.wait_ready(120)
        s = st.episode(DRAWER, seed=0, seconds=9.0)
    assert s["aborted"] is None
    # The opening is the planner's and the low level's doing; whether the robot stays up
    # while the drawer comes out depends on the low level, so it is reported, not asserted.
    assert s["success"] is True and s["open_fraction_max"] >= 0.33


def test_a_killed_service_is_seen_by_the_others() -> None:
    cfg = StackConfig(
        low_level="pd",
        planner_mode="stand",
        zenoh=ZenohSettings(lease_ms=LEASE_MS),
        extra_args={"sim": ["--start-timeout", "2"]},
    )
    with Stack(cfg) as st:
        st.wait_ready(120)
        assert st.bus is not None
        watch = Liveliness(st.bus, Keys(cfg.robot).alive_any)
        st.procs["planner"].send_signal(signal.SIGKILL)
        t = time.monotonic()
        assert watch.wait_gone("planner", timeout_s=5.0)

        def seen_by(service: str) -> bool:
            return ["planner", False] in _stats(st, service)["peer_events"]

        assert wait_until(lambda: seen_by("sim") and seen_by("controller"), timeout_s=5.0)
        assert time.monotonic() - t < 5.0
        # The simulator will not start an episode without its planner.
        s = st.episode(None, seed=0, seconds=0.5)
        assert s["aborted"] is not None and "planner" in s["aborted"]


def _session_processes(sid: int) -> list[int]:
    """PIDs (not zombies) whose session id is ``sid``."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2 :].split()
        if fields[0] != "Z" and int(fields[3]) == sid:
            out.append(int(d.name))
    return out


def _openheart(*args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "openheart.cli", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def test_openheart_run_writes_a_summary_and_leaves_no_process(tmp_path: Path) -> None:
    p = _openheart("run", "--low-level", "pd", "--seconds", "1", "--json", "--out", str(tmp_path))
    out, err = p.communicate(timeout=180)
    assert p.returncode == 0, err
    s = json.loads(out)
    assert s["aborted"] is None and s["sim_s"] == pytest.approx(1.0)
    assert s["services"]["exit_codes"] == {"sim": 0, "controller": 0, "planner": 0}
    assert json.loads((tmp_path / "summary.json").read_text())["final_digest"] == s["final_digest"]
    assert {f.name for f in (tmp_path / "logs").iterdir()} == {"sim.log", "controller.log", "planner.log"}
    assert wait_until(lambda: _session_processes(p.pid) == [], timeout_s=5.0)


def test_ctrl_c_stops_everything(tmp_path: Path) -> None:
    p = _openheart("run", "--low-level", "pd", "--seconds", "600", "--out", str(tmp_path))
    sim_log = tmp_path / "logs" / "sim.log"

    def episode_running() -> bool:
        return sim_log.is_file() and "begins" in sim_log.read_text(errors="replace")

    assert wait_until(episode_running, timeout_s=120.0)
    assert len(_session_processes(p.pid)) >= 4  # the launcher and its three services
    os.killpg(p.pid, signal.SIGINT)  # what the terminal does on Ctrl-C
    p.communicate(timeout=30)
    assert p.returncode == 130
    assert wait_until(lambda: _session_processes(p.pid) == [], timeout_s=10.0), _session_processes(p.pid)
