"""Choose a low level by name: the config switch between controllers.

``openheart`` ties the parts together, so it is the one place that knows the
concrete classes; the planner never imports this.
"""

from __future__ import annotations

import numpy as np

from openheart.contracts import Command, JointCommand, LowLevelController, RobotState
from openheart.errors import ConfigError
from openheart.standing import JointPD, standing_targets

LOW_LEVELS = ("qp", "pd", "learned")


class StandingPD:
    """Joint PD to the nominal stance; ignores the command. For smoke tests only."""

    name = "pd"

    def __init__(self, control_dt_s: float = 0.002) -> None:
        self.control_dt_s = control_dt_s
        self._pd = JointPD.default()
        self._target = standing_targets()

    def reset(self, state: RobotState) -> None:
        del state

    def step(self, state: RobotState, command: Command) -> JointCommand:
        del command
        return JointCommand(
            tau_ff=np.zeros_like(self._target),
            q_des=self._target.copy(),
            kp=self._pd.kp.copy(),
            kd=self._pd.kd.copy(),
            stamp_s=state.stamp_s,
            seq=state.seq,
        )


def make_low_level(name: str, **kwargs: object) -> LowLevelController:
    """A fresh low-level controller: ``qp`` (whole-body QP, default), ``pd``, ``learned``."""
    if name == "qp":
        from controllers.wbc import WholeBodyQP

        return WholeBodyQP(**kwargs)  # type: ignore[arg-type]
    if name == "pd":
        return StandingPD(**kwargs)  # type: ignore[arg-type]
    if name == "learned":
        from controllers.learned import LearnedLowLevel

        return LearnedLowLevel(**kwargs)  # type: ignore[arg-type]
    raise ConfigError(f"unknown low level {name!r}; choose one of {', '.join(LOW_LEVELS)}")
