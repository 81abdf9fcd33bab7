"""The types every part of the system shares.

The planner knows only :class:`Command` (what it sends) and
:class:`RobotState` / :class:`ObjectPerception` (what it receives). A low level
is anything implementing :class:`LowLevelController`; the simulator (or a
hardware bridge) consumes :class:`JointCommand`.

Frames:

* ``world``: MuJoCo's world frame, z up.
* ``heading`` (the command frame): origin at the base position, z up
  (gravity-aligned), x along the base's heading (yaw only). The EE target and the
  base velocity of a command are expressed in it, so a target stays still while
  the trunk pitches and rolls.
* ``base``: the Go2 trunk frame.

Quaternions are ``xyzw`` (SciPy / Pinocchio order) everywhere in this module.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.errors import MessageError
from robots import spec

N_JOINTS = len(spec.JOINT_NAMES)  # 20: 12 leg + 6 arm + 2 fingers
N_ACTUATORS = len(spec.ACTUATOR_NAMES)  # 19: the right finger follows the left


def _arr(x: object, shape: tuple[int, ...]) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.shape != shape:
        raise MessageError(f"expected shape {shape}, got {a.shape}")
    return a


@dataclass(frozen=True)
class Command:
    """The planner's command ``c_t`` (sent at 50 Hz).

    Attributes:
        ee_pos_m: (3,) EE target position in the heading frame [m].
        ee_quat_xyzw: (4,) EE target orientation in the heading frame.
        base_vel: (3,) base velocity (vx [m/s], vy [m/s], yaw rate [rad/s]) in the heading frame.
        gripper_close: close the gripper.
        seq: sequence number (monotonic per sender).
        stamp_s: sender time [s] (sim time in lockstep).
    """

    ee_pos_m: np.ndarray
    ee_quat_xyzw: np.ndarray
    base_vel: np.ndarray
    gripper_close: bool
    seq: int = 0
    stamp_s: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "ee_pos_m", _arr(self.ee_pos_m, (3,)))
        object.__setattr__(self, "ee_quat_xyzw", _arr(self.ee_quat_xyzw, (4,)))
        object.__setattr__(self, "base_vel", _arr(self.base_vel, (3,)))

    def is_finite(self) -> bool:
        return bool(
            np.all(np.isfinite(self.ee_pos_m))
            and np.all(np.isfinite(self.ee_quat_xyzw))
            and np.all(np.isfinite(self.base_vel))
            and np.isfinite(self.stamp_s)
        )

    def as_vector(self) -> np.ndarray:
        """(11,) = ee_pos(3), ee_quat(4), base_vel(3), gripper(1): the planner's action space."""
        return np.concatenate([self.ee_pos_m, self.ee_quat_xyzw, self.base_vel, [float(self.gripper_close)]])

    @staticmethod
    def default() -> Command:
        """Stand still with the EE at the nominal pose, gripper open."""
        return Command(
            ee_pos_m=np.array(DEFAULT_EE_POS_M),
            ee_quat_xyzw=np.array([0.0, 0.0, 0.0, 1.0]),
            base_vel=np.zeros(3),
            gripper_close=False,
        )


#: Nominal EE position in the heading frame [m] (in front of and above the trunk).
DEFAULT_EE_POS_M = (0.45, 0.0, 0.25)


@dataclass(frozen=True)
class RobotState:
    """What the robot reports (from the simulator or a hardware bridge).

    Attributes:
        stamp_s: time [s].
        q: (27,) configuration in Pinocchio's convention (base pose from odometry).
        v: (26,) velocity in Pinocchio's convention (base twist in the base frame).
        tau: (19,) measured actuator torques [N m] / [N], ``spec.ACTUATOR_NAMES`` order.
        imu_quat_xyzw: (4,) trunk orientation.
        gyro: (3,) trunk angular velocity in the IMU frame [rad/s].
        acc: (3,) specific force in the IMU frame [m/s^2].
        foot_contact: (4,) contact flags, ``spec.FOOT_FRAMES`` order.
        seq: sequence number.
    """

    stamp_s: float
    q: np.ndarray
    v: np.ndarray
    tau: np.ndarray = field(default_factory=lambda: np.zeros(N_ACTUATORS))
    imu_quat_xyzw: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0, 1.0]))
    gyro: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acc: np.ndarray = field(default_factory=lambda: np.zeros(3))
    foot_contact: np.ndarray = field(default_factory=lambda: np.ones(4, dtype=bool))
    seq: int = 0

    @property
    def base_pos_world(self) -> np.ndarray:
        return self.q[:3]

    @property
    def base_quat_xyzw(self) -> np.ndarray:
        return self.q[3:7]

    @property
    def joint_pos(self) -> np.ndarray:
        """(20,) joint positions, ``spec.JOINT_NAMES`` order."""
        return self.q[7:]

    @property
    def joint_vel(self) -> np.ndarray:
        return self.v[6:]

    def yaw_rad(self) -> float:
        return float(Rotation.from_quat(self.q[3:7]).as_euler("ZYX")[0])

    def T_world_heading(self) -> tuple[np.ndarray, np.ndarray]:
        """(R (3, 3), p (3,)) of the heading frame in the world."""
        yaw = self.yaw_rad()
        c, s = np.cos(yaw), np.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return rot, self.q[:3].copy()


@dataclass(frozen=True)
class JointCommand:
    """What a low level sends to the motors, per actuator (``spec.ACTUATOR_NAMES`` order).

    The motor applies ``tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)``,
    clipped to the motor's limit.

    Attributes:
        tau_ff: (19,) feed-forward torque [N m] / [N].
        q_des, qd_des: (19,) position [rad] / velocity [rad/s] targets.
        kp: (19,) [N m/rad]; kd: (19,) [N m s/rad].
        stamp_s: time of the state it answers [s].
        seq: sequence number (equals the state's in lockstep).
    """

    tau_ff: np.ndarray
    q_des: np.ndarray = field(default_factory=lambda: np.zeros(N_ACTUATORS))
    qd_des: np.ndarray = field(default_factory=lambda: np.zeros(N_ACTUATORS))
    kp: np.ndarray = field(default_factory=lambda: np.zeros(N_ACTUATORS))
    kd: np.ndarray = field(default_factory=lambda: np.zeros(N_ACTUATORS))
    stamp_s: float = 0.0
    seq: int = 0

    def torques(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Motor torques for actuator positions ``q`` and velocities ``qd`` (19,)."""
        return self.tau_ff + self.kp * (self.q_des - q) + self.kd * (self.qd_des - qd)


@dataclass(frozen=True)
class ObjectPerception:
    """What the robot knows of the object: two cuboids captured once, plus odometry.

    Attributes:
        handle_corners_world: (8, 3) handle cuboid corners at episode start [m].
        panel_corners_world: (8, 3) panel (door/drawer front) cuboid corners [m].
        base_pos_world: (3,) base position from odometry [m] (refreshed at 10 Hz).
        base_quat_xyzw: (4,) base orientation from odometry.
        stamp_s: time of the odometry [s].
        seq: sequence number.
    """

    handle_corners_world: np.ndarray
    panel_corners_world: np.ndarray
    base_pos_world: np.ndarray
    base_quat_xyzw: np.ndarray
    stamp_s: float = 0.0
    seq: int = 0


@runtime_checkable
class LowLevelController(Protocol):
    """A low level: tracks a :class:`Command` on the legged robot.

    ``control_dt_s`` is its period; the simulator holds each ``JointCommand``
    for that long. Implementations: ``controllers.wbc.WholeBodyQP`` (default),
    ``controllers.learned`` (a learned policy).
    """

    name: str
    control_dt_s: float

    def reset(self, state: RobotState) -> None: ...

    def step(self, state: RobotState, command: Command) -> JointCommand: ...


@runtime_checkable
class Planner(Protocol):
    """A high level: produces a :class:`Command` every ``control_dt_s`` (0.02 s)."""

    control_dt_s: float

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None: ...

    def act(self, state: RobotState, perception: ObjectPerception) -> Command: ...
