"""The pull assist (the learned planner's default) through the services' path: the planner
factory, the planner service's command line, and ``openheart run`` with three real processes
over Zenoh."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from openheart.errors import ConfigError
from openheart.planners import make_planner
from openheart.services.launcher import Stack, StackConfig
from openheart.transport import ZenohSettings
from planner.pull_assist import PullAssist

DRAWER = "train_13_drawer_handle"


def test_the_factory_and_the_launcher_carry_the_assist() -> None:
    assert isinstance(make_planner("learned").pull_assist, PullAssist)  # type: ignore[attr-defined]
    assert make_planner("learned", pull_assist=False).pull_assist is None  # type: ignore[attr-defined]
    on = Stack(StackConfig(planner="learned"))._argv("planner", ZenohSettings())
    off = Stack(StackConfig(planner="learned", pull_assist=False))._argv("planner", ZenohSettings())
    assert "--no-pull-assist" not in on and "--no-pull-assist" in off
    assert "--no-pull-assist" not in Stack(StackConfig(pull_assist=False))._argv("sim", ZenohSettings())
    scripted = Stack(StackConfig(planner="scripted", pull_assist=False))._argv("planner", ZenohSettings())
    assert "--no-pull-assist" not in scripted  # the scripted planner has none to turn off
    from openheart.commands.services import _make_planner

    assert isinstance(_make_planner("learned", "handle", None).pull_assist, PullAssist)
    assert _make_planner("learned", "handle", None, False).pull_assist is None
    assert not hasattr(_make_planner("scripted", "handle", None, False), "pull_assist")


def test_the_cli_refuses_the_assist_for_the_scripted_planner(capsys: pytest.CaptureFixture[str]) -> None:
    from openheart.cli import main

    assert main(["run", "--planner", "scripted", "--pull-assist", "--seconds", "0.1"]) == 2
    assert "learned only" in capsys.readouterr().err
    assert main(["run", "--attach", "--pull-assist", "--planner", "learned", "--seconds", "0.1"]) == 2
    assert "drop --attach" in capsys.readouterr().err
    assert main(["run", "--attach", "--no-pull-assist", "--planner", "learned", "--seconds", "0.1"]) == 2
    assert "drop --attach" in capsys.readouterr().err
    from openheart.commands.services import _make_planner

    with pytest.raises(ConfigError, match="learned only"):  # the planner service's own check
        _make_planner("scripted", "handle", None, True)


def test_openheart_run_with_the_assist_over_zenoh() -> None:
    """The default run with an object: the learned planner, its assist on."""
    p = subprocess.run(
        [sys.executable, "-m", "openheart.cli", "run", "--object", DRAWER, "--seconds", "1", "--json"],
        capture_output=True,
        text=True,
        timeout=240,
    )
    assert p.returncode == 0, p.stderr[-2000:]
    s = json.loads(p.stdout)
    assert s["aborted"] is None and s["object"] == DRAWER
    assert s["command"]["pull_assist"] is True and s["command"]["planner"] == "learned"
    assert s["services"]["exit_codes"] == {"sim": 0, "controller": 0, "planner": 0}
