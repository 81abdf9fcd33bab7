"""The planner's reward: the paper's Table III as a table of named, weighted terms.

Each term is a pure function of a :class:`RewardInputs` snapshot; the manager
(:func:`compute_rewards`) multiplies each by its weight and the control period,
and returns the per-term values for logging. ``lambda_t`` (the shaping
coefficient) grows with the average success rate (:func:`shaping_coefficient`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: Below this normalised opening the EE approach term is active (Table III).
APPROACH_XI_THRESHOLD = 0.2


@dataclass(frozen=True)
class RewardInputs:
    """One step's quantities the terms read (world frame unless stated).

    Attributes:
        xi_norm: normalised opening in [0, 1].
        p_ee, p_handle: (3,) EE and current handle-centre positions [m].
        ee_dorsal_axis: (3,) unit dorsal-palmar (z) axis of the EE.
        handle_long_axis: (3,) unit direction of the handle's longer side.
        grasp: the gripper holds the handle.
        command, prev_command, prev2_command: (10,) c_t, c_{t-1}, c_{t-2}:
            EE position [m], EE rotation vector [rad], base velocity, gripper (0/1).
        non_gripper_collision: a robot part other than the gripper touches something.
        shaping: lambda_t in [0, 1].
    """

    xi_norm: float
    p_ee: np.ndarray
    p_handle: np.ndarray
    ee_dorsal_axis: np.ndarray
    handle_long_axis: np.ndarray
    grasp: bool
    command: np.ndarray
    prev_command: np.ndarray
    prev2_command: np.ndarray
    non_gripper_collision: bool
    shaping: float


EE_SLICE = slice(0, 6)  # EE part of the command vector: position + rotation vector


def opening(x: RewardInputs) -> float:
    return float(x.xi_norm)


def ee_approach(x: RewardInputs) -> float:
    if x.xi_norm >= APPROACH_XI_THRESHOLD:
        return 1.0
    d = x.p_ee - x.p_handle
    return float(np.exp(-4.0 * float(d @ d)))


def ee_alignment(x: RewardInputs) -> float:
    c = float(x.ee_dorsal_axis @ x.handle_long_axis)
    return c * c


def grasping(x: RewardInputs) -> float:
    return 1.0 if x.grasp else 0.0


def command_rate(x: RewardInputs) -> float:
    d = x.command - x.prev_command
    return 60.0 * x.shaping * float(d @ d)


def ee_command_rate(x: RewardInputs) -> float:
    d = x.command[EE_SLICE] - x.prev_command[EE_SLICE]
    return 30.0 * x.shaping * float(d @ d)


def command_smoothness(x: RewardInputs) -> float:
    d = x.command - 2.0 * x.prev_command + x.prev2_command
    return 30.0 * x.shaping * float(d @ d)


def collision(x: RewardInputs) -> float:
    return 1.0 if x.non_gripper_collision else 0.0


@dataclass(frozen=True)
class RewardTerm:
    func: Callable[[RewardInputs], float]
    weight: float


def reward_table() -> dict[str, RewardTerm]:
    """Table III of the paper: name -> (term, weight). A fresh dict each call."""
    return {
        "opening": RewardTerm(opening, 6.5),
        "ee_approach": RewardTerm(ee_approach, 1.9),
        "ee_alignment": RewardTerm(ee_alignment, 0.75),
        "grasping": RewardTerm(grasping, 1.0),
        "command_rate": RewardTerm(command_rate, -0.1),
        "ee_command_rate": RewardTerm(ee_command_rate, -0.1),
        "command_smoothness": RewardTerm(command_smoothness, -0.1),
        "collision": RewardTerm(collision, -1.0),
    }


def compute_rewards(x: RewardInputs, table: dict[str, RewardTerm], dt_s: float) -> tuple[float, dict[str, float]]:
    """(total, per-term weighted values): ``sum_i w_i f_i(x) dt``."""
    terms = {name: t.weight * t.func(x) * dt_s for name, t in table.items()}
    return float(sum(terms.values())), terms


def shaping_coefficient(success_rate: float, floor: float = 0.0) -> float:
    """lambda_t: the average success rate, clipped to [floor, 1]."""
    return float(np.clip(success_rate, floor, 1.0))
