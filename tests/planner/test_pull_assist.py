"""PullAssist (``openheart eval --pull-assist``): a held pull's EE lead lengthened and turned
toward the way the handle moves."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from openheart.contracts import Command, ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.rotations import rot_z, yaw_of_quat
from planner.kinematics import arm_kinematics
from planner.pull_assist import PullAssist, PullAssistConfig
from robots import spec


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> np.ndarray:
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


#: A cabinet front at x in [0, 0.02] facing -x (toward the robot), a vertical bar on it.
PANEL = _box((0.0, -0.4, 0.2), (0.02, 0.4, 1.0))
BAR = _box((-0.04, -0.21, 0.55), (0.0, -0.19, 0.75))
NORMAL = np.array([-1.0, 0.0, 0.0])
#: Left-finger position at which the pads are 3 cm apart (closed on a handle).
HOLD_Q = 0.015 + spec.FINGER_PAD_INSET_M


def _perception(yaw: float = 0.3) -> ObjectPerception:
    return ObjectPerception(
        BAR, PANEL, np.array([-0.6, -0.2, 0.33]), np.array([0, 0, np.sin(yaw / 2), np.cos(yaw / 2)])
    )


def _state(base: np.ndarray, yaw: float = 0.3, finger_q: float = HOLD_Q) -> RobotState:
    q = np.zeros(27)
    q[:3], q[3:7] = base, [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)]
    q[7 + spec.JOINT_NAMES.index("left_finger")] = finger_q
    return RobotState(stamp_s=0.0, q=q, v=np.zeros(26))


def _command(assist: PullAssist, state: RobotState, lead_world: np.ndarray, close: bool = True) -> Command:
    """The command whose EE target is ``lead_world`` ahead of the measured EE."""
    r = rot_z(yaw_of_quat(state.base_quat_xyzw))
    goal = assist.ee_world(state) + lead_world
    return Command(r.T @ (goal - state.base_pos_world), np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3), close)


def _lead(assist: PullAssist, state: RobotState, cmd: Command) -> np.ndarray:
    r = rot_z(yaw_of_quat(state.base_quat_xyzw))
    return state.base_pos_world + r @ cmd.ee_pos_m - assist.ee_world(state)


def _held(assist: PullAssist, base: np.ndarray) -> RobotState:
    """Reset, then the steps closing on the handle (pressing into it, as the close phase does),
    so the next step holds it."""
    assist.reset(_perception())
    s = _state(base)
    for _ in range(assist.config.settle_steps):
        c = _command(assist, s, -0.01 * NORMAL)
        assert assist(c, s) is c
    return s


def test_a_short_outward_lead_is_lengthened_along_its_own_direction() -> None:
    assist = PullAssist()
    s = _held(assist, np.array([-0.6, -0.2, 0.33]))
    lead = np.array([-0.008, 0.004, 0.0])  # 9 mm, mostly out of the panel
    out = assist(_command(assist, s, lead), s)
    got = _lead(assist, s, out)
    assert np.linalg.norm(got) == pytest.approx(0.05, abs=1e-9)
    np.testing.assert_allclose(got / np.linalg.norm(got), lead / np.linalg.norm(lead), atol=1e-9)
    assert assist.active_steps == 1


def test_a_lead_along_the_panel_is_turned_out_of_it() -> None:
    """A stalled student pushing a top-hinged flap straight up: the pull is turned to 45 degrees
    out of the panel (outward_floor 1), and past pass_below it is left alone."""
    assist = PullAssist(PullAssistConfig(outward_floor=1.0, pass_below=-0.5))
    s = _held(assist, np.array([-0.6, -0.2, 0.33]))
    up = np.array([0.0, 0.0, 0.009])
    got = _lead(assist, s, assist(_command(assist, s, up), s))
    want = np.array([-1.0, 0.0, 1.0]) / np.sqrt(2.0) * 0.05
    np.testing.assert_allclose(got, want, atol=1e-9)
    slanted = np.array([0.006, 0.0, 0.008])  # cosine -0.6 with the outward normal
    c = _command(assist, s, slanted)
    assert assist(c, s) is c
    default = PullAssist()  # the default passes a lead along the panel as it is
    s = _held(default, np.array([-0.6, -0.2, 0.33]))
    c = _command(default, s, up)
    assert default(c, s) is c


def test_commands_that_are_not_a_held_outward_pull_pass_unchanged() -> None:
    # Neither the close-phase pin nor the lead cap (tested below): this is the held test alone.
    assist = PullAssist(PullAssistConfig(close_pin_steps=0, lead_max_m=0.0))
    base = np.array([-0.6, -0.2, 0.33])
    s = _held(assist, base)  # the first settle_steps closed steps pass: the fingers are closing
    inward = _command(assist, s, -0.01 * NORMAL)
    assert assist(inward, s) is inward  # pressing into the handle, as the close phase does
    open_cmd = _command(assist, s, 0.01 * NORMAL, close=False)
    assert assist(open_cmd, s) is open_cmd  # letting go
    picky = PullAssist(PullAssistConfig(hold_finger_min_m=0.02, settle_steps=1, close_pin_steps=0))
    picky.reset(_perception())
    s_empty = _state(base, finger_q=spec.FINGER_PAD_INSET_M + 0.005)  # fingers 1 cm apart
    for _ in range(3):
        empty = _command(picky, s_empty, 0.01 * NORMAL)
        assert picky(empty, s_empty) is empty
    _held(assist, base)
    closing = _state(base, finger_q=HOLD_Q + 0.01)
    c = _command(assist, closing, 0.01 * NORMAL)
    assert assist(c, closing) is c  # the fingers still moving (1 m/s)
    long_lead = _held(assist, base)
    far = _command(assist, long_lead, 0.08 * NORMAL)
    np.testing.assert_allclose(_lead(assist, long_lead, assist(far, long_lead)), 0.08 * NORMAL, atol=1e-9)
    assert assist.active_steps == 1


def test_the_lead_turns_toward_the_handles_motion() -> None:
    """A side door swings the handle out and sideways: once the EE has moved, the pull follows."""
    cfg = PullAssistConfig(window_steps=5)
    assist = PullAssist(cfg)
    base = np.array([-0.6, -0.2, 0.33])
    s = _held(assist, base)
    motion = np.array([-0.6, 0.8, 0.0])  # the way the held handle goes, 53 degrees off the normal
    lead = 0.02 * NORMAL  # the student keeps pulling straight out
    for k in range(cfg.window_steps + 1):
        s = _state(base + 0.002 * k * motion)
        out = assist(_command(assist, s, lead), s)
    got = _lead(assist, s, out)
    want = 0.5 * NORMAL + 0.5 * motion
    np.testing.assert_allclose(got / np.linalg.norm(got), want / np.linalg.norm(want), atol=1e-6)
    assert np.linalg.norm(got) == pytest.approx(0.05)
    # A part pushed shut (the EE moving into the panel) does not steer the pull.
    s = _held(assist, base)
    for k in range(cfg.window_steps + 1):
        s = _state(base - 0.002 * k * NORMAL)
        out = assist(_command(assist, s, lead), s)
    np.testing.assert_allclose(_lead(assist, s, out), 0.05 * NORMAL, atol=1e-9)


def test_follow_weight_zero_only_lengthens_and_bad_settings_are_refused() -> None:
    assist = PullAssist(PullAssistConfig(follow_weight=0.0, window_steps=2))
    base = np.array([-0.6, -0.2, 0.33])
    s = _held(assist, base)
    for k in range(4):
        s = _state(base + np.array([0.0, 0.01 * k, 0.0]))
        out = assist(_command(assist, s, 0.01 * NORMAL), s)
    np.testing.assert_allclose(_lead(assist, s, out), 0.05 * NORMAL, atol=1e-9)
    bad_settings = (
        {"lead_min_m": 0.0},
        {"lead_min_m": 0.5},
        {"follow_weight": 1.5},
        {"window_steps": 0},
        {"settle_steps": 0},
    )
    for bad in bad_settings:
        with pytest.raises(ConfigError):
            PullAssistConfig(**bad)


def test_an_episode_without_an_object_passes_everything() -> None:
    from openheart.messages import no_object_perception

    assist = PullAssist()
    s = _state(np.array([-0.6, -0.2, 0.33]))
    assist.reset(no_object_perception(s))
    for _ in range(3):
        c = _command(assist, s, 0.01 * NORMAL)
        assert assist(c, s) is c


def test_the_eval_records_the_assisted_steps_and_refuses_bad_settings(tmp_path: Path) -> None:
    from openheart.cli import main
    from openheart.evaluation import run_episode
    from planner.articulated import procedural_objects
    from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner

    obj = procedural_objects("train", tmp_path)[0]
    planner = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    assert "pull_assist_steps" not in run_episode(obj, planner, "ideal", seed=0, episode_s=0.1).record()
    planner.pull_assist = PullAssist()
    rec = run_episode(obj, planner, "ideal", seed=0, episode_s=0.1).record()
    assert rec["pull_assist_steps"] == 0  # 0.1 s: no grasp yet
    assert rec["pull_assist_rolled"] == 0  # far from the handle, open
    assert rec["pull_assist_finished"] == 0 and rec["pull_assist_finish_closes"] == 0
    with pytest.raises(ConfigError, match="grasp_wrist_cos"):  # the QP's overrides reach the episode
        run_episode(obj, planner, "qp", seed=0, episode_s=0.02, controller_set=("grasp_wrist_cos=2",))
    with pytest.raises(SystemExit, match="follow_weight"):
        main(["eval", "--pull-assist", "follow_weight=2", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="expected FIELD=VALUE"):
        main(["eval", "--pull-assist", "lead=0.1", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="learned only"):
        main(["eval", "--planner", "scripted", "--pull-assist", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="learned only"):
        main(["eval", "--planner", "scripted", "--no-pull-assist", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="choose one"):
        main(["eval", "--pull-assist", "--no-pull-assist", "--objects", "1", "--episodes", "1"])


def test_a_release_is_held_back_while_the_handle_still_comes_out() -> None:
    """hold_steps: a student letting go of a part that still swings open is kept closed, pulling
    on along the motion, until the motion stops or hold_steps run out; 0 never holds."""
    cfg = PullAssistConfig(window_steps=3, hold_steps=4)
    assist = PullAssist(cfg)
    base = np.array([-0.6, -0.2, 0.33])
    s = _held(assist, base)
    motion = np.array([-0.6, 0.8, 0.0])
    k = 0
    for k in range(cfg.window_steps + 1):  # the held handle comes out and sideways
        s = _state(base + 0.003 * k * motion)
        assist(_command(assist, s, 0.02 * NORMAL), s)
    for j in range(cfg.hold_steps):  # the student lets go; the motion goes on
        s = _state(base + 0.003 * (k + 1 + j) * motion)
        out = assist(_command(assist, s, -0.02 * NORMAL, close=False), s)
        assert out.gripper_close
        np.testing.assert_allclose(_lead(assist, s, out), 0.05 * motion, atol=1e-6)
    assert assist.held_releases == cfg.hold_steps
    s = _state(base + 0.003 * (k + 1 + cfg.hold_steps) * motion)
    c = _command(assist, s, -0.02 * NORMAL, close=False)
    assert assist(c, s) is c  # hold_steps spent: the release passes
    # The motion stops: the release passes at once.
    s = _held(assist, base)
    for k in range(cfg.window_steps + 1):
        s = _state(base + 0.003 * k * motion)
        assist(_command(assist, s, 0.02 * NORMAL), s)
    for _ in range(cfg.window_steps + 1):
        c = _command(assist, s, -0.02 * NORMAL, close=False)  # still, at the last position
        out = assist(c, s)
        if out is c:
            break
    assert out is c and assist.held_releases < cfg.window_steps + 1
    # hold_steps=0 never holds back.
    assert PullAssistConfig().hold_steps == 150
    never = PullAssist(PullAssistConfig(window_steps=3, hold_steps=0))
    s = _held(never, base)
    for k in range(4):
        s = _state(base + 0.003 * k * motion)
        never(_command(never, s, 0.02 * NORMAL), s)
    c = _command(never, _state(base + 0.012 * motion), -0.02 * NORMAL, close=False)
    assert never(c, _state(base + 0.012 * motion)) is c
    with pytest.raises(ConfigError, match="hold_steps"):
        PullAssistConfig(hold_steps=-1)


def test_closed_fingers_jiggling_on_a_swinging_handle_still_hold_it() -> None:
    """settle_mps: a handle that swings open jiggles the closed fingers by up to about a
    millimetre a step (0.03-0.06 m/s, read on the legged robot); that still counts as held, so
    a student letting go of the swinging part is held back. Fingers still closing from open
    (0.1-0.16 m/s near the end of the close) do not count (docs/planner.md, "Stage 33")."""
    assert PullAssistConfig().settle_mps == 0.1
    cfg = PullAssistConfig(window_steps=3, hold_steps=4, close_pin_steps=0)
    assist = PullAssist(cfg)
    base = np.array([-0.6, -0.2, 0.33])
    _held(assist, base)
    motion = np.array([-0.6, 0.8, 0.0])
    k = 0
    for k in range(cfg.window_steps + 1):  # the handle comes out; the fingers jiggle 1 mm a step
        s = _state(base + 0.003 * k * motion, finger_q=HOLD_Q + 0.0005 * (k % 2))
        out = assist(_command(assist, s, 0.02 * NORMAL), s)
        assert float(np.linalg.norm(_lead(assist, s, out))) >= cfg.lead_min_m - 1e-9  # lengthened
    s = _state(base + 0.003 * (k + 1) * motion, finger_q=HOLD_Q + 0.0005 * ((k + 1) % 2))
    out = assist(_command(assist, s, -0.02 * NORMAL, close=False), s)
    assert out.gripper_close and assist.held_releases == 1
    # The old bound (0.02 m/s) read the same jiggle as closing fingers: no pull, no hold.
    strict = PullAssist(PullAssistConfig(window_steps=3, hold_steps=4, settle_mps=0.02, close_pin_steps=0))
    _held(strict, base)
    for k in range(cfg.window_steps + 1):
        s = _state(base + 0.003 * k * motion, finger_q=HOLD_Q + 0.0005 * (k % 2))
        c = _command(strict, s, 0.02 * NORMAL)
        assert strict(c, s) is c or k == 0  # from the first jiggle on, not held
    s = _state(base + 0.003 * (k + 1) * motion, finger_q=HOLD_Q + 0.0005 * ((k + 1) % 2))
    c = _command(strict, s, -0.02 * NORMAL, close=False)
    assert strict(c, s) is c and strict.held_releases == 0
    # Fingers closing at 0.15 m/s (3 mm a step) do not count as held.
    closing = PullAssist(cfg)
    _held(closing, base)
    for k in range(cfg.window_steps + 1):
        s = _state(base + 0.003 * k * motion, finger_q=HOLD_Q + 0.02 - 0.0015 * k)
        c = _command(closing, s, 0.02 * NORMAL)
        assert closing(c, s) is c


def test_a_held_release_passes_once_the_ee_is_pulled_in_over_the_base() -> None:
    """hold_min_x_m: a release held back while the EE moves out passes once the measured EE is
    nearer the base than hold_min_x_m along its x (the handle gone, the hold carrying the EE on
    over the robot's back; 0.2 by default); 0: never."""
    assert PullAssistConfig().hold_min_x_m == 0.2
    base = np.array([-0.6, -0.2, 0.33])
    motion = np.array([-0.6, 0.8, 0.0])
    arm_x = float(arm_kinematics().fk(np.zeros(6))[0][0])  # the test arm's EE, 0.56 m out
    for limit, held in ((arm_x - 0.05, True), (arm_x + 0.05, False)):
        assist = PullAssist(PullAssistConfig(window_steps=3, hold_steps=4, hold_min_x_m=limit))
        _held(assist, base)
        k = 0
        for k in range(assist.config.window_steps + 1):
            s = _state(base + 0.003 * k * motion)
            assist(_command(assist, s, 0.02 * NORMAL), s)
        s = _state(base + 0.003 * (k + 1) * motion)
        c = _command(assist, s, -0.02 * NORMAL, close=False)
        out = assist(c, s)
        assert out.gripper_close is held and assist.held_releases == int(held)
    with pytest.raises(ConfigError, match="hold_min_x_m"):
        PullAssistConfig(hold_min_x_m=-0.1)


def test_the_eval_runs_the_assist_by_default(capsys: pytest.CaptureFixture[str]) -> None:
    """``openheart eval`` of the learned planner carries the assist unless --no-pull-assist, and
    its report says which (the config, or false)."""
    import json

    from openheart.cli import main

    args = ["eval", "--low-level", "ideal", "--split", "train", "--objects", "1", "--episodes", "1", "--json"]
    assert main(args) == 0
    on = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert on["pull_assist"] == dataclasses.asdict(PullAssistConfig())
    assert "pull_assist_steps" in on["per_episode"][0]
    assert main([*args, "--no-pull-assist"]) == 0
    off = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert off["pull_assist"] is False and "pull_assist_steps" not in off["per_episode"][0]


def test_a_fast_swing_shortens_the_lead() -> None:
    """speed_max_mps: an EE moving faster than this shortens the lead in proportion; 0 (default)
    never does."""
    base = np.array([-0.6, -0.2, 0.33])
    for cap, want in ((0.25, 0.025), (0.0, 0.05)):
        cfg = PullAssistConfig(window_steps=4, speed_max_mps=cap, follow_weight=0.0)
        assist = PullAssist(cfg)
        s = _held(assist, base)
        for k in range(cfg.window_steps + 1):  # 1 cm a step: 0.5 m/s straight out
            s = _state(base + 0.01 * k * NORMAL)
            out = assist(_command(assist, s, 0.01 * NORMAL), s)
        np.testing.assert_allclose(_lead(assist, s, out), want * NORMAL, atol=1e-9)
    with pytest.raises(ConfigError, match="speed_max_mps"):
        PullAssistConfig(speed_max_mps=-1.0)


#: Half extents of a 40 mm knob on the panel of :func:`_knob_scene`.
KNOB_HALF = np.array([0.01, 0.02, 0.02])


def _knob_scene(
    base: np.ndarray,
) -> tuple[RobotState, np.ndarray, np.ndarray, np.ndarray, Callable[[np.ndarray], ObjectPerception]]:
    """The robot at ``base``; its EE (world), the EE's z (the pads' free axis, world); a knob
    centre 10 mm below the EE along that axis and 30 mm ahead of it in x; and the perception of a
    handle (corners) on the panel behind it."""
    from openheart.rotations import quat_to_matrix
    from planner.observations import ARM_Q_IN_JOINTS

    s = _state(base)
    probe = PullAssist()
    ee = probe.ee_world(s)
    _, r_b = probe.kin.fk(s.joint_pos[ARM_Q_IN_JOINTS[:6]])
    free = quat_to_matrix(s.base_quat_xyzw) @ r_b[:, 2]
    centre = ee - 0.01 * free + np.array([0.03, 0.0, 0.0])
    panel = _box((centre[0] + 0.01, -0.6, 0.2), (centre[0] + 0.03, 0.4, 1.2))

    def perception(handle: np.ndarray) -> ObjectPerception:
        return ObjectPerception(handle, panel, base, s.base_quat_xyzw)

    return s, ee, free, centre, perception


def test_a_grasp_on_a_knob_is_moved_onto_the_knob_centre_along_the_grasps_free_axis() -> None:
    """knob_centre_m: while the gripper is commanded closed on a knob and the EE is within that
    distance of the closed knob's centre, the EE target moves along the EE's z (the axis the
    frictionless pads cannot hold) onto the centre's place on it, by at most 3 cm; nothing
    else changes, and nothing changes with the gripper open, far from the knob, on a bar, or
    with the setting 0 (the default is 0.08)."""
    from openheart.rotations import quat_to_matrix
    from planner.pull_assist import KNOB_CENTRE_SHIFT_MAX_M

    base = np.array([-0.6, -0.2, 0.33])
    s, ee, free, centre, perception = _knob_scene(base)
    knob = _box(tuple(centre - KNOB_HALF), tuple(centre + KNOB_HALF))  # type: ignore[arg-type]

    lead = np.array([0.0, 0.004, 0.002])
    assist = PullAssist(PullAssistConfig(knob_centre_m=0.05))
    assist.reset(perception(knob))
    c = _command(assist, s, lead)
    out = assist(c, s)
    shift = _lead(assist, s, out) - _lead(assist, s, c)
    np.testing.assert_allclose(shift, (centre - (ee + lead)) @ free * free, atol=1e-9)
    assert float(np.linalg.norm(shift)) > 0.005 and assist.centred_steps == 1
    np.testing.assert_allclose(out.ee_quat_xyzw, c.ee_quat_xyzw)
    assert out.gripper_close
    # At most 3 cm.
    far_target = _command(assist, s, lead + 0.08 * free)
    moved = _lead(assist, s, assist(far_target, s)) - _lead(assist, s, far_target)
    np.testing.assert_allclose(np.linalg.norm(moved), KNOB_CENTRE_SHIFT_MAX_M, atol=1e-9)
    # Open gripper, a bar, the default: unchanged.
    c_open = _command(assist, s, lead, close=False)
    assert assist(c_open, s) is c_open
    bar_half = np.array([0.01, 0.01, 0.08])
    bar = _box(tuple(centre - bar_half), tuple(centre + bar_half))  # type: ignore[arg-type]
    assist.reset(perception(bar))
    assert assist(c, s) is c
    off = PullAssist(PullAssistConfig(knob_centre_m=0.0))
    off.reset(perception(knob))
    assert off(c, s) is c and PullAssistConfig().knob_centre_m == 0.08
    # The EE farther from the knob than knob_centre_m, and no motion of the handle known: unchanged.
    away = PullAssist(PullAssistConfig(knob_centre_m=0.005))
    away.reset(perception(knob))
    assert away(c, s) is c
    # The actor's alpha: centred where it puts the hinge axis along the free axis (a side door's
    # hinge, vertical, for this grasp across the fingers' height), not where it puts it across
    # (a flap's, lateral), unless knob_centre_along_hinge is off.
    r_base = quat_to_matrix(s.base_quat_xyzw)
    side_door = r_base.T @ np.array([0.0, 0.4, 0.0])  # to a hinge on the left, in the base frame
    flap = r_base.T @ np.array([0.0, 0.0, 0.3])  # to a hinge above
    assert abs(free[2]) > 0.9
    for alpha, along, moved_it in ((side_door, True, True), (flap, True, False), (flap, False, True)):
        a = PullAssist(PullAssistConfig(knob_centre_m=0.05, knob_centre_along_hinge=along))
        a.reset(perception(knob))
        assert (a(c, s, alpha) is not c) == moved_it
    with pytest.raises(ConfigError, match="knob_centre_m"):
        PullAssistConfig(knob_centre_m=-0.01)


def test_far_from_the_knob_the_grasp_is_centred_only_while_the_handle_moves_across_the_free_axis() -> None:
    """Beyond knob_centre_m of the closed knob the centring goes on while the handle's last motion
    in this grasp runs across the pads' free axis (a side door's knob keeping its height), not
    where it runs along it (a flap's knob rising with the flap)."""
    base = np.array([-0.6, -0.2, 0.33])
    _, _, free, centre, perception = _knob_scene(base)
    knob = _box(tuple(centre - KNOB_HALF), tuple(centre + KNOB_HALF))  # type: ignore[arg-type]
    assert abs(free[2]) > 0.9
    lead = np.array([0.0, 0.004, 0.002])
    for motion, centred in ((np.array([-0.6, 0.8, 0.0]), True), (np.array([-0.6, 0.0, 0.8]), False)):
        assist = PullAssist(PullAssistConfig(window_steps=3, knob_centre_m=0.04))
        assist.reset(perception(knob))
        s = _state(base)
        for _ in range(assist.config.settle_steps):  # closing on the knob, at it: centred
            c = _command(assist, s, 0.01 * NORMAL)
            assert assist(c, s) is not c
        for k in range(8):  # the held handle comes out along motion, 1 cm a step
            s = _state(base + 0.01 * k * motion)
            assist(_command(assist, s, 0.02 * NORMAL), s)
        assert float(np.linalg.norm(assist.ee_world(s) - centre)) > 0.05
        c = _command(assist, s, lead)
        assert (assist(c, s) is not c) == centred


def test_a_grasp_pulled_in_near_the_base_sends_the_base_back() -> None:
    """back_x_m: while the gripper is closed and the EE is nearer the base than back_x_m along
    its x, the base command goes back in proportion to the shortfall (capped); open, far enough,
    already backing faster or off, the command passes unchanged."""
    probe = PullAssist()
    s = _state(np.array([-0.6, -0.2, 0.33]))
    x_ee = float(probe.kin.fk(s.joint_pos[:6] * 0.0)[0][0])
    cfg = PullAssistConfig(back_x_m=x_ee + 0.05, back_gain_per_s=2.0, back_max_mps=0.3)
    assist = PullAssist(cfg)
    assist.reset(_perception())

    def sent(vx: float, close: bool = True, a: PullAssist = assist) -> Command:
        c = _command(a, s, 0.01 * NORMAL, close)
        return a(dataclasses.replace(c, base_vel=np.array([vx, 0.05, 0.1])), s)

    out = sent(0.2)
    assert out.base_vel == pytest.approx([-0.1, 0.05, 0.1])  # 2 /s x 5 cm short; vy and yaw kept
    assert assist.backed_steps == 1
    assert sent(-0.25).base_vel[0] == pytest.approx(-0.25)  # already going back faster
    assert sent(0.2, close=False).base_vel[0] == pytest.approx(0.2)
    assert assist.backed_steps == 1
    capped = PullAssist(dataclasses.replace(cfg, back_x_m=x_ee + 0.3))
    capped.reset(_perception())
    assert sent(0.0, a=capped).base_vel[0] == pytest.approx(-0.3)
    for far in (PullAssist(dataclasses.replace(cfg, back_x_m=x_ee - 0.01)), PullAssist(PullAssistConfig(back_x_m=0.0))):
        far.reset(_perception())
        assert sent(0.2, a=far).base_vel[0] == pytest.approx(0.2)
        assert far.backed_steps == 0
    for bad in ({"back_x_m": -0.1}, {"back_x_m": 1.5}, {"back_gain_per_s": 0.0}, {"back_max_mps": 2.0}):
        with pytest.raises(ConfigError, match="back_"):
            PullAssistConfig(**bad)  # type: ignore[arg-type]


def test_a_held_handle_coming_toward_the_robot_walks_the_base_back_with_it() -> None:
    """back_follow: while a held pull moves the handle toward the robot (against the base's
    heading), the base command goes back at back_follow times the handle's speed that way
    (capped at back_max_mps), from the pull's first steps while the EE is still far out; a
    handle moving across the heading or rising, a command already going back faster, an open
    gripper or back_follow=0 pass unchanged."""
    yaw = 0.3
    heading = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    side = np.array([-np.sin(yaw), np.cos(yaw), 0.0])
    base = np.array([-0.6, -0.2, 0.33])

    def pulled(assist: PullAssist, motion: np.ndarray, per_step_m: float, vx: float = 0.1) -> Command:
        """Hold, move the held handle ``per_step_m`` a step along ``motion`` for a window, then
        send a pull whose base command goes forward at ``vx``."""
        s = _held(assist, base)
        for k in range(assist.config.window_steps + 1):
            s = _state(base + per_step_m * k * motion, yaw)
            assist(_command(assist, s, 0.02 * NORMAL), s)
        s = _state(base + per_step_m * (k + 1) * motion, yaw)
        c = _command(assist, s, 0.02 * NORMAL)
        return assist(dataclasses.replace(c, base_vel=np.array([vx, 0.05, 0.1])), s)

    cfg = PullAssistConfig(back_x_m=0.0, back_follow=1.5, back_follow_rise_max=0.2, back_max_mps=0.3)
    toward = -heading + 0.5 * side  # out of the panel (-x), toward the robot and sideways
    toward = toward / np.linalg.norm(toward)
    assist = PullAssist(cfg)
    out = pulled(assist, toward, 0.002)  # 0.1 m/s, of which 0.089 against the heading
    assert out.base_vel == pytest.approx([-1.5 * 0.1 / np.sqrt(1.25), 0.05, 0.1], abs=1e-6)
    assert assist.backed_steps >= 1
    fast = PullAssist(cfg)
    assert pulled(fast, toward, 0.01).base_vel[0] == pytest.approx(-0.3)  # capped
    assert pulled(PullAssist(cfg), toward, 0.002, vx=-0.25).base_vel[0] == pytest.approx(-0.25)
    # Across the heading (and out of the panel, which faces -x): nothing comes toward the base.
    assert float(side @ NORMAL) > 0.0
    sideways = PullAssist(cfg)
    assert pulled(sideways, side, 0.002).base_vel[0] == pytest.approx(0.1)
    assert sideways.backed_steps == 0
    # A rising handle (a top-hinged flap's) is not followed; one coming out level or falling is.
    for elevation_deg, followed in ((30.0, False), (5.0, True), (-30.0, True)):
        e = np.radians(elevation_deg)
        motion = np.cos(e) * -heading + np.array([0.0, 0.0, np.sin(e)])
        a = PullAssist(cfg)
        assert (pulled(a, motion, 0.002).base_vel[0] < 0.0) == followed, elevation_deg
        assert (a.backed_steps > 0) == followed
    off = PullAssist(dataclasses.replace(cfg, back_follow=0.0))
    assert pulled(off, toward, 0.002).base_vel[0] == pytest.approx(0.1)
    assert off.backed_steps == 0
    # Let go (and not held back): the base command passes.
    opened = PullAssist(dataclasses.replace(cfg, hold_steps=0))
    s = _held(opened, base)
    for k in range(cfg.window_steps + 1):
        s = _state(base + 0.002 * k * toward, yaw)
        opened(_command(opened, s, 0.02 * NORMAL), s)
    c = dataclasses.replace(_command(opened, s, 0.02 * NORMAL, close=False), base_vel=np.array([0.1, 0.0, 0.0]))
    assert opened(c, s).base_vel[0] == pytest.approx(0.1)
    # back_follow_rise_max=1 follows a rising handle too.
    anyway = PullAssist(dataclasses.replace(cfg, back_follow_rise_max=1.0))
    e = np.radians(30.0)
    assert pulled(anyway, np.cos(e) * -heading + np.array([0.0, 0.0, np.sin(e)]), 0.002).base_vel[0] < 0.0
    assert PullAssistConfig().back_follow == 1.5 and PullAssistConfig().back_follow_rise_max == 0.2
    for bad in ({"back_follow": -0.1}, {"back_follow": 6.0}, {"back_follow_rise_max": 1.5}):
        with pytest.raises(ConfigError, match="back_follow"):
            PullAssistConfig(**bad)  # type: ignore[arg-type]


def test_a_grasp_across_a_horizontal_handle_is_turned_a_quarter_turn_onto_it() -> None:
    """roll_snap_m: on a handle with a long side, near it (or closed), an EE orientation command
    whose z lies across the long axis is turned a quarter turn about its approach axis, to the
    z along the long axis as the handle frame signs it (+y for a horizontal one); a z already
    along it, a knob, the EE far from the handle with the gripper open, or the setting 0 pass
    unchanged."""
    from scipy.spatial.transform import Rotation

    from openheart.rotations import quat_to_matrix

    base = np.array([-0.6, -0.2, 0.33])
    yaw = 0.3
    s = _state(base, yaw)
    probe = PullAssist()
    ee = probe.ee_world(s)
    # A horizontal bar 12 cm long, 3 cm in front of the EE, on a panel behind it.
    centre = ee + np.array([0.03, 0.0, 0.0])
    half = np.array([0.01, 0.06, 0.01])
    bar = _box(tuple(centre - half), tuple(centre + half))  # type: ignore[arg-type]
    panel = _box((centre[0] + 0.01, -0.6, 0.2), (centre[0] + 0.03, 0.4, 1.2))
    perception = ObjectPerception(bar, panel, base, s.base_quat_xyzw)
    r_wh = rot_z(yaw)

    def command(r_world: np.ndarray, close: bool = False) -> Command:
        quat = Rotation.from_matrix(r_wh.T @ r_world).as_quat()
        return Command(r_wh.T @ (centre - base), quat, np.zeros(3), close)

    def z_world(c: Command) -> np.ndarray:
        return (r_wh @ quat_to_matrix(c.ee_quat_xyzw))[:, 2]

    approach = np.array([1.0, 0.0, 0.0])  # into the panel
    fingers_across = np.column_stack([approach, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])  # z up
    fingers_across_flipped = np.column_stack([approach, [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])  # z down
    fingers_along = np.column_stack([approach, [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # z along +y
    tilted = Rotation.from_rotvec([0.0, 0.2, 0.0]).as_matrix() @ fingers_across  # pitched 11 degrees
    assist = PullAssist(PullAssistConfig(roll_snap_m=0.1))
    assist.reset(perception)
    for r in (fingers_across, fingers_across_flipped, tilted):
        c = command(r)
        out = assist(c, s)
        np.testing.assert_allclose(z_world(out), r[:, 1] if r[:, 1] @ [0, 1, 0] > 0 else -r[:, 1], atol=1e-9)
        # The approach axis and everything else are kept.
        np.testing.assert_allclose((r_wh @ quat_to_matrix(out.ee_quat_xyzw))[:, 0], r[:, 0], atol=1e-9)
        np.testing.assert_allclose(out.ee_pos_m, c.ee_pos_m)
        assert out.gripper_close == c.gripper_close
    assert assist.rolled_steps == 3
    np.testing.assert_allclose(z_world(assist(command(fingers_across), s)), [0.0, 1.0, 0.0], atol=1e-9)
    # z already along the handle (within 60 degrees): unchanged.
    c = command(fingers_along)
    assert assist(c, s) is c
    near_along = Rotation.from_rotvec([0.9, 0.0, 0.0]).as_matrix() @ fingers_along  # 52 degrees off
    c = command(near_along)
    assert assist(c, s) is c
    # Far from the handle: unchanged while open, turned while closed.
    far = PullAssist(PullAssistConfig(roll_snap_m=0.01))
    far.reset(perception)
    c = command(fingers_across)
    assert far(c, s) is c
    closed = command(fingers_across, close=True)
    np.testing.assert_allclose(z_world(far(closed, s)), [0.0, 1.0, 0.0], atol=1e-9)
    assert far.rolled_steps == 1
    # A knob (no long side), and the setting 0: unchanged.
    knob = _box(tuple(centre - 0.01), tuple(centre + 0.01))  # type: ignore[arg-type]
    assist.reset(ObjectPerception(knob, panel, base, s.base_quat_xyzw))
    c = command(fingers_across)
    assert assist(c, s) is c
    off = PullAssist(PullAssistConfig(roll_snap_m=0.0))
    off.reset(perception)
    assert off(c, s) is c
    assert PullAssistConfig().roll_snap_m == 0.1
    with pytest.raises(ConfigError, match="roll_snap_m"):
        PullAssistConfig(roll_snap_m=-0.1)
    with pytest.raises(ConfigError, match="roll_snap_cos"):
        PullAssistConfig(roll_snap_cos=1.5)


def test_while_the_fingers_close_the_ee_target_does_not_pull_out_past_the_deepest_ee() -> None:
    """The student starts its pull while the fingers still close: with ``close_pin_steps`` the
    target's part out of the panel is held at the deepest the EE has reached since the command
    turned to "close"; along the panel and into it the command passes as sent."""
    cfg = PullAssistConfig(close_pin_steps=5)
    assist = PullAssist(cfg)
    assist.reset(_perception())
    base = np.array([-0.6, -0.2, 0.33])
    s = _state(base)
    deep = _state(base - 0.01 * NORMAL)  # the EE 1 cm further into the panel
    along = np.array([0.0, 0.004, 0.0])
    first = assist(_command(assist, s, 0.03 * NORMAL + along), s)  # the step the command turns
    np.testing.assert_allclose(_lead(assist, s, first), along, atol=1e-9)
    assist(_command(assist, deep, -0.005 * NORMAL), deep)  # pressing in passes; the EE got deeper
    out = assist(_command(assist, s, 0.02 * NORMAL), s)  # back where it was, pulling out 2 cm
    np.testing.assert_allclose(_lead(assist, s, out), -0.01 * NORMAL, atol=1e-9)  # held at the deepest
    inward = _command(assist, s, -0.02 * NORMAL)
    assert assist(inward, s) is inward
    assert assist.pinned_steps == 2
    for _ in range(cfg.close_pin_steps - 4):
        assist(_command(assist, s, 0.02 * NORMAL), s)
    late = _command(assist, s, 0.02 * NORMAL)  # past close_pin_steps the student's pull passes
    assert assist(late, s) is late
    assert assist.pinned_steps == 3
    opened = _command(assist, s, 0.02 * NORMAL, close=False)
    assert assist(opened, s) is opened
    # A new close starts a new anchor at the EE where it turns.
    again = assist(_command(assist, s, 0.02 * NORMAL), s)
    np.testing.assert_allclose(_lead(assist, s, again), np.zeros(3), atol=1e-9)
    # On by default (30 steps) on a long-sided handle; on a knob, and with 0, the same pull passes.
    assert PullAssistConfig().close_pin_steps == 30
    default = PullAssist()
    default.reset(_perception())
    default(_command(default, s, 0.03 * NORMAL), s)
    assert default.pinned_steps == 1
    mid = BAR.mean(axis=0)
    knob = PullAssist()
    knob.reset(ObjectPerception(_box(tuple(mid - KNOB_HALF), tuple(mid + KNOB_HALF)), PANEL, base, s.base_quat_xyzw))
    off = PullAssist(PullAssistConfig(close_pin_steps=0))
    off.reset(_perception())
    for passing in (knob, off):
        c = _command(passing, s, 0.03 * NORMAL)
        assert passing(c, s) is c and passing.pinned_steps == 0
    with pytest.raises(ConfigError, match="close_pin_steps"):
        PullAssistConfig(close_pin_steps=-1)


def test_a_held_pulls_long_lead_is_capped_at_lead_max() -> None:
    base = np.array([-0.6, -0.2, 0.33])
    lead = np.array([-0.12, 0.05, 0.0])  # 13 cm out and along the panel
    capped = PullAssist(PullAssistConfig(lead_max_m=0.06))
    s = _held(capped, base)
    got = _lead(capped, s, capped(_command(capped, s, lead), s))
    assert np.linalg.norm(got) == pytest.approx(0.06, abs=1e-9)
    np.testing.assert_allclose(got / np.linalg.norm(got), lead / np.linalg.norm(lead), atol=1e-9)
    short = _lead(capped, s, capped(_command(capped, s, 0.01 * NORMAL), s))
    assert np.linalg.norm(short) == pytest.approx(0.05, abs=1e-9)  # lead_min_m still lengthens
    assert PullAssistConfig().lead_max_m == 0.06  # the default
    free = PullAssist(PullAssistConfig(lead_max_m=0.0))  # 0: the student's lead is sent whole
    s = _held(free, base)
    assert np.linalg.norm(_lead(free, s, free(_command(free, s, lead), s))) == pytest.approx(0.13, abs=1e-9)
    for bad in (0.03, -0.1, 2.0):  # below lead_min_m, negative, beyond reach
        with pytest.raises(ConfigError, match="lead_max_m"):
            PullAssistConfig(lead_max_m=bad)


def _ee_at(assist: PullAssist, point: np.ndarray, finger_q: float = HOLD_Q) -> RobotState:
    """A state (yaw 0.3, the arm at zero) whose measured EE lies at the world point ``point``."""
    b0 = np.array([-0.6, -0.2, 0.33])
    return _state(b0 + point - assist.ee_world(_state(b0)), finger_q=finger_q)


def test_a_student_standing_still_in_front_of_the_handle_is_sent_onto_it_and_closed_there() -> None:
    """finish_still_steps: the student's gripper open, its EE still within finish_near_m in front
    of the handle and finish_across_m of its normal line for that many steps, the EE target goes
    to the grasp point (4 mm behind the handle centre); within finish_close_m of the centre along
    the normal the gripper closes, and that close is kept for finish_latch_steps: on the grasp
    point while the fingers close, then a pull lead_min_m out of the panel."""
    cfg = PullAssistConfig(finish_still_steps=5, finish_latch_steps=14, close_pin_steps=0)
    assist = PullAssist(cfg)
    assist.reset(_perception())
    centre = BAR.mean(axis=0)
    grasp = centre - 0.004 * NORMAL
    front = _ee_at(assist, centre + 0.05 * NORMAL + np.array([0.0, 0.01, 0.0]))  # 5 cm out, 1 cm aside
    for _ in range(cfg.finish_still_steps):
        c = _command(assist, front, np.zeros(3), close=False)
        assert assist(c, front) is c  # not yet still for finish_still_steps
    sent = assist(_command(assist, front, np.zeros(3), close=False), front)
    np.testing.assert_allclose(_lead(assist, front, sent) + assist.ee_world(front), grasp, atol=1e-9)
    assert not sent.gripper_close  # 5 cm out: beyond finish_close_m
    near = _ee_at(assist, centre + 0.015 * NORMAL)
    sent = assist(_command(assist, near, np.zeros(3), close=False), near)
    assert sent.gripper_close and assist.finish_closes == 1
    for k in range(cfg.finish_latch_steps):  # the student still says "open"
        sent = assist(_command(assist, near, np.zeros(3), close=False), near)
        assert sent.gripper_close
        goal = _lead(assist, near, sent) + assist.ee_world(near)
        if k < cfg.settle_steps:  # the fingers close on the grasp point
            np.testing.assert_allclose(goal, grasp, atol=1e-9)
        else:  # then the pull: out of the panel (lead_min_m, as a held pull's)
            np.testing.assert_allclose(_lead(assist, near, sent), cfg.lead_min_m * NORMAL, atol=1e-9)
    assert assist.finished_steps == 2 + cfg.finish_latch_steps
    c = _command(assist, near, np.zeros(3), close=False)
    assert assist(c, near) is c  # the latch has run out and the handle does not move: it opens


def test_on_a_long_handle_the_finisher_grasps_where_the_ee_stands_along_it() -> None:
    """On a bar the grasp point is the point of its long axis nearest the EE, kept 2 cm from
    its ends; on a knob, its centre (within finish_across_m of its normal line only)."""
    cfg = PullAssistConfig(finish_still_steps=3, finish_close_m=0.0)
    centre = BAR.mean(axis=0)
    up = np.array([0.0, 0.0, 1.0])  # the bar's long axis

    def sent_goal(assist: PullAssist, point: np.ndarray) -> np.ndarray | None:
        assist.reset(assist_perception)
        s = _ee_at(assist, point)
        for _ in range(cfg.finish_still_steps + 1):
            out = assist(_command(assist, s, np.zeros(3), close=False), s)
        return None if assist.finished_steps == 0 else _lead(assist, s, out) + assist.ee_world(s)

    assist_perception = _perception()
    bar = PullAssist(cfg)
    for along, want in ((0.06, 0.06), (-0.095, -0.08), (0.0, 0.0)):
        got = sent_goal(bar, centre + 0.1 * NORMAL + along * up)
        assert got is not None
        np.testing.assert_allclose(got, centre - 0.004 * NORMAL + want * up, atol=1e-9)
    assert sent_goal(bar, centre + 0.1 * NORMAL + 0.105 * up) is None  # beyond the bar's end
    mid = centre
    assist_perception = ObjectPerception(
        _box(tuple(mid - KNOB_HALF), tuple(mid + KNOB_HALF)),
        PANEL,
        np.array([-0.6, -0.2, 0.33]),
        _perception().base_quat_xyzw,
    )
    knob = PullAssist(cfg)
    got = sent_goal(knob, mid + 0.05 * NORMAL + 0.02 * up)
    assert got is not None
    np.testing.assert_allclose(got, mid - 0.004 * NORMAL, atol=1e-9)
    assert sent_goal(knob, mid + 0.05 * NORMAL + 0.04 * up) is None  # a knob: 3 cm of its normal line


def test_the_finisher_leaves_a_moving_a_distant_or_a_closing_student_alone() -> None:
    cfg = PullAssistConfig(finish_still_steps=5)
    centre = BAR.mean(axis=0)
    assist = PullAssist(cfg)
    assist.reset(_perception())
    # Moving toward the handle, 3 mm a step: never still over the window.
    for k in range(20):
        s = _ee_at(assist, centre + (0.08 - 0.003 * k) * NORMAL)
        c = _command(assist, s, np.zeros(3), close=False)
        assert assist(c, s) is c
    # Still, but 4 cm across the bar, beyond its end, or farther out than finish_near_m.
    beside = centre + 0.04 * NORMAL + np.array([0.0, 0.04, 0.0])
    beyond = centre + 0.04 * NORMAL + np.array([0.0, 0.0, 0.11])  # the bar is 20 cm long
    for point in (beside, beyond, centre + 0.2 * NORMAL):
        assist.reset(_perception())
        s = _ee_at(assist, point)
        for _ in range(20):
            c = _command(assist, s, np.zeros(3), close=False)
            assert assist(c, s) is c
    assert assist.finished_steps == 0
    # A student that closes by itself ends the latch: its own "open" then passes.
    assist.reset(_perception())
    s = _ee_at(assist, centre + 0.01 * NORMAL)
    for _ in range(cfg.finish_still_steps + 1):
        sent = assist(_command(assist, s, np.zeros(3), close=False), s)
    assert sent.gripper_close and assist.finish_closes == 1
    assist(_command(assist, s, -0.01 * NORMAL), s)
    c = _command(assist, s, np.zeros(3), close=False)
    assert assist(c, s) is c
    # 0 turns it off; without finish_close_m it only sends the EE onto the grasp point.
    off = PullAssist(PullAssistConfig(finish_still_steps=0))
    push = PullAssist(PullAssistConfig(finish_still_steps=5, finish_close_m=0.0))
    for other in (off, push):
        other.reset(_perception())
        for _ in range(20):
            sent = other(_command(other, s, np.zeros(3), close=False), s)
        assert not sent.gripper_close and other.finish_closes == 0
    assert off.finished_steps == 0 and push.finished_steps == 20 - cfg.finish_still_steps
    assert PullAssistConfig().finish_still_steps == 50 and PullAssistConfig().finish_close_m == 0.02
    for bad in ({"finish_still_steps": -1}, {"finish_close_m": 0.5}, {"finish_near_m": -0.01}):
        with pytest.raises(ConfigError, match="finish_"):
            PullAssistConfig(**bad)


def test_wrist_follow_turns_the_closed_grasp_about_the_tracked_hinge_by_the_part_s_angle() -> None:
    """wrist_follow: the EE closed on the bar and carried 0.3 rad round the hinge ArtIEst's alpha
    names (the panel's left edge): the EE orientation command is turned 0.3 rad (times the
    setting) about that hinge in the world; before the part turns, with the gripper open, on a
    slide, or with the setting 0, it passes unchanged."""
    from openheart.rotations import axis_angle_matrix, quat_to_matrix
    from planner.alpha_track import AlphaTracker

    yaw = 0.3
    r_wb = rot_z(yaw)  # the states' base orientation (no pitch or roll)
    hyp = AlphaTracker()
    hyp.reset(BAR, PANEL, np.array([-0.6, -0.2]))
    assert hyp.hyp is not None
    hinge, axis, centre = hyp.hyp.hinge_points[0], hyp.hyp.axes[0], hyp.hyp.handle_centre
    left_alpha_b = r_wb.T @ hyp.hyp.alphas[0]

    def on_circle(angle: float) -> np.ndarray:
        return hinge + axis_angle_matrix(axis, angle) @ (centre - hinge)

    def run(setting: float, alpha_b: np.ndarray, close: bool = True) -> tuple[PullAssist, list[Command]]:
        assist = PullAssist(PullAssistConfig(wrist_follow=setting))
        assist.reset(_perception(yaw))
        out = []
        for angle in (0.0, 0.1, 0.2, 0.3):
            s = _ee_at(assist, on_circle(angle))
            cmd = Command(np.array([0.5, 0.0, 0.3]), np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3), close)
            out.append(assist(cmd, s, alpha_b))
        return assist, out

    def turn_world(c: Command) -> np.ndarray:
        return r_wb @ quat_to_matrix(c.ee_quat_xyzw) @ r_wb.T  # the world turn of the identity command

    for setting in (1.0, 0.5):
        assist, out = run(setting, left_alpha_b)
        np.testing.assert_allclose(out[0].ee_quat_xyzw, [0.0, 0.0, 0.0, 1.0], atol=1e-9)  # closed: no turn
        np.testing.assert_allclose(turn_world(out[-1]), axis_angle_matrix(axis, setting * 0.3), atol=1e-6)
        assert assist.wrist_followed_steps == 3
    for assist, out in (run(0.0, left_alpha_b), run(1.0, left_alpha_b, close=False), run(1.0, np.array([0, 0, -1.0]))):
        assert all(np.allclose(c.ee_quat_xyzw, [0.0, 0.0, 0.0, 1.0]) for c in out)
        assert assist.wrist_followed_steps == 0
    with pytest.raises(ConfigError, match="wrist_follow"):
        PullAssistConfig(wrist_follow=-0.1)


def test_wrist_follow_on_a_panel_with_no_upright_side_is_off_for_the_episode(caplog: pytest.LogCaptureFixture) -> None:
    """A perceived panel lying flat has no hinge line the tracker can place: the assist logs it,
    turns nothing and goes on filtering the episode's commands."""
    flat = _box((0.0, -0.4, 0.5), (0.6, 0.4, 0.52))
    assist = PullAssist(PullAssistConfig(wrist_follow=1.0))
    assist.reset(ObjectPerception(BAR, flat, np.array([-0.6, -0.2, 0.33]), np.array([0.0, 0.0, 0.0, 1.0])))
    s = _state(np.array([-0.6, -0.2, 0.33]))
    with caplog.at_level("WARNING", logger="planner.pull_assist"):
        for _ in range(3):
            out = assist(_command(assist, s, -0.01 * NORMAL), s, np.array([0.0, 0.3, 0.0]))
    assert "wrist_follow off for this episode" in caplog.text and caplog.text.count("wrist_follow off") == 1
    assert assist.wrist_followed_steps == 0 and out.gripper_close
    assert assist.rolled_steps == 3  # the other filters go on: the grasp across the bar turned onto it
