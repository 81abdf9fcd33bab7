"""A scripted planner: stand still, hold the EE at a point, or approach, grasp and pull a handle.

It implements :class:`openheart.contracts.Planner` from the perception alone (the two
cuboids and odometry), like the learned planner, with no knowledge of the object's joint:

1. ``walk``: walk the base to a stand-off point in front of the handle, facing the panel;
2. ``pre_grasp``: bring the EE to a point in front of the handle, palm facing the panel;
3. ``grasp``: move the EE onto the handle;
4. ``close``: close the gripper;
5. ``pull``: pull the EE straight back from the panel.

Each phase ends on arrival or after its time limit, and the EE target moves at a bounded
speed so every command is smooth. Pulling straight back opens drawers and starts doors;
it does not follow a door's arc, which is what the learned planner is for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.contracts import DEFAULT_EE_POS_M, Command, ObjectPerception, RobotState

MODES = ("stand", "reach", "handle")


class Phase(str, Enum):
    STAND = "stand"
    REACH = "reach"
    WALK = "walk"
    PRE_GRASP = "pre_grasp"
    GRASP = "grasp"
    CLOSE = "close"
    PULL = "pull"
    HOLD = "hold"


@dataclass(frozen=True)
class ScriptedConfig:
    """Attributes:
    reach_point_m: (3,) EE target of ``reach`` mode, heading frame [m].
    standoff_m: base distance in front of the handle while manipulating [m].
    walk_gain_per_s: base velocity per unit error [1/s] (and yaw rate per rad).
    max_speed_mps: base speed limit [m/s]; max_yaw_rate_rps: [rad/s].
    arrive_m, arrive_rad: base arrival tolerances [m], [rad].
    pre_grasp_m: pre-grasp point this far out from the handle [m].
    ee_speed_mps: EE target speed while reaching [m/s].
    dwell_s: time to wait once the EE target has arrived [s].
    close_s: time for the gripper to close [s].
    pull_speed_mps: EE target speed while pulling [m/s]; pull_m: pull distance [m].
    walk_limit_s: the walk gives up after this long and the arm tries from where the base is [s].
    """

    reach_point_m: tuple[float, float, float] = (0.55, 0.0, 0.30)
    standoff_m: float = 0.55
    walk_gain_per_s: float = 1.0
    max_speed_mps: float = 0.25
    max_yaw_rate_rps: float = 0.5
    arrive_m: float = 0.04
    arrive_rad: float = 0.08
    pre_grasp_m: float = 0.12
    ee_speed_mps: float = 0.25
    dwell_s: float = 0.5
    close_s: float = 0.6
    pull_speed_mps: float = 0.1
    pull_m: float = 0.35
    walk_limit_s: float = 8.0
    knob_ratio: float = 1.3


@dataclass(frozen=True)
class HandleFrame:
    """The handle as the planner sees it (world frame).

    Attributes:
        centre: (3,) handle cuboid centre [m].
        normal: (3,) unit panel normal, pointing out of the panel toward the robot.
        long_axis: (3,) unit direction of the handle's longer side (vertical for a knob).
        knob: the handle has no clear long side in the panel plane.
    """

    centre: np.ndarray
    normal: np.ndarray
    long_axis: np.ndarray
    knob: bool = False

    def grasp_rotation(self) -> np.ndarray:
        """EE rotation: x (approach) into the panel, z (dorsal-palmar) along the handle."""
        x = -self.normal
        z = self.long_axis - (self.long_axis @ x) * x
        z /= np.linalg.norm(z)
        return np.column_stack([x, np.cross(z, x), z])


def _box_axes(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centre (3,), axes (3, 3) as columns, half extents (3,)) of a cuboid from its 8 corners."""
    c = corners.mean(axis=0)
    _, s, vt = np.linalg.svd(corners - c, full_matrices=False)
    # For a box the corners' principal axes are its edges; each |corner . axis| is a half extent.
    half = np.abs((corners - c) @ vt.T).max(axis=0)
    del s
    return c, vt.T, half


def handle_frame(perception: ObjectPerception, knob_ratio: float = 1.3) -> HandleFrame:
    """The handle's centre, the panel normal and the handle's long axis from the two cuboids."""
    hc, h_axes, h_half = _box_axes(np.asarray(perception.handle_corners_world))
    pc, p_axes, p_half = _box_axes(np.asarray(perception.panel_corners_world))
    n = p_axes[:, int(np.argmin(p_half))]
    out = hc - pc
    if n @ out < 0:  # the handle stands out of the panel's front
        n = -n
    n = n / np.linalg.norm(n)
    in_plane = np.argsort(np.abs(h_axes.T @ n))[:2]
    a, b = sorted(in_plane, key=lambda i: -h_half[i])
    knob = bool(h_half[a] < knob_ratio * h_half[b])
    if knob:
        long_axis = np.array([0.0, 0.0, 1.0])
    else:
        long_axis = h_axes[:, a] - (h_axes[:, a] @ n) * n
        long_axis = canonical_long_axis(long_axis / np.linalg.norm(long_axis))
    return HandleFrame(hc, n, long_axis, knob)


def canonical_long_axis(v: np.ndarray) -> np.ndarray:
    """``v`` (a unit in-plane direction) signed as :func:`handle_frame` signs a long axis:
    upward, or toward +y where it is horizontal (the wrist is not turned over)."""
    if v[2] < -1e-9 or (abs(v[2]) <= 1e-9 and v[1] < 0):
        return -v
    return v


def knob_axis_toward_hinge(normal: np.ndarray, alpha: np.ndarray, min_m: float = 0.05) -> np.ndarray | None:
    """A knob's grasp long axis that makes the fingers close along the way to a revolute part's
    hinge (``alpha``: the vector from the handle to the joint axis, closed-part frame): in the
    panel plane, square to that way, so the knob cannot slide out between the frictionless
    fingers as the part turns and its handle's path bends toward the hinge. ``None`` where
    ``alpha`` has less than ``min_m`` in the panel plane (a drawer: its alpha is its axis)."""
    a = np.asarray(alpha, dtype=float)
    a_in = a - (a @ normal) * normal
    if float(np.linalg.norm(a_in)) < min_m:
        return None
    z = np.cross(normal, a_in)
    return canonical_long_axis(z / float(np.linalg.norm(z)))


def _yaw(quat_xyzw: np.ndarray) -> float:
    return float(Rotation.from_quat(quat_xyzw).as_euler("ZYX")[0])


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


@dataclass
class _Progress:
    phase: Phase = Phase.STAND
    phase_t_s: float = 0.0
    ee_world: np.ndarray = field(default_factory=lambda: np.zeros(3))
    arrived_t_s: float | None = None
    pulled_m: float = 0.0


class ScriptedPlanner:
    """Implements :class:`openheart.contracts.Planner`.

    Args:
        mode: ``stand`` (default command), ``reach`` (EE to ``config.reach_point_m``) or
            ``handle`` (approach, grasp and pull; stands still in a world without an object).
        config: gains and distances.
    """

    control_dt_s = 0.02

    def __init__(self, mode: str = "handle", config: ScriptedConfig | None = None) -> None:
        if mode not in MODES:
            raise ValueError(f"unknown scripted mode {mode!r}; choose one of {', '.join(MODES)}")
        self.mode = mode
        self.config = config or ScriptedConfig()
        self.handle: HandleFrame | None = None
        self._p = _Progress()
        self._seq = 0

    @property
    def phase(self) -> Phase:
        return self._p.phase

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        del seed  # deterministic
        self._seq = 0
        has_object = bool(np.any(perception.handle_corners_world) or np.any(perception.panel_corners_world))
        self.handle = handle_frame(perception, self.config.knob_ratio) if has_object else None
        start = Phase.STAND
        if self.mode == "reach":
            start = Phase.REACH
        elif self.mode == "handle" and self.handle is not None:
            start = Phase.WALK
        self._p = _Progress(phase=start, ee_world=self._world_from_heading(perception, np.array(DEFAULT_EE_POS_M)))

    def follow_sent(self, perception: ObjectPerception, ee_pos_heading: np.ndarray) -> None:
        """Carry on from the EE target that was actually sent (heading frame) instead of its own.

        When another planner drives (DAgger), the scripted command then depends on what was
        sent, which that planner sees as its previous command, rather than on a trajectory
        only this planner knows."""
        if self.handle is not None and self._p.phase not in (Phase.STAND, Phase.REACH, Phase.WALK):
            self._p.ee_world = self._world_from_heading(perception, np.asarray(ee_pos_heading, dtype=float))

    # -- frames -------------------------------------------------------------------------------------
    @staticmethod
    def _heading(perception: ObjectPerception) -> tuple[np.ndarray, np.ndarray]:
        """(R_world_heading (3, 3), base position (3,)) from the perception's odometry."""
        yaw = _yaw(np.asarray(perception.base_quat_xyzw))
        c, s = math.cos(yaw), math.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return rot, np.asarray(perception.base_pos_world, dtype=float)

    def _world_from_heading(self, perception: ObjectPerception, p_heading: np.ndarray) -> np.ndarray:
        rot, pos = self._heading(perception)
        return pos + rot @ p_heading

    # -- the policy ---------------------------------------------------------------------------------
    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        cfg, p = self.config, self._p
        dt = self.control_dt_s
        p.phase_t_s += dt
        self._seq += 1
        if p.phase == Phase.STAND:
            return self._command(Command.default(), state)
        if p.phase == Phase.REACH:
            c = Command.default()
            return self._command(Command(np.array(cfg.reach_point_m), c.ee_quat_xyzw, np.zeros(3), False), state)
        assert self.handle is not None
        h = self.handle
        rot_wh, base = self._heading(perception)
        base_vel = np.zeros(3)
        grip = p.phase in (Phase.CLOSE, Phase.PULL, Phase.HOLD)
        ee_goal = p.ee_world
        if p.phase == Phase.WALK:
            goal_xy = (h.centre + cfg.standoff_m * h.normal)[:2]
            goal_yaw = math.atan2(-h.normal[1], -h.normal[0])
            err_h = rot_wh.T @ np.array([goal_xy[0] - base[0], goal_xy[1] - base[1], 0.0])
            err_yaw = _wrap(goal_yaw - _yaw(np.asarray(perception.base_quat_xyzw)))
            speed = np.clip(cfg.walk_gain_per_s * err_h[:2], -cfg.max_speed_mps, cfg.max_speed_mps)
            yaw_rate = float(np.clip(cfg.walk_gain_per_s * err_yaw, -cfg.max_yaw_rate_rps, cfg.max_yaw_rate_rps))
            base_vel = np.array([speed[0], speed[1], yaw_rate])
            ee_goal = self._world_from_heading(perception, np.array(DEFAULT_EE_POS_M))
            p.ee_world = ee_goal
            arrived = np.linalg.norm(err_h[:2]) < cfg.arrive_m and abs(err_yaw) < cfg.arrive_rad
            if arrived or p.phase_t_s > cfg.walk_limit_s:
                base_vel = np.zeros(3)
                self._next(Phase.PRE_GRASP)
        elif p.phase in (Phase.PRE_GRASP, Phase.GRASP):
            goal = h.centre + (cfg.pre_grasp_m * h.normal if p.phase == Phase.PRE_GRASP else 0.0)
            ee_goal = self._approach(goal, cfg.ee_speed_mps * dt)
            if self._dwelled(np.allclose(ee_goal, goal)):
                self._next(Phase.GRASP if p.phase == Phase.PRE_GRASP else Phase.CLOSE)
        elif p.phase == Phase.CLOSE:
            if p.phase_t_s >= cfg.close_s:
                self._next(Phase.PULL)
        elif p.phase == Phase.PULL:
            step = min(cfg.pull_speed_mps * dt, cfg.pull_m - p.pulled_m)
            p.pulled_m += step
            p.ee_world = p.ee_world + step * h.normal
            ee_goal = p.ee_world
            if p.pulled_m >= cfg.pull_m - 1e-12:
                self._next(Phase.HOLD)
        ee_heading = rot_wh.T @ (ee_goal - base)
        quat_heading = Rotation.from_matrix(rot_wh.T @ h.grasp_rotation()).as_quat()
        if p.phase == Phase.WALK:
            quat_heading = np.array([0.0, 0.0, 0.0, 1.0])
        return self._command(Command(ee_heading, quat_heading, base_vel, grip), state)

    def _approach(self, goal: np.ndarray, max_step_m: float) -> np.ndarray:
        d = goal - self._p.ee_world
        dist = float(np.linalg.norm(d))
        self._p.ee_world = goal.copy() if dist <= max_step_m else self._p.ee_world + d * (max_step_m / dist)
        return self._p.ee_world

    def _dwelled(self, arrived: bool) -> bool:
        p = self._p
        if not arrived:
            p.arrived_t_s = None
            return False
        if p.arrived_t_s is None:
            p.arrived_t_s = p.phase_t_s
        return p.phase_t_s - p.arrived_t_s >= self.config.dwell_s

    def _next(self, phase: Phase) -> None:
        self._p.phase = phase
        self._p.phase_t_s = 0.0
        self._p.arrived_t_s = None

    def _command(self, c: Command, state: RobotState) -> Command:
        return Command(c.ee_pos_m, c.ee_quat_xyzw, c.base_vel, c.gripper_close, seq=self._seq, stamp_s=state.stamp_s)
