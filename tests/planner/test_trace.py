"""planner.trace: the feedback teacher shadows an actor on the idealised tracker or the legged robot."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from openheart.errors import ConfigError
from planner.trace import FINAL_STEPS, OUTCOMES, Trace, classify, main, summarise, trace

CKPT = Path(__file__).resolve().parents[2] / "planner" / "checkpoints" / "planner.pt"


def test_a_traced_episode_accounts_for_every_step() -> None:
    (t,) = trace(CKPT, ["train_13_drawer_handle"], episodes=1)
    assert t.steps is None  # listed only with every > 0
    assert sum(t.modes.values()) == 750  # 15 s at 50 Hz, one teacher mode per step
    assert set(t.modes) <= {"walk", "reach", "close", "pull", "release"}
    assert "walk" in t.modes  # every episode starts 1-3 m from the object
    assert 0.0 < t.min_ee_to_handle_m <= t.final_ee_to_handle_m  # the last FINAL_STEPS are a subset
    assert FINAL_STEPS < 750
    for f in (t.closed_fraction, t.gripper_agreement, t.on_handle_fraction, t.open_fraction):
        assert 0.0 <= f <= 1.0
    assert set(t.agreement_by_mode) == set(t.modes)
    # The overall agreement is the per-mode agreements weighted by the steps in each mode.
    weighted = sum(t.agreement_by_mode[m] * n for m, n in t.modes.items()) / 750
    assert abs(weighted - t.gripper_agreement) < 5e-3
    if "pull" in t.modes:
        assert t.pull_on_handle_fraction is not None and 0.0 <= t.pull_on_handle_fraction <= 1.0
        assert t.pull_finger_gap_m is not None and 0.0 <= t.pull_finger_gap_m < 0.1  # the gripper opens to 89 mm
        assert 1 <= t.pull_segments <= t.modes["pull"]
        assert t.pull_lead_m is not None and 0.0 <= t.pull_lead_m < 0.5
        assert t.pull_alignment is not None and -1.0 <= t.pull_alignment <= 1.0
    else:
        assert t.pull_on_handle_fraction is None and t.pull_finger_gap_m is None
        assert t.pull_segments == 0 and t.pull_lead_m is None and t.pull_alignment is None


def test_the_pull_assist_runs_as_in_the_eval_and_each_step_says_what_it_did() -> None:
    """By default the trace's actor sends its commands through the pull assist, as the eval's
    does; every changed step is marked in the step list, and their count is the trace's."""
    (t,) = trace(CKPT, ["train_13_drawer_handle"], episodes=1, every=1)
    assert t.steps is not None and len(t.steps) == 750
    assert t.pull_assist_steps is not None and t.pull_assist_held is not None
    marked = [r["assist"] for r in t.steps]
    assert set(marked) <= {"", "pull", "hold"}
    assert sum(m != "" for m in marked) == t.pull_assist_steps > 0  # this pull is assisted
    assert sum(m == "hold" for m in marked) == t.pull_assist_held
    for r in t.steps:
        if r["assist"] == "hold":  # a held release is sent closed
            assert r["close"]
    moved = [r["handle_moved_m"] for r in t.steps]
    assert moved[0] == 0.0 and min(moved) >= 0.0
    assert t.open_fraction > 0.1 and max(moved) > 0.02  # the drawer came out, its handle with it
    (bare,) = trace(CKPT, ["train_13_drawer_handle"], episodes=1, pull_assist=None, every=1)
    assert bare.pull_assist_steps is None and bare.pull_assist_held is None
    assert bare.steps is not None and {r["assist"] for r in bare.steps} == {""}


def test_cli_pull_assist_flags(capsys: pytest.CaptureFixture[str]) -> None:
    import json

    main([str(CKPT), "--objects", "train_13_drawer_handle", "--no-pull-assist"])
    assert json.loads(capsys.readouterr().out)["pull_assist_steps"] is None
    with pytest.raises(SystemExit, match="choose one"):
        main([str(CKPT), "--objects", "train_13_drawer_handle", "--no-pull-assist", "--pull-assist"])
    with pytest.raises(SystemExit, match="lead_min_m"):
        main([str(CKPT), "--objects", "train_13_drawer_handle", "--pull-assist", "lead_min_m=2"])


def test_every_nth_step_is_listed_with_both_leads() -> None:
    (t,) = trace(CKPT, ["train_13_drawer_handle"], episodes=1, every=100)
    assert t.steps is not None
    assert [r["t_s"] for r in t.steps] == [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0]
    assert {r["mode"] for r in t.steps} <= set(t.modes)
    for r in t.steps:
        assert abs(r["lead_along_m"]) < 0.5 and abs(r["label_lead_along_m"]) < 0.5
        if r["mode"] == "pull":  # the label leads the handle, within hold_m of the EE, by pull_lead_m
            assert r["teacher_close"] and r["label_lead_along_m"] >= 0.0
    with pytest.raises(ConfigError, match="--every -1"):
        trace(CKPT, ["train_13_drawer_handle"], episodes=1, every=-1)


def test_the_shadowing_teacher_must_be_a_feedback_teacher() -> None:
    with pytest.raises(ConfigError, match="feedback teacher"):
        trace(CKPT, ["train_13_drawer_handle"], episodes=1, teacher="scripted")


def test_unknown_objects_are_named_in_the_error() -> None:
    with pytest.raises(ConfigError, match="train_99_nothing"):
        trace(CKPT, ["train_13_drawer_handle", "train_99_nothing"], episodes=1)


def test_cli_prints_one_json_line_per_episode(capsys: pytest.CaptureFixture[str]) -> None:
    import json

    main([str(CKPT), "--objects", "train_13_drawer_handle", "--episodes", "1", "--summary"])
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 2 and '"object": "train_13_drawer_handle"' in lines[0]
    row, summary = json.loads(lines[0]), json.loads(lines[1])["summary"]
    assert row["outcome"] in OUTCOMES
    assert summary["episodes"] == 1 and summary["outcomes"][row["outcome"]] == 1
    assert summary["by_handle"]["handle"][row["outcome"]] == 1


def _trace(name: str, success: bool, modes: dict[str, int], pull_on: float | None) -> Trace:
    return Trace(name, 0, success, 0.5 if success else 0.1, modes, 0.01, 0.02, 0.5, 0.9, 0.1, {}, pull_on, None)


def test_outcome_classes() -> None:
    assert classify(_trace("a_bar", True, {"walk": 1, "pull": 9}, 0.0)) == "opened"
    assert classify(_trace("a_bar", False, {"walk": 5, "reach": 5}, None)) == "never_closed"
    assert classify(_trace("a_bar", False, {"reach": 5, "close": 5}, None)) == "closed_no_pull"
    assert classify(_trace("a_knob", False, {"close": 1, "pull": 9}, 0.05)) == "hooked"
    assert classify(_trace("a_knob", False, {"close": 1, "pull": 9}, 0.5)) == "grasped_short"
    s = summarise([_trace("x_knob", False, {"pull": 9}, 0.5), _trace("y_knob", True, {"pull": 9}, 0.5)])
    assert s["episodes"] == 2 and s["outcomes"]["grasped_short"] == 1 and s["outcomes"]["opened"] == 1
    assert s["by_handle"] == {"knob": {**dict.fromkeys(OUTCOMES, 0), "opened": 1, "grasped_short": 1}}


def test_trot_threshold_is_the_gaits() -> None:
    from controllers.gait import GaitConfig
    from planner.trace import trots

    s = GaitConfig().start_speed
    assert not trots(np.zeros(3)) and not trots(np.array([0.9 * s, 0.0, 0.0]))
    assert trots(np.array([0.0, 1.1 * s, 0.0])) and trots(np.array([0.0, 0.0, 1.1 * s / 0.3]))


def test_a_trace_on_the_legged_robot_is_the_evals_episode() -> None:
    """On ``qp`` the traced actor is the one ``openheart eval`` runs (its pull assist included):
    the same seed as the committed report's episode 0 on this object, and the same opening as
    that episode run here as the eval runs it. (The committed figures themselves reproduce episode by episode on the
    CPU they were made on; on another, the legged robot's episodes can part ways, since its
    floating-point sums need not round alike.)"""
    import json

    from openheart.evaluation import episode_seed, run_episode
    from planner.articulated import list_objects
    from planner.policy import QP_BASE_VEL_LIMIT, LearnedPlanner
    from planner.pull_assist import PullAssist

    report = json.loads((CKPT.parent / "eval_qp_test.json").read_text())
    row = next(r for r in report["per_episode"] if r["object"] == "test_12_drawer_bar" and r["episode"] == 0)
    k, obj = next((i, o) for i, o in enumerate(list_objects("test")) if o.name == "test_12_drawer_bar")
    seed = episode_seed(report["config"]["seed"], k, 0)
    evaluated = LearnedPlanner.from_checkpoint(CKPT, base_vel_limit=QP_BASE_VEL_LIMIT)
    evaluated.pull_assist = PullAssist()
    evald = run_episode(obj, evaluated, "qp", seed)
    (t,) = trace(CKPT, ["test_12_drawer_bar"], episodes=1, split="test", low_level="qp")
    assert t.seed == seed == row["seed"] and t.open_fraction == pytest.approx(evald.open_fraction, abs=2e-3)
    assert t.pull_assist_steps == evald.pull_assist_steps and t.pull_assist_held == evald.pull_assist_held
    assert t.trot_by_mode is not None and set(t.trot_by_mode) == set(t.modes)
    assert t.trot_by_mode["walk"] > 0.5  # the approach walks
    with pytest.raises(ConfigError, match="--low-level 'pd'"):
        trace(CKPT, ["test_12_drawer_bar"], episodes=1, low_level="pd")


def test_the_shadowing_teacher_takes_the_overrides_its_dagger_ran_with() -> None:
    with pytest.raises(ConfigError, match="no_such_field"):
        trace(CKPT, ["train_13_drawer_handle"], episodes=1, teacher_set=("no_such_field=1",))
    from planner.policy import LearnedPlanner
    from planner.teacher import FeedbackTeacher
    from planner.trace import TracingPlanner

    shadow = TracingPlanner(LearnedPlanner.from_checkpoint(CKPT), "feedback", ("knob_pinch_toward_hinge=true",))
    assert isinstance(shadow.expert, FeedbackTeacher) and shadow.expert.config.knob_pinch_toward_hinge
    (t,) = trace(CKPT, ["train_23_up_knob"], episodes=1, teacher_set=("knob_pinch_toward_hinge=true",))
    assert sum(t.modes.values()) == 750


def test_controller_overrides_reach_the_traced_episode(monkeypatch: pytest.MonkeyPatch) -> None:
    """``--controller-set`` (``controller_set``) goes to the episode as ``openheart eval`` passes
    it; a bad field or value, or a low level other than qp, is refused before any episode."""
    import openheart.evaluation as evaluation

    seen: list[tuple[str, tuple[str, ...]]] = []

    def first_episode(obj: object, planner: object, low_level: str, seed: int, **kw: tuple[str, ...]) -> None:
        seen.append((low_level, kw["controller_set"]))
        raise RuntimeError("stop after the first episode's arguments")

    monkeypatch.setattr(evaluation, "run_episode", first_episode)
    with pytest.raises(RuntimeError, match="stop after"):
        main([str(CKPT), "--objects", "test_12_drawer_bar", "--split", "test", "--low-level", "qp",
              "--controller-set", "grasp_wrist_yaw=false"])  # fmt: skip
    assert seen == [("qp", ("grasp_wrist_yaw=false",))]
    with pytest.raises(ConfigError, match="no_such_field"):
        trace(CKPT, ["test_12_drawer_bar"], 1, split="test", low_level="qp", controller_set=("no_such_field=1",))
    with pytest.raises(ConfigError, match="grasp_wrist_cos"):
        trace(CKPT, ["test_12_drawer_bar"], 1, split="test", low_level="qp", controller_set=("grasp_wrist_cos=2",))
    with pytest.raises(ConfigError, match="qp only"):
        trace(CKPT, ["test_12_drawer_bar"], 1, split="test", controller_set=("grasp_wrist_yaw=false",))
    assert len(seen) == 1
