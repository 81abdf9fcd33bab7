"""The services without a network: the simulator node, the schedule, the in-process runner,
and the service loops as threads over the in-memory bus (the same bits as in-process)."""

from __future__ import annotations

import numpy as np
import pytest

from openheart.contracts import Command, JointCommand, RobotState
from openheart.errors import ConfigError
from openheart.lowlevel import make_low_level
from openheart.messages import Clock
from openheart.planners import make_planner
from openheart.services.controller import ControllerNode
from openheart.services.inprocess import Episode, PlannerStep, run_episode
from openheart.services.local import LocalStack
from openheart.services.schedule import Schedule
from openheart.services.simnode import SimNode, StartPose, start_pose
from openheart.world import World


def test_sim_node_state_equals_the_worlds() -> None:
    node = SimNode()
    node.reset()
    pd = make_low_level("pd")
    for _ in range(50):
        mine, ref = node.state(), node.world.robot_state(seq=node.k)
        for f in ("stamp_s", "q", "v", "tau", "imu_quat_xyzw", "gyro", "acc", "foot_contact", "seq"):
            assert np.array_equal(getattr(mine, f), getattr(ref, f)), f
        node.advance(pd.step(mine, Command.default()), 2)


def test_schedule_validates_periods() -> None:
    s = Schedule.of(0.002, 0.002, 0.02, 0.1)
    assert (s.control_steps, s.planner_steps, s.perception_steps) == (1, 10, 50)
    assert s.is_planner_tick(20) and not s.is_planner_tick(25) and s.is_perception_tick(100)
    assert s.steps_for(1.0) == 500 and Schedule.of(0.002, 0.02, 0.02).steps_for(0.011) == 10
    with pytest.raises(ConfigError, match="whole multiple"):
        Schedule.of(0.002, 0.003)
    with pytest.raises(ConfigError, match="control period"):
        Schedule.of(0.002, 0.004, 0.02, 0.1 + 0.002)


def test_start_poses() -> None:
    assert start_pose("near", False, 0) == StartPose()
    assert start_pose("near", True, 0).x_m < 0
    a, b = start_pose("paper", True, 1), start_pose("paper", True, 1)
    assert a == b and -3.0 <= a.x_m <= -1.0 and abs(a.yaw_rad) <= np.pi / 4
    with pytest.raises(ConfigError):
        start_pose("far", True, 0)


def test_episode_stands_calls_hooks_and_is_deterministic() -> None:
    steps: list[PlannerStep] = []
    ep = Episode(SimNode(), make_low_level("pd"), make_planner("scripted", mode="reach"), hooks=[steps.append])
    ep.reset(seed=3)
    s1 = ep.run(1.0)
    assert not s1.fell and s1.base_height_min_m > 0.25 and s1.physics_steps == 500
    assert len(steps) == s1.planner_steps == 50
    assert [p.k for p in steps[:3]] == [0, 10, 20] and steps[1].command.seq == 10
    assert steps[1].command.stamp_s == pytest.approx(0.02)
    ep.reset(seed=3)
    assert ep.run(1.0).final_digest == s1.final_digest
    assert (
        run_episode(World(), make_low_level("pd"), make_planner("scripted", mode="reach"), 1.0, seed=3).final_digest
        == s1.final_digest
    )


def test_episode_with_an_object_reports_the_opening() -> None:
    pytest.importorskip("openheart.objects")
    from openheart.objects import list_objects

    name = list_objects("train")[0].name
    ep = Episode(SimNode(name), make_low_level("pd"), make_planner("scripted"))
    ep.reset(seed=0)
    s = ep.run(0.2)
    assert s.object == name and s.open_fraction_max is not None and s.success is False
    assert np.any(ep.perception.handle_corners_world)  # type: ignore[union-attr]


def test_service_loops_over_the_memory_bus_match_in_process() -> None:
    """The lockstep protocol itself: three service loops exchanging real messages."""
    ref = run_episode(SimNode(), make_low_level("pd"), make_planner("scripted", mode="reach"), 0.5, seed=1)
    with LocalStack(lambda: make_low_level("pd"), lambda: make_planner("scripted", mode="reach")) as stack:
        a = stack.episode(None, 1, 0.5)
        b = stack.episode(None, 1, 0.5)
        rt = stack.episode(None, 1, 0.2, Clock.REALTIME)
    assert a["aborted"] is None and a["final_digest"] == ref.final_digest == b["final_digest"]
    assert a["planner_steps"] == ref.planner_steps == 25
    assert a["extra"]["controller"]["steps"] == 250 and a["rejected_messages"] == 0
    assert rt["aborted"] is None and rt["clock"] == "realtime" and rt["sim_s"] == pytest.approx(0.2)
    assert rt["wall_s"] >= 0.18  # on the wall clock


class _Broken:
    """A low level that fails every other step: raises, or returns NaN torques."""

    name = "broken"
    control_dt_s = 0.002

    def __init__(self) -> None:
        self.n = 0

    def reset(self, state: RobotState) -> None:
        del state

    def step(self, state: RobotState, command: Command) -> JointCommand:
        self.n += 1
        if self.n % 2:
            raise RuntimeError("solver failed")
        return JointCommand(tau_ff=np.full(19, np.nan), stamp_s=state.stamp_s, seq=state.seq)


def test_a_failing_low_level_yields_damping_commands_and_is_counted() -> None:
    node = SimNode()
    node.reset()
    ctrl = ControllerNode(_Broken())
    for _ in range(4):
        j = ctrl.step(node.state(), Command.default())
        assert np.all(np.isfinite(j.tau_ff)) and np.all(j.kd > 0) and j.seq == node.k
        node.advance(j, 1)
    assert ctrl.errors == 2 and ctrl.nonfinite_outputs == 2
