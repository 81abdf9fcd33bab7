"""The three services in one process, without a transport: for training, evaluation and tests.

:class:`Episode` composes a :class:`~openheart.services.simnode.SimNode`, a low level and a
planner and runs them in the order of :mod:`openheart.services.schedule`, the order the
lockstep services follow over Zenoh, so both give the same bits for the same seed::

    sim = SimNode("train_00_left_bar")
    ep = Episode(sim, make_low_level("qp"), make_planner("scripted"), hooks=[record])
    ep.reset(seed=3)
    summary = ep.run(seconds=15.0)     # EpisodeSummary

A hook is called at every planner step with a :class:`PlannerStep` (state, perception,
command, and the sim, from which ``sim.tracker`` / ``sim.world`` give the object's opening,
alpha and contacts): evaluation records ArtIEst errors and the opening fraction there.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from openheart.contracts import Command, LowLevelController, ObjectPerception, Planner, RobotState
from openheart.services.controller import ControllerNode
from openheart.services.planner import PlannerNode
from openheart.services.schedule import PERCEPTION_DT_S, Schedule
from openheart.services.simnode import SimNode, StartPose, episode_summary, start_pose
from openheart.services.summary import EpisodeSummary
from openheart.world import World


@dataclass(frozen=True)
class PlannerStep:
    """What a hook sees at each planner step, after the planner has acted.

    Attributes:
        index: planner steps since reset (0 first).
        k: physics step; t_s: sim time [s].
        state, perception, command: the planner's inputs and output.
        sim: the simulator (``sim.world``, ``sim.tracker``, ``sim.open_fraction()``).
    """

    index: int
    k: int
    t_s: float
    state: RobotState
    perception: ObjectPerception
    command: Command
    sim: SimNode


PlannerHook = Callable[[PlannerStep], None]


class Episode:
    """Simulator, controller and planner in one process, stepped in the lockstep order.

    Args:
        sim: the simulator (its world and object).
        low_level: the controller (its ``control_dt_s`` must be a whole number of physics steps).
        planner: the planner; None holds ``Command.default()`` (stand still).
        hooks: called at every planner step.
        perception_dt_s: odometry refresh of the perception [s].
        rebuild_low_level: optional factory of the same low level: each episode after the first
            gets a fresh one (for a low level whose ``reset`` does not clear all its state).
    """

    def __init__(
        self,
        sim: SimNode,
        low_level: LowLevelController,
        planner: Planner | None = None,
        *,
        hooks: Sequence[PlannerHook] = (),
        perception_dt_s: float = PERCEPTION_DT_S,
        rebuild_low_level: Callable[[], LowLevelController] | None = None,
    ) -> None:
        self.sim = sim
        self.controller = ControllerNode(low_level, rebuild_low_level)
        self.planner = None if planner is None else PlannerNode(planner)
        self.schedule = Schedule.of(
            sim.dt_s, low_level.control_dt_s, None if planner is None else planner.control_dt_s, perception_dt_s
        )
        self.hooks = list(hooks)
        self.seed = 0
        self.planner_steps = 0
        self.fell = False
        self.command = Command.default()
        self.perception: ObjectPerception | None = None
        self._wall_s = 0.0

    def reset(self, seed: int = 0, start: StartPose | str = "near") -> None:
        """Start an episode: ``start`` is a pose or a start mode (``near`` / ``paper``, drawn from ``seed``)."""
        pose = start if isinstance(start, StartPose) else start_pose(start, self.sim.obj is not None, seed)
        self.sim.reset(pose)
        self.seed = seed
        self.planner_steps = 0
        self.fell = False
        self.command = Command.default()
        self.perception = None
        self._wall_s = 0.0

    def control_step(self) -> None:
        """One control period: perception, state, planner (on its ticks), controller, physics."""
        sim, sched = self.sim, self.schedule
        k = sim.k
        if sched.is_perception_tick(k):
            self.perception = sim.perception()
        state = sim.state()
        if k == 0:
            self.controller.reset(state)
        if self.planner is not None and sched.is_planner_tick(k):
            assert self.perception is not None
            if k == 0:
                self.planner.reset(state, self.perception, self.seed)
            self.command = self.planner.act(state, self.perception)
            step = PlannerStep(self.planner_steps, k, state.stamp_s, state, self.perception, self.command, sim)
            self.planner_steps += 1
            for hook in self.hooks:
                hook(step)
        sim.advance(self.controller.step(state, self.command), sched.control_steps)
        self.fell = sim.fell()

    def step(self) -> None:
        """One planner period (one control period without a planner)."""
        n = self.schedule.planner_steps or self.schedule.control_steps
        end = self.sim.k + n
        while self.sim.k < end and not self.fell:
            self.control_step()

    def run(self, seconds: float) -> EpisodeSummary:
        """Run from the current step to ``seconds`` of sim time (or a fall); the summary."""
        n = self.schedule.steps_for(seconds)
        t = time.perf_counter()
        while self.sim.k < n and not self.fell:
            self.control_step()
        self._wall_s += time.perf_counter() - t
        return self.summary()

    def summary(self) -> EpisodeSummary:
        extra: dict[str, Any] = {"controller": self.controller.stats()}
        if self.planner is not None:
            extra["planner"] = self.planner.stats()
        return episode_summary(
            self.sim,
            seed=self.seed,
            clock="inprocess",
            wall_s=self._wall_s,
            planner_steps=self.planner_steps,
            fell=self.fell,
            extra=extra,
        )


def run_episode(
    sim: SimNode | World,
    low_level: LowLevelController,
    planner: Planner | None,
    seconds: float,
    *,
    seed: int = 0,
    start: StartPose | str = "near",
    hooks: Sequence[PlannerHook] = (),
) -> EpisodeSummary:
    """Reset and run one episode in this process; returns its summary.

    ``sim`` may be a bare :class:`~openheart.world.World` (robot only; it is wrapped).
    """
    node = sim if isinstance(sim, SimNode) else SimNode.from_world(sim)
    ep = Episode(node, low_level, planner, hooks=hooks)
    ep.reset(seed, start)
    return ep.run(seconds)
