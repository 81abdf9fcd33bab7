"""A grasp is both fingers on the handle: closed fingers pressed on the panel beside it are none.

The idealised tracker (real arm and gripper, MuJoCo contacts) presses the closed gripper on a
drawer's front beside its bar, then closes it on the bar."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import mujoco
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from controllers.ideal import IdealConfig, IdealTracker
from openheart.contracts import Command
from openheart.errors import ObjectFileError
from planner.articulated import (
    Articulated,
    GraspContacts,
    JointIndex,
    handle_geom_mask,
    list_objects,
    procedural_objects,
)
from robots import spec

_CFG = IdealConfig(lag_s=(0.02, 0.02), ee_noise_m=0.0, ee_offset_m=0.0, base_height_m=(0.32, 0.32))
_BASE_X = -0.62


def _drawer() -> Articulated:
    return next(o for o in list_objects("train") if o.name == "train_27_drawer_bar")


def _press(
    obj: Articulated, ee_y: float, ee_x: float, close_after: int, roll_rad: float = 0.0
) -> tuple[IdealTracker, GraspContacts]:
    """Hold the EE at (ee_x, ee_y, handle height) in the world, pointing forward and rolled by
    ``roll_rad``, for 3 s; close the gripper after ``close_after`` control steps."""
    tr = IdealTracker(obj.xml_path, _CFG)
    tr.reset(np.array([_BASE_X, 0.0]), 0.0, np.random.default_rng(0))
    grasp = GraspContacts(tr.model, obj, JointIndex.of(tr.model, obj))
    target = np.array([ee_x - _BASE_X, ee_y, obj.handle_center_world[2] - 0.32])
    quat = Rotation.from_euler("x", roll_rad).as_quat()
    for k in range(150):
        tr.step(Command(target, quat, np.zeros(3), k >= close_after))
    return tr, grasp


def _fingers_on_moving_part(tr: IdealTracker, grasp: GraspContacts) -> tuple[bool, bool]:
    d = tr.data
    left = right = False
    for i in range(d.ncon):
        g1, g2 = int(d.contact[i].geom1), int(d.contact[i].geom2)
        for a, b in ((g1, g2), (g2, g1)):
            left |= bool(grasp.left[a] and grasp.moving[b])
            right |= bool(grasp.right[a] and grasp.moving[b])
    return left, right


def test_closed_fingers_on_the_panel_are_no_grasp() -> None:
    obj = _drawer()
    # Beside the bar (it spans |y| < 0.15), on the drawer front (x ~ -0.016), the fingers one
    # above the other.
    tr, grasp = _press(obj, ee_y=0.2, ee_x=-0.005, close_after=0, roll_rad=np.pi / 2)
    assert _fingers_on_moving_part(tr, grasp) == (True, True)  # both fingers touch the drawer...
    assert grasp(tr.data) == (False, False, True)  # ...but neither holds the handle


def test_fingers_closed_on_the_bar_are_a_grasp() -> None:
    obj = _drawer()
    tr, grasp = _press(obj, ee_y=0.0, ee_x=obj.handle_center_world[0] + 0.01, close_after=75)
    assert grasp(tr.data) == (True, True, True)


def test_classify_needs_the_handle_geoms() -> None:
    obj = _drawer()
    tr = IdealTracker(obj.xml_path, _CFG)
    m = tr.model
    grasp = GraspContacts(m, obj, JointIndex.of(m, obj))

    def geom(name: str) -> int:
        return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)

    def finger(body: str) -> int:
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body)
        return int(np.flatnonzero(m.geom_bodyid == b)[0])

    left, right = finger(spec.LEFT_FINGER_BODY), finger(spec.RIGHT_FINGER_BODY)
    bar, post, panel, carcass = geom("handle_bar"), geom("handle_post_0"), geom("obj_panel"), geom("obj_carcass_top")
    assert grasp.classify([(left, bar), (post, right)]) == (True, True, True)
    assert grasp.classify([(left, panel), (right, panel)]) == (False, False, True)
    assert grasp.classify([(left, bar), (right, panel)]) == (True, False, True)
    assert grasp.classify([(left, carcass), (right, carcass)]) == (False, False, False)
    assert grasp.classify([]) == (False, False, False)


def test_handle_geoms_of_catalogue_and_procedural_objects(tmp_path: Path) -> None:
    for obj in (_drawer(), *procedural_objects("train", tmp_path)[::5]):
        tr = IdealTracker(obj.xml_path, _CFG)
        m = tr.model
        names = {m.geom(g).name for g in np.flatnonzero(handle_geom_mask(m, obj, JointIndex.of(m, obj)))}
        assert names and all(n.startswith("handle") for n in names)
        if obj.handle_geoms:
            assert names == set(obj.handle_geoms)


@pytest.mark.parametrize("geoms", [("handle_nope",), ("obj_carcass_top",)], ids=["missing", "not-on-moving-part"])
def test_bad_handle_geoms_are_rejected(geoms: tuple[str, ...]) -> None:
    obj = dataclasses.replace(_drawer(), handle_geoms=geoms)
    tr = IdealTracker(obj.xml_path, _CFG)
    with pytest.raises(ObjectFileError, match="handle geom"):
        handle_geom_mask(tr.model, obj, JointIndex.of(tr.model, obj))
