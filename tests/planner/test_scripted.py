"""The scripted planner: geometry from the cuboids, its phases, and smooth bounded commands."""

from __future__ import annotations

import numpy as np
import pytest

from openheart.contracts import DEFAULT_EE_POS_M, Command, ObjectPerception, Planner, RobotState
from openheart.errors import ConfigError
from openheart.messages import no_object_perception
from openheart.planners import make_planner
from planner.scripted import Phase, ScriptedConfig, ScriptedPlanner, handle_frame


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> np.ndarray:
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


#: A cabinet front at x in [0, 0.02] facing -x, 0.8 m wide and tall.
PANEL = _box((0.0, -0.4, 0.2), (0.02, 0.4, 1.0))
VERTICAL_BAR = _box((-0.04, -0.21, 0.55), (0.0, -0.19, 0.75))
HORIZONTAL_BAR = _box((-0.04, -0.1, 0.79), (0.0, 0.1, 0.81))
KNOB = _box((-0.04, -0.02, 0.6), (0.0, 0.02, 0.64))


def _perception(handle: np.ndarray, base_xy: tuple[float, float] = (-0.6, -0.2), yaw: float = 0.0) -> ObjectPerception:
    quat = np.array([0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)])
    return ObjectPerception(handle, PANEL, np.array([*base_xy, 0.33]), quat)


def _state(p: ObjectPerception, t: float = 0.0) -> RobotState:
    q = np.zeros(27)
    q[:3], q[3:7] = p.base_pos_world, p.base_quat_xyzw
    return RobotState(stamp_s=t, q=q, v=np.zeros(26))


@pytest.mark.parametrize(
    ("handle", "long_axis"),
    [(VERTICAL_BAR, (0, 0, 1)), (HORIZONTAL_BAR, (0, 1, 0)), (KNOB, (0, 0, 1))],
)
def test_handle_frame_from_the_cuboids(handle: np.ndarray, long_axis: tuple[int, int, int]) -> None:
    rng = np.random.default_rng(0)
    shuffled = _perception(handle[rng.permutation(8)])  # corner order carries no meaning
    h = handle_frame(shuffled)
    np.testing.assert_allclose(h.centre, handle.mean(axis=0))
    np.testing.assert_allclose(h.normal, [-1.0, 0.0, 0.0], atol=1e-12)  # out of the panel, toward the robot
    np.testing.assert_allclose(h.long_axis, long_axis, atol=1e-12)
    assert h.knob == (handle is KNOB)
    rot = h.grasp_rotation()
    np.testing.assert_allclose(rot.T @ rot, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(rot[:, 0], [1.0, 0.0, 0.0], atol=1e-12)  # approach into the panel


def test_a_knob_pinched_toward_the_hinge_closes_the_fingers_along_the_way_to_it() -> None:
    from planner.scripted import HandleFrame, knob_axis_toward_hinge

    n = np.array([-1.0, 0.0, 0.0])
    # A flap hinged 0.3 m above the knob: the fingers (the grasp's y axis) close vertically.
    up = knob_axis_toward_hinge(n, np.array([0.0, 0.0, 0.3]))
    assert up is not None
    np.testing.assert_allclose(up, [0.0, 1.0, 0.0], atol=1e-12)  # signed as a long axis is
    fingers = HandleFrame(np.zeros(3), n, up).grasp_rotation()[:, 1]
    np.testing.assert_allclose(np.abs(fingers), [0.0, 0.0, 1.0], atol=1e-12)
    # A side door hinged 0.4 m to the left: horizontally, as the knob's own grasp does.
    side = knob_axis_toward_hinge(n, np.array([0.0, 0.4, 0.0]))
    assert side is not None
    np.testing.assert_allclose(side, [0.0, 0.0, 1.0], atol=1e-12)
    # A drawer's alpha is its axis, out of the panel: nothing to turn toward.
    assert knob_axis_toward_hinge(n, np.array([-1.0, 0.0, 0.0])) is None


def test_it_is_a_planner_and_the_factory_builds_it() -> None:
    p = make_planner("scripted", mode="reach")
    assert isinstance(p, Planner) and p.control_dt_s == pytest.approx(0.02)
    with pytest.raises(ConfigError):
        make_planner("nonsense")
    with pytest.raises(ValueError):
        ScriptedPlanner(mode="dance")


def test_stand_and_reach() -> None:
    p = _perception(VERTICAL_BAR)
    stand = ScriptedPlanner("stand")
    stand.reset(_state(p), p, 0)
    c = stand.act(_state(p, 0.02), p)
    np.testing.assert_allclose(c.as_vector(), Command.default().as_vector())
    assert c.stamp_s == 0.02
    reach = ScriptedPlanner("reach", ScriptedConfig(reach_point_m=(0.5, 0.1, 0.4)))
    reach.reset(_state(p), p, 0)
    np.testing.assert_allclose(reach.act(_state(p), p).ee_pos_m, [0.5, 0.1, 0.4])


def test_handle_mode_without_an_object_stands_still() -> None:
    s = _state(_perception(VERTICAL_BAR))
    empty = no_object_perception(s)
    p = ScriptedPlanner("handle")
    p.reset(s, empty, 0)
    assert p.phase == Phase.STAND
    np.testing.assert_allclose(p.act(s, empty).as_vector(), Command.default().as_vector())


def test_walk_commands_point_to_the_standoff() -> None:
    cfg = ScriptedConfig()
    p = _perception(VERTICAL_BAR, base_xy=(-1.5, 0.3), yaw=0.2)
    planner = ScriptedPlanner("handle", cfg)
    planner.reset(_state(p), p, 0)
    c = planner.act(_state(p), p)
    assert planner.phase == Phase.WALK
    assert c.base_vel[0] == pytest.approx(cfg.max_speed_mps)  # far ahead: full speed forward
    assert c.base_vel[2] < 0  # turn back to face the panel (heading 0)
    np.testing.assert_allclose(c.ee_pos_m, DEFAULT_EE_POS_M, atol=1e-12)


def test_the_phases_run_in_order_with_bounded_smooth_commands() -> None:
    cfg = ScriptedConfig()
    centre = VERTICAL_BAR.mean(axis=0)
    at_goal = (centre[0] - cfg.standoff_m, centre[1])  # the base already at the stand-off
    p = _perception(VERTICAL_BAR, base_xy=at_goal)
    planner = ScriptedPlanner("handle", cfg)
    planner.reset(_state(p), p, 0)
    phases: list[Phase] = []
    prev: np.ndarray | None = None
    for i in range(1500):
        before = planner.phase
        c = planner.act(_state(p, 0.02 * i), p)
        assert c.is_finite()
        assert c.gripper_close == (before in (Phase.CLOSE, Phase.PULL, Phase.HOLD))
        if not phases or phases[-1] != before:
            phases.append(before)
        if prev is not None and planner.phase in (Phase.PRE_GRASP, Phase.GRASP, Phase.PULL):
            assert np.linalg.norm(c.ee_pos_m - prev) <= cfg.ee_speed_mps * 0.02 + 1e-9
        prev = c.ee_pos_m
    assert phases == [Phase.WALK, Phase.PRE_GRASP, Phase.GRASP, Phase.CLOSE, Phase.PULL, Phase.HOLD]
    # The last command holds the EE pulled straight back from the handle.
    expected = centre - np.array([*at_goal, 0.33]) + cfg.pull_m * np.array([-1.0, 0.0, 0.0])
    assert prev is not None
    np.testing.assert_allclose(prev, expected, atol=1e-9)


def test_follow_sent_carries_on_from_the_sent_target() -> None:
    cfg = ScriptedConfig()
    centre = VERTICAL_BAR.mean(axis=0)
    at_goal = (centre[0] - cfg.standoff_m, centre[1])
    p = _perception(VERTICAL_BAR, base_xy=at_goal)
    planner = ScriptedPlanner("handle", cfg)
    planner.reset(_state(p), p, 0)
    planner.act(_state(p), p)
    assert planner.phase == Phase.PRE_GRASP
    own = planner.act(_state(p, 0.02), p).ee_pos_m
    sent = np.array(DEFAULT_EE_POS_M) + np.array([0.0, 0.0, -0.1])  # another planner sent this instead
    planner.follow_sent(p, sent)
    c = planner.act(_state(p, 0.04), p)
    # One bounded step from the sent point toward the pre-grasp point, not from its own target.
    step = c.ee_pos_m - sent
    assert np.linalg.norm(step) == pytest.approx(cfg.ee_speed_mps * 0.02)
    goal = centre + cfg.pre_grasp_m * np.array([-1.0, 0.0, 0.0]) - np.array([*at_goal, 0.33])
    np.testing.assert_allclose(step / np.linalg.norm(step), (goal - sent) / np.linalg.norm(goal - sent), atol=1e-9)
    assert np.linalg.norm(c.ee_pos_m - own) > 0.05
