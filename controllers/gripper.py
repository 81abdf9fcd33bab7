"""Force-limited gripper: open/close on a boolean.

One motor drives ``left_finger`` (prismatic, 0.021 m closed – 0.057 m open);
the right finger follows through the simulator's equality constraint. Closing
pushes with a constant squeeze force, so the grip on a handle is force-limited
rather than position-controlled; opening is a PD to the open stop with the
same force cap.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from robots import spec

_FINGER = next(j for j in spec.GRIPPER_JOINTS if j.name == "left_finger")


@dataclass(frozen=True)
class GripperConfig:
    """Gripper force law.

    Attributes:
        squeeze_n: closing force while ``gripper_close`` [N] (held, also on a handle).
        kp_n_per_m: opening stiffness [N/m].
        kd_n_s_per_m: opening damping [N s/m] (on top of the compensated joint damping).
        open_m: open finger position [m].
        close_speed_mps: closing speed limit [m/s]; kv_n_s_per_m: gain of the closing velocity loop [N s/m].
        closed_m: closed stop [m]; fade_m: over this distance above it the squeeze fades to 50 % [m].
        max_force_n: motor force cap [N].
    """

    squeeze_n: float = 20.0
    kp_n_per_m: float = 1500.0
    kd_n_s_per_m: float = 20.0
    open_m: float = 0.057
    closed_m: float = 0.021
    fade_m: float = 0.004
    close_speed_mps: float = 0.08
    kv_n_s_per_m: float = 400.0
    max_force_n: float = _FINGER.effort_limit


def gripper_force(close: bool, q_m: float, qd_mps: float, config: GripperConfig) -> float:
    """Left-finger motor force [N]: negative closes.

    Args:
        close: the command's ``gripper_close``.
        q_m: left finger position [m]; qd_mps: its velocity [m/s].
        config: force law.
    """
    if close:
        # Fade the squeeze near the closed stop: the fingers then rest on the stop with
        # half the force instead of fighting the joint limit (and the finger coupling).
        fade = min(1.0, max(0.5, (q_m - config.closed_m) / config.fade_m))
        # A force-limited velocity loop: the fingers close at no more than close_speed_mps (a
        # fast finger hitting a handle penetrates it and is thrown off), and squeeze with up to
        # squeeze_n once blocked.
        f = config.kv_n_s_per_m * (-config.close_speed_mps - qd_mps)
        f = min(max(f, -config.squeeze_n * fade), config.squeeze_n)
    else:
        f = config.kp_n_per_m * (config.open_m - q_m) - config.kd_n_s_per_m * qd_mps
    return float(np.clip(f, -config.max_force_n, config.max_force_n))
