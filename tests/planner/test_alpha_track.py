"""AlphaTracker (``openheart eval --alpha-track``): ArtIEst's alpha snapped onto the perceived
object's five possible joints and carried round the hinge by the EE."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np
import pytest

from openheart.errors import ConfigError
from openheart.evaluation import angle_between, run_episode, summarize
from openheart.rotations import axis_angle_matrix
from planner.alpha_track import JOINTS, AlphaTrackConfig, AlphaTracker, JointHypotheses, joint_of_direction
from planner.articulated import (
    REVOLUTE,
    Articulated,
    JointIndex,
    alpha_now,
    handle_center_now,
    list_objects,
    procedural_objects,
)
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner

ROBOT_XY = np.array([-1.8, 0.3])  # in front of every catalogue object (panels face -x)
# The base pose the tracker is told: turned 0.4 rad about z and pitched a little, 1.8 m out.
BASE_POS = np.array([-1.8, 0.3, 0.3])
BASE_ROT = axis_angle_matrix(np.array([0.0, 0.0, 1.0]), 0.4) @ axis_angle_matrix(np.array([0.0, 1.0, 0.0]), 0.05)
HOLDING, WIDE_OPEN = 0.03, 0.089  # finger gaps [m]: closed on a handle, wide open


def _ee_b(p_world: np.ndarray) -> np.ndarray:
    return BASE_ROT.T @ (p_world - BASE_POS)


def _turned(alpha_b: np.ndarray, angle: float) -> np.ndarray:
    """``alpha_b`` turned by ``angle`` about a fixed axis normal to it: ArtIEst a little off."""
    axis = np.cross(alpha_b, [0.3, -0.5, 0.8])
    return axis_angle_matrix(axis / np.linalg.norm(axis), angle) @ alpha_b


def test_every_catalogue_object_has_its_own_alpha_among_its_five_joints() -> None:
    for obj in list_objects("train") + list_objects("test"):
        hyp = JointHypotheses.of(obj.handle_corners_world, obj.panel_corners_world, ROBOT_XY)
        angles = [angle_between(a, obj.alpha_world) for a in hyp.alphas]
        k = int(np.argmin(angles))
        assert angles[k] < 1e-5, obj.name
        assert k == joint_of_direction(obj.opening_direction), obj.name
        np.testing.assert_allclose(np.linalg.norm(hyp.normal), 1.0)
        assert hyp.normal @ np.r_[ROBOT_XY - hyp.handle_centre[:2], 0.0] > 0.0  # toward the robot


def _mujoco(obj: Articulated) -> tuple[mujoco.MjModel, mujoco.MjData, JointIndex]:
    model = mujoco.MjModel.from_xml_path(str(obj.xml_path))
    data = mujoco.MjData(model)
    return model, data, JointIndex.of(model, obj)


@pytest.mark.parametrize("direction", ["left", "up", "down"])
def test_a_held_part_turned_in_mujoco_is_followed_and_left_where_it_was_let_go(direction: str) -> None:
    """A side door, a top flap and a bottom flap of the catalogue, turned in MuJoCo with the EE on
    the handle: the tracked alpha is the true one at each opening, though ArtIEst reads the
    closed part 0.4 rad off; let go, the part keeps its angle; the open fingers push it shut."""
    obj = next(o for o in list_objects("train") if o.opening_direction == direction)
    model, data, idx = _mujoco(obj)
    tracker = AlphaTracker()
    tracker.reset(obj.handle_corners_world, obj.panel_corners_world, ROBOT_XY)
    artiest = _turned(BASE_ROT.T @ obj.alpha_world, 0.4)
    lo, hi = obj.joint_range
    sign = 1.0 if obj.q_closed <= lo + 1e-9 else -1.0

    def step(fraction: float, ee_world: np.ndarray | None, finger: float) -> tuple[np.ndarray, np.ndarray]:
        data.qpos[idx.qpos] = obj.q_closed + sign * fraction * (hi - lo)
        mujoco.mj_kinematics(model, data)
        ee = handle_center_now(obj, data, idx) if ee_world is None else ee_world
        return tracker(artiest, BASE_POS, BASE_ROT, _ee_b(ee), finger), BASE_ROT.T @ alpha_now(obj, data, idx)

    for fraction in (0.0, 0.2, 0.5, 0.8):
        out, truth = step(fraction, None, HOLDING)
        assert angle_between(out, truth) < 1e-4, fraction
        np.testing.assert_allclose(np.linalg.norm(out), np.linalg.norm(truth), atol=1e-6)
    held = tracker.angles.copy()
    out, truth = step(0.8, BASE_POS + np.array([0.3, 0.0, 0.4]), WIDE_OPEN)  # let go, EE back at the robot
    assert angle_between(out, truth) < 1e-4 and np.array_equal(tracker.angles, held)
    out, _ = step(0.8, None, WIDE_OPEN)  # the open fingers back on the handle at 0.8 open: nothing pulled
    data.qpos[idx.qpos] = obj.q_closed + sign * 0.9 * (hi - lo)
    mujoco.mj_kinematics(model, data)
    out, _ = step(0.8, handle_center_now(obj, data, idx), WIDE_OPEN)  # ... nor beyond it
    assert np.array_equal(tracker.angles, held)
    out, truth = step(0.3, None, WIDE_OPEN)  # the open fingers push the part back to 0.3 open
    assert angle_between(out, truth) < 1e-4


def test_the_fingers_sliding_along_a_bar_do_not_move_theangle_between() -> None:
    obj = next(o for o in list_objects("train") if o.opening_direction == "left")
    model, data, idx = _mujoco(obj)
    tracker = AlphaTracker()
    tracker.reset(obj.handle_corners_world, obj.panel_corners_world, ROBOT_XY)
    data.qpos[idx.qpos] = obj.q_closed + 0.5 * (obj.joint_range[1] - obj.joint_range[0])
    mujoco.mj_kinematics(model, data)
    truth = BASE_ROT.T @ alpha_now(obj, data, idx)
    hinge_axis = np.asarray(data.xaxis[idx.joint])
    radial = -alpha_now(obj, data, idx) / np.linalg.norm(alpha_now(obj, data, idx))
    for slide in (0.08 * hinge_axis, 0.03 * radial, -0.03 * radial):
        ee = _ee_b(handle_center_now(obj, data, idx) + slide)
        out = tracker(BASE_ROT.T @ obj.alpha_world, BASE_POS, BASE_ROT, ee, HOLDING)
        assert angle_between(out, truth) < 1e-4


def test_a_drawer_s_alpha_is_the_downward_unit_vector_and_a_wrong_joint_stays_wrong() -> None:
    drawer = next(o for o in list_objects("train") if o.joint_type != REVOLUTE)
    tracker = AlphaTracker()
    tracker.reset(drawer.handle_corners_world, drawer.panel_corners_world, ROBOT_XY)
    ee = _ee_b(drawer.handle_corners_world.mean(0))
    out = tracker(_turned(BASE_ROT.T @ np.array([0.0, 0.0, -1.0]), 0.3), BASE_POS, BASE_ROT, ee, HOLDING)
    np.testing.assert_allclose(out, BASE_ROT.T @ np.array([0.0, 0.0, -1.0]), atol=1e-12)
    assert JOINTS[tracker.joint] == "slide"
    # A side door that ArtIEst reads as a top flap: the snap takes the top flap's alpha.
    door = next(o for o in list_objects("train") if o.opening_direction == "right")
    tracker.reset(door.handle_corners_world, door.panel_corners_world, ROBOT_XY)
    out = tracker(BASE_ROT.T @ np.array([0.0, 0.0, 0.3]), BASE_POS, BASE_ROT, _ee_b(BASE_POS), WIDE_OPEN)
    assert JOINTS[tracker.joint] == "hinge_top" and angle_between(out, BASE_ROT.T @ door.alpha_world) > 1.0


@pytest.mark.parametrize("direction", ["left", "right", "up", "down", "out"])
def test_the_held_ee_s_path_names_the_joint_artiest_got_wrong(direction: str) -> None:
    """``identify_m``: a catalogue part of each kind opened in MuJoCo with the EE on its handle,
    ArtIEst reading it as another joint throughout. The snap alone keeps the wrong joint; once
    the held EE has moved ``identify_m``, the tracker names the part's own, and its alpha is the
    true one."""
    obj = next(o for o in list_objects("train") if o.opening_direction == direction)
    own = joint_of_direction(direction)
    model, data, idx = _mujoco(obj)
    snap, ident = AlphaTracker(), AlphaTracker(AlphaTrackConfig(identify_m=0.06))
    for t in (snap, ident):
        t.reset(obj.handle_corners_world, obj.panel_corners_world, ROBOT_XY)
    assert snap.hyp is not None
    wrong = 4 if own != 4 else 3  # a slide for a hinged part, a bottom flap for a drawer
    artiest = BASE_ROT.T @ snap.hyp.alphas[wrong]
    lo, hi = obj.joint_range
    sign = 1.0 if obj.q_closed <= lo + 1e-9 else -1.0
    start = None
    for fraction in np.linspace(0.0, 0.5, 51):
        data.qpos[idx.qpos] = obj.q_closed + sign * fraction * (hi - lo)
        mujoco.mj_kinematics(model, data)
        ee = handle_center_now(obj, data, idx)
        start = ee.copy() if start is None else start
        snap(artiest, BASE_POS, BASE_ROT, _ee_b(ee), HOLDING)
        out = ident(artiest, BASE_POS, BASE_ROT, _ee_b(ee), HOLDING)
        if np.linalg.norm(ee - start) < 0.06 - 1e-9:
            assert ident.identified is None and ident.joint == wrong
    assert JOINTS[snap.joint] == JOINTS[wrong]
    assert JOINTS[ident.joint] == JOINTS[own] == JOINTS[ident.identified]
    assert angle_between(out, BASE_ROT.T @ alpha_now(obj, data, idx)) < 1e-4
    # Let go, the joint stays named: the EE back at the robot, ArtIEst still reading it wrong.
    ident(artiest, BASE_POS, BASE_ROT, _ee_b(BASE_POS + np.array([0.3, 0.0, 0.4])), WIDE_OPEN)
    assert ident.joint == own


def test_an_ee_moving_with_open_fingers_or_away_from_the_handle_names_no_joint() -> None:
    obj = next(o for o in list_objects("train") if o.opening_direction == "left")
    tracker = AlphaTracker(AlphaTrackConfig(identify_m=0.05))
    tracker.reset(obj.handle_corners_world, obj.panel_corners_world, ROBOT_XY)
    handle = obj.handle_corners_world.mean(0)
    path = [handle + np.array([-0.01 * i, 0.0, 0.0]) for i in range(20)]  # pulled straight out
    for p in path:  # fingers wide open: a push, no hold
        tracker(BASE_ROT.T @ obj.alpha_world, BASE_POS, BASE_ROT, _ee_b(p), WIDE_OPEN)
    assert tracker.identified is None
    for p in path:  # fingers closed, 0.3 m in front of the handle: closed on nothing
        tracker(BASE_ROT.T @ obj.alpha_world, BASE_POS, BASE_ROT, _ee_b(p + np.array([-0.3, 0.0, 0.0])), HOLDING)
    assert tracker.identified is None and JOINTS[tracker.joint] == "hinge_left"
    for p in path:  # closed on the handle and pulled straight out: a slide's path
        tracker(BASE_ROT.T @ obj.alpha_world, BASE_POS, BASE_ROT, _ee_b(p), HOLDING)
    assert JOINTS[tracker.identified] == "slide"


def test_each_joint_fits_its_own_path_exactly() -> None:
    obj = next(o for o in list_objects("train") if o.opening_direction == "up")
    tracker = AlphaTracker()
    tracker.reset(obj.handle_corners_world, obj.panel_corners_world, ROBOT_XY)
    h = tracker.hyp
    assert h is not None
    grasp = h.handle_centre + np.array([0.0, 0.04, 0.0])  # off the handle's centre
    for k in range(4):
        path = [
            h.hinge_points[k] + axis_angle_matrix(h.axes[k], a) @ (grasp - h.hinge_points[k]) for a in (0, 0.2, 0.5)
        ]
        res = tracker.path_residuals(np.array(path))
        assert res[k] < 1e-12 and np.delete(res, k).min() > 0.005, (JOINTS[k], res)
    res = tracker.path_residuals(np.array([grasp + h.normal * d for d in (0.0, 0.1, 0.2)]))
    assert res[4] < 1e-12 and res[:4].min() > 0.005


def test_bad_input_is_refused_with_a_clear_error() -> None:
    obj = list_objects("train")[0]
    tracker = AlphaTracker()
    with pytest.raises(RuntimeError, match="reset"):
        tracker(np.ones(3), BASE_POS, BASE_ROT, np.zeros(3), HOLDING)
    bad = obj.panel_corners_world.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        tracker.reset(obj.handle_corners_world, bad, ROBOT_XY)
    with pytest.raises(ValueError, match="8 corners"):
        tracker.reset(obj.handle_corners_world[:4], obj.panel_corners_world, ROBOT_XY)
    with pytest.raises(ConfigError, match="radial_tol_m"):
        AlphaTrackConfig(radial_tol_m=0.0)
    with pytest.raises(ConfigError, match="open_finger_m"):
        AlphaTrackConfig(open_finger_m=float("nan"))
    with pytest.raises(ConfigError, match="nearest"):
        AlphaTrackConfig(nearest="euclid")
    with pytest.raises(ConfigError, match="identify_m"):
        AlphaTrackConfig(identify_m=0.0)
    with pytest.raises(ConfigError, match="hold_window"):
        AlphaTrackConfig(hold_window=1)


def test_the_planner_feeds_its_actor_the_tracked_alpha_and_the_eval_reports_both(
    tmp_path: Path, on_send: Callable[..., None]
) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    planner = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    planner.alpha_track = AlphaTracker()
    seen: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    on_send(
        planner,
        lambda _: seen.append(
            (
                planner.last_actor_in[planner.model.alpha_in_actor].copy(),
                planner.last_alpha_mix.copy(),
                planner.last_alpha_artiest.copy(),
            )
        ),
    )
    res = run_episode(obj, planner, "ideal", seed=0, episode_s=0.2)
    assert len(seen) == 10
    hyp = planner.alpha_track.hyp
    assert hyp is not None
    norms = np.linalg.norm(hyp.alphas, axis=1)
    for fed, reported, own in seen:
        np.testing.assert_allclose(fed, reported, atol=1e-6)
        # The closed part: the actor sees one of the five joints' alphas exactly, not ArtIEst's.
        assert np.min(np.abs(norms - np.linalg.norm(fed))) < 1e-5
        assert not np.allclose(fed, own, atol=1e-4)
    assert len(res.err_own["entire"]) == 10
    out = summarize([res], "ideal", "test")
    assert {"artiest_own_err_entire_rad", "artiest_err_after_rad"} <= out.keys()
    assert out["artiest_own_err_entire_rad"] != out["artiest_err_entire_rad"]


def test_the_eval_cli_refuses_two_replacements_of_the_actor_s_alpha_and_a_bad_setting() -> None:
    from openheart.cli import main

    with pytest.raises(SystemExit, match="choose one"):
        main(["eval", "--alpha-track", "--hinge-anchor", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="radial_tol_m"):
        main(["eval", "--alpha-track", "radial_tol_m=-1", "--objects", "1", "--episodes", "1"])
    with pytest.raises(SystemExit, match="learned only"):
        main(["eval", "--planner", "scripted", "--alpha-track", "--objects", "1", "--episodes", "1"])


def test_a_dagger_student_with_the_tracker_records_the_tracked_alpha(tmp_path: Path, on_send: Callable) -> None:
    """``planner.imitation --alpha-track``: the student's samples hold the alpha the tracker
    gave its actor (snapped onto one of the five joints), not ArtIEst's own."""
    from planner.imitation import DaggerPlanner

    obj = next(o for o in procedural_objects("train", tmp_path) if o.joint_type == REVOLUTE)
    student = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    student.alpha_track = AlphaTracker(AlphaTrackConfig())
    p = DaggerPlanner(student, beta=1.0, teacher="feedback")
    own: list[np.ndarray] = []
    on_send(p.student, lambda _: own.append(p.student.last_alpha_artiest.copy()))
    run_episode(obj, p, "ideal", seed=0, episode_s=3.0)
    x = np.stack(p.inputs)[:, p.student.model.alpha_in_actor]
    assert len(x) == len(own) > 100
    assert np.linalg.norm(x - np.stack(own), axis=1).mean() > 1e-3  # the actor saw the tracker's alpha
    np.testing.assert_allclose(x[-1], p.student.last_alpha_mix, atol=1e-6)


def test_dagger_refuses_two_alpha_replacements(tmp_path: Path) -> None:
    from planner.imitation import Round, run

    with pytest.raises(ConfigError, match="choose one"):
        run(DEFAULT_CHECKPOINT, tmp_path, [Round("ideal", 1.0, 1)], alpha_track=True, hinge_anchor=True)
