"""A lockstep MuJoCo loop around one low level: the harness of the benchmark and the tests.

Each physics step: read the robot state, run the controller (every
``control_dt_s``), write the torques, apply external forces, step. Records what
the benchmark reports: step timings, limit violations, falls, the base velocity
in the heading frame and the EE pose error.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from controllers.kinematics import ee_pose_heading_q
from openheart.contracts import Command, JointCommand, LowLevelController, RobotState
from openheart.errors import ConfigError
from openheart.world import World
from robots.loaders import standing_configuration

#: Trunk below this height [m] or tilted beyond this angle [rad] counts as a fall.
FALL_HEIGHT_M = 0.17
FALL_TILT_RAD = 1.0


@dataclass
class StepRecord:
    """One physics step.

    Attributes:
        t_s: sim time [s]; base_vel_heading: (3,) measured (vx, vy [m/s], yaw rate [rad/s]) in the
        heading frame; ee_err_m: EE position error to the command [m]; ee_err_rad: orientation error
        [rad]; height_m: trunk height [m].
    """

    t_s: float
    base_vel_heading: np.ndarray
    ee_err_m: float
    ee_err_rad: float
    height_m: float


@dataclass
class SimLoop:
    """World + low level in lockstep.

    Args:
        controller: any :class:`~openheart.contracts.LowLevelController`.
        world: the MuJoCo world (a fresh one with the robot standing by default).
    """

    controller: LowLevelController
    world: World = field(default_factory=World)
    step_s: list[float] = field(default_factory=list)
    qp_s: list[float] = field(default_factory=list)
    violations: int = 0
    fell: bool = False
    _last: JointCommand | None = None
    _seq: int = 0

    def __post_init__(self) -> None:
        ratio = self.controller.control_dt_s / self.world.dt_s
        if abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
            raise ConfigError(
                f"control period {self.controller.control_dt_s} s is not a whole multiple of "
                f"the physics step {self.world.dt_s} s"
            )
        self.decimation = round(ratio)

    def reset(self, q: np.ndarray | None = None) -> RobotState:
        """Put the robot at ``q`` (nominal stance by default) and reset the controller."""
        self.world.set_q_pinocchio(standing_configuration() if q is None else q)
        state = self.world.robot_state()
        self.controller.reset(state)
        self._last = None
        self._seq = 0
        self.fell = False
        return state

    def step(self, command: Command, base_force_world_n: np.ndarray | None = None) -> StepRecord:
        """One physics step under ``command``; ``base_force_world_n`` pushes the trunk [N]."""
        w = self.world
        state = w.robot_state(seq=self._seq)
        if self._last is None or self._seq % self.decimation == 0:
            self._last = self.controller.step(state, command)
            info = getattr(self.controller, "last_info", None)
            if info is not None:
                self.step_s.append(info.step_s)
                self.qp_s.append(info.qp_s)
        self.violations += w.apply_joint_command(self._last)
        w.data.xfrc_applied[w.idx.base_body, :3] = 0.0 if base_force_world_n is None else base_force_world_n
        w.step()
        self._seq += 1
        return self._record(state, command)

    def ee_body(self) -> int:
        """MuJoCo body carrying the EE site (where a handle force acts)."""
        return int(self.world.model.site_bodyid[self.world.idx.ee_site])

    def set_ee_force_heading(self, state: RobotState, force_heading_n: np.ndarray) -> None:
        """Apply a force [N] given in the heading frame of ``state`` at the EE body (xfrc_applied)."""
        R, _ = state.T_world_heading()
        body = self.ee_body()
        f_world = R @ np.asarray(force_heading_n, dtype=np.float64)
        # xfrc_applied acts at the body's CoM; add the moment that puts it at the EE site.
        r = self.world.data.site_xpos[self.world.idx.ee_site] - self.world.data.xipos[body]
        self.world.data.xfrc_applied[body, :3] = f_world
        self.world.data.xfrc_applied[body, 3:] = np.cross(r, f_world)

    def _record(self, state: RobotState, command: Command) -> StepRecord:
        q, v = state.q, state.v
        R_wh, _ = state.T_world_heading()
        from scipy.spatial.transform import Rotation

        R_wb = Rotation.from_quat(q[3:7]).as_matrix()
        v_h = R_wh.T @ (R_wb @ v[:3])
        wz = float((R_wb @ v[3:6])[2])
        p_ee, quat_ee = ee_pose_heading_q(q)
        ang = (Rotation.from_quat(quat_ee).inv() * Rotation.from_quat(command.ee_quat_xyzw)).magnitude()
        tilt = float(np.arccos(np.clip(R_wb[2, 2], -1.0, 1.0)))
        if q[2] < FALL_HEIGHT_M or tilt > FALL_TILT_RAD:
            self.fell = True
        return StepRecord(
            t_s=state.stamp_s,
            base_vel_heading=np.array([v_h[0], v_h[1], wz]),
            ee_err_m=float(np.linalg.norm(p_ee - command.ee_pos_m)),
            ee_err_rad=float(ang),
            height_m=float(q[2]),
        )
