"""The console script, run as a user would."""

from __future__ import annotations

import json
import subprocess
import sys


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "openheart.cli", *args], capture_output=True, text=True, timeout=300)


def test_help_lists_commands() -> None:
    r = _run("--help")
    assert r.returncode == 0
    assert "robot" in r.stdout


def test_robot_info_json() -> None:
    r = _run("robot", "info", "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    for key in ("nq", "nv", "nu", "mass_kg", "joint_names", "fk_max_err_m"):
        assert key in info
    assert info["fk_max_err_m"] <= 1e-6
    assert info["nq"] == 27 and info["nv"] == 26 and info["nu"] == 19


def test_eval_rejects_stochastic_for_the_scripted_planner() -> None:
    r = _run("eval", "--planner", "scripted", "--stochastic", "--episodes", "1", "--json")
    assert r.returncode != 0
    assert "--stochastic" in r.stderr


def test_eval_refuses_a_bad_teacher_setting_and_one_for_another_planner() -> None:
    r = _run("eval", "--planner", "teacher", "--teacher-set", "back_up=0.4", "--episodes", "1", "--json")
    assert r.returncode != 0 and "back_up_x_m" in r.stderr  # names the fields it knows
    r = _run("eval", "--teacher-set", "back_up_x_m=0.45", "--episodes", "1", "--json")
    assert r.returncode != 0 and "--teacher-set" in r.stderr


def test_eval_refuses_a_bad_tracker_setting_and_one_for_the_legged_robot() -> None:
    r = _run("eval", "--low-level", "ideal", "--tracker-set", "trot_sway=0.1", "--episodes", "1", "--json")
    assert r.returncode != 0 and "trot_sway_vel_mps" in r.stderr  # names the fields it knows
    r = _run("eval", "--tracker-set", "trot_sway_vel_mps=0.04,0.09", "--episodes", "1", "--json")
    assert r.returncode != 0 and "--low-level ideal" in r.stderr


def test_eval_refuses_a_bad_controller_setting_and_one_for_another_low_level() -> None:
    r = _run("eval", "--controller-set", "grasp_wrist=1", "--episodes", "1", "--json")
    assert r.returncode != 0 and "grasp_wrist_yaw" in r.stderr  # names the fields it knows
    r = _run("eval", "--controller-set", "grasp_wrist_cos=2", "--episodes", "1", "--json")
    assert r.returncode != 0 and "grasp_wrist_cos" in r.stderr
    r = _run("eval", "--low-level", "ideal", "--controller-set", "grasp_wrist_yaw=false", "--episodes", "1", "--json")
    assert r.returncode != 0 and "--low-level qp" in r.stderr


def test_eval_compare_reads_two_reports_and_refuses_a_broken_one(tmp_path) -> None:
    row = {"object": "test_00_left_bar", "direction": "left", "episode": 0, "seed": 0}
    (tmp_path / "a.json").write_text(json.dumps({"per_episode": [{**row, "success": False}]}))
    (tmp_path / "b.json").write_text(json.dumps({"per_episode": [{**row, "success": True}]}))
    (tmp_path / "bad.json").write_text('{"per_episode": [')
    r = _run("eval-compare", str(tmp_path / "a.json"), str(tmp_path / "b.json"), "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["gained"] == 1
    r = _run("eval-compare", str(tmp_path / "a.json"), str(tmp_path / "bad.json"))
    assert r.returncode == 2 and "report B" in r.stderr and "not a readable eval JSON" in r.stderr


def test_a_closed_output_pipe_ends_the_command_quietly(tmp_path) -> None:
    """``openheart eval-compare A B | head`` with the reader gone: no traceback, exit 141."""
    import os

    row = {"object": "test_00_left_bar", "direction": "left", "episode": 0, "seed": 0, "success": True}
    (tmp_path / "a.json").write_text(json.dumps({"per_episode": [row]}))
    r_fd, w_fd = os.pipe()
    os.close(r_fd)  # every write to stdout now fails with EPIPE
    try:
        r = subprocess.run(
            [sys.executable, "-m", "openheart.cli", "eval-compare", str(tmp_path / "a.json"), str(tmp_path / "a.json")],
            stdout=w_fd,
            stderr=subprocess.PIPE,
            text=True,
            timeout=300,
        )
    finally:
        os.close(w_fd)
    assert r.returncode == 141 and "Traceback" not in r.stderr, r.stderr


def test_eval_names_checkpoints_relative_to_the_working_directory(tmp_path, monkeypatch) -> None:
    from pathlib import Path

    from openheart.commands.eval import _shown

    monkeypatch.chdir(tmp_path)
    assert _shown(tmp_path / "runs" / "model.pt") == "runs/model.pt"
    assert _shown(Path("runs/model.pt")) == "runs/model.pt"
    outside = Path("/nonexistent-root/model.pt")
    assert _shown(outside) == str(outside)


def test_run_with_an_object_defaults_to_the_learned_planner(tmp_path) -> None:
    # The committed checkpoint drives an object episode unless --planner says otherwise;
    # a robot-only run (nothing to open) keeps the scripted planner.
    r = _run("run", "--inprocess", "--low-level", "pd", "--object", "train_12_drawer_bar", "--seconds", "0.2",
             "--json")  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1])["command"]["planner"] == "learned"
    r = _run("run", "--inprocess", "--low-level", "pd", "--seconds", "0.2", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1])["command"]["planner"] == "scripted"
