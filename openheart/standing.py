"""A plain joint PD around the nominal stance: the simplest low level, used for
smoke tests and the foundation demo (the whole-body QP lives in ``controllers``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from openheart.world import ACTUATED_IN_JOINTS, World
from robots import spec


@dataclass(frozen=True)
class JointPD:
    """Per-actuator gains, in ``spec.ACTUATOR_NAMES`` order.

    Attributes:
        kp: stiffness [N m/rad] (fingers: [N/m]).
        kd: damping [N m s/rad] (fingers: [N s/m]).
    """

    kp: np.ndarray
    kd: np.ndarray

    @classmethod
    def default(cls) -> JointPD:
        kp_by_group = {spec.JointGroup.LEG: 120.0, spec.JointGroup.ARM: 40.0, spec.JointGroup.GRIPPER: 300.0}
        kp = np.array([kp_by_group[j.group] for j in spec.ACTUATED_JOINTS])
        return cls(kp=kp, kd=0.04 * kp)

    def torques(self, world: World, q_target_by_actuator: np.ndarray) -> np.ndarray:
        q = world.data.qpos[world.idx.joint_qpos]
        v = world.data.qvel[world.idx.joint_dof]
        act = ACTUATED_IN_JOINTS
        return self.kp * (q_target_by_actuator - q[act]) - self.kd * v[act]


def standing_targets() -> np.ndarray:
    """Nominal stance joint targets in ``spec.ACTUATOR_NAMES`` order."""
    pose = spec.standing_pose()
    return np.array([pose.joints_rad[n] for n in spec.ACTUATOR_NAMES])
