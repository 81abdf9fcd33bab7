"""The state-feedback imitation teacher: it opens objects, its labels follow the measured state."""

from __future__ import annotations

import numpy as np
import pytest

from openheart.contracts import Command, ObjectPerception
from openheart.errors import ConfigError
from planner.teacher import FeedbackTeacher, TeacherConfig


def _by_name(split: str, name: str):
    from planner.articulated import list_objects

    return next(o for o in list_objects(split) if o.name == name)


class _Recorder(FeedbackTeacher):
    """Keeps each step's situation, command and measured EE (heading frame)."""

    def __init__(self, config: TeacherConfig | None = None) -> None:
        super().__init__(config)
        self.modes: list[str] = []
        self.commands: list[Command] = []
        self.ee_heading: list[np.ndarray] = []

    def act(self, state, perception, prev_close=None):
        from openheart.rotations import rot_z, yaw_of_quat

        c = super().act(state, perception, prev_close)
        r_wh = rot_z(yaw_of_quat(state.base_quat_xyzw))
        self.modes.append(self.mode)
        self.commands.append(c)
        self.ee_heading.append(r_wh.T @ (self.ee_world(state) - state.base_pos_world))
        return c


def test_the_teacher_walks_reaches_grasps_and_opens_a_drawer_on_the_tracker() -> None:
    from openheart.evaluation import run_episode

    t = _Recorder()
    res = run_episode(_by_name("train", "train_13_drawer_handle"), t, "ideal", seed=3)
    assert res.success and res.open_fraction > 0.5
    # The situations come in the order of the task, read from the state alone.
    firsts = [t.modes.index(m) for m in ("walk", "reach", "close", "pull")]
    assert firsts == sorted(firsts) and firsts[0] == 0
    cfg = TeacherConfig()
    for m, c, ee in zip(t.modes, t.commands, t.ee_heading, strict=True):
        step = float(np.linalg.norm(np.asarray(c.ee_pos_m) - ee))
        if m == "reach":  # a bounded step from the measured EE, not a trajectory of its own
            assert step <= cfg.lead_m + cfg.correction_m + 1e-9
        if m == "pull":  # about a lead ahead of the EE, which holds the handle
            assert step < cfg.pull_lead_m + cfg.hold_m
            assert c.gripper_close
        if m in ("walk", "reach"):
            assert not c.gripper_close


def test_without_an_object_it_stands_and_without_privileged_facts_it_uses_the_perception() -> None:
    from openheart.contracts import RobotState
    from openheart.evaluation import _perception
    from robots.loaders import standing_configuration

    q = standing_configuration()
    state = RobotState(0.0, q, np.zeros(26))
    empty = ObjectPerception(np.zeros((8, 3)), np.zeros((8, 3)), q[:3].copy(), q[3:7].copy(), 0.0)
    t = FeedbackTeacher()
    t.reset(state, empty, 0)
    assert t.act(state, empty).base_vel.tolist() == [0.0, 0.0, 0.0] and t.mode == "stand"

    obj = _by_name("train", "train_12_drawer_bar")
    perception = _perception(obj, state, 0.0)
    t.reset(state, perception, 0)
    c = t.act(state, perception)  # no see_privileged: the handle where the perception has it
    assert t.mode == "walk" and np.linalg.norm(c.base_vel[:2]) > 0.1 and not c.gripper_close


def test_dagger_with_the_feedback_teacher_records_state_feedback_labels() -> None:
    from openheart.evaluation import run_episode
    from planner.imitation import DaggerPlanner
    from planner.policy import LearnedPlanner

    p = DaggerPlanner(LearnedPlanner.from_checkpoint(), beta=0.0, teacher="feedback")
    run_episode(_by_name("train", "train_13_drawer_handle"), p, "ideal", seed=3, episode_s=1.0)
    assert not p.expert_drives  # the student drove; the teacher labelled every step
    y = np.stack(p.labels)
    assert y.shape == (50, 10) and np.all(np.abs(y) <= 1.0)
    assert p.expert._priv is not None  # the episode handed the teacher its privileged facts

    with pytest.raises(ConfigError):
        DaggerPlanner(p.student, beta=0.5, teacher="oracle")
    assert isinstance(p.expert, FeedbackTeacher) and not p.expert.config.regrasp_on_stall
    q = DaggerPlanner(p.student, beta=0.0, teacher="feedback-regrasp")
    assert isinstance(q.expert, FeedbackTeacher) and q.expert.config.regrasp_on_stall
    r = DaggerPlanner(p.student, beta=0.0, teacher="feedback", teacher_set=("back_up_x_m=0.45",))
    assert isinstance(r.expert, FeedbackTeacher) and r.expert.config.back_up_x_m == 0.45


def test_teacher_overrides_set_named_fields_and_refuse_the_rest() -> None:
    from planner.teacher import with_overrides

    base = TeacherConfig()
    cfg = with_overrides(base, ["back_up_x_m=0.45", "regrasp_on_stall=true"])
    assert cfg.back_up_x_m == 0.45 and cfg.regrasp_on_stall and cfg.hold_m == base.hold_m
    assert with_overrides(base, []) == base
    for bad in ("back_up=0.4", "back_up_x_m", "back_up_x_m=far", "regrasp_on_stall=1", "max_speed_mps=0.3"):
        with pytest.raises(ConfigError):
            with_overrides(base, [bad])


def test_targets_lead_toward_the_goal_and_correct_a_steady_error_near_it() -> None:
    from planner.teacher import _toward

    goal = np.array([1.0, 0.0, 0.0])
    np.testing.assert_allclose(_toward(np.zeros(3), goal, 0.15, 0.02), [0.15, 0.0, 0.0])
    # Within the lead: the goal, pushed on by the remaining error, at most correction_m.
    np.testing.assert_allclose(_toward(np.array([0.99, 0.0, 0.0]), goal, 0.15, 0.02), [1.01, 0.0, 0.0])
    np.testing.assert_allclose(_toward(np.array([0.9, 0.0, 0.0]), goal, 0.15, 0.02), [1.02, 0.0, 0.0])
    np.testing.assert_allclose(_toward(np.array([0.9, 0.0, 0.0]), goal, 0.15), goal)


def test_a_stalled_pull_without_both_fingers_on_the_handle_lets_go_and_grasps_again() -> None:
    """A pull whose handle does not move while not both fingers are on it (one finger hooked
    beside the handle, say) is no grasp: after ``stall_s`` the teacher opens the gripper and
    backs off. With both fingers on the handle, a stalled pull goes on."""
    from dataclasses import replace

    from openheart.evaluation import run_episode
    from planner.teacher import Privileged

    class FirstPull(FeedbackTeacher):
        """Keeps the state, perception and privileged facts of the first pulling step."""

        at: tuple | None = None

        def see_privileged(self, priv: Privileged) -> None:
            super().see_privileged(priv)
            self.priv = priv

        def act(self, state, perception, prev_close=None):
            c = super().act(state, perception, prev_close)
            if self.mode == "pull" and self.at is None:
                self.at = (state, perception, self.priv)
            return c

    rec = FirstPull()
    run_episode(_by_name("train", "train_13_drawer_handle"), rec, "ideal", seed=3, episode_s=8.0)
    assert rec.at is not None
    state, perception, priv = rec.at
    cfg = TeacherConfig(regrasp_on_stall=True)
    steps = round(cfg.stall_s / FeedbackTeacher.control_dt_s)

    def replay(on_handle: bool, n: int, config: TeacherConfig = cfg) -> tuple[list[str], list[Command]]:
        """The same pulling state ``n`` times over: the handle stays where it is."""
        t = FeedbackTeacher(config)
        t.reset(state, perception, 0)
        modes, cmds = [], []
        for _ in range(n):
            t.see_privileged(replace(priv, on_handle=on_handle))
            cmds.append(t.act(state, perception, prev_close=True))
            modes.append(t.mode)
        return modes, cmds

    modes, cmds = replay(False, 4 * steps)
    assert modes[0] == "pull" and "release" in modes
    k = modes.index("release")
    assert set(modes[:k]) == {"pull"} and k >= steps  # it waited stall_s before letting go
    assert all(m == "release" for m in modes[k:])  # fingers still closed: it stays letting go
    assert not any(c.gripper_close for c in cmds[k:]) and all(c.gripper_close for c in cmds[:k])
    modes, _ = replay(True, 4 * steps)
    assert set(modes) == {"pull"}
    # Off by default (the committed checkpoint's DAgger ran without it): the stalled hook pulls on.
    modes, _ = replay(False, 4 * steps, TeacherConfig())
    assert set(modes) == {"pull"}


def test_a_grasp_with_both_fingers_on_the_handle_pulls_to_the_end() -> None:
    """The stall rule does not let go of a pull that opens the part: on the tracker the teacher
    opens the drawer fully with a single grasp."""
    from openheart.evaluation import run_episode

    t = _Recorder(TeacherConfig(regrasp_on_stall=True))
    res = run_episode(_by_name("train", "train_13_drawer_handle"), t, "ideal", seed=3)
    assert res.success and res.open_fraction == 1.0 and res.regrasps == 0
    # One grasp: it lets go only once the drawer stops at its limit, and does not grasp again.
    assert "release" not in t.modes or "pull" not in t.modes[t.modes.index("release") :]


@pytest.mark.parametrize("toward_hinge", [False, True])
def test_a_knob_on_a_flap_is_pinched_vertically_when_asked(toward_hinge: bool) -> None:
    """``knob_pinch_toward_hinge``: the fingers close along the way to the flap's hinge (up),
    where by default they close horizontally; so pinched, the knob stays in the fingers and
    the teacher opens the flap (the horizontal pinch lets it slip out: 0.01 open here)."""
    from openheart.evaluation import run_episode
    from openheart.rotations import quat_to_matrix

    t = _Recorder(TeacherConfig(knob_pinch_toward_hinge=toward_hinge))
    res = run_episode(_by_name("train", "train_23_up_knob"), t, "ideal", seed=1)
    if toward_hinge:
        assert res.success
    # The fingers close along the EE's y axis; a command's heading frame keeps its height.
    fingers_z = [
        abs(float(quat_to_matrix(np.asarray(c.ee_quat_xyzw))[2, 1]))
        for m, c in zip(t.modes, t.commands, strict=True)
        if m == "close"
    ]
    assert fingers_z, "the teacher closed on the knob"
    if toward_hinge:
        assert min(fingers_z) > 0.9
    else:
        assert max(fingers_z) < 0.1
