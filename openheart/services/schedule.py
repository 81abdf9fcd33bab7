"""Who runs when, in physics steps: the one schedule every clock and every runner follows.

Physics step ``k`` (sim time ``k * physics_dt_s``) is the unit. Within one control period
starting at step ``k`` the order is fixed::

    perception(k)      if k % perception_steps == 0   (odometry refresh, 10 Hz)
    state(k)           every control period           (seq = k)
    command(k)         if k % planner_steps == 0      (planner answers state k, 50 Hz)
    joint_command(k)   every control period           (controller answers state k)
    physics k .. k + control_steps - 1 under joint_command(k)

Lockstep over a network and the in-process runner execute exactly this order, so they
produce the same bits.
"""

from __future__ import annotations

from dataclasses import dataclass

from openheart.errors import ConfigError

#: The planner's period [s] (50 Hz) and the odometry refresh of the perception [s] (10 Hz).
PLANNER_DT_S = 0.02
PERCEPTION_DT_S = 0.1


def _steps(period_s: float, dt_s: float, what: str) -> int:
    ratio = period_s / dt_s
    n = round(ratio)
    if n < 1 or abs(ratio - n) > 1e-6:
        raise ConfigError(f"{what} period {period_s} s is not a whole multiple of the physics step {dt_s} s")
    return n


@dataclass(frozen=True)
class Schedule:
    """Attributes:
    physics_dt_s: physics step [s].
    control_steps: physics steps per controller period.
    planner_steps: physics steps per planner period (0: no planner).
    perception_steps: physics steps per odometry refresh.
    """

    physics_dt_s: float
    control_steps: int
    planner_steps: int
    perception_steps: int

    @classmethod
    def of(
        cls,
        physics_dt_s: float,
        control_dt_s: float,
        planner_dt_s: float | None = PLANNER_DT_S,
        perception_dt_s: float = PERCEPTION_DT_S,
    ) -> Schedule:
        """Validate that every period is a whole multiple of the one below it."""
        control = _steps(control_dt_s, physics_dt_s, "control")
        planner = 0 if planner_dt_s is None else _steps(planner_dt_s, physics_dt_s, "planner")
        perception = _steps(perception_dt_s, physics_dt_s, "perception")
        for n, what in ((planner, "planner"), (perception, "perception")):
            if n and n % control:
                raise ConfigError(
                    f"{what} period ({n} steps) is not a whole multiple of the control period ({control})"
                )
        return cls(physics_dt_s, control, planner, perception)

    def is_planner_tick(self, k: int) -> bool:
        return self.planner_steps > 0 and k % self.planner_steps == 0

    def is_perception_tick(self, k: int) -> bool:
        return k % self.perception_steps == 0

    def steps_for(self, seconds: float) -> int:
        """Physics steps of an episode of ``seconds``, rounded up to whole control periods."""
        n = round(seconds / self.physics_dt_s)
        return -(-n // self.control_steps) * self.control_steps

    @property
    def control_dt_s(self) -> float:
        return self.control_steps * self.physics_dt_s
