"""The stored object set and the per-episode helpers, checked against MuJoCo's own kinematics."""

from __future__ import annotations

import json
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from openheart.errors import ObjectFileError
from openheart.objects import (
    ObjectTracker,
    alpha_now,
    grasp_target,
    handle_center_now,
    handle_corners_now,
    is_opening,
    list_objects,
    load_object,
    xi_norm,
)
from openheart.objects_format import ARTICULATION_TYPES, HANDLE_TYPES
from openheart.objects_model import handle_geom_ids, object_scene_model
from openheart.world import World

NAMES = [o.name for o in list_objects()]


def test_split_sizes_and_coverage() -> None:
    train, test = list_objects("train"), list_objects("test")
    assert len(train) >= 41 and len(test) >= 20
    combos = {(o.joint_type, o.opening_direction, o.handle_type) for o in train}
    assert combos == {(j, d, h) for j, d in ARTICULATION_TYPES for h in HANDLE_TYPES}
    assert {o.name for o in train}.isdisjoint({o.name for o in test})
    assert len({o.seed for o in train + test}) == len(train) + len(test)
    assert sum(bool(o.ood) for o in test) >= len(test) // 2


def test_unknown_name_and_split_are_clear_errors() -> None:
    with pytest.raises(ObjectFileError, match="no stored object named 'nope'"):
        load_object("nope")
    with pytest.raises(ObjectFileError, match="unknown split"):
        list_objects("val")


def test_cli_lists_json() -> None:
    r = subprocess.run(
        [sys.executable, "-m", "openheart.cli", "objects", "list", "--json"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    items = json.loads(r.stdout)
    assert len(items) == len(NAMES)
    for key in ("name", "split", "joint_type", "opening_direction", "handle_type"):
        assert all(key in o for o in items)


def _handle_points(model: mujoco.MjModel, data: mujoco.MjData, geoms: list[int]) -> np.ndarray:
    """World corners of each handle geom's own bounding box, stacked."""
    signs = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)], dtype=float)
    pts = []
    for g in geoms:
        local = model.geom_aabb[g][:3] + signs * model.geom_aabb[g][3:]
        pts.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    return np.concatenate(pts)


@pytest.mark.parametrize("name", NAMES)
def test_annotation_agrees_with_model(name: str) -> None:
    obj = load_object(name)
    ann = obj.annotation
    model = object_scene_model(obj)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    track = ObjectTracker(obj, model)
    assert track.xi_norm(data) == 0.0 and not track.is_opening(data)
    # The handle cuboid holds every handle geom (to 2 mm).
    geoms = handle_geom_ids(obj, model)
    assert all(model.geom(g).name.startswith("handle") for g in geoms)
    assert ann.handle_cuboid.contains(_handle_points(model, data, geoms), 2e-3).all()
    # Alpha, measured with MuJoCo's joint frame, at three states.
    lo, hi = ann.joint.limits
    for q in (lo, 0.5 * (lo + hi), hi):
        data.qpos[track.qpos_adr] = q
        mujoco.mj_forward(model, data)
        anchor, axis = data.xanchor[track.joint_id], data.xaxis[track.joint_id]
        centre, alpha = track.handle_center_now(data), track.alpha_now(data)
        if ann.joint.type == "revolute":
            rel = centre - anchor
            foot = anchor + (rel @ axis) * axis
            np.testing.assert_allclose(centre + alpha, foot, atol=1e-6)
            assert abs(alpha @ axis) < 1e-9
        else:
            np.testing.assert_allclose(alpha, [0.0, 0.0, -1.0])
            np.testing.assert_allclose(axis, [-1.0, 0.0, 0.0], atol=1e-9)
        # The tracked cuboid moves with the handle geoms.
        assert cuboid_contains(track.handle_corners_now(data), _handle_points(model, data, geoms))
        np.testing.assert_allclose(track.xi_norm(data), (q - lo) / (hi - lo), atol=1e-12)


def cuboid_contains(corners: np.ndarray, points: np.ndarray) -> bool:
    from openheart.objects_format import cuboid_of

    return bool(cuboid_of(corners).contains(points, 2e-3).all())


def test_state_helpers_in_the_full_world() -> None:
    obj = load_object("train_06_up_bar")
    world = World(object_xml=obj.xml_path)
    m, d = world.model, world.data
    mujoco.mj_forward(m, d)
    assert xi_norm(obj, m, d) == 0.0 and not is_opening(obj, m, d)
    np.testing.assert_allclose(handle_corners_now(obj, m, d), obj.handle_corners_world)
    np.testing.assert_allclose(alpha_now(obj, m, d), obj.alpha_world)
    track = ObjectTracker(obj, m)
    d.qpos[track.qpos_adr] = 0.3 * obj.annotation.joint.limits[1]
    mujoco.mj_forward(m, d)
    assert abs(xi_norm(obj, m, d) - 0.3) < 1e-12 and is_opening(obj, m, d)
    # An up door lifts its handle towards the robot.
    moved = handle_center_now(obj, m, d) - obj.annotation.handle_center_world
    assert moved[0] < 0.0 and moved[2] > 0.0
    # A joint pushed past closed reads as closed.
    d.qpos[track.qpos_adr] = -0.01
    assert xi_norm(obj, m, d) == 0.0


@pytest.mark.parametrize("name", ["train_00_left_bar", "train_06_up_bar", "train_12_drawer_bar", "train_02_left_knob"])
def test_grasp_target(name: str) -> None:
    obj = load_object(name)
    g = grasp_target(obj)
    ann = obj.annotation
    assert ann.handle_cuboid.contains(g.pos_world[None, :])[0]
    rot = g.rotation_world
    np.testing.assert_allclose(rot[:, 0], [1.0, 0.0, 0.0], atol=1e-9)  # approach into the panel
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-9)
    assert g.pre_grasp_pos_world[0] < g.pos_world[0]
    np.testing.assert_allclose(g.pull_world, [-1.0, 0.0, 0.0])
    if obj.handle_type != "knob":
        # The dorsal-palmar axis (EE z) lies along the handle's long side.
        long_axis = ann.handle_cuboid.rotation[:, 0]
        assert abs(rot[:, 2] @ long_axis) > 0.999
    # Part-way open, the grasp rides along with the handle.
    model = object_scene_model(obj)
    data = mujoco.MjData(model)
    track = ObjectTracker(obj, model)
    data.qpos[track.qpos_adr] = 0.5 * ann.joint.limits[1]
    moved = grasp_target(obj, model, data)
    d0 = np.linalg.norm(g.pos_world - ann.handle_center_world)
    d1 = np.linalg.norm(moved.pos_world - track.handle_center_now(data))
    assert abs(d0 - d1) < 1e-9
    np.testing.assert_allclose(moved.pull_world, track.opening_direction_now(data))
    assert moved.approach_world @ moved.pull_world < -0.9


def test_object_placement_convention() -> None:
    """Front faces −x at x ≈ 0, centred on y = 0, handles within the arm's reach."""
    for name in NAMES:
        ann = load_object(name).annotation
        panel = ann.panel_corners_world
        assert abs(panel[:, 0].min()) < 1e-6
        assert abs(panel[:, 1].mean()) < 1e-6
        assert panel[:, 2].min() > 0.0
        assert ann.handle_corners_world[:, 0].max() <= 1e-6  # handle in front of the panel
        assert 0.2 <= ann.handle_center_world[2] <= 0.95
