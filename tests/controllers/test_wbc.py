"""Sim-in-loop tests of the whole-body QP on the full Go2 + ViperX in MuJoCo (500 Hz)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from controllers.bench import pull_once
from controllers.gripper import GripperConfig, gripper_force
from controllers.kinematics import ee_pose_heading
from controllers.simloop import SimLoop
from controllers.wbc import WbcConfig, WholeBodyQP
from openheart.contracts import Command, LowLevelController
from openheart.errors import ConfigError
from openheart.lowlevel import make_low_level
from robots import spec

FINGER = 7 + spec.JOINT_NAMES.index("left_finger")


def _cmd(
    pos: np.ndarray, quat: np.ndarray, vel: tuple[float, float, float] = (0, 0, 0), close: bool = False
) -> Command:
    return Command(ee_pos_m=pos, ee_quat_xyzw=quat, base_vel=np.array(vel, dtype=float), gripper_close=close)


@pytest.fixture()
def loop() -> SimLoop:
    return SimLoop(WholeBodyQP())


def test_is_the_qp_low_level() -> None:
    ctrl = make_low_level("qp")
    assert isinstance(ctrl, WholeBodyQP)
    assert isinstance(ctrl, LowLevelController)
    assert ctrl.control_dt_s == pytest.approx(0.002)


def test_stands_and_holds_height(loop: SimLoop) -> None:
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    h0 = state.q[2]
    heights = [loop.step(_cmd(pos, quat)).height_m for _ in range(2500)]
    assert not loop.fell
    assert np.max(np.abs(np.array(heights[500:]) - h0)) < 0.01
    assert loop.violations == 0
    assert loop.world.foot_contacts().all()


def test_tracks_an_ee_target_while_standing(loop: SimLoop) -> None:
    loop.reset()
    pos = np.array([0.55, 0.12, 0.3])
    quat = Rotation.from_euler("xyz", [0.0, 0.3, 0.2]).as_quat()
    errs = [loop.step(_cmd(pos, quat)) for _ in range(1500)]
    assert not loop.fell
    assert np.mean([r.ee_err_m for r in errs[-500:]]) < 0.01
    assert np.mean([r.ee_err_rad for r in errs[-500:]]) < 0.05


def test_walks_forward_one_metre_within_ten_percent(loop: SimLoop) -> None:
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    x0 = state.q[0]
    vx, walk_s = 0.4, 2.5
    for i in range(int((walk_s + 1.0) / 0.002)):
        loop.step(_cmd(pos, quat, (vx if i * 0.002 < walk_s else 0.0, 0.0, 0.0)))
    assert not loop.fell
    travelled = loop.world.q_pinocchio()[0] - x0
    assert travelled == pytest.approx(vx * walk_s, rel=0.1)
    assert abs(loop.world.q_pinocchio()[1]) < 0.05
    assert loop.violations == 0


def test_turns_in_place(loop: SimLoop) -> None:
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    wz, turn_s = 0.6, 2.5
    for i in range(int((turn_s + 1.0) / 0.002)):
        loop.step(_cmd(pos, quat, (0.0, 0.0, wz if i * 0.002 < turn_s else 0.0)))
    assert not loop.fell
    yaw = loop.world.robot_state().yaw_rad()
    assert yaw == pytest.approx(wz * turn_s, rel=0.1)


def test_holds_a_40_newton_handle_force_for_5_seconds() -> None:
    """The force a handle that resists being pulled out puts on the gripper (toward the object)
    is compensated by the force estimate: the EE stays within a centimetre."""
    result = pull_once(WbcConfig(), 40.0, 5.0, toward="object")
    assert result["held"], result
    assert result["ee_err_max_m"] < 0.015, result  # measured 9.9 mm


def test_holds_a_20_newton_pull_toward_the_trunk_for_5_seconds() -> None:
    """A force that drags the EE back toward the trunk is not compensated (it is what a closed part
    the EE presses on gives); the EE task's feedback alone holds 20 N."""
    result = pull_once(WbcConfig(), 20.0, 5.0, toward="trunk")
    assert result["held"], result
    unbounded = pull_once(WbcConfig(ee_force_push_max_n=float("inf")), 20.0, 5.0, toward="trunk")
    assert unbounded["held"] and unbounded["ee_err_max_m"] < 0.01, unbounded  # measured 4.4 mm
    assert result["ee_err_max_m"] > 3 * unbounded["ee_err_max_m"], (result, unbounded)  # measured 47 mm


def test_pull_direction_is_checked() -> None:
    with pytest.raises(ConfigError, match="trunk or object"):
        pull_once(WbcConfig(), 20.0, 0.1, toward="up")


def test_force_estimate_does_not_push_on_what_blocks_the_ee() -> None:
    """With the gripper closed and the EE held back by a force toward the trunk, as a shut part
    does when the EE target lies inside it, the estimate's push stays at ``ee_force_push_max_n``;
    unbounded (before "Stage 37") it winds up to compensate the force."""
    for bound, lo, hi in ((0.0, -0.5, 0.5), (float("inf"), 15.0, 45.0)):
        loop = SimLoop(WholeBodyQP(config=WbcConfig(ee_force_push_max_n=bound)))
        state = loop.reset()
        pos, quat = ee_pose_heading(state)
        for _ in range(1000):
            s = loop.world.robot_state()
            loop.set_ee_force_heading(s, np.array([-30.0, 0.0, 0.0]))
            loop.step(_cmd(pos, quat, close=True))
        ctrl = loop.controller
        assert isinstance(ctrl, WholeBodyQP)
        s = loop.world.robot_state()
        R, _ = s.T_world_heading()
        push = -float((R.T @ ctrl.ee_force_estimate_world_n)[0])
        assert lo <= push <= hi, (bound, push)


def test_limit_push_bounds_only_the_part_toward_the_trunk() -> None:
    from controllers.wbc import _limit_push

    ahead = np.array([0.5, 0.0, 0.1])  # EE 0.5 m in front of the trunk
    pull = np.array([30.0, 5.0, 0.0])  # the handle holds the EE toward the object
    assert _limit_push(pull, ahead, 0.0) == pytest.approx(pull)
    push = np.array([-30.0, 5.0, 2.0])
    assert _limit_push(push, ahead, 0.0) == pytest.approx([0.0, 5.0, 2.0])  # sideways and vertical kept
    assert _limit_push(push, ahead, 10.0) == pytest.approx([-10.0, 5.0, 2.0])
    assert _limit_push(push, ahead, float("inf")) == pytest.approx(push)
    side = np.array([0.0, -0.4, 0.0])  # EE to the right: a push is +y
    assert _limit_push(np.array([3.0, 20.0, 0.0]), side, 5.0) == pytest.approx([3.0, 5.0, 0.0])
    assert _limit_push(push, np.array([0.0, 0.0, 0.3]), 0.0) == pytest.approx(push)  # EE over the trunk


def test_push_bound_is_validated() -> None:
    with pytest.raises(ConfigError, match="ee_force_push_max_n"):
        WbcConfig(ee_force_push_max_n=-1.0)
    with pytest.raises(ConfigError, match="ee_force_push_max_n"):
        WbcConfig(ee_force_push_max_n=float("nan"))


def test_gripper_closes_and_opens(loop: SimLoop) -> None:
    state = loop.reset()
    pos, quat = ee_pose_heading(state)
    for _ in range(300):
        loop.step(_cmd(pos, quat, close=True))
    assert loop.world.q_pinocchio()[FINGER] < 0.025
    for _ in range(300):
        loop.step(_cmd(pos, quat, close=False))
    assert loop.world.q_pinocchio()[FINGER] > 0.05
    assert loop.violations == 0


def test_gripper_force_is_limited() -> None:
    cfg = GripperConfig()
    assert gripper_force(True, 0.05, 0.0, cfg) == pytest.approx(-cfg.squeeze_n)
    assert abs(gripper_force(False, 0.0, -5.0, cfg)) <= cfg.max_force_n


def test_non_finite_command_is_rejected_and_the_last_good_one_kept() -> None:
    from openheart.contracts import Command
    from openheart.world import World
    from robots.loaders import standing_configuration

    world = World()
    world.set_q_pinocchio(standing_configuration())
    qp = WholeBodyQP()
    qp.reset(world.robot_state())
    good = Command.default()
    bad = Command(
        ee_pos_m=np.array([np.nan, 0.0, 0.3]), ee_quat_xyzw=good.ee_quat_xyzw, base_vel=np.zeros(3), gripper_close=False
    )
    zero_quat = Command(ee_pos_m=good.ee_pos_m, ee_quat_xyzw=np.zeros(4), base_vel=np.zeros(3), gripper_close=False)
    for k in range(600):
        cmd = bad if k % 3 == 0 else (zero_quat if k % 3 == 1 else good)
        world.apply_joint_command(qp.step(world.robot_state(seq=k), cmd))
        world.step()
        assert qp.last_info.success
    assert qp.rejected_commands == 400
    assert abs(world.base_height_m() - standing_configuration()[2]) < 0.02


def test_reset_forgets_the_previous_episode() -> None:
    from openheart.world import World
    from robots.loaders import standing_configuration

    world = World()
    world.set_q_pinocchio(standing_configuration())
    qp = WholeBodyQP()
    qp.reset(world.robot_state())
    qp._ee_force_est[:] = 50.0
    qp.reset(world.robot_state())
    assert np.all(qp.ee_force_estimate_world_n == 0.0)


def test_trunk_follows_a_forward_velocity_step_quickly() -> None:
    from controllers.bench import step_response

    r = step_response(WbcConfig(), 0, 0.0, 0.6, hold_s=1.0)
    assert not r["fell"]
    assert r["rise_s"] < 0.4  # measured 0.15 s; the idealised tracker's 3 m/s^2 assumes this
    assert r["acc"] > 1.5


def test_the_bench_reports_figures_no_episode_measured_as_null() -> None:
    """``openheart bench controller --episodes 0``: the episode figures are JSON null, not NaN
    (which strict JSON readers refuse); measured ones are the means, medians and p99."""
    import json

    from controllers.bench import episode_figures

    none = episode_figures([], [], [], [])
    assert set(none.values()) == {None}
    json.dumps(none, allow_nan=False)
    got = episode_figures([0.001, 0.003], [0.0005], [np.array([0.1, 0.2, 0.3]), np.array([0.3, 0.0, 0.1])], [0.01])
    assert got["vx_err_mps"] == pytest.approx(0.2) and got["yaw_err_radps"] == pytest.approx(0.2)
    assert got["step_ms_median"] == pytest.approx(2.0) and got["qp_ms_median"] == pytest.approx(0.5)
    assert got["ee_err_episodes_m"] == pytest.approx(0.01)


def _roll_pair(q: np.ndarray) -> tuple[float, float]:
    return float(q[7 + spec.JOINT_NAMES.index("forearm_roll")]), float(q[7 + spec.JOINT_NAMES.index("wrist_rotate")])


def test_grasp_wrist_yaw_turns_the_wrists_bending_axis_upright_on_a_horizontal_pinch() -> None:
    """While a horizontal pinch is closed, the arm posture asks for wrist_rotate at +-90 degrees and
    forearm_roll at the rest of their sum; with the gripper open, or on a vertical pinch, the
    folded arm; off, never."""
    pinch_pos = np.array([0.45, 0.0, 0.48])  # a straight wrist, fingers closing sideways
    horizontal, vertical = np.array([0.0, 0.0, 0.0, 1.0]), Rotation.from_euler("x", np.pi / 2).as_quat()
    folded = {n: spec.standing_pose().joints_rad[n] for n in spec.ARM_JOINT_NAMES}
    on = SimLoop(WholeBodyQP(config=WbcConfig(grasp_wrist_yaw=True)))
    on.reset()
    for _ in range(250):
        on.step(_cmd(pinch_pos, horizontal))
    ctrl = on.controller
    assert isinstance(ctrl, WholeBodyQP)
    assert ctrl.arm_posture_target == pytest.approx(folded)
    on.step(_cmd(pinch_pos, horizontal, close=True))
    roll, rotate = _roll_pair(on.world.q_pinocchio())
    target = ctrl.arm_posture_target
    assert abs(target["wrist_rotate"]) == pytest.approx(np.pi / 2)
    assert target["forearm_roll"] + target["wrist_rotate"] == pytest.approx(roll + rotate, abs=0.01)
    for _ in range(500):
        rec = on.step(_cmd(pinch_pos, horizontal, close=True))
    roll, rotate = _roll_pair(on.world.q_pinocchio())
    assert abs(rotate) == pytest.approx(np.pi / 2, abs=0.15)  # the wrist turned over ...
    assert rec.ee_err_m < 0.01 and rec.ee_err_rad < 0.05  # ... with the EE held where it was
    on.step(_cmd(pinch_pos, horizontal))
    assert ctrl.arm_posture_target == pytest.approx(folded)
    for _ in range(750):
        on.step(_cmd(pinch_pos, vertical))
    on.step(_cmd(pinch_pos, vertical, close=True))
    assert ctrl.arm_posture_target == pytest.approx(folded)
    assert WbcConfig().grasp_wrist_yaw  # the default
    off = SimLoop(WholeBodyQP(config=WbcConfig(grasp_wrist_yaw=False)))
    off.reset()
    off.step(_cmd(pinch_pos, horizontal, close=True))
    assert off.controller.arm_posture_target == pytest.approx(folded)  # type: ignore[attr-defined]
    with pytest.raises(ConfigError, match="grasp_wrist_cos"):
        WbcConfig(grasp_wrist_cos=1.5)


def test_grasp_wrist_yaw_holds_the_pinch_against_a_yaw_torque() -> None:
    """A part turning about a vertical hinge turns a horizontal pinch about its free axis: with the
    wrist's bending axis upright the EE keeps its yaw under a 4 N m torque about the vertical (the
    folded wrist, whose yaw rests on the waist and a near-singular roll pair, is turned over).

    The torque also drags the free EE back toward the trunk, and what holds it there is the force
    estimate's push part, which the default leaves uncompensated since "Stage 37": with
    ``ee_force_push_max_n=0`` this free pinch turns over too (1.50 rad, against 0.40 with the push
    compensated). A pinched knob's door holds the EE in place; side-door knobs opened as often
    with the bound (docs/controller.md, "Manipulation under load")."""
    loop = SimLoop(WholeBodyQP(config=WbcConfig(grasp_wrist_yaw=True, ee_force_push_max_n=float("inf"))))
    loop.reset()
    cmd = _cmd(np.array([0.45, 0.0, 0.48]), np.array([0.0, 0.0, 0.0, 1.0]), close=True)
    for _ in range(750):
        loop.step(cmd)
    body = loop.ee_body()
    errs = []
    for _ in range(750):
        loop.world.data.xfrc_applied[body, 3:] = [0.0, 0.0, 4.0]
        errs.append(loop.step(cmd).ee_err_rad)
    assert not loop.fell
    assert np.mean(errs[-250:]) < 0.5
