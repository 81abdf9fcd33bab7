"""Builds the planner's observation from what crosses the interface (state, perception, own actions).

One class for training and deployment, so the features are computed the same
way in both: the environment adds the privileged groups; the deployed planner
leaves them zero.
"""

from __future__ import annotations

import numpy as np

from openheart.contracts import RobotState
from openheart.rotations import quat_to_matrix, rot_z, yaw_of_quat
from planner.kinematics import arm_kinematics
from planner.observations import (
    ACTION_DIM,
    ARM_Q_IN_JOINTS,
    PRIVILEGED_DIM,
    History,
    ObsLayout,
    action_to_command,
    proprioception,
)
from planner.safe import SafeConfig, SafeFeatures


class FeatureBuilder:
    """Stateful per-episode feature pipeline (SAFE points, history, previous action, joint targets)."""

    def __init__(self, safe: SafeConfig) -> None:
        self.safe = SafeFeatures(safe)
        self.layout = ObsLayout(safe_dim=safe.dim)
        self.history = History()
        self.kin = arm_kinematics()
        self.prev_action = np.zeros(ACTION_DIM)
        self.arm_targets = np.zeros(6)
        self._fresh = True
        self._p_ee_base = np.zeros(3)

    def reset(
        self, state: RobotState, handle_corners: np.ndarray, panel_corners: np.ndarray, rng: np.random.Generator
    ) -> None:
        self.safe.reset(handle_corners, panel_corners, rng)
        self.prev_action = np.zeros(ACTION_DIM)
        self.arm_targets = state.joint_pos[ARM_Q_IN_JOINTS[:6]].copy()
        self._fresh = True

    def ee_pose_heading(self, state: RobotState) -> tuple[np.ndarray, np.ndarray]:
        """EE (p (3,), R (3, 3)) in the heading frame, from the arm angles and the base attitude."""
        p_b, r_b = self.kin.fk(state.joint_pos[ARM_Q_IN_JOINTS[:6]])
        r_wb = quat_to_matrix(state.base_quat_xyzw)
        r_hw = rot_z(yaw_of_quat(state.base_quat_xyzw)).T
        r = r_hw @ r_wb
        self._p_ee_base = p_b
        return r @ p_b, r @ r_b

    def record_action(self, action: np.ndarray, state: RobotState) -> None:
        """Remember the action sent and the arm angles its EE command implies."""
        self.prev_action = np.clip(np.asarray(action, dtype=float), -1.0, 1.0)
        cmd = action_to_command(self.prev_action)
        r = quat_to_matrix(cmd.ee_quat_xyzw)
        # Heading-frame command -> base frame (differs only by the trunk's roll/pitch).
        r_wb = quat_to_matrix(state.base_quat_xyzw)
        r_bh = r_wb.T @ rot_z(yaw_of_quat(state.base_quat_xyzw))
        self.arm_targets = self.kin.targets(state.joint_pos[ARM_Q_IN_JOINTS[:6]], r_bh @ cmd.ee_pos_m, r_bh @ r)

    def observe(
        self,
        state: RobotState,
        odom_pos: np.ndarray,
        odom_quat_xyzw: np.ndarray,
        privileged: dict[str, np.ndarray] | None = None,
    ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """(flat observation (layout.dim,), its groups) for this step."""
        self.safe.update(state.stamp_s, odom_pos, odom_quat_xyzw)
        p_ee, r_ee = self.ee_pose_heading(state)
        pro = proprioception(state, self.arm_targets, self.prev_action, p_ee, r_ee).astype(np.float32)
        if self._fresh:
            self.history.reset(pro)
            self._fresh = False
        else:
            self.history.push(pro)
        grav = -quat_to_matrix(state.base_quat_xyzw)[2, :]
        yaw = yaw_of_quat(state.base_quat_xyzw)
        heading = np.array([np.sin(yaw), np.cos(yaw)])
        p_ee_base = self._p_ee_base
        parts = {
            "proprio": pro,
            "history": self.history.read(),
            "safe_handle": self.safe.handle_base,
            "safe_panel": self.safe.panel_base,
            "orientation": np.concatenate([grav, heading]),
            "ee_to_handle": self.safe.handle_center_base() - p_ee_base,
            "heading": heading,
            "alpha_gt": np.zeros(3),
            "opening_mask": np.zeros(1),
            "contact": np.zeros(1),
            "privileged": np.zeros(PRIVILEGED_DIM),
        }
        if privileged:
            parts.update(privileged)
        return self.layout.pack(parts), parts
