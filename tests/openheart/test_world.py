"""The MuJoCo world: robot on a floor, conventions, rendering."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from openheart.errors import ObjectFileError
from openheart.standing import JointPD, standing_targets
from openheart.world import World
from robots.checks import random_configuration
from robots.loaders import pinocchio_model, standing_configuration


def test_pinocchio_state_round_trips_through_mujoco() -> None:
    world = World()
    model = pinocchio_model()
    rng = np.random.default_rng(0)
    q = random_configuration(model, rng)
    v = rng.normal(size=model.nv)
    world.set_q_pinocchio(q, v)
    np.testing.assert_allclose(world.q_pinocchio(), q, atol=1e-12)
    np.testing.assert_allclose(world.v_pinocchio(), v, atol=1e-12)


def test_base_velocity_convention_matches_pinocchio() -> None:
    """MuJoCo's world-frame linear velocity equals Pinocchio's body twist rotated."""
    world = World()
    model = pinocchio_model()
    data = model.createData()
    q = random_configuration(model, np.random.default_rng(1))
    v = np.zeros(model.nv)
    v[:6] = [0.3, -0.2, 0.1, 0.4, 0.5, -0.6]
    world.set_q_pinocchio(q, v)
    pin.forwardKinematics(model, data, q, v)
    v_world = pin.getFrameVelocity(model, data, model.getFrameId("base"), pin.LOCAL_WORLD_ALIGNED).linear
    np.testing.assert_allclose(world.data.qvel[:3], v_world, atol=1e-12)


def test_plain_joint_pd_stands_for_5_seconds() -> None:
    world = World()
    q0 = standing_configuration()
    world.set_q_pinocchio(q0)
    pd, target = JointPD.default(), standing_targets()
    heights = []
    for _ in range(int(5.0 / world.dt_s)):
        world.apply_torques(pd.torques(world, target))
        world.step()
        heights.append(world.base_height_m())
    assert np.all(np.abs(np.array(heights[500:]) - q0[2]) < 0.03)
    assert world.foot_contacts().all()


def test_torques_are_clipped_and_counted() -> None:
    world = World()
    over = world.apply_torques(np.full(world.model.nu, 1000.0))
    assert over == world.model.nu
    assert np.all(world.data.ctrl[world.idx.actuator] == world.effort_limit)


def test_missing_object_file_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(ObjectFileError, match=r"missing\.xml"):
        World(object_xml=tmp_path / "missing.xml")


def test_renders_a_png_headless(tmp_path: Path) -> None:
    from openheart.render import Renderer, write_png

    world = World()
    world.set_q_pinocchio(standing_configuration())
    with Renderer(world.model, 160, 120) as r:
        img = r.frame(world.data)
    assert img.shape == (120, 160, 3) and img.std() > 5.0
    assert write_png(tmp_path / "a.png", img).stat().st_size > 1000
