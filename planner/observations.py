"""The planner's observation: proprioception, its history, SAFE features, and the flat layout.

Proprioception (one step, :data:`PROPRIO_DIM`):
arm + finger joint positions (8), arm joint position targets (6), previous action (10),
base linear velocity (3) and angular velocity (3) in the base frame, EE pose in the
heading frame (position 3 + first two rotation columns 6), projected gravity (3),
finger distance (1).

The leg joints are left out: the idealised training tracker has no legs, and the
planner commands the EE and base, not the legs (the low level owns them).

The environment hands the learner one flat float vector per step; :class:`ObsLayout`
names its slices. Groups: ``proprio``, ``history`` (25 x proprio, oldest first),
``safe_handle``, ``safe_panel``, ``orientation`` (projected gravity 3 + heading sin/cos 2),
``ee_to_handle`` (3, base frame), ``heading`` (sin, cos), and the privileged groups used
only by the critic and the losses: ``alpha_gt`` (3, base frame), ``opening_mask`` (1),
``contact`` (1), ``privileged`` (critic extras).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.contracts import DEFAULT_EE_POS_M, Command, RobotState
from openheart.rotations import quat_to_matrix, rotvec_to_quat
from robots import spec

ACTION_DIM = 10
HISTORY_LEN = 25
ARM_Q_IN_JOINTS = np.array([spec.JOINT_NAMES.index(n) for n in (*spec.ARM_JOINT_NAMES, *spec.GRIPPER_JOINT_NAMES)])
PROPRIO_DIM = 8 + 6 + ACTION_DIM + 3 + 3 + 9 + 3 + 1
PRIVILEGED_DIM = 3 + 3 + 1 + 1 + 1
#: The proprioception's channel groups, in order (:func:`proprioception`).
PROPRIO_GROUPS: dict[str, slice] = {
    "arm_q": slice(0, 8),
    "arm_targets": slice(8, 14),
    "prev_action": slice(14, 24),
    "base_lin_vel": slice(24, 27),
    "base_ang_vel": slice(27, 30),
    "ee_pos": slice(30, 33),
    "ee_rot": slice(33, 39),
    "gravity": slice(39, 42),
    "finger": slice(42, 43),
}

#: Action -> command scales: EE position [m], EE rotation vector [rad], base velocity.
EE_POS_SCALE_M = np.array([0.35, 0.35, 0.35])
EE_ROT_SCALE_RAD = np.array([1.6, 0.8, 0.8])
BASE_VEL_SCALE = np.array([0.8, 0.5, 1.0])


def action_to_command(action: np.ndarray, seq: int = 0, stamp_s: float = 0.0) -> Command:
    """Map a policy action (10,) (clipped to [-1, 1]) to a :class:`Command` in the heading frame."""
    a = np.clip(action, -1.0, 1.0)
    return Command(
        ee_pos_m=np.asarray(DEFAULT_EE_POS_M) + a[0:3] * EE_POS_SCALE_M,
        ee_quat_xyzw=rotvec_to_quat(a[3:6] * EE_ROT_SCALE_RAD),
        base_vel=a[6:9] * BASE_VEL_SCALE,
        gripper_close=bool(a[9] > 0.0),
        seq=seq,
        stamp_s=stamp_s,
    )


def command_to_action(cmd: Command) -> tuple[np.ndarray, bool]:
    """The action (10,) that :func:`action_to_command` maps to ``cmd``, clipped to [-1, 1], and
    whether the clip changed it (the command lies outside the action's range)."""
    rotvec = Rotation.from_quat(np.asarray(cmd.ee_quat_xyzw, dtype=float)).as_rotvec()
    a = np.concatenate(
        [
            (np.asarray(cmd.ee_pos_m, dtype=float) - np.asarray(DEFAULT_EE_POS_M)) / EE_POS_SCALE_M,
            rotvec / EE_ROT_SCALE_RAD,
            np.asarray(cmd.base_vel, dtype=float) / BASE_VEL_SCALE,
            [1.0 if cmd.gripper_close else -1.0],
        ]
    )
    clipped = np.clip(a, -1.0, 1.0)
    return clipped, bool(np.any(np.abs(a) > 1.0 + 1e-9))


def command_vector(action: np.ndarray) -> np.ndarray:
    """(10,) c_t in physical units for the rate terms: EE pos [m], rotvec [rad], base vel, gripper."""
    a = np.clip(action, -1.0, 1.0)
    return np.concatenate(
        [
            np.asarray(DEFAULT_EE_POS_M) + a[0:3] * EE_POS_SCALE_M,
            a[3:6] * EE_ROT_SCALE_RAD,
            a[6:9] * BASE_VEL_SCALE,
            [1.0 if a[9] > 0.0 else 0.0],
        ]
    )


def proprioception(
    state: RobotState,
    arm_targets: np.ndarray,
    prev_action: np.ndarray,
    ee_pos_heading: np.ndarray,
    ee_rot_heading: np.ndarray,
) -> np.ndarray:
    """(PROPRIO_DIM,) one step of proprioception (see the module doc)."""
    gravity_base = -quat_to_matrix(state.base_quat_xyzw)[2, :]
    return np.concatenate(
        [
            state.joint_pos[ARM_Q_IN_JOINTS],
            arm_targets,
            prev_action,
            state.v[0:3],
            state.v[3:6],
            ee_pos_heading,
            ee_rot_heading[:, 0],
            ee_rot_heading[:, 1],
            gravity_base,
            [spec.finger_gap_m(state.joint_pos)],
        ]
    )


@dataclass(frozen=True)
class ObsLayout:
    """Named slices of the flat observation vector."""

    safe_dim: int

    def sizes(self) -> dict[str, int]:
        return {
            "proprio": PROPRIO_DIM,
            "history": HISTORY_LEN * PROPRIO_DIM,
            "safe_handle": self.safe_dim,
            "safe_panel": self.safe_dim,
            "orientation": 5,
            "ee_to_handle": 3,
            "heading": 2,
            "alpha_gt": 3,
            "opening_mask": 1,
            "contact": 1,
            "privileged": PRIVILEGED_DIM,
        }

    def slices(self) -> dict[str, slice]:
        out, i = {}, 0
        for k, n in self.sizes().items():
            out[k] = slice(i, i + n)
            i += n
        return out

    @property
    def dim(self) -> int:
        return sum(self.sizes().values())

    def pack(self, parts: dict[str, np.ndarray]) -> np.ndarray:
        sizes = self.sizes()
        out = np.empty(self.dim, dtype=np.float32)
        for k, sl in self.slices().items():
            v = np.asarray(parts[k], dtype=np.float32).reshape(-1)
            if v.shape[0] != sizes[k]:
                raise ValueError(f"observation group {k}: expected {sizes[k]} values, got {v.shape[0]}")
            out[sl] = v
        return out


class History:
    """Ring buffer of the last ``HISTORY_LEN`` proprioception vectors (oldest first on read)."""

    def __init__(self, dim: int = PROPRIO_DIM, length: int = HISTORY_LEN) -> None:
        self.buf = np.zeros((length, dim), dtype=np.float32)
        self.i = 0

    def reset(self, first: np.ndarray) -> None:
        self.buf[:] = first
        self.i = 0

    def push(self, x: np.ndarray) -> None:
        self.buf[self.i] = x
        self.i = (self.i + 1) % len(self.buf)

    def read(self) -> np.ndarray:
        return np.concatenate([self.buf[self.i :], self.buf[: self.i]], axis=0)
