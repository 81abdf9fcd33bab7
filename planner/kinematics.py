"""The planner's own arm kinematics: EE forward kinematics and the joint targets a command implies.

The planner observes "joint position targets"; across the command interface it
cannot see the low level's, so it computes the arm angles that realise its
previous EE command (damped least squares from the current angles) itself.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from robots import spec


class PlannerArmKinematics:
    """EE pose and IK of the ViperX arm in the base frame (Pinocchio, legs and fingers locked)."""

    def __init__(self, damping: float = 1e-3, w_rot: float = 0.3) -> None:
        import pinocchio as pin

        from robots.loaders import arm_model

        self._pin = pin
        self.model = arm_model()
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(spec.EE_FRAME)
        self.lower = self.model.lowerPositionLimit.copy()
        self.upper = self.model.upperPositionLimit.copy()
        self.damping = damping
        self.w = np.array([1.0, 1.0, 1.0, w_rot, w_rot, w_rot])

    def fk(self, q_arm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(p (3,) [m], R (3, 3)) of the EE in the base frame."""
        self._pin.framesForwardKinematics(self.model, self.data, q_arm)
        m = self.data.oMf[self.frame]
        return m.translation.copy(), m.rotation.copy()

    def targets(self, q_arm: np.ndarray, p: np.ndarray, r: np.ndarray, iters: int = 1) -> np.ndarray:
        """Arm angles (6,) toward EE pose (p, r), from ``q_arm``, ``iters`` DLS steps."""
        pin = self._pin
        q = np.array(q_arm, dtype=float)
        for _ in range(iters):
            pin.framesForwardKinematics(self.model, self.data, q)
            err = pin.log6(self.data.oMf[self.frame].actInv(pin.SE3(r, p))).vector
            jac = pin.computeFrameJacobian(self.model, self.data, q, self.frame, pin.ReferenceFrame.LOCAL)
            jw = jac * self.w[:, None]
            dq = jw.T @ np.linalg.solve(jw @ jw.T + self.damping * np.eye(6), err * self.w)
            q = np.clip(q + np.clip(dq, -0.5, 0.5), self.lower, self.upper)
        return q


@lru_cache(maxsize=1)
def arm_kinematics() -> PlannerArmKinematics:
    return PlannerArmKinematics()
