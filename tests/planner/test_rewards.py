"""One test per reward term, with values worked out by hand."""

from __future__ import annotations

import math

import numpy as np

from planner import rewards as R


def _inputs(**kw: object) -> R.RewardInputs:
    base: dict[str, object] = dict(
        xi_norm=0.0,
        p_ee=np.zeros(3),
        p_handle=np.zeros(3),
        ee_dorsal_axis=np.array([0.0, 0.0, 1.0]),
        handle_long_axis=np.array([0.0, 0.0, 1.0]),
        grasp=False,
        command=np.zeros(10),
        prev_command=np.zeros(10),
        prev2_command=np.zeros(10),
        non_gripper_collision=False,
        shaping=1.0,
    )
    base.update(kw)
    return R.RewardInputs(**base)  # type: ignore[arg-type]


def test_weights_are_table_iii() -> None:
    w = {k: t.weight for k, t in R.reward_table().items()}
    assert w == {
        "opening": 6.5,
        "ee_approach": 1.9,
        "ee_alignment": 0.75,
        "grasping": 1.0,
        "command_rate": -0.1,
        "ee_command_rate": -0.1,
        "command_smoothness": -0.1,
        "collision": -1.0,
    }


def test_opening() -> None:
    assert R.opening(_inputs(xi_norm=0.4)) == 0.4


def test_ee_approach() -> None:
    # d = (0.3, 0.4, 0) -> |d|^2 = 0.25 -> exp(-1)
    x = _inputs(p_ee=np.array([0.3, 0.4, 0.0]), xi_norm=0.1)
    assert math.isclose(R.ee_approach(x), math.exp(-1.0))
    # Once the object opens past 0.2 the term is saturated at 1.
    assert R.ee_approach(_inputs(p_ee=np.array([5.0, 0, 0]), xi_norm=0.2)) == 1.0


def test_ee_alignment() -> None:
    # 60 degrees between the axes: cos^2 = 0.25
    a = np.array([0.0, math.sin(math.pi / 3), math.cos(math.pi / 3)])
    assert math.isclose(R.ee_alignment(_inputs(ee_dorsal_axis=a)), 0.25)


def test_grasping() -> None:
    assert R.grasping(_inputs(grasp=True)) == 1.0
    assert R.grasping(_inputs(grasp=False)) == 0.0


def test_command_rate() -> None:
    c = np.zeros(10)
    c[0], c[9] = 0.1, 1.0  # |dc|^2 = 0.01 + 1 = 1.01
    assert math.isclose(R.command_rate(_inputs(command=c, shaping=0.5)), 60 * 0.5 * 1.01)


def test_ee_command_rate() -> None:
    c = np.zeros(10)
    c[0], c[3], c[9] = 0.1, 0.2, 1.0  # EE part only: 0.01 + 0.04 = 0.05
    assert math.isclose(R.ee_command_rate(_inputs(command=c)), 30 * 0.05)


def test_command_smoothness() -> None:
    c, p, pp = np.zeros(10), np.zeros(10), np.zeros(10)
    c[1], p[1], pp[1] = 0.3, 0.1, 0.0  # 0.3 - 0.2 + 0 = 0.1 -> 0.01
    assert math.isclose(R.command_smoothness(_inputs(command=c, prev_command=p, prev2_command=pp)), 30 * 0.01)


def test_collision() -> None:
    assert R.collision(_inputs(non_gripper_collision=True)) == 1.0


def test_manager_applies_weight_and_dt() -> None:
    total, terms = R.compute_rewards(_inputs(xi_norm=0.5, grasp=True), R.reward_table(), 0.02)
    assert math.isclose(terms["opening"], 6.5 * 0.5 * 0.02)
    assert math.isclose(terms["grasping"], 1.0 * 0.02)
    # approach saturates (xi >= 0.2): 1.9; alignment cos^2 = 1: 0.75
    assert math.isclose(total, (6.5 * 0.5 + 1.9 + 0.75 + 1.0) * 0.02)


def test_shaping_grows_with_success() -> None:
    assert R.shaping_coefficient(0.0) == 0.0
    assert R.shaping_coefficient(0.6) == 0.6
    assert R.shaping_coefficient(1.5) == 1.0
