"""HingeAnchor (``openheart eval --hinge-anchor``): ArtIEst's alpha carried round the hinge."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.evaluation import run_episode
from planner.articulated import procedural_objects
from planner.hinge_anchor import FINGER, GRIP_COMMAND, HingeAnchor, panel_normal
from planner.observations import PROPRIO_DIM
from planner.policy import DEFAULT_CHECKPOINT, HingeAnchoredPlanner

YAW = 0.4  # the robot's heading: base-frame vectors are world vectors turned by -YAW
HINGE, P0 = torch.tensor([1.0, 0.3, 0.8]), torch.tensor([1.0, -0.1, 0.8])  # world; panel in x = 1, robot at x < 1


def _rz(a: float) -> torch.Tensor:
    c, s = math.cos(a), math.sin(a)
    return torch.tensor([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _groups(ee_w: torch.Tensor, close: bool, finger_m: float) -> dict[str, torch.Tensor]:
    """One env's raw groups: the EE at ``ee_w`` (world), the closed handle centre at P0."""
    to_base = _rz(-YAW)
    gen = torch.Generator().manual_seed(0)
    panel_w = torch.tensor([1.0, -0.15, 0.5]) + torch.rand(20, 3, generator=gen) * torch.tensor([0.02, 0.5, 0.6])
    pro = torch.zeros(1, PROPRIO_DIM)
    pro[0, GRIP_COMMAND], pro[0, FINGER] = (1.0 if close else -1.0), finger_m
    return {
        "raw_proprio": pro,
        "raw_heading": torch.tensor([[math.sin(YAW), math.cos(YAW)]]),
        "raw_ee_to_handle": (to_base @ (P0 - ee_w))[None],
        "raw_safe_panel": (panel_w @ to_base.T).reshape(1, -1),
    }


def _handle(theta: float) -> torch.Tensor:
    """The handle after the door turned by ``theta`` toward the robot (about z through HINGE)."""
    return HINGE + _rz(-theta) @ (P0 - HINGE)


def test_the_panel_normal_points_at_the_robot() -> None:
    g = _groups(P0, False, 0.089)
    n = panel_normal(g["raw_safe_panel"].reshape(1, -1, 3))[0]
    assert torch.allclose(_rz(YAW) @ n, torch.tensor([-1.0, 0.0, 0.0]), atol=1e-2)  # 20 random points


def test_a_held_door_is_followed_and_anything_else_is_passed_through() -> None:
    to_base = _rz(-YAW)
    closed = (to_base @ (HINGE - P0))[None]  # what a closed-object estimate gives
    anchor = HingeAnchor(1)
    steps = [  # (theta, gripper close, finger distance, carried?)
        (0.0, False, 0.089, False),  # reaching
        (0.0, True, 0.03, False),  # closed on the handle: anchored, not yet opening
        (0.03, True, 0.03, False),  # 1.2 cm out of the panel: below OUTWARD_MIN_M
        (0.3, True, 0.03, True),
        (0.6, True, 0.03, True),
        (1.0, True, 0.03, True),
        (1.0, False, 0.089, False),  # let go
    ]
    for theta, close, finger, carried in steps:
        ee = _handle(theta)
        out = anchor(_groups(ee, close, finger), closed)[0]
        truth = to_base @ (HINGE - ee)
        if carried:
            torch.testing.assert_close(out, truth, atol=1e-5, rtol=0.0)
        else:
            assert torch.equal(out, closed[0])
    # Fingers closed on nothing, or a prismatic estimate (a unit vector): never anchored.
    for finger, alpha in ((0.01, closed), (0.03, torch.tensor([[0.0, 0.0, -1.0]]))):
        anchor.reset()
        for theta in (0.0, 0.5):
            assert torch.equal(anchor(_groups(_handle(theta), True, finger), alpha), alpha)


def test_reset_forgets_the_anchor_of_the_envs_named() -> None:
    anchor = HingeAnchor(1)
    closed = (_rz(-YAW) @ (HINGE - P0))[None]
    anchor(_groups(P0, True, 0.03), closed)
    assert bool(anchor.anchored[0])
    anchor.reset(torch.tensor([True]))
    assert not bool(anchor.anchored[0])


def test_the_planner_reports_the_alpha_its_actor_sees(tmp_path: Path, on_send: Callable[..., None]) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    planner = HingeAnchoredPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    seen: list[tuple[np.ndarray, np.ndarray]] = []
    on_send(
        planner,
        lambda _: seen.append(
            (planner.last_actor_in[planner.model.alpha_in_actor].copy(), planner.last_alpha_mix.copy())
        ),
    )
    run_episode(obj, planner, "ideal", seed=0, episode_s=0.1)
    assert len(seen) == 5
    for fed, reported in seen:
        np.testing.assert_allclose(fed, reported, atol=1e-6)


def test_the_eval_cli_refuses_the_anchor_with_the_oracle() -> None:
    from openheart.cli import main

    with pytest.raises(SystemExit, match="choose one"):
        main(["eval", "--hinge-anchor", "--oracle-alpha", "--objects", "1", "--episodes", "1"])


def test_a_dagger_student_with_the_anchor_records_the_carried_alpha(
    tmp_path: Path, on_send: Callable[..., None]
) -> None:
    """``planner.imitation --hinge-anchor``: while the teacher pulls a door open, the student's
    samples hold the anchored alpha, which leaves ArtIEst's own once the part moves."""
    from planner.articulated import REVOLUTE
    from planner.imitation import DaggerPlanner

    obj = next(o for o in procedural_objects("train", tmp_path) if o.joint_type == REVOLUTE)
    p = DaggerPlanner(HingeAnchoredPlanner.from_checkpoint(DEFAULT_CHECKPOINT), beta=1.0, teacher="feedback")
    own: list[np.ndarray] = []
    on_send(p.student, lambda _: own.append(p.student.last_alpha_artiest.copy()))
    res = run_episode(obj, p, "ideal", seed=0, episode_s=8.0)
    x = np.stack(p.inputs)[:, p.student.model.alpha_in_actor]
    moved = np.linalg.norm(x - np.stack(own), axis=1) > 1e-6
    assert res.open_fraction > 0.1, "the teacher should open the door"
    assert moved.any() and not moved[:50].any()  # carried only once the grasp holds and the door opens


def test_the_line_mode_ignores_fingers_sliding_along_the_hinge_axis() -> None:
    """The door turns about z through HINGE; the EE slides 5 cm up the (vertical) bar as it does.
    The point anchor's alpha tilts by the slide; the line anchor's stays the perpendicular to
    the axis, the true one."""
    to_base = _rz(-YAW)
    closed = (to_base @ (HINGE - P0))[None]
    point, line = HingeAnchor(1), HingeAnchor(1, mode="line")
    for a in (point, line):
        a(_groups(P0, True, 0.03), closed)
    slide = torch.tensor([0.0, 0.0, 0.05])
    ee = _handle(0.5) + slide
    truth = to_base @ (HINGE + slide - ee)  # the perpendicular from the EE to the axis
    # (the axis is alpha x the normal of 20 random panel points, so it is off by a few mrad)
    torch.testing.assert_close(line(_groups(ee, True, 0.03), closed)[0], truth, atol=2e-3, rtol=0.0)
    tilted = point(_groups(ee, True, 0.03), closed)[0]
    assert float(torch.nn.functional.cosine_similarity(tilted, truth, dim=0)) < 0.995
    with pytest.raises(ValueError, match="mode"):
        HingeAnchor(1, mode="plane")


def test_the_settled_grasp_test_anchors_grips_thinner_than_the_gap_test_sees() -> None:
    """A 16 mm U-handle: the fingers stop 16 mm apart, under HOLD_FINGER_MIN_M, so the gap test
    never anchors; the settled test anchors once the gripper has been closed settle_steps."""
    to_base = _rz(-YAW)
    closed = (to_base @ (HINGE - P0))[None]
    gap, settled = HingeAnchor(1), HingeAnchor(1, mode="line", settle_steps=3)
    outs = {"gap": [], "settled": []}
    for k in range(8):
        theta = 0.0 if k < 4 else 0.1 * k
        for name, a in (("gap", gap), ("settled", settled)):
            outs[name].append(a(_groups(_handle(theta), True, 0.016), closed)[0])
    assert all(torch.equal(o, closed[0]) for o in outs["gap"])
    assert not bool(gap.anchored[0]) and bool(settled.anchored[0])
    ee = _handle(0.7)
    torch.testing.assert_close(outs["settled"][-1], to_base @ (HINGE - ee), atol=2e-3, rtol=0.0)
    with pytest.raises(ValueError, match="settle_steps"):
        HingeAnchor(1, settle_steps=-1)


def test_the_eval_cli_knows_the_anchor_modes_and_wants_the_anchor_for_them() -> None:
    from openheart.cli import main
    from planner.hinge_anchor import ANCHOR_MODES

    with pytest.raises(SystemExit, match="need --hinge-anchor"):
        main(["eval", "--hinge-anchor-mode", "line", "--objects", "1", "--episodes", "1"])
    for mode in ANCHOR_MODES:  # the CLI's choices are the module's modes
        with pytest.raises(SystemExit, match="need --hinge-anchor"):
            main(["eval", "--hinge-anchor-mode", mode, "--hinge-anchor-settle-steps", "3", "--objects", "1"])
